"""Probability-of-instability study at scale: 1 024 Sobol samples of the thesis model (issue 13 §4).

Prints the time to build the per-level projection bases (8 friction-material levels) and the
median time of the sample runs, serial and on a 2-process pool, and the band probabilities.
The machine is shared: note the load average printed with the times.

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


def main(n=1024, repeats=1):
    print(f"load average before: {os.getloadavg()}")
    t0 = time.perf_counter()
    pm = pr.ProbabilityModel()
    t_build = time.perf_counter() - t0
    print(f"bases for {pr.N_LEVELS} levels: {t_build:.1f} s (sizes {[L['size'] for L in pm.levels]})")
    with ProcessPoolExecutor(2) as ex:
        t_pool, (smp, tab) = median_time(lambda: pr.run_samples(n, executor=ex, pm=pm), repeats)
    print(f"{n} samples, 2-process pool: {t_pool:.1f} s (median of {repeats}); "
          f"build + samples {t_build + t_pool:.1f} s; load average {os.getloadavg()}")
    t_ser, _ = median_time(lambda: pr.run_samples(min(n, 128), pm=pm), 1)
    print(f"{min(n, 128)} samples serial: {t_ser:.1f} s ({1e3 * t_ser / min(n, 128):.0f} ms/sample)")
    with pd.option_context("display.width", 200):
        print(pr.band_probabilities(smp, tab).to_string(index=False))


if __name__ == "__main__":
    args = [int(a) for a in sys.argv[1:]]
    main(*args)
