"""Speed at scale: the coupled pad-disc model refined, DOF against time (issue 13 §5).

Call :func:`bench_scale` (``make bench`` does, through ``benchmarks/run.py``) or run this
file (``--levels 1,2,4,8 --repeats 3``).  For each refinement level of the *full* coupled
model (``form='full'``; disc segments and rings x q, pads split p x p x p where the
model supports it) it reports, as the median (and the minimum) of repeated runs:

* ``build``: the model from scratch (mesh, assembly, constraints; caches cleared),
* ``basis``: the projection basis (component modes + compressed interface vectors),
* ``direct``: one direct sparse complex eigen-solve, 2-11 kHz (one run on the largest
  levels: say so in the table, column ``rep_direct``),
* ``point``: one projected point (the reduced family evaluated at one K_c),
* ``sweep``: a 12-point K_c sweep on the cached basis (the family reduced once, then 12
  dense solves),

with the basis size and ``dsigma``, the largest |sigma_projected - sigma_direct| (1/s) of
the modes matched in 2-11 kHz at K_c = 250 MN/m (unstable modes in the band at every level).  Wall and CPU (process) times are both
given: the machine is shared, wall time is inflated by other processes, CPU time much less.
Growth exponents b of ``t = a n^b`` are fitted by least squares on log t against log n
(wall medians).  ``factorisation`` compares, on the same disc matrices ``K - sigma M``,
SuperLU with its default column ordering (COLAMD, the basis before this benchmark was
written) and with the symmetric-mode minimum-degree ordering on A + A^T (what the basis uses
now): a paired ratio, insensitive to the load of the machine.

Refined models: ``coupled_model(..., disc_refine=q, pad_refine=p)``.
"""

from __future__ import annotations

import argparse
import statistics
import time

import numpy as np
import pandas as pd
import scipy.sparse.linalg as spla

from squeal.solve.cea import complex_modes, match_modes
from squeal.thesis import coupled as cp

__all__ = ["bench_scale", "fit_exponents", "factorisation_ratio", "refined_model"]

KC = 250e6                      # several unstable modes in 2-11 kHz at every level
BAND = (2000.0, 11000.0)
WIDE = dict(fmin_hz=0.9 * BAND[0], fmax_hz=1.1 * BAND[1])
SWEEP_KC = np.arange(50e6, 650e6, 50e6)         # the thesis's 12 values, 50-600 MN/m


# ----------------------------------------------------------------------------- models
def refined_model(q=1, p=1, kc=KC, fresh=True):
    """The full coupled model with the disc refined q times and the pads p times."""
    if fresh:
        cp.clear_caches()
    return cp.coupled_model(kc=kc, form="full", disc_refine=q, pad_refine=p)


# ----------------------------------------------------------------------------- timing
def _times(fn, repeats):
    """(median wall, min wall, median CPU, last result) of ``repeats`` runs."""
    wall, cpu, out = [], [], None
    for _ in range(repeats):
        t0, c0 = time.perf_counter(), time.process_time()
        out = fn()
        wall.append(time.perf_counter() - t0)
        cpu.append(time.process_time() - c0)
    return statistics.median(wall), min(wall), statistics.median(cpu), out


def _sweep(model, basis):
    fam = basis.reduce_family(model.family("kc"))
    return [complex_modes(*fam(k), **WIDE, vectors=False)[0] for k in SWEEP_KC]


def _dsigma(sd, sp_):
    sel = (sp_.imag >= 2 * np.pi * BAND[0]) & (sp_.imag <= 2 * np.pi * BAND[1])
    i, j = match_modes(sd, sp_[sel])
    return float(np.abs(sp_[sel][j].real - sd[i].real).max()) if i.size else float("nan")


def bench_level(q, p=1, repeats=3, direct_repeats=None):
    """Times of one refinement level (see the module docstring); a dict."""
    row = dict(disc_refine=q, pad_refine=p)
    tb, tbmin, cb, model = _times(lambda: refined_model(q, p), repeats)
    row.update(n_dof=model.n_dof, build_s=tb, build_min_s=tbmin, build_cpu_s=cb)

    def new_basis():
        model.clear_cache()
        return model.basis()

    t, tmin, c, basis = _times(new_basis, repeats)
    row.update(basis_size=basis.size, n_static=basis.n_static, basis_s=t, basis_min_s=tmin,
               basis_cpu_s=c)
    nd = direct_repeats if direct_repeats is not None else (1 if model.n_dof > 30000 else repeats)
    t, tmin, c, (sd, _) = _times(lambda: model.complex_modes(*BAND, vectors=False), nd)
    row.update(direct_s=t, direct_min_s=tmin, direct_cpu_s=c, rep_direct=nd)
    fam = basis.reduce_family(model.family("kc"))
    t, tmin, c, (spj, _) = _times(lambda: complex_modes(*fam(KC), **WIDE), repeats)
    row.update(point_s=t, point_min_s=tmin, point_cpu_s=c)
    t, tmin, c, _ = _times(lambda: _sweep(model, basis), repeats)
    row.update(sweep12_s=t, sweep12_min_s=tmin, sweep12_cpu_s=c, dsigma=_dsigma(sd, spj))
    return row


def fit_exponents(table, cols=("build_s", "basis_s", "direct_s", "point_s", "sweep12_s")):
    """Least-squares slope of log t against log n_dof for each time column."""
    x = np.log(table["n_dof"].to_numpy(float))
    out = {}
    for c in cols:
        y = np.log(table[c].to_numpy(float))
        out[c] = float(np.polyfit(x, y, 1)[0]) if x.size >= 2 else float("nan")
    return pd.Series(out, name="exponent")


def factorisation_ratio(levels=(1, 2, 4, 8), repeats=3, cutoff_hz=33000.0):
    """Paired CPU times of SuperLU on the same disc matrix K - sigma M, two orderings.

    ``sigma`` at the band top (2 pi cutoff_hz)^2 (indefinite, as the Sturm count needs).
    Returns a DataFrame ``disc_dof, colamd_s, mmd_sym_s, ratio, nnz_colamd, nnz_mmd_sym``.
    """
    rows = []
    for q in levels:
        m = refined_model(q, 1)
        d = m.component_dofs()["disc"]
        K, M = m.K_struct[d][:, d], m.M[d][:, d]
        A = (K - (2 * np.pi * cutoff_hz) ** 2 * M).tocsc()
        res = {}
        for name, kw in (("colamd", {}), ("mmd_sym", dict(
                permc_spec="MMD_AT_PLUS_A", diag_pivot_thresh=0.0,
                options=dict(SymmetricMode=True)))):
            _, _, c, lu = _times(lambda kw=kw: spla.splu(A, **kw), repeats)
            res[name] = (c, lu.L.nnz + lu.U.nnz)
        rows.append(dict(disc_dof=A.shape[0], colamd_s=res["colamd"][0],
                         mmd_sym_s=res["mmd_sym"][0], ratio=res["colamd"][0] / res["mmd_sym"][0],
                         nnz_colamd=res["colamd"][1], nnz_mmd_sym=res["mmd_sym"][1]))
    return pd.DataFrame(rows)


def bench_scale(levels=None, repeats=3):
    """The DOF-versus-time table, the fitted exponents and the factorisation ratios.

    ``levels``: (disc_refine, pad_refine) pairs; default disc x1, x2, x4, x8 with pads x1,
    plus pads x2 where ``coupled_model`` supports ``pad_refine``.
    Returns ``(table, exponents, factorisation)``.
    """
    if levels is None:
        levels = [(1, 1), (2, 1), (4, 1), (8, 1), (2, 2), (8, 2)]
    rows = [bench_level(q, p, repeats) for q, p in levels]
    table = pd.DataFrame(rows).sort_values("n_dof", ignore_index=True)
    return table, fit_exponents(table), factorisation_ratio(
        sorted({q for q, _ in levels}), repeats)


def print_scale(table, exps, fact):
    pd.set_option("display.width", 220)
    pd.set_option("display.max_columns", None)
    cols = ["disc_refine", "pad_refine", "n_dof", "basis_size", "n_static", "build_s",
            "basis_s", "basis_min_s", "basis_cpu_s", "direct_s", "rep_direct", "point_s",
            "sweep12_s", "sweep12_min_s", "dsigma"]
    print(table[cols].to_string(index=False, float_format=lambda v: f"{v:.3g}"))
    print("\nfitted growth exponents b (t ~ n_dof^b, log-log least squares on wall medians):")
    print(exps.to_string(float_format=lambda v: f"{v:.2f}"))
    print("\nSuperLU on the same disc matrices (CPU s): default COLAMD vs symmetric-mode MMD(A+A^T):")
    print(fact.to_string(index=False, float_format=lambda v: f"{v:.3g}"))


def _parse_levels(s):
    out = []
    for tok in s.split(","):
        q, _, p = tok.partition("x")
        out.append((int(q), int(p) if p else 1))
    return out


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--levels", default=None, help="e.g. 1,2,4,8 or 2x2,4x2 (disc x pads)")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--csv", default=None, help="also write the table to this CSV file")
    a = ap.parse_args()
    tab, ex, fa = bench_scale(_parse_levels(a.levels) if a.levels else None, a.repeats)
    print_scale(tab, ex, fa)
    if a.csv:
        tab.to_csv(a.csv, index=False)
