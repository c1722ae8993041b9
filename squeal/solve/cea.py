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
``complex_modes``            eigenpairs in a frequency band (dense LAPACK, sparse
                             shift-invert, or projection on a real basis)
``instability_threshold``, ``to_ansys``, ``to_sigma_f``  conventions

``match_modes``, ``convergence_study``  projected versus direct eigenvalues

The projection bases live in :mod:`squeal.solve.projection` (``build_basis``/``ModalBasis``,
``project``, ``LinearFamily``), the MAC and the mode tracker in :mod:`squeal.solve.tracking`,
the sweeps over any ``concurrent.futures`` executor in :mod:`squeal.solve.sweeps`.
"""

from __future__ import annotations

import time
import warnings

import numpy as np
import pandas as pd
import scipy.linalg as sla
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from scipy.optimize import linear_sum_assignment
from scipy.sparse.csgraph import connected_components

from squeal.io import checks
from squeal.solve.modal import TWO_PI, _check_square, _dense, start_vector
from squeal.solve.projection import (
    ModalBasis,
    _modal_loads,
    _normal_modes,
    _sym_check,
    assemble_basis,
    interface_loads,
    project,
    static_vectors,
)
from squeal.solve.threads import dense_blas_limit
from squeal.solve.tracking import mac_matrix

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


#: Default relative instability threshold: ``sigma > 1e-6 |s|`` is an instability.
#: Solver noise on ``mu = 0`` (symmetric) systems is below 1e-10 |s| (tests); the
#: weakest instability the thesis reports, ``7.5 + 8917j`` (§7.3.1), is 1.3e-4 |s|
#: if 7.5 is sigma and 8.4e-4 |s| if it is sigma/2pi.  1e-6 sits between the two
#: with two orders of magnitude of margin on each side.
DEFAULT_REL_TOL = 1e-6


# ----------------------------------------------------------------------------
# units and thresholds
# ----------------------------------------------------------------------------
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


# ----------------------------------------------------------------------------
# helpers
# ----------------------------------------------------------------------------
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


def _lam_to_s(lam, Phi):
    """Roots ``s = +/- j sqrt(lam)`` of ``(K + s^2 M) v = 0`` with omega >= 0.

    A real negative ``lam`` (divergence) gives two real roots, both kept.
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


def _select(s, V, fmin_hz, fmax_hz):
    f = s.imag / TWO_PI
    keep = (f >= fmin_hz) & (f <= (np.inf if fmax_hz is None else fmax_hz))
    s = s[keep]
    order = np.lexsort((s.real, s.imag))
    s = s[order]
    if V is not None:
        V = V[:, keep][:, order]
    return s, V


# ----------------------------------------------------------------------------
# dense solvers
# ----------------------------------------------------------------------------
def _dense_eig(K, M, C, vectors):
    """All roots of ``(s^2 M + s C + K) v = 0`` by LAPACK; returns (s, V) unfiltered.

    Small problems run on one BLAS thread (:func:`squeal.solve.threads.dense_blas_limit`).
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
            return _lam_to_s(lam, Phi)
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
        return _lam_to_s(lam, Phi)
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


# ----------------------------------------------------------------------------
# sparse shift-invert over a band
# ----------------------------------------------------------------------------
def _cover_band(solve_at, zlo, zhi, max_shifts):
    """Shift-invert solves until disks |z - c| < r cover the real segment [zlo, zhi].

    ``solve_at(c)`` returns (z, X) for the ``nev`` eigenvalues nearest c (in the
    spectral variable z), so every eigenvalue closer to c than the farthest
    one returned has been found.  Returns the de-duplicated (z, X, n_shifts).
    """
    covered = []  # (lo, hi)
    results = []  # (shift_id, z, X, dist)
    queue = [0.5 * (zlo + zhi)]
    n_shifts = 0
    while queue:
        c = queue.pop(0)
        if n_shifts >= max_shifts:
            raise RuntimeError(
                f"sparse CEA: band not covered after {max_shifts} shifts; raise "
                "max_shifts or nev (eigenvalues per shift)")
        z, X = solve_at(c)
        n_shifts += 1
        if z.size == 0:
            raise RuntimeError(f"sparse CEA: no eigenvalue converged at shift {c:.6g}")
        d = np.abs(z - c)
        r = d.max() * (1.0 - 1e-9)
        covered.append((c - r, c + r))
        results.append((n_shifts - 1, z, X, d))
        if not queue:
            gaps = _gaps(covered, zlo, zhi)
            queue = [0.5 * (a + b) for a, b in gaps]
    return _dedupe(results) + (n_shifts,)


def _gaps(covered, lo, hi):
    iv = sorted(covered)
    gaps = []
    cur = lo
    for a, b in iv:
        if a > cur:
            gaps.append((cur, min(a, hi)))
        cur = max(cur, b)
        if cur >= hi:
            break
    if cur < hi:
        gaps.append((cur, hi))
    return [(a, b) for a, b in gaps if b > a]


def _dedupe(results, rtol=1e-8):
    """Merge eigenvalues found by several shifts, keeping true multiplicities.

    Eigenvalues are clustered by value; in each cluster the shift that found
    the most members (ties: the nearest shift) supplies all of them, so a
    repeated eigenvalue (e.g. a disc doublet at mu = 0) keeps both vectors.
    """
    z = np.concatenate([r[1] for r in results])
    X = np.concatenate([r[2] for r in results], axis=1)
    sid = np.concatenate([np.full(r[1].size, r[0]) for r in results])
    dist = np.concatenate([r[3] for r in results])
    scale = np.max(np.abs(z)) if z.size else 1.0
    mag = np.maximum(np.abs(z), 1e-3 * scale)
    close = np.abs(z[:, None] - z[None, :]) <= rtol * np.maximum(mag[:, None], mag[None, :])
    _, comp = connected_components(sp.csr_matrix(close), directed=False)
    keep = []
    for c in np.unique(comp):
        members = np.flatnonzero(comp == c)
        best = None
        for s_ in np.unique(sid[members]):
            mm = members[sid[members] == s_]
            key = (-mm.size, dist[mm].mean())
            if best is None or key < best[0]:
                best = (key, mm)
        keep.extend(best[1].tolist())
    keep = np.array(keep, dtype=int)
    return z[keep], X[:, keep]


def _complete_conjugates(z, X, rtol=1e-10):
    """Add the missing member of split conjugate pairs (real matrices only).

    ARPACK may return one member of a complex pair at the edge of the set;
    for real ``K, M`` the other member is exactly ``(conj(z), conj(x))``.
    """
    cplx = np.abs(z.imag) > rtol * np.abs(z)
    add = []
    for i in np.flatnonzero(cplx):
        if not np.any(np.abs(z - np.conj(z[i])) <= rtol * abs(z[i])):
            add.append(i)
    if add:
        z = np.concatenate([z, np.conj(z[add])])
        X = np.concatenate([X, np.conj(X[:, add])], axis=1)
    return z, X


def _sparse_solver(A, B, nev, ncv, tol, maxiter, complex_shift):
    n = A.shape[0]
    nev = int(min(nev, n - 2))
    ncv = int(min(n - 1, ncv if ncv else max(2 * nev + 1, 20)))
    real = not complex_shift and not np.iscomplexobj(A.data)

    def solve_at(c):
        sigma = 1j * c if complex_shift else c
        mi, nc = maxiter, ncv
        for _ in range(4):
            try:
                vals, vecs = spla.eigs(A, k=nev, M=B, sigma=sigma, which="LM",
                                       ncv=nc, tol=tol, maxiter=mi, v0=start_vector(A.shape[0]))
                break
            except spla.ArpackNoConvergence:
                mi = 10 * max(n, 1000) if mi is None else 4 * mi
                nc = int(min(n - 1, 2 * nc))
            except RuntimeError:  # exactly singular at the shift: nudge it
                sigma = sigma * (1 + 1e-7) + 1e-7
        else:
            raise RuntimeError(f"sparse CEA: ARPACK failed at shift {c:.6g}; try other "
                               "nev/ncv/maxiter")
        z = -1j * vals if complex_shift else vals
        if real:
            z, vecs = _complete_conjugates(z, vecs)
        return z, vecs

    return solve_at


def _sparse_modes(K, M, C, fmin_hz, fmax_hz, nev, ncv, tol, maxiter, max_shifts, margin):
    n = K.shape[0]
    wlo = TWO_PI * fmin_hz * (1.0 - margin)
    whi = TWO_PI * fmax_hz * (1.0 + margin)
    if C is None:
        Ks = sp.csc_matrix(K)
        Ms = sp.csc_matrix(M)
        solve_at = _sparse_solver(Ks, Ms, nev, ncv, tol, maxiter, complex_shift=False)
        lam, Phi, nsh = _cover_band(solve_at, wlo**2, whi**2, max_shifts)
        s, V = _lam_to_s(lam, Phi)
    else:
        Z = sp.csc_matrix((n, n))
        I = sp.identity(n, format="csc")
        A = sp.bmat([[Z, I], [-sp.csc_matrix(K), -sp.csc_matrix(C)]], format="csc")
        B = sp.bmat([[I, None], [None, sp.csc_matrix(M)]], format="csc")
        solve_at = _sparse_solver(A.astype(complex), B.astype(complex), nev, ncv, tol,
                                  maxiter, complex_shift=True)
        z, X, nsh = _cover_band(solve_at, wlo, whi, max_shifts)
        s = 1j * z
        V = X[:n]
        keep = s.imag >= -1e-12 * np.abs(s)
        s, V = s[keep], V[:, keep]
    return s, V, nsh


# ----------------------------------------------------------------------------
# public solver
# ----------------------------------------------------------------------------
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
    n = _check_square("K", K)
    _check_square("M", M, n)
    _check_square("C", C, n)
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
        s, Y = _dense_eig(Kr, Mr, Cr, vectors)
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
            s, V = _dense_eig(_dense(K), _dense(M), _dense(C), vectors)
            info.update(solver="dense")
        else:
            s, V, nsh = _sparse_modes(K, M, C, fmin_hz, fmax_hz, nev, ncv, tol,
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


# ----------------------------------------------------------------------------
# convergence of the projection
# ----------------------------------------------------------------------------
def match_modes(s_ref, s, V_ref=None, V=None, mac_weight=0.0):
    """Pair eigenvalues of two solutions (Hungarian on ``|s_i - s_j|/|s_i|``).

    Optionally adds ``mac_weight * (1 - MAC)``.  Returns index arrays
    ``(i_ref, j)`` of matched pairs.

    Examples
    --------
    >>> import numpy as np
    >>> i, j = match_modes(np.array([1.0 + 10j, 2.0 + 20j]), np.array([2.1 + 20j, 1.1 + 10j]))
    >>> j.tolist()
    [1, 0]
    """
    s_ref = np.asarray(s_ref)
    s = np.asarray(s)
    if s_ref.size == 0 or s.size == 0:
        return np.zeros(0, int), np.zeros(0, int)
    cost = np.abs(s_ref[:, None] - s[None, :]) / np.maximum(np.abs(s_ref[:, None]), 1e-300)
    if mac_weight and V_ref is not None and V is not None:
        cost = cost + mac_weight * (1.0 - mac_matrix(V_ref, V))
    return linear_sum_assignment(cost)


def convergence_study(K, M, C, fmin_hz, fmax_hz, K_sym, interface_dofs=None, *,
                      pairs=None, coupling=None, enrich_factor=1.0,
                      cutoff_factors=(1.2, 1.5, 2.0, 3.0), n_static=(0, None),
                      static_shift_hz=0.0, reference=None, dense_max=800):
    """Projected-versus-direct eigenvalue error as the basis grows.

    For each ``cutoff_factor`` x ``n_static`` combination a basis is built as
    in :func:`build_basis` (the reference modes and static solves are computed
    once) and the projected eigenvalues in the band are matched to the direct
    ones (``reference=(s, V)``, or computed by :func:`complex_modes`).

    Returns
    -------
    pandas.DataFrame
        One row per basis: ``cutoff_factor, n_static_req (-1 = all), n_modes,
        n_static, size, n_ref, n_found, max_abs_ds, max_rel_ds, max_dsigma,
        max_df_hz`` (largest errors over the reference modes in the band;
        ``ds`` and ``dsigma`` in 1/s).
    """
    if reference is None:
        reference = complex_modes(K, M, C, fmin_hz, fmax_hz, vectors=False)
    s_ref = np.asarray(reference[0])
    n = _check_square("K", K)
    _sym_check("K_sym", K_sym)
    top = max(cutoff_factors) * fmax_hz
    lam_all, Phi_all = _normal_modes(K_sym, M, top, None, dense_max)
    L = np.hstack([interface_loads(n, interface_dofs, pairs),
                   _modal_loads(coupling, lam_all, Phi_all, enrich_factor * fmax_hz, n)])
    X, a = static_vectors(K_sym, M, L, static_shift_hz) if L.shape[1] else (None, 0.0)
    Mfull = M if sp.issparse(M) else np.asarray(M)
    rows = []
    wide = (max(0.0, fmin_hz * 0.9), fmax_hz * 1.1)
    for cf in cutoff_factors:
        keep = lam_all <= (TWO_PI * cf * fmax_hz) ** 2
        if enrich_factor > cf and coupling:
            warnings.warn("enrich_factor > cutoff_factor: modal loads use modes outside "
                          "the basis", RuntimeWarning, stacklevel=2)
        for ns in n_static:
            b = assemble_basis(Mfull, lam_all[keep], Phi_all[:, keep], X, L, a, ns,
                                1e-10, cf * fmax_hz)
            s, _ = complex_modes(K, M, C, wide[0], wide[1], method="projected", basis=b,
                                 vectors=False)
            i, j = match_modes(s_ref, s)
            ds = np.full(s_ref.size, np.inf + 0j)
            ds[i] = s[j] - s_ref[i]
            rows.append(dict(
                cutoff_factor=cf, n_static_req=-1 if ns is None else ns,
                n_modes=b.n_modes, n_static=b.n_static, size=b.size, n_ref=s_ref.size,
                n_found=int(np.sum(np.isfinite(ds))),
                max_abs_ds=float(np.max(np.abs(ds))) if ds.size else 0.0,
                max_rel_ds=float(np.max(np.abs(ds) / np.abs(s_ref))) if ds.size else 0.0,
                max_dsigma=float(np.max(np.abs(ds.real))) if ds.size else 0.0,
                max_df_hz=float(np.max(np.abs(ds.imag)) / TWO_PI) if ds.size else 0.0,
            ))
    return pd.DataFrame(rows)
