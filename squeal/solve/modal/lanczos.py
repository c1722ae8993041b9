"""Block shift-invert Lanczos for the eigenpairs of large components in one band."""

from __future__ import annotations

import numpy as np
import scipy.linalg as sla

from squeal.solve.linalg import m_orthonormal
from squeal.solve.threads import dense_blas_limit

__all__ = ["BLOCK_SIZE", "BLOCK_TOL", "block_lanczos"]

#: Block size of :func:`block_lanczos`: a triangular solve with several right-hand sides costs
#: far less per vector than single solves (16 columns: 0.45 of a single solve per vector on the
#: refined disc's SuperLU factors, measured), and a block start resolves the doublets of an
#: axisymmetric disc whatever the start. 8, 16 and 24 were measured on the 58 560-DOF disc: 8
#: needs the fewest vectors in all.
BLOCK_SIZE = 8
#: A Ritz pair counts as converged when ``||OP x - theta x||_M <= BLOCK_TOL max|theta|`` (a
#: backward error of the operator): eigenvalues within 1e-11 (relative) of ARPACK's at full
#: precision on the refined disc.
BLOCK_TOL = 1e-10


def block_lanczos(K, M, shift, cnt, lo, hi, *, block=None, tol=None, max_vectors=None):
    """The ``cnt`` eigenpairs in ``[lo, hi)`` of (K, M) by block shift-invert Lanczos.

    The operator ``OP = (K - sigma M)^-1 M`` (self-adjoint in the M inner product) is applied
    to ``block`` vectors at a time through the factorisation of ``shift`` (:class:`~squeal.solve.modal.shift.ShiftInvert`):
    one multi-right-hand-side triangular solve per step instead of one solve per vector, and
    a block start that resolves the double eigenvalues of an axisymmetric disc.  The basis is
    kept M-orthonormal by full (twice-repeated, blocked) Gram-Schmidt, so no ghost copies
    appear; the Rayleigh-Ritz values of ``OP`` on it, ``lambda = sigma + 1/theta``, are
    accepted when their residual ``||B_{j+1} y_j||`` (the Lanczos relation) is below
    ``tol max|theta|``.  The count ``cnt`` comes from Sturm counts at the band edges, so the
    solve stops as soon as exactly ``cnt`` converged values lie in the band.  Returns
    ``(lam, V)`` (V M-orthonormal), or None when ``max_vectors`` (default
    ``max(4 cnt, cnt + 12 block)``) are not enough: the caller falls back to ARPACK.
    """
    n = K.shape[0]
    b = int(block or BLOCK_SIZE)
    tol = BLOCK_TOL if tol is None else tol
    cap = int(min(max_vectors or max(4 * cnt, cnt + 12 * b), n // 2))
    sigma = shift.sigma
    rng = np.random.default_rng(20_100)
    Q = m_orthonormal(shift.lu.solve(np.asarray(M @ rng.standard_normal((n, b)))), M)
    if Q is None:
        return None
    Vall = np.empty((n, cap + b))
    Vall[:, :b] = Q
    m, cols = b, []                  # cols[j] = Q_all^T M OP Q_j (the projected operator)
    while True:
        W = shift.lu.solve(np.asarray(M @ Vall[:, m - b:m]))
        V = Vall[:, :m]
        C = V.T @ (M @ W)
        W -= V @ C
        C2 = V.T @ (M @ W)           # second Gram-Schmidt pass
        W -= V @ C2
        C += C2
        cols.append(C)
        H = np.zeros((m, m))
        for j, Cj in enumerate(cols):
            H[:Cj.shape[0], j * b:(j + 1) * b] = Cj
        H = np.triu(H) + np.triu(H, 1).T     # symmetric: the upper part holds B_{j+1}^T
        Qn = m_orthonormal(W, M)
        Bn = None if Qn is None else Qn.T @ (M @ W)
        with dense_blas_limit(m):
            theta, Y = sla.eigh(H)
        ok = np.abs(theta) > 0
        lam = np.full(theta.shape, np.inf)
        lam[ok] = sigma + 1.0 / theta[ok]
        res = np.zeros(m) if Bn is None else np.linalg.norm(Bn @ Y[-b:], axis=0)
        conv = ok & (res <= tol * np.abs(theta).max())
        inside = conv & (lam >= lo) & (lam < hi)
        if inside.sum() == cnt:
            return lam[inside], V @ Y[:, inside]
        if inside.sum() > cnt or Qn is None or m + b > cap:
            return None
        Vall[:, m:m + b] = Qn
        m += b
