"""The 68 k-DOF model (full, disc x8, pads x2): build and projection basis, block Lanczos against ARPACK.

Run by ``make bench`` (``benchmarks/run.py``) or alone (``--repeats 3``). The basis is built
``repeats`` times with the block shift-invert Lanczos of ``squeal.solve.modal._block_lanczos``
(components of at least ``BLOCK_MIN_DOF`` DOFs, i.e. the refined disc) and as many times with
ARPACK for every component (``BLOCK_MIN_DOF`` raised), alternating, so that both see the same
load of the machine; medians of wall and CPU (process) time, the load average before and after,
and the largest relative difference of the two bases' natural frequencies. ``factorisations``
times, on the refined disc's ``K - sigma M`` at the band top, SuperLU (symmetric mode, minimum
degree: what the package uses) and, when ``pypardiso`` is importable (it is not a dependency),
MKL PARDISO (real symmetric indefinite, whose inertia gives the same Sturm count), CPU times.
"""

from __future__ import annotations

import argparse
import os
import statistics
import time

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

import squeal.solve.modal as md
from squeal.thesis.coupled import coupled_model

try:
    import pypardiso
except ImportError:                       # optional: only for the side-by-side factorisation
    pypardiso = None

__all__ = ["bench_basis", "factorisations"]


def _load():
    return "load average " + " ".join(f"{x:.2f}" for x in os.getloadavg())


def _model():
    return coupled_model(kc=250e6, form="full", disc_refine=8, pad_refine=2)


def bench_basis(repeats=3):
    """Median build and basis times, block Lanczos vs ARPACK (a dict of results)."""
    t0, c0 = time.perf_counter(), time.process_time()
    m = _model()
    out = dict(n_dof=m.n_dof, build_s=time.perf_counter() - t0, build_cpu_s=time.process_time() - c0,
               load_before=_load())
    keep = md.BLOCK_MIN_DOF
    times = {"block": ([], []), "arpack": ([], [])}
    bases = {}
    try:
        for _ in range(repeats):
            for name, lim in (("block", keep), ("arpack", 10**12)):
                md.BLOCK_MIN_DOF = lim
                m.clear_cache()
                t, c = time.perf_counter(), time.process_time()
                bases[name] = m.basis()
                times[name][0].append(time.perf_counter() - t)
                times[name][1].append(time.process_time() - c)
    finally:
        md.BLOCK_MIN_DOF = keep
    for name, (w, c) in times.items():
        out[f"basis_{name}_s"] = statistics.median(w)
        out[f"basis_{name}_cpu_s"] = statistics.median(c)
    a, b = bases["block"].omega, bases["arpack"].omega
    out["max_rel_domega"] = float(np.max(np.abs(a - b) / b)) if a.size == b.size else float("nan")
    out["load_after"] = _load()
    return out


def factorisations(repeats=3, cutoff_hz=33000.0):
    """CPU seconds of factorising and of solving (1 and 16 right-hand sides) the refined disc matrix."""
    m = _model()
    d = m.component_dofs()["disc"]
    K, M = m.K_struct[d][:, d], m.M[d][:, d]
    A = (K - (2 * np.pi * cutoff_hz) ** 2 * M).tocsc()
    X = np.random.default_rng(0).standard_normal((A.shape[0], 16))
    rows = []

    def cpu(fn):
        ts, r = [], None
        for _ in range(repeats):
            c = time.process_time()
            r = fn()
            ts.append(time.process_time() - c)
        return statistics.median(ts), r

    tf, lu = cpu(lambda: spla.splu(A, permc_spec="MMD_AT_PLUS_A", diag_pivot_thresh=0.0,
                                   options=dict(SymmetricMode=True)))
    t1, _ = cpu(lambda: lu.solve(X[:, 0]))
    t16, _ = cpu(lambda: lu.solve(X))
    rows.append(dict(solver="SuperLU (scipy)", factor_s=tf, solve1_ms=1e3 * t1, solve16_per_rhs_ms=1e3 * t16 / 16,
                     negative_pivots=int(np.sum(lu.U.diagonal() < 0))))
    if pypardiso is not None:
        Au = sp.triu(A, format="csr")

        def fac():
            s = pypardiso.PyPardisoSolver(mtype=-2)
            s.factorize(Au)
            return s

        tf, s = cpu(fac)
        t1, _ = cpu(lambda: s.solve(Au, X[:, :1]))
        t16, _ = cpu(lambda: s.solve(Au, X))
        rows.append(dict(solver="PARDISO (MKL)", factor_s=tf, solve1_ms=1e3 * t1,
                         solve16_per_rhs_ms=1e3 * t16 / 16, negative_pivots=int(s.iparm[22])))
    return rows


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=3)
    args = ap.parse_args(argv)
    r = bench_basis(args.repeats)
    print(f"68 k-DOF model ({r['n_dof']} DOF): build {r['build_s']:.2f} s (CPU {r['build_cpu_s']:.2f} s); "
          f"basis, median of {args.repeats}: block Lanczos {r['basis_block_s']:.2f} s (CPU "
          f"{r['basis_block_cpu_s']:.2f} s), ARPACK {r['basis_arpack_s']:.2f} s (CPU {r['basis_arpack_cpu_s']:.2f} s);"
          f" max relative difference of the frequencies {r['max_rel_domega']:.1e}; {r['load_before']} before, "
          f"{r['load_after']} after")
    for row in factorisations(args.repeats):
        print("  " + ", ".join(f"{k} {v:.3g}" if isinstance(v, float) else f"{k} {v}" for k, v in row.items()))


if __name__ == "__main__":
    main()
