"""§8.8: the slotted discs, free and coupled, and the rotation study.
"""

from __future__ import annotations

import numpy as np

from squeal.chapters.caching import cached_copy
from squeal.chapters.ch8 import studies as pm
from squeal.chapters.ch8.rows import (
    RUBBING_R_MIN_M,
    SLOT_COUNTS,
    THESIS_ANGLE_OFFSET_DEG,
    holds_row,
    kc_row,
    published8,
    published_row,
    results,
    six_figures,
)
from squeal.validation.published import published
from squeal.validation.table import ComparisonTable, Row, compare, row

__all__ = ["slotted_doublets", "slots_table", "slots_variant_table", "rotation_table",
           "clear_caches"]


# ----------------------------------------------------------------------------- 8.8 slots
@cached_copy(maxsize=16, disk=True)
def slotted_doublets(slots: int, r_min=None):
    """The two lowest frequencies of each diametral order of the free disc with ``slots`` slots (Table 8.4).

    Parameters
    ----------
    slots : int
        Number of slots (0: the plain disc).
    r_min : float, optional
        Inner radius of the slots, m (default: every ring of the rubbing annulus;
        :data:`RUBBING_R_MIN_M` for the rubbing-path variant).

    Returns
    -------
    DataFrame
        :func:`squeal.chapters.ch8.studies.doublets` of the slotted disc.
    """
    return pm.doublets(pm.slotted_disc_model(slots, slot_r_min_m=r_min))


def _split_rule_holds(slots, split_of):
    """Orders 2-8 that split (split_of(k) True) are exactly those with 2k = 0 mod n."""
    return all(bool(split_of(k)) == pm.splits_expected(slots, k) for k in range(2, 9))


def slots_table() -> ComparisonTable:
    """Table 8.4 (printed as a second Table 8.3), Fig 8.13, §8.8: free slotted discs.

    Slots as the coupled model builds them (every ring of the 10.2 mm rubbing
    annulus, 5.5 mm removed, 6-degree sectors).  f1 / f2: the two lowest
    modes of each diametral order.  Separations compared with the 25 %
    tolerance of second-order quantities.
    """
    p = published(8)
    rows = []
    for n in SLOT_COUNTS:
        d = slotted_doublets(n).set_index("order")
        for k in range(2, 9):
            for c in ("f1", "f2"):
                key = f"t84_s{n}_o{k}_{c}"
                rows.append(published_row("freq_component", str(p.loc[key, "quantity"]), key, d.loc[k, f"{c}_hz"],
                               {"*": "our slotted disc (slots on every 10.2 mm ring)"}, "Hz"))
    for key, n in (("sep4_6d", 4), ("sep6_6d", 6), ("sep12_6d", 12), ("s6_sep_fig", 6)):
        rows.append(published_row("freq_split", str(p.loc[key, "quantity"]), key,
                       slotted_doublets(n).set_index("order").loc[6, "split_hz"], {"*": "f2 - f1 of our 6D pair"}, "Hz"))
    d6 = slotted_doublets(6).set_index("order")
    rows.append(published_row("freq_component", "six slots: lower 6D frequency (Fig 8.15)", "s6_lower_6d", d6.loc[6, "f1_hz"],
                   {"*": "our lower 6D mode"}, "Hz"))
    rows.append(published_row("freq_component", "six slots: upper 6D frequency (Fig 8.16)", "s6_upper_6d", d6.loc[6, "f2_hz"],
                   {"*": "our upper 6D mode"}, "Hz"))
    disc6 = pm.slotted_disc_model(6)
    off = pm.antinode_offset_deg(disc6, d6.loc[6, "f1_hz"], 6)
    off_u = pm.antinode_offset_deg(disc6, d6.loc[6, "f2_hz"], 6)
    rows.append(holds_row("six slots: lower 6D has its antinodes over the slots (1 = holds)", "s6_lower_antinode",
                           off < 1.0 and off_u > 14.0,
                           f"antinode-to-slot angle {off:.1f} deg (lower), {off_u:.1f} deg (upper; 15 = node over slot)",
                           f"antinode-to-slot angle {off:.1f} deg (lower), {off_u:.1f} deg (upper)"))
    seps = [slotted_doublets(n).set_index("order").loc[6, "split_hz"] for n in (4, 6, 12)]
    rows.append(holds_row("6D separation grows 4 -> 6 -> 12 slots (1 = holds)", "sep_grows",
                           seps[0] < seps[1] < seps[2], "as Fig 8.13", "it does not grow monotonically"))
    for n in SLOT_COUNTS[1:]:
        d = slotted_doublets(n).set_index("order")
        th = {k: float(p.loc[f"t84_s{n}_o{k}_f2", "value"]) > float(p.loc[f"t84_s{n}_o{k}_f1", "value"])
              for k in range(2, 9)}
        ours = _split_rule_holds(n, lambda k: d.loc[k, "rel_split"] > 1e-4)
        rows.append(Row(f"{n} slots: the orders that split are those with 2k = 0 mod {n} (1 = holds)",
                        float(_split_rule_holds(n, lambda k: th[k])), float(ours), kind="claim",
                        source="Table 8.4 lines 3070-3079; §8.8 line 3081",
                        reason={"reproduced": "thesis table and our disc both follow the symmetry rule "
                                              "(relative split > 1e-4 counts as split)",
                                "differs": "the split pattern departs from the rule"}, unit="-"))
    return compare("Table 8.4, Fig 8.13: free-free diametral pairs of the slotted discs", rows)


def slots_variant_table() -> ComparisonTable:
    """Reading variant: slots only over the friction path (r = 89.5-120 mm), separations.

    Labelled variant, examined *after* seeing that our separations of
    :func:`slots_table` exceed the thesis's by about half: the thesis does not
    say which radial extent its slot elements had.  Shown beside the faithful
    reading, not used elsewhere (the coupled rotation study keeps the
    coupled model's slots).
    """
    p = published(8)
    rows = []
    for n in SLOT_COUNTS[1:]:
        d = slotted_doublets(n, RUBBING_R_MIN_M).set_index("order")
        for k in range(2, 9):
            if not pm.splits_expected(n, k):
                continue
            a, b = float(p.loc[f"t84_s{n}_o{k}_f1", "value"]), float(p.loc[f"t84_s{n}_o{k}_f2", "value"])
            rows.append(row("freq_split", f"{n} slots, {k}D: separation f2 - f1 (variant)", b - a,
                            six_figures(d.loc[k, "split_hz"]),
                            source=f"Table 8.4 (printed 8.3) lines {3070 + 2 * SLOT_COUNTS[1:].index(n)}-"
                                   f"{3071 + 2 * SLOT_COUNTS[1:].index(n)}",
                            reason={"*": "slots on the rings r >= 89.5 mm only (reading variant, chosen after "
                                         "comparing)"}, unit="Hz"))
    return compare("Table 8.4 variant: slots over the friction path only (r >= 89.5 mm)", rows)


# ----------------------------------------------------------------------------- rotation
def rotation_table(res=None) -> ComparisonTable:
    """§8.8, Figs 8.17-8.18: the six-slot disc rotated against the pads, 0-60 deg.

    M / N: unstable modes made mainly of the lower / upper 6D doublet member
    (the thesis's definition); O / P: of a 7D / 8D disc mode
    (:func:`squeal.chapters.ch8.studies.rotation_summary`).  Peak angles: the peak of
    the first 30-degree harmonic of max sigma(angle) over 0-54 deg, shifted
    by +3 deg into the thesis's angle convention, compared modulo 30 deg.
    """
    res = results(res)
    rs = pm.rotation_summary(res)
    r0 = rs[rs["angle_deg"] == 0].iloc[0]
    r60 = rs[rs["angle_deg"] == 60].iloc[0]
    cols = [c for c in rs.columns if c != "angle_deg"]
    same = bool(np.allclose(r0[cols].astype(float).fillna(-1).to_numpy(),
                            r60[cols].astype(float).fillna(-1).to_numpy(), atol=1e-6))
    rows = [holds_row("60 deg rotation reproduces 0 deg (1 = holds)", "rot_period", same,
                       "every entry of the 60 deg row equals the 0 deg row", "the 60 deg result differs from 0 deg")]
    for lab, lo, hi in (("M", "rot_M_kc_lo", "rot_M_kc_hi"), ("N", "rot_N_kc_lo", "rot_N_kc_hi")):
        have = r0[lab] > 0
        why = {"*": f"K_c range of our unstable {lab} points at 0 deg (ours on a 25 MN/m grid; the thesis's value "
                    "is known to one step of its 50 MN/m grid)"}
        gone = f"our mode {lab} is stable at 0 deg"
        rows.append(kc_row(f"0 deg: mode {lab} first unstable K_c", lo, r0[f"{lab}_kc_lo"] if have else None, why,
                            missing=gone))
        rows.append(kc_row(f"0 deg: mode {lab} last unstable K_c", hi, r0[f"{lab}_kc_hi"] if have else None, why,
                            missing=gone))
    for lab, key in (("O", "rot_O_kc_lo"), ("P", "rot_P_kc_lo")):
        have = r0[lab] > 0
        rows.append(kc_row(f"0 deg: mode {lab} first unstable K_c", key, r0[f"{lab}_kc_lo"] if have else None,
                            {"*": f"lowest K_c of our unstable {lab} points at 0 deg (25 MN/m grid)"},
                            missing=f"no unstable {lab} point of ours at 0 deg"))
    a = rs[rs["angle_deg"] < 60]
    for lab, key in (("M", "rot_M_peak_phase"), ("N", "rot_N_peak_phase")):
        v, src = published8(key)
        pk = pm.cyclic_peak_deg(a["angle_deg"], a[lab], 30.0)
        ours = None if not np.isfinite(pk) else (pk + THESIS_ANGLE_OFFSET_DEG) % 30.0
        d = None if ours is None else ((ours - v + 15.0) % 30.0) - 15.0
        rows.append(published_row("angle", f"mode {lab}: peak angle modulo 30 deg (thesis convention)", key,
                       None if ours is None else round(v + d, 1),
                       {"*": f"first 30-deg harmonic of our {lab}(angle), +3 deg; our value is {ours:.1f} deg "
                             "written next to the thesis's (circular distance)" if ours is not None else ""},
                       "deg", sig=3, missing=f"our mode {lab} does not vary with the angle (no peak)"))
    corr = float(np.corrcoef(a["M"], a["N"])[0, 1]) if a["M"].std() > 0 and a["N"].std() > 0 else None
    rows.append(holds_row("M and N in antiphase: correlation over angle < 0 (1 = holds)", "rot_MN_antiphase",
                           None if corr is None else corr < 0,
                           f"correlation {corr:+.2f}" if corr is not None else "",
                           f"correlation {corr:+.2f}" if corr is not None else "",
                           missing="our M or N does not vary with the angle"))
    for lab, key in (("M", "rot_M_min"), ("N", "rot_N_min")):
        rows.append(published_row("real_part", f"mode {lab}: smallest max real part over angle (sigma/2pi)", key,
                       a[lab].min(), {"*": "0 = stable over the whole K_c sweep at some angle"}, "1/s", sig=3))
    for lab in "OP":
        for col, where in ((f"{lab}_at", "at Kc = 550 MN/m"), (lab, "max over K_c")):
            half = 0.5 * float(a[col].max() - a[col].min())
            rows.append(published_row("real_part", f"mode {lab}: half-range of the real part over angle, {where} (sigma/2pi)",
                           "rot_OP_var", half,
                           {"*": f"(max - min)/2 over 0-54 deg; our values span {a[col].min():.1f}-{a[col].max():.1f}"},
                           "1/s", sig=3))

    def rel(col):
        m = float(a[col].max())
        return (m - float(a[col].min())) / m if m > 0 else 0.0
    six, other = min(rel("M"), rel("N")), max(rel("O"), rel("P"))
    rows.append(holds_row("rotation modulates the 6D modes more than the 7D/8D modes (1 = holds)", "rot_6d_only",
                           six > other, f"relative modulation 6D >= {six:.2f}, 7D/8D <= {other:.2f}",
                           f"relative modulation 6D >= {six:.2f}, 7D/8D up to {other:.2f}"))
    return compare("Sec 8.8, Figs 8.17-8.18: six-slot disc rotated against the pads (real parts sigma/2pi)", rows)


def clear_caches() -> None:
    """Empty this module's caches (the next call recomputes)."""
    for f in (slotted_doublets,):
        f.cache_clear()
