"""Condensation of the stiffness onto the contact DOFs (Schur complement), with back-substitution."""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp
from scipy.sparse.linalg import splu

from squeal.solve.lcp.result import ContactError

__all__ = ["Condensed"]

# body that is unrestrained in a direction the interface DOFs cannot see.
_PIVOT_RTOL = 1e-13


class Condensed:
    """Schur complement of K on the interface DOFs I, with back-substitution.

    One sparse factorisation of ``K_OO`` (the other DOFs) gives
    ``K_r = K_II - K_IO K_OO^-1 K_OI`` and ``f_r = f_I - K_IO K_OO^-1 f_O``.

    Parameters
    ----------
    K : scipy.sparse.csc_matrix (n, n)
        Symmetric positive semi-definite stiffness.
    f : ndarray (n,)
        Load.
    I : ndarray of int
        The interface DOFs.

    Attributes
    ----------
    Kr : ndarray
        The condensed stiffness (symmetrised).
    fr : ndarray
        The condensed load.
    diag_max : float
        Largest diagonal entry of ``K_II`` (a stiffness scale).

    Raises
    ------
    ContactError
        If ``K_OO`` is singular: the body is unrestrained in a direction the interface cannot see.
    ValueError
        If ``K_OO`` has a negative pivot (``K`` indefinite).

    Examples
    --------
    >>> import scipy.sparse as sp
    >>> c = Condensed(sp.csc_matrix(np.array([[2.0, -1.0], [-1.0, 2.0]])), np.array([0.0, 3.0]), np.array([0]))
    >>> c.Kr.tolist(), c.fr.tolist()
    ([[1.5]], [1.5])
    """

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
        """The full displacement vector (length ``n``) from the interface displacements ``uI``."""
        u = np.zeros(n)
        u[self.I] = uI
        if self.O.size:
            u[self.O] = self.y - self.lu.solve(self.K_OI @ uI)
        return u
