"""The thesis's Appendix I contact-stiffness program, re-implemented.

The thesis's C program (Appendix I) does not evaluate the Greenwood–Williamson
integrals.  It reads two graphs reproduced from Thomas & Sayles:

* Fig 6.6, the separation ``h`` against ``log10(P/c)`` (inverse of eq 6.21);
* Fig 6.7, the ratio ``F_1/2(h) / F_3/2(h)`` against ``h`` (eq 6.24),

as straight-line segments between points read off the figures in millimetres,
and then applies eq 6.24, ``K = 3 ratio P / (2 sigma)``.  The readings are
stored as data (``data/ch6_appendix_graph_h.csv``,
``data/ch6_appendix_graph_ratio.csv``); this module interpolates them the same
way, so the thesis's own numbers (e.g. Table 6.4's 481.4 MN/m) can be
recomputed and set beside the exact-function values of :mod:`squeal.physics.gw`.

Departures from the program (none affects a thesis number): segment end
points are included (the program's strict inequalities leave ``h`` unchanged
there); the last ``h`` segment uses its intended offset (the program writes
-4.0 for -4.5); separations ``h <= 0`` raise instead of being replaced by the
``h = 0`` ratio; inputs outside the digitised ranges raise instead of reusing a
stale value.

The surface parameters (Omega, beta, eta, c) are computed as in
:mod:`squeal.physics.gw`; pass any :class:`squeal.physics.gw.Interface`.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np
import pandas as pd

from squeal.io import checks
from squeal.io.data import load_table
from squeal.physics import gw

__all__ = [
    "clear_caches",
    "H_MM_PER_UNIT",
    "RATIO_MM_PER_UNIT",
    "READING_MM",
    "graph_h",
    "graph_ratio",
    "appendix_separation",
    "appendix_ratio",
    "appendix_stiffness",
    "reading_uncertainty",
    "appendix_run",
]

#: Fig 6.6 scale in the program: 35 mm of the figure per unit of h (lines 3416-3444).
H_MM_PER_UNIT = 35.0
#: Fig 6.7 scale in the program: 17.8 mm per 0.5 of the ratio (lines 3448-3475).
RATIO_MM_PER_UNIT = 17.8 / 0.5
#: Assumed reading accuracy of a digitised point (mm): the program's readings
#: are given to the nearest 0.5 mm (e.g. 16.5, 64.5, 118.5).
READING_MM = 0.5


@lru_cache(maxsize=None)
def _tables():
    th = load_table("ch6_appendix_graph_h").sort_values("log10_load_ratio")
    tr = load_table("ch6_appendix_graph_ratio").sort_values("h")
    lh = th["log10_load_ratio"].to_numpy(float)
    hh = th["h_reading_mm"].to_numpy(float) / H_MM_PER_UNIT
    rh = tr["h"].to_numpy(float)
    rr = tr["ratio_reading_mm"].to_numpy(float) / RATIO_MM_PER_UNIT
    for a in (lh, hh, rh, rr):
        a.flags.writeable = False        # cached: shared by every caller
    return lh, hh, rh, rr


def clear_caches() -> None:
    """Forget the digitised graphs (read again from ``data/`` on next use).

    Examples
    --------
    >>> clear_caches()
    """
    _tables.cache_clear()


def graph_h() -> pd.DataFrame:
    """The program's digitised Fig 6.6: columns ``log10_load_ratio``, ``h``."""
    lh, hh, _, _ = _tables()
    return pd.DataFrame({"log10_load_ratio": lh, "h": hh})


def graph_ratio() -> pd.DataFrame:
    """The program's digitised Fig 6.7: columns ``h``, ``ratio`` (F_1/2 / F_3/2)."""
    _, _, rh, rr = _tables()
    return pd.DataFrame({"h": rh, "ratio": rr})


def appendix_separation(load_ratio):
    """Separation ``h`` from ``P/c`` by the program's digitised Fig 6.6.

    Raises
    ------
    ValueError
        If ``P/c`` is not finite and > 0, if ``log10(P/c)`` is outside the
        digitised range [-5, 2.5], or if the interpolated ``h <= 0`` (positive
        separation limit, §6.2.3.1).
    """
    r = checks.positive("load ratio P/c", load_ratio)
    lh, hh, _, _ = _tables()
    lg = np.log10(r)
    if np.any((lg < lh[0]) | (lg > lh[-1])):
        raise ValueError(
            f"log10(P/c) must be within the digitised range [{lh[0]}, {lh[-1]}] of Fig 6.6; "
            f"got P/c in [{np.min(r):.3g}, {np.max(r):.3g}]"
        )
    h = np.interp(lg, lh, hh)
    if np.any(h <= 0):
        raise ValueError(
            "separation h must be > 0 (positive mean-plane separation, §6.2.3.1); "
            f"the digitised Fig 6.6 gives h <= 0 for P/c >= {10 ** np.interp(0.0, hh[::-1], lh[::-1]):.3f}"
        )
    return checks.like_input(h, load_ratio)


def appendix_ratio(h):
    """``F_1/2 / F_3/2`` at ``h`` by the program's digitised Fig 6.7 (range -3 <= h <= 3.5)."""
    x = checks.reals("h", h)
    _, _, rh, rr = _tables()
    if np.any((x < rh[0]) | (x > rh[-1])):
        raise ValueError(f"h must be within the digitised range [{rh[0]}, {rh[-1]}] of Fig 6.7, got {h!r}")
    return checks.like_input(np.interp(x, rh, rr), h)


def appendix_stiffness(load, c, rms):
    """Contact stiffness by the program's path: ``K = 3 ratio P / (2 sigma)`` (N/m).

    Same parameters and units as :func:`squeal.physics.gw.contact_stiffness`;
    ``h`` and the ratio come from the digitised graphs.
    """
    p = checks.positive("load", load, "N")
    c_ = float(checks.positive("c", c, "N"))
    s = float(checks.positive("rms", rms, "m"))
    ratio = appendix_ratio(appendix_separation(p / c_))
    return checks.like_input(np.asarray(1.5 / s * ratio * p, dtype=float), load)


def reading_uncertainty(load_ratio):
    """Relative uncertainty of the program's ``K`` from graph reading (fraction).

    A reading error of :data:`READING_MM` on each figure gives
    ``dh = 0.5/35`` and ``dratio = 0.5/35.6``; propagated linearly,
    ``dK/K = (dratio + |d ratio/d h| dh) / ratio`` with the local slope of the
    digitised ratio curve.  About 1 % for the thesis's loads.
    """
    h = appendix_separation(load_ratio)
    _, _, rh, rr = _tables()
    hv = np.asarray(h, dtype=float)
    seg = np.clip(np.searchsorted(rh, hv, side="right") - 1, 0, len(rh) - 2)
    slope = (rr[seg + 1] - rr[seg]) / (rh[seg + 1] - rh[seg])
    ratio = np.interp(hv, rh, rr)
    du = (READING_MM / RATIO_MM_PER_UNIT + np.abs(slope) * READING_MM / H_MM_PER_UNIT) / ratio
    return checks.like_input(du, load_ratio)


def appendix_run(interface: gw.Interface, loads, which: str = "disc") -> pd.DataFrame:
    """One run of the program's load loop, with the exact-function values beside it.

    Parameters
    ----------
    interface : squeal.physics.gw.Interface
        Surfaces, modulus and area (e.g. :func:`squeal.thesis.interface_stiffness.thesis_interface`).
    loads : array_like
        Loads (N); the program uses ``173.5 i`` N for ``i = 1..11`` bar.
    which : {'disc', 'pad'}
        Surface whose ``c`` and rms enter eqs 6.21/6.24 (the thesis: disc).

    Returns
    -------
    DataFrame
        ``load_n, load_ratio, h_graph, h_exact, ratio_graph, ratio_exact,
        k_graph_n_per_m, k_exact_n_per_m, reading_uncertainty``.
    """
    p = np.atleast_1d(checks.positive("loads", loads, "N"))
    c = interface.constant(which)
    rms = interface.surface(which).rms
    r = p / c
    hg = np.atleast_1d(appendix_separation(r))
    he = np.atleast_1d(gw.separation(r))
    return pd.DataFrame(
        {
            "load_n": p,
            "load_ratio": r,
            "h_graph": hg,
            "h_exact": he,
            "ratio_graph": np.atleast_1d(appendix_ratio(hg)),
            "ratio_exact": np.atleast_1d(gw.stiffness_ratio(he)),
            "k_graph_n_per_m": np.atleast_1d(appendix_stiffness(p, c, rms)),
            "k_exact_n_per_m": np.atleast_1d(gw.contact_stiffness(p, c, rms)),
            "reading_uncertainty": np.atleast_1d(reading_uncertainty(r)),
        }
    )
