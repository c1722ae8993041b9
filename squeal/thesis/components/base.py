"""The component model shared by the disc and the pads: a constrained mesh with cached real modes (§4.2)."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import scipy.linalg as sla

from squeal.fe.assembly import Assembly, Constrained
from squeal.fe.mesh import Mesh
from squeal.io import checks
from squeal.solve.modal import Modes, guyan, guyan_compare, solve_modes

__all__ = ["ComponentModel", "read_only_modes", "poisson_ratio"]


def read_only_modes(modes: Modes) -> Modes:
    """The cached modes with read-only arrays (a caller cannot change the next result)."""
    for a in (modes.freq_hz, modes.eigval, modes.shapes):
        a.flags.writeable = False
    return modes


@dataclass
class ComponentModel:
    """A constrained component with cached real modes.

    Attributes
    ----------
    name : str
    mesh : Mesh
    assembly : Assembly
        Global K and M in the nodal coordinate systems.
    system : Constrained
        K and M over the free DOFs.
    """

    name: str
    mesh: Mesh
    assembly: Assembly
    system: Constrained
    _cache: dict = field(default_factory=dict, repr=False)

    @property
    def n_dof(self) -> int:
        """Number of free DOFs."""
        return self.system.K.shape[0]

    def modes(self, fmin_hz: float = 0.0, fmax_hz: float = 14000.0) -> Modes:
        """All real modes with fmin_hz <= f <= fmax_hz (sparse shift-invert, cached; read-only arrays)."""
        if not (np.isfinite(fmin_hz) and np.isfinite(fmax_hz) and 0 <= fmin_hz < fmax_hz):
            raise ValueError(f"need 0 <= fmin_hz < fmax_hz, got {fmin_hz!r}, {fmax_hz!r}")
        key = (float(fmin_hz), float(fmax_hz))
        if key not in self._cache:
            self._cache[key] = read_only_modes(solve_modes(self.system.K, self.system.M, band_hz=key))
        return self._cache[key]

    def natural_frequencies(self, fmin_hz: float = 0.0, fmax_hz: float = 14000.0) -> np.ndarray:
        """Sorted natural frequencies (Hz) in the band."""
        return np.sort(self.modes(fmin_hz, fmax_hz).freq_hz)

    def nodal_shapes(self, fmin_hz: float = 0.0, fmax_hz: float = 14000.0, frame: str = "global"):
        """Mode shapes per node, array (n_nodes, 6, m) (NaN where a node lacks a DOF)."""
        return self.system.nodal_field(self.modes(fmin_hz, fmax_hz).shapes, frame)

    def master_index(self, masters) -> np.ndarray:
        """Free-set indices of master DOFs ``[(node_ids, dof), ...]`` (sorted, unique)."""
        idx = np.concatenate([np.atleast_1d(self.system.index(n, d)) for n, d in masters])
        return np.unique(idx)

    def guyan(self, masters, band_hz=(1000.0, 14000.0)):
        """Guyan-reduced vs full frequencies for master DOFs ``[(node_ids, dof), ...]``."""
        return guyan_compare(self.system.K, self.system.M, self.master_index(masters),
                             band_hz=band_hz)

    def guyan_modes(self, masters, fmin_hz: float = 1000.0, fmax_hz: float = 14000.0) -> Modes:
        """Modes of the Guyan-reduced model (thesis eqs 4.7, 4.11, 4.12) in a band.

        The reduced eigenproblem K_hat u_m = omega^2 M_hat u_m is solved densely
        and each mode is expanded to all free DOFs with the static Guyan
        transformation u = T u_m (eq 4.5 with F_s = 0), so the shapes can be
        classified like full-model modes.  Cached per (masters, band).
        """
        if not (np.isfinite(fmin_hz) and np.isfinite(fmax_hz) and 0 <= fmin_hz < fmax_hz):
            raise ValueError(f"need 0 <= fmin_hz < fmax_hz, got {fmin_hz!r}, {fmax_hz!r}")
        idx = self.master_index(masters)
        key = ("guyan", idx.tobytes(), float(fmin_hz), float(fmax_hz))
        if key not in self._cache:
            red = guyan(self.system.K, self.system.M, idx)
            lam, Y = sla.eigh(red.K, red.M)
            f = np.sign(lam) * np.sqrt(np.abs(lam)) / (2 * np.pi)
            sel = (f >= fmin_hz) & (f <= fmax_hz)
            self._cache[key] = read_only_modes(Modes(f[sel], lam[sel], red.T @ Y[:, sel], 1))
        return self._cache[key]


def poisson_ratio(nu) -> float:
    """Check a Poisson ratio (-1 < nu < 0.5, :data:`squeal.io.checks.QUANTITIES`); returns it.

    Examples
    --------
    >>> poisson_ratio(0.3)
    0.3
    """
    return float(checks.quantity("poisson", "nu (Poisson ratio)", nu, allow_extreme=True))
