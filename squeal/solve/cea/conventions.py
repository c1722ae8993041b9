"""Conventions of complex eigenvalues: ANSYS's printed form, ``(sigma, f)`` and the instability threshold.

Inside the package ``s = sigma + j omega`` (1/s, rad/s; eq 7.1); the thesis
prints ANSYS 5.0A's ``(sigma + j omega) / 2 pi``.  A mode is unstable when
``sigma > instability_threshold(s)``, by default ``1e-6 |s|``.
"""

from __future__ import annotations

import numpy as np

from squeal.solve.modal import TWO_PI

__all__ = ["DEFAULT_REL_TOL", "to_ansys", "to_sigma_f", "from_ansys", "instability_threshold", "is_unstable"]


#: Default relative instability threshold: ``sigma > 1e-6 |s|`` is an instability.
#: Solver noise on ``mu = 0`` (symmetric) systems is below 1e-10 |s| (tests); the
#: weakest instability the thesis reports, ``7.5 + 8917j`` (§7.3.1), is 1.3e-4 |s|
#: if 7.5 is sigma and 8.4e-4 |s| if it is sigma/2pi.  1e-6 sits between the two
#: with two orders of magnitude of margin on each side.
DEFAULT_REL_TOL = 1e-6



def to_ansys(s):
    """``(sigma/2pi, omega/2pi)``: the complex frequency as ANSYS 5.0A prints it.

    The thesis's "sigma + j f" tables are (most likely) in this form.
    """
    s = np.asarray(s)
    return s.real / TWO_PI, s.imag / TWO_PI


def to_sigma_f(s):
    """``(sigma [1/s], f [Hz])``: real part as the growth rate, imaginary part in Hz."""
    s = np.asarray(s)
    return s.real, s.imag / TWO_PI


def from_ansys(real_hz, imag_hz):
    """Inverse of :func:`to_ansys`: ``s = 2pi (real + j imag)`` in 1/s, rad/s."""
    return TWO_PI * (np.asarray(real_hz, float) + 1j * np.asarray(imag_hz, float))


def instability_threshold(s, rel_tol=DEFAULT_REL_TOL, abs_tol=0.0, backward_error=None):
    r"""Real-part level above which a mode is a genuine instability.

    .. math:: \sigma_{thr} = \max(\text{abs\_tol},\ \text{rel\_tol}\,|s|,\ 10\sqrt{\eta}\,|s|)

    ``eta`` is the backward error of the eigenpair (:func:`residuals`).  The
    square root covers the worst case near a coalescence (a double, defective
    eigenvalue moves by O(sqrt(eta)) under a perturbation eta); for a
    well-separated eigenvalue the noise is O(eta |s|).  With LAPACK/ARPACK at
    machine precision (eta ~ 1e-15) the first term dominates.
    """
    s = np.asarray(s)
    thr = np.maximum(abs_tol, rel_tol * np.abs(s))
    if backward_error is not None:
        thr = np.maximum(thr, 10.0 * np.sqrt(np.asarray(backward_error, float)) * np.abs(s))
    return thr


def is_unstable(s, **kwargs):
    """``sigma > instability_threshold(s, **kwargs)`` elementwise."""
    s = np.asarray(s)
    return s.real > instability_threshold(s, **kwargs)
