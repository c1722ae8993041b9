"""§8.4-8.6: the abutment, pressure-distribution and rigid-pad studies.
"""

from __future__ import annotations

import numpy as np

from squeal.chapters.ch8.references import study_references
from squeal.chapters.ch8.rows import (
    TWO_PI,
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
    max_sigma,
    n_significant,
    real_rows,
    results,
    sigma_of,
)
from squeal.thesis.matching import mode_matches
from squeal.validation.table import ComparisonTable, compare

__all__ = ["abutment_table", "distribution_table", "rigid_pads_table"]


# ----------------------------------------------------------------------------- 8.4 abutments
def abutment_table(res=None) -> ComparisonTable:
    """§8.4, Figs 8.5-8.6, §9.1 (xi): abutment stiffness 0.0024 and 2400 MN/m per pad end.

    Mode F is the significant episode nearest the stated 10.1-10.6 kHz band
    (8 % gate, no K_c term).
    """
    res = results(res)
    F = {n: matches(res, n, study_references(n)[0])["F"] for n in ("abutment_low", "baseline", "abutment_high")}
    sig_low = res["abutment_low"].significant()
    rows = [count_row("0.0024 MN/m: number of unstable modes", "ka_low_n_unstable",
                       n_significant(res, "abutment_low"), WHY_COUNT),
            holds_row("0.0024 MN/m: all unstable modes above 5 kHz (1 = holds)", "ka_low_f_min",
                       None if sig_low.empty else bool(sig_low["f_min_hz"].min() > 5000.0),
                       "every significant mode lies above 5 kHz", "a significant mode lies below 5 kHz")]
    rows += real_rows("0.0024 MN/m: mode F max real part", "ka_low_F_re_max", sigma_of(F["abutment_low"]), WHY_REAL)
    rows += real_rows("2.4 MN/m (baseline): mode F max real part", "ka_base_F_re_max", sigma_of(F["baseline"]), WHY_REAL)
    grows = None if F["abutment_low"] is None or F["baseline"] is None else \
        float(F["baseline"]["max_sigma"]) > float(F["abutment_low"]["max_sigma"])
    rows.append(holds_row("mode F real part grows from 0.0024 to 2.4 MN/m (1 = holds)", "ka_base_F_re_max", grows,
                           "F is more unstable with the baseline abutments",
                           "F is not more unstable with the baseline abutments",
                           missing="mode F is not among our significant unstable modes in one of the two cases"))
    rows.append(kc_row("2400 MN/m: mode F first unstable K_c", "ka_high_F_kc_lo",
                        kc_of(F["abutment_high"], "p_first"), WHY_KC))
    rows.append(kc_row("2.4 MN/m: mode F first unstable K_c", "ka_base_F_kc_lo", kc_of(F["baseline"], "p_first"),
                        WHY_KC))

    def width(name):
        s = res[name].significant()
        step = np.diff(res[name].values).min()
        return float(((s["p_last"] - s["p_first"]) + step).mean()) / 1e6 if len(s) else 0.0
    rows.append(holds_row("2400 MN/m: mean unstable K_c range narrower than at 2.4 (1 = holds)",
                           "ka_high_narrower", width("abutment_high") < width("baseline"),
                           f"mean range {width('abutment_high'):.0f} vs {width('baseline'):.0f} MN/m",
                           f"mean range {width('abutment_high'):.0f} vs {width('baseline'):.0f} MN/m"))
    rows.append(holds_row("2400 MN/m: largest real part above that at 2.4 (1 = holds)", "ka_high_larger_re",
                           max_sigma(res, "abutment_high") > max_sigma(res, "baseline"),
                           f"{max_sigma(res, 'abutment_high') / TWO_PI:.1f} vs {max_sigma(res, 'baseline') / TWO_PI:.1f} (sigma/2pi)",
                           f"{max_sigma(res, 'abutment_high') / TWO_PI:.1f} vs {max_sigma(res, 'baseline') / TWO_PI:.1f} (sigma/2pi)"))
    return compare("Sec 8.4, Figs 8.5-8.6: abutment stiffness 0.0024 / 2.4 / 2400 MN/m per pad end", rows)


# ----------------------------------------------------------------------------- 8.5 distribution
def distribution_table(res=None) -> ComparisonTable:
    """§8.5, Figs 8.7-8.8, §9.1 (x): uniform and trailing-edge biased contact stiffness.

    Letters C-F are the Chapter 7 modes: reference frequency the mid-point of
    their Table 7.1 range, reference K_c the range §8.5 states.
    """
    res = results(res)
    rows = []
    mu_ = matches(res, "uniform", study_references("uniform")[0])
    rows.append(count_row("uniform: number of unstable modes", "uni_n_unstable", n_significant(res, "uniform"), WHY_COUNT))
    rows.append(exists_row("uniform: mode D (very narrow) has a counterpart (1 = yes)", "uni_n_unstable", mu_["D"]))
    for m in "CF":
        rows.append(exists_row(f"uniform: mode {m} has a counterpart (1 = yes)", f"uni_{m}_kc_lo", mu_[m]))
        rows.append(kc_row(f"uniform: mode {m} first unstable K_c", f"uni_{m}_kc_lo", kc_of(mu_[m], "p_first"), WHY_KC))
        rows.append(kc_row(f"uniform: mode {m} last unstable K_c", f"uni_{m}_kc_hi", kc_of(mu_[m], "p_last"), WHY_KC))
    rows += real_rows("uniform: mode C max real part", "uni_re_max", sigma_of(mu_["C"]), WHY_REAL)
    rows += real_rows("uniform: largest real part (discussion)", "disc_re_uni", max_sigma(res, "uniform"),
                       {"*": "largest among our significant modes"})
    mt = matches(res, "trailing", study_references("trailing")[0])
    rows.append(count_row("trailing: number of unstable modes", "trl_n_unstable", n_significant(res, "trailing"), WHY_COUNT))
    for m in "DEC":
        rows.append(exists_row(f"trailing: mode {m} has a counterpart (1 = yes)", f"trl_{m}_kc_lo", mt[m]))
        rows.append(kc_row(f"trailing: mode {m} first unstable K_c", f"trl_{m}_kc_lo", kc_of(mt[m], "p_first"), WHY_KC))
        rows.append(kc_row(f"trailing: mode {m} last unstable K_c", f"trl_{m}_kc_hi", kc_of(mt[m], "p_last"), WHY_KC))
    rows += real_rows("trailing: mode C max real part", "trl_re_max", sigma_of(mt["C"]), WHY_REAL)
    rows += real_rows("trailing: largest real part (discussion)", "disc_re_trl", max_sigma(res, "trailing"),
                       {"*": "largest among our significant modes"})
    rows.append(holds_row("trailing: mode F absent (1 = holds)", "trl_no_F", mt["F"] is None,
                           "no significant mode of ours near F's 10.2-10.4 kHz",
                           "we still find a significant mode at F's frequency"))
    c_base = mode_matches(24.0).get("C")
    rows += real_rows("leading (baseline): mode C max real part", "lead_re_max",
                       None if c_base is None else float(c_base["max_sigma"]),
                       {"*": "our Ch 7 mode C (squeal.chapters.ch7.tables)"})
    rows += real_rows("leading (baseline): largest real part (discussion)", "disc_re_lead",
                       max_sigma(res, "baseline"), {"*": "largest among our significant modes"})
    order = max_sigma(res, "uniform") > max_sigma(res, "baseline") > max_sigma(res, "trailing")
    rows.append(holds_row("largest real part: uniform > leading > trailing (1 = holds)", "dist_order", order,
                           "the uniform distribution is the most unstable, trailing-edge bias the least",
                           "the ordering of the largest real parts differs"))
    return compare("Sec 8.5, Figs 8.7-8.8: contact stiffness distribution (real parts sigma/2pi and sigma)", rows)


# ----------------------------------------------------------------------------- 8.6 rigid pads
def rigid_pads_table(res=None) -> ComparisonTable:
    """§8.6, Fig 8.9, §9.1 (xii): inflexible pads (both pad moduli x 1e3 here, x 1e9 in the thesis)."""
    res = results(res)
    mm = matches(res, "rigid_pads", study_references("rigid_pads")[0])
    rows = [count_row("rigid pads: number of unstable modes", "rp_n_unstable", n_significant(res, "rigid_pads"), WHY_COUNT)]
    rows.append(exists_row("mode at 4227 Hz has a counterpart (1 = yes)", "rp_R1_f", mm["R1"]))
    rows.append(freq_row("mode at 4227 Hz: frequency", "rp_R1_f", None if mm["R1"] is None else
                       0.5 * (mm["R1"]["f_first_hz"] + mm["R1"]["f_last_hz"]), WHY_FREQ))
    rows += real_rows("mode at 4227 Hz: max real part", "rp_R1_re_max", sigma_of(mm["R1"]), WHY_REAL)
    rows.append(exists_row("mode at 6253-6387 Hz has a counterpart (1 = yes)", "rp_R2_f_lo", mm["R2"]))
    rows.append(freq_row("mode at 6253-6387 Hz: lower frequency", "rp_R2_f_lo",
                       None if mm["R2"] is None else mm["R2"]["f_min_hz"], WHY_FREQ))
    rows.append(freq_row("mode at 6253-6387 Hz: upper frequency", "rp_R2_f_hi",
                       None if mm["R2"] is None else mm["R2"]["f_max_hz"], WHY_FREQ))
    rows += real_rows("mode at 6253-6387 Hz: max real part", "rp_R2_re_max", sigma_of(mm["R2"]), WHY_REAL)
    s = res["rigid_pads"].significant()
    wmax = float((s["p_last"] - s["p_first"]).max()) / 1e6 if len(s) else 0.0
    rows.append(holds_row("every unstable mode spans at most 50 MN/m of K_c (1 = holds)", "rp_kc_width",
                           wmax <= 50.0, f"widest unstable range {wmax:.0f} MN/m (50 MN/m grid)",
                           f"widest unstable range {wmax:.0f} MN/m (50 MN/m grid)"))
    rows.append(holds_row("rigid pads lower the largest real part (1 = holds)", "rp_less_unstable",
                           max_sigma(res, "rigid_pads") < max_sigma(res, "baseline"),
                           f"{max_sigma(res, 'rigid_pads') / TWO_PI:.1f} vs {max_sigma(res, 'baseline') / TWO_PI:.1f} (sigma/2pi)",
                           f"{max_sigma(res, 'rigid_pads') / TWO_PI:.1f} vs {max_sigma(res, 'baseline') / TWO_PI:.1f} (sigma/2pi)"))
    return compare("Sec 8.6, Fig 8.9: rigid pads (real parts sigma/2pi and sigma)", rows)
