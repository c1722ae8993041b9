r"""The slotted thesis disc (§8.8): slot checks, the slotted (and rotated) disc mesh, its free model.

A slot is one 6-degree element sector of the disc's rubbing annulus whose shell
thickness is reduced by ``slot_depth_m`` (symmetric about the mid-plane);
``slots`` equispaced slots thin every ``60 // slots``-th sector, starting at
the sector 0-6 deg.  By default the slots span the deck rings 2-5 (the 10.2 mm
rings of real set 14, r >= 78.5 mm), as the coupled model of
:mod:`squeal.thesis.coupled` builds its slotted disc; ``slot_r_min_m`` keeps
only the rings lying wholly outside a radius (a reading variant).  A relative
rotation of disc and pads (``slot_rotation_deg``, a multiple of the 6-degree
segment so that the disc mesh stays compatible with the pads) turns the disc
mesh about its axis.

On a disc refined ``q`` times (:func:`squeal.thesis.components.refined_disc_mesh`)
the slots thin the refined sub-elements of the same deck sectors and rings.

For a disc with ``n``-fold symmetry a diametral pair of order ``k`` splits iff
``2k`` is a multiple of ``n`` (see :func:`squeal.chapters.ch8.studies.splits_expected`).

Units SI (m, Pa, kg/m^3); angles in degrees.
"""

from __future__ import annotations

import numpy as np

from squeal.fe.assembly import assemble, cylindrical_frames
from squeal.io import checks
from squeal.thesis.components import DiscModel, disc_radii_m, disc_thickness_m, refined_disc_mesh

__all__ = [
    "SEGMENT_DEG",
    "N_SEGMENTS",
    "check_slots",
    "slot_sectors",
    "slotted_disc_mesh",
    "slotted_disc_model",
]

#: Angular size of one deck disc segment (and of one slot), deg.
SEGMENT_DEG = 6.0
#: Segments of the deck disc around the circumference.
N_SEGMENTS = 60


def check_slots(slots, slot_depth_m, slot_rotation_deg=0.0, slot_r_min_m=None):
    """Check the slot options of the disc; returns them as ``(int, float, float, float or None)``.

    Parameters
    ----------
    slots : int
        Number of equispaced slots: 0 or a divisor of 60 (whole 6-degree sectors).
    slot_depth_m : float
        Thickness removed from each slotted shell element, m: ``0 <= depth <``
        the rubbing rings' 10.2 mm.
    slot_rotation_deg : float
        Rotation of the disc mesh relative to the pads, deg: a multiple of 6.
    slot_r_min_m : float, optional
        Innermost radius of the slotted rings, m, within the disc's radii
        ``[68, 120)`` mm; None: the deck rings 2-5.

    Returns
    -------
    tuple
        ``(slots, slot_depth_m, slot_rotation_deg, slot_r_min_m)``.

    Raises
    ------
    TypeError
        A non-integer ``slots`` or a non-number elsewhere.
    ValueError
        ``slots`` not 0 or a divisor of 60, a depth outside ``[0, 10.2 mm)``, a
        rotation that is not a multiple of 6 degrees, or a radius outside the disc.

    Examples
    --------
    >>> check_slots(6, 5.5e-3, 18)
    (6, 0.0055, 18.0, None)
    """
    n = checks.integer("slots", slots, 0)
    depth = checks.real("slot_depth_m", slot_depth_m, 0.0, unit="m")
    rot = checks.real("slot_rotation_deg", slot_rotation_deg, unit="deg")
    if n and N_SEGMENTS % n:
        raise ValueError("slots must be 0 or a divisor of 60 (equispaced 6-degree sectors), "
                         f"got {slots!r}")
    if not depth < disc_thickness_m()[1]:
        raise ValueError(f"slot_depth_m must lie in [0, {disc_thickness_m()[1]}) m, "
                         f"got {slot_depth_m!r}")
    steps = rot / SEGMENT_DEG
    if abs(steps - round(steps)) >= 1e-9:
        raise ValueError("slot_rotation_deg must be a multiple of 6 degrees (the disc mesh "
                         f"must stay compatible with the pads), got {slot_rotation_deg!r}")
    r_min = None
    if slot_r_min_m is not None:
        radii = disc_radii_m()
        r_min = checks.real("slot_r_min_m", slot_r_min_m, radii[0], radii[-1], unit="m",
                            hi_open=True)
    return n, depth, rot, r_min


def slot_sectors(slots) -> np.ndarray:
    """Deck segment indices (0-59, 6 degrees each) of ``slots`` equispaced slots.

    Examples
    --------
    >>> slot_sectors(6)
    array([ 0, 10, 20, 30, 40, 50])
    """
    n = check_slots(slots, 0.0)[0]
    return np.arange(0, N_SEGMENTS, N_SEGMENTS // n) if n else np.arange(0)


def slotted_disc_mesh(slots=0, slot_depth_m=5.5e-3, slot_rotation_deg=0.0, *, disc_refine=1,
                      E_pa=None, rho=None, slot_r_min_m=None):
    """The thesis disc mesh with ``slots`` equispaced slots, rotated by ``slot_rotation_deg``.

    Parameters
    ----------
    slots, slot_depth_m, slot_rotation_deg, slot_r_min_m
        As :func:`check_slots`.
    disc_refine : int
        q: q x the 60 segments and q x the 5 rings
        (:func:`squeal.thesis.components.refined_disc_mesh`, 1-8).
    E_pa, rho : float, optional
        Disc modulus (Pa) and density (kg/m^3); None: the deck's 120 GPa, 7520 kg/m^3.

    Returns
    -------
    mesh : squeal.fe.mesh.Mesh
        The disc shells (deck node numbering), slotted elements thinner by
        ``slot_depth_m``; a new mesh on every call.
    refinement : squeal.fe.refine.Refinement or None
        The parent weights of the refined nodes (None for ``disc_refine=1``).

    Raises
    ------
    TypeError, ValueError
        As :func:`check_slots` and :func:`squeal.fe.refine.check_refine`.

    Examples
    --------
    >>> mesh, _ = slotted_disc_mesh(6)
    >>> int((mesh.blocks[0].props["thickness"] < 0.0083).sum())     # 6 slots x 4 rings
    24
    """
    slots, depth, rot_deg, r_min = check_slots(slots, slot_depth_m, slot_rotation_deg,
                                               slot_r_min_m)
    q = disc_refine
    m, ref = refined_disc_mesh(q, E_pa=E_pa, rho=rho)
    blk = m.blocks[0]
    n_ring = disc_thickness_m().size * q
    if slots:
        seg = np.arange(blk.n_el) // n_ring // q                 # deck segment of each element
        ring = np.arange(blk.n_el) % n_ring // q                 # deck ring
        rubbing = ring >= 1 if r_min is None else disc_radii_m()[ring] >= r_min - 1e-12
        slotted = np.isin(seg, slot_sectors(slots)) & rubbing
        blk.props["thickness"][slotted] -= depth
    rot = np.radians(rot_deg)
    if rot:
        c, s = np.cos(rot), np.sin(rot)
        x, y = m.coords[:, 0].copy(), m.coords[:, 1].copy()
        m.coords[:, 0], m.coords[:, 1] = c * x - s * y, s * x + c * y
    return m, ref


def slotted_disc_model(slots: int = 0, slot_depth_m: float = 5.5e-3, *, E_pa=None, rho=None,
                       slot_r_min_m=None, allow_extreme: bool = False) -> DiscModel:
    """The free disc (inner edge pinned as the deck) with ``slots`` equispaced 6-degree slots (§8.8).

    Parameters
    ----------
    slots : int
        0 or a divisor of 60 (the slots are whole 6-degree element sectors).
    slot_depth_m : float
        Total depth removed from the shell thickness (symmetric about the
        mid-plane), m; 5.5 mm in §8.8.
    E_pa, rho : float, optional
        Disc material (default the deck's).
    slot_r_min_m : float, optional
        ``None``: the slots span every ring of the 10.2 mm rubbing annulus
        (r >= 78.5 mm), exactly as :mod:`squeal.thesis.coupled` builds the slotted
        disc of the coupled model.  A radius: only rings lying wholly outside
        it are slotted (e.g. 0.0895 for the friction path under the pad face,
        r = 89.5-120 mm) -- a reading variant.
    allow_extreme : bool
        Accept an implausible ``E_pa`` or ``rho`` (:data:`squeal.io.checks.QUANTITIES`).

    Returns
    -------
    DiscModel

    Raises
    ------
    TypeError
        A non-integer ``slots``, a non-number elsewhere.
    ValueError
        As :func:`check_slots`; ``E_pa`` / ``rho`` not positive or implausible.

    Examples
    --------
    >>> d = slotted_disc_model(6)
    >>> d.n_dof
    1980
    """
    checks.quantity("modulus", "E_pa", E_pa, optional=True, allow_extreme=allow_extreme)
    checks.quantity("density", "rho", rho, optional=True, allow_extreme=allow_extreme)
    mesh, _ = slotted_disc_mesh(slots, slot_depth_m, E_pa=E_pa, rho=rho, slot_r_min_m=slot_r_min_m)
    asm = assemble(mesh, frames=cylindrical_frames(mesh))
    r, _, _ = mesh.cylindrical()
    system = asm.constrain([(mesh.node_ids[np.isclose(r, r.min())], ("ux", "uy", "uz"))])
    return DiscModel("disc", mesh, asm, system)
