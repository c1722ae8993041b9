"""Refined thesis model: build and 12-point projected K_c sweep per refinement level (medians).

Run: ``.venv/bin/python benchmarks/bench_refine.py [repeats]`` (not part of ``make bench``: the
finest level takes minutes).  Full model, ``disc_points='beneath'`` (the study baseline of
:mod:`squeal.chapters.beyond.convergence`).
"""

import os
import sys
from pathlib import Path

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
sys.path.insert(0, str(Path(__file__).resolve().parent))

import pandas as pd  # noqa: E402
from timing import median_time  # noqa: E402

from squeal.thesis import coupled as cp  # noqa: E402
from squeal.thesis import coupled_analysis as ca  # noqa: E402

LEVELS = ((1, 1), (2, 1), (4, 1), (1, 2), (2, 2), (4, 2))


def _build(q, p):
    cp.clear_caches()
    return cp.coupled_model(form="full", disc_points="beneath", disc_refine=q, pad_refine=p)


def bench_refine(repeats=1, levels=LEVELS):
    rows = []
    for q, p in levels:
        t_build, m = median_time(lambda: _build(q, p), repeats)
        t_sweep, _ = median_time(lambda: ca.sweep_kc(model=_build(q, p)), repeats)
        rows.append(dict(disc_refine=q, pad_refine=p, n_dof=m.n_dof, pairs=len(m.pairs),
                         build_s=round(t_build, 2), build_and_sweep_s=round(t_sweep, 2)))
    return pd.DataFrame(rows)


if __name__ == "__main__":
    print(bench_refine(int(sys.argv[1]) if len(sys.argv) > 1 else 1))
