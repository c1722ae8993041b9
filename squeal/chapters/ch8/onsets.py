"""The critical value of a parameter at which an episode sets in, by bisection between grid points.
"""

from __future__ import annotations

import numpy as np

from squeal.chapters.ch8.cases import TWO_PI
from squeal.io.deferred import brentq
from squeal.solve.cea import complex_modes, instability_threshold

__all__ = ["critical_value", "episode_onset"]


# ----------------------------------------------------------------------------- onsets
def critical_value(model, param, lo, hi, f_window_hz, *, xtol=None, fmax_hz=12000.0):
    """Exact onset of instability of ``param`` in ``[lo, hi]`` within a frequency window.

    Solves ``g(p) = max_{f in window} (sigma - sigma_thr) = 0`` by Brent's
    method on the model's reduced family (the sweeps' basis), ``sigma_thr``
    the instability threshold of :func:`squeal.solve.cea.instability_threshold`.

    Parameters
    ----------
    model : CoupledModel
        Its ``kc`` (for a mu sweep) or ``mu`` (for a kc sweep) is held fixed.
    param : {'kc', 'mu'}
    lo, hi : float
        Bracket: ``g(lo) < 0 < g(hi)`` (last stable / first unstable value).
    f_window_hz : (float, float)
        Frequencies searched (Hz).
    xtol : float, optional
        Tolerance on p (default 5e-4 for mu, 0.1 MN/m for kc).

    Returns
    -------
    (p_c, f_c_hz) : the onset and the frequency of the mode just past it;
    ``(nan, nan)`` if the bracket does not change sign.
    """
    if param not in ("kc", "mu"):
        raise ValueError(f"param must be 'kc' or 'mu', got {param!r}")
    if not (np.isfinite(lo) and np.isfinite(hi) and lo < hi):
        raise ValueError(f"need finite lo < hi, got {lo!r}, {hi!r}")
    f0, f1 = map(float, f_window_hz)
    if not (0 <= f0 < f1):
        raise ValueError(f"f_window_hz must be (f_lo, f_hi) with 0 <= f_lo < f_hi, got {f_window_hz!r}")
    xtol = (5e-4 if param == "mu" else 1e5) if xtol is None else float(xtol)
    fam = model.reduced_family(param, fmax_hz=fmax_hz)

    def modes(p):
        K, M = fam(p)
        s, _ = complex_modes(K, M, None, f0, f1, vectors=False)
        return s

    def g(p):
        s = modes(p)
        return float(np.max(s.real - instability_threshold(s))) if s.size else -1.0

    glo, ghi = g(lo), g(hi)
    if not (glo < 0 < ghi):
        return np.nan, np.nan
    p = brentq(g, lo, hi, xtol=xtol)
    s = modes(min(hi, p + xtol))
    k = int(np.argmax(s.real))
    return float(p), float(s[k].imag / TWO_PI)


def episode_onset(model, sw, e):
    """Onset of one episode between the grid point before it and its first point.

    Window: the episode's first frequency and the two eigenvalues nearest it
    at the previous (stable) grid point -- the pair about to coalesce.
    """
    vals = np.asarray(sw.values, float)
    i1 = int(np.flatnonzero(np.isclose(vals, float(e["p_first"])))[0])
    if i1 == 0:
        return np.nan, np.nan
    t = sw.table
    prev = t[t["point"] == i1 - 1]["f_hz"].to_numpy()
    f0 = float(e["f_first_hz"])
    near = prev[np.argsort(np.abs(prev - f0))[:2]]
    fs = np.r_[f0, near]
    return critical_value(model, sw.param, vals[i1 - 1], vals[i1], (fs.min() * 0.995, fs.max() * 1.005))
