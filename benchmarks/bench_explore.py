"""Time per change of the live stability explorer (issue 22): medians of programmatic changes.

Drives :func:`squeal.chapters.explore.explore` as a reader moving its controls and reports,
for each kind of change, the median and minimum wall and the median CPU time of the whole
update, and the median wall time of each of its phases
(:data:`squeal.chapters.explore.widget.PHASES`): ``solve`` (the point's projected
eigen-solve and mode list), ``locus`` (root locus, where recomputed), ``s-plane`` and
``mode`` (both figures drawn into PNGs -- only the moving artists over a stored background
-- the mode's shape and shares included), ``widgets`` (the widgets' state serialised; with
no browser attached nothing is sent), ``model`` (model and basis, where rebuilt):

* ``kc`` with the locus over K_c: one projected eigen-solve (the locus is kept);
* ``mu`` with the locus over K_c: the 12-point locus is recomputed (then cached per value);
* ``mode``: another mode selected (its shape and shares only);
* ``kc`` with the locus over mu: one eigen-solve, the mu locus recomputed at the new K_c;
* ``structure``: K_s changed (model, basis and projection rebuilt; then cached).

Also the projected eigen-solve alone (``LiveModel.eigenvalues``).  Nothing here is a test.
Usage: ``.venv/bin/python benchmarks/bench_explore.py [repeats]``.
"""

import os
import sys
import time

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from squeal.chapters.explore import explore  # noqa: E402
from squeal.chapters.explore.widget import PHASES  # noqa: E402


def _stats(name, rows):
    w = np.array([r["wall_s"] for r in rows])
    c = np.array([r["cpu_s"] for r in rows])
    first = np.array([r.get("first_s", r["wall_s"]) for r in rows])
    out = dict(change=name, n=len(rows), first_figure_median_s=np.median(first),
               wall_median_s=np.median(w), wall_min_s=w.min(), cpu_median_s=np.median(c))
    out.update({p: np.median([r.get(f"{p}_s", np.nan) for r in rows]) for p in PHASES})
    return out


def bench_explore(repeats: int = 7) -> pd.DataFrame:
    t0, c0 = time.perf_counter(), time.process_time()
    ex = explore()
    out = [dict(change="start (model + basis + locus)", n=1, wall_median_s=time.perf_counter() - t0,
                wall_min_s=np.nan, cpu_median_s=time.process_time() - c0)]
    kc = ex.controls["kc"]
    n0 = len(ex.timings)
    for i in range(repeats):
        kc.value = 200.0 + 10.0 * (i % 2) + 20.0 * i
    out.append(_stats("kc (locus over K_c kept)", ex.timings[n0:]))
    n0 = len(ex.timings)
    for i in range(repeats):
        ex.controls["mu"].value = round(0.30 + 0.01 * i, 2)
    out.append(_stats("mu (K_c locus recomputed)", ex.timings[n0:]))
    n0 = len(ex.timings)
    opts = ex.controls["mode"].options
    for i in range(repeats):
        ex.controls["mode"].value = opts[(i + 1) % len(opts)][1]
    out.append(_stats("mode selected", ex.timings[n0:]))
    ex.controls["locus"].value = "mu"
    n0 = len(ex.timings)
    for i in range(repeats):
        kc.value = 410.0 + 10.0 * i
    out.append(_stats("kc (mu locus recomputed)", ex.timings[n0:]))
    n0 = len(ex.timings)
    ex.controls["ks"].value = 240.0
    out.append(_stats("structure (K_s 24 -> 240 MN/m, rebuilt)", ex.timings[n0:]))
    w, c = [], []
    for _ in range(repeats):
        t, p = time.perf_counter(), time.process_time()
        ex.live.eigenvalues(300e6, 0.4)
        w.append(time.perf_counter() - t)
        c.append(time.process_time() - p)
    out.append(dict(change="eigen-solve alone (269 x 269)", n=repeats, wall_median_s=np.median(w),
                    wall_min_s=min(w), cpu_median_s=np.median(c)))
    return pd.DataFrame(out)


if __name__ == "__main__":
    pd.set_option("display.width", 200)
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 7
    print(bench_explore(n).round(3).to_string(index=False))
    print(f"load average: {os.getloadavg()}")
