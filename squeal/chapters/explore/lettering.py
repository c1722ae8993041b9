r"""The thesis letters on the explorer's root loci: Ch 7's over K_c, Ch 8's (§8.3) over mu.

A letter is decided once, by the book's one labelling rule
(:func:`squeal.thesis.letters.match_references`), on the sweep of the chapter that
names it, and carried to another sweep of the same model only through unstable
eigenvalues the two share (:func:`squeal.thesis.letters.carry`), so a figure never
names an episode the chapter's tables do not:

* over K_c: the Ch 7 letters of the thesis's model at K_s = 2.4, 24 or 240 MN/m,
  decided on its 50 MN/m grid (:func:`squeal.chapters.ch7.tables.letters_on`);
* over mu: the §8.3 letters A-C, decided as the Ch 8 tables decide them
  (:func:`squeal.chapters.ch8.tables.matches` with
  :func:`squeal.chapters.ch8.tables.mu_references`: each episode compared at its
  exact onset, mu span 0.6) on the Ch 8 case ``mu_kc300`` -- the as-run model at
  K_c = 300 MN/m, mu from 0 to 0.7 in steps of 0.025
  (:func:`squeal.chapters.ch8.studies.study_cases`).  Its letters reach a mu sweep of
  the same model at the same K_c (the explorer's 0.05 grid shares every other value).
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from squeal.chapters.caching import cached_copy
from squeal.chapters.ch7 import tables as ch7_tables
from squeal.chapters.ch8 import studies as ch8_studies
from squeal.chapters.ch8 import tables as ch8_tables
from squeal.thesis import coupled_analysis as ca
from squeal.thesis import letters

__all__ = ["clear_caches", "MU_CASE", "mu_case", "mu_case_result", "mu_matches", "mu_letters_on", "kc_letters_on"]

#: Name of the Ch 8 case whose episodes carry the §8.3 letters.
MU_CASE = "mu_kc300"


def clear_caches() -> None:
    """Forget the Ch 8 case computed for the mu locus's letters (computed again on next use)."""
    mu_case_result.cache_clear()


def mu_case() -> ch8_studies.Case:
    """The Ch 8 case :data:`MU_CASE` (as the Ch 8 page runs it)."""
    return next(c for c in ch8_studies.study_cases(["mu"]) if c.name == MU_CASE)


@cached_copy(maxsize=1)
def mu_case_result() -> ch8_studies.CaseResult:
    """:func:`squeal.chapters.ch8.studies.run_case` of :func:`mu_case` (once per process; do not modify)."""
    return ch8_studies.run_case(mu_case())


def mu_matches() -> dict:
    """``{letter: episode row of the Ch 8 case, or None}``: the Ch 8 tables' §8.3 matching."""
    res = mu_case_result()
    return ch8_tables.matches({MU_CASE: res}, MU_CASE, ch8_tables.mu_references(), kc_span=0.6,
                              use_onset=True)


def _episode_letters(sw: ca.CoupledSweep, by_track: dict) -> dict:
    ep = ca.unstable_episodes(sw)
    return {int(e["episode"]): by_track[int(e["track"])] for _, e in ep.iterrows()
            if int(e["track"]) in by_track}


def _structure(options):
    return replace(options, kc=None, mu=None)


def mu_letters_on(sw: ca.CoupledSweep, kc: float | None = None) -> dict:
    """``{episode of sw: letter}``: the §8.3 letters carried to a mu sweep (module docstring).

    ``kc``: the sweep's K_c, N/m (default its model's; a projected family built at
    another K_c, as the explorer's, passes it).  Empty unless ``sw`` is a mu sweep of
    the case's model (the thesis's, as run: every option but K_c and mu equal) at the
    case's K_c; the case is computed only then.  The structure matrices are the
    model's: a caller that changes them (the explorer's pad-modulus factor) must not
    ask.

    Examples
    --------
    >>> import numpy as np
    >>> sw = ca.sweep_mu(np.round(np.arange(0.0, 0.7001, 0.05), 3), kc=300e6)
    >>> sorted(mu_letters_on(sw).values())
    ['A', 'C']
    """
    case = mu_case()
    kc = float(sw.model.options.kc if kc is None else kc)
    if (sw.param != "mu" or not np.isclose(kc, case.kc, rtol=1e-9, atol=0.0)
            or _structure(sw.model.options) != _structure(case.model().options)):
        return {}
    res = mu_case_result()
    tracks = {m: int(e["track"]) for m, e in mu_matches().items() if e is not None}
    return _episode_letters(sw, letters.carry(tracks, res.points, ca.unstable_points(sw)))


def kc_letters_on(sw: ca.CoupledSweep, ks_mn: float) -> dict:
    """``{episode of sw: letter}``: the Ch 7 letters carried to a K_c sweep (empty for a mu sweep)."""
    if sw.param != "kc" or float(ks_mn) not in letters.MODES_AT:
        return {}
    return ch7_tables.letters_on(sw, float(ks_mn))
