"""The result of a contact solve (:class:`ContactResult`) and its failure (:class:`ContactError`)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["ContactError", "ContactResult"]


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
