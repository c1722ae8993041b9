"""BLAS threads of the package's small dense eigen-solves.

The projected complex eigenproblems of a sweep are small and dense (a few
hundred unknowns).  On such sizes a threaded BLAS spends more time
synchronising its threads than computing; on a 2-core machine with the
default two OpenBLAS threads a projected point of the Chapter 7 model took
about ten times longer than with one, and several sweep workers in parallel
oversubscribe the cores.  The solvers therefore run their dense LAPACK calls
up to :data:`SMALL_DENSE_N` unknowns on one BLAS thread, inside the package
(:func:`dense_blas_limit`), so their speed no longer depends on how the
caller's environment sets ``OPENBLAS_NUM_THREADS``; larger dense problems
keep the caller's setting.  The limit is restored on exit.
"""

from __future__ import annotations

from contextlib import nullcontext
from functools import lru_cache

from threadpoolctl import ThreadpoolController

__all__ = ["SMALL_DENSE_N", "dense_blas_limit", "one_blas_thread", "clear_caches"]

#: Dense problems up to this many unknowns run on one BLAS thread.
SMALL_DENSE_N = 2000


@lru_cache(maxsize=1)
def _controller() -> ThreadpoolController:
    """The process's thread-pool controller (created on first use, not at import)."""
    return ThreadpoolController()


def clear_caches() -> None:
    """Forget the process's thread-pool controller (a new one is made on next use, e.g. after loading a BLAS).

    Examples
    --------
    >>> clear_caches()
    >>> with dense_blas_limit(2):
    ...     pass
    """
    _controller.cache_clear()


def dense_blas_limit(n: int):
    """Context manager: one BLAS thread for a dense problem of ``n`` unknowns.

    Parameters
    ----------
    n : int
        Size of the dense problem (rows of the matrices).

    Returns
    -------
    context manager
        ``threadpoolctl`` limit of the BLAS pools to one thread if
        ``n <= SMALL_DENSE_N``, otherwise a context that changes nothing.

    Examples
    --------
    >>> import numpy as np, scipy.linalg as sla
    >>> with dense_blas_limit(3):
    ...     w = sla.eigvalsh(np.diag([3.0, 1.0, 2.0]))
    >>> w.tolist()
    [1.0, 2.0, 3.0]
    """
    if int(n) > SMALL_DENSE_N:
        return nullcontext()
    return _controller().limit(limits=1, user_api="blas")


def one_blas_thread():
    """Set this process's BLAS pools to one thread for good (a process-pool worker's initializer).

    Workers of a pool on an N-core machine each inherit the BLAS default of N threads, so
    two workers on two cores run four: the command line's 200-point sweep on 2 workers took
    9.6 s so, 5.9 s with one BLAS thread per worker (1 worker: 10.8 s and 8.0 s).

    Returns
    -------
    threadpoolctl limiter
        Its ``restore_original_limits()`` undoes the setting.

    Examples
    --------
    >>> lim = one_blas_thread()
    >>> all(p["num_threads"] == 1 for p in _controller().select(user_api="blas").info())
    True
    >>> lim.restore_original_limits()
    """
    return _controller().limit(limits=1, user_api="blas")
