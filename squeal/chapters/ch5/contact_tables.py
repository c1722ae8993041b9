"""§5.3: the friction, node-by-node and pressure tables.
"""

from __future__ import annotations

from squeal.chapters.ch5.forces import (
    force_std,
    implied_moment_arm,
    mirror_asymmetry,
    published5,
    summary,
    thesis_forces,
    trailing_edge_gaps,
)
from squeal.chapters.ch5.rows import claim_row, count_row, printed_half_units, published_row
from squeal.chapters.ch5.studies import nodewise_stats, pressure_sweep, specific_reaction_force
from squeal.io import deck
from squeal.thesis.pad_contact import pad_contact_cached as solve
from squeal.validation.table import ComparisonTable, compare

__all__ = ["friction_table", "nodewise_table", "pressure_table"]


# --------------------------------------------------------------------------- tables
def friction_table() -> ComparisonTable:
    """§5.4.1: effect of friction on the piston- and paw-loaded pads (10 bar, both abutments)."""
    s = {(side, mu): summary(solve(side, mu)) for side in deck.SIDES for mu in (0.0, 0.4)}
    th = {side: summary(thesis_forces(side), side) for side in deck.SIDES}
    ri = solve("inboard", 0.4)
    rows = []
    v, src = published5("max_inboard_mu0")
    rows.append(published_row("max force, piston, mu = 0", v, s["inboard", 0.0]["max_n"], "contact_force", src,
                     {"*": "our peak is lower: the load spreads less evenly over the face than in the thesis "
                           "(see the node-by-node comparison)"}, "N"))
    v, src = published5("max_inboard_mu04")
    top = ri.normal_forces.sort_values(ascending=False)
    rows.append(published_row("max force, piston, mu = 0.4", v, s["inboard", 0.4]["max_n"], "contact_force", src,
                     f"ours at node {top.index[0]} (30 deg, {1e3 * ri.r_m[top.index[0]]:.1f} mm), node "
                     f"{top.index[1]} ({1e3 * ri.r_m[top.index[1]]:.1f} mm) carries {top.iloc[1]:.1f} N; the "
                     "thesis's peak is node 4428 (30 deg, 107.5 mm)", "N"))
    rows.append(claim_row("friction lowers the piston-load peak", s["inboard", 0.4]["max_n"] < s["inboard", 0.0]["max_n"],
                       "§5.4.1 (line 1905)",
                       {"reproduced": "as in the thesis",
                        "differs": f"ours rises slightly ({s['inboard', 0.0]['max_n']:.1f} -> "
                                   f"{s['inboard', 0.4]['max_n']:.1f} N): without friction our peak is already "
                                   "lower than the thesis's"}))
    v, src = published5("n_inboard_mu04")
    rows.append(count_row("nodes in contact, piston, mu = 0.4", v, s["inboard", 0.4]["n_contact"], src,
                       "of 53; ours has node 4012 (leading corner) in contact and nodes 4628, 4630 (42 deg, outer) out"))
    rows.append(claim_row("friction adds nodes to the piston-load contact",
                       s["inboard", 0.4]["n_contact"] > s["inboard", 0.0]["n_contact"], "§5.4.1 (line 1905)",
                       f"ours {s['inboard', 0.0]['n_contact']} -> {s['inboard', 0.4]['n_contact']} nodes"))
    lead_side = ri.theta_deg < 30.0
    rows.append(claim_row("all nodes ahead of the centre line in contact, mu = 0.4",
                       bool(ri.in_contact[lead_side].all()), "§5.4.1 (line 1905)",
                       "the thesis's own Appendix II forces leave node 4012 (4.5 deg) at 0"))
    r0 = solve("inboard", 0.0)
    rows.append(claim_row("friction brings node 4722 (48 deg, inner radius) into contact",
                       bool(ri.in_contact[4722] and not r0.in_contact[4722]), "§5.4.1 (line 1905)",
                       {"reproduced": "as in the thesis",
                        "differs": f"node 4722 is in contact in ours already at mu = 0 ({r0.normal_forces[4722]:.1f} N; "
                                   f"{ri.normal_forces[4722]:.1f} N at mu = 0.4): our piston load reaches the inner "
                                   "edge (ring nodes at r = 78-80.5 mm)"}))
    v, src = published5("n_outboard_mu0")
    rows.append(count_row("nodes in contact, paw, mu = 0", v, s["outboard", 0.0]["n_contact"], src,
                       {"*": "with the paw load on the 30 support-spring nodes (two fingers and the outer bridge) "
                             "the centre of the inner edge lifts in ours (15 nodes out, the thesis says 3); the "
                             "thesis's Appendix II forces at mu = 0.4 leave the same region out"}))
    v, src = published5("n_outboard_mu04")
    rows.append(count_row("nodes in contact, paw, mu = 0.4", v, s["outboard", 0.4]["n_contact"], src,
                       "of 53; the lost nodes are at the inner edge and the trailing corner"))
    rows.append(claim_row("friction removes nodes from the paw-load contact",
                       s["outboard", 0.4]["n_contact"] < s["outboard", 0.0]["n_contact"], "§5.4.1 (line 1905)",
                       f"ours {s['outboard', 0.0]['n_contact']} -> {s['outboard', 0.4]['n_contact']} nodes "
                       "(thesis 50 -> 38)"))
    v, src = published5("max_outboard_mu04")
    rows.append(published_row("max force, paw, mu = 0.4", v, s["outboard", 0.4]["max_n"], "contact_force", src,
                     {"*": "the thesis's peak is at the leading edge (6 deg), ours near the trailing finger "
                           "(48 deg): the paw-load distributions differ in shape"}, "N"))
    c30, _ = published5("centre_line_deg")
    for side, load in (("inboard", "piston"), ("outboard", "paw")):
        asym, node = mirror_asymmetry(solve(side, 0.0))
        rows.append(published_row(f"asymmetry about 30 deg, {load}, mu = 0", 0.0, asym, "mirror_asymmetry",
                         "§5.4.1 (line 1905): symmetric about 30 deg",
                         f"largest node-mirror difference / peak, at node {node}", "-",
                         sig=2))
    for side, load in (("inboard", "piston"), ("outboard", "paw")):
        shift_thesis = c30 - th[side]["centre_theta_deg"]
        shift_ours = s[side, 0.0]["centre_theta_deg"] - s[side, 0.4]["centre_theta_deg"]
        h = implied_moment_arm(thesis_forces(side), 0.4, side)
        rows.append(published_row(f"leading-edge shift of centre, {load}", shift_thesis, shift_ours, "contact_shift",
                         "§5.4.1; Appendix II forces",
                         {"*": f"set by statics (shift = h F_t / P): the thesis's forces imply a moment arm of "
                               f"{1e3 * h['h_m']:.1f} mm with our load centre, the pad is "
                               f"{1e3 * h['h_model_m']:.2f} mm thick (text: 17.5 mm), so the thesis's load centre, "
                               "friction direction or effective mu differ from ours"}, "deg", sig=3))
    for side, load in (("inboard", "piston"), ("outboard", "paw")):
        rows.append(claim_row(f"friction raises the leading-edge force, {load}",
                           s[side, 0.4]["leading_n"] > s[side, 0.0]["leading_n"], "§5.4.1 (lines 1905-1907)",
                           f"theta < 6 deg: {s[side, 0.0]['leading_n']:.1f} -> {s[side, 0.4]['leading_n']:.1f} N"))
    rows.append(count_row("trailing-edge nodes in contact, piston, mu = 0.4", th["inboard"]["trailing_in_contact"],
                       s["inboard", 0.4]["trailing_in_contact"], "Appendix II forces; Fig 5.7",
                       "theta > 54 deg, 4 nodes"))
    lift = s["inboard", 0.4]["trailing_lift_m"]
    rows.append(claim_row("trailing edge lifts off, piston, mu = 0.4", lift > 0, "§5.4.1, Fig 5.7 (line 1907)",
                       f"every trailing-edge node is off the disc; smallest gap {1e6 * lift:.2f} um, largest "
                       f"{1e6 * trailing_edge_gaps(ri).max():.2f} um"))
    peak = ri.normal_forces.idxmax()
    rows.append(claim_row("peak force on the 30 deg line, piston, mu = 0.4", abs(ri.theta_deg[peak] - 30) < 1e-9,
                       "§6.4.5 (line 2476); F(228)",
                       f"our peak node {peak} (30 deg, r = {1e3 * ri.r_m[peak]:.1f} mm)"))
    return compare("Chapter 5.4.1: effect of friction (10 bar, both abutments)", rows)


def nodewise_table() -> ComparisonTable:
    """Node-by-node comparison with the Appendix II forces (mu = 0.4, 10 bar) and equilibrium."""
    rows = []
    ftot, src_ftot = published5("ftot")
    std_both, src_std = published5("t51_std_both")
    for side, load in (("inboard", "piston"), ("outboard", "paw")):
        a = thesis_forces(side)
        st = nodewise_stats(side)
        fmax = float(a.max())
        rms = published_row(f"rms difference from App. II, {load}", 0.0, st["rms_diff_n"], "nodewise_rms",
                   "Appendix II", f"largest nodal difference {st['max_abs_diff_n']:.1f} N", "N", sig=3, scale=fmax)
        rows.append(published_row(f"correlation with App. II, {load}", 1.0, st["correlation"], "nodewise_correlation",
                         "Appendix II F(201..253) / F(301..353)",
                         f"tolerance: what an rms difference of {rms.tol:.1f} N allows", "-", sig=3,
                         scale=(fmax / force_std(a)) ** 2))
        rows.append(rms)
        rows.append(published_row(f"contact state differs from App. II, {load}", 0.0,
                         st["contact_only_thesis"] + st["contact_only_ours"], "count", "Appendix II",
                         f"{st['contact_only_thesis']} nodes in contact only in the thesis, "
                         f"{st['contact_only_ours']} only in ours", "nodes", sig=2))
        r = solve(side, 0.4)
        rows.append(published_row(f"sum of contact forces = p A, {load}", ftot, r.normal_forces.sum(), "equilibrium", src_ftot,
                         "equilibrium (eq 3.2a): the contact alone carries the load normal to the disc", "N", sig=6))
        key = "sum_inboard_deck" if side == "inboard" else "sum_outboard_deck"
        v, src = published5(key)
        rows.append(published_row(f"sum of App. II forces vs ours, {load}", v, r.normal_forces.sum(),
                         "printed_sum", src, {"reproduced": "the thesis's printed forces balance FTOT within their rounding",
                               "*": f"the thesis's printed forces are {ftot - v:.2f} N ({100 * (ftot - v) / ftot:.2f} %) "
                                    "short of FTOT, more than their rounding allows (tolerance: sum of half-units "
                                    "of the printed digits)"}, "N", sig=6, scale=printed_half_units(side)))
    rows.append(published_row("std of App. II forces (population) vs Table 5.1", std_both, force_std(thesis_forces("inboard")),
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
        rows.append(claim_row(f"contact set independent of pressure, mu = {mu:g}", same_set,
                           "§5.4.2 (lines 1955-1957)", f"{int(pos.iloc[:, -1].sum())} nodes at every pressure 1-10 bar"))
        rows.append(claim_row(f"forces proportional to pressure, mu = {mu:g}", dev < 1e-9, "§5.4.2 (lines 1955-1957)",
                           "max |F(p) 10/p - F(10 bar)| < 1e-9 of the peak: zero initial gaps make the problem "
                           "positively homogeneous"))
    q = specific_reaction_force(solve("inboard", 0.4))
    q0 = specific_reaction_force(solve("inboard", 0.0))
    shifted = float((q.specific_n_per_m * q.s_mid_m).sum() / q.specific_n_per_m.sum()) < float(
        (q0.specific_n_per_m * q0.s_mid_m).sum() / q0.specific_n_per_m.sum())
    rows.append(claim_row("outer-arc distribution shifted to the leading edge with friction", shifted,
                       "§5.4.2, Fig 5.8b (line 1957)", "centroid of the specific force along the outer arc"))
    return compare("Chapter 5.4.2: effect of the line pressure (piston load, 1-10 bar)", rows)
