"""The exact frictional contact solver :func:`solve_contact` (condensation, rigid modes, mixed LCP; thesis §5.2)."""

from __future__ import annotations

import numpy as np

from squeal.io import checks
from squeal.solve.lcp.complementarity import mixed_lcp
from squeal.solve.lcp.condensation import Condensed
from squeal.solve.lcp.problem import check_iteration, contact_problem
from squeal.solve.lcp.result import ContactError, ContactResult

__all__ = ["solve_contact"]

# Eigenvalues of the condensed stiffness below this fraction of its largest
# eigenvalue are rigid-body modes.
_RANK_RTOL = 1e-10
# A pivot of the factorised K_OO below this fraction of the largest marks a


def solve_contact(
    K,
    f,
    normal_dofs,
    tangent_dofs=None,
    mu: float = 0.0,
    gap=None,
    normal_sign=-1,
    tangent_direction=1,
    *,
    tol: float = 1e-10,
    max_iter: int = 50,
    method: str = "active-set",
    applied_normal_load: float | None = None,
    equilibrium_rtol: float = 1e-6,
) -> ContactResult:
    """Exact frictional unilateral contact of a linear-elastic body on a rigid plane.

    Solves ``K u = f + B lam`` with ``g = g0 - s u[n] >= 0``, ``lam >= 0``,
    ``g . lam = 0`` and sliding friction ``mu lam_i tau_i`` on every node in
    contact (see the module docstring for the equations; thesis §5.2).

    Parameters
    ----------
    K : sparse or dense array, shape (n, n)
        Symmetric positive semi-definite stiffness with the supports already
        eliminated, N/m.  It may be singular in rigid-body modes that the
        contact restrains (e.g. motion normal to the plane).
    f : array_like, shape (n,)
        Applied load, N.
    normal_dofs : array of int, shape (nc,)
        Normal DOF of each candidate node.
    tangent_dofs : array of int, shape (nc,) or (nc, d), optional
        Tangential DOF(s) of each candidate node; required when ``mu > 0``.
    mu : float
        Sliding friction coefficient, ``0 <= mu < 1``.
    gap : float or array_like, shape (nc,), optional
        Initial gaps ``g0``, m (default 0: touching, unloaded).  Negative values
        are initial interferences.
    normal_sign : +1, -1 or array of them
        ``+1`` if a positive normal DOF moves the node towards the plane;
        default ``-1`` (the plane lies on the negative side, e.g. a body resting
        on a floor with y upward).
    tangent_direction : +1, -1, array of them, or array (nc, d) of unit vectors
        Sliding direction of the rigid surface at each node in the components
        of ``tangent_dofs``; the friction force on the body points this way.
    tol : float
        Relative complementarity tolerance (convergence criterion).
    max_iter : int
        Maximum active-set iterations.
    method : {"active-set", "lemke"}
        Primal-dual active set (Lemke fallback on cycling or a singular
        active-set system) or Lemke's algorithm directly.
    applied_normal_load : float, optional
        Total normal load P (N) that contact alone must carry; if given,
        ``sum lam = P`` is checked (relative tolerance ``equilibrium_rtol``).
    equilibrium_rtol : float
        Allowed relative equilibrium residuals.

    Returns
    -------
    ContactResult

    Raises
    ------
    TypeError
        A string, None or bool for ``mu``, ``tol``, ``max_iter`` or
        ``applied_normal_load``; a non-string ``method``.
    ValueError
        Bad input (``mu`` outside [0, 1), non-finite loads, mismatched or
        duplicate DOF indices, ...).
    ContactError
        No node comes into contact; the load cannot be carried; the body is
        unrestrained; the iteration does not converge; equilibrium is violated.

    Examples
    --------
    A spring of 1 MN/m pushed by 100 N onto the floor through its lower node:

    >>> import numpy as np
    >>> K = np.array([[1.0, -1.0], [-1.0, 1.0]]) * 1e6
    >>> r = solve_contact(K, np.array([0.0, -100.0]), normal_dofs=[0])
    >>> r.normal_forces, r.displacements
    (array([100.]), array([ 0.    , -0.0001]))
    """
    p = contact_problem(K, f, normal_dofs, tangent_dofs, mu, gap, normal_sign, tangent_direction)
    check_iteration(tol, max_iter)
    checks.choice("method", method, ("active-set", "lemke"))
    if applied_normal_load is not None and checks.real("applied_normal_load", applied_normal_load, unit="N") == 0:
        raise ValueError("applied_normal_load must be a finite non-zero force (N)")
    n, nc = p.K.shape[0], p.nc
    d = p.td.shape[1]
    I = np.concatenate([p.nd, p.td.ravel()])
    red = Condensed(p.K, p.f, I)
    m = I.size

    # reduced contact matrix B_r (m x nc) and normal selector
    Br = np.zeros((m, nc))
    Br[np.arange(nc), np.arange(nc)] = -p.s
    if d and p.mu > 0:
        Br[nc + np.arange(nc * d), np.repeat(np.arange(nc), d)] = (p.mu * p.tau).ravel()

    w, V = np.linalg.eigh(red.Kr)
    wmax = np.abs(w).max(initial=0.0)
    # the uncondensed diagonal sets the scale when the condensed matrix is ~0
    scale = max(wmax, 1e-3 * red.diag_max, 1e-300)
    if w.min(initial=0.0) < -1e-8 * scale:
        raise ValueError(f"K must be positive semi-definite (condensed eigenvalue {w.min():.3g})")
    rigid = w <= _RANK_RTOL * scale
    R = V[:, rigid]
    Vp, wp = V[:, ~rigid], w[~rigid]
    Fl = (Vp / wp) @ Vp.T  # K_r^+
    S = p.s[:, None]
    q = p.g0 - p.s * (Fl @ red.fr)[:nc]
    A = -S * (Fl @ Br)[:nc]
    W = -S * R[:nc]
    C = R.T @ Br
    h = R.T @ red.fr
    r = R.shape[1]
    if r and np.linalg.matrix_rank(W, tol=1e-8) < r:
        raise ContactError(
            "the body is unrestrained: it has a rigid-body mode that moves no candidate node "
            "normal to the plane, so contact cannot restrain it; add supports"
        )

    f_scale = np.abs(p.f).sum()
    dA = np.abs(np.diag(A)).mean()
    if dA > 0:
        f_scale = max(f_scale, np.abs(p.g0).max() / dA)
    if f_scale == 0:
        raise ContactError("no candidate node comes into contact: the load is zero and there is no interference")

    lam, alpha, g, iters, res, used = mixed_lcp(
        A, q, W, h, C, tol=tol, max_iter=max_iter, method=method, f_scale=f_scale
    )
    uI = Fl @ (red.fr + Br @ lam) + R @ alpha
    u = red.full(uI, n)
    gaps = p.g0 - p.s * u[p.nd]
    Bf = p.contact_matrix()
    eq = float(np.abs(p.K @ u - p.f - Bf @ lam).max() / f_scale)
    in_contact = lam > tol * f_scale
    if not in_contact.any():
        raise ContactError(
            "no candidate node comes into contact: the load does not press the body against the plane "
            f"(smallest gap {gaps.min():.3g} m)"
        )
    if eq > equilibrium_rtol:
        raise ContactError(
            f"equilibrium violated: |K u - f - contact forces| / load = {eq:.3g} > {equilibrium_rtol:g}; "
            "the model may be ill-conditioned or nearly unrestrained"
        )
    ft = (p.mu * lam[:, None] * p.tau).reshape(p.tangent_shape) if d else np.zeros(p.tangent_shape)
    result = ContactResult(
        normal_forces=lam,
        tangential_forces=ft,
        in_contact=in_contact,
        displacements=u,
        gaps=gaps,
        iterations=iters,
        complementarity_residual=res,
        equilibrium_residual=eq,
        total_normal_force=float(lam.sum()),
        applied_normal_load=None if applied_normal_load is None else float(applied_normal_load),
        n_rigid_modes=r,
        method=used,
    )
    if applied_normal_load is not None:
        result.check_equilibrium(rtol=equilibrium_rtol)
    return result
