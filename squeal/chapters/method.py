r"""The Method page: the interface element, complex eigenvalues, mode coupling, the projection.

The page ``book/method.ipynb`` explains the thesis's method (Ch 3) with the package's own
pieces; this module gathers what it shows so that the page only calls ``squeal``.

``element_matrices``
    The friction interface element of §3.5.1 for one node pair: the force matrix the
    thesis prints (eqs 3.17/3.18) and its contribution to the stiffness, split into the
    symmetric normal spring and the unsymmetric friction part (eq 3.64).
``two_dof_locus``
    Complex eigenvalues of the two-degree-of-freedom mode-coupling model
    (:class:`squeal.physics.lumped.HoffmannModel`) over a friction sweep, from the
    general complex eigen-solver and, beside it, from the model's closed form.
``projection_error``
    Largest difference between projected and direct complex eigenvalues of the thesis's
    coupled model (Ch 7) over a K_c sweep: the measured accuracy of the projection basis
    of :mod:`squeal.solve.projection`.
``from_ansys``, ``to_ansys``
    The conventions of :mod:`squeal.solve.cea` (the thesis's printed "real + j f" form).
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from squeal.fe.elements.interface import friction_part, normal_part, thesis_force_matrix
from squeal.physics.lumped import HoffmannModel
from squeal.solve.cea import complex_modes, from_ansys, match_modes, to_ansys
from squeal.solve.projection import ModalBasis
from squeal.thesis.coupled import coupled_model
from squeal.thesis.coupled_analysis import THESIS_KC_N_PER_M

__all__ = ["DOF_NAMES", "element_matrices", "two_dof_model", "two_dof_locus", "projection_error",
           "from_ansys", "to_ansys"]

#: DOF order of one interface element: (disc-y, disc-z, pad-y, pad-z) (§3.5.1).
DOF_NAMES = ("y1 (disc)", "z1 (disc)", "y2 (pad)", "z2 (pad)")


def element_matrices(k: float = 1.0, mu: float = 0.4, side: str = "outboard") -> dict:
    r"""The interface element of one node pair, as printed and as assembled.

    Parameters
    ----------
    k : float
        Nodal contact stiffness :math:`k_c` (N/m), >= 0.
    mu : float
        Friction coefficient, >= 0.
    side : {'outboard', 'inboard'}
        Eq 3.17 (outboard pad) or eq 3.18 (inboard pad).

    Returns
    -------
    dict of DataFrame
        ``'force'``: :math:`K_r` with :math:`f = K_r u` (eq 3.17/3.18);
        ``'stiffness'``: :math:`K^e = -K_r` added to the structural stiffness (eq 3.64);
        ``'normal'`` and ``'friction'``: its symmetric and unsymmetric parts. Rows and
        columns are labelled by :data:`DOF_NAMES`.
    """
    def frame(a):
        return pd.DataFrame(a[0], index=DOF_NAMES, columns=DOF_NAMES)

    force = thesis_force_matrix(k, mu, side) + 0.0  # + 0.0: no signed zeros on the page
    return {"force": frame(force), "stiffness": frame(-force), "normal": frame(normal_part(k)),
            "friction": frame(friction_part(k, mu, side))}


def two_dof_model() -> HoffmannModel:
    """The two-DOF mode-coupling model with its default (illustrative) parameters."""
    return HoffmannModel()


def two_dof_locus(mu_values, model: HoffmannModel | None = None) -> pd.DataFrame:
    r"""Eigenvalues ``s = sigma + j omega`` of the two-DOF model over a friction sweep.

    Each point is solved by :func:`squeal.solve.cea.complex_modes` (dense) on
    ``M s^2 + K(mu) = 0``; the closed form of :meth:`HoffmannModel.eigenvalues` is returned
    beside it as a check.

    Parameters
    ----------
    mu_values : array_like
        Friction coefficients, >= 0.
    model : HoffmannModel, optional
        Default :func:`two_dof_model`.

    Returns
    -------
    DataFrame
        ``mu, branch (0, 1 by frequency), sigma (1/s), omega (rad/s), sigma_closed,
        omega_closed``.
    """
    model = two_dof_model() if model is None else model
    mu_values = np.asarray(mu_values, dtype=float)
    if mu_values.ndim != 1 or not np.all(np.isfinite(mu_values)) or np.any(mu_values < 0):
        raise ValueError("mu_values must be a 1-D array of finite friction coefficients >= 0")
    rows = []
    for mu in mu_values:
        s, _ = complex_modes(model.K(mu), model.M, model.C, vectors=False)
        s = s[np.lexsort((s.real, s.imag))]
        closed = model.eigenvalues(mu)
        for b in range(2):
            rows.append({"mu": mu, "branch": b, "sigma": s[b].real, "omega": s[b].imag,
                         "sigma_closed": closed[b].real, "omega_closed": closed[b].imag})
    return pd.DataFrame(rows)


def _modes_only(b: ModalBasis) -> ModalBasis:
    """The same basis without its interface vectors (its first ``n_modes`` columns)."""
    m = b.n_modes
    return ModalBasis(b.Phi[:, :m], b.omega, m, 0, b.cutoff_hz, b.Mr[:m, :m], b.M)


def projection_error(kc_values=THESIS_KC_N_PER_M, cutoff_factors=(1.0, 1.5, 3.0),
                     fmin_hz=2000.0, fmax_hz=11000.0, modes_only=(3.0,),
                     **model_options) -> pd.DataFrame:
    r"""Projected against direct complex eigenvalues of the coupled model over a K_c sweep.

    For each basis (component modes up to ``cutoff_factor * fmax_hz`` plus the interface
    residual-flexibility vectors, :meth:`squeal.thesis.coupled.CoupledModel.basis`) every
    direct eigenvalue in the band is paired with its projected one
    (:func:`squeal.solve.cea.match_modes`) and the largest differences are kept.

    Parameters
    ----------
    kc_values : array_like
        Total contact stiffnesses K_c (N/m); default the thesis's 50-600 MN/m grid (§7.3.1).
    cutoff_factors : sequence of float
        Basis cut-offs as multiples of ``fmax_hz``.
    modes_only : sequence of float
        Cut-offs at which the basis is also tried without its interface vectors (real
        component modes alone).
    fmin_hz, fmax_hz : float
        Band of the comparison (the thesis's 2-11 kHz, Appendix II).
    **model_options
        Passed to :func:`squeal.thesis.coupled.coupled_model` (default: the as-run model).

    Returns
    -------
    DataFrame
        One row per basis: ``cutoff_khz, modes, interface_vectors, basis_size,
        eigenvalues`` (compared, all K_c), ``max_dsigma`` (1/s), ``max_df_hz``,
        ``max_rel_ds`` (``|Δs| / |s|``).
    """
    kc_values = np.asarray(kc_values, dtype=float)
    if kc_values.ndim != 1 or kc_values.size == 0 or np.any(kc_values <= 0):
        raise ValueError("kc_values must be a non-empty 1-D array of stiffnesses > 0 (N/m)")
    if not 0 <= fmin_hz < fmax_hz:
        raise ValueError(f"need 0 <= fmin_hz < fmax_hz, got {fmin_hz}, {fmax_hz}")
    model = coupled_model(**model_options)
    direct = {kc: model.complex_modes(fmin_hz, fmax_hz, kc=kc, vectors=False)[0]
              for kc in kc_values}
    bases = [(cf, _modes_only(model.basis(fmax_hz, cf))) for cf in modes_only]
    bases += [(cf, model.basis(fmax_hz, cf)) for cf in cutoff_factors]
    family = model.family("kc")
    rows = []
    for cf, b in bases:
        fam = b.reduce_family(family)
        n, ds, df, rel = 0, 0.0, 0.0, 0.0
        for kc, sd in direct.items():
            # a slightly wider band, so that a mode at the band edge still finds its partner
            s, _ = complex_modes(*fam(kc), fmin_hz=0.9 * fmin_hz, fmax_hz=1.05 * fmax_hz,
                                 vectors=False)
            i, j = match_modes(sd, s)
            d = s[j] - sd[i]
            n += len(i)
            ds = max(ds, float(np.abs(d.real).max()))
            df = max(df, float(np.abs(d.imag).max() / (2 * np.pi)))
            rel = max(rel, float((np.abs(d) / np.abs(sd[i])).max()))
        rows.append({"cutoff_khz": cf * fmax_hz / 1e3, "modes": b.n_modes,
                     "interface_vectors": b.n_static, "basis_size": b.size, "eigenvalues": n,
                     "max_dsigma": ds, "max_df_hz": df, "max_rel_ds": rel})
    return pd.DataFrame(rows)
