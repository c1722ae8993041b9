"""Rough surfaces of the Thomas-Sayles model and the interface's effective properties (thesis §6.2.3).

A surface is its rms roughness ``sigma``, the decay ``a`` of its exponential
autocorrelation and its bandwidth ``Omega``; its spectral moments
(eqs 6.31-6.33, thesis prefactor 4) give the summit density (eq 6.25) and the
mean summit radius (eq 6.27, constant 1.50).  The interface combines two
surfaces through the effective modulus (eq 6.9) and the composite summit
radius (Appendix I).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from squeal.io import checks
from squeal.io.deferred import brentq

__all__ = ["NAYAK_FACTOR", "effective_modulus", "effective_radius", "omega_from_m2",
           "yield_strength_for_omega", "Surface"]

#: Constant of eq 6.27, ``1 / (beta sqrt(m4))``; the thesis rounds Nayak's
#: ``8 / (3 sqrt(pi)) = 1.5045`` to 1.50 and its numbers use 1.50.
NAYAK_FACTOR = 1.5


def effective_modulus(e1, nu1, e2, nu2) -> float:
    """Effective (contact) modulus of eq 6.9: ``1/E' = (1-nu1^2)/E1 + (1-nu2^2)/E2``.

    Parameters are the Young's moduli (Pa, > 0) and Poisson's ratios
    (``-1 < nu < 0.5``) of the two surfaces.
    """
    e1, e2 = float(checks.positive("e1", e1, "Pa")), float(checks.positive("e2", e2, "Pa"))
    nu1 = checks.real("nu1", nu1, -1.0, 0.5, lo_open=True, hi_open=True)
    nu2 = checks.real("nu2", nu2, -1.0, 0.5, lo_open=True, hi_open=True)
    return 1.0 / ((1 - nu1**2) / e1 + (1 - nu2**2) / e2)


def effective_radius(beta1, beta2):
    """Composite summit radius ``beta1 beta2 / (beta1 + beta2)`` (Appendix I, Table 6.4)."""
    b1, b2 = checks.positive("beta1", beta1, "m"), checks.positive("beta2", beta2, "m")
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
    m2 = float(checks.positive("m2", m2))
    rms = float(checks.positive("rms", rms, "m"))
    decay = float(checks.positive("decay", decay, "1/m"))
    p = m2 / (4.0 * decay**2 * rms**2)

    def g(x):  # x - atan(x), with the series for small x (no cancellation)
        return x**3 / 3 - x**5 / 5 + x**7 / 7 if x < 1e-2 else x - np.arctan(x)

    return brentq(lambda x: g(x) - p, 0.0, p + 2.0, xtol=1e-15, rtol=4 * np.finfo(float).eps)


def yield_strength_for_omega(omega, rms, decay, modulus, squared: bool = True) -> float:
    """Yield strength that gives a bandwidth ``Omega`` (inverse of eqs 6.30/6.32), Pa.

    ``m2 = 4 a^2 sigma^2 (Omega - atan Omega)`` and ``m2 = (2/pi) (sigma_y/E)^k``
    with ``k = 2`` (``squared=True``, eq 6.30 as printed) or ``k = 1``.  Used to
    show which material inputs would reproduce the thesis's printed Omega.
    """
    s = Surface(rms, decay, omega)
    e = float(checks.positive("modulus", modulus, "Pa"))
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
            object.__setattr__(self, name, float(checks.positive(name, v, unit)))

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
        y = float(checks.positive("yield_strength", yield_strength, "Pa"))
        e = float(checks.positive("modulus", modulus, "Pa"))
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
