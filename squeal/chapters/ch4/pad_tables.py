"""§4.4.1-4.4.3: the pad's FE, reduction and experiment tables.
"""

from __future__ import annotations

from squeal.chapters.ch4.pad import pad_modes, pad_pairing, thesis_pad_list
from squeal.chapters.ch4.pad_variants import PEG, pad_variants
from squeal.chapters.ch4.rows import base_label, claim_row, paired_rows, published4, published_row
from squeal.validation.published import published
from squeal.validation.table import ComparisonTable, compare

__all__ = ["pad_fe_table", "pad_reduction_table", "pad_experiment_table"]


def pad_fe_table(kind: str = "guyan") -> ComparisonTable:
    """§4.4.2: the thesis's (reduced) pad modes against ours, paired by label."""
    pp = pad_pairing()
    prov = thesis_pad_list("pad_fe")["provenance"].to_numpy()
    m = pad_modes(kind)
    rows = []
    for i, r in pp.iterrows():
        ours_lab = r[f"{kind}_label"]
        same = ours_lab is not None and base_label(r["thesis_label"]) == ours_lab
        note = {
            "IP": "our partner is an in-plane mode (transverse share below 0.5); compare its Guyan "
                  "shift with the thesis's reduced-vs-full gap for T2a (pad_reduction_table)",
        }.get(ours_lab, "")
        reason = {"*": ("same label" if same else f"paired by frequency order with our {ours_lab}")
                  + (f"; {note}" if note else "")}
        if r["thesis_label"] == "B3":
            pv = pad_variants()
            peg = pv.loc[PEG, "B3"]
            reason = {"*": "same label; the deck's literal MAT,2 for the 'peg' elements 315-318 is used; "
                           f"read as friction material (MAT 3) B3 falls to {peg:.0f} Hz "
                           f"({100 * (peg / r['thesis_hz'] - 1):+.1f} %, pad variants)"}
        if r["thesis_label"] == "T3" and ours_lab == "IP":
            reason = {"*": "paired by frequency order with our Guyan IP mode; the full model's partner "
                           f"by the same rule is our {r['full_label']} at {r['full_hz']:.0f} Hz "
                           f"({100 * (r['full_hz'] / r['thesis_hz'] - 1):+.1f} %): the deck's masters "
                           "mix our full IP and TE modes of this range, so the reduced and full partners "
                           "need not be one mode; the thesis calls its mode twisting: the pairing of "
                           "this group (T2-T3) is uncertain"}
        rows += paired_rows(r["thesis_label"], r["thesis_label"], [ours_lab], r["thesis_hz"], r[f"{kind}_hz"],
                             "freq_pad", prov[i], reason, "Hz")
    if kind == "guyan":
        v, src = published4("pad_fe_n_modes")
        n_ip = int((m["label"] == "IP").sum())
        rows.append(published_row("modes in 1-14 kHz", v, len(m), "count", src,
                         {"*": f"count of the reduced model in the band ({n_ip} of them in-plane, IP): "
                               + ", ".join(f"{lab} {f:.0f}" for lab, f in zip(m["label"], m["freq_hz"]))},
                         "-", sig=1))
    title = {"guyan": "Pad (§4.4.2): thesis reduced FE vs our Guyan reduction (SUBPAD1 masters)",
             "full": "Pad (§4.4.2): thesis reduced FE vs our full model"}[kind]
    return compare(title, rows)


def pad_reduction_table() -> ComparisonTable:
    """§4.6: reduced Householder vs full subspace for the pad's T2a mode."""
    pp = pad_pairing().set_index("thesis_label")
    rows = []
    full_t2, src = published4("pad_t2a_full_hz")
    t2 = pp.loc["T2"]
    rows += paired_rows("T2a, full model", "T2", [t2["full_label"]], full_t2, t2["full_hz"], "freq_pad", src,
                         {"*": f"our partner of T2a is the {t2['full_label']} mode; the thesis's "
                               "full solution shows T2a 12-14 % below its reduced value, and only our "
                               "in-plane modes move that much under the deck's masters"}, "Hz")
    red_t2 = float(published(4).loc["pad_fe_t2", "value"])
    for key, red, what in (("pad_fe_t2", red_t2, "§4.4.2 value 9579"),
                           ("derived_t2a_reduced", published4("derived_t2a_reduced")[0], "§4.6 implied 9479")):
        rows += paired_rows(f"T2a: reduced / full - 1 ({what})", "T2", [t2["full_label"], t2["guyan_label"]],
                             100 * (red / full_t2 - 1), t2["guyan_shift_pct"], "reduction_shift_pp", published4(key)[1],
                             {"*": "ours: Guyan onto the 247 SUBPAD1 masters; every transverse mode of ours "
                                   "shifts by less than 1.7 %"}, "%", sig=3)
    tw = pp.loc["T2b"]
    rows += paired_rows("T2b: reduced / full - 1", "T2b", [tw["full_label"], tw["guyan_label"]], 0.0,
                         tw["guyan_shift_pct"], "reduction_shift_pp", "§4.6 (line 1848): only T2a is quoted as moved",
                         "the thesis quotes a reduced/full gap for T2a alone; a transverse mode barely moves",
                         "%", sig=3)
    return compare("Pad: reduced vs full (§4.6)", rows)


def pad_experiment_table() -> ComparisonTable:
    """Table 4.3, §4.6, Fig 4.13: the pad against the experiment, reduced against reduced.

    Our Guyan-reduced modes (the counterpart of the thesis's reduced
    Householder results of §4.4.2) are paired with the experiment through the
    thesis FE modes (:func:`pad_pairing`); the T2a rows of §4.6 also use our
    full model.
    """
    pp = pad_pairing()
    rows = []
    ex = thesis_pad_list("pad_exp").set_index("label")
    for _, r in pp.iterrows():
        if r["exp_label"] is None:
            continue
        e = r["exp_hz"]
        rows += paired_rows(f"{r['thesis_label']}: (FE - exp) / exp", r["thesis_label"], [r["guyan_label"]],
                             100 * (r["thesis_hz"] / e - 1), 100 * (r["guyan_hz"] / e - 1), "error_vs_exp_pp_pad",
                             str(ex.loc[r["exp_label"], "provenance"]),
                             {"*": "thesis FE and ours, both reduced onto the deck masters, against the "
                                   "same measurement"}, "%", sig=3)
    e_t2, _ = published4("pad_exp_t2a")
    t2 = pp.set_index("thesis_label").loc["T2"]
    v, src = published4("pad_t2a_reduced_diff_hz")
    rows += paired_rows("T2a: reduced FE - experiment", "T2", [t2["guyan_label"]], v, t2["guyan_hz"] - e_t2,
                         "error_vs_exp_hz_pad", src,
                         "ours: Guyan-reduced partner minus Table 4.3's 8770 Hz; the thesis's 529 Hz and "
                         "5.90 % imply an experimental 8950 Hz, not 8770", "Hz", scale=e_t2)
    v, src = published4("pad_t2a_full_diff_hz")
    rows += paired_rows("T2a: experiment - full FE", "T2", [t2["full_label"]], v, e_t2 - t2["full_hz"],
                         "error_vs_exp_hz_pad", src,
                         "561 Hz is 8950 - 8389 (the implied reference); from 8770 it would be 381 Hz",
                         "Hz", scale=e_t2)
    _, src = published4("pad_claim_be_missing")
    full = pad_modes("full")
    rows.append(claim_row("no FE mode for the bent-ears mode (BE)", "BE" not in set(full["label"]), src,
                       "our rule finds no BE mode in 1-14 kHz either; our ear-dominated modes twist the ears"))
    _, src = published4("pad_claim_others_lt5")
    paired = pp[pp["exp_label"].notna() & (pp["thesis_label"] != "T2")]
    dev = (100 * (paired["guyan_hz"] / paired["exp_hz"] - 1)).abs()
    tdev = (100 * (paired["thesis_hz"] / paired["exp_hz"] - 1)).abs()
    rows.append(claim_row("all modes but T2a within 5 % of the experiment", bool((dev < 5).all()), src,
                       {"*": "ours: " + ", ".join(f"{lab} {d:.1f} %" for lab, d in
                                                  zip(paired["thesis_label"], dev))
                             + "; the thesis's own §4.4.2 values give "
                             + ", ".join(f"{lab} {d:.1f} %" for lab, d in zip(paired["thesis_label"], tdev)
                                         if d >= 5)
                             + ": the claim fails for the thesis's printed numbers as well"}))
    return compare("Pad against the experiment (Table 4.3, §4.6)", rows)
