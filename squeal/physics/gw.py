"""Greenwood–Williamson contact stiffness of the pad–disc interface (thesis Ch 6).

The thesis (§6.2.3, §6.4) estimates the normal stiffness of the pad–disc
interface from the roughness of the two surfaces with the random-process
approach: Greenwood & Williamson's (GW) asperity model, Nayak's summit
statistics and Thomas & Sayles's spectral moments.  The chain is

1. surface statistics (per surface): rms roughness ``sigma``, exponential
   autocorrelation decay ``a`` and the bandwidth ``Omega`` (from the material,
   eqs 6.28–6.32) give the spectral moments ``m0, m2, m4`` (eqs 6.31–6.33), the
   summit density ``eta`` (eq 6.25) and the mean summit radius ``beta`` (eq 6.27);
2. the interface: effective modulus ``E'`` (eq 6.9), composite summit radius
   ``beta1 beta2 / (beta1 + beta2)`` (Appendix I) and the GW constant
   ``c = 4/3 E' beta^(1/2) eta A0 sigma^(3/2)`` (eq 6.22);
3. the load: ``P = c F_3/2(h)`` gives the dimensionless separation ``h``
   (eq 6.21), and the stiffness is
   ``K = dP/dd = (3 / 2 sigma) (F_1/2(h) / F_3/2(h)) P`` (eq 6.24);
4. the nodal distribution ``k_i = (F_i / F) K`` (eq 3.3, §6.4.5).

The GW integrals ``F_n`` are evaluated exactly here (closed form, parabolic
cylinder function, Gauss quadrature; ~1e-14 relative), not read from graphs as
the thesis's Appendix I program does; that program's path is re-implemented in
:mod:`squeal.thesis.gw_appendix` so both can be compared.

Units are SI throughout (m, 1/m, Pa, N, N/m).

Reconstructions (the printed equations and the thesis's own numbers disagree
in places; details in the Chapter 6 notebook):

* eq 6.30 is printed as ``m2 = (2/pi) (sigma_y/E)^2`` and the Appendix I
  program uses it with the effective modulus ``E'``; the thesis's printed
  bandwidths ``Omega = 24.148`` (pad) and ``1088.3`` (disc) instead follow, to
  all printed digits, from ``m2 = (2/pi) (sigma_y/E)`` (not squared) with each
  surface's *own* modulus.  Both rules are available (``squared=``).
* eq 6.27 is used with the thesis's rounded constant 1.50 (Nayak's value is
  ``8 / (3 sqrt(pi)) = 1.5045``), as the thesis's beta values require.
* eqs 6.31–6.33 carry the thesis's prefactor 4 (so ``m0 -> 2 pi sigma^2``
  rather than ``sigma^2`` for a wide band); the thesis's beta and eta follow
  from this prefactor, so it is kept.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from scipy import optimize, special

from squeal.io import checks

__all__ = [
    "NAYAK_FACTOR",
    "gw_integral",
    "stiffness_ratio",
    "separation_limit",
    "separation",
    "effective_modulus",
    "effective_radius",
    "omega_from_m2",
    "yield_strength_for_omega",
    "Surface",
    "gw_constant",
    "contact_stiffness",
    "nodal_stiffness",
    "Interface",
]

#: Constant of eq 6.27, ``1 / (beta sqrt(m4))``; the thesis rounds Nayak's
#: ``8 / (3 sqrt(pi)) = 1.5045`` to 1.50 and its numbers use 1.50.
NAYAK_FACTOR = 1.5

_SQRT2PI = np.sqrt(2.0 * np.pi)
# Below this h the parabolic-cylinder form overflows; there the Gaussian tail
# below h is < 1e-190 and F_n(h) = E[(s - h)^n] is evaluated by Gauss–Hermite.
_H_NEG = -30.0
_GH_X, _GH_W = special.roots_hermitenorm(80)
_GH_W = _GH_W / _SQRT2PI


# --------------------------------------------------------------------------- checks
def _finite(name: str, x) -> np.ndarray:
    return checks.reals(name, x)


def _positive(name: str, x, unit: str = "") -> np.ndarray:
    return checks.reals(name, x, 0.0, unit=unit, lo_open=True)


def _out(a: np.ndarray, like):
    """Return a Python float for scalar input, an array otherwise."""
    return float(a) if np.ndim(like) == 0 else a


# --------------------------------------------------------------------------- F_n(h)
# h at and above which F_n is evaluated by generalised Gauss-Laguerre quadrature
# (scipy's parabolic cylinder function loses accuracy, to ~1e-9, near h = 6).
_H_GL = 2.5
_GL_NODES = 80


@lru_cache(maxsize=64)
def _gl_rule(n: float):
    return special.roots_genlaguerre(_GL_NODES, n)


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
    h_a = _finite("h", h)
    nb, hb = np.broadcast_arrays(n_a, h_a)
    out = np.empty(nb.shape)
    neg = hb < _H_NEG
    zero = (nb == 0) & ~neg
    big = (hb >= _H_GL) & ~zero
    mid = ~neg & ~zero & ~big
    out[zero] = 0.5 * special.erfc(hb[zero] / np.sqrt(2.0))
    if np.any(mid):
        ng, hg = nb[mid], hb[mid]
        d = special.pbdv(-ng - 1.0, hg)[0]
        out[mid] = np.exp(special.gammaln(ng + 1.0) - 0.25 * hg**2) * d / _SQRT2PI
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
        out[neg] = np.sum(_GH_W * (_GH_X - hn[..., None]) ** nn[..., None], axis=-1)
    return float(out) if (np.ndim(n) == 0 and np.ndim(h) == 0) else out


def stiffness_ratio(h):
    """``F_1/2(h) / F_3/2(h)``, the factor of eq 6.24 (thesis Fig 6.7).

    For ``h >= 2.5`` it is evaluated as ``h S_1/2(h) / S_3/2(h)`` (see
    :func:`gw_integral`), which stays finite where both integrals underflow.
    """
    h_a = _finite("h", h)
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
    return 2.0 ** 0.25 * special.gamma(1.25) / _SQRT2PI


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
    r = _positive("load ratio P/c", load_ratio)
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
    return _out(h, load_ratio)


# --------------------------------------------------------------------------- materials and surfaces
def effective_modulus(e1, nu1, e2, nu2) -> float:
    """Effective (contact) modulus of eq 6.9: ``1/E' = (1-nu1^2)/E1 + (1-nu2^2)/E2``.

    Parameters are the Young's moduli (Pa, > 0) and Poisson's ratios
    (``-1 < nu < 0.5``) of the two surfaces.
    """
    e1, e2 = float(_positive("e1", e1, "Pa")), float(_positive("e2", e2, "Pa"))
    for name, nu in (("nu1", nu1), ("nu2", nu2)):
        v = float(_finite(name, nu))
        if not -1.0 < v < 0.5:
            raise ValueError(f"{name} must be in (-1, 0.5), got {nu!r}")
    return 1.0 / ((1 - nu1**2) / e1 + (1 - nu2**2) / e2)


def effective_radius(beta1, beta2):
    """Composite summit radius ``beta1 beta2 / (beta1 + beta2)`` (Appendix I, Table 6.4)."""
    b1, b2 = _positive("beta1", beta1, "m"), _positive("beta2", beta2, "m")
    r = b1 * b2 / (b1 + b2)
    return float(r) if r.ndim == 0 else r


def omega_from_m2(m2, rms, decay) -> float:
    """Bandwidth ``Omega`` solving eq 6.32, ``m2 = 4 a^2 sigma^2 (Omega - atan Omega)``.

    Parameters
    ----------
    m2 : float
        Second spectral moment (mean-square slope measure), > 0.
    rms : float
        rms roughness ``sigma`` (m), > 0.
    decay : float
        Autocorrelation decay constant ``a`` (1/m), > 0.
    """
    m2 = float(_positive("m2", m2))
    rms = float(_positive("rms", rms, "m"))
    decay = float(_positive("decay", decay, "1/m"))
    p = m2 / (4.0 * decay**2 * rms**2)

    def g(x):  # x - atan(x), with the series for small x (no cancellation)
        return x**3 / 3 - x**5 / 5 + x**7 / 7 if x < 1e-2 else x - np.arctan(x)

    return optimize.brentq(lambda x: g(x) - p, 0.0, p + 2.0, xtol=1e-15, rtol=4 * np.finfo(float).eps)


def yield_strength_for_omega(omega, rms, decay, modulus, squared: bool = True) -> float:
    """Yield strength that gives a bandwidth ``Omega`` (inverse of eqs 6.30/6.32), Pa.

    ``m2 = 4 a^2 sigma^2 (Omega - atan Omega)`` and ``m2 = (2/pi) (sigma_y/E)^k``
    with ``k = 2`` (``squared=True``, eq 6.30 as printed) or ``k = 1``.  Used to
    show which material inputs would reproduce the thesis's printed Omega.
    """
    s = Surface(rms, decay, omega)
    e = float(_positive("modulus", modulus, "Pa"))
    x = np.pi * s.m2 / 2.0
    return float(e * (np.sqrt(x) if squared else x))


@dataclass(frozen=True)
class Surface:
    """Random rough surface of the Thomas–Sayles model (§6.2.3.1).

    Parameters
    ----------
    rms : float
        rms roughness ``sigma`` of the height distribution (m).
    decay : float
        Decay constant ``a`` of the exponential autocorrelation
        ``R(l) = sigma^2 exp(-a l)`` (1/m).
    omega : float
        Dimensionless bandwidth ``Omega = omega_u / a`` (upper cut-off over
        decay constant).
    """

    rms: float
    decay: float
    omega: float

    def __post_init__(self):
        for name in ("rms", "decay", "omega"):
            v = getattr(self, name)
            unit = {"rms": "m", "decay": "1/m", "omega": ""}[name]
            object.__setattr__(self, name, float(_positive(name, v, unit)))

    @classmethod
    def from_material(cls, rms, decay, yield_strength, modulus, squared: bool = True) -> "Surface":
        """Surface whose bandwidth is set by the plasticity limit (eqs 6.28–6.32).

        The rms slope is limited by ``tan theta ~ sigma_y / E`` (eq 6.29, hardness
        taken as three times the yield strength), giving
        ``m2 = (2/pi) (sigma_y/E)^2`` (eq 6.30 as printed, ``squared=True``) or
        ``m2 = (2/pi) (sigma_y/E)`` (``squared=False``: the rule that reproduces
        the thesis's printed Omega values when ``E`` is each surface's own modulus).
        Eq 6.32 is then solved for ``Omega``.

        Parameters
        ----------
        rms, decay : float
            ``sigma`` (m) and ``a`` (1/m).
        yield_strength : float
            ``sigma_y`` (Pa), > 0.
        modulus : float
            The modulus used in ``sigma_y / E`` (Pa), > 0: the effective modulus
            ``E'`` in the Appendix I program, the surface's own modulus in the
            rule that reproduces the thesis's Omega.
        squared : bool
            Square the slope ratio (eq 6.30 as printed) or not.
        """
        y = float(_positive("yield_strength", yield_strength, "Pa"))
        e = float(_positive("modulus", modulus, "Pa"))
        ratio = y / e
        m2 = 2.0 / np.pi * (ratio**2 if squared else ratio)
        return cls(rms, decay, omega_from_m2(m2, rms, decay))

    # spectral moments, eqs 6.31–6.33 (thesis prefactor 4)
    @property
    def m0(self) -> float:
        """Zeroth spectral moment, eq 6.31: ``4 sigma^2 atan(Omega)`` (m^2)."""
        return 4.0 * self.rms**2 * np.arctan(self.omega)

    @property
    def m2(self) -> float:
        """Second spectral moment, eq 6.32: ``4 a^2 sigma^2 (Omega - atan Omega)``."""
        w = self.omega
        return 4.0 * self.decay**2 * self.rms**2 * (w - np.arctan(w))

    @property
    def m4(self) -> float:
        """Fourth spectral moment, eq 6.33: ``4 a^4 sigma^2 (Omega^3/3 - Omega + atan Omega)`` (1/m^2)."""
        w = self.omega
        return 4.0 * self.decay**4 * self.rms**2 * (w**3 / 3.0 - w + np.arctan(w))

    @property
    def summit_density(self) -> float:
        """Summit density ``eta = m4 / (6 pi sqrt(3) m2)`` (eq 6.25), in 1/m^2."""
        return self.m4 / (6.0 * np.pi * np.sqrt(3.0) * self.m2)

    @property
    def summit_radius(self) -> float:
        """Mean summit radius ``beta = 1 / (1.50 sqrt(m4))`` (eq 6.27), in m."""
        return 1.0 / (NAYAK_FACTOR * np.sqrt(self.m4))


# --------------------------------------------------------------------------- GW load–stiffness
def gw_constant(density, radius, modulus, rms, area):
    """GW constant ``c = 4/3 E' beta^(1/2) eta A0 sigma^(3/2)`` of eq 6.22 (N).

    Parameters: summit density ``eta`` (1/m^2), summit radius ``beta`` (m),
    effective modulus ``E'`` (Pa), rms roughness ``sigma`` (m), nominal area
    ``A0`` (m^2); all > 0.
    """
    eta = _positive("density", density, "1/m^2")
    beta = _positive("radius", radius, "m")
    e = _positive("modulus", modulus, "Pa")
    s = _positive("rms", rms, "m")
    a0 = _positive("area", area, "m^2")
    c = 4.0 / 3.0 * e * np.sqrt(beta) * eta * a0 * s**1.5
    return float(c) if c.ndim == 0 else c


def contact_stiffness(load, c, rms, *, allow_extreme: bool = False):
    """Contact stiffness ``K = (3 / 2 sigma) F_1/2(h) / F_3/2(h) P`` (eq 6.24), N/m.

    ``h`` follows from ``P = c F_3/2(h)`` (eq 6.21).

    Parameters
    ----------
    load : float or array_like
        Total normal load ``P`` (N), > 0.
    c : float
        GW constant (N), > 0 (:func:`gw_constant`).
    rms : float
        rms roughness ``sigma`` used in eq 6.24 (m), > 0; plausible 10 nm-1 mm.
    allow_extreme : bool
        Accept an rms roughness outside 10 nm-1 mm (otherwise refused as a
        probable unit slip, e.g. um given as m).

    Raises
    ------
    TypeError
        For a string, None or bool (or an array of them).
    ValueError
        For non-positive or non-finite input, a load beyond the
        positive-separation limit ``P < 0.430 c``, or an implausible rms
        without ``allow_extreme``.

    Examples
    --------
    >>> round(contact_stiffness(100.0, 1e6, 1e-6) / 1e6, 1)
    387.1
    """
    p = _positive("load", load, "N")
    c_ = float(checks.real("c", c, 0.0, unit="N", lo_open=True))
    s = checks.quantity("roughness", "rms", rms, allow_extreme=checks.flag("allow_extreme", allow_extreme))
    if np.any(p >= separation_limit() * c_):
        raise ValueError(
            f"load must be < F_3/2(0) c = {separation_limit() * c_:.6g} N (positive separation, "
            f"thesis §6.2.3.1); got {np.max(p):.6g} N"
        )
    h = separation(p / c_)
    k = 1.5 / s * stiffness_ratio(h) * p
    return _out(np.asarray(k, dtype=float), load)


def nodal_stiffness(forces, total_stiffness, total_force=None) -> np.ndarray:
    """Nodal contact stiffnesses ``k_i = (F_i / F) K`` (eq 3.3, §6.4.5).

    Parameters
    ----------
    forces : array_like
        Nodal normal reaction forces ``F_i`` (N), finite and >= 0 (0: no contact).
    total_stiffness : float
        Total contact stiffness ``K`` (N/m), > 0.
    total_force : float, optional
        ``F``; default ``sum(F_i)`` (force equilibrium, eq 3.2a).  The thesis's
        worked example (§6.4.5) and its stability deck use the applied piston
        force instead.

    Returns
    -------
    ndarray
        ``k_i`` (N/m); they sum to ``K`` when ``F = sum(F_i)``.
    """
    f = _finite("forces", forces)
    if f.ndim != 1 or f.size == 0:
        raise ValueError("forces must be a non-empty 1-D array")
    if np.any(f < 0):
        raise ValueError("forces must be >= 0 N (a node in tension is out of contact)")
    k = float(_positive("total_stiffness", total_stiffness, "N/m"))
    ftot = float(np.sum(f)) if total_force is None else float(_positive("total_force", total_force, "N"))
    if ftot <= 0:
        raise ValueError("total force must be > 0 N (no node in contact)")
    return f / ftot * k


# --------------------------------------------------------------------------- the thesis interface
@dataclass(frozen=True)
class Interface:
    """Pad–disc interface of §6.4.4: two surfaces, effective modulus, nominal area.

    The thesis uses the disc surface's roughness and summit density in eqs
    6.22 and 6.24 (the disc asperities dominate, §6.4.4) and the composite
    summit radius in eq 6.22; ``which='pad'`` gives the pad-based constant.
    """

    pad: Surface
    disc: Surface
    modulus: float  # E' (Pa)
    area: float  # A0 (m^2)

    def __post_init__(self):
        _positive("modulus", self.modulus, "Pa")
        _positive("area", self.area, "m^2")

    @property
    def radius(self) -> float:
        """Composite summit radius (m)."""
        return effective_radius(self.pad.summit_radius, self.disc.summit_radius)

    def surface(self, which: str = "disc") -> Surface:
        """The disc or the pad surface."""
        if which not in ("disc", "pad"):
            raise ValueError(f"which must be 'disc' or 'pad', got {which!r}")
        return self.disc if which == "disc" else self.pad

    def constant(self, which: str = "disc") -> float:
        """GW constant ``c`` (eq 6.22) with the density and rms of one surface (N)."""
        s = self.surface(which)
        return gw_constant(s.summit_density, self.radius, self.modulus, s.rms, self.area)

    def max_load(self, which: str = "disc") -> float:
        """Largest load with positive separation, ``F_3/2(0) c`` (N)."""
        return separation_limit() * self.constant(which)

    def stiffness(self, load, which: str = "disc"):
        """Total contact stiffness ``K(P)`` (eq 6.24), N/m, exact GW functions."""
        return contact_stiffness(load, self.constant(which), self.surface(which).rms)
