"""Small dense linear-algebra steps shared by the solvers: dense copies, Rayleigh-Ritz, M-orthonormalisation."""

from __future__ import annotations

import numpy as np
import scipy.linalg as sla
import scipy.sparse as sp

from squeal.solve.threads import dense_blas_limit

__all__ = ["as_dense", "rayleigh_ritz", "m_orthonormal"]


def as_dense(A):
    """``A`` as a dense ndarray (a sparse matrix converted, ``None`` kept).

    Parameters
    ----------
    A : array_like, sparse matrix or None

    Returns
    -------
    ndarray or None

    Examples
    --------
    >>> import scipy.sparse as sp
    >>> as_dense(sp.eye(2)).tolist()
    [[1.0, 0.0], [0.0, 1.0]]
    """
    if A is None:
        return None
    return A.toarray() if sp.issparse(A) else np.asarray(A)


def rayleigh_ritz(K, M, V):
    """Rayleigh-Ritz on the span of ``V``: eigenvalues and M-orthonormal Ritz vectors, sorted.

    The projected pencil ``(V^T K V, V^T M V)`` (symmetrised) is solved densely;
    each vector's sign makes its largest-magnitude component positive (deterministic).

    Parameters
    ----------
    K, M : (n, n) arrays or sparse matrices
        Symmetric stiffness and mass.
    V : (n, m) ndarray
        Basis of the subspace (full column rank in the M inner product).

    Returns
    -------
    lam : (m,) ndarray
        Ritz values, ascending.
    Phi : (n, m) ndarray
        Ritz vectors, ``Phi^T M Phi = I``.

    Examples
    --------
    >>> lam, Phi = rayleigh_ritz(np.diag([4.0, 1.0]), np.eye(2), np.eye(2))
    >>> lam.tolist(), Phi.tolist()
    ([1.0, 4.0], [[0.0, 1.0], [1.0, 0.0]])
    """
    Kr = V.T @ (K @ V)
    Mr = V.T @ (M @ V)
    Kr, Mr = 0.5 * (Kr + Kr.T), 0.5 * (Mr + Mr.T)
    with dense_blas_limit(Kr.shape[0]):
        lam, Y = sla.eigh(Kr, Mr)
    Phi = V @ Y
    # deterministic sign: largest-magnitude component positive
    j = np.argmax(np.abs(Phi), axis=0)
    s = np.sign(Phi[j, np.arange(Phi.shape[1])])
    s[s == 0] = 1.0
    return lam, Phi * s


def m_orthonormal(W, M):
    """``W R^-1`` with ``(W R^-1)^T M (W R^-1) = I`` (Cholesky QR, twice); None if rank-deficient.

    Parameters
    ----------
    W : (n, b) ndarray
        Vectors to orthonormalise.
    M : (n, n) array or sparse matrix
        Symmetric positive (semi-)definite inner-product matrix.

    Returns
    -------
    (n, b) ndarray or None
        M-orthonormal vectors spanning ``W``; ``None`` when ``W`` is (numerically) rank-deficient.

    Examples
    --------
    >>> Q = m_orthonormal(np.array([[1.0, 1.0], [0.0, 1.0]]), 2.0 * np.eye(2))
    >>> np.allclose(Q.T @ (2.0 * Q), np.eye(2))
    True
    """
    for _ in range(2):
        G = W.T @ (M @ W)
        G = 0.5 * (G + G.T)
        try:
            R = sla.cholesky(G, lower=False)
        except sla.LinAlgError:
            return None
        d = np.abs(np.diag(R))
        if d.min() <= 1e-10 * d.max():
            return None
        W = sla.solve_triangular(R, W.T, trans="T", lower=False).T
    return W
