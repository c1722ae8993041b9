r"""The coupled disc + pads model of a brake: the generic part of every model (thesis Ch 7 or yours).

A :class:`BrakeModel` holds a structure (stiffness :math:`K_s`, mass :math:`M`,
block-diagonal over the components disc and pads) and the interface at unit
total contact stiffness and unit friction coefficient, and solves the
linearised equation of motion of the thesis (eq 3.64, no damping)

.. math::  M \ddot u + \big(K_s + K_c\,(\hat K_n + \mu \hat K_\mu)\big) u = 0 .

Subclasses set the attributes (the thesis's :class:`squeal.thesis.coupled.CoupledModel`,
full or Guyan-reduced; :class:`squeal.brake.build.OwnBrakeModel` from geometry
or mesh files); the methods here -- stiffness, families for sweeps, the
projection basis, complex modes, expansion to nodal fields -- are shared.

Attributes a subclass sets
    ``options`` (with ``kc``, ``mu``), ``mesh``, ``system`` (free-DOF partition of
    the full structure), ``pairs`` (with ``force_n``), ``K_struct``, ``M``,
    ``K_normal_unit``, ``K_friction_unit``, ``interface_dofs`` (n_pairs, 4),
    ``interface_operators`` (``(G_y, G_z)`` or None for node-to-node pairs) and
    ``_st``, the space it works in (``T`` (None: identity), ``masters``,
    ``labels``, ``comp``, ``cache``).
"""

from __future__ import annotations

import functools

import numpy as np
import scipy.sparse as sp

from squeal.brake.interface import interface_load_patterns
from squeal.io import checks
from squeal.solve.cea import complex_modes
from squeal.solve.projection import LinearFamily, interface_loads
from squeal.solve.projection import component_basis as projected_component_basis

__all__ = ["BrakeModel", "component_basis", "interface_load_matrix", "STATIC_TOL"]

#: Singular-value tolerance of the interface-vector compression of :func:`component_basis`
#: on a refined interface (strain-energy singular values below STATIC_TOL x the largest are
#: dropped); the node-to-node pair patterns of the deck's interface are kept whole.
STATIC_TOL = 1e-3


def _nonneg_kc(v):
    return checks.real("kc", v, 0.0, unit="N/m")


def interface_load_matrix(model, active):
    """Interface load patterns of the loaded pairs: normal and friction of each (interleaved)."""
    G = model.interface_operators
    if G is None:
        return interface_loads(model.n_dof, pairs=model.interface_dofs[active])
    return interface_load_patterns(G, active)


def component_basis(model, fmax_hz, cutoff_factor, active):
    """Component modes + interface residual-flexibility vectors (see :meth:`BrakeModel.basis`).

    :func:`squeal.solve.projection.component_basis`: each component factorised
    once at the static shift (Sturm count, Lanczos shift and static solves).  The
    interface vectors are those of the pair patterns for node-to-node pairs (the
    deck's interface, results unchanged); for an interface of disc points beneath
    the pad nodes (a refined pad, an own brake; ``interface_operators``) those of
    the modal interface forces ``K_n phi``, ``K_mu phi`` of the basis modes when
    they are fewer (``interface='auto'``), compressed to strain-energy singular
    values >= ``STATIC_TOL`` of the largest.
    """
    if not (np.isfinite(fmax_hz) and fmax_hz > 0 and cutoff_factor >= 1):
        raise ValueError("need fmax_hz > 0 and cutoff_factor >= 1")
    L = interface_load_matrix(model, active)
    return projected_component_basis(
        model.K_struct, model.M, cutoff_factor * fmax_hz, L,
        components=list(model.component_dofs().values()),
        static_shift_hz=0.0 if model.grounded() else 0.05 * fmax_hz, static_tol=STATIC_TOL,
        coupling=[model.K_normal_unit, model.K_friction_unit],
        interface="pairs" if model.interface_operators is None else "auto")


class BrakeModel:
    """The generic coupled model (module docstring); not built directly."""

    def grounded(self) -> bool:
        """True if K_s is non-singular (supports and abutments hold the pads, the disc is held)."""
        return True

    @property
    def n_dof(self) -> int:
        """Number of DOFs of the model (the reduced ones for ``form='reduced'``)."""
        return self.K_struct.shape[0]

    def stiffness(self, kc=None, mu=None) -> sp.csr_matrix:
        """``K_s + kc (K_n + mu K_mu)`` (defaults: the model's kc and mu)."""
        kc = self.options.kc if kc is None else _nonneg_kc(kc)
        mu = self.options.mu if mu is None else checks.quantity("friction", "mu", mu)
        return (self.K_struct + kc * (self.K_normal_unit + mu * self.K_friction_unit)).tocsr()

    @property
    def K(self) -> sp.csr_matrix:
        """Coupled (unsymmetric) stiffness at the model's kc and mu."""
        return self.stiffness()

    def family(self, param="kc") -> LinearFamily:
        """``K(p) = K0 + p K1`` for a sweep of ``'kc'`` (N/m, mu fixed) or ``'mu'`` (kc fixed).

        Each parameter value is checked (:mod:`squeal.io.checks`: K_c >= 0 N/m and
        plausible unless the model was built with ``allow_extreme=True``;
        0 <= mu < 1) when the family is called and, by :func:`squeal.sweep`,
        before any point is solved.
        """
        o = self.options
        if param == "kc":
            return LinearFamily(self.K_struct, self.K_normal_unit + o.mu * self.K_friction_unit,
                                self.M, check=functools.partial(
                                    checks.quantity, "contact_stiffness", "kc",
                                    allow_extreme=getattr(o, "allow_extreme", False)))
        if param == "mu":
            return LinearFamily(self.K_struct + o.kc * self.K_normal_unit,
                                o.kc * self.K_friction_unit, self.M,
                                check=functools.partial(checks.quantity, "friction", "mu"))
        raise ValueError(f"param must be 'kc' or 'mu', got {param!r}")

    def basis(self, fmax_hz=11000.0, cutoff_factor=3.0):
        """Projection basis (cached; independent of kc and mu).

        Component modes -- the real modes of the disc and of each pad on its
        springs (``K_s`` is block-diagonal over the three components; for the
        reduced model the modes of the superelements) up to
        ``cutoff_factor * fmax_hz`` -- plus the residual-flexibility vectors
        ``[K_s^-1 - Phi Lambda^-1 Phi^T] L`` of the two force patterns of every
        loaded interface pair (normal ``e_z1 - e_z2``, friction ``e_y1 - e_y2``;
        they span every force the interface elements can apply,
        :func:`squeal.solve.projection.interface_loads`), M-orthonormalised
        (:class:`squeal.solve.projection.ModalBasis`).  Pairs with zero contact force
        (``k_i = 0`` for every K_c) are left out, so the basis depends on which
        pairs are in contact but not on kc or mu.  On a refined interface, where
        the modal interface forces of the basis modes are fewer than the pair
        patterns, those are used instead (and compressed; :func:`component_basis`):
        the basis then also depends on the force values (not on kc or mu).
        Default cutoff 3 x 11 kHz: projected eigenvalues within 0.1 1/s of the
        direct ones over the Ch 7 sweep (``tests/test_coupled.py``).
        """
        forces = self.pairs["force_n"].to_numpy()
        # the modal-force interface vectors of a refined interface depend on the forces
        key = ("basis", float(fmax_hz), float(cutoff_factor), forces.tobytes())
        active = forces > 0
        if key not in self._st.cache:
            self._st.cache[key] = component_basis(self, fmax_hz, cutoff_factor, active)
        return self._st.cache[key]

    def reduced_family(self, param="kc", fmax_hz=11000.0, cutoff_factor=3.0) -> LinearFamily:
        """:meth:`family` projected once on :meth:`basis` (small dense matrices)."""
        return self.basis(fmax_hz, cutoff_factor).reduce_family(self.family(param))

    def complex_modes(self, fmin_hz=2000.0, fmax_hz=11000.0, method="direct", *, kc=None,
                      mu=None, cutoff_factor=3.0, **kwargs):
        """Complex modes in the band, as :func:`squeal.solve.cea.complex_modes`.

        ``method='direct'``: sparse shift-invert on the model's own matrices
        (also for the 794-DOF reduced model, whose superelement blocks are
        dense: 0.1 s against 0.5 s for dense LAPACK, ``benchmarks/bench_coupled.py``);
        ``'projected'``: the cached :meth:`basis` (eigenvectors expanded to
        the model's DOFs).  Returns ``(s, V)``: ``s = sigma + j omega``
        (1/s, rad/s), ``V`` (n_dof, m) in the model's DOFs (:meth:`expand`
        maps reduced ones to every FE DOF).
        """
        K = self.stiffness(kc, mu)
        if method == "projected":
            kwargs.setdefault("basis", self.basis(max(fmax_hz, 11000.0), cutoff_factor))
        return complex_modes(K, self.M, None, fmin_hz, fmax_hz, method, **kwargs)

    # ------------------------------------------------------------------ lookups
    def expand(self, V) -> np.ndarray:
        """Full free-set vectors of model vectors: ``u = T u_m`` (eq 4.5, F_s = 0), identity if full."""
        V = np.asarray(V)
        if V.shape[0] != self.n_dof:
            raise ValueError(f"V must have {self.n_dof} rows (model DOFs), got {V.shape[0]}")
        return V if self._st.T is None else self._st.T @ V

    def index(self, node_ids, dof) -> np.ndarray:
        """Model DOF indices of ``dof`` ('ux'..'rz', nodal axes) at ANSYS ``node_ids``.

        Raises ``ValueError`` for a fixed DOF or, in the reduced model, a slave DOF.
        """
        full = self.system.index(node_ids, dof)
        if self._st.T is None:
            return full
        g2r = np.full(self.system.K.shape[0], -1, np.int64)
        g2r[self._st.masters] = np.arange(self.n_dof)
        out = g2r[full]
        if np.any(out < 0):
            bad = np.atleast_1d(node_ids)[np.atleast_1d(out) < 0]
            raise ValueError(f"{dof} at nodes {bad[:5].tolist()} is not a master DOF of the "
                             "reduced model (form='reduced'); see dof_labels()")
        return out

    @property
    def cache(self) -> dict:
        """The cache of the structure the model works in: projection bases, free component modes.

        Shared by every model on the same structure (models differing only in
        kc, mu, distribution); :meth:`clear_cache` empties it.
        """
        return self._st.cache

    def clear_cache(self) -> None:
        """Empty :attr:`cache` (the next :meth:`basis` is computed anew)."""
        self._st.cache.clear()

    def dof_labels(self):
        """(ANSYS node id, DOF name) of every model DOF, as two arrays."""
        return self._st.labels[0].copy(), self._st.labels[1].copy()

    def nodal_field(self, V, frame="global") -> np.ndarray:
        """Per-node field (n_nodes, 6[, m]) of model vectors, expanded (NaN where absent)."""
        return self.system.nodal_field(self.expand(V), frame)

    def component_dofs(self) -> dict:
        """Model DOF indices of each component."""
        return {c: v.copy() for c, v in self._st.comp.items()}
