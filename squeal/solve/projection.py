r"""Projection of friction-coupled systems onto a real basis (the Abaqus approach).

The reduced problem ``Phi^T (s^2 M + s C + K) Phi q = 0`` is solved densely; the
basis ``Phi`` = real modes of a symmetric reference stiffness up to a cut-off,
enriched with residual-flexibility (static correction) vectors for the
interface loads, M-orthonormalised.  A basis that does not depend on K_c or mu
lets a whole sweep reuse it (:class:`LinearFamily`, :meth:`ModalBasis.reduce_family`).
Projecting onto real modes alone misplaces real parts by tens of 1/s; the
enrichment removes that (tests/test_stability.py, convergence_study).
"""

from __future__ import annotations

import dataclasses
from typing import Any

import numpy as np
import scipy.linalg as sla
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from scipy.sparse.csgraph import connected_components

from squeal.io import checks
from squeal.solve.linalg import as_dense, rayleigh_ritz
from squeal.solve.modal import TWO_PI, ShiftInvert, band_pairs, start_vector
from squeal.solve.modal.ordering import fill_reducing_order

__all__ = ["assemble_basis", "static_vectors", "ModalBasis", "interface_loads", "build_basis",
           "component_basis", "project", "LinearFamily", "normal_modes", "modal_loads"]

#: Dense work arrays of a basis (load columns, their solves, the residual vectors) are formed in
#: column blocks of at most this many bytes, and of at least :data:`SOLVE_BLOCK` columns: a
#: 64-column SuperLU solve costs 0.29 of a single solve per column on the 57 465-DOF hat disc
#: (16 columns: 0.31).  The thesis model's arrays fit in one block (its results are those of
#: one product); the 275 370-DOF hat disc's 528 modal-force columns would take 3 x 1.2 GB at once.
BLOCK_BYTES = 128 * 2**20
SOLVE_BLOCK = 64


def _sparse_modal_loads(coupling, Phi):
    """``[K_1 Phi | K_2 Phi | ...]`` as csr, formed on the rows each ``K_j`` has (the interface's).

    The entries of the dense products, without their all-zero rows (n x 528 dense on the 250 k
    brake: 1.3 GB for some 10^4 nonzero rows).
    """
    n, blocks = Phi.shape[0], []
    for Kj in coupling:
        Kj = sp.csr_matrix(Kj)
        rows = np.flatnonzero(np.diff(Kj.indptr))
        D = sp.coo_matrix(np.asarray(Kj[rows] @ Phi))
        blocks.append(sp.csr_matrix((D.data, (rows[D.row], D.col)), shape=(n, Phi.shape[1])))
    return sp.hstack(blocks, format="csr")


def _column_blocks(n_rows, cols):
    """``cols`` (an index array or a count) in consecutive pieces of at most BLOCK_BYTES of rows."""
    cols = np.arange(cols) if np.ndim(cols) == 0 else np.asarray(cols)
    per = max(SOLVE_BLOCK, BLOCK_BYTES // max(8 * int(n_rows), 1))
    return [cols[i:i + per] for i in range(0, cols.size, per)]

#: What the reference stiffness of a projection basis is (in the message when it is not symmetric).
_SYM_WHAT = " (the reference stiffness without the friction part)"


@dataclasses.dataclass
class ModalBasis:
    """Real, M-orthonormal projection basis ``Phi = [modes | interface vectors]``.

    Attributes
    ----------
    Phi : (n, m) ndarray
        Basis vectors; the first ``n_modes`` columns are real modes of the
        symmetric reference stiffness, the remaining ``n_static`` are the
        interface residual-flexibility vectors, M-orthonormalised.
    omega : (n_modes,) ndarray
        Natural frequencies (rad/s) of the reference modes.
    n_modes, n_static : int
    cutoff_hz : float
        Highest reference-mode frequency kept.
    Mr : (m, m) ndarray
        ``Phi^T M Phi`` (identity to round-off).
    M : matrix
        The mass matrix the basis was built with (``project`` reuses ``Mr``
        when it is given this same object).
    """

    Phi: np.ndarray
    omega: np.ndarray
    n_modes: int
    n_static: int
    cutoff_hz: float
    Mr: np.ndarray
    M: Any = dataclasses.field(default=None, repr=False, compare=False)

    def __repr__(self):
        return (f"ModalBasis(n_dof={self.n_dof}, size={self.size}, n_modes={self.n_modes}, "
                f"n_static={self.n_static}, cutoff_hz={self.cutoff_hz:.6g})")

    @property
    def size(self) -> int:
        return self.Phi.shape[1]

    @property
    def n_dof(self) -> int:
        return self.Phi.shape[0]

    def reduce(self, A):
        """Dense ``Phi^T A Phi`` (``None`` stays ``None``).

        A sparse ``A`` acting on few DOFs (an interface operator) is reduced on its
        nonzero rows only: ``Phi[r]^T (A[r] Phi)``, the same matrix at a fraction of
        the cost of the ``n x m x m`` product.
        """
        if A is None:
            return None
        if sp.issparse(A):
            A = sp.csr_matrix(A)
            rows = np.flatnonzero(np.diff(A.indptr))
            if rows.size < 0.5 * A.shape[0]:
                return self.Phi[rows].T @ np.asarray(A[rows] @ self.Phi)
        return self.Phi.T @ np.asarray(A @ self.Phi)

    def expand(self, Y):
        """Full-DOF vectors ``Phi Y``."""
        return self.Phi @ Y

    def reduce_family(self, family: "LinearFamily") -> "LinearFamily":
        """The reduced family ``Phi^T K(p) Phi`` (each term projected once)."""
        Mr = self.Mr if (family.M is self.M or family.M is None) else self.reduce(family.M)
        return LinearFamily(self.reduce(family.K0), self.reduce(family.K1), Mr,
                            self.reduce(family.C), family.check)


def normal_modes(K, M, cutoff_hz, n_modes=None, dense_max=800):
    """Lowest real modes of symmetric ``(K, M)``: all below ``cutoff_hz`` or the first ``n_modes``.

    Dense LAPACK for ``n <= dense_max`` (or dense matrices), otherwise
    shift-invert Lanczos on one factorisation of ``K - shift M`` (a small
    negative shift), the number of vectors grown until the cut-off is passed.

    Parameters
    ----------
    K, M : (n, n) symmetric arrays or sparse matrices
        Reference stiffness and mass.
    cutoff_hz : float
        Keep the modes up to this frequency (Hz); ignored with ``n_modes``.
    n_modes : int, optional
        Keep the lowest ``n_modes`` instead.
    dense_max : int
        Largest ``n`` solved densely.

    Returns
    -------
    lam : (m,) ndarray
        Eigenvalues ``omega^2`` (rad^2/s^2), ascending.
    Phi : (n, m) ndarray
        Mass-normalised mode shapes.

    Examples
    --------
    >>> lam, Phi = normal_modes(np.diag([4.0, 1.0, 9.0]), np.eye(3), cutoff_hz=0.4)
    >>> lam.tolist()
    [1.0, 4.0]
    """
    n = K.shape[0]
    lam_cut = (TWO_PI * cutoff_hz) ** 2
    if n <= dense_max or not (sp.issparse(K) or sp.issparse(M)):
        lam, Phi = sla.eigh(as_dense(K), as_dense(M))
    else:
        Ks, Ms = sp.csc_matrix(K), sp.csc_matrix(M)
        # one symmetric-mode factorisation of K - shift M, reused as k grows
        shift = ShiftInvert(Ks, Ms, -(TWO_PI * max(cutoff_hz, 1.0) * 1e-3) ** 2)
        k = n_modes if n_modes else 40
        while True:
            k = int(min(k, n - 2))
            lam, Phi = spla.eigsh(Ks, k=k, M=Ms, sigma=shift.sigma, which="LM", OPinv=shift.op,
                                  v0=start_vector(n))
            order = np.argsort(lam)
            lam, Phi = lam[order], Phi[:, order]
            if n_modes or lam[-1] > lam_cut or k >= n - 2:
                break
            # extrapolate the count as if it grew like lam (2-D); repeat if short
            ratio = lam_cut / max(lam[-1], 1e-300)
            k = int(1.15 * k * max(ratio, 1.2)) + 10
    if n_modes:
        lam, Phi = lam[:n_modes], Phi[:, :n_modes]
    else:
        keep = lam <= lam_cut
        lam, Phi = lam[keep], Phi[:, keep]
    return lam, Phi


def interface_loads(n_dof, interface_dofs=None, pairs=None):
    """Load patterns for the interface enrichment, as a dense (n_dof, p) array.

    ``interface_dofs``: one unit load per listed DOF.  ``pairs`` ((n_pairs, 4)
    global DOFs disc-y, disc-z, pad-y, pad-z): two self-equilibrated patterns
    per pair, ``e_z1 - e_z2`` (normal spring force) and ``e_y1 - e_y2``
    (friction force) -- the interface element's forces lie exactly in their
    span (see :mod:`squeal.fe.elements.interface`), so they are all that is
    needed, with half the vectors of unit loads on the four DOFs.  ``-1``
    entries (absent DOFs) are skipped; empty patterns are dropped.
    """
    cols = []
    if interface_dofs is not None:
        d = np.unique(np.asarray(interface_dofs, dtype=int).ravel())
        if d.size and (d.min() < 0 or d.max() >= n_dof):
            raise ValueError(f"interface_dofs must lie in [0, {n_dof})")
        E = np.zeros((n_dof, d.size))
        E[d, np.arange(d.size)] = 1.0
        cols.append(E)
    if pairs is not None:
        P = np.asarray(pairs, dtype=int).reshape(-1, 4)
        if P.size and (P.min() < -1 or P.max() >= n_dof):
            raise ValueError(f"pairs must lie in [0, {n_dof}) or be -1 (absent DOF)")
        m = P.shape[0]
        E = np.zeros((n_dof, 2 * m))
        j = np.arange(m)
        for col, dof, sign in ((2 * j, P[:, 1], 1.0), (2 * j, P[:, 3], -1.0),
                               (2 * j + 1, P[:, 0], 1.0), (2 * j + 1, P[:, 2], -1.0)):
            ok = dof >= 0
            np.add.at(E, (dof[ok], col[ok]), sign)
        cols.append(E[:, np.abs(E).sum(axis=0) > 0])
    if not cols:
        return np.zeros((n_dof, 0))
    return np.hstack(cols)


def modal_loads(coupling, lam, Phi, enrich_hz, n):
    """Interface forces ``K_c phi_j`` of the modes below ``enrich_hz``, for each ``K_c`` in ``coupling``.

    The load patterns of the modal enrichment of :func:`build_basis` (the
    first-order correction of those modes under the coupling).

    Parameters
    ----------
    coupling : sequence of (n, n) matrices or None
        The coupling directions (e.g. the normal and friction parts at unit K_c and mu).
    lam : (m,) ndarray
        Eigenvalues ``omega^2`` of the modes ``Phi``.
    Phi : (n, m) ndarray
        Mode shapes.
    enrich_hz : float
        Modes up to this frequency (Hz) generate loads.
    n : int
        Number of DOFs.

    Returns
    -------
    (n, p) ndarray
        One column per coupling matrix and mode (none without ``coupling``).

    Raises
    ------
    ValueError
        A coupling matrix that is not ``(n, n)``.

    Examples
    --------
    >>> modal_loads([np.eye(2)], np.array([1.0, 1e12]), np.eye(2), 1.0, 2).tolist()
    [[1.0], [0.0]]
    """
    if not coupling:
        return np.zeros((n, 0))
    sel = Phi[:, lam <= (TWO_PI * enrich_hz) ** 2]
    out = []
    for Kc in coupling:
        checks.square_matrix("coupling matrix", Kc, n)
        out.append(np.asarray(Kc @ sel))
    return np.hstack(out)


_SINGULAR = ("reference stiffness is singular: give static_shift_hz > 0 (e.g. 1% of fmax) "
             "for the interface vectors")


def _blocks(K, M):
    """DOF sets of the uncoupled blocks of (K, M) (connected components of their graph)."""
    G = (abs(sp.csr_matrix(K)) + abs(sp.csr_matrix(M))).tocsr()
    nb, lab = connected_components(G, directed=False)
    order = np.argsort(lab, kind="stable")
    return np.split(order, np.cumsum(np.bincount(lab, minlength=nb))[:-1])


def _block_solve(X, lu, dofs, Ls):
    """``X[dofs, c] = lu^-1 L[dofs, c]`` for the columns c of sparse L loading ``dofs``."""
    Lb = Ls[dofs]
    cols = np.flatnonzero(np.diff(sp.csc_matrix(Lb).indptr))
    for c in _column_blocks(len(dofs), cols):
        Y = lu.solve(np.asarray(Lb[:, c].toarray(), dtype=float))
        if not np.all(np.isfinite(Y)):
            raise ValueError(_SINGULAR)
        X[np.ix_(dofs, c)] = Y


def _factor(K, M, a, order="auto"):
    try:
        return ShiftInvert(K, M, a, order)
    except RuntimeError as e:
        raise ValueError(_SINGULAR) from e


def static_vectors(K, M, L, shift_hz):
    r"""``X = (K - a M)^-1 L`` for load patterns L, ``a = -(2pi shift_hz)^2``.

    Sparse (K, M): each uncoupled block of the matrices (e.g. the components of
    a substructured model) is factorised on its own, in SuperLU's symmetric mode
    with the minimum-degree ordering of ``A + A^T``, or METIS nested dissection from
    10 000 DOF (:class:`squeal.solve.modal.ShiftInvert`, :mod:`squeal.solve.modal.ordering`;
    several times less fill than the default column ordering on shell and brick
    meshes), and solved only for the load columns that touch it.
    """
    a = -(TWO_PI * shift_hz) ** 2
    if sp.issparse(K) or sp.issparse(M):
        Ks, Ms = sp.csr_matrix(K), sp.csr_matrix(M)
        Ls = sp.csr_matrix(L)
        X = np.zeros(Ls.shape)
        for dofs in _blocks(Ks, Ms):
            if Ls[dofs].nnz:
                Kb, Mb = Ks[dofs][:, dofs].tocsc(), Ms[dofs][:, dofs].tocsc()
                _block_solve(X, _factor(Kb, Mb, a).lu, dofs, Ls)
    else:
        try:
            X = sla.solve(as_dense(K) - a * as_dense(M), L, assume_a="sym")
        except sla.LinAlgError as e:
            raise ValueError(_SINGULAR) from e
    if not np.all(np.isfinite(X)):
        raise ValueError(_SINGULAR)
    return X, a


def assemble_basis(M, lam, Phi, X, L, a, n_static, rank_tol, cutoff_hz, *, static_tol=None,
                   overwrite_x=False):
    r"""``[Phi | R]``: modes and M-orthonormal residual attachment modes (see :func:`build_basis`).

    Residual attachment modes ``X_r = X - Phi (Lam - a)^{-1} Phi^T L``; the interface
    residual flexibility ``G = L^T X_r`` (p x p, symmetric) is diagonalised,
    ``G = Q W Q^T``, and only the directions with ``w_i >= static_tol^2 w_1`` are kept:
    for ``a = 0``, ``G = X_r^T K X_r``, so ``sqrt(w_i)`` are the singular values of the
    residual vectors in the strain-energy norm, and ``static_tol`` truncates them relative
    to the largest (the compression of the interface vectors; ``None``: ``sqrt(rank_tol)``,
    i.e. only numerically dependent directions dropped).  ``n_static`` caps the count.
    ``rank_tol`` also drops dependent directions of the M-orthonormalisation.
    ``overwrite_x``: ``X_r`` is formed in ``X`` itself (a caller that has no further use
    for ``X``: one dense n x p array less).
    """
    if X is not None and X.shape[1] and n_static != 0:
        Ls = sp.csc_matrix(L)
        # residual attachment modes G_res L = X - Phi (Lam - a)^-1 Phi^T L
        PhiL = np.asarray((Ls.T @ Phi).T)
        D = PhiL / (lam - a)[:, None]
        Xr = X if overwrite_x else X.copy()       # formed in column blocks (memory)
        for c in _column_blocks(X.shape[0], X.shape[1]):
            Xr[:, c] -= Phi @ D[:, c]
        G = np.asarray(Ls.T @ Xr)
        G = 0.5 * (G + G.T)  # residual flexibility seen by the loads (p x p)
        w, Q = np.linalg.eigh(G)
        order = np.argsort(w)[::-1]
        w, Q = w[order], Q[:, order]
        tol_w = rank_tol if static_tol is None else max(static_tol ** 2, rank_tol)
        good = w > tol_w * max(w[0], 1e-300)
        Q = Q[:, good]
        if n_static is not None:
            Q = Q[:, :n_static]
        R = Xr @ Q
        del Xr
        # M-orthogonalise against the modes (X_r is so analytically; once more after
        # the normalisation) and among themselves; M R is carried along, not recomputed
        MPhi = np.asarray(M @ Phi)
        MR = np.asarray(M @ R)
        C = Phi.T @ MR
        R -= Phi @ C
        MR -= MPhi @ C
        G2 = R.T @ MR
        G2 = 0.5 * (G2 + G2.T)
        w2, Q2 = np.linalg.eigh(G2)
        good = w2 > rank_tol * max(w2.max() if w2.size else 0.0, 1e-300)
        T = Q2[:, good] / np.sqrt(w2[good])
        R, MR = R @ T, MR @ T
        C = Phi.T @ MR
        R -= Phi @ C
        MR -= MPhi @ C
    else:
        MPhi = np.asarray(M @ Phi)
        R, MR = np.zeros((Phi.shape[0], 0)), np.zeros((Phi.shape[0], 0))
    B = np.hstack([Phi, R])
    PMP, PMR, RMR = Phi.T @ MPhi, Phi.T @ MR, R.T @ MR
    Mr = np.block([[PMP, PMR], [PMR.T, RMR]])
    Mr = 0.5 * (Mr + Mr.T)
    omega = np.sqrt(np.maximum(lam, 0.0))
    return ModalBasis(B, omega, Phi.shape[1], R.shape[1], cutoff_hz, Mr, M)


def component_basis(K, M, cutoff_hz, L, *, components=None, static_shift_hz=0.0,
                    static_tol=None, rank_tol=1e-10, k_max=None, coupling=None,
                    interface="pairs"):
    r"""Component modes + interface vectors, one factorisation per component.

    For a structure whose ``K`` and ``M`` are block-diagonal over ``components``
    (index arrays; default: the connected blocks of the matrices), each
    component ``c`` is factorised once at the static shift,
    ``K_c - a M_c = L D U`` (SuperLU symmetric mode, minimum degree on
    ``A + A^T`` or nested dissection from 10 000 DOF, one ordering for every shift;
    ``a = -(2 pi static_shift_hz)^2``), and that one factorisation
    serves three purposes: the Sturm count at the bottom of the band, the
    shift-invert Lanczos solve of the component's modes
    ``(K_c - omega^2 M_c) phi = 0`` up to ``cutoff_hz``
    (:func:`squeal.solve.modal.band_pairs`; one more factorisation at the top of
    the band, made first and dropped once read, gives its count), and the static
    solves ``(K_c - a M_c)^{-1} L_c`` of the load columns that touch the component
    (in column blocks of at most :data:`BLOCK_BYTES`).  The modes get a
    Rayleigh-Ritz step per component (M-orthonormal).

    Interface vectors: the residual attachment modes of :func:`assemble_basis` for

    * ``interface='pairs'``: the load patterns ``L`` (one or two per contact pair;
      every force the interface can apply);
    * ``interface='modal'``: the modal interface forces ``K_j phi_i`` of every
      matrix ``K_j`` in ``coupling`` (e.g. the normal and friction parts at unit
      K_c and mu) and every mode ``phi_i`` of the basis -- the first-order
      correction of each mode under the coupling, ``len(coupling) x n_modes``
      vectors whatever the size of the interface;
    * ``interface='auto'``: ``'modal'`` if that gives fewer load vectors than ``L``
      has columns (a refined interface), else ``'pairs'``.

    The span of the interface vectors is then compressed: directions whose
    strain-energy singular value is below ``static_tol`` times the largest are
    dropped (``None``: only dependent directions, ``rank_tol``).

    Parameters
    ----------
    K, M : sparse (n, n)
        Symmetric reference stiffness (block-diagonal over the components) and mass.
    cutoff_hz : float
        Modes up to this frequency are kept.
    L : (n, p) array or sparse matrix
        Interface load patterns (:func:`interface_loads`).
    components : sequence of int arrays, optional
        DOFs of each component (they must not couple through ``K`` or ``M``).
    static_shift_hz : float
        ``a = -(2 pi f)^2`` (0: static correction; > 0 for singular components).
    static_tol : float or None
        Relative singular-value tolerance of the interface-vector compression.
    rank_tol : float
        Relative threshold for dependent directions.
    k_max : int, optional
        Eigenpairs per Lanczos solve (larger bands are bisected; ``None``: 120 per ARPACK
        solve, 400 per block-Lanczos solve of a component of 10 000 DOFs or more,
        :data:`squeal.solve.modal.band.BLOCK_K_MAX`).
    coupling : sequence of (n, n) sparse matrices, optional
        Needed for ``interface='modal'`` / ``'auto'``.
    interface : {'pairs', 'modal', 'auto'}

    Returns
    -------
    ModalBasis
    """
    n = checks.square_matrix("K", K)
    checks.square_matrix("M", M, n)
    checks.real("cutoff_hz", cutoff_hz, 0.0, unit="Hz", lo_open=True)
    checks.real("static_shift_hz", static_shift_hz, 0.0, unit="Hz")
    if static_tol is not None:
        checks.real("static_tol", static_tol, 0.0, 1.0, hi_open=True)
    checks.choice("interface", interface, ("pairs", "modal", "auto"))
    if interface != "pairs" and not coupling:
        raise ValueError(f"interface={interface!r} needs coupling=[K_normal, K_friction, ...]")
    Ks, Ms = sp.csr_matrix(K), sp.csr_matrix(M)
    Ls = sp.csr_matrix(L)
    if Ls.shape[0] != n:
        raise ValueError(f"L must have {n} rows like K, got {Ls.shape[0]}")
    comps = _blocks(Ks, Ms) if components is None else [np.asarray(c, np.int64)
                                                        for c in components]
    a = -(TWO_PI * static_shift_hz) ** 2
    lam_hi = (TWO_PI * cutoff_hz) ** 2
    parts, lus = [], []            # (dofs, lam, V) of each component, V on its own DOFs
    for dofs in comps:
        Kc, Mc = Ks[dofs][:, dofs].tocsc(), Ms[dofs][:, dofs].tocsc()
        # the band top first, for its Sturm count only (released before the static shift's
        # factorisation is made: one large factorisation alive at a time), both in one ordering
        order = fill_reducing_order(Kc)
        edges = {lam_hi: _factor(Kc, Mc, lam_hi, order).release()} if lam_hi > a else {}
        edges[a] = _factor(Kc, Mc, a, order)
        if edges[a].count not in (None, 0):
            raise ValueError(_SINGULAR.replace("singular", "indefinite at the static shift"))
        lam, V, _ = band_pairs(Kc, Mc, a, lam_hi, k_max=k_max, edges=edges)
        if lam.size:
            parts.append((dofs, *rayleigh_ritz(Kc, Mc, V)))
        lus.append(edges[a].lu)
        del edges, V
    # the modes in ascending order, each component's written once into its rows and columns
    # (no full-height copy per component: 0.65 GB each on the 250 k brake)
    lam = np.concatenate([p[1] for p in parts]) if parts else np.zeros(0)
    order = np.argsort(lam, kind="stable")
    where = np.empty(lam.size, np.int64)
    where[order] = np.arange(lam.size)
    Phi, start = np.zeros((n, lam.size)), 0
    for dofs, lam_c, V in parts:
        Phi[np.ix_(dofs, where[start:start + lam_c.size])] = V
        start += lam_c.size
    lam = lam[order]
    del parts
    if interface == "auto":
        interface = "modal" if len(coupling) * lam.size < Ls.shape[1] else "pairs"
    if interface == "modal":
        Ls = _sparse_modal_loads(coupling, Phi)
    X = np.zeros(Ls.shape)
    for dofs, lu in zip(comps, lus):
        if Ls.shape[1]:
            _block_solve(X, lu, dofs, Ls)
    del lus
    return assemble_basis(Ms, lam, Phi, X if Ls.shape[1] else None, Ls, a, None, rank_tol,
                          cutoff_hz, static_tol=static_tol, overwrite_x=True)


def build_basis(K_sym, M, fmax_hz, interface_dofs=None, *, pairs=None, coupling=None,
                enrich_factor=1.0, n_modes=None, cutoff_factor=2.0, n_static=None,
                static_shift_hz=0.0, rank_tol=1e-10, dense_max=800):
    r"""Projection basis for CEA: reference modes + interface residual-flexibility vectors.

    The basis is computed once from a *symmetric* reference stiffness
    ``K_sym`` (e.g. the structure without the interface, or with its normal
    springs at a reference ``Kc``) and reused for every point of a ``Kc`` or
    ``mu`` sweep.

    1. Real modes ``(K_sym - omega^2 M) phi = 0`` up to
       ``cutoff_factor * fmax_hz`` (or the lowest ``n_modes``), ``phi^T M phi = 1``.
    2. Residual attachment modes for the interface load patterns ``L``:
       unit loads on ``interface_dofs`` and/or the two force patterns of each
       pair in ``pairs`` (:func:`interface_loads`; together they span every
       force the interface elements can apply), and/or the *modal interface
       forces* ``K_c phi_j`` of each matrix ``K_c`` in ``coupling`` (e.g. the
       unit normal and friction parts) for the modes up to
       ``enrich_factor * fmax_hz`` (the first-order correction of those modes
       under the coupling; far fewer vectors than one per pair):
       ``G_res L = [(K_sym - a M)^{-1} - Phi (Lam - a)^{-1} Phi^T] L`` with
       ``a = -(2 pi static_shift_hz)^2`` (``a = 0``: static correction).
    3. These are ranked by the eigenvalues of the interface residual
       flexibility ``L^T G_res L`` (largest first; ``n_static`` keeps the first
       ones, ``None`` keeps all above ``rank_tol``), M-orthonormalised against
       the modes and each other.

    Parameters
    ----------
    K_sym, M : (n, n) symmetric arrays or sparse matrices
    fmax_hz : float
        Top of the band of interest (Hz).
    interface_dofs : array_like of int, optional
        DOFs loaded by the interface (one unit load each).
    pairs : (n_pairs, 4) array_like of int, optional
        Interface pairs (disc-y, disc-z, pad-y, pad-z): two patterns per pair.
        Preferred over ``interface_dofs`` (same span for the element forces,
        half the vectors).
    coupling : sequence of (n, n) matrices, optional
        Directions of the parameter family (e.g. ``[K_normal, K_friction]`` at
        unit ``Kc`` and ``mu``): enrich with ``G_res K_c phi_j``.
    enrich_factor : float
        Modes up to ``enrich_factor * fmax_hz`` generate the ``coupling`` loads.
    n_modes : int, optional
        Number of modes (overrides ``cutoff_factor``).
    cutoff_factor : float
        Modes up to ``cutoff_factor * fmax_hz`` are kept.
    n_static : int, optional
        Number of interface vectors to keep (``None``: all independent ones).
    static_shift_hz : float
        Use ``K_sym + (2 pi f)^2 M`` for the attachment modes (needed if
        ``K_sym`` is singular, e.g. free components).
    rank_tol : float
        Relative threshold for dropping dependent vectors.

    Returns
    -------
    ModalBasis
    """
    n = checks.square_matrix("K_sym", K_sym)
    checks.square_matrix("M", M, n)
    checks.real("fmax_hz", fmax_hz, 0.0, unit="Hz", lo_open=True)
    checks.real("cutoff_factor", cutoff_factor, 1.0)
    if n_modes is not None:
        checks.integer("n_modes", n_modes, 1, n)
    if n_static is not None:
        checks.integer("n_static", n_static, 0)
    checks.symmetric_matrix("K_sym", K_sym, what=_SYM_WHAT)
    cutoff_hz = cutoff_factor * fmax_hz
    lam, Phi = normal_modes(K_sym, M, cutoff_hz, n_modes, dense_max)
    L = np.hstack([interface_loads(n, interface_dofs, pairs),
                   modal_loads(coupling, lam, Phi, enrich_factor * fmax_hz, n)])
    X, a = (None, 0.0)
    if L.shape[1] and n_static != 0:
        X, a = static_vectors(K_sym, M, L, static_shift_hz)
    Mfull = M if sp.issparse(M) else np.asarray(M)
    if n_modes is not None:
        cutoff_hz = float(np.sqrt(max(lam[-1], 0.0)) / TWO_PI)
    return assemble_basis(Mfull, lam, Phi, X, L, a, n_static, rank_tol, cutoff_hz)


def project(basis: ModalBasis, K, M=None, C=None):
    """Reduced matrices ``(Phi^T K Phi, Phi^T M Phi, Phi^T C Phi)`` (dense).

    ``M=None`` (or the very matrix the basis was built with) uses ``basis.Mr``.
    """
    Kr = basis.reduce(K)
    Mr = basis.Mr if (M is None or M is basis.M) else basis.reduce(M)
    Cr = basis.reduce(C)
    return Kr, Mr, Cr


@dataclasses.dataclass(frozen=True)
class LinearFamily:
    """System family ``K(p) = K0 + p K1`` with fixed ``M`` (and ``C``).

    A ``Kc`` sweep is ``K0 = K_struct``, ``K1 = interface at unit Kc``; a ``mu``
    sweep is ``K0 = K_struct + normal part``, ``K1 = friction part at mu = 1``.
    Instances are picklable, so they work with a ``ProcessPoolExecutor``.
    Calling it returns ``(K, M)`` or ``(K, M, C)`` for :func:`sweep`.
    ``check`` (optional, picklable): ``check(p)`` validates a parameter value
    and returns it as a float (e.g. :func:`squeal.io.checks.quantity` of the
    contact stiffness); :func:`squeal.solve.sweeps.sweep` applies it to every
    value before solving any point.
    """

    K0: Any
    K1: Any
    M: Any
    C: Any = None
    check: Any = None

    def __call__(self, p):
        if self.check is not None:
            p = self.check(p)
        K = self.K0 + p * self.K1
        return (K, self.M) if self.C is None else (K, self.M, self.C)
