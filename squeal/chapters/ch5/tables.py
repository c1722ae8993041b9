"""Chapter 5 replication: the thesis-versus-replication tables of the pad contact analysis.

Each ``*_table`` function recomputes one group of published Chapter 5 numbers
with :func:`squeal.thesis.pad_contact.thesis_pad_contact` and returns a
:class:`squeal.validation.table.ComparisonTable`; the other functions give the
supporting statistics (force summaries, node-by-node comparison with the
Appendix II forces, the specific reaction force of Fig 5.8, model variants).
The notebook ``book/ch5_contact.ipynb`` prints the tables and
``tests/test_contact_tables.py`` asserts their statuses.  Published values are
read from ``data/ch5_published.csv``.

Statistics (thesis §5.4)
------------------------
*Nodes in contact*: nodes carrying a positive normal force (the exact solution
has no grazing nodes: the smallest force in contact is >= 0.1 N and the
smallest open gap >= 2.5 nm in every case of the chapter).
*Standard deviation* (Table 5.1, Fig 5.11): **population** standard deviation
(divisor n = 53) over all friction-face nodes, zeros included.  The thesis
does not define it; of the definitions tried on its own Appendix II forces
(the mu = 0.4, both-abutment run whose maximum, 109.5 N, is the Table 5.1
value) the population one comes closest to the printed 33.902 N (34.028 N;
sample 34.354 N, contact nodes only 32.490 N, see :func:`std_definitions`).
*Centre of force*: the force-weighted centroid of the nodal positions in the
disc plane, reported as (r, theta).  *Leading-edge shift*: the drop of its
angle from mu = 0 to mu = 0.4 (the thesis's mu = 0 distributions are
symmetric about the 30 deg centre line, §5.4.1, so its shift is 30 deg minus
the angle of the Appendix II forces).  By moment equilibrium about in-plane
axes in the back face, ``P (c_N - c_L) = -h F_t`` (c_N, c_L: centres of the
contact and applied forces, h the pad thickness, F_t the friction resultant):
the shift is set by statics, not by the mesh (:func:`implied_moment_arm`).
*Trailing-edge lift*: the gap opened at the trailing-edge nodes (theta > 54 deg).

Tolerances
----------
The kinds of ``data/tolerances.csv`` (:func:`squeal.validation.tolerances`,
where each is justified): ``contact_force``, ``contact_std``,
``contact_shift`` (5 %), ``mirror_asymmetry`` (5 % of the peak force),
``abutment_diff_pp`` (1 point), ``count`` (any count off by one or more
differs: nodes near the edge of the contact patch are threshold quantities,
and a count that differs is reported as differing, with that reason),
``nodewise_rms`` / ``nodewise_correlation`` (what a 5 % rms difference of the
thesis's largest force allows), ``equilibrium``, ``printed_sum`` (the Appendix
II sums: the half-units of their printed digits), ``claim`` (``yes=1`` rows).
"""

from __future__ import annotations

from functools import lru_cache, partial

import numpy as np
import pandas as pd

from squeal.io import deck
from squeal.io.data import load_table, read_csv
from squeal.thesis import pad_contact as ct
from squeal.thesis.pad_contact import ThesisPadContact, ch5_force_distribution
from squeal.thesis.pad_contact import pad_contact_cached as solve
from squeal.thesis.pad_contact_variants import pad_contact_variant
from squeal.validation.published import published_value
from squeal.validation.table import ComparisonTable, Row, compare, row
from squeal.validation.tolerances import round_sig

__all__ = [
    "MODULI_PA",
    "PRESSURES_BAR",
    "solve",
    "ch5_force_distribution",
    "thesis_forces",
    "face_coordinates",
    "force_std",
    "std_definitions",
    "centre_of_force",
    "mirror_asymmetry",
    "implied_moment_arm",
    "summary",
    "summary_frame",
    "trailing_edge_gaps",
    "nodewise",
    "nodewise_stats",
    "outer_arc_nodes",
    "specific_reaction_force",
    "pressure_sweep",
    "column_stiffness",
    "variants_frame",
    "penalty_convergence",
    "friction_table",
    "nodewise_table",
    "pressure_table",
    "abutment_table",
    "modulus_table",
    "all_tables",
]

#: friction material moduli of §5.4.4 (18.75 %, 50 %, 100 %, 125 % of 8 GPa)
MODULI_PA = (1.5e9, 4.0e9, 8.0e9, 10.0e9)
#: line pressures of §5.4.2 (1 to 10 bar in 1 bar steps)
PRESSURES_BAR = tuple(float(p) for p in range(1, 11))
_YES = "yes=1"


# --------------------------------------------------------------------------- data and solves
_pub = partial(published_value, 5)


def thesis_forces(side: str) -> pd.Series:
    """The thesis's nodal forces (Appendix II, mu = 0.4, 10 bar, both abutments), N, by node."""
    return deck.nodal_forces(side)


@lru_cache(maxsize=2)
def _face(side: str) -> pd.DataFrame:
    d = deck.pad_deck(side)
    face = deck.friction_face_nodes(side)
    t = d.nodes.loc[face, ["r_m", "theta_deg", "x_m", "y_m"]].copy()
    t.index.name = "node"
    return t


def face_coordinates(side: str) -> pd.DataFrame:
    """Friction-face nodes of a pad: ``r_m``, ``theta_deg``, ``x_m``, ``y_m`` by ANSYS node."""
    return _face(side).copy()


def _as_series(forces) -> pd.Series:
    return forces.normal_forces if isinstance(forces, ThesisPadContact) else forces


def _side_of(forces: pd.Series) -> str:
    return "inboard" if int(forces.index[0]) < 10000 else "outboard"


def force_std(forces) -> float:
    """Population standard deviation of the nodal forces over all face nodes (zeros included), N."""
    return float(np.std(_as_series(forces).to_numpy(float), ddof=0))


def std_definitions(side: str = "inboard") -> pd.DataFrame:
    """Standard deviation of the Appendix II forces under candidate definitions (vs Table 5.1)."""
    f = thesis_forces(side).to_numpy(float)
    nz = f[f > 0]
    target, _ = _pub("t51_std_both")
    rows = [
        ("population, all 53 nodes (used)", np.std(f, ddof=0)),
        ("sample, all 53 nodes", np.std(f, ddof=1)),
        ("population, nodes in contact", np.std(nz, ddof=0)),
        ("sample, nodes in contact", np.std(nz, ddof=1)),
    ]
    out = pd.DataFrame(rows, columns=["definition", "std_n"])
    out["vs_table_5_1_pct"] = 100 * (out["std_n"] / target - 1)
    return out


def centre_of_force(forces, side: str | None = None) -> tuple[float, float]:
    """Centre of the nodal forces in the disc plane: (r in m, theta in deg)."""
    f = _as_series(forces)
    c = _face(side or _side_of(f)).loc[f.index]
    w = f.to_numpy(float)
    x = float(np.dot(w, c["x_m"])) / w.sum()
    y = float(np.dot(w, c["y_m"])) / w.sum()
    return float(np.hypot(x, y)), float(np.degrees(np.arctan2(y, x)))


def mirror_asymmetry(forces, side: str | None = None) -> tuple[float, int]:
    """Largest |F_i - F_i'| over nodes i with a mirror node i' about theta = 30 deg, / max F.

    Mirror pairs have the same radius and theta' = 60 deg - theta; a face node
    without one is skipped (with the deck's node 838 read at 57 deg, as its
    mirror partner 16 implies, every friction-face node has one).  Returns the
    fraction and the node where it occurs.
    """
    f = _as_series(forces)
    c = _face(side or _side_of(f)).loc[f.index]
    key = {(round(r * 1e5), round(t, 6)): n for n, r, t in zip(c.index, c["r_m"], c["theta_deg"])}
    worst, node = 0.0, int(f.index[0])
    for n, r, t in zip(c.index, c["r_m"], c["theta_deg"]):
        m = key.get((round(r * 1e5), round(60.0 - t, 6)))
        if m is not None and abs(f[n] - f[m]) > worst:
            worst, node = float(abs(f[n] - f[m])), int(n)
    return worst / float(f.max()), node


def _load_centre(side: str) -> np.ndarray:
    return deck.pad_deck(side).xyz(ct.load_nodes(side))[:, :2].mean(axis=0)


def _thickness(side: str) -> float:
    z = deck.z_layout()
    return abs(z[f"{side}_friction_face"] - z[f"{side}_back"])


def implied_moment_arm(forces, mu: float = 0.4, side: str | None = None) -> dict:
    """Friction moment arm implied by a force distribution, from moment equilibrium.

    About in-plane axes through the back face, where the piston/paw loads and
    the (in-plane) abutment reactions act, the contact forces N_i and the
    friction forces mu N_i e_theta at the friction face (a height h above it)
    balance the applied load: ``P (c_N - c_L) = -h F_t`` with
    ``F_t = mu sum N_i e_theta,i``, ``P = sum N_i`` and c_L the centre of the
    load nodes of our reconstruction.  Returns the least-squares h and the part
    of the shift perpendicular to F_t (zero for an exact solution of our model),
    and, read the other way, the load centre ``c_N + h F_t / P`` that the
    forces imply with the model's thickness h.

    Returns
    -------
    dict
        ``h_m`` (implied arm), ``h_model_m`` (pad thickness), ``perpendicular_m``
        (shift component normal to F_t), ``shift_m`` (|c_N - c_L|),
        ``load_centre_r_m`` (ours), ``inferred_load_centre_r_m`` and
        ``inferred_load_centre_theta_deg`` (implied by the forces).
    """
    f = _as_series(forces)
    side = side or _side_of(f)
    c = _face(side).loc[f.index]
    N = f.to_numpy(float)
    P = N.sum()
    th = np.radians(c["theta_deg"].to_numpy())
    Ft = mu * np.array([np.dot(N, -np.sin(th)), np.dot(N, np.cos(th))])
    cN = np.array([np.dot(N, c["x_m"]), np.dot(N, c["y_m"])]) / P
    d = cN - _load_centre(side)
    e = Ft / np.linalg.norm(Ft)
    h = -float(np.dot(d, e)) * P / float(np.linalg.norm(Ft))
    perp = float(d[0] * e[1] - d[1] * e[0])
    cl = _load_centre(side)
    cl_inf = cN + _thickness(side) * Ft / P
    return {"h_m": h, "h_model_m": _thickness(side), "perpendicular_m": abs(perp),
            "shift_m": float(np.linalg.norm(d)),
            "load_centre_r_m": float(np.hypot(*cl)),
            "inferred_load_centre_r_m": float(np.hypot(*cl_inf)),
            "inferred_load_centre_theta_deg": float(np.degrees(np.arctan2(cl_inf[1], cl_inf[0])))}


def trailing_edge_gaps(result: ThesisPadContact) -> pd.Series:
    """Gap (m) opened between each friction-face node and the disc face (0 in contact)."""
    return pd.Series(np.maximum(result.result.gaps, 0.0), index=result.normal_forces.index, name="gap_m")


def summary(forces, side: str | None = None) -> dict:
    """Statistics of one nodal force distribution (ours: a result or Series; the thesis's: a Series).

    Keys: ``n_contact``, ``max_n``, ``std_n`` (population), ``sum_n``,
    ``centre_r_m``, ``centre_theta_deg``, ``leading_n`` (sum over theta < 6 deg),
    ``trailing_n`` (sum over theta > 54 deg), ``trailing_in_contact``, and for a
    result also ``trailing_lift_m`` (smallest gap over the trailing-edge nodes).
    """
    f = _as_series(forces)
    side = side or _side_of(f)
    th = _face(side).loc[f.index, "theta_deg"]
    lead, _ = _pub("leading_edge_deg")
    trail, _ = _pub("trailing_edge_deg")
    r, t = centre_of_force(f, side)
    out = {
        "n_contact": int((f > 0).sum()),
        "max_n": float(f.max()),
        "std_n": force_std(f),
        "sum_n": float(f.sum()),
        "centre_r_m": r,
        "centre_theta_deg": t,
        "leading_n": float(f[th < lead].sum()),
        "trailing_n": float(f[th > trail].sum()),
        "trailing_in_contact": int((f[th > trail] > 0).sum()),
    }
    if isinstance(forces, ThesisPadContact):
        g = trailing_edge_gaps(forces)
        out["trailing_lift_m"] = float(g[th > trail].min())
    return out


def summary_frame() -> pd.DataFrame:
    """:func:`summary` of the Appendix II forces and of ours (mu = 0, 0.4) for both pads."""
    rows = []
    for side in deck.SIDES:
        rows.append({"side": side, "case": "thesis (App. II), mu = 0.4", **summary(thesis_forces(side), side)})
        for mu in (0.0, 0.4):
            rows.append({"side": side, "case": f"ours, mu = {mu:g}", **summary(solve(side, mu))})
    return pd.DataFrame(rows)


# --------------------------------------------------------------------------- node by node
def nodewise(side: str, mu: float = 0.4) -> pd.DataFrame:
    """Per-node table: coordinates, the thesis's force, ours, difference (N)."""
    t = face_coordinates(side)[["r_m", "theta_deg"]]
    t["thesis_n"] = thesis_forces(side)
    t["ours_n"] = solve(side, mu).normal_forces
    t["diff_n"] = t["ours_n"] - t["thesis_n"]
    return t


def nodewise_stats(side: str, mu: float = 0.4) -> dict:
    """Correlation, rms and largest difference of ours vs the Appendix II forces; contact-set agreement."""
    t = nodewise(side, mu)
    a, b = t["thesis_n"].to_numpy(), t["ours_n"].to_numpy()
    return {
        "correlation": float(np.corrcoef(a, b)[0, 1]),
        "rms_diff_n": float(np.sqrt(np.mean((b - a) ** 2))),
        "max_abs_diff_n": float(np.abs(b - a).max()),
        "contact_both": int(((a > 0) & (b > 0)).sum()),
        "contact_only_thesis": int(((a > 0) & ~(b > 0)).sum()),
        "contact_only_ours": int((~(a > 0) & (b > 0)).sum()),
    }


# --------------------------------------------------------------------------- Fig 5.8
def outer_arc_nodes(side: str = "inboard") -> np.ndarray:
    """Friction-face nodes on the outermost arc (r >= 116 mm), in increasing theta."""
    c = _face(side)
    arc = c[c["r_m"] >= 0.116 - 1e-9].sort_values("theta_deg")
    return arc.index.to_numpy()


def specific_reaction_force(forces, side: str | None = None) -> pd.DataFrame:
    """Specific reaction force along the outer arc (§5.4.2, Fig 5.8).

    Between neighbouring outer-arc nodes i, i+1: ``q = (F_i + F_{i+1}) / 2 / d``
    with d their distance (N/m).  Columns ``theta_mid_deg``, ``s_mid_m`` (arc
    position from the first node), ``distance_m``, ``specific_n_per_m``; the
    area under q(s), ``sum q d``, is the trapezoidal total on the arc.
    """
    f = _as_series(forces)
    side = side or _side_of(f)
    nodes = outer_arc_nodes(side)
    c = _face(side).loc[nodes]
    xy = c[["x_m", "y_m"]].to_numpy()
    d = np.linalg.norm(np.diff(xy, axis=0), axis=1)
    F = f.loc[nodes].to_numpy(float)
    s = np.concatenate([[0.0], np.cumsum(d)])
    th = c["theta_deg"].to_numpy()
    return pd.DataFrame({
        "theta_mid_deg": 0.5 * (th[1:] + th[:-1]),
        "s_mid_m": 0.5 * (s[1:] + s[:-1]),
        "distance_m": d,
        "specific_n_per_m": 0.5 * (F[1:] + F[:-1]) / d,
    })


def pressure_sweep(mu: float, side: str = "inboard", pressures=PRESSURES_BAR) -> pd.DataFrame:
    """Nodal forces (N) for each line pressure (bar): index node, one column per pressure."""
    return pd.DataFrame({float(p): solve(side, mu, float(p)).normal_forces for p in pressures})


# --------------------------------------------------------------------------- variants
def column_stiffness(friction_modulus_pa: float = 8e9) -> float:
    """Axial stiffness of the friction-material column under one face node, N/m.

    ``E A0 / (n t)`` with the nominal area A0 = 3212 mm^2 (Appendix I), n = 53
    face nodes and t = 12.5 mm (deck): the scale for a gap-element stiffness.
    """
    a0 = float(load_table("ch6_interface")["nominal_area_mm2"].iloc[0]) * 1e-6
    n, _ = _pub("n_face_nodes")
    nodes = load_table("pad_inboard_nodes")
    z = {k: float(nodes.loc[nodes["layer"] == k, "z_m"].iloc[0]) for k in ("backplate_top", "friction_face_layer")}
    t = z["friction_face_layer"] - z["backplate_top"]
    return float(friction_modulus_pa * a0 / (n * t))


def _stats_row(label: str, r: ThesisPadContact) -> dict:
    s = summary(r)
    a = thesis_forces(r.side)
    f = r.normal_forces
    return {
        "side": r.side, "mu": r.mu, "variant": label, "n_contact": s["n_contact"],
        "max_n": s["max_n"], "std_n": s["std_n"], "centre_theta_deg": s["centre_theta_deg"],
        "correlation": float(np.corrcoef(a, f)[0, 1]) if r.mu == 0.4 else np.nan,
        "rms_diff_n": float(np.sqrt(np.mean((f - a) ** 2))) if r.mu == 0.4 else np.nan,
    }


def variants_frame(sides=("inboard", "outboard"), mus=(0.0, 0.4)) -> pd.DataFrame:
    """The faithful model beside labelled variants (see :mod:`squeal.thesis.pad_contact_variants`).

    Variants: nu = 0.3 (the decks' ANSYS default); plain trilinear bricks
    (ABAQUS C3D8-like); gap elements of 10 and 100 column stiffnesses
    (:func:`column_stiffness`), the second with a 10 um initial gap; ears held
    through the backplate thickness.  Correlation and rms are against the
    Appendix II forces (mu = 0.4 rows only).
    """
    k0 = column_stiffness()
    rows = []
    for side in sides:
        for mu in mus:
            rows.append(_stats_row("faithful", solve(side, mu)))
            rows.append(_stats_row("nu = 0.3", pad_contact_variant(side, mu, nu=0.3)))
            rows.append(_stats_row("plain trilinear bricks", pad_contact_variant(side, mu, extra_shapes=None)))
            rows.append(_stats_row("gap elements, k = 10 k0", pad_contact_variant(side, mu, penalty=10 * k0)))
            rows.append(_stats_row("gap elements, k = 100 k0, gap 10 um",
                                   pad_contact_variant(side, mu, penalty=100 * k0, gap=10e-6)))
            rows.append(_stats_row("ears held through thickness",
                                   pad_contact_variant(side, mu, abutment_levels="through")))
    return pd.DataFrame(rows)


def penalty_convergence(side: str = "inboard", mu: float = 0.4, factors=(1, 10, 100, 1000, 10000)) -> pd.DataFrame:
    """Gap-element (penalty) solution against the exact one as the gap stiffness grows.

    ``factors`` multiply :func:`column_stiffness`.  Columns: ``k_over_k0``,
    ``penalty_n_per_m``, ``n_contact``, ``max_n``, ``max_diff_rel`` (largest
    nodal difference from the exact solution over its largest force).
    """
    k0 = column_stiffness()
    ex = solve(side, mu).normal_forces
    rows = []
    for fac in factors:
        r = pad_contact_variant(side, mu, penalty=fac * k0)
        rows.append({"k_over_k0": fac, "penalty_n_per_m": fac * k0, "n_contact": r.n_contact,
                     "max_n": float(r.normal_forces.max()),
                     "max_diff_rel": float((r.normal_forces - ex).abs().max() / ex.max())})
    return pd.DataFrame(rows)


# --------------------------------------------------------------------------- rows
_sig = round_sig


def _row(quantity, thesis, ours, kind, source, reason, unit, sig=4, scale=None) -> Row:
    return row(kind, quantity, thesis, ours, source=source, reason=reason, unit=unit, sig=sig,
               scale=None if scale is None else _sig(scale))


def _count(quantity, thesis, ours, source, reason) -> Row:
    return _row(quantity, thesis, ours, "count", source, reason, "nodes", sig=2)


def _claim(quantity, holds: bool, source, reason) -> Row:
    return Row(quantity, 1.0, 1.0 if holds else 0.0, kind="claim", source=source, reason=reason, unit=_YES, sig=1)


def _printed_half_units(side: str) -> float:
    raw = read_csv("pad_nodal_forces", dtype=str)
    v = raw.loc[raw["side"] == side, "force_n"].str.strip()
    out = 0.0
    for t in v:
        if float(t) == 0:
            continue
        mant = t.lower().split("e")[0]
        dec = len(mant.split(".")[1]) if "." in mant else 0
        out += 0.5 * 10.0 ** (-dec)
    return out


# --------------------------------------------------------------------------- tables
def friction_table() -> ComparisonTable:
    """§5.4.1: effect of friction on the piston- and paw-loaded pads (10 bar, both abutments)."""
    s = {(side, mu): summary(solve(side, mu)) for side in deck.SIDES for mu in (0.0, 0.4)}
    th = {side: summary(thesis_forces(side), side) for side in deck.SIDES}
    ri = solve("inboard", 0.4)
    rows = []
    v, src = _pub("max_inboard_mu0")
    rows.append(_row("max force, piston, mu = 0", v, s["inboard", 0.0]["max_n"], "contact_force", src,
                     {"*": "our peak is lower: the load spreads less evenly over the face than in the thesis "
                           "(see the node-by-node comparison)"}, "N"))
    v, src = _pub("max_inboard_mu04")
    top = ri.normal_forces.sort_values(ascending=False)
    rows.append(_row("max force, piston, mu = 0.4", v, s["inboard", 0.4]["max_n"], "contact_force", src,
                     f"ours at node {top.index[0]} (30 deg, {1e3 * ri.r_m[top.index[0]]:.1f} mm), node "
                     f"{top.index[1]} ({1e3 * ri.r_m[top.index[1]]:.1f} mm) carries {top.iloc[1]:.1f} N; the "
                     "thesis's peak is node 4428 (30 deg, 107.5 mm)", "N"))
    rows.append(_claim("friction lowers the piston-load peak", s["inboard", 0.4]["max_n"] < s["inboard", 0.0]["max_n"],
                       "§5.4.1 (line 1905)",
                       {"reproduced": "as in the thesis",
                        "differs": f"ours rises slightly ({s['inboard', 0.0]['max_n']:.1f} -> "
                                   f"{s['inboard', 0.4]['max_n']:.1f} N): without friction our peak is already "
                                   "lower than the thesis's"}))
    v, src = _pub("n_inboard_mu04")
    rows.append(_count("nodes in contact, piston, mu = 0.4", v, s["inboard", 0.4]["n_contact"], src,
                       "of 53; ours has node 4012 (leading corner) in contact and nodes 4628, 4630 (42 deg, outer) out"))
    rows.append(_claim("friction adds nodes to the piston-load contact",
                       s["inboard", 0.4]["n_contact"] > s["inboard", 0.0]["n_contact"], "§5.4.1 (line 1905)",
                       f"ours {s['inboard', 0.0]['n_contact']} -> {s['inboard', 0.4]['n_contact']} nodes"))
    lead_side = ri.theta_deg < 30.0
    rows.append(_claim("all nodes ahead of the centre line in contact, mu = 0.4",
                       bool(ri.in_contact[lead_side].all()), "§5.4.1 (line 1905)",
                       "the thesis's own Appendix II forces leave node 4012 (4.5 deg) at 0"))
    r0 = solve("inboard", 0.0)
    rows.append(_claim("friction brings node 4722 (48 deg, inner radius) into contact",
                       bool(ri.in_contact[4722] and not r0.in_contact[4722]), "§5.4.1 (line 1905)",
                       {"reproduced": "as in the thesis",
                        "differs": f"node 4722 is in contact in ours already at mu = 0 ({r0.normal_forces[4722]:.1f} N; "
                                   f"{ri.normal_forces[4722]:.1f} N at mu = 0.4): our piston load reaches the inner "
                                   "edge (ring nodes at r = 78-80.5 mm)"}))
    v, src = _pub("n_outboard_mu0")
    rows.append(_count("nodes in contact, paw, mu = 0", v, s["outboard", 0.0]["n_contact"], src,
                       {"*": "with the paw load on the 30 support-spring nodes (two fingers and the outer bridge) "
                             "the centre of the inner edge lifts in ours (15 nodes out, the thesis says 3); the "
                             "thesis's Appendix II forces at mu = 0.4 leave the same region out"}))
    v, src = _pub("n_outboard_mu04")
    rows.append(_count("nodes in contact, paw, mu = 0.4", v, s["outboard", 0.4]["n_contact"], src,
                       "of 53; the lost nodes are at the inner edge and the trailing corner"))
    rows.append(_claim("friction removes nodes from the paw-load contact",
                       s["outboard", 0.4]["n_contact"] < s["outboard", 0.0]["n_contact"], "§5.4.1 (line 1905)",
                       f"ours {s['outboard', 0.0]['n_contact']} -> {s['outboard', 0.4]['n_contact']} nodes "
                       "(thesis 50 -> 38)"))
    v, src = _pub("max_outboard_mu04")
    rows.append(_row("max force, paw, mu = 0.4", v, s["outboard", 0.4]["max_n"], "contact_force", src,
                     {"*": "the thesis's peak is at the leading edge (6 deg), ours near the trailing finger "
                           "(48 deg): the paw-load distributions differ in shape"}, "N"))
    c30, _ = _pub("centre_line_deg")
    for side, load in (("inboard", "piston"), ("outboard", "paw")):
        asym, node = mirror_asymmetry(solve(side, 0.0))
        rows.append(_row(f"asymmetry about 30 deg, {load}, mu = 0", 0.0, asym, "mirror_asymmetry",
                         "§5.4.1 (line 1905): symmetric about 30 deg",
                         f"largest node-mirror difference / peak, at node {node}", "-",
                         sig=2))
    for side, load in (("inboard", "piston"), ("outboard", "paw")):
        shift_thesis = c30 - th[side]["centre_theta_deg"]
        shift_ours = s[side, 0.0]["centre_theta_deg"] - s[side, 0.4]["centre_theta_deg"]
        h = implied_moment_arm(thesis_forces(side), 0.4, side)
        rows.append(_row(f"leading-edge shift of centre, {load}", shift_thesis, shift_ours, "contact_shift",
                         "§5.4.1; Appendix II forces",
                         {"*": f"set by statics (shift = h F_t / P): the thesis's forces imply a moment arm of "
                               f"{1e3 * h['h_m']:.1f} mm with our load centre, the pad is "
                               f"{1e3 * h['h_model_m']:.2f} mm thick (text: 17.5 mm), so the thesis's load centre, "
                               "friction direction or effective mu differ from ours"}, "deg", sig=3))
    for side, load in (("inboard", "piston"), ("outboard", "paw")):
        rows.append(_claim(f"friction raises the leading-edge force, {load}",
                           s[side, 0.4]["leading_n"] > s[side, 0.0]["leading_n"], "§5.4.1 (lines 1905-1907)",
                           f"theta < 6 deg: {s[side, 0.0]['leading_n']:.1f} -> {s[side, 0.4]['leading_n']:.1f} N"))
    rows.append(_count("trailing-edge nodes in contact, piston, mu = 0.4", th["inboard"]["trailing_in_contact"],
                       s["inboard", 0.4]["trailing_in_contact"], "Appendix II forces; Fig 5.7",
                       "theta > 54 deg, 4 nodes"))
    lift = s["inboard", 0.4]["trailing_lift_m"]
    rows.append(_claim("trailing edge lifts off, piston, mu = 0.4", lift > 0, "§5.4.1, Fig 5.7 (line 1907)",
                       f"every trailing-edge node is off the disc; smallest gap {1e6 * lift:.2f} um, largest "
                       f"{1e6 * trailing_edge_gaps(ri).max():.2f} um"))
    peak = ri.normal_forces.idxmax()
    rows.append(_claim("peak force on the 30 deg line, piston, mu = 0.4", abs(ri.theta_deg[peak] - 30) < 1e-9,
                       "§6.4.5 (line 2476); F(228)",
                       f"our peak node {peak} (30 deg, r = {1e3 * ri.r_m[peak]:.1f} mm)"))
    return compare("Chapter 5.4.1: effect of friction (10 bar, both abutments)", rows)


def nodewise_table() -> ComparisonTable:
    """Node-by-node comparison with the Appendix II forces (mu = 0.4, 10 bar) and equilibrium."""
    rows = []
    ftot, src_ftot = _pub("ftot")
    std_both, src_std = _pub("t51_std_both")
    for side, load in (("inboard", "piston"), ("outboard", "paw")):
        a = thesis_forces(side)
        st = nodewise_stats(side)
        fmax = float(a.max())
        rms = _row(f"rms difference from App. II, {load}", 0.0, st["rms_diff_n"], "nodewise_rms",
                   "Appendix II", f"largest nodal difference {st['max_abs_diff_n']:.1f} N", "N", sig=3, scale=fmax)
        rows.append(_row(f"correlation with App. II, {load}", 1.0, st["correlation"], "nodewise_correlation",
                         "Appendix II F(201..253) / F(301..353)",
                         f"tolerance: what an rms difference of {rms.tol:.1f} N allows", "-", sig=3,
                         scale=(fmax / force_std(a)) ** 2))
        rows.append(rms)
        rows.append(_row(f"contact state differs from App. II, {load}", 0.0,
                         st["contact_only_thesis"] + st["contact_only_ours"], "count", "Appendix II",
                         f"{st['contact_only_thesis']} nodes in contact only in the thesis, "
                         f"{st['contact_only_ours']} only in ours", "nodes", sig=2))
        r = solve(side, 0.4)
        rows.append(_row(f"sum of contact forces = p A, {load}", ftot, r.normal_forces.sum(), "equilibrium", src_ftot,
                         "equilibrium (eq 3.2a): the contact alone carries the load normal to the disc", "N", sig=6))
        key = "sum_inboard_deck" if side == "inboard" else "sum_outboard_deck"
        v, src = _pub(key)
        rows.append(_row(f"sum of App. II forces vs ours, {load}", v, r.normal_forces.sum(),
                         "printed_sum", src, {"reproduced": "the thesis's printed forces balance FTOT within their rounding",
                               "*": f"the thesis's printed forces are {ftot - v:.2f} N ({100 * (ftot - v) / ftot:.2f} %) "
                                    "short of FTOT, more than their rounding allows (tolerance: sum of half-units "
                                    "of the printed digits)"}, "N", sig=6, scale=_printed_half_units(side)))
    rows.append(_row("std of App. II forces (population) vs Table 5.1", std_both, force_std(thesis_forces("inboard")),
                     "contact_std", src_std,
                     "the thesis's own forces; sample std 34.354 N, contact nodes only 32.490 N: no definition gives "
                     "all digits (rounding of the printed forces moves it by < 0.04 N)", "N"))
    return compare("Chapter 5: node-by-node comparison with the Appendix II forces (mu = 0.4, 10 bar)", rows)


def pressure_table() -> ComparisonTable:
    """§5.4.2: the effect of the line pressure (1-10 bar, piston load)."""
    rows = []
    for mu in (0.0, 0.4):
        sw = pressure_sweep(mu)
        pos = sw > 0
        same_set = bool((pos.eq(pos.iloc[:, -1], axis=0)).all().all())
        ratio = sw.div(sw.columns.to_numpy() / 10.0, axis=1)
        dev = float((ratio.sub(sw[10.0], axis=0)).abs().to_numpy().max() / sw[10.0].max())
        rows.append(_claim(f"contact set independent of pressure, mu = {mu:g}", same_set,
                           "§5.4.2 (lines 1955-1957)", f"{int(pos.iloc[:, -1].sum())} nodes at every pressure 1-10 bar"))
        rows.append(_claim(f"forces proportional to pressure, mu = {mu:g}", dev < 1e-9, "§5.4.2 (lines 1955-1957)",
                           "max |F(p) 10/p - F(10 bar)| < 1e-9 of the peak: zero initial gaps make the problem "
                           "positively homogeneous"))
    q = specific_reaction_force(solve("inboard", 0.4))
    q0 = specific_reaction_force(solve("inboard", 0.0))
    shifted = float((q.specific_n_per_m * q.s_mid_m).sum() / q.specific_n_per_m.sum()) < float(
        (q0.specific_n_per_m * q0.s_mid_m).sum() / q0.specific_n_per_m.sum())
    rows.append(_claim("outer-arc distribution shifted to the leading edge with friction", shifted,
                       "§5.4.2, Fig 5.8b (line 1957)", "centroid of the specific force along the outer arc"))
    return compare("Chapter 5.4.2: effect of the line pressure (piston load, 1-10 bar)", rows)


@lru_cache(maxsize=3)
def _through(abutment: str) -> ThesisPadContact:
    return pad_contact_variant("inboard", 0.4, 10.0, abutment, abutment_levels="through")


def abutment_table() -> ComparisonTable:
    """§5.4.3, Table 5.1: the three abutment arrangements (piston load, mu = 0.4, 10 bar)."""
    s = {a: summary(solve("inboard", 0.4, 10.0, a)) for a in ct.ABUTMENTS}
    thr = {a: summary(_through(a)) for a in ct.ABUTMENTS}
    n39, _ = _pub("n_inboard_mu04")
    rows = []
    label = {"trailing": "trailing edge", "leading": "leading edge", "both": "both"}
    for a in ("trailing", "leading", "both"):
        v, src = _pub(f"t51_max_{a}")
        rows.append(_row(f"Table 5.1 max force, {label[a]}", v, s[a]["max_n"], "contact_force", src,
                         {"reproduced": "", "*": "held at the leading ear only, our pad spreads more load to the "
                                                 "leading corner and lowers its peak: ours varies with the "
                                                 "abutment two to three times as much as the thesis's"}, "N"))
    for a in ("trailing", "leading", "both"):
        v, src = _pub(f"t51_std_{a}")
        rows.append(_row(f"Table 5.1 std, {label[a]}", v, s[a]["std_n"], "contact_std", src,
                         "population std over the 53 nodes" if a == "trailing" else "", "N", sig=5))
    for a in ("trailing", "leading", "both"):
        rows.append(_count(f"nodes in contact, {label[a]}", n39, s[a]["n_contact"],
                           "§5.4.3 (line 1974): unchanged by the abutment",
                           {"reproduced": "", "*": "with only the trailing ear held, the leading corner and the "
                                                   "42 deg outer nodes lift in ours (ears held on the back face); "
                                                   "variant with the ears held through the backplate thickness: "
                                                   + " / ".join(str(thr[b]["n_contact"]) for b in
                                                                ("trailing", "leading", "both"))
                                                   + " (trailing / leading / both)"}))
    rows.append(_claim("contact count the same for all three", len({s[a]["n_contact"] for a in ct.ABUTMENTS}) == 1,
                       "§5.4.3 (line 1974)",
                       f"ours {s['leading']['n_contact']} / {s['trailing']['n_contact']} / {s['both']['n_contact']} "
                       "(leading / trailing / both)"))
    for key, stat, what in (("t51_dmax_pct", "max_n", "max force"), ("t51_dstd_pct", "std_n", "std")):
        v, src = _pub(key)
        d = 100 * (s["trailing"][stat] / s["leading"][stat] - 1)
        dt = 100 * (thr["trailing"][stat] / thr["leading"][stat] - 1)
        rows.append(_row(f"trailing vs leading, {what}", v, d, "abutment_diff_pp", src,
                         {"reproduced": "", "*": f"the sensitivity comes from how the ears are held: with the ears "
                                                 f"held through the backplate thickness (variant) it is {dt:.1f} %"},
                         "%", sig=2))
    for stat, what in (("max_n", "max force"), ("std_n", "std")):
        order = s["trailing"][stat] > s["both"][stat] > s["leading"][stat]
        rows.append(_claim(f"order trailing > both > leading, {what}", order, "Table 5.1", ""))
    return compare("Chapter 5.4.3, Table 5.1: abutment arrangement (piston load, mu = 0.4, 10 bar)", rows)


def modulus_table() -> ComparisonTable:
    """§5.4.4, Figs 5.10-5.11: friction material modulus (piston load, mu = 0.4, both abutments)."""
    s = {E: summary(solve("inboard", 0.4, 10.0, "both", E)) for E in MODULI_PA}
    rows = []
    for E, key in ((1.5e9, "n_modulus_1500"), (10.0e9, "n_modulus_10000")):
        v, src = _pub(key)
        rows.append(_count(f"nodes in contact, E = {E / 1e6:.0f} MPa", v, s[E]["n_contact"], src, ""))
    n = [s[E]["n_contact"] for E in MODULI_PA]
    sd = [s[E]["std_n"] for E in MODULI_PA]
    mx = [s[E]["max_n"] for E in MODULI_PA]
    rows.append(_claim("fewer nodes in contact for a stiffer material", bool(np.all(np.diff(n) <= 0) and n[0] > n[-1]),
                       "§5.4.4 (line 2005)", "ours " + " / ".join(str(k) for k in n) + " at 1.5 / 4 / 8 / 10 GPa"))
    rows.append(_claim("std rises with the modulus (Fig 5.11)", bool(np.all(np.diff(sd) > 0)), "§5.4.4 (line 2005)",
                       "ours " + " / ".join(f"{v:.2f}" for v in sd) + " N"))
    e = np.array(MODULI_PA) / 1e9
    slope_lo = (sd[1] - sd[0]) / (e[1] - e[0])
    slope_hi = (sd[3] - sd[2]) / (e[3] - e[2])
    rows.append(_claim("... but not linearly", abs(slope_lo / slope_hi - 1) > 0.2, "§5.4.4 (line 2005)",
                       f"slope {slope_lo:.2f} N/GPa over 1.5-4 GPa, {slope_hi:.2f} N/GPa over 8-10 GPa"))
    rows.append(_claim("a softer material lowers the peak force", bool(np.all(np.diff(mx) > 0)), "§5.4.4 (line 2005)",
                       "ours " + " / ".join(f"{v:.1f}" for v in mx) + " N"))
    return compare("Chapter 5.4.4: friction material modulus (piston load, mu = 0.4, 10 bar)", rows)


def all_tables() -> dict[str, ComparisonTable]:
    """Every Chapter 5 comparison table, by name (for the summary and the tests)."""
    return {
        "friction": friction_table(),
        "nodewise": nodewise_table(),
        "pressure": pressure_table(),
        "abutment": abutment_table(),
        "modulus": modulus_table(),
    }
