r"""Fill-reducing orderings of the sparse factorisations of large components (nested dissection).

Every shift-invert step of the modal solver factorises ``A = K - sigma M`` with SuperLU in
symmetric mode (diagonal pivots, so the Sturm count is read off the pivots).  SuperLU's own
ordering for that mode is multiple minimum degree on the pattern of ``A + A^T``.  On a
three-dimensional (brick) mesh a nested-dissection ordering fills in markedly less
(George's theorem: :math:`O(n^{4/3})` factor entries on a 3-D grid against the minimum degree's
larger growth in practice); METIS's multilevel nested dissection (``pymetis``) is used for
components of at least :data:`ND_MIN_DOF` (10 000) DOFs, and SuperLU then factorises the permuted
matrix in its natural order.  Measured (``benchmarks/bench_solvers.py``, one BLAS thread):

=====================================  ================  =================  ===================
matrix (``A`` at 33 kHz, DOFs)         L + U entries     factorisation (s)  16-vector solve (s)
=====================================  ================  =================  ===================
hat disc, 8-node bricks (57 465)       35.4 M -> 25.0 M  3.57 -> 1.73       0.32 -> 0.20
thesis disc x8, shells (58 560)        12.5 M -> 10.2 M  0.85 -> 0.56       --
=====================================  ================  =================  ===================

The ordering is computed on the *supervariable* graph: rows of ``A + A^T + I`` with the same
sparsity pattern (the three displacement DOFs of a brick node, the five or six of a shell
node) become one vertex weighted by their number, so METIS sees a graph several times
smaller.  Rows are grouped by two seeded random sums over their pattern; a collision would
only merge two vertices of the graph, which changes the quality of the ordering, never the
factorisation (any permutation gives an exact one).  The ordering depends only on the
pattern, so it is computed once per component and reused for every shift
(:func:`squeal.solve.modal.band_pairs`).  METIS is deterministic for a given graph: repeated
runs give identical factors.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from squeal.io.deferred import metis_nested_dissection

__all__ = ["ND_MIN_DOF", "supervariables", "nested_dissection_order", "fill_reducing_order",
           "PermutedLU", "factorise"]

#: Components with at least this many DOFs are factorised in METIS's nested-dissection order;
#: smaller ones (the thesis model's discs, 1 020-3 840 DOF, and pads) keep SuperLU's
#: minimum-degree ordering.  Measured with block Lanczos (:data:`squeal.solve.modal.band.BLOCK_MIN_DOF`,
#: the same threshold) against SuperLU's ordering and ARPACK: the 11 910-DOF hat disc's basis
#: 14.7 s -> 7.4 s, the thesis disc x4 (14 880 DOF) 2.2 s -> 1.8 s.
ND_MIN_DOF = 10_000


def _pattern(A):
    P = sp.csr_matrix(A, copy=True)
    P.data = np.ones_like(P.data, dtype=float)
    P = (P + P.T + sp.eye(P.shape[0], format="csr")).tocsr()
    P.data[:] = 1.0
    P.sort_indices()
    return P


def supervariables(A):
    """Rows of ``A + A^T + I`` with identical sparsity patterns, grouped.

    Parameters
    ----------
    A : sparse (n, n)

    Returns
    -------
    labels : (n,) ndarray of int
        The group of each row (0 .. n_groups - 1).
    n_groups : int

    Examples
    --------
    >>> A = sp.csr_matrix(np.kron(np.array([[2.0, 1.0], [1.0, 2.0]]), np.ones((2, 2))))
    >>> labels, n = supervariables(A)
    >>> n, labels.tolist()
    (1, [0, 0, 0, 0])
    """
    P = _pattern(A)
    rng = np.random.default_rng(20_100)
    h = np.column_stack([P @ rng.random(P.shape[0]) for _ in range(2)])
    _, labels = np.unique(h, axis=0, return_inverse=True)
    labels = np.asarray(labels).ravel()
    return labels, int(labels.max(initial=-1) + 1)


def nested_dissection_order(A):
    """METIS nested-dissection order of the rows of ``A`` (on its supervariable graph).

    Parameters
    ----------
    A : sparse (n, n)
        A matrix of symmetric pattern (the pattern of ``A + A^T`` is used).

    Returns
    -------
    (n,) ndarray of int
        The permutation: row ``order[k]`` is eliminated k-th (``A[order][:, order]``).

    Examples
    --------
    >>> A = sp.diags([[-1.0] * 5, [2.0] * 6, [-1.0] * 5], [-1, 0, 1]).tocsr()
    >>> sorted(nested_dissection_order(A).tolist())
    [0, 1, 2, 3, 4, 5]
    """
    labels, ns = supervariables(A)
    n = A.shape[0]
    C = sp.csr_matrix((np.ones(n), (labels, np.arange(n))), shape=(ns, n))
    G = (C @ _pattern(A) @ C.T).tocsr()
    G.setdiag(0.0)
    G.eliminate_zeros()
    G.sort_indices()
    order_s = metis_nested_dissection(G.indptr, G.indices, np.bincount(labels, minlength=ns))
    rank = np.empty(ns, dtype=np.int64)
    rank[order_s] = np.arange(ns)
    return np.argsort(rank[labels], kind="stable")


def fill_reducing_order(A):
    """The ordering :func:`factorise` should use for ``A``: nested dissection for large ones.

    Parameters
    ----------
    A : sparse (n, n)

    Returns
    -------
    ndarray of int or None
        :func:`nested_dissection_order` for ``n >= ND_MIN_DOF``; ``None`` (SuperLU's
        minimum degree on ``A + A^T``) below.

    Examples
    --------
    >>> fill_reducing_order(sp.eye(3, format="csc")) is None
    True
    """
    return nested_dissection_order(A) if A.shape[0] >= ND_MIN_DOF else None


class PermutedLU:
    """A SuperLU factorisation of ``A[order][:, order]`` that solves with ``A`` itself.

    Parameters
    ----------
    lu : scipy.sparse.linalg.SuperLU
        The factorisation of the permuted matrix.
    order : (n,) ndarray of int
        The permutation.

    Attributes
    ----------
    perm_r, perm_c, shape, nnz
        Those of ``lu`` (of the permuted matrix).
    L, U
        Those of ``lu``, built on access (each a sparse copy of a factor: not kept; the
        inertia of ``diag(U)`` is ``A``'s).
    """

    def __init__(self, lu, order):
        self.lu, self.order = lu, np.asarray(order)
        self.perm_r, self.perm_c = lu.perm_r, lu.perm_c
        self.shape, self.nnz = lu.shape, lu.nnz

    @property
    def L(self):
        """The unit lower factor of the permuted matrix (a new sparse copy per access)."""
        return self.lu.L

    @property
    def U(self):
        """The upper factor of the permuted matrix (a new sparse copy per access)."""
        return self.lu.U

    def solve(self, rhs):
        """``A^-1 rhs`` for a vector or the columns of a matrix (original numbering)."""
        rhs = np.asarray(rhs)
        y = self.lu.solve(np.ascontiguousarray(rhs[self.order]))
        x = np.empty_like(y)
        x[self.order] = y
        return x


def factorise(A, order=None, *, symmetric=True):
    """SuperLU factorisation of ``A`` (csc) in the given order, or its own minimum-degree one.

    Parameters
    ----------
    A : sparse (n, n)
    order : (n,) ndarray of int, optional
        A fill-reducing permutation (:func:`fill_reducing_order`); ``None``: SuperLU's
        ``MMD_AT_PLUS_A``.
    symmetric : bool
        Symmetric mode (diagonal pivots only: the inertia is read off ``diag(U)``);
        ``False``: threshold partial pivoting.

    Returns
    -------
    scipy.sparse.linalg.SuperLU or PermutedLU
        Both have ``solve`` in ``A``'s own numbering.

    Examples
    --------
    >>> A = sp.diags([[-1.0] * 3, [2.0] * 4, [-1.0] * 3], [-1, 0, 1]).tocsc()
    >>> lu = factorise(A, np.array([3, 0, 2, 1]))
    >>> np.allclose(A @ lu.solve(np.ones(4)), 1.0)
    True
    """
    opts = dict(diag_pivot_thresh=0.0, options=dict(SymmetricMode=True)) if symmetric \
        else dict(diag_pivot_thresh=1.0)
    if order is None:
        return spla.splu(sp.csc_matrix(A), permc_spec="MMD_AT_PLUS_A", **opts)
    Ap = sp.csc_matrix(sp.csr_matrix(A)[order][:, order])
    return PermutedLU(spla.splu(Ap, permc_spec="NATURAL", **opts), order)
