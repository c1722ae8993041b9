"""Probability-of-instability study: Sobol samples of the thesis model, serial / 2-process pool / dask.

Prints the time to build the per-level projection bases (8 friction-material levels) and the
median time of the same ``n`` samples run serially, on a 2-process pool and on a local
2-worker dask cluster (``distributed``; what is shared is sent once per worker, the samples
in batches: ``squeal.solve.sweeps``), the speed-ups over serial, and the band probabilities.
The machine is shared: the load average is printed with the times (a loaded machine shrinks
the speed-ups: with more runnable processes than cores a second process gains little).

    OPENBLAS_NUM_THREADS=1 .venv/bin/python benchmarks/bench_probability.py [n_samples] [repeats]
"""

from __future__ import annotations

import os
import sys
import time
from concurrent.futures import ProcessPoolExecutor

import pandas as pd
from timing import median_time  # noqa: E402  (benchmarks/timing.py)

from squeal.chapters.beyond import probability as pr

try:
    from distributed import Client, LocalCluster
except ImportError:                       # the optional 'cluster' extra
    Client = LocalCluster = None


def _load():
    return " ".join(f"{x:.2f}" for x in os.getloadavg())


def main(n=256, repeats=1):
    print(f"load average before: {_load()}")
    t0 = time.perf_counter()
    pm = pr.ProbabilityModel()
    t_build = time.perf_counter() - t0
    print(f"bases for {pr.N_LEVELS} levels: {t_build:.1f} s (sizes {[L['size'] for L in pm.levels]})")
    t_ser, (smp, tab) = median_time(lambda: pr.run_samples(n, pm=pm), repeats)
    print(f"{n} samples serial: {t_ser:.1f} s ({1e3 * t_ser / n:.0f} ms/sample); load {_load()}",
          flush=True)
    with ProcessPoolExecutor(2) as ex:
        pr.run_samples(4, executor=ex, pm=pm)                     # start the processes
        t_pool, _ = median_time(lambda: pr.run_samples(n, executor=ex, pm=pm), repeats)
    print(f"{n} samples, 2-process pool: {t_pool:.1f} s (speed-up {t_ser / t_pool:.2f}); "
          f"load {_load()}", flush=True)
    if LocalCluster is not None:
        with LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                          dashboard_address=None) as lc, Client(lc) as client:
            pr.run_samples(4, executor=client, pm=pm)
            t_dask, _ = median_time(lambda: pr.run_samples(n, executor=client, pm=pm), repeats)
        print(f"{n} samples, local dask cluster of 2: {t_dask:.1f} s (speed-up "
              f"{t_ser / t_dask:.2f}); load {_load()}")
    with pd.option_context("display.width", 200):
        print(pr.band_probabilities(smp, tab).to_string(index=False))


if __name__ == "__main__":
    args = [int(a) for a in sys.argv[1:]]
    main(*args)
