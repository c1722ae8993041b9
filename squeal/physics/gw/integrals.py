r"""The Greenwood-Williamson integrals ``F_n(h)`` and the separation of eq 6.21 (thesis §6.2.3.1).

.. math:: F_n(h) = \frac{1}{\sqrt{2\pi}} \int_h^\infty (s-h)^n e^{-s^2/2}\,ds

evaluated exactly (closed form, parabolic cylinder function, Gauss quadrature;
about 1e-14 relative), the stiffness factor ``F_1/2 / F_3/2`` of eq 6.24 and the
dimensionless separation ``h`` that carries a load ratio ``P/c`` (eq 6.21).
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from squeal.io import checks
from squeal.io.deferred import special

__all__ = ["gw_integral", "stiffness_ratio", "separation_limit", "separation", "clear_caches"]

_SQRT2PI = np.sqrt(2.0 * np.pi)
# Below this h the parabolic-cylinder form overflows; there the Gaussian tail
# below h is < 1e-190 and F_n(h) = E[(s - h)^n] is evaluated by Gauss–Hermite.
_H_NEG = -30.0
_GH_NODES = 80


# --------------------------------------------------------------------------- F_n(h)
# h at and above which F_n is evaluated by generalised Gauss-Laguerre quadrature
# (scipy's parabolic cylinder function loses accuracy, to ~1e-9, near h = 6).
_H_GL = 2.5
_GL_NODES = 80


@lru_cache(maxsize=1)
def _gh_rule():
    """Nodes and weights (divided by sqrt(2 pi)) of the Gauss-Hermite rule of weight ``e^-x^2/2`` (read-only)."""
    x, w = special().roots_hermitenorm(_GH_NODES)
    w = w / _SQRT2PI
    x.flags.writeable = False
    w.flags.writeable = False
    return x, w


@lru_cache(maxsize=64)
def _gl_rule(n: float):
    """Nodes and weights of the generalised Gauss-Laguerre rule of weight ``v^n e^-v`` (read-only)."""
    x, w = special().roots_genlaguerre(_GL_NODES, n)
    x.flags.writeable = False
    w.flags.writeable = False
    return x, w


def clear_caches() -> None:
    """Forget the cached quadrature rules and :func:`separation_limit` (they are recomputed on use).

    Examples
    --------
    >>> clear_caches()
    >>> float(round(separation_limit(), 4))
    0.43
    """
    _gh_rule.cache_clear()
    _gl_rule.cache_clear()
    separation_limit.cache_clear()


def _gl_sum(n: float, h: np.ndarray) -> np.ndarray:
    """``S_n(h) = sum_i w_i exp(-(x_i/h)^2/2)`` with the Gauss-Laguerre rule of weight ``v^n e^-v``.

    ``int_0^inf u^n e^(-hu - u^2/2) du = h^-(n+1) S_n(h)`` (substitution ``v = h u``).
    """
    x, w = _gl_rule(float(n))
    return np.sum(w * np.exp(-0.5 * (x / h[..., None]) ** 2), axis=-1)


def gw_integral(n, h):
    r"""Greenwood–Williamson integral ``F_n(h)`` for Gaussian summit heights.

    .. math:: F_n(h) = \frac{1}{\sqrt{2\pi}} \int_h^\infty (s-h)^n e^{-s^2/2}\,ds
              = \frac{\Gamma(n+1)}{\sqrt{2\pi}} e^{-h^2/4} D_{-n-1}(h)

    (thesis eqs 6.18–6.20, §6.2.3.1), with ``D`` the parabolic cylinder
    function.  Evaluation, all to about 1e-14 relative:

    * ``n = 0``: ``erfc(h / sqrt 2) / 2`` (closed form);
    * ``-30 <= h < 2.5``: the parabolic cylinder form (``scipy.special.pbdv``);
    * ``h >= 2.5``: ``e^(-h^2/2) h^-(n+1) / sqrt(2 pi)`` times an 80-point
      generalised Gauss–Laguerre sum of ``exp(-(v/h)^2/2)`` (substituting
      ``s = h + v/h``), exact for the ``v^n`` factor;
    * ``h < -30``: the part of the Gaussian below ``h`` (< 1e-190) is dropped and
      ``E[(s-h)^n]`` is evaluated by 80-point Gauss–Hermite quadrature.

    Parameters
    ----------
    n : float or array_like
        Order, ``n >= 0`` (non-integer allowed; tested up to 10).
    h : float or array_like
        Dimensionless separation ``d / sigma`` (any finite value); broadcast
        against ``n``.

    Returns
    -------
    float or ndarray
        ``F_n(h)``; a float when both inputs are scalars.

    Raises
    ------
    TypeError
        ``n`` or ``h`` is not numeric (a string, None, bool).
    ValueError
        NaN / inf, or ``n < 0``.

    Examples
    --------
    >>> round(gw_integral(1.5, 2.0), 6)
    0.006648
    """
    n_a = checks.reals("n", n, 0.0)
    h_a = checks.reals("h", h)
    nb, hb = np.broadcast_arrays(n_a, h_a)
    out = np.empty(nb.shape)
    neg = hb < _H_NEG
    zero = (nb == 0) & ~neg
    big = (hb >= _H_GL) & ~zero
    mid = ~neg & ~zero & ~big
    out[zero] = 0.5 * special().erfc(hb[zero] / np.sqrt(2.0))
    if np.any(mid):
        ng, hg = nb[mid], hb[mid]
        d = special().pbdv(-ng - 1.0, hg)[0]
        out[mid] = np.exp(special().gammaln(ng + 1.0) - 0.25 * hg**2) * d / _SQRT2PI
    if np.any(big):
        nv, hv = nb[big], hb[big]
        vals = np.empty(nv.shape)
        for nu in np.unique(nv):
            sel = nv == nu
            hs = hv[sel]
            vals[sel] = np.exp(-0.5 * hs**2 - (nu + 1.0) * np.log(hs)) * _gl_sum(nu, hs) / _SQRT2PI
        out[big] = vals
    if np.any(neg):
        nn, hn = nb[neg], hb[neg]
        gh_x, gh_w = _gh_rule()
        out[neg] = np.sum(gh_w * (gh_x - hn[..., None]) ** nn[..., None], axis=-1)
    return float(out) if (np.ndim(n) == 0 and np.ndim(h) == 0) else out


def stiffness_ratio(h):
    """``F_1/2(h) / F_3/2(h)``, the factor of eq 6.24 (thesis Fig 6.7).

    For ``h >= 2.5`` it is evaluated as ``h S_1/2(h) / S_3/2(h)`` (see
    :func:`gw_integral`), which stays finite where both integrals underflow.
    """
    h_a = checks.reals("h", h)
    hb = np.atleast_1d(h_a).astype(float)
    r = np.empty(hb.shape)
    big = hb >= _H_GL
    if np.any(big):
        hv = hb[big]
        r[big] = hv * _gl_sum(0.5, hv) / _gl_sum(1.5, hv)
    if np.any(~big):
        hv = hb[~big]
        r[~big] = gw_integral(0.5, hv) / gw_integral(1.5, hv)
    return float(r[0]) if np.ndim(h) == 0 else r.reshape(np.shape(h_a))


@lru_cache(maxsize=None)
def separation_limit() -> float:
    """Largest load ratio ``P/c`` with positive separation: ``F_3/2(0) = 0.4300``.

    §6.2.3.1 requires the mean-plane separation ``d`` to stay positive; with
    eq 6.21 that is ``P/c < F_3/2(0)`` (the thesis rounds it to 0.4, §6.4.4).
    """
    return 2.0 ** 0.25 * special().gamma(1.25) / _SQRT2PI


# h above which F_3/2 underflows relative to double precision
_H_MAX = 37.0


def separation(load_ratio):
    """Dimensionless separation ``h`` from the load ratio ``P/c`` (eq 6.21).

    Solves ``F_3/2(h) = P/c`` by a bracketed Newton iteration on
    ``ln F_3/2`` (vectorised).

    Raises
    ------
    ValueError
        If ``P/c`` is not finite or not > 0, or reaches the positive-separation
        limit ``P/c >= F_3/2(0) = 0.430`` (§6.2.3.1), or is so small that
        ``h`` would exceed 37 (``F_3/2`` underflows).
    """
    r = checks.positive("load ratio P/c", load_ratio)
    lim = separation_limit()
    if np.any(r >= lim):
        raise ValueError(
            f"load ratio P/c must be < F_3/2(0) = {lim:.4f} (positive mean-plane separation, "
            f"thesis §6.2.3.1); got max P/c = {np.max(r):.4g}"
        )
    rmin = gw_integral(1.5, _H_MAX)
    if np.any(r <= rmin):
        raise ValueError(f"load ratio P/c must be > {rmin:.3g} (h <= {_H_MAX}); got {np.min(r):.3g}")
    target = np.log(r)
    lo = np.zeros_like(r)
    hi = np.full_like(r, _H_MAX)
    h = np.full_like(r, 1.0)
    for _ in range(200):
        f = np.log(gw_integral(1.5, h)) - target  # decreasing in h
        lo = np.where(f > 0, h, lo)
        hi = np.where(f <= 0, h, hi)
        step = f / (1.5 * stiffness_ratio(h))  # -f / (d ln F_3/2 / dh)
        hn = h + step
        bad = (hn <= lo) | (hn >= hi)
        hn = np.where(bad, 0.5 * (lo + hi), hn)
        done = np.abs(hn - h) <= 1e-14 * np.maximum(1.0, np.abs(h))
        h = hn
        if np.all(done):
            break
    return checks.like_input(h, load_ratio)
