"""Variants of the thesis pad contact analysis (thesis Ch 5), labelled as such.

:func:`squeal.thesis.pad_contact.thesis_pad_contact` is the faithful Chapter 5
model: STIF45-like bricks with incompatible modes, nu = 0.25 (§5.2.3), exact
unilateral contact with zero initial gaps.  This module rebuilds the same pad
(same deck, loads, abutments, friction directions) with one modelling choice
changed, to show how sensitive the nodal forces are to choices the thesis
leaves open:

``nu``
    Poisson's ratio of both materials (0.25 in the Ch 5 text, 0.3 = the ANSYS
    default the Ch 4 decks run with; declared deviation ``deck-poisson``).
``extra_shapes``
    ``'taylor'`` (incompatible modes, as ANSYS STIF45 and ABAQUS C3D8I) or
    ``None`` (plain trilinear, fully integrated brick like ABAQUS C3D8, which
    is stiffer in bending).  The thesis does not say which ABAQUS brick it used.
``penalty`` and ``gap``
    ABAQUS-style gap elements (§5.2, Fig 5.1): the normal force is
    ``k max(0, -(g0 - s u_n))`` (:func:`squeal.solve.lcp.solve_contact_penalty`)
    with gap stiffness ``k`` (N/m) and a uniform initial gap ``g0`` (m),
    instead of the exact Signorini conditions.  Because nothing but the
    contact holds the pad normal to the disc, a *uniform* initial gap only
    translates the pad and changes no force; a finite ``k`` lets loaded nodes
    penetrate by ``lam / k`` and spreads the contact.
``abutment_levels``
    ``'back'`` (faithful reconstruction, declared deviation
    ``ch5-abutment-nodes``): the ear nodes of the back face are held radially
    and circumferentially; ``'through'``: the same ear nodes on the back face
    *and* on the backplate top face (+2000), i.e. the whole ear thickness is
    held, so the ears also resist rotation about the radial axis.

With the defaults the result equals :func:`thesis_pad_contact` (tested).
"""

from __future__ import annotations

from squeal.io import checks
from squeal.thesis import pad_contact as ct
from squeal.thesis.pad_contact import ABUTMENT_LEVELS as _LEVELS
from squeal.thesis.pad_contact import ThesisPadContact

__all__ = ["pad_contact_variant"]

_EXTRA = ("taylor", None)


def pad_contact_variant(
    side: str = "inboard",
    mu: float = 0.4,
    pressure_bar: float = 10.0,
    abutment: str = "both",
    friction_modulus_pa: float = 8e9,
    *,
    nu: float = ct.NU_CH5,
    extra_shapes: str | None = "taylor",
    penalty: float | None = None,
    gap: float = 0.0,
    abutment_levels: str = "back",
) -> ThesisPadContact:
    """Thesis pad contact (Ch 5) with one modelling choice changed.

    Parameters
    ----------
    side, mu, pressure_bar, abutment, friction_modulus_pa
        As in :func:`squeal.thesis.pad_contact.thesis_pad_contact`.
    nu : float
        Poisson's ratio of backplate and friction material, 0 <= nu < 0.5
        (faithful: 0.25, §5.2.3).
    extra_shapes : {'taylor', None}
        Brick formulation: incompatible modes (faithful) or plain trilinear.
    penalty : float, optional
        Gap-element stiffness k, N/m (> 0).  ``None`` (faithful): exact contact.
    gap : float
        Uniform initial gap of the gap elements, m (>= 0; penalty only).
    abutment_levels : {'back', 'through'}
        Ear nodes held on the back face only (faithful) or through the
        backplate thickness (back face and backplate top).

    Returns
    -------
    ThesisPadContact
        As the faithful function; for the penalty solution ``in_contact``
        marks closed gap elements.

    Raises
    ------
    TypeError
        A string, None or bool for a number (:mod:`squeal.io.checks`).
    ValueError
        Bad parameter (named in the message), in addition to those of
        :func:`thesis_pad_contact`.
    """
    ct.check_contact_inputs(side, mu, pressure_bar, abutment, friction_modulus_pa)
    checks.real("nu (Poisson's ratio)", nu, 0.0, 0.5, hi_open=True)
    checks.choice("extra_shapes", extra_shapes, _EXTRA)
    if penalty is not None:
        checks.real("penalty (gap stiffness, N/m)", penalty, 0.0, unit="N/m", lo_open=True)
    checks.real("gap (initial gap, m)", gap, 0.0, unit="m")
    checks.choice("abutment_levels", abutment_levels, _LEVELS)
    if gap and penalty is None:
        raise ValueError("gap: an initial gap needs the gap-element (penalty) solution; give penalty")

    system = ct.pad_system(side, float(friction_modulus_pa), abutment, float(nu), extra_shapes,
                            abutment_levels)
    return ct.solve_pad_contact(system, side, mu, pressure_bar, abutment, friction_modulus_pa,
                     penalty=penalty, gap=gap)
