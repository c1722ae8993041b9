"""The thesis's ANSYS model (Appendix II) as data: disc, pads, springs, interface.

The four input decks of the thesis appendix -- SUBDISC (OCR lines 3495-3579),
SUBPAD1 (inboard pad, 3580-3920), SUBPAD2 (outboard pad, 3921-4238) and
STABILITY (4239-4553) -- were transcribed once by ``tools/transcribe_decks.py``
into the CSV tables under ``data/`` (see ``data/transcription_note.md`` for the
command semantics, every OCR fix and every reconstruction).  This module only
reads those tables; it keeps the ANSYS node and element numbers so that the
thesis's references (e.g. pad node 4428, disc node 20520) resolve.

Coordinates are those of the decks: cylindrical CSYS 1 with r in m, theta in
degrees and z in m (axial), plus Cartesian x = r cos(theta), y = r sin(theta).
The pads' z placement in the decks is not physical (the inboard pad overlaps
the disc mid-plane); see :func:`z_layout`.

Pad node readings: the pad outline is mirror-symmetric about theta = 30 deg up
to four printed defects (:func:`unpaired_back_face_nodes`).  The stored tables
read node 838 at 57 deg (copying slip of lines 3659 / 4008 corrected); the
variants ``'literal'`` (838 at the printed 60 deg) and ``'mirror'`` (842, 1042,
1048 on the mirror pattern) are applied by ``pad_deck(side, node_reading)``
from ``data/pad_node_readings.csv`` (:func:`pad_node_readings`,
:func:`reading_moves`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from squeal.io import checks
from squeal.io.data import load_table
from squeal.io.deferred import linear_sum_assignment

__all__ = [
    "DOF_NAMES",
    "SIDES",
    "DeckModel",
    "disc_deck",
    "pad_deck",
    "PAD_NODE_READINGS",
    "pad_node_readings",
    "base_node_numbers",
    "reading_moves",
    "apply_node_reading",
    "PAD_AXIS_DEG",
    "unpaired_back_face_nodes",
    "nodal_forces",
    "interface_pairs",
    "friction_face_nodes",
    "stability_parameters",
    "z_layout",
]

#: Nodal DOF names in their order within a node (the ANSYS labels UX ... ROTZ, lower case).
DOF_NAMES = ("ux", "uy", "uz", "rx", "ry", "rz")

#: Pad sides and the deck that defines each (Appendix II).
SIDES = {"inboard": "SUBPAD1", "outboard": "SUBPAD2"}

#: Readings of the pad node positions (``data/pad_node_readings.csv``): ``'primary'`` =
#: the node tables as stored (node 838 at 57 deg, copying slip of lines 3659 / 4008
#: corrected), ``'literal'`` = 838 at the printed 60 deg, ``'mirror'`` = 842, 1042, 1048
#: moved to the mirror image of their leading-side partners about theta = 30 deg.
PAD_NODE_READINGS = ("primary", "literal", "mirror")

#: Node-number offset of each pad node layer from its base back-face node: NGEN copies
#: +2000 (line 3701), +4000 (3779), +5000 (3849); abutment ground nodes +7000 (4534).
LAYER_OFFSETS = {"back_face": 0, "backplate_top": 2000, "friction_face_layer": 4000,
                 "support_ground": 5000, "abutment_ground": 7000}

#: Node-number offset of each pad (SUBPAD2 = SUBPAD1 + 10000, lines 3953-4032).
SIDE_OFFSETS = {"inboard": 0, "outboard": 10000}

#: Centre-line of the pad (thesis §4.4.1: a 60 deg sector); the outline is mirror-symmetric
#: about it up to the defects listed by :func:`unpaired_back_face_nodes`.
PAD_AXIS_DEG = 30.0


def _check_side(side: str) -> str:
    return SIDES[checks.choice("side", side, sorted(SIDES))]


@dataclass(frozen=True)
class DeckModel:
    """One substructure of the thesis model, read from ``data/``.

    Attributes
    ----------
    name : str
        ANSYS file name of the deck (``SUBDISC``, ``SUBPAD1``, ``SUBPAD2``).
    nodes : pandas.DataFrame
        Index: ANSYS node number. Columns ``r_m``, ``theta_deg``, ``z_m``, ``x_m``,
        ``y_m`` (+ ``layer``, ``in_elements``, ``deck``, ``reconstructed`` for pads).
    elements : pandas.DataFrame
        Index: ANSYS element number. Columns ``ansys_type``, ``mat``, ``real``,
        ``n1``..``n4`` (disc shells) or ``n1``..``n8`` (pad bricks, deck order),
        pads also ``shape`` (hex / wedge) and ``orientation`` (sign of det J).
    materials : pandas.DataFrame
        Index: material id. ``E_pa``, ``rho_kg_m3``, ``nu`` (NaN: not given by the
        deck, ANSYS default ``nu_ansys_default`` = 0.3 applied).
    real_constants : pandas.DataFrame
        Real constant sets of the deck (``real``, ``meaning``, ``value``, ``unit``).
    springs : pandas.DataFrame
        COMBIN14 springs acting on this component: the pad deck's support springs
        and, for pads, the (reconstructed) abutment springs of the STABILITY deck.
    constraints : pandas.DataFrame
        Expanded D commands (``node``, ``dof``, ``value_m``), including the
        abutment ground nodes for pads.
    master_dofs : pandas.DataFrame
        Expanded M commands (``node``, ``dof``).
    nrotat : pandas.Index
        Nodes rotated into the cylindrical nodal system by NROTAT (UX radial,
        UY tangential); all other nodes have global Cartesian nodal axes.
    """

    name: str
    nodes: pd.DataFrame
    elements: pd.DataFrame
    materials: pd.DataFrame
    real_constants: pd.DataFrame
    springs: pd.DataFrame
    constraints: pd.DataFrame
    master_dofs: pd.DataFrame
    nrotat: pd.Index

    @property
    def connectivity(self) -> np.ndarray:
        """Element node numbers in deck order, shape (n_elements, 4 or 8)."""
        cols = [c for c in self.elements.columns if c[0] == "n" and c[1:].isdigit()]
        return self.elements[cols].to_numpy(dtype=np.int64)

    def xyz(self, nodes) -> np.ndarray:
        """Cartesian coordinates (m) of ANSYS ``nodes``, shape (n, 3).

        Raises
        ------
        ValueError
            If any node number is not a node of this deck.
        """
        ids = np.atleast_1d(np.asarray(nodes, dtype=np.int64))
        missing = sorted(set(ids.tolist()) - set(self.nodes.index))
        if missing:
            raise ValueError(f"nodes {missing[:10]} are not nodes of deck {self.name}")
        return self.nodes.loc[ids, ["x_m", "y_m", "z_m"]].to_numpy(dtype=float)


def _check_reading(node_reading: str) -> str:
    return checks.choice("node_reading", node_reading, list(PAD_NODE_READINGS))


def _deck_rows(table: str, deck: str) -> pd.DataFrame:
    t = load_table(table)
    return t[t["deck"] == deck].drop(columns="deck").reset_index(drop=True)


def disc_deck() -> DeckModel:
    """The simplified disc substructure SUBDISC (Appendix II lines 3500-3573).

    360 nodes (6 radial stations 68, 78.5, 89.5, 98.5, 107.5, 120 mm x 60
    segments of 6 deg, node = 20010 + 100 k + 2 j, theta = 6 k deg, all at
    z = 5.255 mm) and 300 STIF63 shells (elements 1001-1300; inner ring real 13 =
    8.3 mm, rubbing surface real 14 = 10.2 mm).  Inner periphery (r = 68 mm)
    fixed in UX, UY, UZ (line 3552); all nodes rotated into CSYS 1 (3553-3554);
    masters UZ on the 300 nodes r >= 78.5 mm (3564-3568).
    """
    nodes = load_table("disc_nodes").set_index("node")
    elements = load_table("disc_elements").set_index("element")
    mats = _deck_rows("model_materials", "SUBDISC").set_index("mat")
    return DeckModel(
        name="SUBDISC",
        nodes=nodes,
        elements=elements,
        materials=mats,
        real_constants=_deck_rows("model_real_constants", "SUBDISC"),
        springs=_deck_rows("model_springs", "SUBDISC"),
        constraints=_deck_rows("model_constraints", "SUBDISC"),
        master_dofs=_deck_rows("model_master_dofs", "SUBDISC"),
        nrotat=pd.Index(_deck_rows("model_nrotat", "SUBDISC")["node"], name="node"),
    )


def pad_deck(side: str, node_reading: str = "primary") -> DeckModel:
    """Pad substructure SUBPAD1 (``'inboard'``, lines 3579-3910) or SUBPAD2 (``'outboard'``, 3920-4230).

    144 STIF45 bricks (80 backplate, MAT 2; 64 friction material, MAT 3; 28 of
    them wedges with repeated nodes) on 397 deck nodes: back face (1-1148),
    backplate top (+2000, z + 4.75 mm), friction layer (+4000, a further 12.5 mm;
    the 53 nodes used by elements form the friction face) and support ground
    nodes (+5000, z -1.75 mm).  The outboard pad is the inboard one with node
    numbers +10000, element numbers +1000 and z mirrored about 30 mm (z' = 60 mm - z).

    ``springs`` holds the support springs (COMBIN14, UZ, 1.2 MN/m each; 20
    inboard incl. one reconstructed, 30 outboard) and the reconstructed abutment
    springs of the STABILITY deck that act on this pad (UX and UY at two nodes per
    ear, 1.2 MN/m each); ``constraints`` the fixed ground nodes of both.

    Parameters
    ----------
    side : {'inboard', 'outboard'}
    node_reading : {'primary', 'literal', 'mirror'}
        Reading of the nodes that break the pad's mirror symmetry
        (:data:`PAD_NODE_READINGS`, :func:`apply_node_reading`); ``'primary'``
        returns the node table as stored.

    Raises
    ------
    ValueError
        If ``side`` is not ``'inboard'`` or ``'outboard'``, or ``node_reading``
        is not one of :data:`PAD_NODE_READINGS`.
    """
    deck = _check_side(side)
    _check_reading(node_reading)
    nodes = load_table(f"pad_{side}_nodes").set_index("node")
    nodes = apply_node_reading(nodes, side, node_reading)
    elements = load_table(f"pad_{side}_elements").set_index("element")
    springs = load_table("model_springs")
    pad_nodes = set(nodes.index)
    springs = springs[(springs["deck"] == deck)
                      | ((springs["deck"] == "STABILITY") & springs["pad_node"].isin(pad_nodes))]
    cons = load_table("model_constraints")
    cons = cons[(cons["deck"] == deck) | ((cons["deck"] == "STABILITY") & cons["node"].isin(pad_nodes))]
    return DeckModel(
        name=deck,
        nodes=nodes,
        elements=elements,
        materials=_deck_rows("model_materials", deck).set_index("mat"),
        real_constants=_deck_rows("model_real_constants", deck),
        springs=springs.reset_index(drop=True),
        constraints=cons.reset_index(drop=True),
        master_dofs=_deck_rows("model_master_dofs", deck),
        nrotat=pd.Index(_deck_rows("model_nrotat", deck)["node"], name="node"),
    )


def pad_node_readings() -> pd.DataFrame:
    """The named alternative readings of pad back-face nodes (``data/pad_node_readings.csv``).

    One row per (``reading``, ``base_node``) override: ``r_m``, ``theta_deg``
    of the reading, ``primary_r_m``, ``primary_theta_deg`` as stored in the
    node tables, the leading-side ``partner_node`` whose mirror image (theta ->
    60 deg - theta, same r) the node should be, ``why`` and ``provenance``.

    * ``literal``: node 838 at the printed theta = 60 deg (SUBPAD1 line 3659,
      SUBPAD2 line 4008) instead of the primary 57 deg (mirror of node 16 at
      3 deg, line 3622; the printed 60 deg is node 848's, line 3657).
    * ``mirror``: 842 at 58.5 deg (printed 57.5, partner 19, line 3663), 1042 at
      r = 112 mm (printed 112.5 mm, partner 2, line 3677), 1048 at 60.33 deg
      (printed 59, partner 5, line 3683).
    """
    return load_table("pad_node_readings")


def base_node_numbers(nodes: pd.DataFrame, side: str) -> pd.Series:
    """Base back-face node (1 ... 1148) of every pad node, by its layer.

    node = base + :data:`SIDE_OFFSETS` [side] + :data:`LAYER_OFFSETS` [layer]:
    the NGEN copies of lines 3701 (+2000), 3779 (+4000), 3849 (+5000), the
    abutment ground nodes (+7000, line 4534) and the outboard pad (+10000).

    Parameters
    ----------
    nodes : pandas.DataFrame
        Pad node table indexed by node number, with a ``layer`` column.
    side : {'inboard', 'outboard'}

    Returns
    -------
    pandas.Series
        Base node number, indexed like ``nodes``.
    """
    _check_side(side)
    off = nodes["layer"].map(LAYER_OFFSETS)
    if off.isna().any():
        raise ValueError(f"unknown pad node layers {sorted(set(nodes['layer'][off.isna()]))}")
    base = nodes.index.to_numpy() - SIDE_OFFSETS[side] - off.to_numpy(dtype=np.int64)
    return pd.Series(base, index=nodes.index, name="base_node")


def reading_moves(side: str, node_reading: str) -> pd.DataFrame:
    """The pad nodes a reading moves, with their stored and their new position.

    Parameters
    ----------
    side : {'inboard', 'outboard'}
    node_reading : {'primary', 'literal', 'mirror'}
        ``'primary'`` moves nothing (empty table).

    Returns
    -------
    pandas.DataFrame
        Index: ANSYS node number (base node and all its copies, see
        :func:`base_node_numbers`). Columns ``base_node``, ``layer``,
        ``primary_r_m``, ``primary_theta_deg`` (stored), ``r_m``,
        ``theta_deg`` (this reading), ``z_m``.

    Raises
    ------
    ValueError
        If ``side`` or ``node_reading`` is not valid.
    """
    _check_side(side)
    _check_reading(node_reading)
    nodes = load_table(f"pad_{side}_nodes").set_index("node")
    base = base_node_numbers(nodes, side)
    table = pad_node_readings()
    over = table[table["reading"] == node_reading].set_index("base_node")
    hit = base.isin(over.index)
    out = pd.DataFrame({"base_node": base[hit], "layer": nodes.loc[hit, "layer"],
                        "primary_r_m": nodes.loc[hit, "r_m"],
                        "primary_theta_deg": nodes.loc[hit, "theta_deg"]})
    out["r_m"] = over.loc[out["base_node"], "r_m"].to_numpy()
    out["theta_deg"] = over.loc[out["base_node"], "theta_deg"].to_numpy()
    out["z_m"] = nodes.loc[hit, "z_m"]
    return out


def apply_node_reading(nodes: pd.DataFrame, side: str, node_reading: str) -> pd.DataFrame:
    """Pad node table with the overrides of ``node_reading`` applied (a copy).

    Every node whose base node (:func:`base_node_numbers`) has an override in
    :func:`pad_node_readings` for this reading gets the override's r and theta;
    x = r cos(theta), y = r sin(theta) are recomputed, z is kept.

    Parameters
    ----------
    nodes : pandas.DataFrame
        Pad node table as stored (``pad_<side>_nodes``), indexed by node.
    side : {'inboard', 'outboard'}
    node_reading : {'primary', 'literal', 'mirror'}

    Raises
    ------
    ValueError
        If ``side`` or ``node_reading`` is not valid.
    """
    _check_side(side)
    _check_reading(node_reading)
    out = nodes.copy()
    if node_reading == "primary":
        return out
    moves = reading_moves(side, node_reading)
    ids = moves.index[moves.index.isin(out.index)]
    r = moves.loc[ids, "r_m"].to_numpy(float)
    th = np.radians(moves.loc[ids, "theta_deg"].to_numpy(float))
    out.loc[ids, "r_m"] = r
    out.loc[ids, "theta_deg"] = moves.loc[ids, "theta_deg"].to_numpy(float)
    out.loc[ids, "x_m"] = r * np.cos(th)
    out.loc[ids, "y_m"] = r * np.sin(th)
    if "provenance" in out.columns:
        out.loc[ids, "provenance"] = out.loc[ids, "provenance"].astype(str) + \
            f"; reading {node_reading!r} (pad_node_readings.csv)"
    return out


def _mirror_paired(r, th, tol_r_m, tol_theta_deg):
    """Mask of the nodes whose mirror image (r, 60 deg - theta) is a node."""
    dr = np.abs(r[:, None] - r[None, :]) < tol_r_m
    dt = np.abs(th[None, :] - (2 * PAD_AXIS_DEG - th[:, None])) < tol_theta_deg
    return (dr & dt).any(axis=1)


def _match_leftovers(r, th, trail, lead):
    """Optimal assignment of unpaired trailing to unpaired leading nodes (in-plane distance)."""
    img = np.radians(2 * PAD_AXIS_DEG - th[trail])
    xi, yi = r[trail] * np.cos(img), r[trail] * np.sin(img)
    tl = np.radians(th[lead])
    xl, yl = r[lead] * np.cos(tl), r[lead] * np.sin(tl)
    dist = np.hypot(xi[:, None] - xl[None, :], yi[:, None] - yl[None, :])
    rows, cols = linear_sum_assignment(dist)
    return rows, cols, dist[rows, cols]


def unpaired_back_face_nodes(side: str, node_reading: str = "primary", tol_r_m: float = 1e-6,
                             tol_theta_deg: float = 1e-6) -> pd.DataFrame:
    """Back-face nodes that are not the mirror image of another about theta = 30 deg.

    Node n is *paired* if a back-face node lies at (r_n, 60 deg - theta_n)
    within ``tol_r_m`` and ``tol_theta_deg`` (centre-line nodes pair with
    themselves).  The unpaired trailing-side nodes (theta > 30 deg) are then
    matched to the unpaired leading-side ones by an optimal assignment on the
    in-plane distance between the trailing node's mirror image and the leading
    node (the nearest node of *all* would be wrong: node 1048's image lies
    0.83 mm from node 10, which is already the partner of 948).  SUBPAD1
    node lines 3604-3699, SUBPAD2 3953-4032.

    Parameters
    ----------
    side : {'inboard', 'outboard'}
    node_reading : {'primary', 'literal', 'mirror'}
        Node positions (:func:`pad_deck`).
    tol_r_m, tol_theta_deg : float
        Pairing tolerances (m, deg).

    Returns
    -------
    pandas.DataFrame
        One row per unpaired trailing-side node (index ``node``): ``partner``
        (leading-side node, -1 if none is left), ``r_m``, ``theta_deg``,
        ``partner_r_m``, ``partner_theta_deg``, ``dtheta_deg`` = theta -
        (60 deg - partner theta), ``dr_m`` = r - partner r, ``distance_m``.
        Unpaired leading-side nodes without a trailing partner get rows with
        ``partner`` -1 as well (index = the leading node).

    Raises
    ------
    ValueError
        If ``side`` or ``node_reading`` is not valid.
    """
    nodes = pad_deck(side, node_reading).nodes
    back = nodes[nodes["layer"] == "back_face"]
    ids = back.index.to_numpy()
    r, th = back["r_m"].to_numpy(float), back["theta_deg"].to_numpy(float)
    free = ~_mirror_paired(r, th, tol_r_m, tol_theta_deg)
    trail = np.flatnonzero(free & (th > PAD_AXIS_DEG))
    lead = np.flatnonzero(free & (th < PAD_AXIS_DEG))
    rows, cols, dist = _match_leftovers(r, th, trail, lead)
    out = []
    for i, j, d in zip(trail[rows], lead[cols], dist):
        out.append(dict(node=ids[i], partner=ids[j], r_m=r[i], theta_deg=th[i], partner_r_m=r[j],
                        partner_theta_deg=th[j], dtheta_deg=th[i] - (2 * PAD_AXIS_DEG - th[j]),
                        dr_m=r[i] - r[j], distance_m=d))
    for i in sorted(set(trail) - set(trail[rows])) + sorted(set(lead) - set(lead[cols])):
        out.append(dict(node=ids[i], partner=-1, r_m=r[i], theta_deg=th[i], partner_r_m=np.nan,
                        partner_theta_deg=np.nan, dtheta_deg=np.nan, dr_m=np.nan, distance_m=np.nan))
    cols_out = ["node", "partner", "r_m", "theta_deg", "partner_r_m", "partner_theta_deg",
                "dtheta_deg", "dr_m", "distance_m"]
    return pd.DataFrame(out, columns=cols_out).set_index("node").sort_index()


def friction_face_nodes(side: str) -> np.ndarray:
    """The 53 friction-face nodes of a pad in ascending ANSYS number (4012 ... 4840, +10000 outboard).

    These are the nodes of the friction-material layer used by elements; the
    STABILITY deck couples each of them to one disc node (lines 4503-4529).
    """
    return nodal_forces(side).index.to_numpy()


def nodal_forces(side: str) -> pd.Series:
    """Contact reaction forces of the STABILITY deck, indexed by pad node (N).

    Inboard: F(201..253), lines 4279-4359 (piston load, mu = 0.4, 10 bar; F(241..253)
    = 0 by the comment at 4359); outboard: F(301..353), lines 4363-4443 (paw load).
    The index F(200+i) / F(300+i) belongs to the i-th friction-face node in
    ascending number (rule R-IF of the transcription note).  Sums: 1727.03 N
    inboard, 1735.10 N outboard, against FTOT = 1734.9 N (line 4259).

    Raises
    ------
    ValueError
        If ``side`` is not ``'inboard'`` or ``'outboard'``.
    """
    _check_side(side)
    t = load_table("pad_nodal_forces")
    t = t[t["side"] == side]
    s = pd.Series(t["force_n"].to_numpy(float), index=pd.Index(t["pad_node"].to_numpy(), name="node"),
                  name="force_n")
    return s


def interface_pairs(side: str) -> pd.DataFrame:
    """MATRIX27 interface elements of one pad (STABILITY deck, lines 4503-4529).

    Columns: ``element`` (ANSYS number), ``real`` (200+i / 300+i), ``disc_node``,
    ``pad_node``, coordinates of both, ``offset_xy_m``, master flags and
    ``reconstructed`` (all but the printed endpoints E,20014,4012 / E,21020,4840).
    Index: pair number i = 1..53 (same order as :func:`nodal_forces`).

    Raises
    ------
    ValueError
        If ``side`` is not ``'inboard'`` or ``'outboard'``.
    """
    _check_side(side)
    t = load_table("interface_pairs")
    t = t[t["side"] == side].drop(columns="side").sort_values("pad_node").reset_index(drop=True)
    t.index = pd.RangeIndex(1, len(t) + 1, name="pair")
    return t


def stability_parameters() -> pd.Series:
    """Numeric parameters of the STABILITY deck (KC, FTOT, KA, MU, MODOPT band ...), by name.

    Text-valued entries (ANTYPE, MODOPT method, element-type KEYOPTs) are in
    ``data/stability_deck_parameters.csv``.
    """
    t = load_table("stability_deck_parameters").set_index("parameter")
    return t["value"].dropna()


def z_layout() -> dict[str, float]:
    """Axial (z) levels of the deck model, in m, read from the node tables.

    Keys: ``disc_midplane``, ``inboard_back``, ``inboard_friction_face``,
    ``outboard_back``, ``outboard_friction_face``.  The inboard friction face
    (17.25 mm) lies above the disc mid-plane (5.255 mm): the decks do not place
    the pads physically (the interface elements and matrices do not depend on
    it); shift the pads for plots.
    """
    disc = load_table("disc_nodes")
    zd = disc["z_m"].unique()
    if len(zd) != 1:
        raise ValueError("disc nodes are not coplanar in the data tables")
    out = {"disc_midplane": float(zd[0])}
    for side in SIDES:
        n = load_table(f"pad_{side}_nodes")
        face = n[(n["layer"] == "friction_face_layer") & n["in_elements"]]["z_m"].unique()
        back = n[n["layer"] == "back_face"]["z_m"].unique()
        if len(face) != 1 or len(back) != 1:
            raise ValueError(f"{side} pad faces are not planar in the data tables")
        out[f"{side}_back"] = float(back[0])
        out[f"{side}_friction_face"] = float(face[0])
    return out
