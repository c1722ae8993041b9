"""The ABAQUS-style gap-element (penalty) contact solver of thesis §5.2."""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp
from scipy.sparse.linalg import splu

from squeal.io import checks
from squeal.solve.lcp.problem import contact_problem
from squeal.solve.lcp.result import ContactError, ContactResult

__all__ = ["solve_contact_penalty"]


def solve_contact_penalty(
    K,
    f,
    normal_dofs,
    tangent_dofs=None,
    mu: float = 0.0,
    gap=None,
    normal_sign=-1,
    tangent_direction=1,
    *,
    penalty: float,
    max_iter: int = 50,
) -> ContactResult:
    """ABAQUS-style gap-element (penalty) solution of the contact problem (thesis §5.2).

    Each candidate carries a gap element of stiffness ``k = penalty`` that acts
    only when closed: ``lam_i = k max(0, -g_i)``, ``g_i = g0_i - s_i u[n_i]``,
    with sliding friction ``mu lam_i tau_i``.  For the closed set ``A`` the
    equations are linear::

        (K - k B D_A S E) u = f - k B D_A g0

    (``D_A`` selects A, ``E`` the normal DOFs); Newton's method on the closed
    set (start: all closed) repeats until the set is unchanged.  The solution
    tends to :func:`solve_contact` as ``penalty -> inf`` with an error
    ``O(1/penalty)``; the penetration is ``lam / k``.

    Parameters
    ----------
    K, f, normal_dofs, tangent_dofs, mu, gap, normal_sign, tangent_direction
        As in :func:`solve_contact`.
    penalty : float
        Gap-element stiffness k, N/m (> 0).
    max_iter : int
        Maximum Newton iterations.

    Returns
    -------
    ContactResult
        ``method="penalty"``; gaps are negative (penetrations) where closed.
    """
    p = contact_problem(K, f, normal_dofs, tangent_dofs, mu, gap, normal_sign, tangent_direction)
    penalty = checks.real("penalty (gap stiffness)", penalty, 0.0, unit="N/m", lo_open=True)
    checks.integer("max_iter", max_iter, 1)
    n, nc = p.K.shape[0], p.nc
    B = p.contact_matrix()
    E = sp.csr_matrix((np.ones(nc), (np.arange(nc), p.nd)), shape=(nc, n))
    closed = np.ones(nc, bool)
    seen = {closed.tobytes()}
    f_scale = max(np.abs(p.f).sum(), 1e-300)
    for it in range(1, max_iter + 1):
        D = sp.diags(closed.astype(float))
        Kp = (p.K - penalty * (B @ D @ sp.diags(p.s) @ E)).tocsc()
        rhs = p.f - penalty * (B @ (closed * p.g0))
        try:
            u = splu(Kp).solve(rhs)
        except RuntimeError as exc:
            raise ContactError(
                "penalty system singular: the closed gap elements do not restrain the body "
                "(load pulling away from the plane, or an unrestrained body)"
            ) from exc
        g = p.g0 - p.s * u[p.nd]
        new = g < 0
        if np.array_equal(new, closed):
            break
        if new.tobytes() in seen:
            raise ContactError("penalty Newton iteration cycles between contact sets")
        seen.add(new.tobytes())
        closed = new
    else:
        raise ContactError(f"penalty Newton iteration did not converge in max_iter={max_iter} iterations")
    lam = penalty * np.maximum(0.0, -g)
    if not np.all(np.isfinite(u)) or not (lam > 0).any():
        raise ContactError("no candidate node comes into contact: the load does not press the body against the plane")
    eq = float(np.abs(p.K @ u - p.f - B @ lam).max() / f_scale)
    if eq > 1e-6:
        raise ContactError(f"penalty solution out of equilibrium (residual {eq:.3g}); the system is ill-conditioned")
    d = p.td.shape[1]
    ft = (p.mu * lam[:, None] * p.tau).reshape(p.tangent_shape) if d else np.zeros(p.tangent_shape)
    return ContactResult(
        normal_forces=lam,
        tangential_forces=ft,
        in_contact=lam > 0,
        displacements=u,
        gaps=g,
        iterations=it,
        complementarity_residual=float("nan"),
        equilibrium_residual=eq,
        total_normal_force=float(lam.sum()),
        applied_normal_load=None,
        n_rigid_modes=0,
        method="penalty",
    )
