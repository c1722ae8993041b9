"""Static frictional unilateral contact of an elastic body on a rigid flat plane.

Thesis Chapter 5 (§5.2) computes the nodal reaction forces between a brake pad
and a rigid, flat disc face with ABAQUS gap elements: no penetration, no
tension, and -- because the disc slides continuously -- a friction force
``mu * N`` in the sliding direction at every node in contact.  Those forces set
the nodal contact stiffness of the stability analysis (§3.4, eq. 3.3:
``k_i = F_i K / F``).  This module solves that contact problem exactly for any
small-displacement linear-elastic body; the thesis pad is built on it in
:mod:`squeal.thesis.pad_contact`.

Formulation
-----------
A body with symmetric positive semi-definite stiffness ``K`` (supports already
eliminated) carries a load ``f``.  Candidate node ``i`` has a normal DOF ``n_i``
and one or more tangential DOFs ``t_i``.  With ``s_i = +-1`` the sign of the
normal DOF that moves the node towards the plane and ``g0_i`` the initial
gap, the gap and the contact forces on the body are::

    g_i = g0_i - s_i u[n_i]                       (gap, >= 0 means open)
    r   = B lam,   B[:, i] = -s_i e_{n_i} + mu sum_j tau_ij e_{t_ij}

``lam_i >= 0`` is the normal contact force and ``tau_i`` the unit sliding
direction of the rigid surface: the surface drags the body along with it
(Amontons/Coulomb sliding, ``|F_t| = mu N``, §3.5 and §5.2).  Equilibrium
``K u = f + B lam`` with the Signorini conditions

    g >= 0,   lam >= 0,   g . lam = 0

is a linear complementarity problem (LCP) in ``lam``; friction makes it
non-symmetric.

Solution method
---------------
1. *Reduction.*  The DOFs are split into interface DOFs ``I`` (normal and
   tangential DOFs of the candidates) and the rest ``O``.  One sparse
   factorisation of ``K_OO`` gives the Schur complement (condensed stiffness)
   ``K_r = K_II - K_IO K_OO^-1 K_OI`` and condensed load
   ``f_r = f_I - K_IO K_OO^-1 f_O``.  ``K_OO`` must be non-singular: every
   rigid-body mode of the body must move some interface DOF.
2. *Rigid modes.*  ``K_r`` may be singular when only the contact restrains the
   body (the thesis pad is free normal to the disc).  Its spectral
   decomposition gives the flexibility ``F = K_r^+`` and the rigid modes ``R``
   (``K_r R = 0``).  With ``u_I = F (f_r + B_r lam) + R alpha`` the problem is
   the mixed LCP::

       g = q + A lam + W alpha >= 0,  lam >= 0,  g.lam = 0,  h + C lam = 0
       q = g0 - S E F f_r,  A = -S E F B_r,  W = -S E R,  C = R^T B_r,  h = R^T f_r

   the last equation being the rigid-body equilibrium of the load and the
   contact forces (the sum of the normal contact forces equals the applied
   normal load when nothing else carries it).
3. *LCP.*  A primal-dual active-set method (semismooth Newton on
   ``min(lam, c g) = 0``; Hintermueller, Ito & Kunisch 2003) starts from "all
   candidates in contact", solves ``g_A = 0, lam_I = 0`` and updates the set by
   ``A <- {lam_i > 0} U {g_i < 0}`` until it repeats.  If the iteration cycles
   or meets a singular active-set system, Lemke's complementary pivoting
   algorithm solves the LCP instead (the mixed form is made standard by
   ``alpha = alpha+ - alpha-``), and its contact set is polished by one more
   active-set solve.
4. *Checks.*  Convergence means an unchanged active set and a complementarity
   residual ``max_i |min(lam_i / F_s, g_i / g_s)|`` below ``tol`` (``F_s``,
   ``g_s``: force and gap scales).  The full equilibrium residual
   ``|K u - f - B lam|`` is then checked, and optionally the sum of the
   normal contact forces against a given applied normal load.

:func:`solve_contact_penalty` is the ABAQUS-style alternative of §5.2: gap
elements with a penalty stiffness (``lam_i = k max(0, -g_i)``), solved by
Newton iteration on the contact set.  It converges to :func:`solve_contact`
as ``k`` grows, with an error of order ``1/k``.

Exceptions: :class:`ContactError` (a :class:`RuntimeError`) when the contact
problem has no acceptable solution -- no node comes into contact, the load
cannot be carried, the body is unrestrained, or the iteration fails -- and
:class:`ValueError` for bad input.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
from scipy.sparse.linalg import splu

from squeal.io import checks

__all__ = [
    "ContactError",
    "ContactResult",
    "solve_contact",
    "solve_contact_penalty",
    "solve_lcp",
]

# Eigenvalues of the condensed stiffness below this fraction of its largest
# eigenvalue are rigid-body modes.
_RANK_RTOL = 1e-10
# A pivot of the factorised K_OO below this fraction of the largest marks a
# body that is unrestrained in a direction the interface DOFs cannot see.
_PIVOT_RTOL = 1e-13
# Scaled active-set systems with a condition number above this are singular.
_COND_MAX = 1e12


class ContactError(RuntimeError):
    """The contact problem has no acceptable solution (the message names the cause)."""


# --------------------------------------------------------------------------
# result
# --------------------------------------------------------------------------


@dataclass(frozen=True)
class ContactResult:
    """Solution of a frictional unilateral contact problem.

    Attributes
    ----------
    normal_forces : ndarray, shape (nc,)
        Normal contact force ``lam_i`` on each candidate node, N (>= 0, zero off contact).
    tangential_forces : ndarray, shape (nc,) or (nc, d)
        Friction force ``mu lam_i tau_i`` on the body, N, in the components of the
        tangential DOFs (same shape as ``tangent_dofs``; zeros if frictionless).
    in_contact : ndarray of bool, shape (nc,)
        Nodes carrying a contact force (``lam_i > tol * F_s``).  A node touching
        the plane with zero force (grazing) counts as out of contact.
    displacements : ndarray, shape (n,)
        Full displacement vector ``u``, m.
    gaps : ndarray, shape (nc,)
        Final gaps ``g0_i - s_i u[n_i]``, m (0 in contact, > 0 open; negative
        only within tolerance, or of order ``lam/k`` for the penalty method).
    iterations : int
        Active-set (or Newton) iterations, plus Lemke pivots when the fallback ran.
    complementarity_residual : float
        ``max_i |min(lam_i / F_s, g_i / g_s)|`` (0 for an exact solution).
    equilibrium_residual : float
        ``|K u - f - B lam|_inf / F_s``.
    total_normal_force : float
        Sum of the normal contact forces, N.
    applied_normal_load : float or None
        The applied normal load it should balance, if the caller gave one, N.
    n_rigid_modes : int
        Rigid-body modes restrained only by contact.
    method : str
        ``"active-set"``, ``"lemke"``, ``"active-set+lemke"`` or ``"penalty"``.
    """

    normal_forces: np.ndarray
    tangential_forces: np.ndarray
    in_contact: np.ndarray
    displacements: np.ndarray
    gaps: np.ndarray
    iterations: int
    complementarity_residual: float
    equilibrium_residual: float
    total_normal_force: float
    applied_normal_load: float | None
    n_rigid_modes: int
    method: str

    @property
    def n_contact(self) -> int:
        """Number of nodes in contact."""
        return int(np.count_nonzero(self.in_contact))

    @property
    def normal_load_error(self) -> float:
        """Relative error ``(sum lam - P) / P`` of the normal equilibrium (NaN if P unknown)."""
        if self.applied_normal_load is None:
            return float("nan")
        p = self.applied_normal_load
        return float((self.total_normal_force - p) / abs(p)) if p != 0 else float("nan")

    def check_equilibrium(self, applied_normal_load: float | None = None, rtol: float = 1e-6) -> float:
        """Check that the normal contact forces balance the applied normal load.

        Parameters
        ----------
        applied_normal_load : float, optional
            Total normal load P (N) that the contact alone must carry; defaults
            to :attr:`applied_normal_load`.
        rtol : float
            Allowed relative error ``|sum lam - P| / |P|``.

        Returns
        -------
        float
            The relative error.

        Raises
        ------
        ContactError
            If the error exceeds ``rtol``.
        ValueError
            If no load is known or ``rtol`` is not positive.
        """
        p = self.applied_normal_load if applied_normal_load is None else float(applied_normal_load)
        if p is None or not np.isfinite(p) or p == 0:
            raise ValueError("applied_normal_load must be a finite non-zero force (N)")
        if not rtol > 0:
            raise ValueError(f"rtol must be > 0, got {rtol}")
        err = (self.total_normal_force - p) / abs(p)
        if abs(err) > rtol:
            raise ContactError(
                f"equilibrium violated: sum of normal contact forces {self.total_normal_force:.6g} N "
                f"vs applied normal load {p:.6g} N (relative error {err:.3g} > rtol={rtol:g})"
            )
        return float(err)


# --------------------------------------------------------------------------
# input handling
# --------------------------------------------------------------------------


@dataclass
class _Problem:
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


def _validate(K, f, normal_dofs, tangent_dofs, mu, gap, normal_sign, tangent_direction) -> _Problem:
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
    asym = abs(K - K.T).max() if K.nnz else 0.0
    if asym > 1e-9 * max(abs(K).max(), 1e-300):
        raise ValueError(f"K must be symmetric (max |K - K^T| = {asym:.3g})")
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
    return _Problem(K, f, nd.astype(int), td.astype(int), s, tau, mu, g0, tshape)


def _check_tol(tol, max_iter):
    checks.real("tol", tol, 0.0, 1e-2, lo_open=True, hi_open=True)
    checks.integer("max_iter", max_iter, 1)


# --------------------------------------------------------------------------
# LCP solvers
# --------------------------------------------------------------------------


def _lemke(M: np.ndarray, q: np.ndarray, max_pivots: int) -> tuple[np.ndarray, int]:
    """Lemke's complementary pivoting for ``w = M z + q >= 0, z >= 0, w.z = 0``.

    Covering vector of ones; ties in the ratio test are broken in favour of
    the artificial variable, then by lowest row.  Raises ContactError on ray
    termination (for a positive semi-definite M: no solution exists).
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


def _active_set(A, q, W, h, C, active, max_iter, tol_lam, tol_g):
    """Primal-dual active-set iteration for the mixed LCP.

    Returns ``(status, lam, alpha, g, iterations)`` with status one of
    ``"converged"``, ``"cycle"``, ``"singular"``, ``"max_iter"``.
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


def _mixed_lcp(A, q, W, h, C, *, tol, max_iter, method, f_scale):
    """Solve ``g = q + A lam + W alpha, h + C lam = 0`` with Signorini conditions.

    Variables are scaled (``lam_hat = a lam``, a = mean flexibility) so that
    the active-set systems and the Lemke tableau are O(1).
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
        status, lh, al, g, it = _active_set(Ah, q, W, hh, Ch, np.ones(n, bool), max_iter, tol_lam, tol_g)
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
        z, piv = _lemke(Mt, qt, max_pivots=50 * (n + 2 * r) + 50)
        iters += piv
        used.append("lemke")
        start = z[:n] > tol_lam
        status, lh, al, g, it = _active_set(Ah, q, W, hh, Ch, start, max_iter, tol_lam, tol_g)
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
    """
    M = np.asarray(M, dtype=float)
    q = np.asarray(q, dtype=float)
    if M.ndim != 2 or M.shape != (q.size, q.size):
        raise ValueError(f"M must be square of size len(q)={q.size}, got {M.shape}")
    if method not in ("active-set", "lemke"):
        raise ValueError(f"method must be 'active-set' or 'lemke', got {method!r}")
    _check_tol(tol, max_iter)
    qs = np.abs(q).max(initial=0.0)
    md = np.abs(np.diag(M)).mean() if q.size else 1.0
    f_scale = qs / md if md > 0 and qs > 0 else 1.0
    z, _, w, _, _, _ = _mixed_lcp(
        M, q, np.zeros((q.size, 0)), np.zeros(0), np.zeros((0, q.size)),
        tol=tol, max_iter=max_iter, method=method, f_scale=f_scale,
    )
    return z, w


# --------------------------------------------------------------------------
# condensation onto the interface DOFs
# --------------------------------------------------------------------------


class _Condensed:
    """Schur complement of K on the interface DOFs I, with back-substitution."""

    def __init__(self, K: sp.csc_matrix, f: np.ndarray, I: np.ndarray):
        n = K.shape[0]
        mask = np.ones(n, bool)
        mask[I] = False
        self.I, self.O = I, np.flatnonzero(mask)
        Kr = K[I][:, I].toarray()
        self.diag_max = float(np.abs(np.diag(Kr)).max(initial=0.0))
        fr = f[I].copy()
        self.lu = None
        if self.O.size:
            K_OO = K[self.O][:, self.O].tocsc()
            K_OI = K[self.O][:, I].toarray()
            try:
                lu = splu(K_OO, permc_spec="MMD_AT_PLUS_A", diag_pivot_thresh=0.0,
                          options=dict(SymmetricMode=True))
            except RuntimeError as exc:
                raise ContactError(self._unrestrained_msg()) from exc
            piv = lu.U.diagonal()  # symmetric diagonal pivoting: LDL^T pivots, signs = inertia
            if piv.min() < -_PIVOT_RTOL * np.abs(piv).max():
                raise ValueError("K must be positive semi-definite (negative pivot in K_OO)")
            piv = np.abs(piv)
            if piv.min() <= _PIVOT_RTOL * piv.max():
                raise ContactError(self._unrestrained_msg())
            self.lu, self.K_OI = lu, K_OI
            self.y = lu.solve(f[self.O])
            Kr -= K_OI.T @ lu.solve(K_OI)
            fr -= K_OI.T @ self.y
        self.Kr = 0.5 * (Kr + Kr.T)
        self.fr = fr

    @staticmethod
    def _unrestrained_msg() -> str:
        return ("the body is unrestrained: with the contact DOFs held, the remaining stiffness is "
                "singular, so a rigid-body mode moves no candidate node and contact cannot restrain it; "
                "add supports")

    def full(self, uI: np.ndarray, n: int) -> np.ndarray:
        u = np.zeros(n)
        u[self.I] = uI
        if self.O.size:
            u[self.O] = self.y - self.lu.solve(self.K_OI @ uI)
        return u


# --------------------------------------------------------------------------
# exact solver
# --------------------------------------------------------------------------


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
    p = _validate(K, f, normal_dofs, tangent_dofs, mu, gap, normal_sign, tangent_direction)
    _check_tol(tol, max_iter)
    checks.choice("method", method, ("active-set", "lemke"))
    if applied_normal_load is not None and checks.real("applied_normal_load", applied_normal_load, unit="N") == 0:
        raise ValueError("applied_normal_load must be a finite non-zero force (N)")
    n, nc = p.K.shape[0], p.nc
    d = p.td.shape[1]
    I = np.concatenate([p.nd, p.td.ravel()])
    red = _Condensed(p.K, p.f, I)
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

    lam, alpha, g, iters, res, used = _mixed_lcp(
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


# --------------------------------------------------------------------------
# penalty (gap element) solver
# --------------------------------------------------------------------------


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
    p = _validate(K, f, normal_dofs, tangent_dofs, mu, gap, normal_sign, tangent_direction)
    if not (np.isscalar(penalty) and np.isfinite(penalty) and penalty > 0):
        raise ValueError(f"penalty (gap stiffness, N/m) must be a finite number > 0, got {penalty!r}")
    if int(max_iter) != max_iter or max_iter < 1:
        raise ValueError(f"max_iter must be an integer >= 1, got {max_iter!r}")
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

