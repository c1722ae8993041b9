r"""Damping matrices and the critical friction coefficient of a damped system (thesis §9.2 (i)).

The thesis's CEA is undamped (eq 3.64); §9.2 (i) recommends adding damping.
With a viscous damping matrix ``C`` the complex modes solve the quadratic
eigenproblem

.. math::  (s^2 M + s C + K)\,\varphi = 0,

which :func:`squeal.solve.cea.complex_modes` solves in first-order
(state-space) form, :math:`\begin{bmatrix}0 & I\\ -K & -C\end{bmatrix} x
= s \begin{bmatrix} I & 0\\ 0 & M\end{bmatrix} x`, :math:`x = [\varphi; s\varphi]`
(dense LAPACK for small or projected systems, shift-invert Arnoldi for large
sparse ones).  This module builds ``C`` and finds the onset of instability.

Damping models
    * Rayleigh: :math:`C = \alpha M + \beta K_{ref}` with a symmetric
      reference stiffness (:func:`rayleigh_damping`);
    * modal damping of one component (disc, pad) with ratio :math:`\zeta`:
      :math:`C = M \Phi\, \mathrm{diag}(2 \zeta \omega_j)\, \Phi^T M` on the
      component's M-orthonormal modes :math:`\Phi` (all of them for a small
      component), so that each component mode alone decays at ratio
      :math:`\zeta` (:func:`modal_damping`, :func:`component_damping`).
      Different ratios on disc and pads make the damping non-proportional
      for the coupled modes -- the case of the destabilisation paradox.

Critical friction coefficient
    For ``K(mu) = K0 + mu K1`` the growth function
    :math:`g(\mu) = \max_{f \in band} (\sigma - \sigma_{thr})` (threshold of
    :func:`squeal.solve.cea.instability_threshold`) is scanned on a grid
    over ``mu_range`` and the first sign change refined by bisection
    (:func:`critical_mu`).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
import scipy.linalg as sla
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from squeal.io import checks
from squeal.solve.cea import DEFAULT_REL_TOL, complex_modes, instability_threshold
from squeal.solve.linalg import as_dense
from squeal.solve.modal import TWO_PI

__all__ = ["rayleigh_damping", "modal_damping", "component_damping", "CriticalMu",
           "growth_margin", "shift_invert_margin", "critical_mu"]


def _finite_nonneg(name, v):
    v = float(v)
    if not (np.isfinite(v) and v >= 0):
        raise ValueError(f"{name} must be finite and >= 0, got {v!r}")
    return v


def rayleigh_damping(M, K, alpha, beta):
    """``C = alpha M + beta K`` (``K`` a symmetric reference stiffness; alpha 1/s, beta s)."""
    alpha = _finite_nonneg("alpha (mass-proportional factor, 1/s)", alpha)
    beta = _finite_nonneg("beta (stiffness-proportional factor, s)", beta)
    return alpha * M + beta * K


def modal_damping(K, M, zeta, dofs=None, n_dof=None):
    r"""Modal damping ``C = M Phi diag(2 zeta omega) Phi^T M`` of a (sub)structure.

    Parameters
    ----------
    K, M : (n, n) symmetric
        Stiffness and mass of the whole model.
    zeta : float
        Damping ratio of every mode of the component, 0 <= zeta < 1.
    dofs : array_like of int, optional
        The component's DOFs (default: all); its modes are those of
        ``K[dofs][:, dofs], M[dofs][:, dofs]`` (dense, all of them).
    n_dof : int, optional
        Size of the returned matrix (default ``K.shape[0]``).

    Returns
    -------
    (n_dof, n_dof) ndarray
        Zero outside the component; each component mode decays at ratio
        ``zeta`` when the component vibrates alone.
    """
    zeta = float(zeta)
    if not (np.isfinite(zeta) and 0 <= zeta < 1):
        raise ValueError(f"zeta (modal damping ratio) must lie in [0, 1), got {zeta!r}")
    n = checks.square_matrix("K", K)
    checks.square_matrix("M", M, n)
    n_dof = n if n_dof is None else int(n_dof)
    d = np.arange(n) if dofs is None else np.asarray(dofs, int)
    Kc = as_dense(K[d][:, d] if sp.issparse(K) else np.asarray(K)[np.ix_(d, d)])
    Mc = as_dense(M[d][:, d] if sp.issparse(M) else np.asarray(M)[np.ix_(d, d)])
    lam, Phi = sla.eigh(0.5 * (Kc + Kc.T), 0.5 * (Mc + Mc.T))
    w = np.sqrt(np.maximum(lam, 0.0))
    MP = Mc @ Phi
    Cc = (MP * (2 * zeta * w)) @ MP.T
    C = np.zeros((n_dof, n_dof))
    C[np.ix_(d, d)] = 0.5 * (Cc + Cc.T)
    return C


def component_damping(K, M, components: dict, zeta: dict):
    """Sum of :func:`modal_damping` over components ``{name: dofs}`` with ratios ``{name: zeta}``."""
    missing = sorted(set(zeta) - set(components))
    if missing:
        raise ValueError(f"zeta names components {missing} not in {sorted(components)}")
    n = checks.square_matrix("K", K)
    C = np.zeros((n, n))
    for name, z in zeta.items():
        if z:
            C += modal_damping(K, M, z, components[name], n)
    return C


class CriticalMu(NamedTuple):
    """Result of :func:`critical_mu`.

    ``status``: ``'onset'`` (``mu`` is the first onset in the range),
    ``'stable'`` (no instability in the range: ``mu`` NaN) or
    ``'unstable at lower bound'`` (``mu`` = the lower bound).
    ``f_hz``: frequency of the most unstable mode just past the onset.
    """

    mu: float
    f_hz: float
    status: str
    n_solves: int


def growth_margin(K, M, C=None, band_hz=(0.0, None), rel_tol=DEFAULT_REL_TOL):
    """``(max (sigma - sigma_thr), f_hz of that mode)`` in the band (``(-1, nan)`` if empty).

    ``sigma_thr = rel_tol |s|`` (:func:`squeal.solve.cea.instability_threshold`).
    """
    s, _ = complex_modes(K, M, C, band_hz[0], band_hz[1], vectors=False)
    if s.size == 0:
        return -1.0, np.nan
    g = s.real - instability_threshold(s, rel_tol)
    i = int(np.argmax(g))
    return float(g[i]), float(s[i].imag / TWO_PI)


def critical_mu(K0, K1, M, C=None, band_hz=(0.0, None), mu_range=(0.0, 1.0), n_scan=21,
                tol=1e-4, margin=growth_margin):
    """Smallest ``mu`` in ``mu_range`` at which ``K0 + mu K1`` (with ``M``, ``C``) is unstable in the band.

    Scans ``n_scan`` equispaced values, then bisects the first stable -> unstable
    interval to ``tol``.  ``margin(K, M, C, band_hz) -> (g, f_hz)`` is the growth
    function (default :func:`growth_margin`; any solver with that signature,
    e.g. a projected or banded one).

    Returns
    -------
    CriticalMu
    """
    lo, hi = map(float, mu_range)
    if not (np.isfinite(lo) and np.isfinite(hi) and lo < hi):
        raise ValueError(f"mu_range must be (lo, hi) with finite lo < hi, got {mu_range!r}")
    if int(n_scan) < 2:
        raise ValueError(f"n_scan must be >= 2, got {n_scan!r}")
    if not (np.isfinite(tol) and tol > 0):
        raise ValueError(f"tol must be > 0, got {tol!r}")
    count = [0]

    def g(mu):
        count[0] += 1
        return margin(K0 + mu * K1, M, C, band_hz)

    grid = np.linspace(lo, hi, int(n_scan))
    prev = g(grid[0])
    if prev[0] > 0:
        return CriticalMu(lo, prev[1], "unstable at lower bound", count[0])
    for a, b in zip(grid[:-1], grid[1:]):
        gb = g(b)
        if gb[0] > 0:
            f = gb[1]
            while b - a > tol:
                c = 0.5 * (a + b)
                gc = g(c)
                if gc[0] > 0:
                    b, f = c, gc[1]
                else:
                    a = c
            return CriticalMu(0.5 * (a + b), f, "onset", count[0])
    return CriticalMu(np.nan, np.nan, "stable", count[0])


def shift_invert_margin(k=12, sigma_max=2000.0):
    """A :func:`critical_mu` growth function for small dense systems, restricted to the band.

    Solves the first-order pencil for the ``k`` eigenvalues nearest ``j omega_c``
    (band centre) by shift-invert Arnoldi on the dense state-space matrix (one
    LU per call), doubling ``k`` until the band ``[f_lo, f_hi]`` lies inside
    the disk of converged eigenvalues (radius at least ``hypot(band half-width,
    sigma_max)``, real parts up to ``sigma_max`` 1/s); much cheaper than all ``2n`` roots.
    """
    def margin(K, M, C, band_hz):
        f0, f1 = band_hz
        if f1 is None:
            raise ValueError("shift_invert_margin needs a finite band (f_lo, f_hi) in Hz")
        n = K.shape[0]
        K, M = as_dense(K), as_dense(M)
        Mi_K = sla.solve(M, K, assume_a="pos")
        Mi_C = np.zeros((n, n)) if C is None else sla.solve(M, as_dense(C), assume_a="pos")
        A = np.block([[np.zeros((n, n)), np.eye(n)], [-Mi_K, -Mi_C]])
        wc = 0.5 * TWO_PI * (f0 + f1)
        half = 0.5 * TWO_PI * (f1 - f0)
        lu = sla.lu_factor(A - 1j * wc * np.eye(2 * n))
        op = spla.LinearOperator(A.shape, matvec=lambda x: sla.lu_solve(lu, x), dtype=complex)
        kk = int(k)
        while True:
            kk = min(kk, 2 * n - 2)
            nu = spla.eigs(op, k=kk, which="LM", return_eigenvectors=False,
                           v0=np.ones(2 * n, complex))
            s = 1j * wc + 1.0 / nu
            if np.max(np.abs(s - 1j * wc)) > np.hypot(half, sigma_max) or kk >= 2 * n - 2:
                break
            kk *= 2
        f = s.imag / TWO_PI
        s = s[(f >= f0) & (f <= f1)]
        if s.size == 0:
            return -1.0, np.nan
        g = s.real - instability_threshold(s)
        i = int(np.argmax(g))
        return float(g[i]), float(s[i].imag / TWO_PI)

    return margin
