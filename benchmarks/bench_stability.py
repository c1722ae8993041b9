"""Benchmark of the CEA solver on a synthetic disc-and-pads lattice (squeal.physics.lumped).

Call :func:`bench_stability` (e.g. from ``benchmarks/run.py``) or run this file.
It reports, on the same friction-coupled system (thesis band 2–11 kHz):

* the direct sparse shift-invert solve (median of repeated runs),
* the one-off cost of the projection basis,
* a projected point two ways: projecting the full matrices each time
  (``complex_modes(..., method='projected')``) and the sweep path that projects a
  :class:`~squeal.solve.projection.LinearFamily` once (``basis.reduce_family``), so a
  point is one small dense eigenproblem,
* the direct/projected time ratio and the largest eigenvalue differences.

BLAS threads: on a shared machine set ``OPENBLAS_NUM_THREADS=1`` (or the MKL
equivalent) before starting Python; oversubscribed BLAS threads slow the dense
eigen-solves by an order of magnitude.
"""

from __future__ import annotations

import time

import numpy as np
from timing import median_time  # noqa: E402  (benchmarks/timing.py)

from squeal.physics.lumped import plate_pad_model
from squeal.solve.cea import complex_modes, match_modes
from squeal.solve.projection import LinearFamily, build_basis

__all__ = ["bench_stability"]



def bench_stability(refine=3, kc=4e8, mu=0.4, fmin_hz=2000.0, fmax_hz=11000.0, repeats=5,
                    cutoff_factor=1.5, enrichment="coupling"):
    """Time direct and projected CEA on ``plate_pad_model(refine=refine)``.

    Parameters
    ----------
    refine : int
        Lattice refinement (3 -> 3024 DOFs, 216 interface pairs).
    kc, mu : float
        Total contact stiffness per pad (N/m) and friction coefficient.
    enrichment : {'coupling', 'pairs'}
        Basis enrichment: modal interface forces (smaller basis) or all pair
        force patterns (the exact span of the interface forces).

    Returns
    -------
    dict
        ``n_dof, n_pairs, n_modes_band, n_unstable, t_direct_s, t_basis_s,
        basis_size, t_projected_full_s, t_projected_point_s, ratio_direct_to_point,
        max_abs_ds, max_dsigma, max_df_hz`` (``ds`` in 1/s).
    """
    m = plate_pad_model(refine=refine)
    K = m.K(kc, mu)
    t_direct, (sd, _) = median_time(
        lambda: complex_modes(K, m.M, fmin_hz=fmin_hz, fmax_hz=fmax_hz), repeats)
    Kn = m.K_interface(1.0, 0.0, part="normal")
    Kf = m.K_interface(1.0, 1.0, part="friction")
    if enrichment == "coupling":
        kw = dict(coupling=[Kn, Kf])
    elif enrichment == "pairs":
        kw = dict(pairs=m.pairs)
    else:
        raise ValueError(f"enrichment must be 'coupling' or 'pairs', got {enrichment!r}")
    t0 = time.perf_counter()
    basis = build_basis(m.K_struct, m.M, fmax_hz, cutoff_factor=cutoff_factor, **kw)
    t_basis = time.perf_counter() - t0
    wide = dict(fmin_hz=0.9 * fmin_hz, fmax_hz=1.1 * fmax_hz)
    t_full, _ = median_time(
        lambda: complex_modes(K, m.M, method="projected", basis=basis, **wide), repeats)
    fam = basis.reduce_family(LinearFamily(m.K_struct, Kn + mu * Kf, m.M))
    t_point, (sp_, _) = median_time(lambda: complex_modes(*fam(kc), **wide), repeats)
    i, j = match_modes(sd, sp_)
    ds = sp_[j] - sd[i]
    return dict(
        n_dof=m.n_dof, n_pairs=len(m.pairs), n_modes_band=int(sd.size),
        n_unstable=int(np.sum(sd.real > 1e-6 * np.abs(sd))),
        t_direct_s=t_direct, t_basis_s=t_basis, basis_size=basis.size,
        t_projected_full_s=t_full, t_projected_point_s=t_point,
        ratio_direct_to_point=t_direct / t_point,
        n_matched=int(i.size),
        max_abs_ds=float(np.max(np.abs(ds))), max_dsigma=float(np.max(np.abs(ds.real))),
        max_df_hz=float(np.max(np.abs(ds.imag)) / (2 * np.pi)),
    )


if __name__ == "__main__":
    for enr in ("coupling", "pairs"):
        res = bench_stability(enrichment=enr)
        print(f"enrichment = {enr}")
        for k, v in res.items():
            print(f"  {k:24s} {v:.4g}" if isinstance(v, float) else f"  {k:24s} {v}")
