"""Dense (LAPACK) solution of ``(s^2 M + s C + K) v = 0``: all roots, for small or projected problems."""

from __future__ import annotations

import numpy as np
import scipy.linalg as sla

from squeal.solve.threads import dense_blas_limit

__all__ = ["roots_from_lambda", "dense_eig"]


def roots_from_lambda(lam, Phi):
    """Roots ``s = +/- j sqrt(lam)`` of ``(K + s^2 M) v = 0`` with omega >= 0.

    A real negative ``lam`` (divergence) gives two real roots, both kept.

    Parameters
    ----------
    lam : (m,) array_like
        Eigenvalues of ``K v = lam M v`` (complex for an unsymmetric ``K``).
    Phi : (n, m) ndarray or None
        Their eigenvectors.

    Returns
    -------
    s : complex ndarray
        The roots with ``omega >= 0``.
    V : complex ndarray or None
        The eigenvector of each root.

    Examples
    --------
    >>> s, _ = roots_from_lambda(np.array([4.0, -1.0]), None)
    >>> s.tolist()
    [2j, (-1+0j), (1+0j)]
    """
    lam = np.asarray(lam, dtype=complex)
    sq = np.sqrt(lam)
    s_all = np.concatenate([1j * sq, -1j * sq])
    idx = np.concatenate([np.arange(lam.size)] * 2)
    atol = 1e-12 * np.abs(s_all) + 1e-300
    keep = s_all.imag >= -atol
    s_all = s_all[keep]
    idx = idx[keep]
    s_all = s_all.real + 1j * np.maximum(s_all.imag, 0.0)
    V = None if Phi is None else Phi[:, idx]
    return s_all, V



def dense_eig(K, M, C, vectors):
    """All roots of ``(s^2 M + s C + K) v = 0`` by LAPACK; returns (s, V) unfiltered.

    Small problems run on one BLAS thread (:func:`squeal.solve.threads.dense_blas_limit`).
    Undamped: a symmetric ``K`` with positive definite ``M`` by ``eigh`` (sigma = 0
    exactly), otherwise the Cholesky-reduced standard problem, or QZ for a
    singular ``M``; damped: the first-order (state-space) form.

    Parameters
    ----------
    K, M : (n, n) ndarray
        Stiffness (may be unsymmetric) and mass.
    C : (n, n) ndarray or None
        Viscous damping.
    vectors : bool
        Compute eigenvectors (``V`` is ``None`` otherwise).

    Returns
    -------
    s : complex ndarray
        The roots with ``omega >= 0``, unsorted.
    V : complex ndarray or None
        Eigenvectors (not normalised).

    Examples
    --------
    >>> s, _ = dense_eig(np.diag([4.0, 9.0]), np.eye(2), None, False)
    >>> sorted(s.imag.tolist())
    [2.0, 3.0]
    """
    with dense_blas_limit(np.shape(K)[0]):
        return _dense_eig_lapack(K, M, C, vectors)


def _dense_eig_lapack(K, M, C, vectors):
    K = np.asarray(K)
    M = np.asarray(M)
    n = K.shape[0]
    try:
        L = sla.cholesky(M, lower=True)
    except (sla.LinAlgError, ValueError):
        L = None
    if C is None:
        if L is not None and np.isrealobj(K) and np.array_equal(K, K.T):
            # symmetric (e.g. mu = 0): real eigenvalues, sigma = 0 exactly
            if vectors:
                lam, Phi = sla.eigh(K, M)
            else:
                lam, Phi = sla.eigh(K, M, eigvals_only=True), None
            return roots_from_lambda(lam, Phi)
        if L is not None:
            A = sla.solve_triangular(L, K, lower=True)
            A = sla.solve_triangular(L, A.T.conj(), lower=True).T.conj()
            if vectors:
                lam, Y = sla.eig(A, check_finite=False)
                Phi = sla.solve_triangular(L.T.conj(), Y, lower=False)
            else:
                lam, Phi = sla.eigvals(A, check_finite=False), None
        else:  # singular or indefinite M: QZ, drop infinite eigenvalues
            if vectors:
                lam, Phi = sla.eig(K, M)
            else:
                lam, Phi = sla.eig(K, M, right=False), None
            fin = np.isfinite(lam)
            lam = lam[fin]
            Phi = None if Phi is None else Phi[:, fin]
        return roots_from_lambda(lam, Phi)
    C = np.asarray(C)
    if L is not None:
        MiK = sla.cho_solve((L, True), K)
        MiC = sla.cho_solve((L, True), C)
        A = np.block([[np.zeros((n, n)), np.eye(n)], [-MiK, -MiC]])
        if vectors:
            s, X = sla.eig(A, check_finite=False)
        else:
            s, X = sla.eigvals(A, check_finite=False), None
    else:
        A = np.block([[np.zeros((n, n)), np.eye(n)], [-K, -C]])
        B = np.block([[np.eye(n), np.zeros((n, n))], [np.zeros((n, n)), M]])
        if vectors:
            s, X = sla.eig(A, B)
        else:
            s, X = sla.eig(A, B, right=False), None
        fin = np.isfinite(s)
        s = s[fin]
        X = None if X is None else X[:, fin]
    V = None if X is None else X[:n]
    keep = s.imag >= -1e-12 * np.abs(s)
    s = s[keep].real + 1j * np.maximum(s[keep].imag, 0.0)
    V = None if V is None else V[:, keep]
    return s, V
