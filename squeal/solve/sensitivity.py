r"""Eigenvalue sensitivities of the friction-coupled (unsymmetric) eigenproblem.

The complex modes of :mod:`squeal.solve.cea` solve the quadratic eigenproblem
(thesis eq 3.29, with ``C = 0`` the thesis's eq 3.64)

.. math::  Q(s)\,\varphi = (s^2 M + s C + K)\,\varphi = 0,

right eigenvector :math:`\varphi`; the *left* eigenvector :math:`\psi` solves
:math:`\psi^H Q(s) = 0`.  ``K`` is unsymmetric (friction), so
:math:`\psi \ne \bar\varphi` in general.

Derivative of a simple eigenvalue
---------------------------------
Let ``K, M, C`` depend on a parameter ``p``.  Differentiating
:math:`Q(s(p), p)\,\varphi(p) = 0`,

.. math::  \big(K' + s' (2 s M + C) + s^2 M' + s C'\big)\varphi + Q(s)\,\varphi' = 0 .

Multiplying from the left by :math:`\psi^H` removes the unknown
:math:`\varphi'` (:math:`\psi^H Q(s) = 0`):

.. math::  \frac{ds}{dp} = -\,\frac{\psi^H (K' + s\,C' + s^2 M')\,\varphi}
                              {\psi^H (2 s M + C)\,\varphi},

undamped: :math:`ds/dp = -\psi^H (K' + s^2 M')\varphi \,/\, (2 s\,\psi^H M \varphi)`.
The growth-rate sensitivity is its real part, :math:`d\sigma/dp = \mathrm{Re}\,ds/dp`.
The denominator vanishes at a coalescence of two eigenvalues (an
exceptional point: :math:`\psi^H (2sM + C)\varphi = 0` for a defective
double eigenvalue); there :math:`s - s_c \propto \sqrt{p - p_c}` and the
derivative diverges as :math:`1/\sqrt{p - p_c}` (tested on the 2-DOF model).

Interface pairs (thesis §3.5.1)
    With the nodal contact stiffness :math:`k_i` of pair ``i``,
    :math:`\partial K/\partial k_i = n n^T + s_i \mu\, t\, n^T` on its DOFs
    (:mod:`squeal.fe.elements.interface`, ``n = e_z1 - e_z2``,
    ``t = e_y1 - e_y2``, ``s_i = +1`` outboard / ``-1`` inboard), so
    :math:`ds/dk_i` for every pair costs one small gather
    (:func:`interface_pair_derivatives`).

Contents
--------
``modes_with_left``            dense eigenpairs with left eigenvectors (small systems)
``left_eigenvectors``          left vectors of known eigenpairs by inverse iteration (any size)
``eigenvalue_derivative``      ds/dp from left and right vectors and the matrix derivatives
``interface_pair_derivatives`` ds/dk_i for every interface pair
``central_difference``         the finite-difference check (tracks the nearest eigenvalue)
"""

from __future__ import annotations

import numpy as np
import scipy.linalg as sla
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from squeal.fe.elements.interface import interface_stiffness
from squeal.io import checks
from squeal.solve.linalg import as_dense
from squeal.solve.threads import dense_blas_limit

__all__ = [
    "modes_with_left",
    "left_eigenvectors",
    "eigenvalue_derivative",
    "interface_pair_derivatives",
    "central_difference",
]


def _apply(A, X):
    return np.asarray(A @ X)


def modes_with_left(K, M, C=None, fmin_hz=0.0, fmax_hz=None):
    """Every eigenvalue (omega >= 0) with right and left eigenvectors, by dense LAPACK.

    Undamped: ``K phi = lam M phi`` and ``K^T w = lam M w`` (``lam = -s^2``,
    ``psi = conj(w)`` so that ``psi^H (K + s^2 M) = 0``), both from one
    ``scipy.linalg.eig(K, M, left=True)``.  Damped: the first-order pencil
    ``A x = s B x``, ``A = [[0, I], [-K, -C]]``, ``B = diag(I, M)``; its left
    vector is ``y = [y1; y2]`` with ``y2^H Q(s) = 0``, so ``psi = y2``.

    Parameters
    ----------
    K, M : (n, n) array or sparse matrix
    C : (n, n) array or sparse matrix, optional
    fmin_hz, fmax_hz : float
        Band of ``omega / 2 pi`` kept (Hz).

    Returns
    -------
    s : (m,) complex ndarray, sorted by omega
    Phi, Psi : (n, m) complex ndarrays (right and left eigenvectors)
    """
    n = checks.square_matrix("K", K)
    checks.square_matrix("M", M, n)
    checks.square_matrix("C", C, n)
    K, M = as_dense(K), as_dense(M)
    with dense_blas_limit(n):
        if C is None:
            lam, W, V = sla.eig(K, M, left=True, right=True)
            fin = np.isfinite(lam)
            lam, W, V = lam[fin], W[:, fin], V[:, fin]
            sq = np.sqrt(lam.astype(complex))
            s = np.concatenate([1j * sq, -1j * sq])
            Phi = np.hstack([V, V])
            Psi = np.hstack([W, W])
        else:
            C = as_dense(C)
            Z, I = np.zeros((n, n)), np.eye(n)
            A = np.block([[Z, I], [-K, -C]])
            B = np.block([[I, Z], [Z, M]])
            s, Y, X = sla.eig(A, B, left=True, right=True)
            fin = np.isfinite(s)
            s, Phi, Psi = s[fin], X[:n, fin], Y[n:, fin]
    keep = s.imag >= -1e-12 * np.abs(s)
    s, Phi, Psi = s[keep], Phi[:, keep], Psi[:, keep]
    f = s.imag / (2 * np.pi)
    band = (f >= fmin_hz) & (f <= (np.inf if fmax_hz is None else fmax_hz))
    s, Phi, Psi = s[band], Phi[:, band], Psi[:, band]
    order = np.lexsort((s.real, s.imag))
    return s[order], Phi[:, order], Psi[:, order]


def left_eigenvectors(K, M, C, s, V, n_iter=2, rel_shift=1e-11):
    """Left eigenvectors of known eigenpairs ``(s_j, V[:, j])`` by inverse iteration.

    For each ``s_j``: ``Q(s_j)^H psi = b`` with ``Q = s^2 M + s C + K`` at a
    shift ``s_j (1 + rel_shift)`` (``Q`` is singular at ``s_j``), starting from
    ``b = (2 s M + C) phi`` (not orthogonal to ``psi`` for a simple eigenvalue),
    ``n_iter`` steps, each normalised.  Sparse LU for sparse input.

    Returns
    -------
    Psi : (n, m) complex ndarray, unit 2-norm columns
    """
    n = checks.square_matrix("K", K)
    checks.square_matrix("M", M, n)
    checks.square_matrix("C", C, n)
    s = np.atleast_1d(np.asarray(s, complex))
    V = np.asarray(V, complex).reshape(n, -1)
    if V.shape[1] != s.size:
        raise ValueError(f"V must have one column per eigenvalue ({s.size}), got {V.shape[1]}")
    sparse = sp.issparse(K) or sp.issparse(M)
    out = np.empty((n, s.size), complex)
    for j, sj in enumerate(s):
        z = sj * (1.0 + rel_shift)
        Q = z**2 * M + K + (0 if C is None else z * C)
        b = 2 * sj * _apply(M, V[:, j]) + (0 if C is None else _apply(C, V[:, j]))
        if sparse:
            lu = spla.splu(sp.csc_matrix(Q).conj().T.tocsc())
            solve = lu.solve
        else:
            lu = sla.lu_factor(np.conj(np.asarray(Q)).T)

            def solve(r, lu=lu):
                return sla.lu_solve(lu, r)
        x = np.asarray(b, complex)
        for _ in range(max(1, int(n_iter))):
            x = solve(x)
            x /= np.linalg.norm(x)
        out[:, j] = x
    return out


def eigenvalue_derivative(s, Phi, Psi, M, dK=None, dM=None, C=None, dC=None):
    r"""``ds/dp = -psi^H (K' + s C' + s^2 M') phi / psi^H (2 s M + C) phi`` per mode.

    Parameters
    ----------
    s : (m,) complex
    Phi, Psi : (n, m) right and left eigenvectors (any normalisation)
    M : (n, n) mass; C : damping (None: undamped)
    dK, dM, dC : (n, n) derivatives of K, M, C with respect to ``p`` (at least one)

    Returns
    -------
    (m,) complex ndarray (``.real`` is ``d sigma / dp`` in 1/s per unit of ``p``)
    """
    if dK is None and dM is None and dC is None:
        raise ValueError("give at least one of dK, dM, dC (the matrix derivatives d/dp)")
    s = np.atleast_1d(np.asarray(s, complex))
    Phi = np.asarray(Phi).reshape(-1, s.size)
    Psi = np.asarray(Psi).reshape(-1, s.size)
    cPsi = np.conj(Psi)
    num = np.zeros(s.size, complex)
    if dK is not None:
        num += np.sum(cPsi * _apply(dK, Phi), axis=0)
    if dM is not None:
        num += s**2 * np.sum(cPsi * _apply(dM, Phi), axis=0)
    if dC is not None:
        num += s * np.sum(cPsi * _apply(dC, Phi), axis=0)
    den = 2 * s * np.sum(cPsi * _apply(M, Phi), axis=0)
    if C is not None:
        den += np.sum(cPsi * _apply(C, Phi), axis=0)
    return -num / den


def interface_pair_derivatives(s, Phi, Psi, M, dofs, mu, side, C=None):
    r"""``ds_j / dk_i`` for every mode ``j`` and interface pair ``i`` (unit nodal stiffness).

    ``dK/dk_i`` is the interface element of pair ``i`` at ``k = 1``
    (:func:`squeal.fe.elements.interface.interface_stiffness`: normal part
    plus ``mu`` times the friction part, sign by ``side``) on its DOFs
    ``dofs[i] = (disc-y, disc-z, pad-y, pad-z)``; ``-1`` marks an absent DOF
    (dropped, as :func:`squeal.fe.elements.interface.assemble_interface` does).

    Returns
    -------
    (m, n_pairs) complex ndarray
    """
    dofs = np.asarray(dofs)
    if dofs.ndim != 2 or dofs.shape[1] != 4:
        raise ValueError("dofs must have shape (n_pairs, 4): (disc-y, disc-z, pad-y, pad-z)")
    s = np.atleast_1d(np.asarray(s, complex))
    Phi = np.asarray(Phi).reshape(-1, s.size)
    Psi = np.asarray(Psi).reshape(-1, s.size)
    Ke = interface_stiffness(np.ones(dofs.shape[0]), mu, side)      # (p, 4, 4)
    ok = dofs >= 0
    idx = np.where(ok, dofs, 0)
    ph = Phi[idx] * ok[:, :, None]                                  # (p, 4, m)
    ps = Psi[idx] * ok[:, :, None]
    num = np.einsum("pam,pab,pbm->mp", np.conj(ps), Ke, ph)
    den = 2 * s * np.sum(np.conj(Psi) * _apply(M, Phi), axis=0)
    if C is not None:
        den += np.sum(np.conj(Psi) * _apply(C, Phi), axis=0)
    return -num / den[:, None]


def central_difference(eigenvalues, p, h, s0):
    """``(s(p + h) - s(p - h)) / 2h`` of the eigenvalue nearest ``s0`` (the FD check).

    ``eigenvalues(p)`` returns all eigenvalues at ``p``; at ``p +/- h`` the one
    nearest ``s0`` is taken (h must be small enough that the tracking is unambiguous).
    """
    if not (np.isfinite(h) and h > 0):
        raise ValueError(f"h (finite-difference step) must be finite and > 0, got {h!r}")
    sp_ = np.asarray(eigenvalues(p + h))
    sm_ = np.asarray(eigenvalues(p - h))
    a = sp_[np.argmin(np.abs(sp_ - s0))]
    b = sm_[np.argmin(np.abs(sm_ - s0))]
    return (a - b) / (2 * h)
