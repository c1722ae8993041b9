"""Shift-invert factorisations of ``K - sigma M`` with their Sturm counts, and small dense pencils.

The number of eigenvalues below a shift sigma is the number of negative pivots
of the symmetric factorisation of ``K - sigma M`` (Sturm count, Sylvester's law
of inertia), available when SuperLU pivots on the diagonal only.
"""

from __future__ import annotations

import numpy as np
import scipy.linalg as sla
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from squeal.solve.modal.ordering import factorise, fill_reducing_order

__all__ = ["ShiftInvert", "start_vector", "shift_scale", "dense_pairs"]


def dense_pairs(K, M, sigma):
    """All finite eigenpairs of a small pencil via the dense shift-invert operator.

    Parameters
    ----------
    K, M : (n, n) arrays or sparse matrices
        Symmetric stiffness and mass (``M`` may be singular: infinite eigenvalues are dropped).
    sigma : float
        Shift (rad^2/s^2), not an eigenvalue.

    Returns
    -------
    lam : ndarray
        Finite eigenvalues (unsorted).
    V : ndarray
        Their eigenvectors (unit Euclidean norm).

    Examples
    --------
    >>> lam, V = dense_pairs(np.diag([4.0, 1.0]), np.diag([1.0, 0.0]), -1.0)
    >>> lam.round(12).tolist()
    [4.0]
    """
    Kd = K.toarray() if sp.issparse(K) else np.asarray(K, float)
    Md = M.toarray() if sp.issparse(M) else np.asarray(M, float)
    C = sla.solve(Kd - sigma * Md, Md, assume_a="sym")
    mu, V = sla.eig(C)
    scale = np.abs(mu).max(initial=0.0)
    keep = np.abs(mu) > 1e-12 * scale
    lam = sigma + 1.0 / mu[keep].real
    V = V[:, keep].real
    V /= np.linalg.norm(V, axis=0)
    return lam, V


class ShiftInvert:
    """LDL^T-like factorisation of ``K - sigma M`` (SuperLU, symmetric mode) and its operator.

    With diagonal pivots only (``perm_r == perm_c``) the signs of ``diag(U)`` give
    the inertia, i.e. the Sturm count: the number of eigenvalues below sigma.
    When the symmetric-mode factorisation fails its check, a partially pivoted
    one is used and no count is available.

    Parameters
    ----------
    K, M : sparse (n, n)
        Symmetric stiffness and mass.
    sigma : float
        The shift (rad^2/s^2).
    order : "auto", None or (n,) ndarray of int
        The fill-reducing ordering (:mod:`squeal.solve.modal.ordering`): ``"auto"`` computes
        :func:`~squeal.solve.modal.ordering.fill_reducing_order` (nested dissection from
        10 000 DOF); ``None`` is SuperLU's minimum degree; an array is used as given (the
        ordering of another shift of the same pencil: it depends on the pattern only).

    Attributes
    ----------
    sigma : float
        The shift.
    count : int or None
        Eigenvalues of ``(K, M)`` below ``sigma``; ``None`` without inertia.
    lu : scipy.sparse.linalg.SuperLU or squeal.solve.modal.ordering.PermutedLU
        The factorisation (``lu.solve`` in the pencil's own numbering).
    order : ndarray of int or None
        The ordering used.
    op : scipy.sparse.linalg.LinearOperator
        ``(K - sigma M)^-1`` (the ``OPinv`` of :func:`scipy.sparse.linalg.eigsh`).
        ``lu`` and ``op`` are ``None`` after :meth:`release` (a count-only edge).

    Examples
    --------
    >>> import scipy.sparse as sp
    >>> K, M = sp.diags([1.0, 4.0, 9.0]).tocsc(), sp.eye(3, format="csc")
    >>> ShiftInvert(K, M, 5.0).count
    2
    """

    def __init__(self, K, M, sigma, order="auto"):
        self.sigma = sigma
        A = (K - sigma * M).tocsc()
        self.count = None
        if isinstance(order, str):
            order = fill_reducing_order(A)
        self.order = order
        try:
            lu = factorise(A, order)
            x = np.cos(np.arange(A.shape[0]) * 0.7 + 0.3)
            y = lu.solve(A @ x)
            ok = np.all(np.isfinite(y)) and np.abs(y - x).max() < 1e-6 * np.abs(x).max()
        except RuntimeError:
            ok = False
        if ok:
            if np.array_equal(lu.perm_r, lu.perm_c):
                self.count = int(np.sum(lu.U.diagonal() < 0))
        else:
            lu = factorise(A, order, symmetric=False)
        self.lu = lu
        self.op = spla.LinearOperator(A.shape, matvec=lu.solve, dtype=float)

    def release(self):
        """Drop the factorisation, keep ``sigma``, ``count`` and ``order``; returns ``self``.

        For an edge needed for its Sturm count only: on the 275 370-DOF hat disc one
        factorisation holds 2.0e8 entries (about 2.4 GB).
        """
        self.lu = self.op = None
        return self


def start_vector(n: int) -> np.ndarray:
    """Fixed ARPACK start vector (seeded), so repeated runs give identical modes.

    Parameters
    ----------
    n : int
        Length.

    Returns
    -------
    ndarray
        ``n`` standard normal numbers of the fixed seed 20100.

    Examples
    --------
    >>> np.array_equal(start_vector(4), start_vector(4))
    True
    """
    return np.random.default_rng(20_100).standard_normal(n)



def shift_scale(K, M):
    """A positive scale of ``K / M`` (median diagonal ratio), for default shifts.

    Parameters
    ----------
    K, M : sparse or dense (n, n)

    Returns
    -------
    float
        The median of ``|K_ii| / |M_ii|`` over the DOFs with mass (1 if none has).

    Examples
    --------
    >>> shift_scale(np.diag([2.0, 8.0, 1.0]), np.diag([1.0, 2.0, 0.0]))
    3.0
    """
    kd = np.abs(K.diagonal())
    md = np.abs(M.diagonal())
    ok = md > 0
    return float(np.median(kd[ok] / md[ok])) if np.any(ok) else 1.0
