"""The solve layer's only cache (the BLAS thread-pool controller): clearing it keeps the one-thread rule."""

from threadpoolctl import threadpool_info

from squeal.solve import threads


def _blas_threads():
    return sorted({p["num_threads"] for p in threadpool_info() if p["user_api"] == "blas"})


def test_clear_caches_makes_a_new_controller_that_still_limits():
    with threads.dense_blas_limit(10):
        first = _blas_threads()
    threads.clear_caches()
    with threads.dense_blas_limit(10):
        again = _blas_threads()
    assert first == again == [1]
