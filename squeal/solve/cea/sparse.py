"""Sparse shift-invert Arnoldi over a frequency band: shifts until the band is covered, duplicates merged."""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from scipy.sparse.csgraph import connected_components

from squeal.solve.cea.dense import roots_from_lambda
from squeal.solve.modal import TWO_PI, start_vector
from squeal.solve.modal.ordering import factorise, fill_reducing_order

__all__ = ["sparse_modes"]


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
    # large systems: (A - sigma B)^-1 through a nested-dissection factorisation (one ordering
    # for every shift, squeal.solve.modal.ordering); small ones: ARPACK's own SuperLU
    order = fill_reducing_order(A + B)

    def inverse(sigma):
        if order is None:
            return None
        lu = factorise(A - sigma * B, order, symmetric=False)
        dtype = complex if (complex_shift or np.iscomplexobj(A.data)) else float
        return spla.LinearOperator(A.shape, matvec=lu.solve, dtype=dtype)

    def solve_at(c):
        sigma = 1j * c if complex_shift else c
        mi, nc = maxiter, ncv
        for _ in range(4):
            try:
                vals, vecs = spla.eigs(A, k=nev, M=B, sigma=sigma, which="LM",
                                       ncv=nc, tol=tol, maxiter=mi, v0=start_vector(A.shape[0]),
                                       OPinv=inverse(sigma))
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


def sparse_modes(K, M, C, fmin_hz, fmax_hz, nev, ncv, tol, maxiter, max_shifts, margin):
    """Roots of ``(s^2 M + s C + K) v = 0`` with ``fmin_hz <= omega / 2 pi <= fmax_hz`` (sparse).

    Shift-invert Arnoldi (``scipy.sparse.linalg.eigs``) in the spectral variable
    ``lam = -s^2`` (undamped) or ``-j s`` (damped, first-order form), shifts placed
    until the disks of converged eigenvalues cover the band (widened by ``margin``);
    eigenvalues found by several shifts are merged with their multiplicities kept.

    Parameters
    ----------
    K, M : (n, n) sparse matrices
        Stiffness (may be unsymmetric) and mass.
    C : (n, n) sparse matrix or None
        Viscous damping.
    fmin_hz, fmax_hz : float
        The band (Hz).
    nev, ncv, tol, maxiter, max_shifts
        ARPACK controls (as :func:`squeal.solve.cea.complex_modes`).
    margin : float
        Relative widening of the band.

    Returns
    -------
    s : complex ndarray
        Roots with ``omega >= 0`` (unsorted, not yet cut to the band).
    V : complex ndarray
        Their eigenvectors.
    n_shifts : int
        Shift-invert solves used.

    Raises
    ------
    RuntimeError
        If ARPACK fails or the band is not covered after ``max_shifts`` shifts.
    """
    n = K.shape[0]
    wlo = TWO_PI * fmin_hz * (1.0 - margin)
    whi = TWO_PI * fmax_hz * (1.0 + margin)
    if C is None:
        Ks = sp.csc_matrix(K)
        Ms = sp.csc_matrix(M)
        solve_at = _sparse_solver(Ks, Ms, nev, ncv, tol, maxiter, complex_shift=False)
        lam, Phi, nsh = _cover_band(solve_at, wlo**2, whi**2, max_shifts)
        s, V = roots_from_lambda(lam, Phi)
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
