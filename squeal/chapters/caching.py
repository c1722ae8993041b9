"""Cached chapter tables that callers cannot change: :func:`cached_copy`.

A chapter study is computed once per process and its table handed to every
caller; a caller that edits the table it got (an in-place ``drop``, a new
column) must not change what the next caller gets.  :func:`cached_copy` is
:func:`functools.lru_cache` returning a copy of each DataFrame, Series, array,
dict, list or tuple (recursively; other objects, e.g. models, as they are).
"""

from __future__ import annotations

import functools

import numpy as np
import pandas as pd

__all__ = ["cached_copy", "fresh"]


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


def cached_copy(maxsize: int | None = 128):
    """:func:`functools.lru_cache` whose every call returns :func:`fresh` of the cached value.

    The wrapped function keeps ``cache_clear`` and ``cache_info``.

    Parameters
    ----------
    maxsize : int or None
        As :func:`functools.lru_cache`.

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
        cached = functools.lru_cache(maxsize=maxsize)(fn)

        @functools.wraps(fn)
        def wrapper(*args, **kwargs):
            return fresh(cached(*args, **kwargs))

        wrapper.cache_clear = cached.cache_clear
        wrapper.cache_info = cached.cache_info
        return wrapper
    return decorate
