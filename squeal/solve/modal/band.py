r"""Eigenpairs of ``K phi = omega^2 M phi`` in a frequency band or the n lowest (thesis Ch 4).

Eigenproblem
    K phi = omega^2 M phi, K and M symmetric, K positive semi-definite, M
    positive semi-definite (the shell's drilling rotations carry no mass).
    :func:`solve_modes` returns every eigenvalue in a frequency band using
    sparse shift-invert Lanczos (``scipy.sparse.linalg.eigsh``).  The number
    of eigenvalues below a shift sigma is the number of negative pivots of the
    symmetric factorisation of K - sigma M (Sturm count, Sylvester's law of
    inertia); the band is bisected until each piece holds at most ``k_max``
    eigenvalues, each piece is solved with one shift at its centre and the
    result is checked against the count.  Where no inertia is available
    (off-diagonal pivoting) a certification scheme is used instead: a solve
    with shift sigma returning k eigenvalues certifies (sigma - r, sigma + r),
    r the distance to the farthest of them, and the uncovered rest is solved
    again.  The collected vectors get a final Rayleigh-Ritz step, so the modes
    are exactly M-orthonormal (phi^T M phi = I).  f = omega / 2 pi in Hz.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from squeal.solve.linalg import rayleigh_ritz
from squeal.solve.modal.lanczos import block_lanczos
from squeal.solve.modal.modes import TWO_PI, Modes, frequency_hz
from squeal.solve.modal.ordering import fill_reducing_order
from squeal.solve.modal.shift import ShiftInvert, dense_pairs, shift_scale, start_vector

__all__ = ["BLOCK_MIN_DOF", "K_MAX", "BLOCK_K_MAX", "solve_modes", "band_pairs"]

#: Components with at least this many DOFs are solved by block shift-invert Lanczos
#: (:func:`~squeal.solve.modal.lanczos.block_lanczos`); smaller ones (the thesis model's) by ARPACK as
#: before.  Lowered from 20 000 with the nested-dissection ordering (same threshold,
#: :data:`squeal.solve.modal.ordering.ND_MIN_DOF`): 2x faster on the 11 910-DOF hat disc.
BLOCK_MIN_DOF = 10_000
#: Eigenpairs per ARPACK solve (``k_max=None``): larger bands are bisected.
K_MAX = 120
#: Eigenpairs per block-Lanczos solve (``k_max=None``, components of ``BLOCK_MIN_DOF`` DOFs
#: or more).  Each bisection costs two more factorisations, which on a large component cost
#: more than the longer Lanczos run they save: on the 57 465-DOF hat disc (202 modes to
#: 33 kHz, nested-dissection factors) one run of 202 took 17.5 s with 2 factorisations, three
#: pieces of at most 120 took 19 s with 6 (14.5 s of factorisations); 25.5 s of CPU saved.
BLOCK_K_MAX = 400


def _k_max(k_max, n):
    if k_max is not None:
        return int(k_max)
    return BLOCK_K_MAX if n >= BLOCK_MIN_DOF else K_MAX


def _eigsh(K, M, shift, k, tol):
    return spla.eigsh(K, k=k, M=M, sigma=shift.sigma, which="LM", OPinv=shift.op, tol=tol,
                      v0=start_vector(K.shape[0]))


def solve_modes(K, M, band_hz=None, n_modes=None, *, sigma_hz=None, k_max=None,
                dense_below=200, tol=0.0):
    """Eigenpairs of K phi = omega^2 M phi in a frequency band or the n lowest.

    Parameters
    ----------
    K, M : sparse or dense (n, n)
        Symmetric stiffness (PSD) and mass (PSD) of the *constrained* system.
    band_hz : (f_lo, f_hi), optional
        Return every mode with f_lo <= f <= f_hi (Hz).  f_lo <= 0 includes
        rigid-body modes.
    n_modes : int, optional
        Instead of a band: the ``n_modes`` modes nearest ``sigma_hz``
        (default: the lowest).
    sigma_hz : float, optional
        Shift for ``n_modes`` (Hz).
    k_max : int, optional
        Largest number of eigenpairs requested per shift (``None``: :data:`K_MAX`, or
        :data:`BLOCK_K_MAX` for block Lanczos).
    dense_below : int
        Systems with fewer DOFs are solved densely.
    tol : float
        ARPACK tolerance (0 = machine precision).

    Returns
    -------
    Modes

    Notes
    -----
    For a band, the number of eigenvalues in it is first counted exactly with
    Sturm counts (inertia of K - sigma M at the band edges); the band is bisected
    until each part holds at most ``k_max`` eigenvalues, and each part is solved
    with one shift at its centre (its eigenvalues are the nearest to it) and
    checked against its count.  If the factorisation needed off-diagonal pivots
    (no inertia available), the certification scheme of the module docstring is
    used instead.
    """
    n = K.shape[0]
    if K.shape != M.shape or K.shape[0] != K.shape[1]:
        raise ValueError("K, M: must be square and of equal shape")
    if (band_hz is None) == (n_modes is None):
        raise ValueError("band_hz / n_modes: give exactly one of them")
    dense = n < dense_below
    Ks = K if sp.issparse(K) else sp.csr_matrix(np.asarray(K, float))
    Ms = M if sp.issparse(M) else sp.csr_matrix(np.asarray(M, float))
    Ks, Ms = Ks.tocsc(), Ms.tocsc()
    if n_modes is not None:
        if not 1 <= n_modes < n:
            raise ValueError(f"n_modes: must lie in [1, {n - 1}]")
        sig = (TWO_PI * sigma_hz) ** 2 if sigma_hz else -1e-3 * shift_scale(Ks, Ms)
        if dense:
            lam, V = dense_pairs(Ks, Ms, sig)
            order = np.argsort(np.abs(lam - sig))[:n_modes]
            lam, V = lam[order], V[:, order]
        else:
            lam, V = _eigsh(Ks, Ms, ShiftInvert(Ks, Ms, sig), n_modes, tol)
        lam, Phi = rayleigh_ritz(Ks, Ms, V)
        return Modes(frequency_hz(lam), lam, Phi, 1)

    f_lo, f_hi = map(float, band_hz)
    if not f_hi > f_lo:
        raise ValueError("band_hz: need f_lo < f_hi")
    lam_hi = (TWO_PI * f_hi) ** 2
    lam_lo = (TWO_PI * f_lo) ** 2 if f_lo > 0 else -1e-6 * lam_hi
    empty = Modes(np.zeros(0), np.zeros(0), np.zeros((n, 0)), 1)
    if dense:
        lam, V = dense_pairs(Ks, Ms, 0.5 * (lam_lo + lam_hi) * (1 + 1e-7))
        sel = (lam >= lam_lo) & (lam <= lam_hi)
        if not np.any(sel):
            return empty
        lam, Phi = rayleigh_ritz(Ks, Ms, V[:, sel])
        return Modes(frequency_hz(lam), lam, Phi, 1)

    lam, V, solves = band_pairs(Ks, Ms, lam_lo, lam_hi, k_max=k_max, tol=tol)
    if lam.size == 0:
        empty.n_solves = solves
        return empty
    lam, Phi = rayleigh_ritz(Ks, Ms, V)
    return Modes(frequency_hz(lam), lam, Phi, solves)


def band_pairs(Ks, Ms, lam_lo, lam_hi, *, k_max=None, tol=0.0, edges=None):
    """Raw eigenpairs ``lam_lo <= lam < lam_hi`` of sparse (K, M) (the band algorithm).

    The algorithm of :func:`solve_modes` (Sturm counts at the band edges,
    bisection to at most ``k_max`` per piece, one shift-invert Lanczos solve per
    piece), without the final Rayleigh-Ritz step.  ``edges`` maps shifts to
    factorisations (:class:`~squeal.solve.modal.shift.ShiftInvert`) already made -- e.g. the static shift of a
    projection basis -- and is filled with those made here, so a caller can reuse
    them.  A piece with no eigenvalue below its lower edge is solved with the
    lower edge's own factorisation as the shift (its ``cnt`` nearest eigenvalues
    are exactly those in the piece), so the lowest piece costs no extra
    factorisation; every other edge made here is kept for its count only
    (:meth:`~squeal.solve.modal.shift.ShiftInvert.release`).  Every factorisation uses one fill-reducing ordering, that of a given
    edge or else :func:`~squeal.solve.modal.ordering.fill_reducing_order` computed once
    (it depends on the pattern only).  ``k_max=None``: :data:`K_MAX` pairs per ARPACK
    solve, :data:`BLOCK_K_MAX` per block-Lanczos solve.  Returns ``(lam, V, n_solves)``,
    unsorted.
    """
    n = Ks.shape[0]
    k_max = _k_max(k_max, n)
    edges = {} if edges is None else edges
    order = next(iter(edges.values())).order if edges else fill_reducing_order(Ks)

    def edge(e):      # a new edge; only one with no eigenvalue below it can become a shift
        si = ShiftInvert(Ks, Ms, e, order)
        return si if si.count == 0 else si.release()

    for e in (lam_lo, lam_hi):
        if e not in edges:
            edges[e] = edge(e)
    found_l, found_v = [], []
    solves = 0
    queue = [(lam_lo, lam_hi)]
    fallback = []
    while queue:
        a, b = queue.pop()
        ca, cb = edges[a].count, edges[b].count
        if ca is None or cb is None:
            fallback.append((a, b))
            continue
        cnt = cb - ca
        if cnt == 0:
            continue
        if cnt > min(k_max, n - 2):
            mid = 0.5 * (a + b)
            edges[mid] = edge(mid)
            queue += [(a, mid), (mid, b)]
            continue
        shift = edges[a] if ca == 0 else ShiftInvert(Ks, Ms, 0.5 * (a + b) + 1e-7 * (b - a),
                                                     order)
        found = block_lanczos(Ks, Ms, shift, cnt, a, b) if n >= BLOCK_MIN_DOF else None
        lam, V = found if found is not None else _eigsh(Ks, Ms, shift, min(cnt + 2, n - 1), tol)
        solves += 1
        inside = (lam >= a) & (lam < b)
        if inside.sum() != cnt:
            fallback.append((a, b))
            continue
        found_l.append(lam[inside])
        found_v.append(V[:, inside])
    k = 16
    while fallback:            # interval certification without Sturm counts
        a, b = fallback.pop()
        shift = ShiftInvert(Ks, Ms, 0.5 * (a + b) + 1e-7 * (b - a), order)
        kk = int(min(max(k, 6), k_max, n - 1))
        lam, V = _eigsh(Ks, Ms, shift, kk, tol)
        solves += 1
        dist = np.abs(lam - shift.sigma)
        r = dist.max() * (1 - 1e-9)
        complete = kk >= n - 1
        inside = (lam >= a) & (lam < b) & ((dist < r) | complete)
        found_l.append(lam[inside])
        found_v.append(V[:, inside])
        if complete or r >= 0.5 * (b - a) + 1e-7 * (b - a):
            continue
        density = kk / (2 * r)
        for lo, hi in ((a, shift.sigma - r), (shift.sigma + r, b)):
            if hi > lo:
                fallback.append((lo, hi))
                k = int(np.ceil(1.3 * density * (hi - lo))) + 6
    if not found_l:
        return np.zeros(0), np.zeros((n, 0)), solves
    return np.concatenate(found_l), np.hstack(found_v), solves
