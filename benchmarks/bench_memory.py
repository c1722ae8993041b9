"""Peak resident memory of shell and solid models (build + band solve): the memory guard's constants.

``squeal.io.checks.model_memory_bytes`` estimates the peak of building a model and solving its
modes (or its projection basis) from the number of DOFs and the kind of mesh: the model's
sparse matrices and work arrays, ``base`` bytes per DOF, plus the sparse factorisations alive
at once (two: the static shift and the band top), each ``fill`` stored entries of 12 bytes.
The fill of a minimum-degree factorisation grows like ``n log2 n`` on a shell (2-D) mesh and
like ``n^(4/3)`` on a solid (3-D) one. This script measures, in a fresh process per size,
the peak resident memory (``ru_maxrss``, above the interpreter's) and the stored entries of
the SuperLU factors of a shell disc (``disc_model``) and of a solid plate
(``box_brick_mesh``, clamped on one edge) and prints measured against estimated:

    OPENBLAS_NUM_THREADS=1 .venv/bin/python benchmarks/bench_memory.py [--large]

Measured values are quoted in ``squeal/io/checks/memory.py`` next to the constants.
"""

import argparse
import subprocess
import sys

CODE = r"""
import resource, sys, json
import numpy as np
import scipy.sparse.linalg as spla
from squeal.io import checks
kind, size = sys.argv[1], int(sys.argv[2])
r0 = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
if kind == "shell":
    from squeal.thesis.components import disc_model
    d = disc_model(n_segments=size, allow_extreme=True)
    K, M = d.system.K, d.system.M
    d.natural_frequencies(0.0, 14000.0)
else:
    from squeal.fe.assembly import assemble, constrain
    from squeal.fe.mesh import box_brick_mesh
    from squeal.solve.modal import solve_modes
    nx, nz = size, max(2, size // 4)
    mesh = box_brick_mesh(0.3, 0.3, 0.02, nx, nx, nz, E=1.1e11, nu=0.29, rho=7200.0)
    a = assemble(mesh)
    edge = mesh.node_ids[np.isclose(mesh.coords[:, 0], 0.0)]
    s = constrain(a, [(edge, "u")])
    K, M = s.K, s.M
    solve_modes(K, M, band_hz=(0.0, 4000.0))
peak = (resource.getrusage(resource.RUSAGE_SELF).ru_maxrss - r0) * 1024
lu = spla.splu(K.tocsc(), permc_spec="MMD_AT_PLUS_A", diag_pivot_thresh=0.0,
               options=dict(SymmetricMode=True))
n = K.shape[0]
print(json.dumps(dict(kind=kind, size=size, n_dof=n, peak=peak, nnz_lu=int(lu.L.nnz + lu.U.nnz),
                      fill_est=checks.factor_fill(n, kind), est=checks.model_memory_bytes(n, kind))))
"""

SIZES = {"shell": (250, 500, 1000), "solid": (16, 24, 32)}
LARGE = {"shell": (2000,), "solid": (48,)}


def measure(kind, size):
    import json
    out = subprocess.run([sys.executable, "-c", CODE, kind, str(size)], check=True,
                         capture_output=True, text=True).stdout
    return json.loads(out.strip().splitlines()[-1])


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--large", action="store_true", help="also the larger sizes (minutes, GBs)")
    args = ap.parse_args(argv)
    print(f"{'kind':6s} {'size':>5s} {'n_dof':>8s} {'nnz(LU)':>11s} {'fill est':>11s} "
          f"{'peak MB':>9s} {'est MB':>8s} {'est/peak':>8s}", flush=True)
    for kind, sizes in SIZES.items():
        for size in sizes + (LARGE[kind] if args.large else ()):
            r = measure(kind, size)
            print(f"{kind:6s} {size:5d} {r['n_dof']:8d} {r['nnz_lu']:11d} {r['fill_est']:11.0f} "
                  f"{r['peak'] / 1e6:9.0f} {r['est'] / 1e6:8.0f} {r['est'] / r['peak']:8.2f}", flush=True)


if __name__ == "__main__":
    main()
