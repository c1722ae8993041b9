r"""Round-off robustness checks: the same sweep on perturbed and reordered matrices (issue 17).

A printed verdict must not depend on round-off.  :func:`perturbed_sweep` repeats
the projected sweep of :func:`squeal.thesis.coupled_analysis.sweep_kc` with

* the reduced stiffness and mass matrices (``Phi^T K0 Phi``, ``Phi^T K1 Phi``,
  ``Phi^T M Phi``) multiplied entrywise by ``1 + rel * S``, ``S`` symmetric
  with standard normal entries (a fixed seed): the size of the differences that
  another BLAS kernel, thread count or summation order makes anywhere upstream
  (assembly, the component modes, the projection);
* optionally the basis coordinates permuted (the basis columns reordered), which
  reorders every dense eigen-solve the way a renumbered model would.

The result is a regular :class:`~squeal.thesis.coupled_analysis.CoupledSweep`
(its basis carries the permuted columns, so vectors expand to the model's own
DOFs), so every table of the book can be rebuilt from it.
"""

from __future__ import annotations

import numpy as np

from squeal.io import checks
from squeal.solve.projection import LinearFamily, ModalBasis
from squeal.solve.sweeps import sweep
from squeal.thesis import coupled_analysis as ca

__all__ = ["perturbed_sweep"]


def _noisy(A, rel, rng):
    if A is None:
        return None
    S = rng.standard_normal(A.shape)
    return A * (1.0 + rel * 0.5 * (S + S.T))


def perturbed_sweep(model, values=ca.THESIS_KC_N_PER_M, *, param="kc", rel=1e-10, seed=0,
                    permute=False, band_hz=ca.TRACK_BAND_HZ, cutoff_factor=3.0) -> ca.CoupledSweep:
    """The projected sweep of ``model`` over ``values`` on perturbed, optionally permuted matrices.

    Parameters
    ----------
    model : CoupledModel
    values : array_like
        K_c (N/m) or mu values, as :func:`squeal.thesis.coupled_analysis.sweep_kc` / ``sweep_mu``.
    param : {'kc', 'mu'}
    rel : float
        Relative size of the symmetric entrywise noise (0: none), 0 <= rel <= 1e-3.
    seed : int
        Seed of the noise and of the permutation.
    permute : bool
        Reorder the basis coordinates by a random permutation.

    Returns
    -------
    CoupledSweep
    """
    checks.choice("param", param, ("kc", "mu"))
    rel = checks.real("rel", rel, 0.0, 1e-3)
    checks.flag("permute", permute)
    values = np.asarray(values, float)
    band_hz = checks.band("band_hz", band_hz)
    basis = model.basis(max(band_hz[1], ca.BAND_HZ[1]), cutoff_factor)
    fam = basis.reduce_family(model.family(param))
    rng = np.random.default_rng(seed)
    p = rng.permutation(basis.size) if permute else np.arange(basis.size)
    ix = np.ix_(p, p)
    K0, K1, M = (_noisy(A[ix], rel, rng) for A in (fam.K0, fam.K1, fam.M))
    C = None if fam.C is None else fam.C[ix]
    pb = ModalBasis(basis.Phi[:, p], basis.omega, basis.n_modes, basis.n_static, basis.cutoff_hz,
                    basis.Mr[ix], basis.M)
    res = sweep(LinearFamily(K0, K1, M, C), values, fmin_hz=band_hz[0], fmax_hz=band_hz[1],
                keep_vectors=True)
    return ca.CoupledSweep(model, param, values, res, pb)
