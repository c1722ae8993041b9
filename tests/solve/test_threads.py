"""The small dense eigen-solves run on one BLAS thread whatever the caller's environment says."""

import numpy as np
import scipy.linalg as sla
from threadpoolctl import threadpool_info, threadpool_limits

from squeal.solve import cea, threads


def _blas_threads():
    return sorted({p["num_threads"] for p in threadpool_info() if p["user_api"] == "blas"})


def test_dense_solve_runs_on_one_blas_thread(monkeypatch):
    seen = []
    real_eig = sla.eig

    def spy(*args, **kwargs):
        seen.append(_blas_threads())
        return real_eig(*args, **kwargs)

    monkeypatch.setattr(sla, "eig", spy)
    rng = np.random.default_rng(0)
    K = rng.normal(size=(40, 40)) + 40 * np.eye(40)          # unsymmetric: the eig path
    with threadpool_limits(limits=2, user_api="blas"):        # as a caller's environment might
        before = _blas_threads()
        s, V = cea.complex_modes(K, np.eye(40), None, 0.0, 1e6, method="direct")
        after = _blas_threads()
    assert seen and all(t == [1] for t in seen)
    assert after == before                                    # the caller's setting is restored
    assert s.size > 0


def test_large_dense_problems_keep_the_callers_setting():
    with threadpool_limits(limits=2, user_api="blas"):
        before = _blas_threads()
        with threads.dense_blas_limit(threads.SMALL_DENSE_N + 1):
            inside = _blas_threads()
        with threads.dense_blas_limit(threads.SMALL_DENSE_N):
            small = _blas_threads()
    assert inside == before
    assert small == [1]
