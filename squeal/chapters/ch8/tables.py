"""Chapter 8 replication: the thesis-versus-replication tables of the parametric studies.

Each function recomputes one group of published Chapter 8 numbers
(``data/ch8_published.csv``) from the study results of
:func:`squeal.chapters.ch8.studies.run_cases` (or, for the free discs, directly) and
returns a :class:`squeal.validation.table.ComparisonTable`.  The notebook
``book/ch8_parametric.ipynb`` prints them; ``tests/test_verdicts.py`` checks
that every status follows from the rules of :mod:`squeal.validation.table`.

Which of our unstable modes is the thesis's mode X?
    Within each study our unstable *episodes* (one unstable mode followed by mode
    shape over the grid, :func:`squeal.thesis.coupled_analysis.unstable_episodes`) with
    max sigma/2pi >= 10 1/s are assigned one-to-one to the thesis's modes by
    :func:`squeal.thesis.matching.assign_episodes`: cost ``|df|/f + 0.5 |dp| / span`` with an
    8 % frequency gate, as in Chapter 7.  The thesis's reference frequency of a
    lettered mode C-F of §8.4-8.5 is the mid-point of its Table 7.1 range (the
    Chapter 8 figures are lost; the letters refer to the Chapter 7 modes), the
    reference K_c the mid-point of the range Chapter 8 states (none where it
    states none).  In the friction study (§8.3, where the thesis reuses the
    letters A-C) the reference is the stated coalescence frequency and onset mu
    (span 0.6), with our exact onsets.  In the rotation study M, N, O, P are identified by the disc
    mode they are made of (:func:`squeal.chapters.ch8.studies.rotation_summary`).

A thesis mode without a counterpart among ours gets ``differs`` (no
counterpart) rows for its numbers, and so does a stated trend of such a mode.

Tolerances: the kinds of ``data/tolerances.csv`` (:func:`squeal.validation.tolerances`,
where each is justified, shared with Chapter 7): ``kc_grid`` (one step of the
thesis's 50 MN/m grid), ``critical_mu`` (0.05), ``freq_coupled`` (3 %),
``freq_component`` (free and slotted discs, 3 %), ``real_part`` (25 %, at least
5 1/s), ``freq_split`` (25 %: frequency splits are second-order quantities),
``angle`` (6 deg, peak angles compared modulo 30 deg), ``count`` and
``diametral_order`` (any other count or order differs), ``exact`` (set-up),
``claim`` (trend rows, "1 = holds").

Real parts: the thesis prints ANSYS output, most likely sigma/2pi; every
maximum real part is compared as sigma/2pi and, in a second row, as sigma.

Rotation angles: our slots are whole 6-degree element sectors from theta = 0,
so at our 0 deg a slot axis is 27 deg ahead of the pad centreline (33 deg
behind) rather than the thesis's 30 deg (declared deviation ``ch7-slots``):
our angle ``a`` is the thesis's ``a + 3`` deg, and peak angles are shifted by
that before comparing.
"""

from __future__ import annotations

from functools import partial

import numpy as np

from squeal.chapters.caching import cached_copy
from squeal.chapters.ch8 import studies as pm
from squeal.thesis.components import disc_model
from squeal.thesis.coupled import CoupledOptions
from squeal.thesis.matching import assign_episodes, mode_matches
from squeal.validation.published import published, published_value, published_values, unstable_range
from squeal.validation.table import NO_COUNTERPART, ComparisonTable, Row, compare, row
from squeal.validation.tolerances import round_sig

__all__ = [
    "clear_caches",
    "THESIS_ANGLE_OFFSET_DEG",
    "SLOT_COUNTS",
    "results",
    "matches",
    "ch7_mid_frequency",
    "abutment_boxes",
    "thesis_max_real_parts",
    "slotted_doublets",
    "mu_references",
    "setup_table",
    "mu_table",
    "abutment_table",
    "distribution_table",
    "rigid_pads_table",
    "free_disc_table",
    "material_table",
    "slots_table",
    "slots_variant_table",
    "rotation_table",
    "all_tables",
    "results_form",
]

#: Thesis rotation angle minus ours (slot axis 30 deg vs our 27 deg ahead of the pad centre).
THESIS_ANGLE_OFFSET_DEG = 3.0
#: Slot numbers of Table 8.4 (0 = plain disc).
SLOT_COUNTS = (0, 4, 5, 6, 10, 12)
#: The friction-path radius of the rubbing-path slot variant (inner edge of the pad face), m.
RUBBING_R_MIN_M = 0.0895
_TWO_PI = 2 * np.pi


def _sig(x, digits=6):
    return round_sig(x, digits)


_pv = partial(published_value, 8)


@cached_copy(maxsize=1)
def _default_results():
    return pm.run_cases(pm.study_cases())


def results(res=None) -> dict:
    """``res`` or, if None, every study case run serially in this process (cached)."""
    return _default_results() if res is None else res


def ch7_mid_frequency(letter: str) -> float:
    """Mid-point (Hz) of thesis mode ``letter``'s Table 7.1 frequency range.

    The reference frequency of the lettered modes C-F of §8.4-8.5 (the Chapter 8
    figures are lost; the letters refer to the Chapter 7 modes).

    Parameters
    ----------
    letter : str
        A Table 7.1 mode, ``'A'`` ... ``'F'``.

    Examples
    --------
    >>> ch7_mid_frequency("C")
    8027.0
    """
    _, _, lo, hi = unstable_range(7, f"{letter}_")
    return 0.5 * (lo + hi)


def abutment_boxes() -> dict:
    """§8.4: the thesis's band of mode F from its stated onset, per abutment case (Fig 8.5).

    Returns
    -------
    dict
        ``{case: {"F": (kc_lo, kc_hi, f_lo, f_hi)}}`` (MN/m, Hz): the onset of F at
        the baseline (also shown for the softest abutment, for which the thesis
        states none) and at 2400 MN/m per end, to the end of the sweeps
        (``kc_max``), over the stated 10.1-10.6 kHz.

    Examples
    --------
    >>> abutment_boxes()["abutment_high"]
    {'F': (300.0, 600.0, 10100.0, 10600.0)}
    """
    base, high, kc_max, f_lo, f_hi = published_values(
        8, ["ka_base_F_kc_lo", "ka_high_F_kc_lo", "kc_max", "ka_F_f_lo", "ka_F_f_hi"])
    return {"abutment_low": {"F": (base, kc_max, f_lo, f_hi)}, "baseline": {"F": (base, kc_max, f_lo, f_hi)},
            "abutment_high": {"F": (high, kc_max, f_lo, f_hi)}}


def thesis_max_real_parts() -> dict:
    """The thesis's largest printed real part (sigma/2pi, 1/s) of each Chapter 8 case that gives one.

    Returns
    -------
    dict
        ``{case: value}``: baseline (leading-edge biased), uniform, trailing,
        rigid pads (its first mode) and rigid disc (the largest of its three bands).

    Examples
    --------
    >>> thesis_max_real_parts()
    {'baseline': 107.0, 'uniform': 175.0, 'trailing': 70.0, 'rigid_pads': 42.0, 'rigid_disc': 245.0}
    """
    lead, uni, trl, rp, *rd = published_values(
        8, ["lead_re_max", "uni_re_max", "trl_re_max", "rp_R1_re_max", "rd1_re_max", "rd2_re_max", "rd3_re_max"])
    return {"baseline": lead, "uniform": uni, "trailing": trl, "rigid_pads": rp, "rigid_disc": max(rd)}


# ----------------------------------------------------------------------------- rows
#: Why a thesis mode has no counterpart, unless a row says otherwise.
_NO_MODE = "none of our significant unstable modes lies within 8 % of its frequency"


def _missing(x) -> bool:
    return x is None or not np.isfinite(float(x))


def _r(kind, q, key, ours, why, unit, sig=4, thesis=None, missing=_NO_MODE, digits=6):
    """A row of ``kind`` for published ``key``; without a value of ours a no-counterpart row (``missing``: why)."""
    v, src = _pv(key)
    v = v if thesis is None else thesis
    if _missing(ours):
        return row(kind, q, v, None, source=src, reason=f"{NO_COUNTERPART}: {missing}", unit=unit, sig=sig,
                   no_counterpart=True)
    return row(kind, q, v, round_sig(float(ours), digits), source=src, reason=why, unit=unit, sig=sig)


def _row_kc(q, key, ours_mn, why, missing=_NO_MODE):
    return _r("kc_grid", q, key, ours_mn, why, "MN/m", missing=missing)


def _row_f(q, key, ours, why, missing=_NO_MODE):
    return _r("freq_coupled", q, key, ours, why, "Hz", missing=missing)


def _rows_real(q, key, ours_sigma, why, missing=_NO_MODE):
    """Two rows: the real part as sigma/2pi (primary) and as sigma."""
    a = None if _missing(ours_sigma) else ours_sigma / _TWO_PI
    return [_r("real_part", f"{q} as sigma/2pi", key, a, why, "1/s", sig=3, missing=missing),
            _r("real_part", f"{q} as sigma", key, ours_sigma,
               {"*": "the same real part read as sigma (1/s), the other convention"}, "1/s", sig=3, missing=missing)]


def _row_count(q, key, ours, why):
    return _r("count", q, key, float(ours), why, "-")


def _row_mu(q, key, ours, why, thesis=None, missing=_NO_MODE):
    return _r("critical_mu", q, key, None if _missing(ours) else round(float(ours), 3), why, "-", sig=3,
              thesis=thesis, missing=missing)


def _row_holds(q, key, holds, yes, no, missing=_NO_MODE):
    """A stated trend: thesis 1 (stated), ours 1 (holds) / 0 (None: no counterpart); provenance from ``key``."""
    return _r("claim", q, key, None if holds is None else float(bool(holds)), {"reproduced": yes, "differs": no},
              "-", thesis=1.0, missing=missing)


_WHY_KC = {"reproduced": "within one 50 MN/m step (the thesis's value is known to one step of its grid)",
           "close": "two or three steps away", "differs": "our instability sets in / ends at another K_c"}
_WHY_F = {"reproduced": "matched mode within 3 %", "close": "matched mode, 3-9 % away",
          "differs": "matched mode at another frequency"}
_WHY_RE = {"reproduced": "real part within tolerance", "close": "same order, off by 25-75 %",
           "differs": "real part differs: growth rates depend on the coalescence details"}
_WHY_N = {"*": "significant episodes (max sigma/2pi >= 10 1/s) in 2-11 kHz"}
_WHY_MU = {"*": "exact coalescence point of our matched mode (root finding); the thesis's value is known to half "
                "its 0.1 mu step"}


def matches(res: dict, name: str, refs: dict, kc_span=550e6, use_onset=False) -> dict:
    """Thesis label -> our episode (a row Series of ``res[name].episodes``) or None."""
    ep = res[name].episodes.copy()
    if use_onset and "p_onset" in ep:
        ep["p_first"] = np.where(np.isfinite(ep["p_onset"]), ep["p_onset"], ep["p_first"])
    m = assign_episodes(ep, refs, kc_span=kc_span)
    return {k: (None if j is None else res[name].episodes.loc[j]) for k, j in m.items()}


def _n_sig(res, name):
    return int(res[name].significant().shape[0])


def _max_sigma(res, name):
    s = res[name].significant()
    return float(s["max_sigma"].max()) if len(s) else 0.0


def _exists(q, key, e):
    _, src = _pv(key)
    return Row(q, 1.0, 0.0 if e is None else 1.0, kind="claim", source=src,
               reason={"reproduced": "one of our significant unstable modes matches (8 % gate)",
                       "differs": _NO_MODE}, unit="-")


def _kc(e, col):
    return None if e is None else float(e[col]) / 1e6


def _sg(e, col="max_sigma"):
    return None if e is None else float(e[col])


# ----------------------------------------------------------------------------- setup
def setup_table(res=None) -> ComparisonTable:
    """§8.2: the baseline of the studies as our model uses it, and its number of unstable modes."""
    res = results(res)
    o = CoupledOptions()
    rows = [
        _r("exact", "friction coefficient of the baseline", "mu_baseline", o.mu, {"*": "squeal.thesis.coupled default"}, "-"),
        _r("exact", "support stiffness K_s", "ks_baseline", o.ks / 1e6,
           {"*": "K_s per pad: each pad's springs sum to K_s (primary reading, declared ch7-support-mode)"}, "MN/m"),
        _r("exact", "abutment stiffness per spring node", "ka_node_baseline", o.abutment_stiffness / 1e6,
           {"*": "UX and UY spring at two nodes per ear (deck-abutments)"}, "MN/m"),
        _r("exact", "abutment stiffness per pad end", "ka_ear_baseline", 2 * pm.BASELINE_ABUTMENT_N_PER_M / 1e6,
           {"*": "two nodes per end"}, "MN/m"),
        _r("exact", "largest K_c of the sweeps", "kc_max", float(res["baseline"].values.max()) / 1e6,
           {"*": "50-600 MN/m grid"}, "MN/m"),
        _row_count("baseline: number of unstable modes", "n_unstable_baseline", _n_sig(res, "baseline"),
                   _WHY_N),
    ]
    return compare("Sec 8.2: baseline of the parametric studies", rows)


# ----------------------------------------------------------------------------- 8.3 mu
def mu_references() -> dict:
    """The §8.3 friction study's thesis modes A-C as references for :func:`matches`.

    The thesis reuses the letters A-C in §8.3 for the modes that coalesce as mu
    grows at K_c = 300 MN/m; each is referred to by its stated coalescence
    frequency and its onset mu (mode A: the mid-point of "between 0.4 and 0.5"),
    compared at the episode's first unstable point (``at='first'``), all from
    ``data/ch8_published.csv``.

    Returns
    -------
    dict
        ``{letter: dict(f=Hz, p=mu, at='first')}``, a new dict on every call.

    Examples
    --------
    >>> mu_references()["A"]
    {'f': 5975.0, 'p': 0.45, 'at': 'first'}
    """
    onset = {"A": 0.5 * (_pv("muA_onset_lo")[0] + _pv("muA_onset_hi")[0]),
             "B": _pv("muB_onset")[0], "C": _pv("muC_onset")[0]}
    return {m: dict(f=_pv(f"mu{m}_f_coal")[0], p=onset[m], at="first") for m in "ABC"}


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
    mm = matches(res, name, mu_references(), kc_span=0.6, use_onset=True)
    rows = [_row_count("Kc = 300: number of unstable modes over mu = 0-0.7", "mu_n_unstable",
                       _n_sig(res, name), _WHY_N)]
    for m in "ABC":
        e = mm[m]
        rows.append(_exists(f"mode {m}: has an unstable counterpart (1 = yes)",
                            f"mu{m}_f_coal", e))
        onset = None if e is None else float(e["p_onset"])
        if m == "A":
            lo, hi = _pv("muA_onset_lo")[0], _pv("muA_onset_hi")[0]
            rows.append(_row_mu("mode A: critical mu (thesis: between 0.4 and 0.5)", "muA_onset_hi",
                                onset, _WHY_MU,
                                thesis=0.5 * (lo + hi)))
        else:
            rows.append(_row_mu(f"mode {m}: critical mu", f"mu{m}_onset", onset,
                                _WHY_MU))
        pair = [None, None] if e is None else _pair_before(res, name, e, 0.1)
        for j, c in enumerate(("lower", "upper")):
            why = {"*": "the member of our coalescing pair, followed back to mu = 0.1"}
            gone = (_NO_MODE if e is None else "our member of the pair passes through another coalescence "
                    "before mu = 0.1 is reached, so no mode of ours continues it to mu = 0.1")
            rows.append(_row_f(f"mode {m}: {c} frequency of the pair at mu = 0.1", f"mu{m}_f{j + 1}",
                               pair[j], why, missing=gone))
        rows.append(_row_f(f"mode {m}: frequency at coalescence", f"mu{m}_f_coal",
                           None if e is None else float(e["f_onset_hz"]),
                           {"*": "our mode just past its exact onset"}))
        if m == "A":
            s05 = None if e is None else _track_sigma_at(res, name, e, 0.5)
            rows += _rows_real("mode A: real part at mu = 0.5", "muA_re_05", s05,
                               {"*": "our matched branch at mu = 0.5 (0 if still stable)"})
            rows.append(_row_mu("mode A: mu of the largest real part", "muA_mu_at_max",
                                None if e is None else float(e["p_at_max"]),
                                {"*": "grid value (0.025 steps) of our matched episode's maximum"}))
    for key, nm, lab in (("mu_crit_min", "mu_kc300", "Kc = 300"), ("mu_crit_min_kc250", "mu_kc250", "Kc = 250")):
        ep = res[nm].significant()
        p = np.where(np.isfinite(ep["p_onset"]), ep["p_onset"], ep["p_first"]) if len(ep) else []
        rows.append(_row_mu(f"{lab}: minimum critical mu", key, float(np.min(p)) if len(p) else None,
                            {"*": "smallest exact onset among our significant modes"},
                            missing="none of our modes becomes unstable"))
    t = res[name].table
    band = (t["f_hz"] >= 2000) & (t["f_hz"] <= 11000)

    def smax(mu):
        g = t[band & np.isclose(t["param"], mu)]
        return float(g["sigma"].max())
    rows.append(_row_holds("largest real part higher at mu = 0.7 than at 0.4 (1 = holds)", "mu_trend",
                           smax(0.7) > smax(0.4), "instability grows with mu", "it does not grow"))
    return compare("Sec 8.3, Figs 8.1-8.4: friction coefficient mu = 0-0.7 at Kc = 300 MN/m "
                   "(real parts sigma/2pi and sigma)", rows)


# ----------------------------------------------------------------------------- 8.4 abutments
def _f_refs(letter, kc_mid=None):
    return {letter: dict(f=ch7_mid_frequency(letter), p=None if kc_mid is None else kc_mid * 1e6)}


def abutment_table(res=None) -> ComparisonTable:
    """§8.4, Figs 8.5-8.6, §9.1 (xi): abutment stiffness 0.0024 and 2400 MN/m per pad end.

    Mode F is the significant episode nearest the stated 10.1-10.6 kHz band
    (8 % gate, no K_c term).
    """
    res = results(res)
    f_ref = {"F": dict(f=0.5 * (_pv("ka_F_f_lo")[0] + _pv("ka_F_f_hi")[0]), p=None)}
    F = {n: matches(res, n, f_ref)["F"] for n in ("abutment_low", "baseline", "abutment_high")}
    sig_low = res["abutment_low"].significant()
    rows = [_row_count("0.0024 MN/m: number of unstable modes", "ka_low_n_unstable",
                       _n_sig(res, "abutment_low"), _WHY_N),
            _row_holds("0.0024 MN/m: all unstable modes above 5 kHz (1 = holds)", "ka_low_f_min",
                       None if sig_low.empty else bool(sig_low["f_min_hz"].min() > 5000.0),
                       "every significant mode lies above 5 kHz", "a significant mode lies below 5 kHz")]
    rows += _rows_real("0.0024 MN/m: mode F max real part", "ka_low_F_re_max", _sg(F["abutment_low"]), _WHY_RE)
    rows += _rows_real("2.4 MN/m (baseline): mode F max real part", "ka_base_F_re_max", _sg(F["baseline"]), _WHY_RE)
    grows = None if F["abutment_low"] is None or F["baseline"] is None else \
        float(F["baseline"]["max_sigma"]) > float(F["abutment_low"]["max_sigma"])
    rows.append(_row_holds("mode F real part grows from 0.0024 to 2.4 MN/m (1 = holds)", "ka_base_F_re_max", grows,
                           "F is more unstable with the baseline abutments",
                           "F is not more unstable with the baseline abutments",
                           missing="mode F is not among our significant unstable modes in one of the two cases"))
    rows.append(_row_kc("2400 MN/m: mode F first unstable K_c", "ka_high_F_kc_lo",
                        _kc(F["abutment_high"], "p_first"), _WHY_KC))
    rows.append(_row_kc("2.4 MN/m: mode F first unstable K_c", "ka_base_F_kc_lo", _kc(F["baseline"], "p_first"),
                        _WHY_KC))

    def width(name):
        s = res[name].significant()
        step = np.diff(res[name].values).min()
        return float(((s["p_last"] - s["p_first"]) + step).mean()) / 1e6 if len(s) else 0.0
    rows.append(_row_holds("2400 MN/m: mean unstable K_c range narrower than at 2.4 (1 = holds)",
                           "ka_high_narrower", width("abutment_high") < width("baseline"),
                           f"mean range {width('abutment_high'):.0f} vs {width('baseline'):.0f} MN/m",
                           f"mean range {width('abutment_high'):.0f} vs {width('baseline'):.0f} MN/m"))
    rows.append(_row_holds("2400 MN/m: largest real part above that at 2.4 (1 = holds)", "ka_high_larger_re",
                           _max_sigma(res, "abutment_high") > _max_sigma(res, "baseline"),
                           f"{_max_sigma(res, 'abutment_high') / _TWO_PI:.1f} vs {_max_sigma(res, 'baseline') / _TWO_PI:.1f} (sigma/2pi)",
                           f"{_max_sigma(res, 'abutment_high') / _TWO_PI:.1f} vs {_max_sigma(res, 'baseline') / _TWO_PI:.1f} (sigma/2pi)"))
    return compare("Sec 8.4, Figs 8.5-8.6: abutment stiffness 0.0024 / 2.4 / 2400 MN/m per pad end", rows)


# ----------------------------------------------------------------------------- 8.5 distribution
def _dist_refs(name):
    if name == "uniform":
        return {"C": dict(f=ch7_mid_frequency("C"), p=325e6), "F": dict(f=ch7_mid_frequency("F"), p=375e6),
                "D": dict(f=ch7_mid_frequency("D"), p=None)}
    return {"D": dict(f=ch7_mid_frequency("D"), p=400e6), "E": dict(f=ch7_mid_frequency("E"), p=550e6),
            "C": dict(f=ch7_mid_frequency("C"), p=575e6), "F": dict(f=ch7_mid_frequency("F"), p=None)}


def distribution_table(res=None) -> ComparisonTable:
    """§8.5, Figs 8.7-8.8, §9.1 (x): uniform and trailing-edge biased contact stiffness.

    Letters C-F are the Chapter 7 modes: reference frequency the mid-point of
    their Table 7.1 range, reference K_c the range §8.5 states.
    """
    res = results(res)
    rows = []
    mu_ = matches(res, "uniform", _dist_refs("uniform"))
    rows.append(_row_count("uniform: number of unstable modes", "uni_n_unstable", _n_sig(res, "uniform"), _WHY_N))
    rows.append(_exists("uniform: mode D (very narrow) has a counterpart (1 = yes)", "uni_n_unstable", mu_["D"]))
    for m in "CF":
        rows.append(_exists(f"uniform: mode {m} has a counterpart (1 = yes)", f"uni_{m}_kc_lo", mu_[m]))
        rows.append(_row_kc(f"uniform: mode {m} first unstable K_c", f"uni_{m}_kc_lo", _kc(mu_[m], "p_first"), _WHY_KC))
        rows.append(_row_kc(f"uniform: mode {m} last unstable K_c", f"uni_{m}_kc_hi", _kc(mu_[m], "p_last"), _WHY_KC))
    rows += _rows_real("uniform: mode C max real part", "uni_re_max", _sg(mu_["C"]), _WHY_RE)
    rows += _rows_real("uniform: largest real part (discussion)", "disc_re_uni", _max_sigma(res, "uniform"),
                       {"*": "largest among our significant modes"})
    mt = matches(res, "trailing", _dist_refs("trailing"))
    rows.append(_row_count("trailing: number of unstable modes", "trl_n_unstable", _n_sig(res, "trailing"), _WHY_N))
    for m in "DEC":
        rows.append(_exists(f"trailing: mode {m} has a counterpart (1 = yes)", f"trl_{m}_kc_lo", mt[m]))
        rows.append(_row_kc(f"trailing: mode {m} first unstable K_c", f"trl_{m}_kc_lo", _kc(mt[m], "p_first"), _WHY_KC))
        rows.append(_row_kc(f"trailing: mode {m} last unstable K_c", f"trl_{m}_kc_hi", _kc(mt[m], "p_last"), _WHY_KC))
    rows += _rows_real("trailing: mode C max real part", "trl_re_max", _sg(mt["C"]), _WHY_RE)
    rows += _rows_real("trailing: largest real part (discussion)", "disc_re_trl", _max_sigma(res, "trailing"),
                       {"*": "largest among our significant modes"})
    rows.append(_row_holds("trailing: mode F absent (1 = holds)", "trl_no_F", mt["F"] is None,
                           "no significant mode of ours near F's 10.2-10.4 kHz",
                           "we still find a significant mode at F's frequency"))
    c_base = mode_matches(24.0).get("C")
    rows += _rows_real("leading (baseline): mode C max real part", "lead_re_max",
                       None if c_base is None else float(c_base["max_sigma"]),
                       {"*": "our Ch 7 mode C (squeal.chapters.ch7.tables)"})
    rows += _rows_real("leading (baseline): largest real part (discussion)", "disc_re_lead",
                       _max_sigma(res, "baseline"), {"*": "largest among our significant modes"})
    order = _max_sigma(res, "uniform") > _max_sigma(res, "baseline") > _max_sigma(res, "trailing")
    rows.append(_row_holds("largest real part: uniform > leading > trailing (1 = holds)", "dist_order", order,
                           "the uniform distribution is the most unstable, trailing-edge bias the least",
                           "the ordering of the largest real parts differs"))
    return compare("Sec 8.5, Figs 8.7-8.8: contact stiffness distribution (real parts sigma/2pi and sigma)", rows)


# ----------------------------------------------------------------------------- 8.6 rigid pads
def rigid_pads_table(res=None) -> ComparisonTable:
    """§8.6, Fig 8.9, §9.1 (xii): inflexible pads (both pad moduli x 1e3 here, x 1e9 in the thesis)."""
    res = results(res)
    refs = {"R1": dict(f=_pv("rp_R1_f")[0], p=None),
            "R2": dict(f=0.5 * (_pv("rp_R2_f_lo")[0] + _pv("rp_R2_f_hi")[0]), p=None)}
    mm = matches(res, "rigid_pads", refs)
    rows = [_row_count("rigid pads: number of unstable modes", "rp_n_unstable", _n_sig(res, "rigid_pads"), _WHY_N)]
    rows.append(_exists("mode at 4227 Hz has a counterpart (1 = yes)", "rp_R1_f", mm["R1"]))
    rows.append(_row_f("mode at 4227 Hz: frequency", "rp_R1_f", None if mm["R1"] is None else
                       0.5 * (mm["R1"]["f_first_hz"] + mm["R1"]["f_last_hz"]), _WHY_F))
    rows += _rows_real("mode at 4227 Hz: max real part", "rp_R1_re_max", _sg(mm["R1"]), _WHY_RE)
    rows.append(_exists("mode at 6253-6387 Hz has a counterpart (1 = yes)", "rp_R2_f_lo", mm["R2"]))
    rows.append(_row_f("mode at 6253-6387 Hz: lower frequency", "rp_R2_f_lo",
                       None if mm["R2"] is None else mm["R2"]["f_min_hz"], _WHY_F))
    rows.append(_row_f("mode at 6253-6387 Hz: upper frequency", "rp_R2_f_hi",
                       None if mm["R2"] is None else mm["R2"]["f_max_hz"], _WHY_F))
    rows += _rows_real("mode at 6253-6387 Hz: max real part", "rp_R2_re_max", _sg(mm["R2"]), _WHY_RE)
    s = res["rigid_pads"].significant()
    wmax = float((s["p_last"] - s["p_first"]).max()) / 1e6 if len(s) else 0.0
    rows.append(_row_holds("every unstable mode spans at most 50 MN/m of K_c (1 = holds)", "rp_kc_width",
                           wmax <= 50.0, f"widest unstable range {wmax:.0f} MN/m (50 MN/m grid)",
                           f"widest unstable range {wmax:.0f} MN/m (50 MN/m grid)"))
    rows.append(_row_holds("rigid pads lower the largest real part (1 = holds)", "rp_less_unstable",
                           _max_sigma(res, "rigid_pads") < _max_sigma(res, "baseline"),
                           f"{_max_sigma(res, 'rigid_pads') / _TWO_PI:.1f} vs {_max_sigma(res, 'baseline') / _TWO_PI:.1f} (sigma/2pi)",
                           f"{_max_sigma(res, 'rigid_pads') / _TWO_PI:.1f} vs {_max_sigma(res, 'baseline') / _TWO_PI:.1f} (sigma/2pi)"))
    return compare("Sec 8.6, Fig 8.9: rigid pads (real parts sigma/2pi and sigma)", rows)


# ----------------------------------------------------------------------------- 8.7 material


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
            rows.append(_r("freq_component", str(r["quantity"]), key, _lowest_of_order(case, k),
                           {"*": f"our lowest order-{k} mode of the {case} disc (deck density 7520 kg/m3)"}, "Hz",
                           missing=f"our {case} disc has no mode of order {k} in its band", digits=9))
    for key, case in (("mmc_max_order", "almmc"), ("base_max_order", "baseline")):
        rows.append(_r("diametral_order", str(p.loc[key, "quantity"]), key, float(_max_order_below(case)),
                       {"*": "highest diametral order with a mode below 12 kHz"}, "-"))
    return compare("Tables 8.1-8.3: free disc modes of the Al-MMC, 8000 GPa and rigid discs", rows)


def material_table(res=None) -> ComparisonTable:
    """§8.7, Figs 8.10-8.12, §8.9, §9.1 (xiii): stability with the three disc materials."""
    res = results(res)
    rows = [_row_count("Al-MMC: number of unstable modes", "mmc_n_unstable", _n_sig(res, "almmc"), _WHY_N)]
    mm = matches(res, "almmc", {"X": dict(f=_pv("mmc_f_lo")[0], p=_pv("mmc_kc_lo")[0] * 1e6, at="first")})
    e = mm["X"]
    rows.append(_row_kc("Al-MMC: first unstable K_c", "mmc_kc_lo", _kc(e, "p_first"), _WHY_KC))
    rows.append(_row_f("Al-MMC: frequency at onset", "mmc_f_lo", None if e is None else e["f_first_hz"], _WHY_F))
    rises = None if e is None else bool(e["f_last_hz"] > e["f_first_hz"] and e["p_at_max"] > e["p_first"])
    rows.append(_row_holds("Al-MMC: frequency and real part rise with K_c (1 = holds)", "mmc_f_rises", rises,
                           "the matched mode rises in frequency and peaks after its onset",
                           "the matched mode does not rise (or there is none)"))
    f2d = _lowest_of_order("e8000", 2)
    s = res["e8000"].significant()
    rows.append(_row_count("E = 8000 GPa: number of unstable modes", "e8000_n_unstable", _n_sig(res, "e8000"), _WHY_N))
    rows.append(_row_holds("E = 8000 GPa: all unstable modes below the 2nd diametral mode (1 = holds)",
                           "e8000_below_2d", bool(len(s)) and bool(s["f_max_hz"].max() < f2d),
                           f"all below our 2D at {f2d:.0f} Hz", f"a mode lies above our 2D at {f2d:.0f} Hz"))
    for b in (1, 2):
        lo, hi = _pv(f"e8000_band{b}_lo")[0], _pv(f"e8000_band{b}_hi")[0]
        hit = bool(np.any((s["f_max_hz"] >= lo) & (s["f_min_hz"] <= hi)))
        rows.append(_row_holds(f"E = 8000 GPa: an unstable mode in {lo / 1e3:g}-{hi / 1e3:g} kHz (1 = holds)",
                               f"e8000_band{b}_lo", hit, "one of our significant modes overlaps the band",
                               "none of our significant modes overlaps the band"))
    refs = {f"RD{i}": dict(f=0.5 * (_pv(f"rd{i}_f_lo")[0] + _pv(f"rd{i}_f_hi")[0]), p=None) for i in (1, 2, 3)}
    mr = matches(res, "rigid_disc", refs)
    for i in (1, 2, 3):
        e = mr[f"RD{i}"]
        rows.append(_exists(f"rigid disc band {i}: has a counterpart (1 = yes)", f"rd{i}_f_lo", e))
        rows.append(_row_f(f"rigid disc band {i}: lower frequency", f"rd{i}_f_lo", None if e is None else e["f_min_hz"], _WHY_F))
        rows.append(_row_f(f"rigid disc band {i}: upper frequency", f"rd{i}_f_hi", None if e is None else e["f_max_hz"], _WHY_F))
        rows += _rows_real(f"rigid disc band {i}: max real part", f"rd{i}_re_max", _sg(e), _WHY_RE)
    s = res["rigid_disc"].significant()
    ed = float(s["e_disc"].max()) if len(s) else None
    rows.append(_row_holds("rigid disc: the disc carries < 1 % of the kinetic energy of every unstable mode (1 = holds)",
                           "rd_no_diametral", None if ed is None else ed < 0.01,
                           f"largest disc energy share {ed:.1e}" if ed is not None else "",
                           f"largest disc energy share {ed:.1e}" if ed is not None else "",
                           missing="none of our rigid-disc modes is unstable"))
    hits = []
    for n in ("baseline", "almmc", "e8000", "rigid_disc"):
        s = res[n].significant()
        hits.append(bool(np.any((s["f_max_hz"] >= 7000) & (s["f_min_hz"] <= 9000))))
    rows.append(_row_holds("every disc material has an unstable mode in 7-9 kHz (1 = holds)", "disc_7_9k", all(hits),
                           "baseline, Al-MMC, 8000 GPa and rigid disc all do",
                           "not every material does: " + ", ".join(
                               n for n, h in zip(("baseline", "almmc", "e8000", "rigid_disc"), hits) if not h)))
    return compare("Sec 8.7, Figs 8.10-8.12: disc material (real parts sigma/2pi and sigma)", rows)


# ----------------------------------------------------------------------------- 8.8 slots
@cached_copy(maxsize=16)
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
                rows.append(_r("freq_component", str(p.loc[key, "quantity"]), key, d.loc[k, f"{c}_hz"],
                               {"*": "our slotted disc (slots on every 10.2 mm ring)"}, "Hz"))
    for key, n in (("sep4_6d", 4), ("sep6_6d", 6), ("sep12_6d", 12), ("s6_sep_fig", 6)):
        rows.append(_r("freq_split", str(p.loc[key, "quantity"]), key,
                       slotted_doublets(n).set_index("order").loc[6, "split_hz"], {"*": "f2 - f1 of our 6D pair"}, "Hz"))
    d6 = slotted_doublets(6).set_index("order")
    rows.append(_r("freq_component", "six slots: lower 6D frequency (Fig 8.15)", "s6_lower_6d", d6.loc[6, "f1_hz"],
                   {"*": "our lower 6D mode"}, "Hz"))
    rows.append(_r("freq_component", "six slots: upper 6D frequency (Fig 8.16)", "s6_upper_6d", d6.loc[6, "f2_hz"],
                   {"*": "our upper 6D mode"}, "Hz"))
    disc6 = pm.slotted_disc_model(6)
    off = pm.antinode_offset_deg(disc6, d6.loc[6, "f1_hz"], 6)
    off_u = pm.antinode_offset_deg(disc6, d6.loc[6, "f2_hz"], 6)
    rows.append(_row_holds("six slots: lower 6D has its antinodes over the slots (1 = holds)", "s6_lower_antinode",
                           off < 1.0 and off_u > 14.0,
                           f"antinode-to-slot angle {off:.1f} deg (lower), {off_u:.1f} deg (upper; 15 = node over slot)",
                           f"antinode-to-slot angle {off:.1f} deg (lower), {off_u:.1f} deg (upper)"))
    seps = [slotted_doublets(n).set_index("order").loc[6, "split_hz"] for n in (4, 6, 12)]
    rows.append(_row_holds("6D separation grows 4 -> 6 -> 12 slots (1 = holds)", "sep_grows",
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
                            _sig(d.loc[k, "split_hz"]),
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
    rows = [_row_holds("60 deg rotation reproduces 0 deg (1 = holds)", "rot_period", same,
                       "every entry of the 60 deg row equals the 0 deg row", "the 60 deg result differs from 0 deg")]
    for lab, lo, hi in (("M", "rot_M_kc_lo", "rot_M_kc_hi"), ("N", "rot_N_kc_lo", "rot_N_kc_hi")):
        have = r0[lab] > 0
        why = {"*": f"K_c range of our unstable {lab} points at 0 deg (ours on a 25 MN/m grid; the thesis's value "
                    "is known to one step of its 50 MN/m grid)"}
        gone = f"our mode {lab} is stable at 0 deg"
        rows.append(_row_kc(f"0 deg: mode {lab} first unstable K_c", lo, r0[f"{lab}_kc_lo"] if have else None, why,
                            missing=gone))
        rows.append(_row_kc(f"0 deg: mode {lab} last unstable K_c", hi, r0[f"{lab}_kc_hi"] if have else None, why,
                            missing=gone))
    for lab, key in (("O", "rot_O_kc_lo"), ("P", "rot_P_kc_lo")):
        have = r0[lab] > 0
        rows.append(_row_kc(f"0 deg: mode {lab} first unstable K_c", key, r0[f"{lab}_kc_lo"] if have else None,
                            {"*": f"lowest K_c of our unstable {lab} points at 0 deg (25 MN/m grid)"},
                            missing=f"no unstable {lab} point of ours at 0 deg"))
    a = rs[rs["angle_deg"] < 60]
    for lab, key in (("M", "rot_M_peak_phase"), ("N", "rot_N_peak_phase")):
        v, src = _pv(key)
        pk = pm.cyclic_peak_deg(a["angle_deg"], a[lab], 30.0)
        ours = None if not np.isfinite(pk) else (pk + THESIS_ANGLE_OFFSET_DEG) % 30.0
        d = None if ours is None else ((ours - v + 15.0) % 30.0) - 15.0
        rows.append(_r("angle", f"mode {lab}: peak angle modulo 30 deg (thesis convention)", key,
                       None if ours is None else round(v + d, 1),
                       {"*": f"first 30-deg harmonic of our {lab}(angle), +3 deg; our value is {ours:.1f} deg "
                             "written next to the thesis's (circular distance)" if ours is not None else ""},
                       "deg", sig=3, missing=f"our mode {lab} does not vary with the angle (no peak)"))
    corr = float(np.corrcoef(a["M"], a["N"])[0, 1]) if a["M"].std() > 0 and a["N"].std() > 0 else None
    rows.append(_row_holds("M and N in antiphase: correlation over angle < 0 (1 = holds)", "rot_MN_antiphase",
                           None if corr is None else corr < 0,
                           f"correlation {corr:+.2f}" if corr is not None else "",
                           f"correlation {corr:+.2f}" if corr is not None else "",
                           missing="our M or N does not vary with the angle"))
    for lab, key in (("M", "rot_M_min"), ("N", "rot_N_min")):
        rows.append(_r("real_part", f"mode {lab}: smallest max real part over angle (sigma/2pi)", key,
                       a[lab].min(), {"*": "0 = stable over the whole K_c sweep at some angle"}, "1/s", sig=3))
    for lab in "OP":
        for col, where in ((f"{lab}_at", "at Kc = 550 MN/m"), (lab, "max over K_c")):
            half = 0.5 * float(a[col].max() - a[col].min())
            rows.append(_r("real_part", f"mode {lab}: half-range of the real part over angle, {where} (sigma/2pi)",
                           "rot_OP_var", half,
                           {"*": f"(max - min)/2 over 0-54 deg; our values span {a[col].min():.1f}-{a[col].max():.1f}"},
                           "1/s", sig=3))

    def rel(col):
        m = float(a[col].max())
        return (m - float(a[col].min())) / m if m > 0 else 0.0
    six, other = min(rel("M"), rel("N")), max(rel("O"), rel("P"))
    rows.append(_row_holds("rotation modulates the 6D modes more than the 7D/8D modes (1 = holds)", "rot_6d_only",
                           six > other, f"relative modulation 6D >= {six:.2f}, 7D/8D <= {other:.2f}",
                           f"relative modulation 6D >= {six:.2f}, 7D/8D up to {other:.2f}"))
    return compare("Sec 8.8, Figs 8.17-8.18: six-slot disc rotated against the pads (real parts sigma/2pi)", rows)


def all_tables(res=None) -> dict[str, ComparisonTable]:
    """Every Chapter 8 comparison table, by name (``res`` from :func:`squeal.chapters.ch8.studies.run_cases`)."""
    res = results(res)
    out = {"setup": setup_table(res), "mu": mu_table(res), "abutment": abutment_table(res),
           "distribution": distribution_table(res), "rigid_pads": rigid_pads_table(res),
           "free_disc": free_disc_table(), "material": material_table(res), "slots": slots_table(),
           "slots_variant": slots_variant_table(), "rotation": rotation_table(res)}
    if results_form(res) == "full":
        for name in ("setup", "mu", "abutment", "distribution", "rigid_pads", "material", "rotation"):
            out[name].title += " (full model)"
    return out


def results_form(res) -> str:
    """Coupled-model form (``'reduced'`` or ``'full'``) the case results were computed on."""
    forms = {dict(r.case.options).get("form", CoupledOptions().form)
             for r in res.values()}
    if len(forms) != 1:
        raise ValueError(f"case results mix model forms {sorted(forms)}")
    return forms.pop()


def clear_caches() -> None:
    """Empty this module's caches (the next call recomputes)."""
    for f in (_default_results, _free_disc, slotted_doublets):
        f.cache_clear()
