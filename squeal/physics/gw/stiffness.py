"""The Greenwood-Williamson load-stiffness relation of the pad-disc interface (thesis §6.2.3, §6.4).

``c = 4/3 E' beta^(1/2) eta A0 sigma^(3/2)`` (eq 6.22), ``P = c F_3/2(h)``
(eq 6.21), ``K = (3 / 2 sigma) F_1/2(h) / F_3/2(h) P`` (eq 6.24) and the
nodal distribution ``k_i = (F_i / F) K`` (eq 3.3, §6.4.5); the thesis's
interface of §6.4.4 as :class:`Interface`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from squeal.io import checks
from squeal.physics.gw.integrals import separation, separation_limit, stiffness_ratio
from squeal.physics.gw.surface import Surface, effective_radius

__all__ = ["gw_constant", "contact_stiffness", "nodal_stiffness", "Interface"]


def gw_constant(density, radius, modulus, rms, area):
    """GW constant ``c = 4/3 E' beta^(1/2) eta A0 sigma^(3/2)`` of eq 6.22 (N).

    Parameters: summit density ``eta`` (1/m^2), summit radius ``beta`` (m),
    effective modulus ``E'`` (Pa), rms roughness ``sigma`` (m), nominal area
    ``A0`` (m^2); all > 0.
    """
    eta = checks.positive("density", density, "1/m^2")
    beta = checks.positive("radius", radius, "m")
    e = checks.positive("modulus", modulus, "Pa")
    s = checks.positive("rms", rms, "m")
    a0 = checks.positive("area", area, "m^2")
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

    Returns
    -------
    float or ndarray
        ``K`` (N/m); a float for a scalar ``load``, an array like ``load`` otherwise.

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
    p = checks.positive("load", load, "N")
    c_ = float(checks.real("c", c, 0.0, unit="N", lo_open=True))
    s = checks.quantity("roughness", "rms", rms, allow_extreme=checks.flag("allow_extreme", allow_extreme))
    if np.any(p >= separation_limit() * c_):
        raise ValueError(
            f"load must be < F_3/2(0) c = {separation_limit() * c_:.6g} N (positive separation, "
            f"thesis §6.2.3.1); got {np.max(p):.6g} N"
        )
    h = separation(p / c_)
    k = 1.5 / s * stiffness_ratio(h) * p
    return checks.like_input(np.asarray(k, dtype=float), load)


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
    f = checks.reals("forces", forces, 0.0, unit="N", ndim=1)   # a node in tension is out of contact
    k = float(checks.positive("total_stiffness", total_stiffness, "N/m"))
    ftot = float(np.sum(f)) if total_force is None else float(checks.positive("total_force", total_force, "N"))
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
        checks.positive("modulus", self.modulus, "Pa")
        checks.positive("area", self.area, "m^2")

    @property
    def radius(self) -> float:
        """Composite summit radius (m)."""
        return effective_radius(self.pad.summit_radius, self.disc.summit_radius)

    def surface(self, which: str = "disc") -> Surface:
        """The disc or the pad surface."""
        checks.choice("which", which, ("disc", "pad"))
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
