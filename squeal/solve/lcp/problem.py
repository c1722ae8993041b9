"""The contact problem's input, checked: stiffness, load, candidate DOFs, signs, friction and gaps."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from squeal.io import checks

__all__ = ["ContactProblem", "contact_problem", "check_iteration"]


@dataclass
class ContactProblem:
    """A checked contact problem (see :mod:`squeal.solve.lcp` for the equations).

    Attributes
    ----------
    K : scipy.sparse.csc_matrix (n, n)
        Symmetric stiffness, supports eliminated.
    f : ndarray (n,)
        Applied load.
    nd : ndarray of int (nc,)
        Normal DOF of each candidate node.
    td : ndarray of int (nc, d)
        Tangential DOFs (``d`` may be 0).
    s : ndarray (nc,)
        Signs (+1/-1) of the normal DOFs that move a node towards the plane.
    tau : ndarray (nc, d)
        Sliding directions of the rigid surface.
    mu : float
        Friction coefficient.
    g0 : ndarray (nc,)
        Initial gaps.
    tangent_shape : tuple
        Shape of the caller's ``tangent_dofs`` (that of the returned friction forces).
    """

    K: sp.csc_matrix
    f: np.ndarray
    nd: np.ndarray  # normal DOFs (nc,)
    td: np.ndarray  # tangent DOFs (nc, d), d may be 0
    s: np.ndarray  # normal signs (nc,)
    tau: np.ndarray  # tangent directions (nc, d)
    mu: float
    g0: np.ndarray
    tangent_shape: tuple

    @property
    def nc(self) -> int:
        """Number of candidate nodes."""
        return self.nd.size

    def contact_matrix(self) -> sp.csc_matrix:
        """B (n x nc): contact force on the body per unit normal force."""
        nc, d = self.td.shape
        cols = np.arange(nc)
        rows = [self.nd]
        vals = [-self.s]
        data_c = [cols]
        if d and self.mu > 0:
            rows.append(self.td.ravel())
            vals.append((self.mu * self.tau).ravel())
            data_c.append(np.repeat(cols, d))
        return sp.csc_matrix(
            (np.concatenate(vals), (np.concatenate(rows), np.concatenate(data_c))),
            shape=(self.K.shape[0], nc),
        )


def _signs(x, nc: int, name: str) -> np.ndarray:
    a = np.broadcast_to(np.asarray(x, dtype=float), (nc,)).copy() if np.ndim(x) == 0 else np.asarray(x, float)
    if a.shape != (nc,):
        raise ValueError(f"{name} must be +1/-1 or an array of {nc} values +1/-1, got shape {a.shape}")
    if not np.all(np.isin(a, (-1.0, 1.0))):
        raise ValueError(f"{name} must contain only +1 or -1")
    return a


def contact_problem(K, f, normal_dofs, tangent_dofs, mu, gap, normal_sign, tangent_direction) -> ContactProblem:
    """Check the arguments of :func:`~squeal.solve.lcp.solve_contact` and build the :class:`ContactProblem`.

    Parameters
    ----------
    K, f, normal_dofs, tangent_dofs, mu, gap, normal_sign, tangent_direction
        As :func:`~squeal.solve.lcp.solve_contact`.

    Returns
    -------
    ContactProblem

    Raises
    ------
    TypeError
        A string, None or bool for ``mu``.
    ValueError
        A non-square, non-symmetric or non-finite ``K``; a load of another size
        or not finite; DOF indices out of range, duplicated or not integers;
        signs other than +1/-1; tangent directions that are not unit vectors;
        gaps of another size or not finite; ``mu`` outside [0, 1); friction
        without tangential DOFs.

    Examples
    --------
    >>> p = contact_problem(np.eye(2), np.zeros(2), [0], None, 0.0, None, -1, 1)
    >>> p.nc, p.g0.tolist()
    (1, [0.0])
    """
    mu = checks.quantity("friction", "mu (friction coefficient)", mu)
    if not sp.issparse(K):
        K = np.asarray(K, dtype=float)
        if K.ndim != 2:
            raise ValueError("K must be a 2-D (sparse) square matrix")
    K = sp.csc_matrix(K, dtype=float)
    n = K.shape[0]
    if K.shape != (n, n) or n == 0:
        raise ValueError(f"K must be a non-empty square matrix, got shape {K.shape}")
    if not np.all(np.isfinite(K.data)):
        raise ValueError("K contains non-finite entries")
    checks.symmetric_matrix("K", K, rtol=1e-9)
    f = np.asarray(f, dtype=float)
    if f.shape != (n,):
        raise ValueError(f"f must have shape ({n},) to match K, got {f.shape}")
    if not np.all(np.isfinite(f)):
        raise ValueError("f (load vector) must be finite")

    nd = np.asarray(normal_dofs)
    if nd.ndim != 1 or nd.size == 0 or not np.issubdtype(nd.dtype, np.integer):
        raise ValueError("normal_dofs must be a non-empty 1-D array of integer DOF indices")
    nc = nd.size
    if tangent_dofs is None:
        if mu > 0:
            raise ValueError("tangent_dofs are required when mu > 0")
        td = np.zeros((nc, 0), dtype=int)
        tshape = (nc, 0)
    else:
        td = np.asarray(tangent_dofs)
        if not np.issubdtype(td.dtype, np.integer) or td.ndim not in (1, 2) or td.shape[0] != nc:
            raise ValueError(
                f"tangent_dofs must be integer DOF indices of shape ({nc},) or ({nc}, d) "
                f"to match normal_dofs, got shape {td.shape}"
            )
        tshape = td.shape
        td = td.reshape(nc, -1)
    all_dofs = np.concatenate([nd, td.ravel()])
    if np.any(all_dofs < 0) or np.any(all_dofs >= n):
        raise ValueError(f"normal_dofs / tangent_dofs must lie in [0, {n - 1}]")
    if np.unique(nd).size != nc:
        raise ValueError("normal_dofs contains duplicate DOFs")
    if np.unique(all_dofs).size != all_dofs.size:
        raise ValueError("tangent_dofs contains duplicates or DOFs that are also normal DOFs")

    s = _signs(normal_sign, nc, "normal_sign")
    d = td.shape[1]
    if d == 1 or (d == 0):
        tau = _signs(tangent_direction, nc, "tangent_direction").reshape(nc, 1)[:, :d]
    else:
        tau = np.asarray(tangent_direction, dtype=float)
        if tau.shape != (nc, d):
            raise ValueError(f"tangent_direction must have shape ({nc}, {d}) for 2-D tangent_dofs")
        if not np.all(np.isfinite(tau)) or np.any(np.abs(np.linalg.norm(tau, axis=1) - 1) > 1e-9):
            raise ValueError("each row of tangent_direction must be a unit vector")

    if gap is None:
        g0 = np.zeros(nc)
    else:
        g0 = np.asarray(gap, dtype=float)
        g0 = np.full(nc, float(g0)) if g0.ndim == 0 else g0
        if g0.shape != (nc,):
            raise ValueError(f"gap must be a scalar or have shape ({nc},), got {g0.shape}")
        if not np.all(np.isfinite(g0)):
            raise ValueError("gap must be finite")
    return ContactProblem(K, f, nd.astype(int), td.astype(int), s, tau, mu, g0, tshape)


def check_iteration(tol, max_iter):
    """Check the iteration controls: ``0 < tol < 1e-2`` and an integer ``max_iter >= 1``.

    Parameters
    ----------
    tol : float
        Relative complementarity tolerance.
    max_iter : int
        Maximum iterations.

    Raises
    ------
    TypeError
        Not a real number / not an integer.
    ValueError
        Outside the range.

    Examples
    --------
    >>> check_iteration(1e-10, 50)
    >>> check_iteration(0.5, 50)
    Traceback (most recent call last):
    ...
    ValueError: tol must lie in (0, 0.01), got 0.5
    """
    checks.real("tol", tol, 0.0, 1e-2, lo_open=True, hi_open=True)
    checks.integer("max_iter", max_iter, 1)
