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

Modules: :mod:`~squeal.physics.gw.integrals` (``F_n``, the separation),
:mod:`~squeal.physics.gw.surface` (surfaces, effective modulus and radius),
:mod:`~squeal.physics.gw.stiffness` (the load-stiffness relation, the interface);
every name is importable from ``squeal.physics.gw``.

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

from squeal.physics.gw.integrals import (
    clear_caches,
    gw_integral,
    separation,
    separation_limit,
    stiffness_ratio,
)
from squeal.physics.gw.stiffness import Interface, contact_stiffness, gw_constant, nodal_stiffness
from squeal.physics.gw.surface import (
    NAYAK_FACTOR,
    Surface,
    effective_modulus,
    effective_radius,
    omega_from_m2,
    yield_strength_for_omega,
)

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
    "clear_caches",
]
