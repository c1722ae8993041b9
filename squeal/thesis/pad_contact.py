"""Static contact analysis of the thesis brake pad on the rigid disc face (thesis Ch 5).

Builds the Chapter 4 brick model of one pad from the transcribed deck
(:func:`squeal.io.deck.pad_deck`) with the Chapter 5 materials, loads it with the
piston (inboard) or paw (outboard) forces, restrains it at the abutment ears
and solves the frictional unilateral contact against a rigid flat disc face
with :func:`squeal.solve.lcp.solve_contact`.

Model (thesis §5.2.3, lines 1879-1881, and the SUBPAD decks of Appendix II)
--------------------------------------------------------------------------
* Bricks: the 144 STIF45 elements of the deck (incompatible modes, wedges as
  degenerate bricks), backplate (MAT 2) E = 207 GPa, friction material (MAT 3)
  E = ``friction_modulus_pa`` (8 GPa baseline, §5.4.4), nu = 0.25 for both (§5.2.3).
  Elements whose deck node order gives a negative Jacobian have their two
  faces swapped (same element, positive orientation).
* Contact candidates: the 53 friction-face nodes (``deck.friction_face_nodes``);
  the disc face is rigid, flat and initially touching (zero gaps), normal to z.
  The disc lies beyond the friction face (+z for the inboard pad, -z outboard).
* Friction: continuous sliding, ``mu N`` along the disc's motion at each node,
  e_theta = (-sin theta, cos theta): the disc moves from the leading edge
  (theta < 6 deg) to the trailing edge (theta > 54 deg) (§5.4.1).  The pad nodes
  are Cartesian in the decks (no NROTAT), so the tangential DOFs are (ux, uy).
* Loads: equal point forces on the backplate nodes that carry the caliper
  support springs in the decks -- the 20-node piston ring (SUBPAD1) for the
  inboard pad, the 30 paw-finger nodes (SUBPAD2) for the outboard pad (§5.2.3,
  Fig 5.3) -- totalling ``p A``.  The thesis gives no piston diameter; A is
  FTOT / 10 bar with FTOT = 1734.9 N the total force of the STABILITY deck
  (line 4255), i.e. a 47.0 mm piston.
* Abutments: ux = uy = 0 (radial and circumferential, the nodes being
  Cartesian) at the ear nodes of the back face that the decks keep as UX/UY
  masters for the abutment interaction (SUBPAD1 lines 3892-3893: leading ear
  nodes 1-10, trailing ear 940-1046).  Normal to the disc the pad is
  restrained by contact alone (§5.4.3, line 1972).

The load area, the abutment nodes and the exact (instead of gap-element)
solution are declared deviations ``ch5-load-area``, ``ch5-abutment-nodes`` and
``ch5-exact-contact`` (``data/declared_deviations.csv``).
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from functools import lru_cache

import numpy as np
import pandas as pd

from squeal.fe.assembly import assemble
from squeal.io import checks, deck
from squeal.solve.lcp import ContactResult, solve_contact, solve_contact_penalty
from squeal.thesis import components as models

__all__ = ["ABUTMENTS", "ThesisPadContact", "thesis_pad_contact", "piston_area", "pad_contact_cached",
           "ch5_force_distribution", "load_nodes", "ear_nodes", "pad_system", "solve_pad_contact",
           "check_contact_inputs", "clear_caches"]

#: Abutment arrangements of §5.4.3.
ABUTMENTS = ("leading", "trailing", "both")

#: Poisson's ratio of both pad materials in Ch 5 (§5.2.3, line 1879).
NU_CH5 = 0.25
#: Backplate (mild steel) modulus in Ch 5, Pa (§5.2.3, line 1879).
E_BACKPLATE = 207e9
_BAR = 1e5


def piston_area() -> float:
    """Effective piston area A = FTOT / (10 bar), m^2 (STABILITY deck line 4255).

    The thesis gives no piston diameter; the load p A at 10 bar is the deck's
    total force FTOT = 1734.9 N (a 47.0 mm piston; declared deviation ``ch5-load-area``).

    Returns
    -------
    float
        A in m^2.

    Examples
    --------
    >>> round(piston_area() * 10e5, 1)  # load at 10 bar, N
    1734.9
    """
    return float(deck.stability_parameters()["FTOT"]) / (10 * _BAR)


@dataclass(frozen=True)
class ThesisPadContact:
    """Contact solution of a thesis pad.

    Attributes
    ----------
    normal_forces : pandas.Series
        Nodal normal contact force (N) on the 53 friction-face nodes, indexed by
        ANSYS node number, zero where out of contact.
    in_contact : pandas.Series of bool
        Contact set, same index.
    displacements : pandas.DataFrame
        Nodal displacements (m), index ANSYS node number, columns ux, uy, uz
        (global Cartesian, as the deck's nodal axes).
    theta_deg, r_m : pandas.Series
        Cylindrical coordinates of the friction-face nodes.
    applied_load : float
        Total applied normal load p A, N.
    result : ContactResult
        The generic solver's result (iterations, residuals, gaps, ...).
    side, mu, pressure_bar, abutment, friction_modulus_pa : parameters used.
    """

    normal_forces: pd.Series
    in_contact: pd.Series
    displacements: pd.DataFrame
    theta_deg: pd.Series
    r_m: pd.Series
    applied_load: float
    result: ContactResult
    side: str
    mu: float
    pressure_bar: float
    abutment: str
    friction_modulus_pa: float

    @property
    def n_contact(self) -> int:
        """Number of friction-face nodes in contact."""
        return int(self.in_contact.sum())

    @property
    def equilibrium_error(self) -> float:
        """(sum of contact forces - p A) / (p A)."""
        return float((self.normal_forces.sum() - self.applied_load) / self.applied_load)


ABUTMENT_LEVELS = ("back", "through")
#: node-number offset of the backplate top face (SUBPAD decks, NGEN by 2000)
_TOP_OFFSET = 2000


@lru_cache(maxsize=16)
def pad_system(side: str, friction_modulus_pa: float, abutment: str, nu: float = NU_CH5,
               extra_shapes: str | None = "taylor", abutment_levels: str = "back"):
    """The Ch 4 pad mesh with Ch 5 materials, assembled, its ears restrained (cached).

    Parameters
    ----------
    side : {'inboard', 'outboard'}
    friction_modulus_pa : float
        Friction-material modulus, Pa.
    abutment : {'leading', 'trailing', 'both'}
        Ears held radially and circumferentially (:func:`ear_nodes`).
    nu : float
        Poisson's ratio of both materials (0.25, §5.2.3).
    extra_shapes : {'taylor', None}
        Brick formulation: incompatible modes (faithful) or plain trilinear.
    abutment_levels : {'back', 'through'}
        Ear nodes on the back face only, or through the backplate thickness too.

    Returns
    -------
    (Mesh, Constrained, DeckModel)
        The mesh, its constrained system and the pad deck; shared by every
        call with the same arguments (treat as read-only; :func:`clear_caches`).
        The arguments are not checked here (:func:`check_contact_inputs`).

    Examples
    --------
    >>> mesh, con, d = pad_system("inboard", 8e9, "both")
    >>> con.K.shape[0] == con.M.shape[0]
    True
    """
    d = deck.pad_deck(side)
    mesh = models.pad_mesh(side, E_backplate_pa=E_BACKPLATE, E_friction_pa=friction_modulus_pa, nu=nu)
    asm = assemble(mesh, brick_options={"extra_shapes": extra_shapes})
    ears = ear_nodes(side, abutment)
    if abutment_levels == "through":
        ears = np.concatenate([ears, ears + _TOP_OFFSET])  # outboard ears are +10000 already
    con = asm.constrain([(ears, ("ux", "uy"))])
    return mesh, con, d


def solve_pad_contact(system, side, mu, pressure_bar, abutment, friction_modulus_pa, *, penalty=None,
                      gap=0.0, tol=1e-10, max_iter=100) -> "ThesisPadContact":
    """Load an assembled pad (:func:`pad_system`) with p A on its load nodes and solve the contact.

    The path shared by :func:`thesis_pad_contact` and its variants
    (:mod:`squeal.thesis.pad_contact_variants`); the arguments are not checked
    here (:func:`check_contact_inputs`).

    Parameters
    ----------
    system : (Mesh, Constrained, DeckModel)
        From :func:`pad_system`.
    side, mu, pressure_bar, abutment, friction_modulus_pa
        As in :func:`thesis_pad_contact`.
    penalty : float, optional
        Gap-element stiffness, N/m; None: the exact (LCP) contact solution.
    gap : float
        Uniform initial gap of the gap elements, m (penalty only).
    tol, max_iter
        Of the contact solver (:func:`squeal.solve.lcp.solve_contact`).

    Returns
    -------
    ThesisPadContact

    Raises
    ------
    ContactError
        No contact, load not carried, non-convergence, equilibrium violated.

    Examples
    --------
    >>> r = solve_pad_contact(pad_system("inboard", 8e9, "both"), "inboard", 0.4, 10.0, "both", 8e9)
    >>> r.n_contact
    40
    """
    mesh, con, d = system
    layout = deck.z_layout()
    towards_disc = float(np.sign(layout[f"{side}_friction_face"] - layout[f"{side}_back"]))

    face = deck.friction_face_nodes(side)
    r, theta, _ = mesh.cylindrical(face)
    normal = con.index(face, "uz")
    tangent = np.column_stack([con.index(face, "ux"), con.index(face, "uy")])
    e_theta = np.column_stack([-np.sin(theta), np.cos(theta)])

    P = pressure_bar * _BAR * piston_area()
    loaded = load_nodes(side)
    f = np.zeros(con.K.shape[0])
    f[con.index(loaded, "uz")] = towards_disc * P / loaded.size

    if penalty is None:
        res = solve_contact(con.K, f, normal, tangent, mu=mu, normal_sign=towards_disc,
                            tangent_direction=e_theta, tol=tol, max_iter=max_iter,
                            applied_normal_load=P)
    else:
        res = solve_contact_penalty(con.K, f, normal, tangent, mu=mu, gap=np.full(face.size, gap),
                                    normal_sign=towards_disc, tangent_direction=e_theta,
                                    penalty=float(penalty), max_iter=max_iter)
    idx = pd.Index(face, name="node")
    u = con.nodal_field(res.displacements)[:, :3]
    disp = pd.DataFrame(u, index=pd.Index(mesh.node_ids, name="node"), columns=["ux", "uy", "uz"])
    return ThesisPadContact(
        normal_forces=pd.Series(res.normal_forces, index=idx, name="force_n"),
        in_contact=pd.Series(res.in_contact, index=idx, name="in_contact"),
        displacements=disp,
        theta_deg=pd.Series(np.degrees(theta), index=idx, name="theta_deg"),
        r_m=pd.Series(r, index=idx, name="r_m"),
        applied_load=P,
        result=res,
        side=side,
        mu=float(mu),
        pressure_bar=float(pressure_bar),
        abutment=abutment,
        friction_modulus_pa=float(friction_modulus_pa),
    )


def check_contact_inputs(side, mu, pressure_bar, abutment, friction_modulus_pa, allow_extreme=False):
    """Check the arguments of :func:`thesis_pad_contact` (io.checks rules); returns nothing.

    Raises
    ------
    TypeError
        A string, None or bool for a number, a non-string side or abutment.
    ValueError
        Unknown side or abutment, a value out of range or implausible.

    Examples
    --------
    >>> check_contact_inputs("inboard", 0.4, 10.0, "both", 8e9)
    """
    checks.choice("side", side, sorted(deck.SIDES))
    checks.choice("abutment", abutment, ABUTMENTS)
    ax = dict(allow_extreme=checks.flag("allow_extreme", allow_extreme))
    checks.quantity("pressure_bar", "pressure_bar (line pressure, bar)", pressure_bar, **ax)
    checks.quantity("friction", "mu (friction coefficient)", mu)
    checks.quantity("modulus", "friction_modulus_pa (friction material modulus, Pa)", friction_modulus_pa, **ax)


def ear_nodes(side: str, abutment: str = "both") -> np.ndarray:
    """Back-face ear nodes held radially and circumferentially by the abutments (Ch 5).

    The nodes the pad deck keeps as UX masters for the abutment interaction
    (SUBPAD1 lines 3892-3893): leading ear theta < 30 deg, trailing ear > 30 deg.

    Parameters
    ----------
    side : {'inboard', 'outboard'}
    abutment : {'leading', 'trailing', 'both'}

    Returns
    -------
    ndarray of int
        ANSYS node numbers, ascending (a new array).

    Examples
    --------
    >>> ear_nodes("inboard", "leading")[:3]
    array([1, 2, 3])
    """
    checks.choice("abutment", abutment, ABUTMENTS)
    d = deck.pad_deck(checks.choice("side", side, sorted(deck.SIDES)))
    m = d.master_dofs
    nodes = np.unique(m.loc[m["dof"] == "UX", "node"].to_numpy())
    theta = d.nodes.loc[nodes, "theta_deg"].to_numpy()
    lead, trail = nodes[theta < 30.0], nodes[theta > 30.0]
    return {"leading": lead, "trailing": trail, "both": nodes}[abutment]


def load_nodes(side: str) -> np.ndarray:
    """Backplate nodes that carry the load p A: the piston ring (inboard) or the paw fingers (outboard).

    The nodes of the caliper support springs in the pad decks (§5.2.3, Fig 5.3):
    20 piston-ring nodes (SUBPAD1), 30 paw-finger nodes (SUBPAD2).

    Parameters
    ----------
    side : {'inboard', 'outboard'}

    Returns
    -------
    ndarray of int
        ANSYS node numbers, ascending (a new array).

    Examples
    --------
    >>> load_nodes("inboard").size, load_nodes("outboard").size
    (20, 30)
    """
    sp_ = deck.pad_deck(checks.choice("side", side, sorted(deck.SIDES))).springs
    role = "support (piston)" if side == "inboard" else "support (paw)"
    return np.sort(sp_.loc[sp_["role"] == role, "pad_node"].to_numpy())


def thesis_pad_contact(
    side: str = "inboard",
    mu: float = 0.4,
    pressure_bar: float = 10.0,
    abutment: str = "both",
    friction_modulus_pa: float = 8e9,
    *,
    tol: float = 1e-10,
    max_iter: int = 100,
    allow_extreme: bool = False,
) -> ThesisPadContact:
    """Nodal contact forces of a thesis pad pressed on the rigid disc face (thesis Ch 5).

    Parameters
    ----------
    side : {"inboard", "outboard"}
        Inboard pad loaded by the piston, outboard pad by the paw (§5.2.3).
    mu : float
        Sliding friction coefficient, 0 <= mu < 1 (thesis: 0 and 0.4).
    pressure_bar : float
        Line pressure p, bar (> 0; thesis 1 to 10 bar); total load p A.
    abutment : {"leading", "trailing", "both"}
        Ears restrained radially and circumferentially (§5.4.3, line 1972).
    friction_modulus_pa : float
        Young's modulus of the friction material, Pa (> 0; 8 GPa baseline, §5.4.4).
    allow_extreme : bool
        Accept a pressure above 200 bar or a modulus outside 0.1-1000 GPa
        (:data:`squeal.io.checks.QUANTITIES`; otherwise refused as a probable unit slip).

    Returns
    -------
    ThesisPadContact

    Raises
    ------
    TypeError
        A string, None or bool for a number, a non-string side or abutment.
    ValueError
        Unknown side or abutment, negative or non-finite pressure, mu outside
        [0, 1), non-positive modulus, a pressure above 200 bar or an
        implausible modulus without ``allow_extreme``.
    ContactError
        No contact, load not carried, non-convergence, equilibrium violated.

    Examples
    --------
    >>> r = thesis_pad_contact("inboard", mu=0.4, pressure_bar=10.0)
    >>> r.n_contact
    40
    """
    check_contact_inputs(side, mu, pressure_bar, abutment, friction_modulus_pa, allow_extreme)
    system = pad_system(side, float(friction_modulus_pa), abutment)
    return solve_pad_contact(system, side, mu, pressure_bar, abutment, friction_modulus_pa, tol=tol,
                  max_iter=max_iter)


@lru_cache(maxsize=64)
def _pad_contact_cached(side, mu, pressure_bar, abutment, friction_modulus_pa) -> ThesisPadContact:
    return thesis_pad_contact(side, mu=float(mu), pressure_bar=float(pressure_bar), abutment=abutment,
                              friction_modulus_pa=float(friction_modulus_pa))


def pad_contact_cached(side: str = "inboard", mu: float = 0.4, pressure_bar: float = 10.0,
                       abutment: str = "both", friction_modulus_pa: float = 8e9) -> ThesisPadContact:
    """Cached :func:`thesis_pad_contact` (same arguments); its tables are copies.

    Parameters
    ----------
    side, mu, pressure_bar, abutment, friction_modulus_pa
        As in :func:`thesis_pad_contact`.

    Returns
    -------
    ThesisPadContact
        The cached solution with new copies of its Series and DataFrame (a
        caller may change them without changing the next result).

    Examples
    --------
    >>> a = pad_contact_cached("inboard")
    >>> a.normal_forces[:] = 0.0
    >>> pad_contact_cached("inboard").n_contact
    40
    """
    r = _pad_contact_cached(side, mu, pressure_bar, abutment, friction_modulus_pa)
    return replace(r, normal_forces=r.normal_forces.copy(), in_contact=r.in_contact.copy(),
                   displacements=r.displacements.copy(), theta_deg=r.theta_deg.copy(),
                   r_m=r.r_m.copy())


def clear_caches() -> None:
    """Empty the caches of this module (the assembled pads and the cached contact solutions).

    Examples
    --------
    >>> clear_caches()
    """
    pad_system.cache_clear()
    _pad_contact_cached.cache_clear()


def ch5_force_distribution(side: str = "inboard", mu: float = 0.4, pressure_bar: float = 10.0,
                           abutment: str = "both", friction_modulus_pa: float = 8e9) -> pd.Series:
    """Our Chapter 5 nodal contact forces of one pad, N, indexed by ANSYS friction-face node.

    The replication's counterpart of the Appendix II forces F(201..253) /
    F(301..353) (:func:`squeal.io.deck.nodal_forces`, same index and order), for
    Chapter 7's nodal contact stiffness ``k_i = F_i K / F`` (eq 3.3).  Sums to
    the applied load ``p A`` (1734.9 N at 10 bar).

    Parameters
    ----------
    side, mu, pressure_bar, abutment, friction_modulus_pa
        As in :func:`thesis_pad_contact`.

    Returns
    -------
    pandas.Series
        Name ``force_n``, index ``node`` (53 nodes, zeros out of contact); a copy.
    """
    return pad_contact_cached(side, mu, pressure_bar, abutment, friction_modulus_pa).normal_forces.copy()
