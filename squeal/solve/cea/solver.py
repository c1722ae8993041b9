r"""The complex eigenvalue solver :func:`complex_modes` (direct or projected) and the backward error.

See :mod:`squeal.solve.cea` for the equation and the conventions.
"""

from __future__ import annotations

import time

import numpy as np
import scipy.sparse as sp

from squeal.io import checks
from squeal.solve.cea.dense import dense_eig
from squeal.solve.cea.sparse import sparse_modes
from squeal.solve.linalg import as_dense
from squeal.solve.modal import TWO_PI
from squeal.solve.projection import ModalBasis, project

__all__ = ["complex_modes", "residuals"]


def _norm1(A):
    if A is None:
        return 0.0
    if sp.issparse(A):
        return float(abs(A).sum(axis=0).max()) if A.nnz else 0.0
    return float(np.abs(np.asarray(A)).sum(axis=0).max()) if np.size(A) else 0.0


def _normalize(V, M):
    """Unit modal mass ``v^H M v = 1``, largest entry real positive (in place copy)."""
    if V is None or V.shape[1] == 0:
        return V
    V = np.array(V, dtype=complex)
    MV = M @ V
    mm = np.real(np.sum(np.conj(V) * MV, axis=0))
    bad = ~(mm > 0)
    if np.any(bad):
        mm[bad] = np.real(np.sum(np.conj(V[:, bad]) * V[:, bad], axis=0))
    V /= np.sqrt(mm)
    idx = np.argmax(np.abs(V), axis=0)
    ph = V[idx, np.arange(V.shape[1])]
    V *= (np.conj(ph) / np.abs(ph))[None, :]
    return V



def _select(s, V, fmin_hz, fmax_hz):
    f = s.imag / TWO_PI
    keep = (f >= fmin_hz) & (f <= (np.inf if fmax_hz is None else fmax_hz))
    s = s[keep]
    order = np.lexsort((s.real, s.imag))
    s = s[order]
    if V is not None:
        V = V[:, keep][:, order]
    return s, V



def complex_modes(K, M, C=None, fmin_hz=0.0, fmax_hz=None, method="direct", *,
                  basis=None, vectors=True, dense_max=500, nev=40, ncv=None, tol=0.0,
                  maxiter=None, max_shifts=64, margin=0.02, return_info=False):
    r"""Complex eigenvalues ``s`` and eigenvectors of ``(s^2 M + s C + K) v = 0`` in a band.

    Parameters
    ----------
    K : (n, n) array or sparse matrix
        Stiffness, may be unsymmetric (friction, eq 3.64).
    M : (n, n) array or sparse matrix
        Mass, symmetric (positive definite for the fast paths; a singular
        ``M`` falls back to the QZ algorithm in the dense path).
    C : (n, n) array or sparse matrix, optional
        Viscous damping; if given the problem is solved in first-order
        (state-space) form ``[0 I; -K -C] x = s [I 0; 0 M] x``.
    fmin_hz, fmax_hz : float
        Band ``fmin_hz <= omega/2pi <= fmax_hz`` (Hz; ``fmax_hz=None``: no upper
        limit, dense only).
    method : {'direct', 'projected'}
        ``'direct'``: dense LAPACK if ``n <= dense_max`` (or matrices dense),
        otherwise sparse shift-invert Arnoldi (``scipy.sparse.linalg.eigs``)
        with shifts placed until the disks of converged eigenvalues cover the
        band (spectral variable ``lam = -s^2`` undamped, ``-j s`` damped),
        duplicates between shifts merged.  ``'projected'``: Rayleigh–Ritz on
        the real basis ``basis`` (:func:`build_basis`), then a dense solve.
    basis : ModalBasis, optional
        Required for ``method='projected'``.
    vectors : bool
        Compute eigenvectors (``V`` is ``None`` otherwise; dense paths only
        save time).
    dense_max : int
        Largest ``n`` solved densely by ``method='direct'``.
    nev, ncv, tol, maxiter, max_shifts
        ARPACK controls: eigenvalues per shift, Arnoldi vectors (default
        ``2 nev + 1``), tolerance (0 = machine precision), iterations, shifts.
    margin : float
        Relative widening of the band for the sparse search (edge modes).
    return_info : bool
        Also return a dict (method used, shifts, wall time).

    Returns
    -------
    s : (m,) complex ndarray
        ``sigma + j omega`` (1/s, rad/s), ``omega >= 0``, in the band, sorted by
        ``omega`` then ``sigma``.
    V : (n, m) complex ndarray or None
        Eigenvectors (original DOFs), ``v^H M v = 1``, largest entry real > 0.
    info : dict
        Only with ``return_info=True``.

    Raises
    ------
    TypeError
        A band edge that is not a real number (a string, None for ``fmin_hz``, bool).
    ValueError
        Non-square or mismatched matrices, NaN / inf or negative band edges, a
        reversed or empty band (``fmin_hz >= fmax_hz``), an unknown method,
        ``method='projected'`` without a matching basis.
    MemoryError
        If a dense solve would need more memory than is free (about 64 n^2
        bytes undamped, 256 n^2 with damping).

    Examples
    --------
    A two-DOF system with a non-symmetric (friction-like) stiffness flutters:

    >>> import numpy as np
    >>> K = np.array([[2.0, 1.5], [-1.0, 2.0]]) * 1e6
    >>> s, V = complex_modes(K, np.eye(2))
    >>> np.round(s / (2 * np.pi), 1)
    array([-66.1+234.6j,  66.1+234.6j])
    """
    t0 = time.perf_counter()
    n = checks.square_matrix("K", K)
    checks.square_matrix("M", M, n)
    checks.square_matrix("C", C, n)
    if fmax_hz is None:
        fmin_hz = checks.real("fmin_hz", fmin_hz, 0.0, unit="Hz")
    else:
        fmin_hz, fmax_hz = checks.band("(fmin_hz, fmax_hz)", (fmin_hz, fmax_hz))
    checks.choice("method", method, ("direct", "projected"))
    if method == "direct" and (n <= dense_max or fmax_hz is None or not (sp.issparse(K) or sp.issparse(M))):
        checks.memory_guard("K", n, (64 if C is None else 256) * n, what="the dense eigen-solve")
    info = {"method": method, "n": n}
    if method == "projected":
        if not isinstance(basis, ModalBasis):
            raise ValueError("method='projected' needs basis=ModalBasis (see build_basis)")
        if basis.n_dof != n:
            raise ValueError(f"basis has {basis.n_dof} DOFs but K has {n}")
        Kr, Mr, Cr = project(basis, K, M, C)
        s, Y = dense_eig(Kr, Mr, Cr, vectors)
        s, Y = _select(s, Y, fmin_hz, fmax_hz)
        V = None
        if vectors:
            Y = _normalize(Y, Mr)
            V = basis.expand(Y)
        info.update(size=basis.size)
    else:
        use_dense = n <= dense_max or fmax_hz is None or not (
            sp.issparse(K) or sp.issparse(M))
        if use_dense:
            s, V = dense_eig(as_dense(K), as_dense(M), as_dense(C), vectors)
            info.update(solver="dense")
        else:
            s, V, nsh = sparse_modes(K, M, C, fmin_hz, fmax_hz, nev, ncv, tol,
                                      maxiter, max_shifts, margin)
            info.update(solver="sparse", n_shifts=nsh)
        s, V = _select(s, V, fmin_hz, fmax_hz)
        if vectors:
            V = _normalize(V, M)
        else:
            V = None
    info["time_s"] = time.perf_counter() - t0
    if return_info:
        return s, V, info
    return s, V


def residuals(K, M, C, s, V):
    r"""Backward error of each eigenpair.

    .. math:: \eta_i = \frac{\|(s_i^2 M + s_i C + K) v_i\|_1}
                           {(|s_i|^2\|M\|_1 + |s_i|\|C\|_1 + \|K\|_1)\,\|v_i\|_1}
    """
    s = np.asarray(s)
    V = np.asarray(V)
    R = K @ V + (M @ V) * (s**2)[None, :]
    if C is not None:
        R = R + (C @ V) * s[None, :]
    den = (np.abs(s) ** 2 * _norm1(M) + np.abs(s) * _norm1(C) + _norm1(K))
    return np.abs(R).sum(axis=0) / (den * np.abs(V).sum(axis=0))
