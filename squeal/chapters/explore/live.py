r"""The numbers behind the live stability explorer: one structure, projected once, many points.

A :class:`LiveModel` is the thesis's coupled model (:func:`squeal.thesis.coupled.coupled_model`)
at one *structure* -- support stiffness K_s, friction-material modulus factor,
contact distribution, model form and friction direction (:class:`Structure`) --
projected once on its basis :math:`\Phi` (component modes up to 3 x 12 kHz plus the
interface residual-flexibility vectors, :meth:`squeal.brake.model.BrakeModel.basis`):

.. math:: K_r(K_c, \mu) = \Phi^T K_s \Phi + K_c\,\big(\Phi^T \hat K_n \Phi
          + \mu\,\Phi^T \hat K_\mu \Phi\big), \qquad M_r = \Phi^T M \Phi,

so a point (K_c, mu) is one small dense eigen-solve (about 270 x 270) and a root
locus over K_c or mu is a :func:`squeal.solve.sweeps.sweep` of the reduced family
:math:`K_0 + p K_1`, returned as a :class:`squeal.thesis.coupled_analysis.CoupledSweep`
(so :func:`~squeal.thesis.coupled_analysis.unstable_episodes` and the book's one
labelling rule, :func:`squeal.chapters.ch7.tables.letters_on`, apply unchanged).

The friction-material modulus factor scales the modulus of the friction material
(deck MAT 3) of both pads: the structure is
:func:`squeal.chapters.beyond.sensitivity_study.pad_modulus_structure` (each pad's
Guyan reduction redone on the same masters) and the basis is built on it
(:func:`squeal.brake.model.component_basis`).  At factor 1 the basis is the model's
own cached one, so the points equal ``coupled_model(...).complex_modes(...,
method='projected')`` and the K_c locus equals :func:`squeal.thesis.coupled_analysis.sweep_kc`.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np
import scipy.linalg as sla

from squeal.brake.model import component_basis
from squeal.chapters.beyond.sensitivity_study import pad_modulus_structure
from squeal.io import checks
from squeal.solve.cea import complex_modes
from squeal.solve.projection import LinearFamily
from squeal.solve.sweeps import sweep
from squeal.solve.threads import dense_blas_limit
from squeal.thesis import coupled_analysis as ca
from squeal.thesis.coupled import DISTRIBUTIONS, coupled_model
from squeal.thesis.forms import DEFAULT_FORM, check_form

__all__ = ["Structure", "LiveModel", "KC_LOCUS_N_PER_M", "MU_LOCUS", "SOLVE_BAND_HZ",
           "BASIS_FMAX_HZ", "energy_shares"]

#: K_c grid of the live K_c locus: the thesis's 50-600 MN/m in 50 MN/m steps (the grid the
#: thesis letters are decided on, so they can be carried to it), N/m.
KC_LOCUS_N_PER_M = ca.THESIS_KC_N_PER_M
#: mu grid of the live mu locus: 0-0.7 in steps of 0.05 (the §8.3 range).
MU_LOCUS = np.round(np.arange(0.0, 0.7001, 0.05), 3)
#: Band solved at each point (the sweeps' tracking band, 1.5-12 kHz), Hz.
SOLVE_BAND_HZ = ca.TRACK_BAND_HZ
#: Upper frequency of the basis (as :func:`squeal.thesis.coupled_analysis.sweep_kc`), Hz.
BASIS_FMAX_HZ = max(ca.TRACK_BAND_HZ[1], ca.BAND_HZ[1])
_CUTOFF = 3.0


@dataclass(frozen=True)
class Structure:
    """What the projection basis depends on (a change rebuilds it).

    Attributes
    ----------
    ks : float
        Support stiffness K_s, N/m (each pad's springs sum to it, §7.2).
    pad_modulus : float
        Factor on the friction-material modulus of both pads (1 = the deck's 8 GPa).
    distribution : str
        Contact-stiffness distribution (``'thesis'``, ``'uniform'``, ``'trailing'``, ``'ch5'``).
    form : str
        ``'reduced'`` (the as-run Guyan superelements) or ``'full'`` (:mod:`squeal.thesis.forms`).
    pad_friction_frame : str
        ``'literal'`` (friction along the deck's global Y) or ``'tangential'``.
    """

    ks: float = 24e6
    pad_modulus: float = 1.0
    distribution: str = "thesis"
    form: str = DEFAULT_FORM
    pad_friction_frame: str = "literal"

    def checked(self) -> "Structure":
        """The same structure with every field checked (raises naming the bad one)."""
        checks.quantity("spring_stiffness", "ks (support stiffness, N/m)", self.ks)
        checks.real("pad_modulus (friction-material modulus factor)", self.pad_modulus, 0.0,
                    lo_open=True)
        checks.choice("distribution", self.distribution, DISTRIBUTIONS)
        check_form(self.form)
        checks.choice("pad_friction_frame", self.pad_friction_frame, ("literal", "tangential"))
        return self

    def model_options(self) -> dict:
        """Keyword arguments of :func:`squeal.thesis.coupled.coupled_model` (not the modulus)."""
        d = asdict(self)
        d.pop("pad_modulus")
        return d


class _StructureView:
    """The model with another structure (K_s, M): what :func:`component_basis` reads."""

    def __init__(self, model, K_struct, M):
        self.K_struct, self.M = K_struct, M
        self.n_dof = K_struct.shape[0]
        self.interface_operators = model.interface_operators
        self.interface_dofs = model.interface_dofs
        self.K_normal_unit, self.K_friction_unit = model.K_normal_unit, model.K_friction_unit
        self._model = model

    def component_dofs(self):
        return self._model.component_dofs()

    def grounded(self):
        return self._model.grounded()


def energy_shares(M, v, component_dofs: dict) -> dict:
    r"""Kinetic-energy share of each component: :math:`v_c^H M_{cc} v_c / v^H M v`.

    ``M`` is block-diagonal over the components (disc, inboard, outboard pad), so
    the shares sum to 1.

    Examples
    --------
    >>> import numpy as np
    >>> energy_shares(np.eye(3), np.array([1.0, 1.0, 0.0]), {"a": [0], "b": [1, 2]})
    {'a': 0.5, 'b': 0.5}
    """
    v = np.asarray(v, complex)
    Mv = M @ v
    tot = float(np.real(np.vdot(v, Mv)))
    return {c: float(np.real(np.vdot(v[d], Mv[d]))) / tot for c, d in component_dofs.items()}


class LiveModel:
    """The coupled model at one :class:`Structure`, projected once (module docstring).

    Parameters
    ----------
    structure : Structure

    Attributes
    ----------
    structure : Structure
    model : CoupledModel
        The thesis model with the structure's options (its own kc and mu unused).
    basis : ModalBasis
    K0, Kn, Kmu, Mr : ndarray
        Projected structure, normal and friction interface (unit K_c, unit mu), mass.
    K_struct, M : sparse
        The structure in the model's DOFs (with the modulus factor applied).

    Examples
    --------
    >>> lm = LiveModel(Structure())
    >>> s = lm.eigenvalues(300e6, 0.4)
    >>> bool(np.all(np.diff(s.imag) >= 0))
    True
    """

    def __init__(self, structure: Structure):
        self.structure = structure.checked()
        self.model = coupled_model(**structure.model_options())
        m = self.model
        if structure.pad_modulus == 1.0:
            self.K_struct, self.M = m.K_struct, m.M
            self.basis = m.basis(BASIS_FMAX_HZ, _CUTOFF)
        else:
            self.K_struct, self.M = pad_modulus_structure(m, structure.pad_modulus)
            active = m.pairs["force_n"].to_numpy() > 0
            self.basis = component_basis(_StructureView(m, self.K_struct, self.M), BASIS_FMAX_HZ,
                                         _CUTOFF, active)
        b = self.basis
        self.K0 = b.reduce(self.K_struct)
        self.Kn = b.reduce(m.K_normal_unit)
        self.Kmu = b.reduce(m.K_friction_unit)
        self.Mr = b.reduce(self.M)

    def reduced_stiffness(self, kc: float, mu: float) -> np.ndarray:
        r""":math:`K_r = K_0 + K_c (K_n + \mu K_\mu)` (projected, dense)."""
        return self.K0 + kc * (self.Kn + mu * self.Kmu)

    def eigenvalues(self, kc: float, mu: float, band_hz=SOLVE_BAND_HZ) -> np.ndarray:
        """Complex eigenvalues ``s = sigma + j omega`` (1/s, rad/s) in the band at (K_c, mu)."""
        kc = checks.quantity("contact_stiffness", "kc (N/m)", kc)
        mu = checks.quantity("friction", "mu", mu)
        s, _ = complex_modes(self.reduced_stiffness(kc, mu), self.Mr, None, *band_hz,
                             vectors=False)
        return s

    def mode_vector(self, kc: float, mu: float, s: complex, iterations: int = 3) -> np.ndarray:
        r"""Eigenvector of eigenvalue ``s`` at (K_c, mu) in the model's DOFs, ``v^H M v = 1``.

        Inverse iteration on the projected system, :math:`(K_r + s^2 M_r)\,y = 0`,
        from a fixed start vector (one LU factorisation, a few solves), then
        :math:`v = \Phi y`.
        """
        A = self.reduced_stiffness(kc, mu) + s * s * self.Mr
        n = A.shape[0]
        with dense_blas_limit(n):
            lu = sla.lu_factor(A + (1e-12 * np.abs(A).max()) * np.eye(n), check_finite=False)
            y = np.linspace(1.0, 2.0, n).astype(complex)
            for _ in range(iterations):
                y = sla.lu_solve(lu, y, check_finite=False)
                y = y / np.linalg.norm(y)
        y = y / np.sqrt(np.real(np.vdot(y, self.Mr @ y)))
        return self.basis.expand(y)

    def family(self, param: str, kc: float, mu: float) -> LinearFamily:
        """The projected family ``K0 + p K1`` over ``'kc'`` (at ``mu``) or ``'mu'`` (at ``kc``)."""
        if param == "kc":
            return LinearFamily(self.K0, self.Kn + mu * self.Kmu, self.Mr)
        if param == "mu":
            return LinearFamily(self.K0 + kc * self.Kn, kc * self.Kmu, self.Mr)
        raise ValueError(f"param must be 'kc' or 'mu', got {param!r}")

    def locus(self, param: str, kc: float, mu: float, values=None) -> ca.CoupledSweep:
        """A tracked sweep over ``param`` at the other parameter's value (a ``CoupledSweep``).

        ``values`` default :data:`KC_LOCUS_N_PER_M` (N/m) or :data:`MU_LOCUS`.
        Eigenvectors are kept in basis coordinates (``sw.vectors`` expands them).
        """
        if values is None:
            values = KC_LOCUS_N_PER_M if param == "kc" else MU_LOCUS
        values = np.asarray(values, float)
        res = sweep(self.family(param, kc, mu), values, fmin_hz=SOLVE_BAND_HZ[0],
                    fmax_hz=SOLVE_BAND_HZ[1], keep_vectors=True)
        return ca.CoupledSweep(self.model, param, values, res, self.basis)

    def energy_shares(self, v) -> dict:
        """Kinetic-energy shares of disc, inboard and outboard pad of a mode (:func:`energy_shares`)."""
        return energy_shares(self.M, v, self.model.component_dofs())
