"""squeal.solve.sweeps: executors, the progress hook, timeouts and lost points (no cluster here;
the real dask cluster is tests/solve/test_sweeps_cluster.py)."""

import concurrent.futures as cf
import os
import threading
import time
from concurrent.futures import ProcessPoolExecutor, ThreadPoolExecutor

import numpy as np
import pandas as pd
import pytest

from squeal.solve.sweeps import sweep


def _system(p):
    """2-DOF flutter toy: unstable for p > 0 (coalescence at p = 0)."""
    return np.array([[2.0, p], [-1.0, 2.0]]) * 1e6, np.eye(2)


def _slow_system(p):
    if p >= 0.9:
        time.sleep(4.0)
    return _system(p)


VALUES = [0.0, 0.3, 0.6, 0.9, 1.2]


def test_progress_callable_sees_every_point_in_order_of_completion():
    calls = []
    r = sweep(_system, VALUES, progress=lambda done, total: calls.append((done, total)))
    assert calls == [(i, 5) for i in range(1, 6)]
    assert r.errors.empty
    with ThreadPoolExecutor(2) as ex:
        calls.clear()
        sweep(_system, VALUES, executor=ex, progress=lambda d, t: calls.append((d, t)))
    assert [c[0] for c in calls] == [1, 2, 3, 4, 5] and {c[1] for c in calls} == {5}


def test_progress_true_prints_lines(capsys):
    sweep(_system, VALUES[:2], progress=True)
    assert "sweep: 2/2 points" in capsys.readouterr().err


class _CustomFuture:
    """A future that is not a concurrent.futures.Future (the polling path)."""

    def __init__(self, fn, v):
        self._out, self._exc, self._done = None, None, threading.Event()

        def run():
            try:
                self._out = fn(v)
            except Exception as e:  # noqa: BLE001
                self._exc = e
            self._done.set()

        threading.Thread(target=run).start()

    def done(self):
        return self._done.is_set()

    def result(self):
        self._done.wait()
        if self._exc is not None:
            raise self._exc
        return self._out

    def cancel(self):
        return False


class _CustomExecutor:
    def submit(self, fn, v):
        return _CustomFuture(fn, v)


def test_any_object_with_submit_is_an_executor():
    r0 = sweep(_system, VALUES)
    r1 = sweep(_system, VALUES, executor=_CustomExecutor())
    pd.testing.assert_frame_equal(r1.table, r0.table)


class _FailingFuture:
    def done(self):
        return True

    def result(self):
        raise ConnectionError("worker went away")

    def cancel(self):
        return False


class _HalfBroken:
    """Every second point's future fails the way a lost worker's does."""

    def __init__(self):
        self.n = 0

    def submit(self, fn, v):
        self.n += 1
        if self.n % 2 == 0:
            return _FailingFuture()
        f = cf.Future()
        f.set_result(fn(v))
        return f


def test_lost_futures_are_reported_never_dropped():
    with pytest.warns(RuntimeWarning, match="2 of 5 points failed"):
        r = sweep(_system, VALUES, executor=_HalfBroken())
    assert list(r.errors["point"]) == [1, 3]
    assert all("ConnectionError: worker went away" in e for e in r.errors["error"])
    present = set(r.table["point"]) | set(r.errors["point"])
    assert present == set(range(len(VALUES)))


def test_timeout_reports_unfinished_points():
    ex = ThreadPoolExecutor(2)
    t0 = time.perf_counter()
    with pytest.warns(RuntimeWarning, match="2 of 5 points failed"):
        r = sweep(_slow_system, VALUES, executor=ex, timeout=1.5)
    assert time.perf_counter() - t0 < 10.0
    assert list(r.errors["param"]) == [0.9, 1.2] or set(r.errors["param"]) == {0.9, 1.2}
    assert all("TimeoutError" in e for e in r.errors["error"])
    assert set(r.table["point"]) == {0, 1, 2}
    ex.shutdown(wait=False, cancel_futures=True)


def test_broken_process_pool_points_are_errors():
    """A process pool whose worker dies: every point it lost is in errors."""
    with ProcessPoolExecutor(1) as ex, pytest.warns(RuntimeWarning):
        r = sweep(_exit_at_half, VALUES, executor=ex)
    assert set(r.table["point"]) | set(r.errors["point"]) == set(range(5))
    assert len(r.errors) >= 1
    assert r.errors["error"].str.contains("BrokenProcessPool").all()


def _exit_at_half(p):
    if p == 0.6:
        os._exit(1)
    return _system(p)


@pytest.mark.parametrize("kwargs, exc, match", [
    (dict(executor=42), TypeError, "executor"),
    (dict(progress="yes"), TypeError, "progress"),
    (dict(timeout=-1.0), ValueError, "timeout"),
    (dict(executor="tcp://127.0.0.1:8786"), TypeError, "distributed.Client"),
])
def test_bad_arguments(kwargs, exc, match):
    with pytest.raises(exc, match=match):
        sweep(_system, VALUES, **kwargs)


class _CountedSystem:
    """A build_system that counts how often it is pickled (in this process, on submission)."""

    pickled = 0

    def __call__(self, p):
        return _system(p)

    def __getstate__(self):
        type(self).pickled += 1
        return {}


def test_process_pool_gets_the_points_in_batches():
    """The shared worker is pickled once per batch (2 per process), not once per point; same results."""
    values = list(np.linspace(0.0, 1.2, 40))
    ref = sweep(_system, values)
    _CountedSystem.pickled = 0
    with ProcessPoolExecutor(2) as ex:
        r = sweep(_CountedSystem(), values, executor=ex)
    assert _CountedSystem.pickled <= 4
    pd.testing.assert_frame_equal(r.table, ref.table)
