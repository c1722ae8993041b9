"""§8.2-8.3: the baseline of the studies and the friction-coefficient study.
"""

from __future__ import annotations

import numpy as np

from squeal.chapters.ch8 import studies as pm
from squeal.chapters.ch8.references import study_references
from squeal.chapters.ch8.rows import (
    NO_MODE,
    WHY_COUNT,
    WHY_MU,
    count_row,
    exists_row,
    freq_row,
    holds_row,
    matches,
    mu_row,
    n_significant,
    published8,
    published_row,
    real_rows,
    results,
)
from squeal.thesis.coupled import CoupledOptions
from squeal.validation.table import ComparisonTable, compare

__all__ = ["setup_table", "mu_table"]


# ----------------------------------------------------------------------------- setup
def setup_table(res=None) -> ComparisonTable:
    """§8.2: the baseline of the studies as our model uses it, and its number of unstable modes."""
    res = results(res)
    o = CoupledOptions()
    rows = [
        published_row("exact", "friction coefficient of the baseline", "mu_baseline", o.mu, {"*": "squeal.thesis.coupled default"}, "-"),
        published_row("exact", "support stiffness K_s", "ks_baseline", o.ks / 1e6,
           {"*": "K_s per pad: each pad's springs sum to K_s (primary reading, declared ch7-support-mode)"}, "MN/m"),
        published_row("exact", "abutment stiffness per spring node", "ka_node_baseline", o.abutment_stiffness / 1e6,
           {"*": "UX and UY spring at two nodes per ear (deck-abutments)"}, "MN/m"),
        published_row("exact", "abutment stiffness per pad end", "ka_ear_baseline", 2 * pm.BASELINE_ABUTMENT_N_PER_M / 1e6,
           {"*": "two nodes per end"}, "MN/m"),
        published_row("exact", "largest K_c of the sweeps", "kc_max", float(res["baseline"].values.max()) / 1e6,
           {"*": "50-600 MN/m grid"}, "MN/m"),
        count_row("baseline: number of unstable modes", "n_unstable_baseline", n_significant(res, "baseline"),
                   WHY_COUNT),
    ]
    return compare("Sec 8.2: baseline of the parametric studies", rows)


def _pair_before(res, name, e, value):
    """Frequencies at ``value`` of the two modes that coalesce at the start of episode ``e``.

    The pair is the two eigenvalues nearest the episode's first frequency at
    the grid point before it (both stable).  Each is followed back grid point
    by grid point to the eigenvalue nearest in frequency.  If that eigenvalue
    has a non-zero real part (|sigma| above the instability threshold: in this
    undamped system only a coalesced pair has one) the member has passed
    through another coalescence, after which which mode continues where is
    not defined, and None is returned for it.  Sorted (lower, upper).
    """
    t = res[name].table
    vals = res[name].values
    i1 = int(np.flatnonzero(np.isclose(vals, float(e["p_first"])))[0])
    i0 = int(np.flatnonzero(np.isclose(vals, value))[0]) if np.any(np.isclose(vals, value)) else None
    if i1 == 0 or i0 is None or i0 >= i1:
        return [None, None]
    by_pt = {k: g for k, g in t.groupby("point")}
    prev = by_pt[i1 - 1]
    start = np.sort(prev["f_hz"].to_numpy()[np.argsort(np.abs(prev["f_hz"].to_numpy() - float(e["f_first_hz"])))[:2]])
    out = []
    for f in start:
        ok = True
        for k in range(i1 - 1, i0 - 1, -1):
            g = by_pt[k]
            j = int(np.argmin(np.abs(g["f_hz"].to_numpy() - f)))
            f = float(g["f_hz"].iloc[j])
            if abs(float(g["sigma"].iloc[j])) > float(g["sigma_thr"].iloc[j]):
                ok = False
                break
        out.append(f if ok else None)
    return out


def _track_sigma_at(res, name, e, value):
    """sigma (1/s) of episode ``e``'s own unstable point at ``value`` (0 if it is not unstable there)."""
    p = res[name].points
    r = p[(p["track"] == e["track"]) & np.isclose(p["param"].astype(float), value)]
    return float(r["sigma"].iloc[0]) if len(r) else 0.0


def mu_table(res=None) -> ComparisonTable:
    """§8.3, Figs 8.1-8.4, §9.1 (ix): the friction-coefficient study at K_c = 300 (and 250) MN/m.

    Onsets are the exact coalescence points (:func:`squeal.chapters.ch8.studies.critical_value`);
    the thesis's "between 0.4 and 0.5" for mode A is compared as 0.45 with the
    tolerance covering the interval.  The pair frequencies "before
    coalescence" are our branch and partner at mu = 0.1, the thesis's first value.
    """
    res = results(res)
    name = "mu_kc300"
    refs, kw = study_references(name)
    mm = matches(res, name, refs, **kw)
    rows = [count_row("Kc = 300: number of unstable modes over mu = 0-0.7", "mu_n_unstable",
                       n_significant(res, name), WHY_COUNT)]
    for m in "ABC":
        e = mm[m]
        rows.append(exists_row(f"mode {m}: has an unstable counterpart (1 = yes)",
                            f"mu{m}_f_coal", e))
        onset = None if e is None else float(e["p_onset"])
        if m == "A":
            lo, hi = published8("muA_onset_lo")[0], published8("muA_onset_hi")[0]
            rows.append(mu_row("mode A: critical mu (thesis: between 0.4 and 0.5)", "muA_onset_hi",
                                onset, WHY_MU,
                                thesis=0.5 * (lo + hi)))
        else:
            rows.append(mu_row(f"mode {m}: critical mu", f"mu{m}_onset", onset,
                                WHY_MU))
        pair = [None, None] if e is None else _pair_before(res, name, e, 0.1)
        for j, c in enumerate(("lower", "upper")):
            why = {"*": "the member of our coalescing pair, followed back to mu = 0.1"}
            gone = (NO_MODE if e is None else "our member of the pair passes through another coalescence "
                    "before mu = 0.1 is reached, so no mode of ours continues it to mu = 0.1")
            rows.append(freq_row(f"mode {m}: {c} frequency of the pair at mu = 0.1", f"mu{m}_f{j + 1}",
                               pair[j], why, missing=gone))
        rows.append(freq_row(f"mode {m}: frequency at coalescence", f"mu{m}_f_coal",
                           None if e is None else float(e["f_onset_hz"]),
                           {"*": "our mode just past its exact onset"}))
        if m == "A":
            s05 = None if e is None else _track_sigma_at(res, name, e, 0.5)
            rows += real_rows("mode A: real part at mu = 0.5", "muA_re_05", s05,
                               {"*": "our matched branch at mu = 0.5 (0 if still stable)"})
            rows.append(mu_row("mode A: mu of the largest real part", "muA_mu_at_max",
                                None if e is None else float(e["p_at_max"]),
                                {"*": "grid value (0.025 steps) of our matched episode's maximum"}))
    for key, nm, lab in (("mu_crit_min", "mu_kc300", "Kc = 300"), ("mu_crit_min_kc250", "mu_kc250", "Kc = 250")):
        ep = res[nm].significant()
        p = np.where(np.isfinite(ep["p_onset"]), ep["p_onset"], ep["p_first"]) if len(ep) else []
        rows.append(mu_row(f"{lab}: minimum critical mu", key, float(np.min(p)) if len(p) else None,
                            {"*": "smallest exact onset among our significant modes"},
                            missing="none of our modes becomes unstable"))
    t = res[name].table
    band = (t["f_hz"] >= 2000) & (t["f_hz"] <= 11000)

    def smax(mu):
        g = t[band & np.isclose(t["param"], mu)]
        return float(g["sigma"].max())
    rows.append(holds_row("largest real part higher at mu = 0.7 than at 0.4 (1 = holds)", "mu_trend",
                           smax(0.7) > smax(0.4), "instability grows with mu", "it does not grow"))
    return compare("Sec 8.3, Figs 8.1-8.4: friction coefficient mu = 0-0.7 at Kc = 300 MN/m "
                   "(real parts sigma/2pi and sigma)", rows)
