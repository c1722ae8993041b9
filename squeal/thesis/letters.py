r"""The thesis's mode letters: which of our unstable episodes is thesis mode A, B, ... (§7.3).

One labelling rule for every page of the book (Ch 7, Ch 8, Readings, Convergence,
Beyond, Conclusions):

* **Significant.** An episode counts when its largest real part ``sigma/2pi``
  reaches :data:`SIGNIFICANT_SIGMA_ANSYS` (10 1/s: the thesis names modes with
  real parts of 13 and more and sets mode B aside as minor).  Within
  :data:`SIGNIFICANCE_MARGIN` (5 %) of that level the decision is *ambiguous*
  (:func:`significance`).
* **Matched.** Significant episodes are assigned to the thesis letters one-to-one
  (Hungarian algorithm, :func:`squeal.solve.tracking.gated_assignment`) on the cost
  ``|f_o - f_t| / f_t + 0.5 |p_o - p_t| / span`` (mid-points of the unstable
  frequency and parameter ranges against the thesis's; ``span`` 550 MN/m for K_c),
  allowed only where the frequencies differ by at most :data:`MATCH_FREQ_GATE`
  (8 %).  A match whose second reading (the best assignment without it, or the
  gate within :data:`GATE_MARGIN_REL`) is within :data:`MATCH_MARGIN` is marked
  ambiguous.  The letters keep their meaning on every page: a letter is only
  ever given by this rule against the thesis's own values
  (``data/ch7_published.csv``, :func:`thesis_references`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from squeal.io.data import load_table
from squeal.solve.tracking import gated_assignment

__all__ = ["SIGNIFICANT_SIGMA_ANSYS", "SIGNIFICANCE_MARGIN", "MATCH_FREQ_GATE", "MATCH_MARGIN",
           "GATE_MARGIN_REL", "MODES_AT", "KC_SPAN_MN", "Match", "significance", "thesis_references",
           "match_references", "label_episodes", "carry"]

#: Episodes with max sigma/2pi below this (1/s) are not "significant" (§7.3.1: B, 13, minor).
SIGNIFICANT_SIGMA_ANSYS = 10.0
#: Relative margin of the significance level: within it the decision is ambiguous.
SIGNIFICANCE_MARGIN = 0.05
#: Largest relative frequency difference of a match.
MATCH_FREQ_GATE = 0.08
#: Decision margin of a match, in cost units (relative frequency): 0.5 % of frequency.
MATCH_MARGIN = 0.005
#: A match whose frequency difference is within this of the gate is ambiguous.
GATE_MARGIN_REL = 0.002
#: Thesis letters per support stiffness (MN/m) of Table 7.1 and §7.3.2.
MODES_AT = {24.0: "ABCDEF", 2.4: "ACF", 240.0: "GF"}
#: K_c span of the matching cost's parameter term, MN/m (the 50-600 MN/m sweep).
KC_SPAN_MN = 550.0


@dataclass(frozen=True)
class Match:
    """One thesis letter's episode: ``row`` (position in the episode table) or None, and ``ambiguous``."""

    letter: str
    row: int | None
    ambiguous: bool = False


def significance(max_sigma_ansys, level=SIGNIFICANT_SIGMA_ANSYS, margin=SIGNIFICANCE_MARGIN):
    """``'yes'``, ``'no'`` or ``'ambiguous'`` per episode (largest sigma/2pi against the level).

    Examples
    --------
    >>> significance([3.0, 9.8, 42.0]).tolist()
    ['no', 'ambiguous', 'yes']
    """
    x = np.asarray(max_sigma_ansys, float)
    out = np.where(x >= level, "yes", "no").astype(object)
    out[np.abs(x - level) < margin * level] = "ambiguous"
    return out


def thesis_references(ks_mn: float = 24.0) -> dict:
    """``{letter: (kc_mid_mn, f_mid_hz)}``: the mid-points of what the thesis prints per mode.

    Raises
    ------
    ValueError
        A support stiffness the thesis has no letters for (2.4, 24 or 240 MN/m).
    """
    ks_mn = float(ks_mn)
    if ks_mn not in MODES_AT:
        raise ValueError(f"ks_mn must be one of {sorted(MODES_AT)} MN/m (the thesis's runs), got {ks_mn!r}")
    p = load_table("ch7_published")
    out = {}
    for m in MODES_AT[ks_mn]:
        sel = p[(p["mode"] == m) & np.isclose(p["ks_mn_per_m"], ks_mn) & p["group"].isin(["table71", "ks"])]
        kc = sel[sel["unit"] == "MN/m"]["value"].to_numpy(float)
        f = sel[sel["unit"] == "Hz"]["value"].to_numpy(float)
        out[m] = (float(np.mean(kc)), float(np.mean(f)))
    return out


def match_references(f_obs, p_obs, refs: dict, eligible=None, gate=MATCH_FREQ_GATE, p_weight=0.5,
                     p_span=KC_SPAN_MN, margin=MATCH_MARGIN) -> dict:
    """Label -> :class:`Match`, one-to-one, by the module's matching rule.

    Parameters
    ----------
    f_obs, p_obs : array_like
        Per episode: frequency (Hz) and parameter value (same units as the
        references) at which it is compared.
    refs : dict
        ``{label: (p_ref or None, f_ref_hz)}``; ``p_ref=None`` leaves the
        parameter term out.
    eligible : array_like of bool, optional
        Episodes that may be matched (default all).
    gate, p_weight, p_span, margin : float
        Frequency gate, weight and span of the parameter term, decision margin.
    """
    f_obs = np.asarray(f_obs, float)
    p_obs = np.asarray(p_obs, float)
    labels = list(refs)
    out = {m: Match(m, None) for m in labels}
    if not f_obs.size or not labels:
        return out
    ok = np.ones(f_obs.size, bool) if eligible is None else np.asarray(eligible, bool)
    cost = np.zeros((len(labels), f_obs.size))
    df = np.zeros_like(cost)
    for i, m in enumerate(labels):
        p_t, f_t = refs[m]
        df[i] = np.abs(f_obs - f_t) / f_t
        cost[i] = df[i] + (0.0 if p_t is None else p_weight * np.abs(p_obs - p_t) / p_span)
    allowed = (df <= gate) & ok[None, :]
    cand = (df <= gate + GATE_MARGIN_REL) & ok[None, :]
    sure = (df <= gate - GATE_MARGIN_REL) & ok[None, :]
    for i, j, amb in gated_assignment(cost, allowed, margin, cand, sure, unmatched=1.0):
        out[labels[i]] = Match(labels[i], int(j), amb)
    return out


def label_episodes(ep: pd.DataFrame, ks_mn: float = 24.0) -> dict:
    """Thesis letter -> :class:`Match` (row position in ``ep`` or None) for a K_c sweep's episodes.

    ``ep``: episodes with K_c in MN/m (``kc_first, kc_last``) or in N/m
    (``p_first, p_last``) and ``f_first_hz, f_last_hz, max_sigma_ansys``.  Only
    episodes whose significance is ``'yes'`` are matched.
    """
    ref = thesis_references(ks_mn)
    if ep.empty:
        return {m: Match(m, None) for m in ref}
    if "kc_first" in ep:
        k_o = 0.5 * (ep["kc_first"] + ep["kc_last"]).to_numpy(float)
    else:
        k_o = 0.5e-6 * (ep["p_first"] + ep["p_last"]).to_numpy(float)
    f_o = 0.5 * (ep["f_first_hz"] + ep["f_last_hz"]).to_numpy(float)
    strong = significance(ep["max_sigma_ansys"]) == "yes"
    return match_references(f_o, k_o, ref, strong)


def carry(letter_tracks: dict, points_from: pd.DataFrame, points_to: pd.DataFrame, rtol=1e-6) -> dict:
    """Letters given on one grid carried to another sweep of the same model: ``{track: letter}``.

    A letter is decided once, on the thesis's 50 MN/m grid (:func:`label_episodes`);
    a finer sweep of the same model (e.g. the 10 MN/m grid of the root-locus
    figures) holds the same eigenvalues at the shared grid values, so a track of
    ``points_to`` that passes through an unstable point of the lettered track of
    ``points_from`` (same parameter, frequency equal to ``rtol``) carries its
    letter; no other track does.  A track reached by two letters carries both
    (``'A/C'``).

    Parameters
    ----------
    letter_tracks : dict
        ``{letter: track of points_from}``.
    points_from, points_to : DataFrame
        :func:`squeal.thesis.coupled_analysis.unstable_points` tables (``param,
        f_hz, track``).
    """
    out: dict = {}
    pt = points_to["param"].to_numpy(float)
    ft = points_to["f_hz"].to_numpy(float)
    tt = points_to["track"].to_numpy()
    for m, tr in letter_tracks.items():
        src = points_from[points_from["track"] == tr]
        hit = set()
        for p, f in zip(src["param"].to_numpy(float), src["f_hz"].to_numpy(float)):
            same = np.isclose(pt, p, rtol=1e-12, atol=0.0) & (np.abs(ft - f) <= rtol * f)
            hit |= {int(t) for t in tt[same]}
        for t in sorted(hit):
            out[t] = m if t not in out else f"{out[t]}/{m}"
    return out
