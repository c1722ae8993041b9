"""Sparse solver candidates side by side on the same hat-disc matrices (issue 21, part 3).

For each hat-disc size (:func:`squeal.brake.hat.hat_brake_model`; the disc component of the
brake, held at its bolts) the script times, on the same matrices, in this process:

* ``factor``: factorising ``A = K - sigma M`` at the band top (sigma = (2 pi 33 kHz)^2,
  indefinite, as the basis's Sturm count needs), with the stored entries of the factors;
* ``solve16``: one solve with 16 right-hand sides (the block Lanczos step);
* ``lanczos``: the ``N_MODES`` lowest modes by shift-invert Lanczos (ARPACK ``eigsh``,
  ``sigma = 0``) with that solver's factorisation of ``K`` as the inverse operator,
  factorisation included; and their largest relative frequency difference to SuperLU's.

Candidates: scipy's SuperLU (symmetric mode, minimum degree on A + A^T: what squeal used before
issue 21, and still uses below 10 000 DOF), SuperLU on the METIS nested-dissection ordering
(``pymetis``; what squeal uses from 10 000 DOF, :mod:`squeal.solve.modal.ordering`),
MKL PARDISO (``pypardiso``, real symmetric indefinite, METIS nested dissection), MUMPS
(``python-mumps``) and, instead of a factorisation, LOBPCG preconditioned by smoothed
aggregation AMG (``pyamg``, rigid-body near-nullspace; no shift-invert, so ``factor`` is the
AMG set-up). None of the three is a dependency of squeal: run this in a throwaway venv that
has them (``python3.11 -m venv /tmp/scale-venv && /tmp/scale-venv/bin/pip install -r
environment.txt pypardiso pyamg``); a candidate that does not import is listed as such.
CPU (process) times, one BLAS / MKL thread (the Makefile's setting) unless
``MKL_NUM_THREADS`` says otherwise (then CPU time sums the threads); the load average is
printed with each row.

    PYTHONPATH=. OPENBLAS_NUM_THREADS=1 MKL_NUM_THREADS=1 /tmp/scale-venv/bin/python \
        benchmarks/bench_solvers.py --sizes 0.008x2,0.004x3,0.003x4
"""

from __future__ import annotations

import argparse
import os
import tempfile
import time

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from squeal.brake.hat import hat_brake_model
from squeal.solve.modal.ordering import factorise, nested_dissection_order

try:
    import pypardiso
except ImportError:
    pypardiso = None
try:
    import mumps
except ImportError:
    mumps = None
try:
    import pyamg
except ImportError:
    pyamg = None

N_MODES = 30
#: LOBPCG iterations at most (it converges slowly on these shells-like solids: say so).
LOBPCG_ITER = 80
#: Largest disc LOBPCG is tried on (at 11 910 DOF it takes minutes: see the README).
LOBPCG_MAX_DOF = 15_000
CUTOFF_HZ = 33000.0


def _load():
    return " ".join(f"{x:.1f}" for x in os.getloadavg())


def disc_matrices(size_m, n_thick):
    """(K, M, coordinates of the free DOFs' nodes) of the hat brake's disc component."""
    m = hat_brake_model(tempfile.mkdtemp(prefix="hat_"), size_m, n_thick)
    d = m.component_dofs()["disc"]
    return m.K_struct[d][:, d].tocsc(), m.M[d][:, d].tocsc(), m


def _timed(fn):
    """(CPU seconds of this process, result): the machine is shared, wall time is not comparable."""
    c = time.process_time()
    out = fn()
    return time.process_time() - c, out


class _SuperLU:
    name = "SuperLU (scipy)"

    def __init__(self, A):
        self.lu = spla.splu(A.tocsc(), permc_spec="MMD_AT_PLUS_A", diag_pivot_thresh=0.0,
                            options=dict(SymmetricMode=True))
        self.nnz = int(self.lu.L.nnz + self.lu.U.nnz)

    def solve(self, B):
        return self.lu.solve(B)


class _SuperLUMetis:
    name = "SuperLU + METIS nested dissection (squeal)"

    def __init__(self, A):
        self.lu = factorise(A.tocsc(), nested_dissection_order(A))
        self.nnz = int(self.lu.L.nnz + self.lu.U.nnz)

    def solve(self, B):
        return self.lu.solve(B)


class _Pardiso:
    name = "PARDISO (pypardiso, MKL)"

    def __init__(self, A):
        self.A = sp.triu(A, format="csr")
        self.s = pypardiso.PyPardisoSolver(mtype=-2)
        self.s.factorize(self.A)
        self.nnz = int(self.s.iparm[17])           # entries of the factors (iparm(18))

    def solve(self, B):
        return self.s.solve(self.A, B)


class _Mumps:
    name = "MUMPS (python-mumps)"

    def __init__(self, A):
        self.ctx = mumps.Context()
        self.ctx.set_matrix(A.tocsc(), symmetric=True)
        self.ctx.factor(ordering="auto")       # MUMPS chooses (SCOTCH / PORD / AMF here)
        stats = getattr(self.ctx, "factor_stats", None)
        self.nnz = int(stats.nonzeros) if stats is not None else -1

    def solve(self, B):
        return self.ctx.solve(B)


def _candidates():
    out = [_SuperLU, _SuperLUMetis]
    out.append(_Pardiso if pypardiso is not None else "PARDISO (pypardiso): not importable")
    out.append(_Mumps if mumps is not None else "MUMPS (python-mumps): not importable")
    return out


def _shift_invert(cls, K, M):
    fac = cls(K)
    op = spla.LinearOperator(K.shape, matvec=fac.solve, dtype=float)
    w = spla.eigsh(K, k=N_MODES, M=M, sigma=0.0, OPinv=op, which="LM",
                   return_eigenvectors=False)
    return np.sort(w)


def _rigid_body_modes(model, K):
    """Near-nullspace of the disc's K for AMG: the six rigid motions in the nodal frames."""
    d = model.component_dofs()["disc"]
    node, dof = model.dof_labels()
    xyz = model.mesh.coords_of(node[d])
    th = np.arctan2(xyz[:, 1], xyz[:, 0])
    c, s = np.cos(th), np.sin(th)
    # global rigid motions, then rotated into cylindrical nodal axes (UX radial, UY tangential)
    g = np.zeros((len(d), 6, 3))
    g[:, 0] = [1, 0, 0]
    g[:, 1] = [0, 1, 0]
    g[:, 2] = [0, 0, 1]
    for k, axis in enumerate(np.eye(3)):
        g[:, 3 + k] = np.cross(axis, xyz)
    ur = c[:, None] * g[:, :, 0] + s[:, None] * g[:, :, 1]
    ut = -s[:, None] * g[:, :, 0] + c[:, None] * g[:, :, 1]
    comp = {"ux": ur, "uy": ut, "uz": g[:, :, 2]}
    B = np.zeros((len(d), 6))
    for lab, v in comp.items():
        sel = dof[d] == lab
        B[sel] = v[sel]
    return B


def _lobpcg_amg(K, M, model):
    ml = pyamg.smoothed_aggregation_solver(K.tocsr(), B=_rigid_body_modes(model, K),
                                           max_coarse=500)
    P = ml.aspreconditioner()
    X = np.random.default_rng(0).standard_normal((K.shape[0], N_MODES + 10))
    w, _, res = spla.lobpcg(K, X, M=P, B=M, largest=False, tol=1e-6, maxiter=LOBPCG_ITER,
                            retResidualNormsHistory=True)
    return ml, np.sort(w)[:N_MODES], len(res)


def compare(size_m, n_thick):
    """Rows (dicts) of the candidates on one hat-disc size."""
    K, M, model = disc_matrices(size_m, n_thick)
    A = (K - (2 * np.pi * CUTOFF_HZ) ** 2 * M).tocsc()
    X = np.random.default_rng(1).standard_normal((A.shape[0], 16))
    rows, ref = [], None
    for cls in _candidates():
        row = dict(disc_dof=A.shape[0], solver=cls if isinstance(cls, str) else cls.name)
        if isinstance(cls, str):
            rows.append(row)
            continue
        try:
            tf, fac = _timed(lambda: cls(A))
            ts, _ = _timed(lambda: fac.solve(X))
            row.update(factor_s=tf, nnz_factors=fac.nnz, solve16_s=ts)
            fac = None                    # free the factors before the Lanczos run
            tl, w = _timed(lambda: _shift_invert(cls, K, M))
        except Exception as e:            # a candidate failing is a result, not a crash
            row.update(error=f"{type(e).__name__}: {e}"[:80])
            rows.append(row)
            continue
        ref = w if ref is None else ref
        row.update(lanczos_s=tl, max_rel_dfreq=float(np.max(np.abs(np.sqrt(w / ref) - 1))),
                   load=_load())
        rows.append(row)
    if pyamg is not None and A.shape[0] > LOBPCG_MAX_DOF:
        rows.append(dict(disc_dof=A.shape[0], solver=f"LOBPCG + SA-AMG (pyamg): not run above "
                                                     f"{LOBPCG_MAX_DOF} DOF"))
    elif pyamg is None:
        rows.append(dict(disc_dof=A.shape[0], solver="LOBPCG + AMG (pyamg): not importable"))
    else:
        tl, (ml, w, it) = _timed(lambda: _lobpcg_amg(K, M, model))
        rows.append(dict(disc_dof=A.shape[0], solver=f"LOBPCG + SA-AMG (pyamg), {it} it",
                         lanczos_s=tl,
                         max_rel_dfreq=float(np.max(np.abs(np.sqrt(np.abs(w) / ref) - 1))),
                         load=_load()))
    return rows


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", default="0.008x2,0.004x3",
                    help="hat-disc sizes size_m x n_thick, comma-separated")
    a = ap.parse_args(argv)
    import pandas as pd
    rows = []
    for tok in a.sizes.split(","):
        s, _, n = tok.partition("x")
        rows += compare(float(s), int(n))
        print(pd.DataFrame(rows).to_string(index=False, float_format=lambda v: f"{v:.3g}"),
              flush=True)


if __name__ == "__main__":
    main()
