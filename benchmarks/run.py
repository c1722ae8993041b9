"""Run every benchmark (``make bench``): modal solves, CEA core, coupled thesis model, scale.

Each benchmark reports medians of repeated runs; nothing here is a test and no
timing is asserted anywhere.  Single-threaded BLAS (set by the Makefile).
``--large`` adds the 250 000-DOF hat-disc brake, ``--million`` the 10^6-DOF feasibility
check (``make bench BENCH_ARGS="--large --million"``; long, not for CI).
"""

import os
import sys
from pathlib import Path

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")
sys.path.insert(0, str(Path(__file__).resolve().parent))

import argparse  # noqa: E402

import bench_hat  # noqa: E402
import bench_parallel  # noqa: E402
import bench_probability  # noqa: E402
import pandas as pd  # noqa: E402
from bench_basis import main as bench_basis_main  # noqa: E402
from bench_coupled import bench_coupled  # noqa: E402
from bench_modal import bench_modal  # noqa: E402
from bench_scale import bench_scale, print_scale  # noqa: E402
from bench_stability import bench_stability  # noqa: E402

pd.set_option("display.width", 200)
pd.set_option("display.max_columns", None)
pd.set_option("display.max_colwidth", 60)

if __name__ == "__main__":
    ap = argparse.ArgumentParser(description="make bench")
    ap.add_argument("--large", action="store_true", help="also the 250 000-DOF hat-disc brake")
    ap.add_argument("--million", action="store_true", help="also the 10^6-DOF feasibility run")
    args = ap.parse_args()
    print("== modal solves (thesis disc and pad; Table 4.1: 74.56 s CPU for the simplified disc) ==")
    print(bench_modal())
    print("\n== CEA core on a synthetic plate-pad lattice ==")
    print(bench_stability())
    print("\n== coupled thesis model (thesis: 6-12 h per complex eigen-solve) ==")
    print(bench_coupled())
    print("\n== speed at scale: refined coupled model, DOF vs time (issue 13 section 5) ==")
    print_scale(*bench_scale())
    print("\n== the 68 k-DOF model: basis by block Lanczos vs ARPACK, factorisations side by side ==")
    bench_basis_main([])
    print("\n== industrial size: the hat-disc solid brake, DOF vs time and peak memory (issue 21) ==")
    bench_hat.main((["--large"] if args.large else []) + (["--million"] if args.million else []))
    print("\n== parallel: a 200-point K_c sweep, serial vs 2-process pool vs local dask ==")
    bench_parallel.main(200, 3)
    print("\n== parallel: probability-study samples, serial vs 2-process pool vs local dask ==")
    bench_probability.main(1024, 1)
