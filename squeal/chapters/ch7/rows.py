"""The row makers of the Chapter 7 comparison tables: published value, ours, tolerance kind, reason.

Every row compares one number of ``data/ch7_published.csv`` (:func:`published_row`)
under a tolerance kind of ``data/tolerances.csv``; a thesis mode without a counterpart
gets a ``differs`` row (:func:`no_counterpart_row`) and, where a nearest mode means
something, a stand-in row beside it (:func:`with_stand_in`).
"""

from __future__ import annotations

from functools import partial

import numpy as np

from squeal.thesis import letters
from squeal.validation.published import published_value
from squeal.validation.table import NO_COUNTERPART, row
from squeal.validation.tolerances import round_sig

__all__ = ["MATCH_FREQ_GATE", "SIGNIFICANT_SIGMA_ANSYS", "TWO_PI", "six_figures", "published7",
           "nearest_eig", "published_row", "freq_row", "real_row", "kc_row", "count_row",
           "order_row", "no_counterpart_row", "with_stand_in", "WHY_FREQ", "WHY_REAL", "WHY_KC",
           "NO_MODE", "NEAREST", "branch_eig"]


MATCH_FREQ_GATE = letters.MATCH_FREQ_GATE

SIGNIFICANT_SIGMA_ANSYS = letters.SIGNIFICANT_SIGMA_ANSYS

TWO_PI = 2 * np.pi


def six_figures(x, digits: int = 6):
    """``x`` rounded to ``digits`` significant figures (:func:`squeal.validation.tolerances.round_sig`)."""
    return round_sig(x, digits)


#: ``published7(key)``: ``(value, provenance)`` of a Chapter 7 number (``data/ch7_published.csv``).
published7 = partial(published_value, 7)


def _eig_at(sw, branch, kc_mn):
    s, _ = sw.mode(branch, value=kc_mn * 1e6)
    return s


def nearest_eig(sw, kc_mn, f_hz):
    t = sw.table
    pt = int(np.argmin(np.abs(sw.values - kc_mn * 1e6)))
    g = t[t["point"] == pt]
    k = int(np.argmin(np.abs(g["f_hz"].to_numpy() - f_hz)))
    return complex(g["sigma"].iloc[k], g["omega"].iloc[k])


# ----------------------------------------------------------------------------- rows
def published_row(kind, q, key, ours, reason, unit, sig=4, **flags):
    """A row of ``kind`` for published value ``key`` (``ours`` rounded to 6 significant figures)."""
    v, src = published7(key)
    return row(kind, q, v, None if ours is None else six_figures(ours), source=src, reason=reason, unit=unit,
               sig=sig, **flags)


def freq_row(q, key, ours, reason, **flags):
    return published_row("freq_coupled", q, key, ours, reason, "Hz", **flags)


def real_row(q, key, ours_ansys, reason, **flags):
    return published_row("real_part", q, key, ours_ansys, reason, "1/s", sig=3, **flags)


def kc_row(q, key, ours, reason, **flags):
    return published_row("kc_grid", q, key, ours, reason, "MN/m", **flags)


def count_row(q, key, ours, reason):
    return published_row("count", q, key, float(ours), reason, "-")


def order_row(q, key, ours, reason, **flags):
    return published_row("diametral_order", q, key, ours, reason, "-", **flags)


def no_counterpart_row(maker, q, key, what):
    """A no-counterpart row (``differs``): ``what`` says which counterpart is missing."""
    return maker(q, key, None, f"{NO_COUNTERPART}: {what}", no_counterpart=True)


def with_stand_in(maker, q, key, ours, reason, what, stand, q_stand, why_stand):
    """The row of a matched quantity, or a no-counterpart row and (if any) a stand-in row."""
    if ours is not None:
        return [maker(q, key, ours, reason)]
    out = [no_counterpart_row(maker, q, key, what)]
    if stand is not None:
        out.append(maker(q_stand, key, stand, {"*": why_stand}, stand_in=True))
    return out


WHY_FREQ = {"reproduced": "matched mode within the frequency tolerance",
          "close": "matched mode; our coupled frequency differs by 3-9 %",
          "differs": "matched mode at another frequency (our disc/pad models and interface reading differ)"}

WHY_REAL = {"reproduced": "real part (sigma/2pi) within tolerance",
           "close": "real part of the same order (sigma/2pi), off by 25-75 %",
           "differs": "real part differs (sigma/2pi): growth rates depend on the coalescence details"}

WHY_KC = {"reproduced": "ours on the same 50 MN/m grid, within one step (the thesis's value is known to one step)",
           "close": "ours on the same 50 MN/m grid, two or three steps away",
           "differs": "ours on the same 50 MN/m grid: our instability sets in / ends at a different K_c"}

NO_MODE = "none of our significant unstable modes lies within 8 % of its frequency"

NEAREST = "our nearest-frequency eigenvalue at the thesis's K_c (stable or not), shown, not counted"


def branch_eig(sw, branch, kc):
    """Eigenvalue of tracked ``branch`` at ``kc`` (MN/m); None if it has none (or ``branch`` < 0)."""
    if branch < 0:
        return None
    try:
        return _eig_at(sw, branch, kc)
    except ValueError:          # the tracked branch has no mode at this grid point
        return None
