"""A 200-point K_c sweep of the thesis model: serial, on a 2-process pool, on a local 2-worker dask cluster.

``squeal.sweep`` on the projected family (``CoupledModel.reduced_family('kc')``, 30-600 MN/m,
2-11 kHz): the pool gets the points in batches (``squeal.solve.sweeps.BATCHES_PER_WORKER``
per worker, so the family is pickled a few times, not once per point); the dask cluster gets
the worker scattered once per worker. Medians of ``repeats`` runs, the load average printed.

    OPENBLAS_NUM_THREADS=1 .venv/bin/python benchmarks/bench_parallel.py [n_points] [repeats]
"""

from __future__ import annotations

import os
import statistics
import sys
import time
from concurrent.futures import ProcessPoolExecutor

import numpy as np

import squeal
from squeal.thesis.coupled import coupled_model

try:
    from distributed import Client, LocalCluster
except ImportError:                       # the optional 'cluster' extra
    Client = LocalCluster = None


def _median(fn, repeats):
    ts = []
    for _ in range(repeats):
        t = time.perf_counter()
        fn()
        ts.append(time.perf_counter() - t)
    return statistics.median(ts)


def main(n=200, repeats=3):
    fam = coupled_model().reduced_family("kc")
    kc = np.linspace(30e6, 600e6, n)

    def run(ex):
        return squeal.sweep(fam, kc, fmin_hz=2000.0, fmax_hz=11000.0, executor=ex, track=False)

    print(f"load average before: {' '.join(f'{x:.2f}' for x in os.getloadavg())}")
    t_ser = _median(lambda: run(None), repeats)
    with ProcessPoolExecutor(2) as ex:
        run(ex)                                            # start the processes
        t_pool = _median(lambda: run(ex), repeats)
    t_dask = float("nan")
    if LocalCluster is not None:
        with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as lc, \
                Client(lc) as client:
            run(client)
            t_dask = _median(lambda: run(client), repeats)
    print(f"{n}-point K_c sweep (medians of {repeats}): serial {t_ser:.2f} s, 2-process pool {t_pool:.2f} s "
          f"(speed-up {t_ser / t_pool:.2f}), local dask cluster of 2 {t_dask:.2f} s (speed-up "
          f"{t_ser / t_dask:.2f}); load average after: {' '.join(f'{x:.2f}' for x in os.getloadavg())}")


if __name__ == "__main__":
    main(*[int(a) for a in sys.argv[1:]])
