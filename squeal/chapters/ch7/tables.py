"""Chapter 7 replication: the thesis-versus-replication tables of the coupled CEA.

Each function recomputes one group of published Chapter 7 numbers
(``data/ch7_published.csv``) with :mod:`squeal.thesis.coupled` and
:mod:`squeal.thesis.coupled_analysis` and returns a
:class:`squeal.validation.table.ComparisonTable`.  The notebook
``book/ch7_stability.ipynb`` prints them; ``tests/test_verdicts.py`` checks
that every status follows from the rules of :mod:`squeal.validation.table`.

Which of our unstable modes is thesis mode A, B, ...?
    The letters are the thesis's labels of unstable modes.  Our unstable
    *episodes* (one unstable mode followed by mode shape over the thesis's
    50 MN/m grid, :func:`squeal.thesis.coupled_analysis.unstable_episodes`) are
    assigned to them one-to-one (Hungarian algorithm) on the cost
    ``|f_o - f_t| / f_t + 0.5 |kc_o - kc_t| / 550 MN/m`` (mid-points of the
    unstable frequency and K_c ranges), allowed only if the frequencies differ
    by less than ``MATCH_FREQ_GATE`` (8 %) and only for significant episodes
    (max sigma/2pi >= ``SIGNIFICANT_SIGMA_ANSYS`` = 10 1/s; the thesis's
    letters name modes with real parts of 13 and more).  A thesis mode with no allowed
    episode has no counterpart: its existence row says so, every published
    number of it is ``differs`` (no counterpart), and where a nearest mode
    means something (frequencies, real parts, diametral order) our
    nearest-frequency eigenvalue at the thesis's K_c is shown beside it as a
    stand-in row, not counted.

Tolerances: the kinds of ``data/tolerances.csv`` (:func:`squeal.validation.tolerances`,
where each is justified): ``kc_grid`` (one 50 MN/m step of the thesis's grid;
ours on the same grid), ``freq_coupled`` (3 %), ``real_part`` (25 %, at least
5 1/s), ``count`` and ``diametral_order`` (any other count or order differs),
``node_spacing``, ``phase``, ``claim``, and for the set-up ``printed_half_digit``
and ``freq_component``.

Real parts: the thesis prints ANSYS output, most likely ``sigma / 2 pi``; each
maximum real part is compared both as ``sigma / 2 pi`` and as ``sigma``.
"""

from __future__ import annotations

from functools import partial

import numpy as np
import pandas as pd

from squeal.chapters.beyond import convergence
from squeal.chapters.caching import cached_copy
from squeal.thesis import coupled_analysis as ca
from squeal.thesis import letters, matching
from squeal.thesis.components import disc_model
from squeal.thesis.forms import FORMS, check_form, form_from_alias
from squeal.thesis.matching import letters_on, match_flags, mode_matches, thesis_episodes, thesis_sweep
from squeal.validation import claims
from squeal.validation.published import published, published_value, unstable_range
from squeal.validation.table import NO_COUNTERPART, ComparisonTable, Row, compare, row
from squeal.validation.tolerances import round_sig

__all__ = [
    "MATCH_FREQ_GATE",
    "SIGNIFICANT_SIGMA_ANSYS",
    "thesis_sweep",
    "thesis_episodes",
    "match_flags",
    "letters_on",
    "largest_growth",
    "support_trend",
    "support_sentence",
    "mesh_verdict_table",
    "support_by_model",
    "SUPPORT_MODELS",
    "FORMS",
    "thesis_boxes",
    "clear_caches",
    "mode_matches",
    "splane_table",
    "table_7_1",
    "support_table",
    "shapes_table",
    "phase_table",
    "unstable_point",
    "thesis_phase_folds",
    "PHASE_KC_MN",
    "PHASE_GRID_MN",
    "setup_table",
    "all_tables",
]

MATCH_FREQ_GATE = letters.MATCH_FREQ_GATE
SIGNIFICANT_SIGMA_ANSYS = letters.SIGNIFICANT_SIGMA_ANSYS
_TWO_PI = 2 * np.pi


def _sig(x, digits: int = 6):
    return round_sig(x, digits)


_pv = partial(published_value, 7)


# ----------------------------------------------------------------------------- sweeps
#: Id prefix in ``data/ch7_published.csv`` of the modes of each support stiffness (MN/m).
_RANGE_PREFIX = {24.0: "", 2.4: "ks2_", 240.0: "ks240_"}


def thesis_boxes(ks_mn: float = 24.0) -> dict:
    """The thesis's unstable K_c and frequency range of each mode at ``ks_mn`` (Table 7.1, §7.3.2).

    Parameters
    ----------
    ks_mn : float
        2.4, 24 or 240 MN/m (the thesis's runs).

    Returns
    -------
    dict
        ``{letter: (kc_lo, kc_hi, f_lo, f_hi)}`` in MN/m and Hz
        (:func:`squeal.validation.published.unstable_range`; a single printed
        value is a range of zero width), the grey boxes of the root-locus figures.

    Raises
    ------
    ValueError
        A support stiffness the thesis has no letters for.

    Examples
    --------
    >>> thesis_boxes(240.0)
    {'G': (200.0, 250.0, 3500.0, 3600.0), 'F': (400.0, 600.0, 9262.0, 9496.0)}
    """
    ks = float(ks_mn)
    if ks not in _RANGE_PREFIX:
        raise ValueError(f"ks_mn must be one of {sorted(_RANGE_PREFIX)} MN/m (the thesis's runs), got {ks_mn!r}")
    return {m: unstable_range(7, f"{_RANGE_PREFIX[ks]}{m}_") for m in letters.MODES_AT[ks]}


def _eig_at(sw, branch, kc_mn):
    s, _ = sw.mode(branch, value=kc_mn * 1e6)
    return s


def _nearest_eig(sw, kc_mn, f_hz):
    t = sw.table
    pt = int(np.argmin(np.abs(sw.values - kc_mn * 1e6)))
    g = t[t["point"] == pt]
    k = int(np.argmin(np.abs(g["f_hz"].to_numpy() - f_hz)))
    return complex(g["sigma"].iloc[k], g["omega"].iloc[k])


def _n_unstable(ks_mn, kc_mn, form):
    sw = thesis_sweep(ks_mn, form=form)
    t = sw.table
    pt = int(np.argmin(np.abs(sw.values - kc_mn * 1e6)))
    g = t[(t["point"] == pt) & t["unstable"] & (t["f_hz"] >= ca.BAND_HZ[0])
          & (t["f_hz"] <= ca.BAND_HZ[1])]
    return len(g)


# ----------------------------------------------------------------------------- rows
def _r(kind, q, key, ours, reason, unit, sig=4, **flags):
    """A row of ``kind`` for published value ``key`` (``ours`` rounded to 6 significant figures)."""
    v, src = _pv(key)
    return row(kind, q, v, None if ours is None else _sig(ours), source=src, reason=reason, unit=unit,
               sig=sig, **flags)


def _r_freq(q, key, ours, reason, **flags):
    return _r("freq_coupled", q, key, ours, reason, "Hz", **flags)


def _r_real(q, key, ours_ansys, reason, **flags):
    return _r("real_part", q, key, ours_ansys, reason, "1/s", sig=3, **flags)


def _r_kc(q, key, ours, reason, **flags):
    return _r("kc_grid", q, key, ours, reason, "MN/m", **flags)


def _r_count(q, key, ours, reason):
    return _r("count", q, key, float(ours), reason, "-")


def _r_order(q, key, ours, reason, **flags):
    return _r("diametral_order", q, key, ours, reason, "-", **flags)


def _none(maker, q, key, what):
    """A no-counterpart row (``differs``): ``what`` says which counterpart is missing."""
    return maker(q, key, None, f"{NO_COUNTERPART}: {what}", no_counterpart=True)


def _with_stand_in(maker, q, key, ours, reason, what, stand, q_stand, why_stand):
    """The row of a matched quantity, or a no-counterpart row and (if any) a stand-in row."""
    if ours is not None:
        return [maker(q, key, ours, reason)]
    out = [_none(maker, q, key, what)]
    if stand is not None:
        out.append(maker(q_stand, key, stand, {"*": why_stand}, stand_in=True))
    return out


_WHY_F = {"reproduced": "matched mode within the frequency tolerance",
          "close": "matched mode; our coupled frequency differs by 3-9 %",
          "differs": "matched mode at another frequency (our disc/pad models and interface reading differ)"}
_WHY_RE = {"reproduced": "real part (sigma/2pi) within tolerance",
           "close": "real part of the same order (sigma/2pi), off by 25-75 %",
           "differs": "real part differs (sigma/2pi): growth rates depend on the coalescence details"}
_WHY_KC = {"reproduced": "ours on the same 50 MN/m grid, within one step (the thesis's value is known to one step)",
           "close": "ours on the same 50 MN/m grid, two or three steps away",
           "differs": "ours on the same 50 MN/m grid: our instability sets in / ends at a different K_c"}
_NO_MODE = "none of our significant unstable modes lies within 8 % of its frequency"
_NEAREST = "our nearest-frequency eigenvalue at the thesis's K_c (stable or not), shown, not counted"


def _branch_eig(sw, branch, kc):
    """Eigenvalue of tracked ``branch`` at ``kc`` (MN/m); None if it has none (or ``branch`` < 0)."""
    if branch < 0:
        return None
    try:
        return _eig_at(sw, branch, kc)
    except ValueError:          # the tracked branch has no mode at this grid point
        return None


def _splane_values(sw, e, kc, items):
    """``{item: (value, why missing)}`` of our matched mode and its partner at ``kc``."""
    if e is None:
        return {i: (None, _NO_MODE) for i in items}
    out = {}
    hit = ca.episode_eig(sw, e, kc * 1e6)
    own = None if hit is None else hit[0]
    why = "our matched branch has no eigenvalue at this K_c"
    out["f"] = (None if own is None else own.imag / _TWO_PI, why)
    out["re"] = (None if own is None else own.real / _TWO_PI, why)
    if {"pair_re", "pair_f"} & set(items):
        sp = _branch_eig(sw, int(e["partner"]), kc)
        why = "our matched mode has no coalescing partner" if int(e["partner"]) < 0 else \
            "our partner branch has no eigenvalue at this K_c"
        out["pair_re"] = (None if sp is None else sp.real / _TWO_PI, why)
        out["pair_f"] = (None if sp is None else sp.imag / _TWO_PI, why)
    return out


def _splane_stand_ins(sw, kc, key):
    """Our nearest-frequency eigenvalues to the thesis mode and its partner at ``kc``."""
    p = published(7).index
    s = _nearest_eig(sw, kc, _pv(f"{key}_f")[0])
    sp = _nearest_eig(sw, kc, _pv(f"{key}_pair_f")[0] if f"{key}_pair_f" in p else _pv(f"{key}_f")[0])
    return {"f": s.imag / _TWO_PI, "re": s.real / _TWO_PI, "pair_re": sp.real / _TWO_PI,
            "pair_f": sp.imag / _TWO_PI}


_SPLANE_ITEMS = (("f", "frequency", _r_freq, _WHY_F), ("re", "real part", _r_real, _WHY_RE),
                 ("pair_re", "partner real part", _r_real, {"*": "real part of the branch our mode coalesces with"}),
                 ("pair_f", "partner frequency", _r_freq, _WHY_F))


def _splane_mode_rows(sw, m, kc, e):
    """Rows of thesis mode ``m`` at ``kc``: matched values, or no-counterpart and stand-in rows."""
    key = f"{m}{kc}"
    items = [it for it in _SPLANE_ITEMS if f"{key}_{it[0]}" in published(7).index]
    ours = _splane_values(sw, e, kc, [it[0] for it in items])
    stand = _splane_stand_ins(sw, kc, key)
    rows = []
    for item, lab, maker, why in items:
        value, what = ours[item]
        rows += _with_stand_in(maker, f"mode {m} at {kc} MN/m: {lab}", f"{key}_{item}", value, why,
                               what, stand[item], f"nearest mode to {m} at {kc} MN/m: {lab}", _NEAREST)
    return rows


def splane_table(form: str = "reduced") -> ComparisonTable:
    """§7.3.1, Figs 7.5-7.6: eigenvalues at K_c = 100, 150, 200 MN/m (K_s = 24 MN/m).

    Our value for a thesis mode is the eigenvalue of the matched branch at that
    K_c (stable or not), its partner the matched episode's coalescing branch.
    A thesis mode without counterpart (B) gets ``differs`` (no counterpart)
    rows, and our nearest-frequency eigenvalues are shown beside them as
    stand-in rows (not counted).  Real parts as sigma/2pi.
    """
    sw = thesis_sweep(24.0, form=form)
    mm = mode_matches(24.0, form=form)
    first = thesis_episodes(24.0, form=form)["kc_first"].min()
    rows = [_r_kc("lowest K_c with an unstable mode", "kc_lowest_unstable", first, _WHY_KC)
            if np.isfinite(first) else _none(_r_kc, "lowest K_c with an unstable mode", "kc_lowest_unstable",
                                              "none of our modes is unstable")]
    for kc in (100, 150, 200):
        rows.append(_r_count(f"number of unstable modes at {kc} MN/m", f"n_unstable_kc{kc}",
                             _n_unstable(24.0, kc, form), {"*": "count of unstable eigenvalues in 2-11 kHz on our sweep"}))
        for m in "ABC":
            if f"{m}{kc}_f" in published(7).index:
                rows += _splane_mode_rows(sw, m, kc, mm.get(m))
    return compare("Sec 7.3.1, Figs 7.5-7.6: eigenvalues at Kc = 100, 150, 200 MN/m (Ks = 24 MN/m; "
                   "real parts as sigma/2pi)", rows)


def _range_values(e):
    return dict(kc_lo=e["kc_first"], kc_hi=e["kc_last"], f_lo=e["f_first_hz"], f_hi=e["f_last_hz"],
                re_max=e["max_sigma_ansys"], re_sigma=e["max_sigma"], kc_at_max=e["kc_at_max"])


def _range_stand_ins(ks_mn, keys, have, form):
    """Our nearest-frequency eigenvalues at the thesis's first (and last) unstable K_c."""
    sw = thesis_sweep(ks_mn, form=form)
    kc_lo = _pv(keys["kc_lo"])[0]
    kc_hi = _pv(keys["kc_hi"])[0] if have["kc_hi"] else kc_lo
    s_lo = _nearest_eig(sw, kc_lo, _pv(keys["f_lo"])[0])
    s_hi = _nearest_eig(sw, kc_hi, _pv(keys["f_hi"])[0]) if have["f_hi"] else s_lo
    return dict(f_lo=s_lo.imag / _TWO_PI, f_hi=s_hi.imag / _TWO_PI, re_max=s_lo.real / _TWO_PI, re_sigma=s_lo.real)


#: (value, published key suffix, quantity, row maker, reason) of one thesis mode's range rows.
_RANGE_ITEMS = (("kc_lo", "kc_lo", "first unstable K_c", _r_kc, _WHY_KC),
                ("kc_hi", "kc_hi", "last unstable K_c", _r_kc, _WHY_KC),
                ("f_lo", "f_lo", "frequency at onset", _r_freq, _WHY_F),
                ("f_hi", "f_hi", "frequency at last unstable K_c", _r_freq, _WHY_F),
                ("re_max", "re_max", "max real part as sigma/2pi", _r_real, _WHY_RE),
                ("re_sigma", "re_max", "max real part as sigma", _r_real,
                 {"*": "the same real part read as sigma (1/s), the other convention"}),
                ("kc_at_max", "kc_at_max", "K_c of the max real part", _r_kc, _WHY_KC))


def _range_rows(ks_mn, letter, prefix, label, form):
    """K_c / frequency / real-part rows of one thesis mode (Table 7.1 or §7.3.2).

    A matched mode is compared on its unstable episode.  A mode without
    counterpart gets ``differs`` (no counterpart) rows for every published
    number, and stand-in rows with our nearest-frequency eigenvalue at the
    thesis's K_c (first unstable K_c for the onset and the maximum, last for
    the end) for its frequencies and real parts (not counted).
    """
    p = published(7)
    e = mode_matches(ks_mn, form=form).get(letter)
    keys = {k: prefix + k for k in ("kc_lo", "kc_hi", "f_lo", "f_hi", "re_max", "kc_at_max")}
    have = {k: v in p.index for k, v in keys.items()}
    ours = _range_values(e) if e is not None else {}
    stand = {} if e is not None else _range_stand_ins(ks_mn, keys, have, form)
    near = label.replace("mode", "nearest mode to")
    rows = []
    for item, k, lab, maker, why in _RANGE_ITEMS:
        if have[k]:
            rows += _with_stand_in(maker, f"{label} {letter}: {lab}", keys[k], ours.get(item), why, _NO_MODE,
                                   stand.get(item), f"{near} {letter}: {lab}", _NEAREST)
    return rows


def _exists_row(ks_mn, letter, label, form):
    e = mode_matches(ks_mn, form=form).get(letter)
    p = published(7)
    src = p[(p["mode"] == letter) & np.isclose(p["ks_mn_per_m"], ks_mn)]["provenance"].iloc[0]
    return Row(f"{label} {letter}: has an unstable counterpart (1 = yes)", 1.0,
               0.0 if e is None else 1.0, kind="claim", source=src,
               reason={"reproduced": "an unstable mode of ours is within 8 % in frequency",
                       "differs": _NO_MODE}, unit="-")


def _significant(ks_mn, form):
    ep = thesis_episodes(ks_mn, form=form)
    return int(np.sum(ep["max_sigma_ansys"] >= SIGNIFICANT_SIGMA_ANSYS))


def table_7_1(form: str = "reduced") -> ComparisonTable:
    """Table 7.1 (K_s = 24 MN/m): K_c range, frequency range and maximum real part per mode."""
    rows = [_r_count("number of significant unstable modes", "n_significant_ks24", _significant(24.0, form),
                     {"*": f"episodes with max sigma/2pi >= {SIGNIFICANT_SIGMA_ANSYS:g} 1/s "
                           "(the thesis: A, C, D, E, F)"})]
    for m in "ABCDEF":
        rows.append(_exists_row(24.0, m, "mode", form))
        rows += _range_rows(24.0, m, f"{m}_", "mode", form)
    return compare("Table 7.1: unstable modes, Ks = 24 MN/m (thesis 50 MN/m grid)", rows)


def support_table(form: str = "reduced") -> ComparisonTable:
    """§7.3.2, Figs 7.8-7.9: the sweeps at K_s = 2.4 and 240 MN/m and the K_s trend."""
    rows = [_r_count("Ks = 2.4: number of unstable modes", "ks2_n_unstable", _significant(2.4, form),
                     {"*": f"significant episodes (max sigma/2pi >= {SIGNIFICANT_SIGMA_ANSYS:g} 1/s)"})]
    for m in "ACF":
        rows.append(_exists_row(2.4, m, "Ks = 2.4: mode", form))
        rows += _range_rows(2.4, m, f"ks2_{m}_", "Ks = 2.4: mode", form)
    rows.append(_r_count("Ks = 240: number of unstable modes", "ks240_n_unstable", _significant(240.0, form),
                         {"*": f"significant episodes (max sigma/2pi >= {SIGNIFICANT_SIGMA_ANSYS:g} 1/s)"}))
    for m in "GF":
        rows.append(_exists_row(240.0, m, "Ks = 240: mode", form))
        rows += _range_rows(240.0, m, f"ks240_{m}_", "Ks = 240: mode", form)
    ep240 = thesis_episodes(240.0, form=form)
    rows.append(_r_real("Ks = 240: largest real part (sigma/2pi)", "ks240_re_max",
                        ep240["max_sigma_ansys"].max() if len(ep240) else 0.0, _WHY_RE))
    w = support_trend(form)
    v, src = _pv("ks_trend")
    why = {"lower": "stiffer supports lower the largest growth rate",
           "higher": "the largest growth rate rises with Ks",
           "within tolerance": "the two largest growth rates differ by less than the real-part tolerance: "
                               "no evidence of a trend either way"}[w]
    rows.append(Row("largest real part lower at Ks = 240 than at 24 (1 = holds)", v, float(w == "lower"),
                    kind="claim", source=src, reason={"*": why}, unit="-"))
    return compare("Sec 7.3.2, Figs 7.8-7.9: support stiffness Ks = 2.4 and 240 MN/m", rows)


def largest_growth(ks_mn: float, form: str = "reduced") -> float:
    """Largest sigma/2pi (1/s) of any unstable episode in 2-11 kHz over the K_c sweep at ``ks_mn``."""
    ep = thesis_episodes(ks_mn, form=form)
    return float(ep["max_sigma_ansys"].max()) if len(ep) else 0.0


def support_trend(form: str = "reduced") -> str:
    """§7.3.2 / §9.1 (v) on the current form: :func:`squeal.validation.claims.trend` from 24 to 240 MN/m."""
    return claims.trend(largest_growth(24.0, form), largest_growth(240.0, form))


#: The models on which §9.1 (v) is stated: (label, coupled-model options).
SUPPORT_MODELS = (("as run (reduced, deck pairs)", dict(form="reduced", disc_points="deck")),
                  ("reduced, disc points beneath", dict(form="reduced", disc_points="beneath")),
                  ("full, deck pairs", dict(form="full", disc_points="deck")),
                  ("full, disc points beneath", dict(form="full", disc_points="beneath")),
                  ("as run, node 838 at its printed 60 deg", dict(form="reduced", disc_points="deck",
                                                                 pad_nodes="literal")))


@cached_copy(maxsize=4)
def _support_by_model() -> pd.DataFrame:
    rows = []
    for label, kw in SUPPORT_MODELS:
        mx = {}
        for ks in (24.0, 240.0):
            ep = ca.unstable_episodes(ca.sweep_kc(ca.THESIS_KC_N_PER_M, ks=ks * 1e6, **kw))
            mx[ks] = round_sig(float(ep["max_sigma_ansys"].max()) if len(ep) else 0.0, 6)
        rows.append({"model": label, "max sigma/2pi at Ks 24 (1/s)": round(mx[24.0], 1),
                     "max sigma/2pi at Ks 240 (1/s)": round(mx[240.0], 1),
                     "stiffer support": claims.trend(mx[24.0], mx[240.0])})
    return pd.DataFrame(rows)


def support_by_model() -> pd.DataFrame:
    """§9.1 (v) on the as-run model, the other combinations of form and pairing rule, and node 838.

    One row per :data:`SUPPORT_MODELS` entry: the largest sigma/2pi over the
    thesis's K_c grid at K_s = 24 and 240 MN/m and the trend
    (:func:`squeal.validation.claims.trend`: a difference within the real-part
    tolerance is no trend).  A copy of a cached table.
    """
    return _support_by_model().copy()


def support_sentence() -> str:
    """The §9.1 (v) statement, the same words on every page: as run, then what it rests on."""
    t = support_by_model().set_index("model")
    a = t.iloc[0]
    head = claims.support_statement(a.iloc[0], a.iloc[1], "the as-run model (reduced, the deck's pairs)")
    others = "; ".join(f"{m}: {r.iloc[0]:.1f} against {r.iloc[1]:.1f} 1/s, {r.iloc[2]}"
                       for m, r in t.iloc[1:].iterrows())
    return (f"{head} The trend rests on the model form, the pairing rule and the reading of pad "
            f"node 838 ({others}); the Readings page varies every reading, the Convergence page "
            "the mesh.")


def mesh_verdict_table(ks_mn: float = 24.0) -> pd.DataFrame:
    """Each thesis letter with our episode (as-run model) and its mesh verdict from the Convergence page.

    Columns ``mode``, ``ours (as run)`` (frequency at max sigma, K_c range, or
    "no counterpart"), ``mesh verdict``, ``rests on`` and ``finest mesh``
    (:func:`squeal.chapters.beyond.convergence.mesh_verdicts`; a letter the
    refinement does not reach says so).
    """
    mv = convergence.mesh_verdicts(ks_mn).set_index("letter")
    mm = mode_matches(ks_mn, form="reduced")
    rows = []
    for m, e in mm.items():
        ours = ("no counterpart" if e is None else
                f"{e['f_at_max_hz']:.0f} Hz, {e['kc_first']:g}-{e['kc_last']:g} MN/m"
                + (" (cut at an ambiguous link)" if e["ambiguous_start"] or e["ambiguous_end"] else ""))
        v = mv.loc[m] if m in mv.index else None
        rows.append({"mode": m, "ours (as run)": ours,
                     "mesh verdict": "-" if v is None else v["verdict"],
                     "rests on": "-" if v is None else v["rests_on"],
                     "finest mesh": "-" if v is None else v["finest"]})
    return pd.DataFrame(rows).set_index("mode")


# ----------------------------------------------------------------------------- shapes
def unstable_point(ks_mn, letter, kc_mn, form="reduced"):
    """(sweep, branch, kc in MN/m) of our matched mode at the thesis's K_c, or at its nearest unstable point."""
    sw = thesis_sweep(ks_mn, form=form)
    e = mode_matches(ks_mn, form=form).get(letter)
    if e is None:
        return sw, None, kc_mn
    g = ca.episode_points(sw, e)            # the episode's own unstable points
    kcs = g["param"].to_numpy(float) / 1e6
    k = int(np.argmin(np.abs(kcs - kc_mn)))   # the first of two equally near points
    return sw, int(g["branch"].iloc[k]), float(kcs[k])


def _r_shape(kind, q, key, ours, reason, unit, **flags):
    return _r(kind, q, key, None if ours is None else round_sig(ours, 4), reason, unit, sig=3, **flags)


def _nearest_vector(sw, kc, f_t):
    """(frequency, eigenvector) of our eigenvalue nearest ``f_t`` at ``kc``."""
    s_n = _nearest_eig(sw, kc, f_t)
    pt = int(np.argmin(np.abs(sw.values - kc * 1e6)))
    g = sw.table[sw.table["point"] == pt]
    k = int(g["mode"].to_numpy()[np.argmin(np.abs(g["sigma"] + 1j * g["omega"] - s_n))])
    return s_n.imag / _TWO_PI, sw.vectors(pt)[:, k]


def _order_rows(m, form):
    """Dominant diametral order of thesis mode ``m``: ours, or no counterpart and our nearest mode."""
    p = published(7)
    key = f"{m}_order"
    sw, b, kc = unstable_point(24.0, m, float(p.loc[key, "kc_mn_per_m"]), form)
    q = f"mode {m}: dominant disc diametral order"
    if b is not None:
        ours = ca.disc_nodal_pattern(sw.model, sw.mode(b, value=kc * 1e6)[1])["dominant_order"]
        return [_r_order(q, key, float(ours),
                         {"*": f"largest circumferential harmonic (at {kc:g} MN/m)", "differs":
                          f"largest circumferential harmonic (at {kc:g} MN/m): another order, another mode"})]
    f_t = float(p[(p["mode"] == m) & (p["unit"] == "Hz") & (p["group"] == "table71")]["value"].iloc[0])
    f_n, vec = _nearest_vector(sw, kc, f_t)
    ours = ca.disc_nodal_pattern(sw.model, vec)["dominant_order"]
    return [_none(_r_order, q, key, _NO_MODE),
            _r_order(f"nearest mode to {m}: dominant disc diametral order", key, float(ours),
                     {"*": f"our nearest mode ({f_n:.0f} Hz) at {kc:g} MN/m, stable or not; shown, not counted"},
                     stand_in=True)]


_PATTERN_ITEMS = (("nodes_out", "nodes_outside", "count"), ("antinodes_out", "antinodes_outside", "count"),
                  ("nodes_in", "nodes_inside", "count"), ("antinodes_in", "antinodes_inside", "count"),
                  ("nodes_total", "nodes_total", "count"), ("spacing_out", "spacing_outside_deg", "node_spacing"),
                  ("implied_order", "implied_order", "diametral_order"))
_EXP_ITEMS = (("nodes_out", "nodes_outside", "count"), ("antinodes_out", "antinodes_outside", "count"),
              ("spacing", "spacing_outside_deg", "node_spacing"))


def _pattern(m, kc_ref, form):
    sw, b, kc = unstable_point(24.0, m, kc_ref, form)
    return kc, None if b is None else ca.disc_nodal_pattern(sw.model, sw.mode(b, value=kc * 1e6)[1])


def _pattern_rows(m, kc_ref, form):
    """Node pattern of our mode ``m`` on the outer ring against §7.4 (no counterpart: differs)."""
    kc, pat = _pattern(m, kc_ref, form)
    rows = []
    for k, col, kind in _PATTERN_ITEMS:
        key = f"{m}_{k}"
        if key not in published(7).index:
            continue
        q = f"mode {m}: {k.replace('_', ' ')} (outer edge, 93 deg arc)"
        unit = "deg" if kind == "node_spacing" else "-"
        if pat is None:
            rows.append(_r_shape(kind, q, key, None, f"{NO_COUNTERPART}: {_NO_MODE}", unit, no_counterpart=True))
        else:
            rows.append(_r_shape(kind, q, key, float(pat[col]),
                                 f"our mode at {kc:g} MN/m, outer ring, principal-phase real shape", unit))
    return rows


def _experiment_rows(m, kc_ref, pref, form):
    """Holographic fringes outside the caliper (Fieldhouse and Newcomb) against our mode ``m``."""
    kc, pat = _pattern(m, kc_ref, form)
    rows = []
    for k, col, kind in _EXP_ITEMS:
        q = f"experiment vs our mode {m}: {k.replace('_', ' ')}"
        unit = "deg" if kind == "node_spacing" else "-"
        if pat is None:
            rows.append(_r_shape(kind, q, f"{pref}_{k}", None, f"{NO_COUNTERPART} of the thesis's mode {m}: "
                                 f"{_NO_MODE}", unit, no_counterpart=True))
        else:
            rows.append(_r_shape(kind, q, f"{pref}_{k}", float(pat[col]),
                                 "holographic fringes outside the caliper (Fieldhouse and Newcomb) vs our mode", unit))
    return rows


def _outboard_dominates(form):
    """1 if the outboard pad carries more kinetic energy than the inboard in every significant mode."""
    ep = thesis_episodes(24.0, form=form)
    sw = thesis_sweep(24.0, form=form)
    holds = 1.0
    for _, e in ep[ep["max_sigma_ansys"] >= SIGNIFICANT_SIGMA_ANSYS].iterrows():
        part = ca.participation(sw.model, sw.mode(int(e["branch"]), value=e["kc_at_max"] * 1e6)[1])
        share = part.drop_duplicates("component").set_index("component")["energy_share"]
        holds = min(holds, float(share["outboard"] > share["inboard"]))
    return holds


def shapes_table(form: str = "reduced") -> ComparisonTable:
    """§7.3.3, §7.4.1-7.4.2: diametral content and disc node patterns of the unstable modes.

    Each matched mode is taken at the thesis's K_c if it is unstable there,
    else at its nearest unstable K_c; real shape at the principal phase.  A
    thesis mode without counterpart gets ``differs`` (no counterpart) rows; its
    order is also shown for our nearest mode, as a stand-in (not counted).
    """
    rows = []
    for m in "ABDEF":
        rows += _order_rows(m, form)
    for m, kc_ref in (("C", 150.0), ("F", 500.0)):
        rows += _pattern_rows(m, kc_ref, form)
    for m, kc_ref, pref in (("C", 150.0, "exp_low"), ("F", 500.0, "exp_high")):
        rows += _experiment_rows(m, kc_ref, pref, form)
    e = mode_matches(24.0, form=form).get("C")
    q = "experiment low-pressure squeal frequency vs our mode C onset"
    rows.append(_r_freq(q, "exp_low_squeal_hz", e["f_first_hz"],
                        {"*": "our mode C frequency at its first unstable K_c (the thesis's C: 7753 Hz)"})
                if e is not None else _none(_r_freq, q, "exp_low_squeal_hz", f"of the thesis's mode C: {_NO_MODE}"))
    v, src = _pv("outboard_dominates")
    rows.append(Row("outboard pad moves more than inboard in every unstable mode (1 = holds)", v,
                    _outboard_dominates(form), kind="claim", source=src,
                    reason={"reproduced": "kinetic-energy share outboard > inboard for each significant mode",
                            "differs": "in at least one significant mode the inboard pad carries more energy"},
                    unit="-"))
    return compare("Sec 7.3.3, 7.4: disc diametral content and node patterns (Ks = 24 MN/m)", rows)


# ----------------------------------------------------------------------------- phases
PHASE_KC_MN = (100.0, 150.0, 200.0, 250.0, 300.0, 350.0, 425.0)
PHASE_GRID_MN = tuple(sorted(set(np.arange(50.0, 601.0, 50.0)) | {425.0}))


def thesis_phase_folds(kc):
    """Phase folds (deg) of Table 7.2 at ``kc`` (MN/m), recomputed with atan2 from the printed components."""
    p = published(7)
    z = {}
    for n in ("in", "d", "out"):
        z[n] = complex(p.loc[f"p{kc:g}_{n}_re", "value"], p.loc[f"p{kc:g}_{n}_im", "value"])
    ph = {k: np.degrees(np.angle(v)) for k, v in z.items()}

    def fold(a, b):
        d = (ph[a] - ph[b] + 180.0) % 360.0 - 180.0
        return min(abs(d), 180.0 - abs(d))
    return {"in_out": fold("in", "out"), "in_disc": fold("in", "d"), "out_disc": fold("out", "d")}


_FOLDS = (("in_out", "fold_inboard_outboard_deg", "inboard vs outboard"),
          ("in_disc", "fold_inboard_disc_deg", "inboard vs disc"),
          ("out_disc", "fold_outboard_disc_deg", "outboard vs disc"))


def _phase_row(q, thesis, ours, src, reason):
    """A phase row (thesis value computed from Table 7.2; ``ours`` None: no counterpart)."""
    if ours is None:
        return Row(q, _sig(thesis, 4), None, kind="phase", source=src, unit="deg", sig=3,
                   reason=f"{NO_COUNTERPART}: {reason}", no_counterpart=True)
    return Row(q, _sig(thesis, 4), _sig(ours, 4), kind="phase", source=src, unit="deg", sig=3, reason=reason)


def _mean_lag(ph):
    """Mean inboard-outboard fold over the unstable points of our mode C (None if it has none)."""
    uns = ph[ph["sigma"] > 1e-6 * np.abs(ph["sigma"] + 1j * ph["f_hz"] * _TWO_PI)]
    return float(uns["fold_inboard_outboard_deg"].mean()) if len(uns) else None


def phase_table(form: str = "reduced") -> ComparisonTable:
    """Table 7.2 / Fig 7.16: phase relations of the normal displacements in mode C.

    Phases are recomputed with atan2 from the printed components (the printed
    angles mix quadrant conventions).  Compared: the *fold*
    ``min(|d|, 180 - |d|)`` of each phase difference d (distance from a
    standing, in- or anti-phase relation; 0 for a real, uncoupled mode), which
    does not depend on the eigenvector's global phase.  Nodes 4430 / 20520 / 14430.
    """
    sw = thesis_sweep(24.0, PHASE_GRID_MN, form)
    e = mode_matches(24.0, PHASE_GRID_MN, form).get("C")
    ph = None if e is None else ca.phase_study(sw, int(e["branch"]), np.array(PHASE_KC_MN) * 1e6).set_index("param")
    why = "fold = distance from an in/anti-phase relation (atan2 phases)" if e is not None else \
        f"of the thesis's mode C: {_NO_MODE}"
    rows = []
    for kc in PHASE_KC_MN:
        th = thesis_phase_folds(kc)
        src = str(published(7).loc[f"p{kc:g}_in_re", "provenance"])
        for k, col, lab in _FOLDS:
            rows.append(_phase_row(f"{kc:g} MN/m: phase fold {lab}", th[k],
                                   None if ph is None else ph.loc[kc * 1e6, col], src, why))
    v, src = _pv("pad_lag_deg")
    lag = None if ph is None else _mean_lag(ph)
    rows.append(_phase_row("mean inboard-outboard phase fold over the unstable points", v, lag, src,
                           "the thesis: about 43 deg throughout its unstable range" if lag is not None else
                           (why if ph is None else "our mode C is not unstable at any K_c of Table 7.2")))
    return compare("Table 7.2 / Fig 7.16: phases of the normal displacements in mode C "
                   "(nodes 4430, 20520, 14430)", rows)


# ----------------------------------------------------------------------------- setup
#: One unit of the last printed digit of the §7.2 line pressures (0.1 and 1.2 MPa): 0.1 MPa, in bar.
_PRINTED_PRESSURE_UNIT_BAR = 1.0


def setup_table() -> ComparisonTable:
    """§7.2: the K_c range as line pressure (Ch 6 relation) and the free-disc frequencies of §7.3.1."""
    rows = []
    for key, kc in (("p_at_kc_first", 50e6), ("p_at_kc_last", 600e6)):
        v, src = _pv(key)
        for how, q, why in (("gw", "exact GW, Ch 6", "inverse of squeal.thesis_contact_stiffness"),
                            ("eq6.49", "eq 6.49 line", "K_c / 47.221 MN/m per bar")):
            rows.append(row("printed_half_digit", f"line pressure at {kc / 1e6:g} MN/m ({q})", v,
                            _sig(ca.line_pressure_bar(kc, how), 4), source=src, unit="bar",
                            scale=_PRINTED_PRESSURE_UNIT_BAR,
                            reason={"*": f"{why}; tolerance half a unit of the printed 0.1 / 1.2 MPa"}))
    d = disc_model()
    f = d.natural_frequencies(0, 14000)
    o = d.diametral_orders(0, 14000)
    for n in (6, 7, 8):
        rows.append(_r("freq_component", f"disc {n}th diametral frequency (inner edge pinned)", f"disc_{n}d_hz",
                       float(np.mean(f[o == n])),
                       {"*": "our disc model of Ch 4 (deck SUBDISC, full shell DOFs)"}, "Hz"))
    return compare("Sec 7.2-7.3.1: set-up numbers", rows)


def all_tables(form: str = None, *, components: str = None) -> dict[str, ComparisonTable]:
    """Every Chapter 7 comparison table, by name, on the ``form`` of the coupled model.

    Parameters
    ----------
    form : {'reduced', 'full'}
        ``'reduced'`` (the as-run model, primary, the default) titles the tables
        as they are; ``'full'`` adds "(full model)" to each title
        (:data:`squeal.thesis.forms.FORMS`).
    components : str, optional
        Deprecated name of ``form`` (FutureWarning).

    Returns
    -------
    dict of str to ComparisonTable
        setup, splane, table_7_1, support, shapes, phase.

    Raises
    ------
    ValueError
        ``form`` not one of :data:`FORMS`.
    """
    form = check_form(form_from_alias(form, components))
    out = {"setup": setup_table(), "splane": splane_table(form), "table_7_1": table_7_1(form),
           "support": support_table(form), "shapes": shapes_table(form), "phase": phase_table(form)}
    if form == "full":
        for t in out.values():
            t.title += " (full model)"
    return out


def clear_caches() -> None:
    """Empty the caches of this module and of the matching it uses (:mod:`squeal.thesis.matching`)."""
    _support_by_model.cache_clear()
    matching.clear_caches()
