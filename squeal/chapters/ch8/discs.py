"""§8.7: the free discs and the disc-material study.
"""

from __future__ import annotations

import numpy as np

from squeal.chapters.caching import cached_copy
from squeal.chapters.ch8 import studies as pm
from squeal.chapters.ch8.references import study_references
from squeal.chapters.ch8.rows import (
    WHY_COUNT,
    WHY_FREQ,
    WHY_KC,
    WHY_REAL,
    count_row,
    exists_row,
    freq_row,
    holds_row,
    kc_of,
    kc_row,
    matches,
    n_significant,
    published8,
    published_row,
    real_rows,
    results,
    sigma_of,
)
from squeal.thesis.components import disc_model
from squeal.validation.published import published
from squeal.validation.table import ComparisonTable, compare

__all__ = ["free_disc_table", "material_table", "clear_caches"]


@cached_copy(maxsize=8)
def _free_disc(case):
    mat = pm.DISC_MATERIALS[case]
    d = disc_model(E_pa=mat["disc_E_pa"], rho=mat["disc_rho"], allow_extreme=mat.get("allow_extreme", False))
    fmax = 40000.0 if case == "rigid_disc" else 14000.0
    f = np.asarray(d.modes(0.0, fmax).freq_hz)
    o = d.classify(0.0, fmax).order
    return f, o


def _lowest_of_order(case, order):
    f, o = _free_disc(case)
    ff = np.sort(f[o == order])
    return float(ff[0]) if ff.size else None


def _max_order_below(case, fmax=12000.0):
    f, o = _free_disc(case)
    ks = [k for k in range(2, 30) if np.any((o == k) & (f < fmax))]
    return max(ks) if ks else 0


def free_disc_table() -> ComparisonTable:
    """Tables 8.1-8.3 and §8.7: free disc modes (inner edge pinned) for the three disc materials.

    Each printed mode is compared with our lowest mode of the same
    circumferential order (0 = axisymmetric, the thesis's "circumferential";
    1 = one nodal diameter, its "not diametral or circumferential"; the
    second row of Table 8.2 is that same one-diameter mode, as the frequency
    ratios of Tables 8.1 and 8.2 show, though it is labelled circumferential).
    """
    p = published(8)
    rows = []
    for grp, case in (("table8_1", "almmc"), ("table8_2", "e8000"), ("table8_3", "rigid_disc")):
        sel = p[p["group"] == grp]
        for key, r in sel.iterrows():
            k = int(r["order"])
            rows.append(published_row("freq_component", str(r["quantity"]), key, _lowest_of_order(case, k),
                           {"*": f"our lowest order-{k} mode of the {case} disc (deck density 7520 kg/m3)"}, "Hz",
                           missing=f"our {case} disc has no mode of order {k} in its band", digits=9))
    for key, case in (("mmc_max_order", "almmc"), ("base_max_order", "baseline")):
        rows.append(published_row("diametral_order", str(p.loc[key, "quantity"]), key, float(_max_order_below(case)),
                       {"*": "highest diametral order with a mode below 12 kHz"}, "-"))
    return compare("Tables 8.1-8.3: free disc modes of the Al-MMC, 8000 GPa and rigid discs", rows)


def material_table(res=None) -> ComparisonTable:
    """§8.7, Figs 8.10-8.12, §8.9, §9.1 (xiii): stability with the three disc materials."""
    res = results(res)
    rows = [count_row("Al-MMC: number of unstable modes", "mmc_n_unstable", n_significant(res, "almmc"), WHY_COUNT)]
    mm = matches(res, "almmc", study_references("almmc")[0])
    e = mm["X"]
    rows.append(kc_row("Al-MMC: first unstable K_c", "mmc_kc_lo", kc_of(e, "p_first"), WHY_KC))
    rows.append(freq_row("Al-MMC: frequency at onset", "mmc_f_lo", None if e is None else e["f_first_hz"], WHY_FREQ))
    rises = None if e is None else bool(e["f_last_hz"] > e["f_first_hz"] and e["p_at_max"] > e["p_first"])
    rows.append(holds_row("Al-MMC: frequency and real part rise with K_c (1 = holds)", "mmc_f_rises", rises,
                           "the matched mode rises in frequency and peaks after its onset",
                           "the matched mode does not rise (or there is none)"))
    f2d = _lowest_of_order("e8000", 2)
    s = res["e8000"].significant()
    rows.append(count_row("E = 8000 GPa: number of unstable modes", "e8000_n_unstable", n_significant(res, "e8000"), WHY_COUNT))
    rows.append(holds_row("E = 8000 GPa: all unstable modes below the 2nd diametral mode (1 = holds)",
                           "e8000_below_2d", bool(len(s)) and bool(s["f_max_hz"].max() < f2d),
                           f"all below our 2D at {f2d:.0f} Hz", f"a mode lies above our 2D at {f2d:.0f} Hz"))
    for b in (1, 2):
        lo, hi = published8(f"e8000_band{b}_lo")[0], published8(f"e8000_band{b}_hi")[0]
        hit = bool(np.any((s["f_max_hz"] >= lo) & (s["f_min_hz"] <= hi)))
        rows.append(holds_row(f"E = 8000 GPa: an unstable mode in {lo / 1e3:g}-{hi / 1e3:g} kHz (1 = holds)",
                               f"e8000_band{b}_lo", hit, "one of our significant modes overlaps the band",
                               "none of our significant modes overlaps the band"))
    mr = matches(res, "rigid_disc", study_references("rigid_disc")[0])
    for i in (1, 2, 3):
        e = mr[f"RD{i}"]
        rows.append(exists_row(f"rigid disc band {i}: has a counterpart (1 = yes)", f"rd{i}_f_lo", e))
        rows.append(freq_row(f"rigid disc band {i}: lower frequency", f"rd{i}_f_lo", None if e is None else e["f_min_hz"], WHY_FREQ))
        rows.append(freq_row(f"rigid disc band {i}: upper frequency", f"rd{i}_f_hi", None if e is None else e["f_max_hz"], WHY_FREQ))
        rows += real_rows(f"rigid disc band {i}: max real part", f"rd{i}_re_max", sigma_of(e), WHY_REAL)
    s = res["rigid_disc"].significant()
    ed = float(s["e_disc"].max()) if len(s) else None
    rows.append(holds_row("rigid disc: the disc carries < 1 % of the kinetic energy of every unstable mode (1 = holds)",
                           "rd_no_diametral", None if ed is None else ed < 0.01,
                           f"largest disc energy share {ed:.1e}" if ed is not None else "",
                           f"largest disc energy share {ed:.1e}" if ed is not None else "",
                           missing="none of our rigid-disc modes is unstable"))
    hits = []
    for n in ("baseline", "almmc", "e8000", "rigid_disc"):
        s = res[n].significant()
        hits.append(bool(np.any((s["f_max_hz"] >= 7000) & (s["f_min_hz"] <= 9000))))
    rows.append(holds_row("every disc material has an unstable mode in 7-9 kHz (1 = holds)", "disc_7_9k", all(hits),
                           "baseline, Al-MMC, 8000 GPa and rigid disc all do",
                           "not every material does: " + ", ".join(
                               n for n, h in zip(("baseline", "almmc", "e8000", "rigid_disc"), hits) if not h)))
    return compare("Sec 8.7, Figs 8.10-8.12: disc material (real parts sigma/2pi and sigma)", rows)


def clear_caches() -> None:
    """Empty this module's caches (the next call recomputes)."""
    for f in (_free_disc,):
        f.cache_clear()
