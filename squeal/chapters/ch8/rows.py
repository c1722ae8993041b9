"""The row makers and study results of the Chapter 8 comparison tables (``data/ch8_published.csv``).
"""

from __future__ import annotations

from functools import partial

import numpy as np

from squeal.chapters.caching import cached_copy
from squeal.chapters.ch8 import studies as pm
from squeal.thesis.matching import assign_episodes
from squeal.validation.published import published_value
from squeal.validation.table import NO_COUNTERPART, Row, row
from squeal.validation.tolerances import round_sig

__all__ = ["THESIS_ANGLE_OFFSET_DEG", "SLOT_COUNTS", "RUBBING_R_MIN_M", "TWO_PI", "six_figures",
           "published8", "results", "NO_MODE", "published_row", "kc_row", "freq_row", "real_rows",
           "count_row", "mu_row", "holds_row", "WHY_KC", "WHY_FREQ", "WHY_REAL", "WHY_COUNT",
           "WHY_MU", "matches", "n_significant", "max_sigma", "exists_row", "kc_of", "sigma_of",
           "clear_caches"]


#: Thesis rotation angle minus ours (slot axis 30 deg vs our 27 deg ahead of the pad centre).
THESIS_ANGLE_OFFSET_DEG = 3.0


#: Slot numbers of Table 8.4 (0 = plain disc).
SLOT_COUNTS = (0, 4, 5, 6, 10, 12)


#: The friction-path radius of the rubbing-path slot variant (inner edge of the pad face), m.
RUBBING_R_MIN_M = 0.0895

TWO_PI = 2 * np.pi


def six_figures(x, digits=6):
    return round_sig(x, digits)


published8 = partial(published_value, 8)


@cached_copy(maxsize=1)
def _default_results():
    return pm.run_cases(pm.study_cases())


def results(res=None) -> dict:
    """``res`` or, if None, every study case run serially in this process (cached)."""
    return _default_results() if res is None else res


# ----------------------------------------------------------------------------- rows
#: Why a thesis mode has no counterpart, unless a row says otherwise.
NO_MODE = "none of our significant unstable modes lies within 8 % of its frequency"


def _missing(x) -> bool:
    return x is None or not np.isfinite(float(x))


def published_row(kind, q, key, ours, why, unit, sig=4, thesis=None, missing=NO_MODE, digits=6):
    """A row of ``kind`` for published ``key``; without a value of ours a no-counterpart row (``missing``: why)."""
    v, src = published8(key)
    v = v if thesis is None else thesis
    if _missing(ours):
        return row(kind, q, v, None, source=src, reason=f"{NO_COUNTERPART}: {missing}", unit=unit, sig=sig,
                   no_counterpart=True)
    return row(kind, q, v, round_sig(float(ours), digits), source=src, reason=why, unit=unit, sig=sig)


def kc_row(q, key, ours_mn, why, missing=NO_MODE):
    return published_row("kc_grid", q, key, ours_mn, why, "MN/m", missing=missing)


def freq_row(q, key, ours, why, missing=NO_MODE):
    return published_row("freq_coupled", q, key, ours, why, "Hz", missing=missing)


def real_rows(q, key, ours_sigma, why, missing=NO_MODE):
    """Two rows: the real part as sigma/2pi (primary) and as sigma."""
    a = None if _missing(ours_sigma) else ours_sigma / TWO_PI
    return [published_row("real_part", f"{q} as sigma/2pi", key, a, why, "1/s", sig=3, missing=missing),
            published_row("real_part", f"{q} as sigma", key, ours_sigma,
               {"*": "the same real part read as sigma (1/s), the other convention"}, "1/s", sig=3, missing=missing)]


def count_row(q, key, ours, why):
    return published_row("count", q, key, float(ours), why, "-")


def mu_row(q, key, ours, why, thesis=None, missing=NO_MODE):
    return published_row("critical_mu", q, key, None if _missing(ours) else round(float(ours), 3), why, "-", sig=3,
              thesis=thesis, missing=missing)


def holds_row(q, key, holds, yes, no, missing=NO_MODE):
    """A stated trend: thesis 1 (stated), ours 1 (holds) / 0 (None: no counterpart); provenance from ``key``."""
    return published_row("claim", q, key, None if holds is None else float(bool(holds)), {"reproduced": yes, "differs": no},
              "-", thesis=1.0, missing=missing)


WHY_KC = {"reproduced": "within one 50 MN/m step (the thesis's value is known to one step of its grid)",
           "close": "two or three steps away", "differs": "our instability sets in / ends at another K_c"}

WHY_FREQ = {"reproduced": "matched mode within 3 %", "close": "matched mode, 3-9 % away",
          "differs": "matched mode at another frequency"}

WHY_REAL = {"reproduced": "real part within tolerance", "close": "same order, off by 25-75 %",
           "differs": "real part differs: growth rates depend on the coalescence details"}

WHY_COUNT = {"*": "significant episodes (max sigma/2pi >= 10 1/s) in 2-11 kHz"}

WHY_MU = {"*": "exact coalescence point of our matched mode (root finding); the thesis's value is known to half "
                "its 0.1 mu step"}


def matches(res: dict, name: str, refs: dict, kc_span=550e6, use_onset=False) -> dict:
    """Thesis label -> our episode (a row Series of ``res[name].episodes``) or None."""
    ep = res[name].episodes.copy()
    if use_onset and "p_onset" in ep:
        ep["p_first"] = np.where(np.isfinite(ep["p_onset"]), ep["p_onset"], ep["p_first"])
    m = assign_episodes(ep, refs, kc_span=kc_span)
    return {k: (None if j is None else res[name].episodes.loc[j]) for k, j in m.items()}


def n_significant(res, name):
    return int(res[name].significant().shape[0])


def max_sigma(res, name):
    s = res[name].significant()
    return float(s["max_sigma"].max()) if len(s) else 0.0


def exists_row(q, key, e):
    _, src = published8(key)
    return Row(q, 1.0, 0.0 if e is None else 1.0, kind="claim", source=src,
               reason={"reproduced": "one of our significant unstable modes matches (8 % gate)",
                       "differs": NO_MODE}, unit="-")


def kc_of(e, col):
    return None if e is None else float(e[col]) / 1e6


def sigma_of(e, col="max_sigma"):
    return None if e is None else float(e[col])


def clear_caches() -> None:
    """Empty this module's caches (the next call recomputes)."""
    for f in (_default_results,):
        f.cache_clear()
