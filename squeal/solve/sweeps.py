r"""Parameter sweeps of complex eigenvalue analyses, serial, on an executor or a dask cluster.

:func:`sweep` maps a system builder (or an eigen-solver) over parameter values,
keeps the order, reports (never drops) failing points, optionally shows
progress, and tracks the branches (:mod:`squeal.solve.tracking`).

Where the points run (``executor``): serially, on any ``concurrent.futures``
executor (thread or process pool, ``distributed.Client.get_executor()``), or on a
dask distributed cluster given as a ``distributed.Client`` (recognised by its
``scatter`` and ``get_executor`` methods, so ``import squeal`` does not import
dask; the command line's ``--scheduler ADDRESS`` opens the client).  On a cluster a worker that dies mid-sweep loses nothing:
the scheduler re-runs its points on the other workers, and a point it gives up on
(``distributed.scheduler.allowed-failures``) or one still unfinished at ``timeout``
appears in :attr:`SweepResult.errors` with the reason -- every point is either in
the table or in the errors.
"""

from __future__ import annotations

import concurrent.futures as cf
import dataclasses
import sys
import time
import traceback
import warnings
from typing import Callable, Sequence

import numpy as np
import pandas as pd

from squeal.io import checks
from squeal.solve.cea import complex_modes, instability_threshold
from squeal.solve.cluster import warn_if_plaintext
from squeal.solve.modal import TWO_PI
from squeal.solve.tracking import branch_summary, track_modes

__all__ = ["SweepResult", "sweep"]


@dataclasses.dataclass
class SweepResult:
    """Result of :func:`sweep`.

    Attributes
    ----------
    table : DataFrame
        One row per (point, mode): ``param, point, mode, branch, sigma [1/s],
        omega [rad/s], f_hz, sigma_ansys (= sigma/2pi), zeta (= -sigma/|s|),
        sigma_thr, unstable``.
    errors : DataFrame
        ``point, param, error`` for every point whose solve raised.
    modes : list
        Per point ``(s, V)`` (``V`` only if ``keep_vectors``) or ``None`` if failed.
    branches : DataFrame
        :func:`branch_summary` of the tracked branches (empty if not tracked).
    """

    table: pd.DataFrame
    errors: pd.DataFrame
    modes: list
    branches: pd.DataFrame

    def unstable_branches(self):
        """Rows of ``branches`` that are unstable somewhere in the sweep."""
        b = self.branches
        return b[b["unstable"]] if len(b) else b


class _SweepPoint:
    """Picklable worker: value -> ('ok', s, V) or ('error', text)."""

    def __init__(self, fn, kind, solver_kwargs):
        self.fn = fn
        self.kind = kind
        self.solver_kwargs = solver_kwargs

    def __call__(self, value):
        try:
            out = self.fn(value)
            if self.kind == "modes":
                s, V = out
                return ("ok", np.asarray(s), V)
            if not isinstance(out, (tuple, list)) or len(out) not in (2, 3):
                raise ValueError("build_system must return (K, M) or (K, M, C)")
            K, M = out[0], out[1]
            C = out[2] if len(out) == 3 else None
            s, V = complex_modes(K, M, C, **self.solver_kwargs)
            return ("ok", s, V)
        except Exception as e:  # reported, never dropped
            return ("error", f"{type(e).__name__}: {e}\n{traceback.format_exc(limit=3)}")


class _Call:
    """Picklable task of a cluster sweep: apply the (scattered) worker to a batch of values.

    One task per point cost a dask cluster about 10 ms each (scheduling and result transfer):
    1 024 samples of the probability study took 23.4 s on a local cluster of 2 against 13.5 s
    on a 2-process pool.  The worker itself is scattered to every worker once.
    """

    def __call__(self, worker, values):
        return [worker(v) for v in values]


class _Batch:
    """Picklable task of a pool sweep: the worker applied to a batch of values.

    A process pool pickles the task with its arguments for every submission: submitted per
    point, the worker (the model, its basis, the reduced family) went to the pool once per
    point. In batches it goes once per batch, :data:`BATCHES_PER_WORKER` per worker process.
    """

    def __init__(self, worker):
        self.worker = worker

    def __call__(self, values):
        return [self.worker(v) for v in values]


#: Batches per pool worker: few enough that the shared data is sent about once per worker,
#: enough to even out unequal points.
BATCHES_PER_WORKER = 2
#: A dask cluster gets more, smaller batches (the worker is scattered once anyway): its
#: scheduler places a task where its data already is, so a few long batches can all land on
#: the first worker to hold the scattered solver; with 2 x 4 = 8 batches per thread queued
#: (a point each for short sweeps) idle workers take or steal the rest.
CLUSTER_BATCHES_PER_THREAD = 4


def _pool_size(ex) -> int:
    """Worker count of a concurrent.futures pool (its ``_max_workers``), else 4."""
    n = getattr(ex, "_max_workers", None)
    return int(n) if isinstance(n, int) and n > 0 else 4


def _batches(n, workers):
    """Contiguous index batches of ``range(n)``, ``BATCHES_PER_WORKER * workers`` at most."""
    k = max(1, min(n, BATCHES_PER_WORKER * workers))
    return [b for b in np.array_split(np.arange(n), k) if b.size]


def _cluster_size(client) -> int:
    """Threads of a dask cluster (``Client.nthreads()`` summed), else 4."""
    try:
        n = sum(int(v) for v in client.nthreads().values())
    except Exception:      # a stand-in client, or a scheduler that cannot answer now
        return 4
    return n if n > 0 else 4


def _spread(batches, got, n):
    """Per-point results from per-batch ones (a failed batch: its failure for each point)."""
    raw = [None] * n
    for b, r in zip(batches, got):
        rows = r if isinstance(r, list) else [r] * b.size
        for i, row in zip(b, rows):
            raw[i] = row
    return raw


def _is_client(obj) -> bool:
    """A dask ``distributed.Client`` (duck-typed: no dask import in the package)."""
    return callable(getattr(obj, "scatter", None)) and callable(getattr(obj, "get_executor", None))


def _open_executor(executor):
    """(executor, client used or None) for any ``executor`` argument."""
    if executor is None:
        return None, None
    if isinstance(executor, str):
        raise TypeError(f"executor: got the string {executor!r}; for a dask scheduler address "
                        "pass distributed.Client(address) (the command line's --scheduler "
                        "does this)")
    if _is_client(executor):
        warn_if_plaintext(executor, stacklevel=3)      # tcp:// to another host: anyone may connect
        return executor.get_executor(pure=False), executor
    if not callable(getattr(executor, "submit", None)):
        raise TypeError("executor must be None, a concurrent.futures Executor (an object with "
                        "submit) or a distributed.Client, got "
                        f"{type(executor).__name__}")
    return executor, None


def _progress_hook(progress, n, t0):
    """Callable(done) for ``progress``: False/None, True (a line on stderr) or callable(done, n)."""
    if progress is None or progress is False:
        return lambda i: None
    if progress is True:
        return lambda i: print(f"sweep: {i}/{n} points ({time.perf_counter() - t0:.1f} s)",
                               file=sys.stderr, flush=True)
    if callable(progress):
        return lambda i: progress(i, n)
    raise TypeError(f"progress must be a bool or a callable(done, total), got {progress!r}")


def _failure(e) -> tuple:
    return ("error", f"{type(e).__name__}: {e}")


def _collect(futures, report, timeout, t0, weights=None):
    """Results of ``futures`` in order; failures and points unfinished at ``timeout`` as errors.

    ``weights[i]``: points carried by future i (a batch); ``report`` gets the points done.
    """
    raw = [None] * len(futures)
    index = {f: i for i, f in enumerate(futures)}
    pending = set(futures)
    use_wait = all(isinstance(f, cf.Future) for f in futures)
    done_count = 0
    while pending:
        left = None if timeout is None else timeout - (time.perf_counter() - t0)
        if left is not None and left <= 0:
            for f in pending:
                f.cancel()
                raw[index[f]] = ("error", f"TimeoutError: point not finished within the sweep's "
                                 f"timeout of {timeout:g} s")
            break
        if use_wait:
            done, pending = cf.wait(pending, timeout=None if left is None else min(left, 1.0),
                                    return_when=cf.FIRST_COMPLETED)
        else:  # futures of a custom executor: poll
            done = {f for f in pending if f.done()}
            pending -= done
            if not done:
                time.sleep(0.01)
        for f in done:
            try:
                raw[index[f]] = f.result()
            except BaseException as e:  # worker process died, KilledWorker, cancelled, unpicklable
                if isinstance(e, (KeyboardInterrupt, SystemExit)):
                    raise
                raw[index[f]] = _failure(e)
            done_count += 1 if weights is None else weights[index[f]]
            report(done_count)
    return raw


def sweep(build_system: Callable, values: Sequence, *, kind="system", fmin_hz=0.0,
          fmax_hz=None, method="direct", basis=None, executor=None, progress=False,
          keep_vectors=False, track=True, tracking=None, threshold=None, timeout=None,
          **solver_options):
    """Complex modes over a list of parameter values, tracked into branches.

    Parameters
    ----------
    build_system : callable
        ``kind='system'``: ``build_system(value) -> (K, M)`` or ``(K, M, C)``,
        solved by :func:`complex_modes`.  ``kind='modes'``: returns ``(s, V)``
        directly (any eigen-solver).  Must be picklable for a process pool
        (a module-level function, ``functools.partial`` or :class:`LinearFamily`);
        a dask cluster pickles with cloudpickle (closures work, but the
        worker's Python must import every module they use).
    values : sequence
        Parameter values (kept in order).
    fmin_hz, fmax_hz, method, basis, **solver_options
        Passed to :func:`complex_modes`.
    executor : None, Executor or distributed.Client, optional
        Where the points run.  ``None``: serially in this process.  Any object
        with ``submit`` returning futures: a ``ThreadPoolExecutor``,
        ``ProcessPoolExecutor`` or ``distributed.Client.get_executor()``.  A
        ``distributed.Client``: the sweep's solver is scattered once to every
        worker and each point is one task (open it with
        ``distributed.Client('tls://host:8786', security=...)``; a plain
        ``tcp://`` scheduler on another host gets an
        :class:`squeal.solve.cluster.InsecureClusterWarning`).  Results are in
        the order of ``values``.
    progress : bool or callable
        ``True``: print ``sweep: i/n points`` to stderr as points finish; a
        callable is called as ``progress(done, total)`` after each point
        (e.g. to drive a progress bar).
    keep_vectors : bool
        Keep eigenvectors in ``result.modes`` (they are always used for tracking).
    track : bool
        Track branches (:func:`track_modes`) and summarise them.
    tracking : dict, optional
        Keyword arguments of :func:`track_modes`.
    threshold : dict, optional
        Keyword arguments of :func:`instability_threshold`.
    timeout : float, optional
        Seconds to wait for the whole sweep on an executor; points not
        finished by then are cancelled and reported in ``result.errors``
        (``None``: wait as long as it takes).

    Returns
    -------
    SweepResult
        A point whose build or solve raised, whose worker died beyond the
        cluster's retries, or that did not finish within ``timeout`` appears in
        ``result.errors`` with the reason, and is skipped by the tracking; a
        warning is issued.  Every point is in ``result.table`` or in
        ``result.errors``.

    Raises
    ------
    TypeError
        ``build_system`` not callable, ``values`` not a sequence, a band edge
        or flag of the wrong type, ``executor`` or ``progress`` of an unusable
        type (a scheduler address string: open a ``distributed.Client``).
    ValueError
        No values, an unknown ``kind`` or ``method``, a reversed, empty or
        negative band (checked once, before any point is solved), a bad
        ``timeout``.

    Notes
    -----
    Fast projected sweeps: build one basis, project the family once and sweep
    the small dense family, e.g. ``sweep(basis.reduce_family(LinearFamily(K_s,
    K_int_unit, M)), kc_values, ...)``; eigenvectors are then in basis
    coordinates (``basis.expand(V)`` gives the DOFs; the MAC used for tracking
    is the mass-weighted one since the basis is M-orthonormal).
    ``method='projected', basis=...`` instead projects the full matrices at
    every point.  With a process pool, limit BLAS threads per worker (e.g.
    ``OPENBLAS_NUM_THREADS=1``) to avoid oversubscription.

    Examples
    --------
    >>> import numpy as np
    >>> res = sweep(lambda p: (np.array([[2.0, p], [-1.0, 2.0]]) * 1e6, np.eye(2)), [0.0, 0.5, 1.5])
    >>> res.table.query("unstable")[["param", "branch"]].values.tolist()
    [[0.5, 1.0], [1.5, 1.0]]
    """
    if not callable(build_system):
        raise TypeError(f"build_system must be callable (value -> (K, M) or (s, V)), got {build_system!r}")
    if isinstance(values, (str, bytes)) or not hasattr(values, "__iter__"):
        raise TypeError(f"values must be a sequence of parameter values, got {values!r}")
    if hasattr(values, "__len__"):
        checks.points_guard("values", len(values))   # before a generator or range is listed
    values = list(values)
    if not values:
        raise ValueError("values must not be empty")
    checks.points_guard("values", len(values))
    check = getattr(build_system, "check", None)
    if callable(check):                       # a family's own parameter check, before any point
        values = [check(v) for v in values]
    checks.choice("kind", kind, ("system", "modes"))
    if kind == "system":   # a bad band would fail every point: refuse it before the sweep
        if fmax_hz is None:
            checks.real("fmin_hz", fmin_hz, 0.0, unit="Hz")
        else:
            checks.band("(fmin_hz, fmax_hz)", (fmin_hz, fmax_hz))
        checks.choice("method", method, ("direct", "projected"))
    for name, v in (("keep_vectors", keep_vectors), ("track", track)):
        checks.flag(name, v)
    if timeout is not None and not (np.isscalar(timeout) and np.isfinite(timeout) and timeout > 0):
        raise ValueError(f"timeout must be a number of seconds > 0 or None, got {timeout!r}")
    solver_kwargs = dict(fmin_hz=fmin_hz, fmax_hz=fmax_hz, method=method, **solver_options)
    if basis is not None:
        solver_kwargs["basis"] = basis
    worker = _SweepPoint(build_system, kind, solver_kwargs)
    n = len(values)
    t0 = time.perf_counter()
    report = _progress_hook(progress, n, t0)
    ex, client = _open_executor(executor)
    if ex is None:
        raw = []
        for i, v in enumerate(values):
            raw.append(worker(v))
            report(i + 1)
    else:
        if client is not None and n:
            # one copy of the solver per worker (a dask replica survives a lost worker)
            task, first = _Call(), client.scatter(worker, broadcast=True, hash=False)
            batches = _batches(n, CLUSTER_BATCHES_PER_THREAD * _cluster_size(client))
            futures = [ex.submit(task, first, [values[i] for i in b]) for b in batches]
            raw = _spread(batches, _collect(futures, report, timeout, t0,
                                            weights=[b.size for b in batches]), n)
        elif not isinstance(ex, cf.ProcessPoolExecutor):
            # threads or a custom executor: nothing is pickled, one task per point
            raw = _collect([ex.submit(worker, v) for v in values], report, timeout, t0)
        else:
            batches = _batches(n, _pool_size(ex))
            task = _Batch(worker)
            futures = [ex.submit(task, [values[i] for i in b]) for b in batches]
            raw = _spread(batches, _collect(futures, report, timeout, t0,
                                            weights=[b.size for b in batches]), n)

    modes, err_rows = [], []
    for i, (v, r) in enumerate(zip(values, raw)):
        if r[0] == "ok":
            modes.append((r[1], r[2]))
        else:
            modes.append(None)
            err_rows.append(dict(point=i, param=v, error=r[1]))
    errors = pd.DataFrame(err_rows, columns=["point", "param", "error"])
    if len(errors):
        warnings.warn(f"sweep: {len(errors)} of {n} points failed (see result.errors)",
                      RuntimeWarning, stacklevel=2)
    labels = track_modes(modes, **(tracking or {})) if track else [
        None if m is None else np.full(m[0].size, -1) for m in modes]
    thr_kw = threshold or {}
    parts = []
    for i, (v, m, lab) in enumerate(zip(values, modes, labels)):
        if m is None:
            continue
        s = m[0]
        thr = instability_threshold(s, **thr_kw)
        parts.append(pd.DataFrame(dict(
            param=np.full(s.size, v, dtype=object if not np.isscalar(v) else None),
            point=i, mode=np.arange(s.size), branch=lab, sigma=s.real, omega=s.imag,
            f_hz=s.imag / TWO_PI, sigma_ansys=s.real / TWO_PI,
            zeta=-s.real / np.maximum(np.abs(s), 1e-300), sigma_thr=thr,
            unstable=s.real > thr)))
    cols = ["param", "point", "mode", "branch", "sigma", "omega", "f_hz", "sigma_ansys",
            "zeta", "sigma_thr", "unstable"]
    table = pd.concat(parts, ignore_index=True) if parts else pd.DataFrame(columns=cols)
    branches = branch_summary(table) if (track and len(table)) else pd.DataFrame()
    if not keep_vectors:
        modes = [None if m is None else (m[0], None) for m in modes]
    return SweepResult(table, errors, modes, branches)
