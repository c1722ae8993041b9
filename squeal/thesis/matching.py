r"""Which of our unstable episodes is which thesis mode: the book's one episode matching (§7.3, §8).

Every page that names a thesis mode (Ch 7, Ch 8, Readings, Convergence, Beyond,
Conclusions) takes it from here:

* :func:`assign_episodes` -- the gated one-to-one match of an episode table to
  references ``{label: dict(f=Hz, p=param or None, at='mid'|'first')}``: cost
  ``|f_o - f_t| / f_t + w |p_o - p_t| / span`` on the episodes' mid-points (or
  first unstable points), allowed only within the 8 % frequency gate, Hungarian
  assignment with a decision margin (:func:`squeal.thesis.letters.match_references`).
  Chapter 8 uses it with its own references (§8.3-8.5).
* :func:`episode_letters` -- the thesis's letters of a K_c sweep's episodes
  (:func:`squeal.thesis.letters.label_episodes`, the references of Table 7.1
  and §7.3.2), as row positions.
* :func:`thesis_sweep`, :func:`thesis_episodes`, :func:`mode_matches`,
  :func:`match_flags`, :func:`letters_on` -- the thesis's K_c sweep of the
  baseline (50-600 MN/m, step 50) on one model ``form`` (``'reduced'``: the
  as-run superelements; ``'full'``: every FE DOF), its episodes (K_c in MN/m) and
  their letters; cached per (K_s, grid, form), tables returned as copies
  (:func:`clear_caches` empties the caches).

Examples
--------
>>> import pandas as pd
>>> ep = pd.DataFrame({"f_first_hz": [7600.0, 9000.0], "f_last_hz": [7800.0, 9100.0],
...                    "p_first": [100e6, 300e6], "p_last": [200e6, 400e6],
...                    "significant": [True, True]})
>>> assign_episodes(ep, {"C": dict(f=7700.0, p=150e6), "X": dict(f=5000.0, p=None)})
{'C': 0, 'X': None}
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np
import pandas as pd

from squeal.thesis import coupled_analysis as ca
from squeal.thesis import letters

__all__ = ["assign_episodes", "episode_letters", "thesis_sweep", "thesis_episodes", "mode_matches",
           "match_flags", "letters_on", "clear_caches"]


def assign_episodes(episodes: pd.DataFrame, refs: dict, gate: float = letters.MATCH_FREQ_GATE,
                    kc_weight: float = 0.5, kc_span: float = 550e6, significant_only: bool = True) -> dict:
    r"""Reference label -> row label of ``episodes`` (or None), one-to-one, by the book's matching rule.

    Parameters
    ----------
    episodes : DataFrame
        Episodes with ``f_first_hz, f_last_hz, p_first, p_last`` (parameter in
        the references' unit) and, with ``significant_only``, a bool column
        ``significant``.
    refs : dict
        ``{label: dict(f=Hz, p=param or None, at='mid'|'first')}``: the thesis's
        frequency and parameter value (mid-point of the unstable range, or the
        onset with ``at='first'``); ``p=None`` leaves the parameter term out.
        Every label is compared at the same point.
    gate : float
        Largest relative frequency difference of a match (8 %).
    kc_weight, kc_span : float
        Weight and span of the parameter term of the cost
        ``|f_o - f_t| / f_t + kc_weight |p_o - p_t| / kc_span`` (for a mu sweep
        ``kc_span=0.6``).
    significant_only : bool
        Match only the significant episodes.

    Returns
    -------
    dict
        ``{label: index label of episodes or None}``.

    Raises
    ------
    ValueError
        References compared at different points (``'mid'`` and ``'first'``).
    """
    labels = list(refs)
    ep = episodes[episodes["significant"]] if significant_only else episodes
    out = {m: None for m in labels}
    if ep.empty or not labels:
        return out
    groups = {refs[m].get("at", "mid") == "first" for m in labels}
    if len(groups) > 1:
        raise ValueError("refs: compare every label at the same point ('mid' or 'first')")
    if groups.pop():
        f_o, p_o = ep["f_first_hz"].to_numpy(float), ep["p_first"].to_numpy(float)
    else:
        f_o = 0.5 * (ep["f_first_hz"] + ep["f_last_hz"]).to_numpy(float)
        p_o = 0.5 * (ep["p_first"] + ep["p_last"]).to_numpy(float)
    ref = {m: (refs[m].get("p"), refs[m]["f"]) for m in labels}
    for m, x in letters.match_references(f_o, p_o, ref, gate=gate, p_weight=kc_weight,
                                         p_span=kc_span).items():
        out[m] = None if x.row is None else ep.index[x.row]
    return out


def episode_letters(ep: pd.DataFrame, ks_mn: float = 24.0) -> dict:
    """Thesis mode letter -> row position in ``ep`` (or None): :func:`squeal.thesis.letters.label_episodes`.

    Parameters
    ----------
    ep : DataFrame
        Episodes of a K_c sweep at the thesis's support stiffness ``ks_mn``.
    ks_mn : float
        2.4, 24 or 240 MN/m (the letters of Table 7.1 and §7.3.2).

    Returns
    -------
    dict
        ``{letter: position or None}``; :func:`match_flags` tells which are ambiguous.
    """
    return {m: x.row for m, x in letters.label_episodes(ep, ks_mn).items()}


@lru_cache(maxsize=16)
def _sweep(ks_mn, kc_mn, form) -> ca.CoupledSweep:
    kc = ca.THESIS_KC_N_PER_M if kc_mn is None else np.asarray(kc_mn, float) * 1e6
    return ca.sweep_kc(kc, ks=ks_mn * 1e6, form=form)


def thesis_sweep(ks_mn: float = 24.0, kc_mn: tuple | None = None, form: str = "reduced") -> ca.CoupledSweep:
    """Projected, tracked K_c sweep of the baseline at ``ks_mn`` MN/m (cached per grid and form).

    Parameters
    ----------
    ks_mn : float
        Support stiffness per pad, MN/m.
    kc_mn : tuple of float, optional
        K_c values in MN/m (default the thesis's 50..600 step 50).
    form : {'reduced', 'full'}
        The coupled model's form: the as-run superelements or every FE DOF.

    Returns
    -------
    squeal.thesis.coupled_analysis.CoupledSweep
        The cached sweep (shared: do not modify it).
    """
    return _sweep(float(ks_mn), kc_mn, form)


@lru_cache(maxsize=16)
def _episodes(ks_mn, kc_mn, form) -> pd.DataFrame:
    ep = ca.unstable_episodes(_sweep(ks_mn, kc_mn, form))
    for c in ("p_first", "p_last", "p_at_max"):
        ep[c] = ep[c] / 1e6
    return ep.rename(columns={"p_first": "kc_first", "p_last": "kc_last", "p_at_max": "kc_at_max"})


def thesis_episodes(ks_mn: float = 24.0, kc_mn: tuple | None = None, form: str = "reduced") -> pd.DataFrame:
    """:func:`squeal.thesis.coupled_analysis.unstable_episodes` of :func:`thesis_sweep`, K_c in MN/m.

    Parameters as :func:`thesis_sweep`.

    Returns
    -------
    DataFrame
        A copy of the cached table (``kc_first, kc_last, kc_at_max`` in MN/m).
    """
    return _episodes(float(ks_mn), kc_mn, form).copy()


@lru_cache(maxsize=16)
def _matches(ks_mn, kc_mn, form) -> dict:
    ep = _episodes(ks_mn, kc_mn, form)
    return {m: (None if j is None else ep.iloc[j]) for m, j in episode_letters(ep, ks_mn).items()}


def mode_matches(ks_mn: float = 24.0, kc_mn: tuple | None = None, form: str = "reduced") -> dict:
    """Thesis mode letter -> our episode (a row of :func:`thesis_episodes`) or None.

    Parameters as :func:`thesis_sweep`.

    Returns
    -------
    dict
        ``{letter: Series or None}``, copies of the cached rows.
    """
    return {m: (None if e is None else e.copy()) for m, e in _matches(float(ks_mn), kc_mn, form).items()}


def match_flags(ks_mn: float = 24.0, kc_mn: tuple | None = None, form: str = "reduced") -> dict:
    """Thesis letter -> True where its match is within the decision margin of another reading.

    Parameters as :func:`thesis_sweep`.
    """
    ep = _episodes(float(ks_mn), kc_mn, form)
    return {m: x.ambiguous for m, x in letters.label_episodes(ep, ks_mn).items()}


def letters_on(sw: ca.CoupledSweep, ks_mn: float = 24.0, form: str = "reduced") -> dict:
    """``{episode: letter}`` of another sweep of the same model (e.g. the 10 MN/m root-locus grid).

    The letters are those of the thesis-grid matching (:func:`mode_matches`),
    carried by shared eigenvalues (:func:`squeal.thesis.letters.carry`), so a
    figure never names an episode that the tables do not.

    Parameters
    ----------
    sw : CoupledSweep
        A K_c sweep of the model of ``form`` at ``ks_mn``.
    ks_mn : float
        Support stiffness, MN/m.
    form : {'reduced', 'full'}
        The model form of ``sw``.
    """
    mm = _matches(float(ks_mn), None, form)
    coarse = ca.unstable_points(thesis_sweep(ks_mn, form=form))
    fine = ca.unstable_points(sw)
    by_track = letters.carry({m: int(e["track"]) for m, e in mm.items() if e is not None}, coarse, fine)
    ep = ca.unstable_episodes(sw)
    return {int(e["episode"]): by_track[int(e["track"])] for _, e in ep.iterrows()
            if int(e["track"]) in by_track}


def clear_caches() -> None:
    """Empty this module's caches (sweeps, episodes, matches)."""
    for f in (_sweep, _episodes, _matches):
        f.cache_clear()
