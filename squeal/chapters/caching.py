"""Cached chapter tables that callers cannot change: :func:`cached_copy`, :func:`disk_cached`.

A chapter study is computed once per process and its table handed to every
caller; a caller that edits the table it got (an in-place ``drop``, a new
column) must not change what the next caller gets.  :func:`cached_copy` is
:func:`functools.lru_cache` returning a copy of each DataFrame, Series, array,
dict, list or tuple (recursively; other objects, e.g. models, as they are).

Beneath it, :func:`disk_cached` (or ``cached_copy(..., disk=True)``) shares a result
between processes through the opt-in disk cache :mod:`squeal.io.diskcache`
(``SQUEAL_TABLE_CACHE=<dir>``; off by default): the key is the function's name, its
bound arguments (defaults applied, the declared ``ignore`` ones left out) and the
stamp of the package, data and environment, so an entry is only ever served for the
code and data it was computed from.  Only functions whose result is a pure function
of those inputs are declared so; a call whose arguments have no stable text (a model,
an array) computes without the disk cache.
"""

from __future__ import annotations

import functools
import inspect

import numpy as np
import pandas as pd

from squeal.io import diskcache

__all__ = ["cached_copy", "disk_cached", "fresh", "no_disk_cache"]

#: Within this block every disk-cached function computes afresh (:func:`squeal.io.diskcache.no_disk_cache`).
no_disk_cache = diskcache.no_disk_cache


def fresh(value):
    """A copy of ``value`` that shares no mutable table with it (models and scalars as they are).

    Examples
    --------
    >>> import pandas as pd
    >>> t = pd.DataFrame({"a": [1, 2]})
    >>> fresh({"t": t})["t"] is t
    False
    """
    if isinstance(value, (pd.DataFrame, pd.Series, np.ndarray)):
        return value.copy()
    if isinstance(value, dict):
        return {k: fresh(v) for k, v in value.items()}
    if isinstance(value, list):
        return [fresh(v) for v in value]
    if isinstance(value, tuple) and not hasattr(value, "_fields"):
        return tuple(fresh(v) for v in value)
    return value


def disk_cached(ignore: tuple = ()):
    """Share the results of a function between processes through :mod:`squeal.io.diskcache`.

    When the disk cache is enabled (:func:`squeal.io.diskcache.enabled`), a call whose
    arguments (bound to the signature, defaults applied) have a stable text
    (:func:`squeal.io.diskcache.stable_repr`) returns the stored result if there is one,
    else computes and stores it; otherwise it just computes.  Declare only functions
    whose result depends on nothing but their arguments, the package, its data and the
    environment of :func:`squeal.io.diskcache.stamp`.

    Parameters
    ----------
    ignore : tuple of str
        Parameters left out of the key because they cannot change the result (an
        executor that only decides where the work runs).

    Examples
    --------
    >>> @disk_cached(ignore=("executor",))
    ... def total(n, executor=None):
    ...     return sum(range(n))
    >>> total(4)
    6
    """
    ignore = tuple(ignore)

    def decorate(fn):
        sig = inspect.signature(fn)
        unknown = sorted(set(ignore) - set(sig.parameters))
        if unknown:
            raise ValueError(f"ignore names parameters {unknown} that {fn.__qualname__} does not have")
        name = f"{fn.__module__}.{fn.__qualname__}"

        @functools.wraps(fn)
        def wrapper(*args, **kwargs):
            if not diskcache.enabled():
                return fn(*args, **kwargs)
            bound = sig.bind(*args, **kwargs)
            bound.apply_defaults()
            try:
                text = diskcache.stable_repr(tuple((k, v) for k, v in bound.arguments.items() if k not in ignore))
            except TypeError:
                return fn(*args, **kwargs)
            key = diskcache.entry_key(name, text)
            value = diskcache.lookup(key)
            if value is diskcache.MISSING:
                value = fn(*args, **kwargs)
                diskcache.store(key, value)
            return value

        wrapper.disk_ignore = ignore
        return wrapper
    return decorate


def cached_copy(maxsize: int | None = 128, *, disk: bool = False, ignore: tuple = ()):
    """:func:`functools.lru_cache` whose every call returns :func:`fresh` of the cached value.

    The wrapped function keeps ``cache_clear`` and ``cache_info`` (of the in-process
    cache; the disk cache, if any, is left as it is).

    Parameters
    ----------
    maxsize : int or None
        As :func:`functools.lru_cache`.
    disk : bool
        Put :func:`disk_cached` beneath the in-process cache (results shared between
        processes when the disk cache is enabled).
    ignore : tuple of str
        With ``disk``: parameters left out of the disk key (see :func:`disk_cached`).

    Examples
    --------
    >>> import pandas as pd
    >>> @cached_copy(maxsize=1)
    ... def table():
    ...     return pd.DataFrame({"a": [1, 2, 3]})
    >>> t = table()
    >>> t["a"] = 0
    >>> int(table()["a"].sum()), table.cache_info().hits
    (6, 1)
    """
    def decorate(fn):
        cached = functools.lru_cache(maxsize=maxsize)(disk_cached(ignore)(fn) if disk else fn)

        @functools.wraps(fn)
        def wrapper(*args, **kwargs):
            return fresh(cached(*args, **kwargs))

        wrapper.cache_clear = cached.cache_clear
        wrapper.cache_info = cached.cache_info
        return wrapper
    return decorate
