"""Lemke's complementary pivoting algorithm for the linear complementarity problem."""

from __future__ import annotations

import numpy as np

from squeal.solve.lcp.result import ContactError

__all__ = ["lemke"]


def lemke(M: np.ndarray, q: np.ndarray, max_pivots: int) -> tuple[np.ndarray, int]:
    """Lemke's complementary pivoting for ``w = M z + q >= 0, z >= 0, w.z = 0``.

    Covering vector of ones; ties in the ratio test are broken in favour of
    the artificial variable, then by lowest row.

    Parameters
    ----------
    M : (n, n) ndarray
        LCP matrix.
    q : (n,) ndarray
        Constant term.
    max_pivots : int
        Most pivots before giving up.

    Returns
    -------
    z : (n,) ndarray
        The solution.
    pivots : int
        Pivots used.

    Raises
    ------
    ContactError
        On ray termination (for a positive semi-definite M: no solution exists)
        or after ``max_pivots`` pivots.

    Examples
    --------
    >>> z, k = lemke(np.array([[2.0, 1.0], [1.0, 2.0]]), np.array([-1.0, -1.0]), 10)
    >>> z.round(12).tolist()
    [0.333333333333, 0.333333333333]
    """
    n = q.size
    if np.all(q >= 0):
        return np.zeros(n), 0
    # columns: w (0..n-1), z (n..2n-1), z0 (2n), rhs
    T = np.hstack([np.eye(n), -M, -np.ones((n, 1)), q[:, None]])
    basis = np.arange(n)
    z0 = 2 * n
    piv_tol = 1e-12 * max(1.0, np.abs(M).max())

    def pivot(r: int, c: int) -> None:
        T[r] /= T[r, c]
        col = T[:, c].copy()
        col[r] = 0.0
        T[...] -= np.outer(col, T[r])

    r = int(np.argmin(q))
    pivot(r, z0)
    leaving, basis[r] = basis[r], z0
    for k in range(1, max_pivots + 1):
        enter = leaving + n if leaving < n else leaving - n
        col = T[:, enter]
        ok = col > piv_tol
        if not ok.any():
            raise ContactError(
                "Lemke's method ended on a secondary ray: the contact LCP has no solution -- "
                "the load cannot be carried by compressive contact forces (unrestrained body, "
                "or a friction/moment the contact cannot balance)"
            )
        ratios = np.full(n, np.inf)
        ratios[ok] = T[ok, -1] / col[ok]
        rmin = ratios.min()
        ties = np.flatnonzero(ratios <= rmin + 1e-12 * max(1.0, abs(rmin)))
        rz = ties[basis[ties] == z0]
        r = int(rz[0]) if rz.size else int(ties[0])
        pivot(r, enter)
        leaving, basis[r] = basis[r], enter
        if leaving == z0:
            z = np.zeros(n)
            zb = (basis >= n) & (basis < 2 * n)
            z[basis[zb] - n] = T[zb, -1]
            return z, k
    raise ContactError(f"Lemke's method did not terminate within {max_pivots} pivots")
