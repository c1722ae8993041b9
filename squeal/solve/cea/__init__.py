r"""Complex eigenvalue analysis (CEA) of friction-coupled systems (thesis §3.7–3.8, Ch 7).

The linearised equation of motion about steady sliding is

.. math::  M\ddot u + C\dot u + K u = 0, \qquad K = K_s + \textstyle\sum_e K^e

with ``K`` unsymmetric through the friction part of the interface elements
(eq 3.64, see :mod:`squeal.fe.elements.interface`).  Solutions ``u = v e^{st}``
satisfy the quadratic eigenproblem ``(s^2 M + s C + K) v = 0`` (eq 3.29).

Conventions
-----------
* Inside the package ``s = sigma + j omega`` with ``sigma`` in 1/s and ``omega``
  in rad/s (eq 7.1).  ``sigma > 0`` is an unstable (growing) mode.  Only the
  half plane ``omega >= 0`` is returned; each complex root has a conjugate
  ``sigma - j omega`` that carries no extra information.
* The thesis prints ANSYS 5.0A output as "sigma + j f" with f in Hz (e.g.
  ``7.5 + 8917j``).  ANSYS prints complex frequencies as ``(sigma + j omega)/2 pi``,
  so the thesis's real parts are most likely ``sigma/2 pi``: use
  :func:`to_ansys` for that form and :func:`to_sigma_f` for ``(sigma, f)``.
* Eigenvectors are returned as columns in the original DOFs, normalised to
  unit modal mass ``v^H M v = 1`` with the phase chosen so that the entry of
  largest modulus is real and positive (Euclidean norm if ``M`` is not
  positive definite).
* A mode is called unstable when ``sigma > instability_threshold(s)``, by
  default ``1e-6 |s|`` (see :func:`instability_threshold` for why).

Contents
--------
``solver``       :func:`complex_modes`: eigenpairs in a frequency band (dense LAPACK,
                 sparse shift-invert, or projection on a real basis), :func:`residuals`
``conventions``  :func:`instability_threshold`, :func:`is_unstable`, :func:`to_ansys`,
                 :func:`to_sigma_f`, :func:`from_ansys`
``dense``        LAPACK paths (:func:`dense_eig`)
``sparse``       the shift-invert band cover (:func:`sparse_modes`)
``matching``     :func:`match_modes`, :func:`convergence_study`: projected versus direct

Every public name is importable from ``squeal.solve.cea`` itself.

The projection bases live in :mod:`squeal.solve.projection` (``build_basis``/``ModalBasis``,
``project``, ``LinearFamily``), the MAC and the mode tracker in :mod:`squeal.solve.tracking`,
the sweeps over any ``concurrent.futures`` executor in :mod:`squeal.solve.sweeps`.
"""

from squeal.solve.cea.conventions import (
    DEFAULT_REL_TOL,
    from_ansys,
    instability_threshold,
    is_unstable,
    to_ansys,
    to_sigma_f,
)
from squeal.solve.cea.matching import convergence_study, match_modes
from squeal.solve.cea.solver import complex_modes, residuals

__all__ = [
    "DEFAULT_REL_TOL",
    "complex_modes",
    "residuals",
    "instability_threshold",
    "is_unstable",
    "to_ansys",
    "to_sigma_f",
    "from_ansys",
    "convergence_study",
    "match_modes",
]
