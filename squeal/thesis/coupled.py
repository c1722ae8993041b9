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

Two forms of the structure (option ``form``, :mod:`squeal.thesis.forms`)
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

Mesh refinement (``disc_refine`` = q, ``pad_refine`` = p; 1 = the deck's mesh, bit-identical)
    Disc: q x 60 segments and each deck ring split into q rings of its own
    thickness (:func:`squeal.thesis.components.refined_disc_mesh`; q <= 8).
    Pads: every brick split p x p x p on its own trilinear map, so volume and
    mass are kept (:func:`squeal.fe.refine.refine_hex8`; p <= 2: the deck's
    non-convex brick at node 19 folds at p = 3).  New pad nodes are numbered
    from 100000 (inboard) / 200000 (outboard).  The nodal forces of the
    distribution, the support springs and the abutment springs are mapped
    to the refined faces by tributary area (nodal pressure F_i / A_i,
    interpolated bilinearly, integrated with the refined tributary areas,
    :func:`squeal.fe.refine.map_face_quantity`): each pad's total force, so
    its total K_c, its total K_s and each ear's abutment stiffness are kept.
    Disc points (``disc_points``): ``'deck'`` keeps the deck's node-to-node
    MATRIX27 pairs (the deck's disc node (k, j) is refined node (q k, q j));
    ``'beneath'`` pairs every friction-face node with the disc point beneath
    it, whose displacement is the bilinear interpolation of the disc shell
    (:mod:`squeal.brake.interface`; the force goes to the same four nodes by
    the same weights) -- needed when the pads are refined (default then).
    Reduced form on a refined mesh: a node is a master in a DOF iff every
    deck node with weight at it (the corners of the deck vertex, edge or face
    it lies on) is a master in that DOF, so the disc keeps UZ at r >= 78.5 mm
    and the pads their back-face UZ, ear UX/UY and friction-face UY/UZ on
    every new node of those faces; loaded interface DOFs without a master are
    added as before.

All quantities SI (N/m, Pa, kg/m^3); Hz only for band limits.
"""

from __future__ import annotations

from dataclasses import InitVar, dataclass, field, replace
from functools import lru_cache

import numpy as np
import pandas as pd
import scipy.sparse as sp

from squeal.brake.interface import interface_operators, locate_in_quads, unit_interface_matrices
from squeal.brake.model import BrakeModel
from squeal.fe.assembly import assemble, cylindrical_frames
from squeal.fe.elements.interface import assemble_interface
from squeal.fe.mesh import Mesh
from squeal.fe.refine import check_refine, map_face_quantity, refine_hex8
from squeal.io import checks, deck
from squeal.solve.modal import guyan
from squeal.thesis.components import pad_mesh
from squeal.thesis.forms import check_form, form_from_alias
from squeal.thesis.pad_contact import ch5_force_distribution
from squeal.thesis.slotted import SEGMENT_DEG, check_slots, slotted_disc_mesh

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
    "build_structure",
    "clear_caches",
    "ABUTMENT_NODES",
]



@lru_cache(maxsize=1)
def _par():
    """The STABILITY deck parameters (read on first use, not at import)."""
    return deck.stability_parameters()


def clear_caches(structures: bool = True) -> None:
    """Empty the caches of the coupled model: reductions and (``structures``) full structures.

    Models built afterwards rebuild what was cleared; models that exist keep
    theirs.  ``structures=False`` keeps the full structures and the deck
    parameters (e.g. to time the Guyan reduction alone).

    Examples
    --------
    >>> clear_caches()
    """
    _reduction.cache_clear()
    if structures:
        _structure.cache_clear()
        _par.cache_clear()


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
_MASTERS = ("deck", "all")
_SUPPORT_MODES = ("total", "per_node")
_PAD_NODES = ("primary", "literal", "mirror")
#: Abutment spring nodes per ear (base numbers; +10000 outboard): the reconstruction R-AB
#: (``'ear_end'``: the two extreme-theta nodes of each ear) and the next pair along the
#: ear's end edge (``'ear_outer'``), a reading variant (Appendix II line 4534, §8.4).
ABUTMENT_NODES = {"ear_end": ((1, 2), (1040, 1042)), "ear_outer": ((2, 3), (1042, 1044))}
#: Factor on both pad moduli for ``rigid_pads=True`` (lowest flexible pad mode ~ 80 kHz).
_RIGID_FACTOR = 1e3
#: Options that define the full structure (K_s, M) -- the key of :func:`_structure`.
_FULL_FIELDS = ("ks", "support_mode", "abutment_stiffness", "abutments", "rigid_pads",
                "disc_E_pa", "disc_rho", "slots", "slot_depth_m", "slot_rotation_deg",
                "pad_friction_frame", "disc_inplane", "pad_nodes", "abutment_nodes",
                "disc_refine", "pad_refine", "disc_points")
#: Largest refinement factors: disc (node numbering 20010 + 100 k + 2 j holds 41 radial
#: stations, 480 segments), thesis pads (the deck's brick at node 19 / 1119 / 18 is not convex
#: in plane: its 3 x 3 x 3 sub-bricks fold, det J < 0).
MAX_DISC_REFINE, MAX_PAD_REFINE = 8, 2
_DISC_POINTS = ("deck", "beneath")


def _nonneg(name, v, allow_zero=True):
    return checks.real(name, v, 0.0, lo_open=not allow_zero)


def _choice(name, value, valid):
    checks.choice(name, value, valid)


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
    return checks.real("rigid_pads (a bool or a modulus factor >= 1)", rigid_pads, 1.0)


@dataclass(frozen=True)
class CoupledOptions:
    """Every parameter of the coupled model (SI units); see :func:`coupled_model`.

    ``components`` ('full' or 'reduced', the Guyan superelements of §7.2) and
    ``masters`` ('deck' or 'all', reduced model only) choose the form of the
    structure (module docstring).  ``support_mode='total'`` (default, the
    primary reading of §7.2 / §7.3.2): each pad's support springs sum to
    ``ks`` (inboard 20 springs of ks/20, outboard 30 of ks/30);
    ``'per_node'`` (labelled variant): every spring ks/20, outboard total 1.5 ks.
    ``allow_extreme=True`` accepts values outside the plausible ranges of
    :data:`squeal.io.checks.QUANTITIES` (e.g. a K_c below 1 MN/m, a 'rigid'
    disc of 120 TPa); it changes no result.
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
    form: str = None                    # 'reduced' (None): the as-run substructured model (§7.2)
    masters: str = "deck"
    disc_refine: int = 1                # q: q x the 60 segments and q x the 5 rings
    pad_refine: int = 1                 # p: each brick split p x p x p
    disc_points: str = None             # 'deck' (p = 1) / 'beneath' (needed for p > 1)
    allow_extreme: bool = False         # accept implausible values (squeal.io.checks.QUANTITIES)
    components: InitVar[str] = None     # deprecated name of ``form`` (FutureWarning)

    def __post_init__(self, components=None):
        object.__setattr__(self, "form", form_from_alias(self.form, components, stacklevel=4))
        for name, key in _DECK_DEFAULTS.items():
            if getattr(self, name) is None:
                object.__setattr__(self, name, float(_par()[key]))
        if self.disc_points is None:
            object.__setattr__(self, "disc_points", "deck" if self.pad_refine == 1 else "beneath")

    def full_key(self):
        """The options that define the full structure's K_s and M (key of the structure cache)."""
        return tuple(rigid_pad_factor(self.rigid_pads) if f == "rigid_pads" else getattr(self, f)
                     for f in _FULL_FIELDS)

    def structural_key(self):
        """The options that change K_s or M (not kc, mu, distribution, ftot)."""
        return self.full_key() + (self.form, self.masters)

    def validate(self):
        """Check every option; returns ``self``, raises naming the bad one.

        ``TypeError`` for a wrong type (a string or None for a number), ``ValueError``
        for a value out of range or implausible (unless ``allow_extreme``).
        """
        ax = dict(allow_extreme=checks.flag("allow_extreme", self.allow_extreme))
        checks.quantity("contact_stiffness", "kc (total contact stiffness, N/m)", self.kc, **ax)
        checks.quantity("spring_stiffness", "ks (support stiffness, N/m)", self.ks, **ax)
        checks.quantity("spring_stiffness", "abutment_stiffness (N/m per node and direction)",
                        self.abutment_stiffness, **ax)
        checks.quantity("force", "ftot (total force of eq 3.3, N)", self.ftot, **ax)
        checks.quantity("friction", "mu (friction coefficient)", self.mu)
        checks.flag("disc_inplane", self.disc_inplane)
        _choice("support_mode", self.support_mode, _SUPPORT_MODES)
        _choice("abutments", self.abutments, _ABUTMENTS)
        _choice("pad_friction_frame", self.pad_friction_frame, ("literal", "tangential"))
        _choice("pad_nodes", self.pad_nodes, _PAD_NODES)
        _choice("abutment_nodes", self.abutment_nodes, tuple(ABUTMENT_NODES))
        if isinstance(self.distribution, str) and self.distribution not in DISTRIBUTIONS:
            raise ValueError(f"distribution must be one of {DISTRIBUTIONS} or forces by pad "
                             f"node, got {self.distribution!r}")
        if not isinstance(self.distribution, (str, pd.Series, dict)):
            raise TypeError(f"distribution must be one of {DISTRIBUTIONS} or forces by pad node "
                            f"(a pandas Series or a dict of them), got {self.distribution!r}")
        rigid_pad_factor(self.rigid_pads)
        checks.quantity("modulus", "disc_E_pa", self.disc_E_pa, optional=True, **ax)
        checks.quantity("density", "disc_rho", self.disc_rho, optional=True, **ax)
        self._validate_slots()
        self._validate_form()
        self._validate_refine()
        return self

    def _validate_refine(self):
        check_refine("disc_refine", self.disc_refine, MAX_DISC_REFINE)
        check_refine("pad_refine", self.pad_refine, MAX_PAD_REFINE)
        _choice("disc_points", self.disc_points, _DISC_POINTS)
        if self.pad_refine > 1 and self.disc_points == "deck":
            raise ValueError("disc_points='deck' (the deck's node-to-node pairs) needs "
                             "pad_refine=1: the new friction-face nodes have no deck partner; "
                             "use disc_points='beneath'")

    def _validate_slots(self):
        check_slots(self.slots, self.slot_depth_m, self.slot_rotation_deg)

    def _validate_form(self):
        check_form(self.form)
        _choice("masters", self.masters, _MASTERS)
        if self.form == "full" and self.masters != "deck":
            raise ValueError(f"masters={self.masters!r} needs form='reduced' "
                             "(the full model has no masters)")
        if self.form == "reduced" and self.disc_inplane:
            raise ValueError("disc_inplane=True needs form='full': the SUBDISC masters "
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
#: First id of the nodes a pad refinement adds (inboard, outboard): above every deck number.
_NEW_PAD_IDS = {"inboard": 100000, "outboard": 200000}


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


def _back_face(side) -> np.ndarray:
    nodes = deck.pad_deck(side).nodes
    return nodes.index[(nodes["layer"] == "back_face") & nodes["in_elements"]].to_numpy()


def _on_refined(pads, side, nodes, k):
    """Spring nodes and stiffnesses on the refined pad (back-face tributary map, total kept)."""
    coarse, ref, _ = pads[side]
    if ref is None:
        return np.asarray(nodes, np.int64), np.broadcast_to(float(k), (len(nodes),)) \
            if np.ndim(k) == 0 else np.asarray(k, float)
    vals = pd.Series(np.broadcast_to(np.asarray(k, float), (len(nodes),)), index=nodes)
    ids, kk, _ = map_face_quantity(coarse, ref, _back_face(side), vals)
    keep = kk > 0
    return ids[keep], kk[keep]


def _add_springs(mesh, o: CoupledOptions, pads):
    """Support springs (UZ) and abutment springs (UX, UY) to ground, in the pad nodal axes.

    On a refined pad (``pad_refine > 1``) each set of springs is spread over the
    refined back-face nodes by :func:`squeal.fe.refine.map_face_quantity`
    (tributary areas), which keeps each pad's total support stiffness and each
    ear's total abutment stiffness.
    """
    for side in _SIDES:
        sp_ = deck.pad_deck(side).springs
        sup = sp_[sp_["role"].str.startswith("support")]
        k_each = _support_each(o, len(sup))
        if k_each > 0:
            nodes, k = _on_refined(pads, side, sup["pad_node"].to_numpy(), k_each)
            k = k_each if pads[side][1] is None else k
            mesh.add_block("spring_ground", nodes, name=f"support_{side}", dof="uz", k=k)
        nodes = _abutment_nodes(side, o)
        if o.abutment_stiffness > 0 and len(nodes):
            nodes, k = _on_refined(pads, side, nodes, o.abutment_stiffness)
            k = o.abutment_stiffness if pads[side][1] is None else k
            for dof in ("ux", "uy"):
                mesh.add_block("spring_ground", nodes, name=f"abutment_{side}_{dof}",
                               dof=dof, k=k)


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


def _repaired_disc_node(disc_node, steps, q=1):
    """Disc node now at the angular row of deck node ``disc_node`` after rotating the disc.

    ``steps`` x 6 deg rotation; on a disc refined ``q`` times the deck node
    (segment k, station j) is refined node (q k, q j).
    """
    k, rest = divmod(np.asarray(disc_node) - 20010, 100)
    return 20010 + 100 * ((q * (k - steps)) % (60 * q)) + q * rest


def _component_of(node_ids) -> np.ndarray:
    """Component of each node id (disc, inboard, outboard), by number range.

    Disc 20000-99999; inboard < 10000 or 100000-199999 (refined pad); outboard
    10000-19999 or >= 200000.
    """
    n = np.asarray(node_ids)
    disc = (n >= 20000) & (n < _NEW_PAD_IDS["inboard"])
    out = ((n >= 10000) & (n < 20000)) | (n >= _NEW_PAD_IDS["outboard"])
    return np.where(disc, "disc", np.where(out, "outboard", "inboard"))


def _split(labels_node) -> dict:
    """DOF indices of each component from the node label of every DOF."""
    comp = _component_of(labels_node)
    return {c: np.flatnonzero(comp == c) for c in COMPONENTS}


@dataclass
class _Structure:
    """The full structure: mesh, free-DOF system, K_s, M and the interface pairs.

    ``dofs`` are the free-set DOFs (disc-y or -1, disc-z, pad-y, pad-z) of each
    pair (node-to-node pairs; with ``disc_points='beneath'`` the disc columns
    are -1 and ``G`` holds the interface operators), ``labels`` the (node, dof)
    of every free DOF, ``comp`` the DOF indices of each component; ``T``
    (None: identity) and ``cache`` (bases) make it one of the two spaces a
    :class:`CoupledModel` works in.  ``G = (G_y, G_z)``: sparse (n_pairs, n)
    relative tangential / normal displacement (disc point minus pad node) of
    each pair, or None for node-to-node pairs.  ``refinements``: side or
    ``'disc'`` -> (parent mesh, :class:`squeal.fe.refine.Refinement` or None).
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
    G: object = None
    refinements: dict = field(default_factory=dict)


def _face_nodes(side, pads) -> np.ndarray:
    """Friction-face nodes of a pad (refined: every node on the deck's face), ascending."""
    face = deck.friction_face_nodes(side)
    ref = pads[side][1]
    return face if ref is None else np.sort(ref.inherit(face))


def _frames(mesh, disc, o, pads):
    frames = cylindrical_frames(mesh, disc.node_ids)
    if o.pad_friction_frame == "tangential":
        frames.update(cylindrical_frames(mesh, np.concatenate(
            [_face_nodes(s, pads) for s in _SIDES])))
    return frames


def _pair_table(steps, q=1) -> pd.DataFrame:
    rows = []
    for side in _SIDES:
        p = deck.interface_pairs(side)[["disc_node", "pad_node"]].copy()
        p.insert(0, "side", side)
        p["disc_node"] = _repaired_disc_node(p["disc_node"].to_numpy(), steps, q)
        rows.append(p.reset_index())
    return pd.concat(rows, ignore_index=True)


def _pair_dofs(system, pairs, disc_inplane) -> np.ndarray:
    disc, pad = pairs["disc_node"].to_numpy(), pairs["pad_node"].to_numpy()
    dy = system.index(disc, "uy") if disc_inplane else np.full(len(pairs), -1)
    return np.stack([dy, system.index(disc, "uz"), system.index(pad, "uy"),
                     system.index(pad, "uz")], axis=1).astype(np.int64)


def _beneath_pairs(disc, o, pads):
    """Pairs of every friction-face node with the disc point beneath it (:mod:`squeal.brake.interface`)."""
    rows = []
    blk = disc.blocks[0]
    quad_xy = disc.coords_of(blk.conn)[:, :, :2]
    for side in _SIDES:
        face = _face_nodes(side, pads)
        q, w = locate_in_quads(quad_xy, pads[side][2].coords_of(face)[:, :2])
        nodes = blk.conn[q]
        rows.append(pd.DataFrame({"side": side, "pair": np.arange(1, face.size + 1),
                                  "disc_node": nodes[np.arange(face.size), w.argmax(1)],
                                  "pad_node": face, "_nodes": list(nodes), "_w": list(w)}))
    return pd.concat(rows, ignore_index=True)


def _pads(o: CoupledOptions):
    """Side -> (deck pad mesh, Refinement or None, the pad mesh used)."""
    f = rigid_pad_factor(o.rigid_pads)
    out = {}
    for side in _SIDES:
        mats = deck.pad_deck(side).materials
        m = pad_mesh(side, E_backplate_pa=f * mats.loc[2, "E_pa"],
                     E_friction_pa=f * mats.loc[3, "E_pa"], node_reading=o.pad_nodes)
        ref = None if o.pad_refine == 1 else refine_hex8(m, o.pad_refine, _NEW_PAD_IDS[side])
        out[side] = (m, ref, m if ref is None else ref.mesh)
    return out


@lru_cache(maxsize=8)
def _structure(key) -> _Structure:
    """The full structure for :meth:`CoupledOptions.full_key` ``key`` (cached)."""
    return build_structure(CoupledOptions(**dict(zip(_FULL_FIELDS, key))))


def build_structure(options: CoupledOptions, disc=None):
    """The full structure (mesh, free DOFs, K_s, M, interface pairs) of ``options``; not cached.

    Parameters
    ----------
    options : CoupledOptions
        Only the fields of the full structure are used (not kc, mu,
        distribution, ftot, form, masters).
    disc : (Mesh, Refinement or None), optional
        The disc part to use instead of
        :func:`squeal.thesis.slotted.slotted_disc_mesh` of the options (a
        verification seam: e.g. a slot pattern built another way); it must
        have the deck's node numbering.

    Returns
    -------
    object
        The structure; pass it to :class:`CoupledModel` (``structure=``).

    Examples
    --------
    >>> st = build_structure(CoupledOptions())
    >>> CoupledModel(CoupledOptions(), structure=st).n_dof
    794
    """
    o = options
    pads = _pads(o)
    if disc is None:
        disc = slotted_disc_mesh(o.slots, o.slot_depth_m, o.slot_rotation_deg,
                                 disc_refine=o.disc_refine, E_pa=o.disc_E_pa, rho=o.disc_rho)
    disc, disc_ref = disc
    mesh = _merge([disc] + [pads[s][2] for s in _SIDES])
    _add_springs(mesh, o, pads)
    asm = assemble(mesh, frames=_frames(mesh, disc, o, pads))
    r = np.hypot(disc.coords[:, 0], disc.coords[:, 1])
    fixed = [(disc.node_ids[np.isclose(r, r.min())], ("ux", "uy", "uz"))]
    if not o.disc_inplane:
        fixed.append((disc.node_ids, ("ux", "uy", "rz")))
    system = asm.constrain(fixed)
    node, dof = system.parent.dofs.labels()
    labels = (node[system.free], dof[system.free])
    refs = {"disc": (None, disc_ref), **{s: pads[s][:2] for s in _SIDES}}
    if o.disc_points == "deck":
        pairs = _pair_table(int(round(o.slot_rotation_deg / SEGMENT_DEG)), o.disc_refine)
        dofs = _pair_dofs(system, pairs, o.disc_inplane)
        dofs.flags.writeable = False     # shared by every model on this structure
        return _Structure(mesh, system, pairs, dofs, system.K, system.M, labels,
                          _split(labels[0]), refinements=refs)
    pairs = _beneath_pairs(disc, o, pads)
    G = interface_operators(system, pairs["pad_node"].to_numpy(), np.stack(pairs["_nodes"]),
                            np.stack(pairs["_w"]), o.disc_inplane)
    dofs = np.stack([np.full(len(pairs), -1), np.full(len(pairs), -1),
                     system.index(pairs["pad_node"].to_numpy(), "uy"),
                     system.index(pairs["pad_node"].to_numpy(), "uz")], 1).astype(np.int64)
    dofs.flags.writeable = False         # shared by every model on this structure
    return _Structure(mesh, system, pairs.drop(columns=["_nodes", "_w"]), dofs, system.K,
                      system.M, labels, _split(labels[0]), G=G, refinements=refs)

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
    G: object = None


def _deck_masters(st: _Structure) -> np.ndarray:
    """Free-set indices of the deck's master DOFs (M commands of SUBDISC, SUBPAD1, SUBPAD2).

    On a refined component a node is a master in a DOF iff every deck node
    with weight at it (the corners of the deck vertex / edge / face it lies on,
    :meth:`squeal.fe.refine.Refinement.inherit`) is: the refined disc's masters
    are UZ at r >= 78.5 mm, the refined pads' the back-face UZ, the ears' UX /
    UY and the friction-face UY / UZ on every new node of those faces.
    """
    if "deck_masters" not in st.cache:
        parts = {"disc": deck.disc_deck().master_dofs,
                 **{s: deck.pad_deck(s).master_dofs for s in _SIDES}}
        idx = []
        for comp, md in parts.items():
            ref = st.refinements.get(comp, (None, None))[1]
            for d, g in md.groupby("dof"):
                nodes = g["node"].to_numpy()
                nodes = nodes[np.isin(nodes, st.mesh.node_ids if ref is None else ref.parent_ids)]
                if ref is not None:                      # 1115, 1148 (+10000): no element
                    nodes = ref.inherit(nodes)
                idx.append(st.system.index(nodes, d.lower()))
        st.cache["deck_masters"] = np.unique(np.concatenate(idx))
    return st.cache["deck_masters"]


def _required_masters(st: _Structure, active) -> np.ndarray:
    """Free-set DOFs the STABILITY deck's elements act on: loaded interface pairs, abutments."""
    d = st.dofs[np.asarray(active, bool)]
    req = [d[d >= 0]]
    if st.G is not None:
        req += [np.unique(g[np.asarray(active, bool)].indices) for g in st.G]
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
    return _reduce(_structure(key), masters, extra)


def _reduce(st: _Structure, masters, extra) -> _Reduced:
    """Guyan superelements of ``st``; ``masters`` 'deck' (+ ``extra``) or 'all'."""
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
    dofs.flags.writeable = False
    labels = (st.labels[0][mast], st.labels[1][mast])
    comp = {c: np.arange(offs[i], offs[i + 1]) for i, c in enumerate(COMPONENTS)}
    red = _Reduced(st, mast, T, sp.block_diag([b[2] for b in blocks], format="csr"),
                   sp.block_diag([b[3] for b in blocks], format="csr"), dofs, labels, comp,
                   _added_table(st, extra))
    if st.G is not None:                 # the interface acts on masters only (required masters)
        red.G = tuple(g[:, mast].tocsr() for g in st.G)
    return red


def _space(st: _Structure, o: CoupledOptions, active, cached=True):
    """The structure the model works in: the full one or its reduction (cached if ``cached``)."""
    if o.form == "full":
        return st
    extra = () if o.masters == "all" else tuple(
        np.setdiff1d(_required_masters(st, active), _deck_masters(st)).tolist())
    if not cached:
        return _reduce(st, o.masters, extra)
    return _reduction(o.full_key(), o.masters, extra)


# ----------------------------------------------------------------------------- model
def _side_forces(st: _Structure, side, distribution) -> pd.Series:
    """Nodal forces of one pad's friction face; mapped to the refined face (total kept)."""
    F = interface_forces(side, distribution)
    coarse, ref = st.refinements.get(side, (None, None))
    if ref is None:
        return F
    ids, v, _ = map_face_quantity(coarse, ref, deck.friction_face_nodes(side), F)
    return pd.Series(v, index=pd.Index(ids, name="node"), name="force_n")


def _pairs_with_forces(st: _Structure, o: CoupledOptions) -> pd.DataFrame:
    forces = pd.concat([_side_forces(st, s, o.distribution) for s in _SIDES])
    pairs = st.pairs.copy()
    pairs["force_n"] = forces.loc[pairs["pad_node"]].to_numpy()
    pairs["k_n_per_m"] = pairs["force_n"].to_numpy() / o.ftot * o.kc
    return pairs


class CoupledModel(BrakeModel):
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

    def __init__(self, options: CoupledOptions, structure=None):
        self.options = options.validate()
        st = _structure(options.full_key()) if structure is None else structure
        self.mesh, self.system = st.mesh, st.system
        self.pairs = _pairs_with_forces(st, options)
        unit = self.pairs["force_n"].to_numpy() / options.ftot
        self._st = _space(st, options, unit > 0, cached=structure is None)
        self.K_struct, self.M = self._st.K, self._st.M
        self.interface_dofs = self._st.dofs
        n, side = self.K_struct.shape[0], self.pairs["side"].to_numpy()
        self.interface_operators = self._st.G
        if self._st.G is None:
            self.K_normal_unit = assemble_interface(self.interface_dofs, unit, 0.0, side, n,
                                                    part="normal")
            self.K_friction_unit = assemble_interface(self.interface_dofs, unit, 1.0, side, n,
                                                      part="friction")
        else:
            self.K_normal_unit, self.K_friction_unit = unit_interface_matrices(self._st.G, unit,
                                                                               side)

    def grounded(self) -> bool:
        """Supports and abutments hold both pads (else the basis uses a static shift)."""
        o = self.options
        return o.ks > 0 and o.abutment_stiffness > 0 and o.abutments != "none"

    def __repr__(self):
        o = self.options
        return (f"CoupledModel(form={o.form!r}, n_dof={self.n_dof}, "
                f"kc={o.kc / 1e6:g} MN/m, ks={o.ks / 1e6:g} MN/m, mu={o.mu:g}, distribution="
                f"{o.distribution if isinstance(o.distribution, str) else 'custom'})")

    @property
    def reduction(self):
        """The Guyan reduction (None for the full model)."""
        return None if self.options.form == "full" else self._st

    @property
    def added_masters(self) -> pd.DataFrame:
        """Masters added beyond the deck's (a copy)."""
        return self._st.added.copy()

    def with_(self, **changes) -> "CoupledModel":
        """A model with some options changed (the structure is shared when it can be)."""
        if "components" in changes:
            changes["form"] = form_from_alias(changes.get("form"), changes.pop("components"),
                                              given=True)
        return CoupledModel(replace(self.options, **changes))

    def component_nodes(self) -> dict:
        """ANSYS node ids of ``'disc'``, ``'inboard'``, ``'outboard'`` (all mesh nodes)."""
        ids = self.mesh.node_ids
        comp = _component_of(ids)
        return {c: ids[comp == c] for c in COMPONENTS}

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
        (bool, full model only), ``disc_refine`` (1-8: q x the segments and
        rings), ``pad_refine`` (1-2: bricks split p x p x p), ``disc_points``
        ('deck' node-to-node pairs, default for pad_refine=1; 'beneath' the
        interpolated disc point under each pad node; module docstring).

    Returns
    -------
    CoupledModel

    Raises
    ------
    TypeError
        For a string, None or bool where a number is expected (None for
        ``kc``, ``ks``, ``mu`` too: omit them for the defaults), a non-string
        option value.
    ValueError
        For NaN / inf, a negative stiffness, mu outside [0, 1), an unknown
        option or option value, ``disc_inplane=True`` with
        ``form='reduced'``, or an implausible value (K_c below 1 MN/m,
        probably MN/m given as N/m; see :data:`squeal.io.checks.QUANTITIES`)
        unless ``allow_extreme=True``.

    Examples
    --------
    >>> m = coupled_model(form="reduced")
    >>> m.n_dof
    794
    >>> s, V = m.complex_modes(2000.0, 11000.0)
    """
    bad = sorted(set(options) - set(CoupledOptions.__dataclass_fields__))
    if bad:
        raise ValueError(f"unknown option(s) {bad}; valid: {sorted(CoupledOptions.__dataclass_fields__)}")
    for name, v in (("kc", kc), ("ks", ks), ("mu", mu)):
        if v is None:          # no default here (in CoupledOptions None means the deck's value)
            checks.real(name, v)
    if "components" in options:
        options["form"] = form_from_alias(options.get("form"), options.pop("components"), given=True)
    if "form" in options:       # None is no default here either
        check_form(options["form"])
    return CoupledModel(CoupledOptions(kc=kc, ks=ks, mu=mu, **options))
