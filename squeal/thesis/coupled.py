r"""The coupled pad–disc model of the thesis's stability analysis (Ch 7, Appendix II STABILITY).

One mesh holds the disc (shells, cylindrical nodal axes), the inboard and the
outboard pad (bricks, Cartesian nodal axes), the pads' support and abutment
springs and, between the 53 + 53 pad friction-face nodes and their disc
partners, the friction interface elements of eqs 3.17 (outboard) / 3.18
(inboard).  The linearised equation of motion (eq 3.64, no damping) is

.. math::  M \ddot u + \big(K_s + K_c\,(\hat K_n + \mu \hat K_\mu)\big) u = 0,

with :math:`K_s` the structure (disc, pads, springs), :math:`\hat K_n` the
normal contact springs and :math:`\hat K_\mu` the friction part of the
interface at unit total contact stiffness and unit friction coefficient.
The nodal contact stiffness is eq 3.3, :math:`k_i = (F_i / F_{TOT})\,K_c`,
with the Appendix II nodal forces :math:`F_i` and :math:`F_{TOT} = 1734.9` N
(deck line 4259).

Two forms of the structure (option ``components``)
    ``'reduced'`` (the default, the book's primary model) and ``'full'`` (the
    physics check: the disc shells and the full brick pads, every FE DOF).
    ``'reduced'`` is the model *as run* (§7.2: "the reduced (substructured)
    models of the pads and the disc are coupled"): the disc and each pad
    (with its support springs, which belong to SUBPAD1/2) are Guyan
    superelements on the decks' master DOFs (thesis §4.2.2, eqs 4.5-4.11),

    .. math::  u_c = T_c\,u_{m,c},\quad T_c = \begin{bmatrix} I \\ -K_{ss}^{-1}K_{sm}\end{bmatrix},
               \quad \hat K_c = T_c^T K_c T_c,\quad \hat M_c = T_c^T M_c T_c,

    in the nodal frames of the full model (disc cylindrical; pads Cartesian,
    or cylindrical friction-face nodes with ``pad_friction_frame='tangential'``).
    The interface elements and the abutment springs (elements of the
    STABILITY deck) act on master DOFs only.  The masters
    (``data/model_master_dofs.csv``): disc UZ at the 300 nodes r >= 78.5 mm;
    each pad 247 (back-face UZ, ear UX/UY, friction-face UY/UZ; 1115 and
    1148 carry no element).  The friction-face node 4824 (14824 outboard) has
    no master in the deck; its deck force is 0, so with ``distribution='thesis'``
    it is not needed, but a distribution that loads it (``'uniform'``,
    ``'trailing'``, custom forces) adds its UY and UZ to the masters,
    listed in :attr:`CoupledModel.added_masters`.  ``masters='all'`` makes every
    DOF a master (T = I: the reduced model is the full one; a verification).
    The support springs act on masters too (back-face UZ), so reducing a pad
    with or without them gives the same T, and the springs enter
    :math:`\hat K` unchanged.  Eigenvectors of the reduced model are in its
    master coordinates; :meth:`CoupledModel.expand` (u = T u_m) and
    :meth:`CoupledModel.nodal_field` give the displacement of every node.

Reading of the deck (see ``data/transcription_note.md`` and
``data/declared_deviations.csv``, ids ``ch7-*``):

* disc: full shell bending DOFs (UZ, ROTX, ROTY); the SUBDISC masters are UZ
  only, so its in-plane (membrane) DOFs did not exist in the thesis's reduced
  model.  By default they are left out (``disc_inplane=False``): on a flat
  shell they are decoupled from bending, and with them the disc-side friction
  row of the interface element (it acts on disc UY) cannot change any
  eigenvalue (block-triangular system).  ``disc_inplane=True`` keeps them and
  applies the disc-side friction (full model only).
* pads: the friction-face nodes are not rotated by NROTAT, so the pad
  friction force acts along global Y (``pad_friction_frame='literal'``);
  ``'tangential'`` rotates those nodes into cylindrical axes (friction along
  e_theta), a labelled variant.
* support springs (UZ, piston ring inboard, paw fingers outboard): their real
  constant set is never defined in the decks, so the text governs: K_s is
  "24 MN/m for both" connections (§7.2) and the "total stiffness" of the
  support (§7.3.2).  ``support_mode='total'`` (primary reading, default): each
  pad's springs sum to K_s (inboard 20 springs of K_s/20, outboard 30 of
  K_s/30).  ``'per_node'`` (labelled variant, the deck's spring count): each
  spring K_s/20, so inboard K_s and outboard 1.5 K_s.
* abutments (reconstructed, rule R-AB): UX and UY springs of
  ``abutment_stiffness`` at two back-face nodes per ear (nodes 1, 2, 1040,
  1042 and +10000: all masters).

All quantities SI (N/m, Pa, kg/m^3); Hz only for band limits.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from functools import lru_cache

import numpy as np
import pandas as pd
import scipy.sparse as sp

from squeal.fe.assembly import assemble, cylindrical_frames
from squeal.fe.elements.interface import assemble_interface
from squeal.fe.mesh import Mesh
from squeal.io import deck
from squeal.solve.cea import complex_modes
from squeal.solve.modal import guyan
from squeal.solve.projection import LinearFamily, component_basis, interface_loads
from squeal.thesis.components import disc_mesh, disc_thickness_m, pad_mesh
from squeal.thesis.pad_contact import ch5_force_distribution

__all__ = [
    "ftot_n",
    "SUPPORT_NODES_REFERENCE",
    "DISTRIBUTIONS",
    "COMPONENTS",
    "CoupledOptions",
    "CoupledModel",
    "coupled_model",
    "interface_forces",
    "rigid_pad_factor",
    "ABUTMENT_NODES",
]



@lru_cache(maxsize=1)
def _par():
    """The STABILITY deck parameters (read on first use, not at import)."""
    return deck.stability_parameters()


def ftot_n() -> float:
    """Total force F_TOT of eq 3.3 in the STABILITY deck (line 4259), N.

    Examples
    --------
    >>> ftot_n()
    1734.9
    """
    return float(_par()["FTOT"])


#: Options whose default (None) is the STABILITY deck's value, read on first use.
_DECK_DEFAULTS = {"kc": "KC", "mu": "MU", "abutment_stiffness": "KA", "ftot": "FTOT"}
#: Number of inboard support springs: the deck ratio behind ``support_mode='per_node'``.
SUPPORT_NODES_REFERENCE = 20
#: Named contact-stiffness distributions (Ch 7 baseline and the Ch 8.5 variants).
DISTRIBUTIONS = ("thesis", "uniform", "trailing", "ch5")
#: The three components (substructures) of the coupled model, in DOF order.
COMPONENTS = ("disc", "inboard", "outboard")
_SIDES = ("inboard", "outboard")
_ABUTMENTS = ("both", "leading", "trailing", "none")
_FORMS = ("full", "reduced")
_MASTERS = ("deck", "all")
_SUPPORT_MODES = ("total", "per_node")
_PAD_NODES = ("primary", "literal", "mirror")
#: Abutment spring nodes per ear (base numbers; +10000 outboard): the reconstruction R-AB
#: (``'ear_end'``: the two extreme-theta nodes of each ear) and the next pair along the
#: ear's end edge (``'ear_outer'``), a reading variant (Appendix II line 4534, §8.4).
ABUTMENT_NODES = {"ear_end": ((1, 2), (1040, 1042)), "ear_outer": ((2, 3), (1042, 1044))}
_DISC_SEG_DEG = 6.0
#: Singular-value tolerance of the interface-vector compression (``CoupledModel.basis``).
_STATIC_TOL = None
#: Factor on both pad moduli for ``rigid_pads=True`` (lowest flexible pad mode ~ 80 kHz).
_RIGID_FACTOR = 1e3
#: Options that define the full structure (K_s, M) -- the key of :func:`_structure`.
_FULL_FIELDS = ("ks", "support_mode", "abutment_stiffness", "abutments", "rigid_pads",
                "disc_E_pa", "disc_rho", "slots", "slot_depth_m", "slot_rotation_deg",
                "pad_friction_frame", "disc_inplane", "pad_nodes", "abutment_nodes")


def _nonneg(name, v, allow_zero=True):
    v = float(v)
    if not np.isfinite(v) or v < 0 or (v == 0 and not allow_zero):
        raise ValueError(f"{name} must be finite and {'>=' if allow_zero else '>'} 0, got {v!r}")
    return v


def _choice(name, value, valid):
    if not (isinstance(value, str) and value in valid):
        raise ValueError(f"{name} must be one of {valid}, got {value!r}")


def rigid_pad_factor(rigid_pads) -> float:
    """Modulus factor for ``rigid_pads``: False -> 1, True -> 1e3, a number >= 1 as given.

    Examples
    --------
    >>> rigid_pad_factor(True)
    1000.0
    """
    if rigid_pads is False or rigid_pads is None:
        return 1.0
    if rigid_pads is True:
        return _RIGID_FACTOR
    f = float(rigid_pads)
    if not (np.isfinite(f) and f >= 1):
        raise ValueError(f"rigid_pads must be a bool or a modulus factor >= 1, got {rigid_pads!r}")
    return f


@dataclass(frozen=True)
class CoupledOptions:
    """Every parameter of the coupled model (SI units); see :func:`coupled_model`.

    ``components`` ('full' or 'reduced', the Guyan superelements of §7.2) and
    ``masters`` ('deck' or 'all', reduced model only) choose the form of the
    structure (module docstring).  ``support_mode='total'`` (default, the
    primary reading of §7.2 / §7.3.2): each pad's support springs sum to
    ``ks`` (inboard 20 springs of ks/20, outboard 30 of ks/30);
    ``'per_node'`` (labelled variant): every spring ks/20, outboard total 1.5 ks.
    """

    kc: float = None                    # deck KC (350 MN/m)
    ks: float = 24e6
    mu: float = None                    # deck MU (0.4)
    support_mode: str = "total"
    abutment_stiffness: float = None    # deck KA (1.2 MN/m)
    abutments: str = "both"
    distribution: object = "thesis"
    ftot: float = None                  # deck FTOT (1734.9 N)
    rigid_pads: object = False
    disc_E_pa: float | None = None
    disc_rho: float | None = None
    slots: int = 0
    slot_depth_m: float = 5.5e-3
    slot_rotation_deg: float = 0.0
    pad_friction_frame: str = "literal"
    disc_inplane: bool = False
    pad_nodes: str = "primary"
    abutment_nodes: str = "ear_end"
    components: str = "reduced"         # primary: the as-run substructured model (§7.2)
    masters: str = "deck"

    def __post_init__(self):
        for name, key in _DECK_DEFAULTS.items():
            if getattr(self, name) is None:
                object.__setattr__(self, name, float(_par()[key]))

    def full_key(self):
        """The options that define the full structure's K_s and M (key of the structure cache)."""
        return tuple(rigid_pad_factor(self.rigid_pads) if f == "rigid_pads" else getattr(self, f)
                     for f in _FULL_FIELDS)

    def structural_key(self):
        """The options that change K_s or M (not kc, mu, distribution, ftot)."""
        return self.full_key() + (self.components, self.masters)

    def validate(self):
        """Check every option; returns ``self``, raises ``ValueError`` naming the bad one."""
        _nonneg("kc (total contact stiffness, N/m)", self.kc)
        _nonneg("ks (support stiffness, N/m)", self.ks)
        _nonneg("abutment_stiffness (N/m per node and direction)", self.abutment_stiffness)
        _nonneg("ftot (total force of eq 3.3, N)", self.ftot, allow_zero=False)
        if not (np.isfinite(self.mu) and 0 <= self.mu < 1):
            raise ValueError(f"mu (friction coefficient) must lie in [0, 1), got {self.mu!r}")
        _choice("support_mode", self.support_mode, _SUPPORT_MODES)
        _choice("abutments", self.abutments, _ABUTMENTS)
        _choice("pad_friction_frame", self.pad_friction_frame, ("literal", "tangential"))
        _choice("pad_nodes", self.pad_nodes, _PAD_NODES)
        _choice("abutment_nodes", self.abutment_nodes, tuple(ABUTMENT_NODES))
        if isinstance(self.distribution, str) and self.distribution not in DISTRIBUTIONS:
            raise ValueError(f"distribution must be one of {DISTRIBUTIONS} or forces by pad "
                             f"node, got {self.distribution!r}")
        rigid_pad_factor(self.rigid_pads)
        for name in ("disc_E_pa", "disc_rho"):
            if getattr(self, name) is not None:
                _nonneg(name, getattr(self, name), allow_zero=False)
        self._validate_slots()
        self._validate_form()
        return self

    def _validate_slots(self):
        if not (isinstance(self.slots, (int, np.integer)) and self.slots >= 0
                and (self.slots == 0 or 60 % self.slots == 0)):
            raise ValueError("slots must be 0 or a divisor of 60 (equispaced 6-degree sectors), "
                             f"got {self.slots!r}")
        if not (np.isfinite(self.slot_depth_m) and 0 <= self.slot_depth_m < disc_thickness_m()[1]):
            raise ValueError(f"slot_depth_m must lie in [0, {disc_thickness_m()[1]}) m, "
                             f"got {self.slot_depth_m!r}")
        steps = self.slot_rotation_deg / _DISC_SEG_DEG
        if not (np.isfinite(steps) and abs(steps - round(steps)) < 1e-9):
            raise ValueError("slot_rotation_deg must be a multiple of 6 degrees (the disc mesh "
                             f"must stay compatible with the pads), got {self.slot_rotation_deg!r}")

    def _validate_form(self):
        _choice("components", self.components, _FORMS)
        _choice("masters", self.masters, _MASTERS)
        if self.components == "full" and self.masters != "deck":
            raise ValueError(f"masters={self.masters!r} needs components='reduced' "
                             "(the full model has no masters)")
        if self.components == "reduced" and self.disc_inplane:
            raise ValueError("disc_inplane=True needs components='full': the SUBDISC masters "
                             "are UZ only, so the reduced disc has no in-plane DOFs")


# ----------------------------------------------------------------------------- forces
def _mirror_map(side):
    """Pad node -> its mirror about the pad centreline (theta = 30 deg), by grid position."""
    nodes = deck.friction_face_nodes(side)
    base = nodes - (10000 if side == "outboard" else 0)
    lead = sorted(n for n in base if n < 4020)
    trail = sorted(n for n in base if n > 4830)
    m = {}
    for a, b in zip(lead, trail):                       # edge rows 0 <-> 10, same slot
        m[a], m[b] = b, a
    for n in base:
        if 4020 < n <= 4830:                            # 40jm: row j (6..54 deg) <-> 8 - j
            j, slot = (n - 4000) // 100, n % 100
            m[n] = 4000 + 100 * (8 - j) + slot
    off = 10000 if side == "outboard" else 0
    return {k + off: v + off for k, v in m.items()}


def interface_forces(side, distribution="thesis") -> pd.Series:
    """Nodal forces F_i (N) of one pad that set the contact stiffness k_i = F_i K_c / F_TOT.

    Parameters
    ----------
    side : {'inboard', 'outboard'}
    distribution : str or pandas.Series or dict
        ``'thesis'``: Appendix II F(201..253) / F(301..353) (lines 4279-4443);
        ``'uniform'``: their sum shared equally by the 53 nodes (§8.5);
        ``'trailing'``: the thesis forces mirrored about the pad centreline
        (theta = 30 deg, grid rows k <-> 10 - k; §8.5);
        ``'ch5'``: our Chapter 5 contact solution (mu = 0.4, 10 bar, both
        abutments, :func:`squeal.thesis.pad_contact.ch5_force_distribution`);
        a Series indexed by pad node (covering this pad's 53 nodes), or a dict
        ``{side: Series}``.

    Returns
    -------
    pandas.Series
        Index: the 53 friction-face nodes in ascending order; ``force_n``.
    """
    if side not in _SIDES:
        raise ValueError(f"side must be one of {_SIDES}, got {side!r}")
    F = deck.nodal_forces(side)
    if isinstance(distribution, dict):
        if side not in distribution:
            raise ValueError(f"distribution dict needs a {side!r} entry")
        distribution = distribution[side]
    if isinstance(distribution, pd.Series):
        missing = sorted(set(F.index) - set(distribution.index))
        if missing:
            raise ValueError(f"distribution Series lacks {side} pad nodes {missing[:5]}")
        out = distribution.reindex(F.index).astype(float)
        if not np.all(np.isfinite(out)) or np.any(out < 0):
            raise ValueError("distribution forces must be finite and >= 0 (N)")
    elif distribution == "thesis":
        out = F.copy()
    elif distribution == "uniform":
        out = pd.Series(F.sum() / F.size, index=F.index)
    elif distribution == "trailing":
        mm = _mirror_map(side)
        out = pd.Series(F.loc[[mm[n] for n in F.index]].to_numpy(), index=F.index)
    elif distribution == "ch5":
        out = ch5_force_distribution(side).reindex(F.index).astype(float)
    else:
        raise ValueError(f"distribution must be one of {DISTRIBUTIONS} or forces by pad node, "
                         f"got {distribution!r}")
    out.name = "force_n"
    return out


# ----------------------------------------------------------------------------- structure
def _disc_part(o: CoupledOptions) -> Mesh:
    """The disc mesh with slots (thinner 6-deg sectors of the rubbing rings) and rotation."""
    m = disc_mesh(E_pa=o.disc_E_pa, rho=o.disc_rho)
    blk = m.blocks[0]
    n_ring = disc_thickness_m().size
    if o.slots:
        seg = np.arange(blk.n_el) // n_ring                      # body segment of each element
        ring = np.arange(blk.n_el) % n_ring
        slotted = (seg % (60 // o.slots) == 0) & (ring >= 1)     # rubbing rings (real 14)
        blk.props["thickness"][slotted] -= o.slot_depth_m
    rot = np.radians(o.slot_rotation_deg)
    if rot:
        c, s = np.cos(rot), np.sin(rot)
        x, y = m.coords[:, 0].copy(), m.coords[:, 1].copy()
        m.coords[:, 0], m.coords[:, 1] = c * x - s * y, s * x + c * y
    return m


def _merge(parts) -> Mesh:
    mesh = Mesh()
    for p in parts:
        mesh.add_nodes(p.node_ids, p.coords)
    for p in parts:
        for b in p.blocks:
            mesh.add_block(b.kind, b.conn, ids=b.ids, name=b.name, dof=b.options.get("dof"),
                           **b.props)
    return mesh


def _support_each(o: CoupledOptions, n_springs: int) -> float:
    """Stiffness of one support spring: ks / n ('total') or ks / 20 ('per_node'), N/m."""
    return o.ks / (n_springs if o.support_mode == "total" else SUPPORT_NODES_REFERENCE)


def _add_springs(mesh, o: CoupledOptions):
    """Support springs (UZ) and abutment springs (UX, UY) to ground, in the pad nodal axes."""
    for side in _SIDES:
        sp_ = deck.pad_deck(side).springs
        sup = sp_[sp_["role"].str.startswith("support")]
        k_each = _support_each(o, len(sup))
        if k_each > 0:
            mesh.add_block("spring_ground", sup["pad_node"].to_numpy(), name=f"support_{side}",
                           dof="uz", k=k_each)
        nodes = _abutment_nodes(side, o)
        if o.abutment_stiffness > 0 and len(nodes):
            for dof in ("ux", "uy"):
                mesh.add_block("spring_ground", nodes, name=f"abutment_{side}_{dof}",
                               dof=dof, k=o.abutment_stiffness)


def _abutment_nodes(side, o: CoupledOptions) -> np.ndarray:
    """Pad nodes carrying the UX and UY abutment springs (``abutments``, ``abutment_nodes``).

    ``'ear_end'`` gives the reconstructed deck springs (rule R-AB,
    ``data/model_springs.csv``); ``'ear_outer'`` the pair next to them along
    each ear's end edge.  ``abutments`` keeps both ears, the leading one
    (theta < 30 deg), the trailing one or none.
    """
    off = 10000 if side == "outboard" else 0
    if o.abutment_nodes == "ear_end":
        sp_ = deck.pad_deck(side).springs
        ab = sp_[(sp_["role"] == "abutment") & (sp_["dof"] == "UX")]
        lead = [n for n in ab["pad_node"].to_numpy() if n - off < 1000]
        trail = [n for n in ab["pad_node"].to_numpy() if n - off >= 1000]
    else:
        lead_b, trail_b = ABUTMENT_NODES[o.abutment_nodes]
        lead, trail = [n + off for n in lead_b], [n + off for n in trail_b]
    keep = {"both": lead + trail, "leading": lead, "trailing": trail, "none": []}[o.abutments]
    return np.asarray(sorted(keep), np.int64)


def _repaired_disc_node(disc_node, steps):
    """Disc node now at the angular row of ``disc_node`` after rotating the disc by ``steps`` x 6 deg."""
    k, rest = divmod(np.asarray(disc_node) - 20010, 100)
    return 20010 + 100 * ((k - steps) % 60) + rest


def _component_of(node_ids) -> np.ndarray:
    """Component name of each ANSYS node id (disc >= 20000, outboard 10000-19999, inboard < 10000)."""
    n = np.asarray(node_ids)
    return np.where(n >= 20000, "disc", np.where(n >= 10000, "outboard", "inboard"))


def _split(labels_node) -> dict:
    """DOF indices of each component from the node label of every DOF."""
    comp = _component_of(labels_node)
    return {c: np.flatnonzero(comp == c) for c in COMPONENTS}


@dataclass
class _Structure:
    """The full structure: mesh, free-DOF system, K_s, M and the interface pairs.

    ``dofs`` are the free-set DOFs (disc-y or -1, disc-z, pad-y, pad-z) of each
    pair, ``labels`` the (node, dof) of every free DOF, ``comp`` the DOF
    indices of each component; ``T`` (None: identity) and ``cache`` (bases)
    make it one of the two spaces a :class:`CoupledModel` works in.
    """

    mesh: Mesh
    system: object
    pairs: pd.DataFrame
    dofs: np.ndarray
    K: sp.csr_matrix
    M: sp.csr_matrix
    labels: tuple
    comp: dict
    T: object = None
    added: pd.DataFrame = field(default_factory=lambda: pd.DataFrame(columns=["component", "node", "dof"]))
    cache: dict = field(default_factory=dict)


def _frames(mesh, disc, o):
    frames = cylindrical_frames(mesh, disc.node_ids)
    if o.pad_friction_frame == "tangential":
        frames.update(cylindrical_frames(mesh, np.concatenate(
            [deck.friction_face_nodes(s) for s in _SIDES])))
    return frames


def _pair_table(steps) -> pd.DataFrame:
    rows = []
    for side in _SIDES:
        p = deck.interface_pairs(side)[["disc_node", "pad_node"]].copy()
        p.insert(0, "side", side)
        p["disc_node"] = _repaired_disc_node(p["disc_node"].to_numpy(), steps)
        rows.append(p.reset_index())
    return pd.concat(rows, ignore_index=True)


def _pair_dofs(system, pairs, disc_inplane) -> np.ndarray:
    disc, pad = pairs["disc_node"].to_numpy(), pairs["pad_node"].to_numpy()
    dy = system.index(disc, "uy") if disc_inplane else np.full(len(pairs), -1)
    return np.stack([dy, system.index(disc, "uz"), system.index(pad, "uy"),
                     system.index(pad, "uz")], axis=1).astype(np.int64)


@lru_cache(maxsize=8)
def _structure(key) -> _Structure:
    """The full structure for :meth:`CoupledOptions.full_key` ``key`` (cached)."""
    o = CoupledOptions(**dict(zip(_FULL_FIELDS, key)))
    f = rigid_pad_factor(o.rigid_pads)
    pads = []
    for side in _SIDES:
        mats = deck.pad_deck(side).materials
        pads.append(pad_mesh(side, E_backplate_pa=f * mats.loc[2, "E_pa"],
                             E_friction_pa=f * mats.loc[3, "E_pa"], node_reading=o.pad_nodes))
    disc = _disc_part(o)
    mesh = _merge([disc] + pads)
    _add_springs(mesh, o)
    asm = assemble(mesh, frames=_frames(mesh, disc, o))
    r = np.hypot(disc.coords[:, 0], disc.coords[:, 1])
    fixed = [(disc.node_ids[np.isclose(r, r.min())], ("ux", "uy", "uz"))]
    if not o.disc_inplane:
        fixed.append((disc.node_ids, ("ux", "uy", "rz")))
    system = asm.constrain(fixed)
    pairs = _pair_table(int(round(o.slot_rotation_deg / _DISC_SEG_DEG)))
    node, dof = system.parent.dofs.labels()
    labels = (node[system.free], dof[system.free])
    return _Structure(mesh, system, pairs, _pair_dofs(system, pairs, o.disc_inplane),
                      system.K, system.M, labels, _split(labels[0]))


# ----------------------------------------------------------------------------- reduction
@dataclass
class _Reduced:
    """Guyan superelements of the disc and the two pads on their masters (§4.2.2, §7.2).

    Attributes
    ----------
    full : _Structure
    masters : ndarray of int
        Full free-set index of each reduced DOF (component by component, ascending).
    T : sparse (n_full, n_red)
        u = T u_m (block-diagonal over the components; identity rows at the masters).
    K, M : sparse (n_red, n_red)
        ``K_hat = T^T K_s T``, ``M_hat = T^T M T`` (eqs 4.7, 4.11).
    dofs, labels, comp, added, cache
        As :class:`_Structure`, in reduced coordinates; ``added``: masters
        beyond the deck's.
    """

    full: _Structure
    masters: np.ndarray
    T: sp.csr_matrix
    K: sp.csr_matrix
    M: sp.csr_matrix
    dofs: np.ndarray
    labels: tuple
    comp: dict
    added: pd.DataFrame
    cache: dict = field(default_factory=dict)


def _deck_masters(st: _Structure) -> np.ndarray:
    """Free-set indices of the deck's master DOFs (M commands of SUBDISC, SUBPAD1, SUBPAD2)."""
    if "deck_masters" not in st.cache:
        md = pd.concat([deck.disc_deck().master_dofs]
                       + [deck.pad_deck(s).master_dofs for s in _SIDES])
        md = md[np.isin(md["node"], st.mesh.node_ids)]   # 1115, 1148 (+10000): no element
        idx = [st.system.index(g["node"].to_numpy(), d.lower()) for d, g in md.groupby("dof")]
        st.cache["deck_masters"] = np.unique(np.concatenate(idx))
    return st.cache["deck_masters"]


def _required_masters(st: _Structure, active) -> np.ndarray:
    """Free-set DOFs the STABILITY deck's elements act on: loaded interface pairs, abutments."""
    d = st.dofs[np.asarray(active, bool)]
    req = [d[d >= 0]]
    for b in st.mesh.blocks:
        if b.name and b.name.startswith("abutment_"):
            req.append(st.system.index(b.conn.ravel(), b.options["dof"]))
    return np.unique(np.concatenate(req))


def _guyan_block(st: _Structure, dofs, chosen):
    """Guyan reduction (T, K_hat, M_hat) of one component onto the ``chosen`` DOFs in it."""
    loc = np.flatnonzero(np.isin(dofs, chosen))
    K, M = st.K[dofs][:, dofs], st.M[dofs][:, dofs]
    if loc.size == dofs.size:
        return dofs, sp.identity(dofs.size, format="coo"), K.tocsr(), M.tocsr()
    g = guyan(K, M, loc)
    return dofs[g.masters], sp.coo_matrix(g.T), sp.csr_matrix(g.K), sp.csr_matrix(g.M)


def _added_table(st: _Structure, extra) -> pd.DataFrame:
    node, dof = st.labels[0][extra], st.labels[1][extra]
    return pd.DataFrame({"component": _component_of(node), "node": node.astype(np.int64),
                         "dof": dof})


@lru_cache(maxsize=8)
def _reduction(key, masters, extra) -> _Reduced:
    """Guyan superelements for full-structure ``key``; ``masters`` 'deck' (+ ``extra``) or 'all'."""
    st = _structure(key)
    n = st.K.shape[0]
    extra = np.asarray(extra, np.int64)
    chosen = np.arange(n) if masters == "all" else np.union1d(_deck_masters(st), extra)
    blocks = [_guyan_block(st, st.comp[c], chosen) for c in COMPONENTS]
    sizes = [b[0].size for b in blocks]
    offs = np.concatenate([[0], np.cumsum(sizes)])
    rows = np.concatenate([st.comp[c][b[1].row] for c, b in zip(COMPONENTS, blocks)])
    cols = np.concatenate([o + b[1].col for o, b in zip(offs, blocks)])
    vals = np.concatenate([b[1].data for b in blocks])
    T = sp.csr_matrix((vals, (rows, cols)), shape=(n, offs[-1]))
    mast = np.concatenate([b[0] for b in blocks])
    g2r = np.full(n, -1, np.int64)
    g2r[mast] = np.arange(mast.size)
    dofs = np.where(st.dofs >= 0, g2r[st.dofs], -1)
    labels = (st.labels[0][mast], st.labels[1][mast])
    comp = {c: np.arange(offs[i], offs[i + 1]) for i, c in enumerate(COMPONENTS)}
    return _Reduced(st, mast, T, sp.block_diag([b[2] for b in blocks], format="csr"),
                    sp.block_diag([b[3] for b in blocks], format="csr"), dofs, labels, comp,
                    _added_table(st, extra))


def _space(st: _Structure, o: CoupledOptions, active):
    """The structure the model works in: the full one or its reduction (cached)."""
    if o.components == "full":
        return st
    extra = () if o.masters == "all" else tuple(
        np.setdiff1d(_required_masters(st, active), _deck_masters(st)).tolist())
    return _reduction(o.full_key(), o.masters, extra)


def _component_basis(model, fmax_hz, cutoff_factor, active):
    """Component modes + interface residual-flexibility vectors (see ``CoupledModel.basis``)."""
    if not (np.isfinite(fmax_hz) and fmax_hz > 0 and cutoff_factor >= 1):
        raise ValueError("need fmax_hz > 0 and cutoff_factor >= 1")
    L = interface_loads(model.n_dof, pairs=model.interface_dofs[active])
    o = model.options
    stiff = o.ks > 0 and o.abutment_stiffness > 0 and o.abutments != "none"
    return component_basis(model.K_struct, model.M, cutoff_factor * fmax_hz, L,
                           components=list(model.component_dofs().values()),
                           static_shift_hz=0.0 if stiff else 0.05 * fmax_hz,
                           static_tol=_STATIC_TOL)
# ----------------------------------------------------------------------------- model
def _pairs_with_forces(st: _Structure, o: CoupledOptions) -> pd.DataFrame:
    forces = pd.concat([interface_forces(s, o.distribution) for s in _SIDES])
    pairs = st.pairs.copy()
    pairs["force_n"] = forces.loc[pairs["pad_node"]].to_numpy()
    pairs["k_n_per_m"] = pairs["force_n"].to_numpy() / o.ftot * o.kc
    return pairs


class CoupledModel:
    r"""The coupled disc + two pads system at one parameter set (full or Guyan-reduced).

    Attributes
    ----------
    options : CoupledOptions
    mesh : Mesh
        Disc, both pads and springs (ANSYS node numbers; deck z placement,
        see :func:`squeal.io.deck.z_layout`).
    system : squeal.fe.assembly.Constrained
        Free-DOF partition of the *full* structure (for the reduced model the
        eigenvectors are mapped to it by :meth:`expand`; use :meth:`index`,
        :meth:`nodal_field`, :meth:`dof_labels` for the model's own DOFs).
    pairs : DataFrame
        ``side, pair, disc_node, pad_node, force_n, k_n_per_m`` for the 106 elements.
    interface_dofs : ndarray (106, 4)
        Model DOFs (disc-y or -1, disc-z, pad-y, pad-z) of each pair; in the
        reduced model -1 also marks a slave DOF of a pair without contact force.
    K_struct, M : sparse (n, n)
        Structure stiffness (symmetric) and mass: the full matrices, or the
        superelements ``K_hat = T^T K_s T``, ``M_hat = T^T M T`` (eqs 4.7, 4.11).
    K_normal_unit, K_friction_unit : sparse (n, n)
        Interface parts at K_c = 1 N/m (with the distribution) and mu = 1.
    reduction : object or None
        The Guyan reduction (``masters``: full free-set index of each DOF,
        ``T``); None for the full model.
    added_masters : DataFrame
        ``component, node, dof`` of masters added to the deck's (loaded
        interface DOFs without a deck master, e.g. node 4824 for
        ``distribution='uniform'``); empty for the full model.
    """

    def __init__(self, options: CoupledOptions):
        self.options = options.validate()
        st = _structure(options.full_key())
        self.mesh, self.system = st.mesh, st.system
        self.pairs = _pairs_with_forces(st, options)
        unit = self.pairs["force_n"].to_numpy() / options.ftot
        self._st = _space(st, options, unit > 0)
        self.K_struct, self.M = self._st.K, self._st.M
        self.interface_dofs = self._st.dofs
        n, side = self.K_struct.shape[0], self.pairs["side"].to_numpy()
        self.K_normal_unit = assemble_interface(self.interface_dofs, unit, 0.0, side, n,
                                                part="normal")
        self.K_friction_unit = assemble_interface(self.interface_dofs, unit, 1.0, side, n,
                                                  part="friction")

    def __repr__(self):
        o = self.options
        return (f"CoupledModel(components={o.components!r}, n_dof={self.n_dof}, "
                f"kc={o.kc / 1e6:g} MN/m, ks={o.ks / 1e6:g} MN/m, mu={o.mu:g}, distribution="
                f"{o.distribution if isinstance(o.distribution, str) else 'custom'})")

    @property
    def n_dof(self) -> int:
        """Number of DOFs of the model (the reduced ones for ``components='reduced'``)."""
        return self.K_struct.shape[0]

    @property
    def reduction(self):
        """The Guyan reduction (None for the full model)."""
        return None if self.options.components == "full" else self._st

    @property
    def added_masters(self) -> pd.DataFrame:
        """Masters added beyond the deck's (a copy)."""
        return self._st.added.copy()

    def with_(self, **changes) -> "CoupledModel":
        """A model with some options changed (the structure is shared when it can be)."""
        return CoupledModel(replace(self.options, **changes))

    def stiffness(self, kc=None, mu=None) -> sp.csr_matrix:
        """``K_s + kc (K_n + mu K_mu)`` (defaults: the model's kc and mu)."""
        kc = self.options.kc if kc is None else _nonneg("kc", kc)
        mu = self.options.mu if mu is None else float(mu)
        if not 0 <= mu < 1:
            raise ValueError(f"mu must lie in [0, 1), got {mu!r}")
        return (self.K_struct + kc * (self.K_normal_unit + mu * self.K_friction_unit)).tocsr()

    @property
    def K(self) -> sp.csr_matrix:
        """Coupled (unsymmetric) stiffness at the model's kc and mu."""
        return self.stiffness()

    def family(self, param="kc") -> LinearFamily:
        """``K(p) = K0 + p K1`` for a sweep of ``'kc'`` (N/m, mu fixed) or ``'mu'`` (kc fixed)."""
        o = self.options
        if param == "kc":
            return LinearFamily(self.K_struct, self.K_normal_unit + o.mu * self.K_friction_unit,
                                self.M)
        if param == "mu":
            return LinearFamily(self.K_struct + o.kc * self.K_normal_unit,
                                o.kc * self.K_friction_unit, self.M)
        raise ValueError(f"param must be 'kc' or 'mu', got {param!r}")

    def basis(self, fmax_hz=11000.0, cutoff_factor=3.0):
        """Projection basis (cached; independent of kc and mu).

        Component modes -- the real modes of the disc and of each pad on its
        springs (``K_s`` is block-diagonal over the three components; for the
        reduced model the modes of the superelements) up to
        ``cutoff_factor * fmax_hz`` -- plus the residual-flexibility vectors
        ``[K_s^-1 - Phi Lambda^-1 Phi^T] L`` of the two force patterns of every
        loaded interface pair (normal ``e_z1 - e_z2``, friction ``e_y1 - e_y2``;
        they span every force the interface elements can apply,
        :func:`squeal.solve.projection.interface_loads`), M-orthonormalised
        (:class:`squeal.solve.projection.ModalBasis`).  Pairs with zero contact force
        (``k_i = 0`` for every K_c) are left out, so the basis depends on which
        pairs are in contact but not on kc, mu or the force values.
        Default cutoff 3 x 11 kHz: projected eigenvalues within 0.1 1/s of the
        direct ones over the Ch 7 sweep (``tests/test_coupled.py``).
        """
        active = self.pairs["force_n"].to_numpy() > 0
        key = ("basis", float(fmax_hz), float(cutoff_factor), active.tobytes())
        if key not in self._st.cache:
            self._st.cache[key] = _component_basis(self, fmax_hz, cutoff_factor, active)
        return self._st.cache[key]

    def reduced_family(self, param="kc", fmax_hz=11000.0, cutoff_factor=3.0) -> LinearFamily:
        """:meth:`family` projected once on :meth:`basis` (small dense matrices)."""
        return self.basis(fmax_hz, cutoff_factor).reduce_family(self.family(param))

    def complex_modes(self, fmin_hz=2000.0, fmax_hz=11000.0, method="direct", *, kc=None,
                      mu=None, cutoff_factor=3.0, **kwargs):
        """Complex modes in the band, as :func:`squeal.solve.cea.complex_modes`.

        ``method='direct'``: sparse shift-invert on the model's own matrices
        (also for the 794-DOF reduced model, whose superelement blocks are
        dense: 0.1 s against 0.5 s for dense LAPACK, ``benchmarks/bench_coupled.py``);
        ``'projected'``: the cached :meth:`basis` (eigenvectors expanded to
        the model's DOFs).  Returns ``(s, V)``: ``s = sigma + j omega``
        (1/s, rad/s), ``V`` (n_dof, m) in the model's DOFs (:meth:`expand`
        maps reduced ones to every FE DOF).
        """
        K = self.stiffness(kc, mu)
        if method == "projected":
            kwargs.setdefault("basis", self.basis(max(fmax_hz, 11000.0), cutoff_factor))
        return complex_modes(K, self.M, None, fmin_hz, fmax_hz, method, **kwargs)

    # ------------------------------------------------------------------ lookups
    def expand(self, V) -> np.ndarray:
        """Full free-set vectors of model vectors: ``u = T u_m`` (eq 4.5, F_s = 0), identity if full."""
        V = np.asarray(V)
        if V.shape[0] != self.n_dof:
            raise ValueError(f"V must have {self.n_dof} rows (model DOFs), got {V.shape[0]}")
        return V if self._st.T is None else self._st.T @ V

    def index(self, node_ids, dof) -> np.ndarray:
        """Model DOF indices of ``dof`` ('ux'..'rz', nodal axes) at ANSYS ``node_ids``.

        Raises ``ValueError`` for a fixed DOF or, in the reduced model, a slave DOF.
        """
        full = self.system.index(node_ids, dof)
        if self._st.T is None:
            return full
        g2r = np.full(self.system.K.shape[0], -1, np.int64)
        g2r[self._st.masters] = np.arange(self.n_dof)
        out = g2r[full]
        if np.any(out < 0):
            bad = np.atleast_1d(node_ids)[np.atleast_1d(out) < 0]
            raise ValueError(f"{dof} at nodes {bad[:5].tolist()} is not a master DOF of the "
                             "reduced model (components='reduced'); see dof_labels()")
        return out

    def dof_labels(self):
        """(ANSYS node id, DOF name) of every model DOF, as two arrays."""
        return self._st.labels[0].copy(), self._st.labels[1].copy()

    def nodal_field(self, V, frame="global") -> np.ndarray:
        """Per-node field (n_nodes, 6[, m]) of model vectors, expanded (NaN where absent)."""
        return self.system.nodal_field(self.expand(V), frame)

    def component_nodes(self) -> dict:
        """ANSYS node ids of ``'disc'``, ``'inboard'``, ``'outboard'`` (all mesh nodes)."""
        ids = self.mesh.node_ids
        comp = _component_of(ids)
        return {c: ids[comp == c] for c in COMPONENTS}

    def component_dofs(self) -> dict:
        """Model DOF indices of each component."""
        return {c: v.copy() for c, v in self._st.comp.items()}


def coupled_model(kc=350e6, ks=24e6, mu=0.4, **options) -> CoupledModel:
    """The thesis's coupled pad–disc system (Ch 7 baseline) or a variant of it.

    Parameters
    ----------
    kc : float
        Total contact stiffness K_c, N/m (deck KC = 350 MN/m; Ch 7 sweeps 50-600).
    ks : float
        Support stiffness K_s, N/m (24 MN/m baseline, §7.2).
    mu : float
        Friction coefficient, 0 <= mu < 1 (0.4, §7.2).
    **options
        ``components`` ('full': every FE DOF; 'reduced': the Guyan
        superelements on the deck masters, as run, §7.2), ``masters``
        ('deck', or 'all' = every DOF a master, reduced only),
        ``support_mode`` ('total': each pad's springs sum to ks, the primary
        reading; 'per_node': each deck spring ks/20, outboard total 1.5 ks),
        ``abutment_stiffness`` (N/m per node and direction, 1.2 MN/m),
        ``abutments`` ('both', 'leading', 'trailing', 'none'),
        ``abutment_nodes`` ('ear_end': the reconstructed deck nodes 1, 2 /
        1040, 1042, primary; 'ear_outer': 2, 3 / 1042, 1044, a variant),
        ``pad_nodes`` (pad node reading: 'primary' = node 838 at 57 deg,
        'literal' = 60 deg as printed, 'mirror' = also 842, 1042, 1048 on the
        mirror pattern; :func:`squeal.thesis.components.pad_mesh` ``node_reading``),
        ``distribution`` ('thesis', 'uniform', 'trailing', 'ch5' or forces by
        pad node), ``ftot`` (N, 1734.9), ``rigid_pads`` (bool or modulus
        factor), ``disc_E_pa``, ``disc_rho``, ``slots`` (0 or a divisor of 60),
        ``slot_depth_m`` (5.5 mm, §8.8), ``slot_rotation_deg`` (multiple of 6),
        ``pad_friction_frame`` ('literal', 'tangential'), ``disc_inplane``
        (bool, full model only).

    Returns
    -------
    CoupledModel

    Raises
    ------
    ValueError
        For a negative stiffness, mu outside [0, 1), an unknown option or
        option value, ``disc_inplane=True`` with ``components='reduced'``.

    Examples
    --------
    >>> m = coupled_model(components="reduced")
    >>> m.n_dof
    794
    >>> s, V = m.complex_modes(2000.0, 11000.0)
    """
    bad = sorted(set(options) - set(CoupledOptions.__dataclass_fields__))
    if bad:
        raise ValueError(f"unknown option(s) {bad}; valid: {sorted(CoupledOptions.__dataclass_fields__)}")
    return CoupledModel(CoupledOptions(kc=kc, ks=ks, mu=mu, **options))
