"""§5.4: the abutment and friction-material modulus tables.
"""

from __future__ import annotations

import numpy as np

from squeal.chapters.caching import cached_copy
from squeal.chapters.ch5.forces import MODULI_PA, published5, summary
from squeal.chapters.ch5.rows import claim_row, count_row, published_row
from squeal.thesis import pad_contact as ct
from squeal.thesis.pad_contact import ThesisPadContact
from squeal.thesis.pad_contact import pad_contact_cached as solve
from squeal.thesis.pad_contact_variants import pad_contact_variant
from squeal.validation.table import ComparisonTable, compare

__all__ = ["abutment_table", "modulus_table", "clear_caches"]


@cached_copy(maxsize=3)
def _through(abutment: str) -> ThesisPadContact:
    return pad_contact_variant("inboard", 0.4, 10.0, abutment, abutment_levels="through")


def abutment_table() -> ComparisonTable:
    """§5.4.3, Table 5.1: the three abutment arrangements (piston load, mu = 0.4, 10 bar)."""
    s = {a: summary(solve("inboard", 0.4, 10.0, a)) for a in ct.ABUTMENTS}
    thr = {a: summary(_through(a)) for a in ct.ABUTMENTS}
    n39, _ = published5("n_inboard_mu04")
    rows = []
    label = {"trailing": "trailing edge", "leading": "leading edge", "both": "both"}
    for a in ("trailing", "leading", "both"):
        v, src = published5(f"t51_max_{a}")
        rows.append(published_row(f"Table 5.1 max force, {label[a]}", v, s[a]["max_n"], "contact_force", src,
                         {"reproduced": "", "*": "held at the leading ear only, our pad spreads more load to the "
                                                 "leading corner and lowers its peak: ours varies with the "
                                                 "abutment two to three times as much as the thesis's"}, "N"))
    for a in ("trailing", "leading", "both"):
        v, src = published5(f"t51_std_{a}")
        rows.append(published_row(f"Table 5.1 std, {label[a]}", v, s[a]["std_n"], "contact_std", src,
                         "population std over the 53 nodes" if a == "trailing" else "", "N", sig=5))
    for a in ("trailing", "leading", "both"):
        rows.append(count_row(f"nodes in contact, {label[a]}", n39, s[a]["n_contact"],
                           "§5.4.3 (line 1974): unchanged by the abutment",
                           {"reproduced": "", "*": "with only the trailing ear held, the leading corner and the "
                                                   "42 deg outer nodes lift in ours (ears held on the back face); "
                                                   "variant with the ears held through the backplate thickness: "
                                                   + " / ".join(str(thr[b]["n_contact"]) for b in
                                                                ("trailing", "leading", "both"))
                                                   + " (trailing / leading / both)"}))
    rows.append(claim_row("contact count the same for all three", len({s[a]["n_contact"] for a in ct.ABUTMENTS}) == 1,
                       "§5.4.3 (line 1974)",
                       f"ours {s['leading']['n_contact']} / {s['trailing']['n_contact']} / {s['both']['n_contact']} "
                       "(leading / trailing / both)"))
    for key, stat, what in (("t51_dmax_pct", "max_n", "max force"), ("t51_dstd_pct", "std_n", "std")):
        v, src = published5(key)
        d = 100 * (s["trailing"][stat] / s["leading"][stat] - 1)
        dt = 100 * (thr["trailing"][stat] / thr["leading"][stat] - 1)
        rows.append(published_row(f"trailing vs leading, {what}", v, d, "abutment_diff_pp", src,
                         {"reproduced": "", "*": f"the sensitivity comes from how the ears are held: with the ears "
                                                 f"held through the backplate thickness (variant) it is {dt:.1f} %"},
                         "%", sig=2))
    for stat, what in (("max_n", "max force"), ("std_n", "std")):
        order = s["trailing"][stat] > s["both"][stat] > s["leading"][stat]
        rows.append(claim_row(f"order trailing > both > leading, {what}", order, "Table 5.1", ""))
    return compare("Chapter 5.4.3, Table 5.1: abutment arrangement (piston load, mu = 0.4, 10 bar)", rows)


def modulus_table() -> ComparisonTable:
    """§5.4.4, Figs 5.10-5.11: friction material modulus (piston load, mu = 0.4, both abutments)."""
    s = {E: summary(solve("inboard", 0.4, 10.0, "both", E)) for E in MODULI_PA}
    rows = []
    for E, key in ((1.5e9, "n_modulus_1500"), (10.0e9, "n_modulus_10000")):
        v, src = published5(key)
        rows.append(count_row(f"nodes in contact, E = {E / 1e6:.0f} MPa", v, s[E]["n_contact"], src, ""))
    n = [s[E]["n_contact"] for E in MODULI_PA]
    sd = [s[E]["std_n"] for E in MODULI_PA]
    mx = [s[E]["max_n"] for E in MODULI_PA]
    rows.append(claim_row("fewer nodes in contact for a stiffer material", bool(np.all(np.diff(n) <= 0) and n[0] > n[-1]),
                       "§5.4.4 (line 2005)", "ours " + " / ".join(str(k) for k in n) + " at 1.5 / 4 / 8 / 10 GPa"))
    rows.append(claim_row("std rises with the modulus (Fig 5.11)", bool(np.all(np.diff(sd) > 0)), "§5.4.4 (line 2005)",
                       "ours " + " / ".join(f"{v:.2f}" for v in sd) + " N"))
    e = np.array(MODULI_PA) / 1e9
    slope_lo = (sd[1] - sd[0]) / (e[1] - e[0])
    slope_hi = (sd[3] - sd[2]) / (e[3] - e[2])
    rows.append(claim_row("... but not linearly", abs(slope_lo / slope_hi - 1) > 0.2, "§5.4.4 (line 2005)",
                       f"slope {slope_lo:.2f} N/GPa over 1.5-4 GPa, {slope_hi:.2f} N/GPa over 8-10 GPa"))
    rows.append(claim_row("a softer material lowers the peak force", bool(np.all(np.diff(mx) > 0)), "§5.4.4 (line 2005)",
                       "ours " + " / ".join(f"{v:.1f}" for v in mx) + " N"))
    return compare("Chapter 5.4.4: friction material modulus (piston load, mu = 0.4, 10 bar)", rows)


def clear_caches() -> None:
    """Empty this module's caches (the next call recomputes)."""
    for f in (_through,):
        f.cache_clear()
