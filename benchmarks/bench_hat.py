"""Industrial size on one machine: the hat-disc solid brake, DOF against time and memory (issue 21).

The brake is :func:`squeal.brake.hat.hat_brake_model`: a solid (8-node brick) hat disc held at
its five bolts and two sector pads refined to its brick size, written to a temporary directory
and read back through the own-brake path (``disc_from_solid_mesh_file``, ``pad_from_mesh_file``,
``brake_model``).  Each level runs in a fresh child process (so its peak resident memory,
``ru_maxrss``, is its own) and reports

* ``build_s``: meshes written and read, assembled, constrained, coupled;
* ``basis_s``: the projection basis (component modes to 3 x 11 kHz + interface vectors);
* ``point_s``: one projected complex eigen-solve (2-11 kHz) at K_c = 250 MN/m;
* ``sweep12_s``: the 12-point K_c sweep (50-600 MN/m) on the cached basis;
* ``direct_s``: one direct sparse complex eigen-solve (median over the ``direct`` points) and
  ``dsigma``: the largest |sigma_projected - sigma_direct| (1/s) of the matched modes there;
* ``peak_basis_only_mb`` (peak after build and basis), ``peak_basis_mb`` (after the sweep too) and ``peak_mb`` (after the direct
  solves too); ``est_mb``: the memory guard's estimate
  (:func:`squeal.io.checks.model_memory_bytes`, ``'thin_solid'``, largest component = the disc);
* ``nnz_lu``: stored entries of the SuperLU factors of the disc at the band top, in the
  ordering the basis uses (METIS nested dissection from 10 000 DOF; measured
  after the peaks, on levels up to ``FILL_MAX_DOF``);
* the load average at the start and end of the level (the machine is shared).

The exponents b of ``t = a n^b`` are fitted on the levels run.  ``--large`` adds the
250 000-DOF brake; ``--million`` the 10^6-DOF feasibility run: it is first checked against
the memory guard and, refused, prints the measured fill-in of the smaller levels extrapolated
to 10^6 DOF instead of running.  ``make bench`` runs the default levels
(``BENCH_HAT_ARGS=--large`` adds the big one).

    OPENBLAS_NUM_THREADS=1 .venv/bin/python benchmarks/bench_hat.py [--large] [--million]
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import subprocess
import sys
import tempfile
import time

import numpy as np

#: (size_m, n_thick) of the default levels, the 250 k-DOF level and the 10^6 level.
LEVELS = [(0.008, 2), (0.005, 2), (0.0035, 2), (0.0025, 2)]
LARGE = [(0.0018, 2)]
MILLION = [(0.0011, 2)]
FILL_MAX_DOF = 150_000
KC = 250e6
BAND = (2000.0, 11000.0)
WIDE = dict(fmin_hz=0.9 * BAND[0], fmax_hz=1.1 * BAND[1])
SWEEP_KC = np.arange(50e6, 650e6, 50e6)
DIRECT_KC = (250e6, 500e6)


def _load():
    return " ".join(f"{x:.1f}" for x in os.getloadavg())


class _Clock:
    """Wall and CPU (process) seconds since construction: ``c.wall, c.cpu``."""

    def __init__(self):
        self.t, self.c = time.perf_counter(), time.process_time()

    def put(self, row, key):
        row[key] = time.perf_counter() - self.t
        row[key.replace("_s", "_cpu_s")] = time.process_time() - self.c


def _rss_mb():
    """Peak resident memory so far, in MB of 10^6 bytes (``ru_maxrss`` is in KiB on Linux), the
    unit of the guard's estimate ``est_mb``."""
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024 / 1e6


def _partial(row):
    """The row so far, on stdout (a level that fails later still reports its stages)."""
    print("PARTIAL", json.dumps(row), flush=True)


def rss_watchdog(limit_gb, period_s=0.2):
    """Exit this process (status 3, a message on stderr) once its resident memory passes ``limit_gb``.

    A limit on resident memory, which is what the machine runs out of (``RLIMIT_AS`` caps the
    address space instead, which the allocator's reserved but untouched pages inflate: the
    250 k level failed under a 20 GB ``RLIMIT_AS`` at 7.5 GB resident).
    """
    import threading

    page = os.sysconf("SC_PAGE_SIZE")

    def watch():
        while True:
            with open("/proc/self/statm", encoding="ascii") as f:
                rss = int(f.read().split()[1]) * page
            if rss > limit_gb * 2**30:
                print(f"resident memory {rss / 2**30:.1f} GiB passed the benchmark's limit of "
                      f"{limit_gb:g} GiB", file=sys.stderr, flush=True)
                os._exit(3)
            time.sleep(period_s)

    threading.Thread(target=watch, daemon=True).start()


def child(size_m, n_thick, direct=True, fill=True):
    """One level, in this process (see the module docstring); a dict."""
    from squeal.brake.hat import hat_brake_model
    from squeal.io import checks
    from squeal.solve.cea import complex_modes
    from squeal.solve.modal.ordering import factorise, fill_reducing_order

    row = dict(size_mm=1e3 * size_m, n_thick=n_thick, load_start=_load(), rss0_mb=_rss_mb())
    # rss0_mb: the interpreter with numpy, scipy and squeal imported (the estimate is above it)
    c = _Clock()
    with tempfile.TemporaryDirectory(prefix="hat_") as tmp:
        m = hat_brake_model(tmp, size_m, n_thick)
    c.put(row, "build_s")
    row["n_dof"] = m.n_dof
    _partial(row)
    d = m.component_dofs()["disc"]
    row.update(disc_dof=len(d), pairs=len(m.pairs),
               est_mb=checks.model_memory_bytes(m.n_dof, "thin_solid", largest_component=len(d)) / 1e6)
    c = _Clock()
    basis = m.basis()
    c.put(row, "basis_s")
    row.update(basis_size=basis.size, n_static=basis.n_static, peak_basis_only_mb=_rss_mb())
    _partial(row)
    fam = basis.reduce_family(m.family("kc"))
    c = _Clock()
    complex_modes(*fam(KC), **WIDE)
    c.put(row, "point_s")
    c = _Clock()
    fam = basis.reduce_family(m.family("kc"))
    for k in SWEEP_KC:
        complex_modes(*fam(k), **WIDE, vectors=False)
    c.put(row, "sweep12_s")
    row["peak_basis_mb"] = _rss_mb()
    _partial(row)
    if direct:
        try:
            _direct(m, fam, row)
        except (MemoryError, RuntimeError) as e:     # reported, not lost: the basis numbers stay
            row["direct_error"] = f"{type(e).__name__}: {e}"[:120]
    row["peak_mb"] = _rss_mb()
    if fill and len(d) <= FILL_MAX_DOF:
        A = (m.K_struct[d][:, d] - (2 * np.pi * 3 * BAND[1]) ** 2 * m.M[d][:, d]).tocsc()
        lu = factorise(A, fill_reducing_order(A))
        row["nnz_lu"] = int(lu.L.nnz + lu.U.nnz)
    row["load_end"] = _load()
    return row


def _direct(m, fam, row):
    """Direct solves at DIRECT_KC and the projected-direct |d sigma| there, into ``row``."""
    from squeal.solve.cea import complex_modes, match_modes

    ts, tc, ds = [], [], []
    for k in DIRECT_KC:
        t, c = time.perf_counter(), time.process_time()
        sd, _ = m.complex_modes(*BAND, kc=k, vectors=False)
        ts.append(time.perf_counter() - t)
        tc.append(time.process_time() - c)
        spk, _ = complex_modes(*fam(k), **WIDE, vectors=False)
        sel = (spk.imag >= 2 * np.pi * BAND[0]) & (spk.imag <= 2 * np.pi * BAND[1])
        i, j = match_modes(sd, spk[sel])
        ds.append(float(np.abs(spk[sel][j].real - sd[i].real).max()) if i.size else np.nan)
        row.setdefault("n_unstable", int(np.sum(sd.real > 0)))
    row.update(direct_s=float(np.median(ts)), direct_cpu_s=float(np.median(tc)),
               dsigma=float(np.nanmax(ds)))


def run_level(size_m, n_thick, direct=True, mem_limit_gb=18.0):
    """Run :func:`child` in a fresh process (stopped at ``mem_limit_gb`` resident, :func:`rss_watchdog`).

    A level that fails returns the stages it finished (``PARTIAL`` rows) with ``error``: the
    last line of the child's error output and the line of the package or benchmark it came from.
    """
    code = ("import json, sys; sys.path.insert(0, sys.argv[1]); import bench_hat as b; "
            f"b.rss_watchdog({mem_limit_gb!r}); "
            f"print('RESULT', json.dumps(b.child({size_m!r}, {n_thick!r}, {direct!r})))")
    p = subprocess.run([sys.executable, "-c", code, os.path.dirname(os.path.abspath(__file__))],
                       capture_output=True, text=True)
    row = dict(size_mm=1e3 * size_m, n_thick=n_thick)
    for line in p.stdout.splitlines():
        if line.startswith("RESULT "):
            return json.loads(line[7:])
        if line.startswith("PARTIAL "):
            row = json.loads(line[8:])
    err = p.stderr.strip().splitlines() or [f"no output (exit status {p.returncode})"]
    where = [ln.strip() for ln in err if ln.strip().startswith("File ") and
             ("squeal" in ln or "bench_hat" in ln)]
    row["error"] = (err[-1] + (f" (at {where[-1]})" if where else ""))[:300]
    return row


def fit_exponents(rows, cols=("build_cpu_s", "basis_cpu_s", "direct_cpu_s", "point_cpu_s",
                              "sweep12_cpu_s", "build_s", "basis_s", "direct_s", "point_s",
                              "sweep12_s", "peak_mb", "nnz_lu")):
    """Least-squares slope b of log t against log n_dof (``t = a n^b``) of each column."""
    out = {}
    for c in cols:
        pts = [(r["n_dof"], r[c]) for r in rows if c in r and r.get(c) and np.isfinite(r[c])]
        if len(pts) >= 2:
            x, y = np.log(np.array(pts, float)).T
            out[c] = float(np.polyfit(x, y, 1)[0])
    return out


def fill_extrapolation(rows, n_target):
    """Disc-factor entries and their memory extrapolated to ``n_target`` disc DOFs (power fit)."""
    pts = [(r["disc_dof"], r["nnz_lu"], r["peak_basis_mb"]) for r in rows if r.get("nnz_lu")]
    if len(pts) < 2:
        return None
    n, f, pk = np.array(pts, float).T
    b, a = np.polyfit(np.log(n), np.log(f), 1)
    fill = float(np.exp(a) * n_target ** b)
    # measured peak bytes per factor entry (both factorisations and the rest included)
    per = float(np.median(pk * 1e6 / f))
    return dict(exponent=float(b), fill=fill, bytes_per_entry=per, peak_gb=fill * per / 1e9)


COLS = ["size_mm", "n_thick", "n_dof", "disc_dof", "pairs", "basis_size", "build_s",
        "build_cpu_s", "basis_s", "basis_cpu_s", "point_s", "point_cpu_s", "sweep12_s",
        "sweep12_cpu_s", "direct_s", "direct_cpu_s", "dsigma", "peak_basis_only_mb", "peak_basis_mb", "peak_mb",
        "est_mb",
        "nnz_lu", "load_start", "load_end"]


def print_table(rows):
    import pandas as pd
    df = pd.DataFrame(rows)
    print(df[[c for c in COLS + ["error"] if c in df]].to_string(
        index=False, float_format=lambda v: f"{v:.3g}"), flush=True)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--large", action="store_true", help="also the 250 000-DOF brake")
    ap.add_argument("--million", action="store_true", help="also the 10^6-DOF feasibility run")
    ap.add_argument("--levels", default=None, help="size_mm x n_thick, e.g. 8x2,5x2")
    ap.add_argument("--no-direct", action="store_true", help="skip the direct solves")
    a = ap.parse_args(argv)
    from squeal.brake.hat import hat_disc_dofs
    from squeal.io import checks
    levels = LEVELS if a.levels is None else [
        (float(s) / 1e3, int(n)) for s, n in (tok.split("x") for tok in a.levels.split(","))]
    levels = levels + (LARGE if a.large else [])
    print(f"hat-disc brake, one child process per level; load average now {_load()}", flush=True)
    rows = []
    for s, n in levels:
        rows.append(run_level(s, n, direct=not a.no_direct))
        print_table(rows)
    ok = [r for r in rows if "error" not in r]
    print("\nfitted growth exponents b (t ~ n_dof^b):",
          ", ".join(f"{k} {v:.2f}" for k, v in fit_exponents(ok).items()))
    print("memory guard estimate / measured peak above the interpreter (build + basis; + direct):",
          ", ".join(f"{r['n_dof']} DOF {r['est_mb'] / (r['peak_basis_mb'] - r['rss0_mb']):.2f}; "
                    f"{r['est_mb'] / (r['peak_mb'] - r['rss0_mb']):.2f}" for r in ok))
    if a.million:
        s, n = MILLION[0]
        nd = hat_disc_dofs(s, n)
        print(f"\n10^6-DOF feasibility: hat disc {1e3 * s:g} mm x {n} ({nd} disc DOF)")
        ext = fill_extrapolation(ok, nd)
        if ext:
            print(f"  SuperLU fill of the disc ~ n^{ext['exponent']:.2f} (measured {len(ok)} "
                  f"levels): {ext['fill'] / 1e6:.0f} M entries at {nd} DOF; at the measured "
                  f"{ext['bytes_per_entry']:.0f} B of peak per entry: {ext['peak_gb']:.0f} GB")
        free = checks.available_memory_bytes()
        try:
            checks.model_memory_guard("size_m", nd, "thin_solid", what="the 10^6 hat disc")
        except MemoryError as e:
            print(f"  refused by the memory guard ({free / 2**30:.1f} GiB free): {e}")
        else:
            r = run_level(s, n, direct=False, mem_limit_gb=0.9 * free / 2**30)
            rows.append(r)
            print_table([r])


if __name__ == "__main__":
    main()
