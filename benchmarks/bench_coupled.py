"""Benchmark of the coupled pad-disc CEA on the thesis model (squeal.thesis.coupled, Ch 7).

Call :func:`bench_coupled` or run this file.  On the baseline model (K_c = 350 MN/m,
K_s = 24 MN/m, mu = 0.4, 2598 free DOFs) it reports, as medians of repeated runs:

* one direct solve over 2-11 kHz (sparse shift-invert on the full matrices,
  ``form='full'``),
* the one-off cost of the projection basis (component modes + interface vectors),
* one projected point (the reduced family evaluated once: a small dense eigenproblem),
* the full thesis sweep, 12 K_c values x 3 support stiffnesses, projected and tracked
  (including the three bases),
* the direct/projected time ratio and the largest eigenvalue differences between the
  two paths over the sweep at K_s = 24 MN/m.

:func:`bench_coupled_reduced` does the same for the substructured model
(``form='reduced'``, 794 master DOFs): the Guyan reduction (with and without
the full assembly), one direct solve (sparse shift-invert and, for comparison,
dense LAPACK), the basis, one projected point and the projected 12-point sweep,
with the projected-direct differences over that sweep.

Set ``OPENBLAS_NUM_THREADS=1`` before starting Python on a shared machine.
"""

from __future__ import annotations

import numpy as np
from timing import median_time  # noqa: E402  (benchmarks/timing.py)

from squeal.solve.cea import complex_modes, match_modes
from squeal.thesis import coupled as cp
from squeal.thesis import coupled_analysis as ca

__all__ = ["bench_coupled", "bench_coupled_reduced"]


def bench_coupled(repeats=5, sweep_repeats=3, kc=350e6, cutoff_factor=3.0):
    """Time the direct and projected CEA of the thesis's coupled model.

    Returns
    -------
    dict
        ``n_dof, basis_size, n_modes_band, t_direct_s, t_basis_s, t_projected_point_s,
        ratio_direct_to_point, t_sweep_12x3_s, max_dsigma, max_df_hz, max_abs_ds``
        (eigenvalue differences projected - direct over the 12-point sweep at
        K_s = 24 MN/m; sigma in 1/s).
    """
    model = cp.coupled_model(kc=kc, form="full")
    t_direct, (sd, _) = median_time(lambda: model.complex_modes(), repeats)

    def new_basis():
        _clear_caches()
        m = cp.coupled_model(kc=kc, form="full")
        return m, m.basis(cutoff_factor=cutoff_factor)

    t_basis, (model, basis) = median_time(new_basis, max(1, repeats // 2))
    fam = model.reduced_family(cutoff_factor=cutoff_factor)
    wide = dict(fmin_hz=0.9 * 2000.0, fmax_hz=1.1 * 11000.0)
    t_point, _ = median_time(lambda: complex_modes(*fam(kc), **wide), repeats)

    def full_sweep():
        _clear_caches()
        return [ca.sweep_kc(ca.THESIS_KC_N_PER_M, ks=ks, form="full")
                for ks in ca.THESIS_KS_N_PER_M]

    t_sweep, sweeps = median_time(full_sweep, sweep_repeats)
    sw24 = sweeps[1]
    ds = _sweep_differences(sw24.model, sw24)
    return dict(n_dof=model.n_dof, basis_size=basis.size, n_modes_band=int(sd.size),
                t_direct_s=t_direct, t_basis_s=t_basis, t_projected_point_s=t_point,
                ratio_direct_to_point=t_direct / t_point, t_sweep_12x3_s=t_sweep,
                max_dsigma=float(np.abs(ds.real).max()),
                max_df_hz=float(np.abs(ds.imag).max() / (2 * np.pi)),
                max_abs_ds=float(np.abs(ds).max()))


def _clear_caches():
    cp.clear_caches()


def _sweep_differences(model, sw):
    """Projected - direct eigenvalues over a K_c sweep, in the 2-11 kHz band."""
    ds = []
    for pt, k in enumerate(sw.values):
        sdir, _ = model.complex_modes(kc=k, vectors=False)
        s = sw.result.modes[pt][0]
        s = s[(s.imag >= 2000 * 2 * np.pi) & (s.imag <= 11000 * 2 * np.pi)]
        i, j = match_modes(sdir, s)
        ds.append(s[j] - sdir[i])
    return np.concatenate(ds)


def bench_coupled_reduced(repeats=5, kc=350e6, cutoff_factor=3.0):
    """Time the reduced (Guyan superelement) coupled model.

    Returns
    -------
    dict
        ``n_dof, basis_size, n_modes_band, t_build_total_s`` (assembly + reduction, caches
        cleared), ``t_reduction_s`` (reduction only, full structure cached),
        ``t_direct_s`` (sparse shift-invert, the default), ``t_direct_dense_s`` (dense
        LAPACK), ``t_basis_s, t_projected_point_s, t_sweep_12_s`` (projected, tracked,
        basis cached), ``max_dsigma, max_df_hz`` over that sweep.
    """
    opts = dict(kc=kc, form="reduced")

    def build_all():
        _clear_caches()
        return cp.coupled_model(**opts)

    def build_reduction():
        cp.clear_caches(structures=False)
        return cp.coupled_model(**opts)

    t_total, _ = median_time(build_all, max(1, repeats // 2))
    t_red, model = median_time(build_reduction, repeats)
    t_direct, (sd, _) = median_time(lambda: model.complex_modes(), repeats)
    t_dense, _ = median_time(lambda: model.complex_modes(dense_max=model.n_dof), repeats)

    def new_basis():
        model.clear_cache()
        return model.basis(cutoff_factor=cutoff_factor)

    t_basis, basis = median_time(new_basis, repeats)
    fam = model.reduced_family(cutoff_factor=cutoff_factor)
    wide = dict(fmin_hz=0.9 * 2000.0, fmax_hz=1.1 * 11000.0)
    t_point, _ = median_time(lambda: complex_modes(*fam(kc), **wide), repeats)
    t_sweep, sw = median_time(lambda: ca.sweep_kc(ca.THESIS_KC_N_PER_M, model=model), repeats)
    ds = _sweep_differences(model, sw)
    return dict(n_dof=model.n_dof, basis_size=basis.size, n_modes_band=int(sd.size),
                t_build_total_s=t_total, t_reduction_s=t_red, t_direct_s=t_direct,
                t_direct_dense_s=t_dense, t_basis_s=t_basis, t_projected_point_s=t_point,
                t_sweep_12_s=t_sweep, max_dsigma=float(np.abs(ds.real).max()),
                max_df_hz=float(np.abs(ds.imag).max() / (2 * np.pi)))


def _print(title, res):
    print(title)
    for k, v in res.items():
        print(f"  {k:24s} {v:.4g}" if isinstance(v, float) else f"  {k:24s} {v}")


if __name__ == "__main__":
    _print("full model", bench_coupled())
    _print("reduced model (form='reduced')", bench_coupled_reduced())
