"""Linear complementarity problems: the primal-dual active set, the mixed LCP of contact, :func:`solve_lcp`."""

from __future__ import annotations

import numpy as np

from squeal.io import checks
from squeal.solve.lcp.lemke import lemke
from squeal.solve.lcp.problem import check_iteration
from squeal.solve.lcp.result import ContactError

__all__ = ["active_set", "mixed_lcp", "solve_lcp"]

# Scaled active-set systems with a condition number above this are singular.
_COND_MAX = 1e12


def active_set(A, q, W, h, C, active, max_iter, tol_lam, tol_g):
    """Primal-dual active-set iteration for the mixed LCP ``g = q + A lam + W alpha``, ``h + C lam = 0``.

    Starting from the set ``active``, solve ``g_A = 0, lam_I = 0`` and the rigid-body
    equations, then update the set to ``{lam_i > -tol_lam} U {g_i < -tol_g}`` until it
    repeats (semismooth Newton on ``min(lam, c g) = 0``; Hintermueller, Ito & Kunisch 2003).

    Parameters
    ----------
    A : (n, n) ndarray
        LCP matrix.
    q : (n,) ndarray
        Constant term.
    W : (n, r) ndarray
        Rigid-mode columns (``r`` may be 0).
    h : (r,) ndarray
        Rigid-body load.
    C : (r, n) ndarray
        Rigid-body equilibrium of the contact forces.
    active : (n,) bool ndarray
        Starting contact set.
    max_iter : int
        Maximum iterations.
    tol_lam, tol_g : float
        Absolute tolerances of the forces and the gaps.

    Returns
    -------
    tuple
        ``(status, lam, alpha, g, iterations)`` with status one of
        ``"converged"``, ``"cycle"``, ``"singular"``, ``"max_iter"``.

    Examples
    --------
    >>> none = np.zeros((1, 0))
    >>> active_set(np.eye(1), np.array([-1.0]), none, np.zeros(0), none.T, np.ones(1, bool), 10, 1e-12, 1e-12)[:2]
    ('converged', array([1.]))
    """
    n, r = q.size, W.shape[1]
    seen = {active.tobytes()}
    lam = np.zeros(n)
    alpha = np.zeros(r)
    g = q.copy()
    for it in range(1, max_iter + 1):
        idx = np.flatnonzero(active)
        na = idx.size
        S = np.zeros((na + r, na + r))
        S[:na, :na] = A[np.ix_(idx, idx)]
        S[:na, na:] = W[idx]
        S[na:, :na] = C[:, idx]
        rhs = np.concatenate([-q[idx], -h])
        if na + r and np.linalg.cond(S) > _COND_MAX:
            return "singular", lam, alpha, g, it
        sol = np.linalg.solve(S, rhs) if na + r else np.zeros(0)
        lam = np.zeros(n)
        lam[idx] = sol[:na]
        alpha = sol[na:]
        g = q + A @ lam + W @ alpha
        new = np.where(active, lam > -tol_lam, g < -tol_g)
        if np.array_equal(new, active):
            return "converged", lam, alpha, g, it
        key = new.tobytes()
        if key in seen:
            return "cycle", lam, alpha, g, it
        seen.add(key)
        active = new
    return "max_iter", lam, alpha, g, max_iter


def mixed_lcp(A, q, W, h, C, *, tol, max_iter, method, f_scale):
    """Solve ``g = q + A lam + W alpha, h + C lam = 0`` with Signorini conditions.

    Variables are scaled (``lam_hat = a lam``, a = mean flexibility) so that
    the active-set systems and the Lemke tableau are O(1).  ``method='active-set'``
    runs :func:`active_set` from "all in contact" and falls back to :func:`lemke`
    (polished by one more active-set solve) on a cycle or a singular system.

    Parameters
    ----------
    A, q, W, h, C
        The mixed LCP (as :func:`active_set`).
    tol : float
        Relative complementarity tolerance.
    max_iter : int
        Maximum active-set iterations.
    method : {"active-set", "lemke"}
        Where to start.
    f_scale : float
        Force scale of the problem.

    Returns
    -------
    tuple
        ``(lam, alpha, g, iterations, residual, method used)``.

    Raises
    ------
    ContactError
        If the active set does not converge in ``max_iter`` or the residual stays above ``10 tol``.
    """
    n, r = q.size, W.shape[1]
    dA = np.abs(np.diag(A))
    a = float(dA.mean()) if dA.mean() > 0 else 1.0
    Ah, Ch, hh = A / a, C, h * a  # g = q + Ah lam_hat + W alpha ; 0 = hh + Ch lam_hat
    lam_s = a * f_scale  # scale of lam_hat
    g_s = max(lam_s, np.abs(q).max(initial=0.0))
    tol_lam, tol_g = tol * lam_s, tol * g_s
    iters, used = 0, []

    def residual(lh, g):
        return float(np.max(np.abs(np.minimum(lh / lam_s, g / g_s)), initial=0.0))

    if method == "active-set":
        status, lh, al, g, it = active_set(Ah, q, W, hh, Ch, np.ones(n, bool), max_iter, tol_lam, tol_g)
        iters += it
        used.append("active-set")
        if status == "max_iter":
            raise ContactError(
                f"active-set iteration did not converge in max_iter={max_iter} iterations "
                f"(complementarity residual {residual(lh, g):.3g}); increase max_iter or use method='lemke'"
            )
    else:
        status = "lemke"
    if status != "converged":
        Mt = np.block([[Ah, W, -W], [-Ch, np.zeros((r, 2 * r))], [Ch, np.zeros((r, 2 * r))]])
        qt = np.concatenate([q, -hh, hh])
        z, piv = lemke(Mt, qt, max_pivots=50 * (n + 2 * r) + 50)
        iters += piv
        used.append("lemke")
        start = z[:n] > tol_lam
        status, lh, al, g, it = active_set(Ah, q, W, hh, Ch, start, max_iter, tol_lam, tol_g)
        iters += it
        if status != "converged":  # keep Lemke's own solution
            lh = z[:n]
            al = z[n : n + r] - z[n + r :]
            g = q + Ah @ lh + W @ al
    res = residual(lh, g)
    if res > 10 * tol:
        raise ContactError(
            f"contact LCP not solved to tolerance: complementarity residual {res:.3g} > 10*tol={10 * tol:g} "
            f"(method {'+'.join(used)}); the problem may be ill-conditioned or mu too large"
        )
    return lh / a, al, g, iters, res, "+".join(used)


def solve_lcp(M, q, *, method: str = "active-set", tol: float = 1e-10, max_iter: int = 100):
    """Solve the linear complementarity problem ``w = M z + q``, ``z, w >= 0``, ``z . w = 0``.

    Parameters
    ----------
    M : array_like, shape (n, n)
        LCP matrix (need not be symmetric; a P-matrix guarantees a unique solution).
    q : array_like, shape (n,)
    method : {"active-set", "lemke"}
        Primal-dual active set with Lemke fallback, or Lemke directly.
    tol : float
        Relative complementarity tolerance.
    max_iter : int
        Maximum active-set iterations.

    Returns
    -------
    z, w : ndarray

    Raises
    ------
    ValueError
        ``M`` not square of size ``len(q)``, an unknown ``method``, ``tol`` or ``max_iter`` out of range.
    ContactError
        No solution (Lemke's ray termination) or no convergence.

    Examples
    --------
    >>> z, w = solve_lcp(np.array([[2.0, 0.0], [0.0, 1.0]]), np.array([-2.0, 1.0]))
    >>> z.tolist(), w.tolist()
    ([1.0, 0.0], [0.0, 1.0])
    """
    M = np.asarray(M, dtype=float)
    q = np.asarray(q, dtype=float)
    if M.ndim != 2 or M.shape != (q.size, q.size):
        raise ValueError(f"M must be square of size len(q)={q.size}, got {M.shape}")
    checks.choice("method", method, ("active-set", "lemke"))
    check_iteration(tol, max_iter)
    qs = np.abs(q).max(initial=0.0)
    md = np.abs(np.diag(M)).mean() if q.size else 1.0
    f_scale = qs / md if md > 0 and qs > 0 else 1.0
    z, _, w, _, _, _ = mixed_lcp(
        M, q, np.zeros((q.size, 0)), np.zeros(0), np.zeros((0, q.size)),
        tol=tol, max_iter=max_iter, method=method, f_scale=f_scale,
    )
    return z, w
