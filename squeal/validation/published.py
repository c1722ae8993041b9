"""The thesis's published values: one accessor for every chapter's ``data/chN_published.csv``.

Each chapter's table is indexed by ``id`` and carries ``value``, ``unit`` and
``provenance`` columns (plus chapter-specific ones such as ``group``); the
accessor adds ``unit_of_digit``, one unit of the last digit as printed
(:func:`printed_unit`), which the Ch 6 rows use as their tolerance scale.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np
import pandas as pd

from squeal.io.data import load_table, read_csv

__all__ = ["clear_caches", "CHAPTERS", "published", "published_value", "published_values", "unstable_range", "printed_unit",
           "raw_table"]

#: The chapters with a table of published values.
CHAPTERS = (4, 5, 6, 7, 8)


def raw_table(name: str) -> pd.DataFrame:
    """Table ``name`` with every cell as printed (strings), for the printed precision.

    Examples
    --------
    >>> raw_table("ch6_published").set_index("id").loc["eq649_slope", "value"]
    '47.221'
    """
    return read_csv(name, dtype=str)


def printed_unit(text: str) -> float:
    """One unit of the last printed digit of a number as printed (``'0.4220'`` -> 1e-4).

    Examples
    --------
    >>> printed_unit("0.4220"), printed_unit("1.59e-2")
    (0.0001, 0.0001)
    """
    t = str(text).strip().lower()
    mant, _, exp = t.partition("e")
    dec = len(mant.split(".")[1]) if "." in mant else 0
    return 10.0 ** (-dec + (int(exp) if exp else 0))


def _unit_or_nan(text) -> float:
    try:
        return printed_unit(text)
    except ValueError:
        return np.nan


def clear_caches() -> None:
    """Forget the parsed published tables (they are read again from ``data/`` on next use).

    The cached table itself is never handed out: :func:`published` returns a copy and the
    other accessors return numbers.
    """
    _table.cache_clear()


@lru_cache(maxsize=None)
def _table(chapter: int) -> pd.DataFrame:
    if chapter not in CHAPTERS:
        raise ValueError(f"chapter must be one of {CHAPTERS}, got {chapter!r}")
    df = load_table(f"ch{chapter}_published").set_index("id")
    raw = raw_table(f"ch{chapter}_published").set_index("id")
    df["unit_of_digit"] = [_unit_or_nan(v) for v in raw["value"]]
    return df


def published(chapter: int) -> pd.DataFrame:
    """``data/ch{chapter}_published.csv`` indexed by id, with ``unit_of_digit`` (a copy).

    Examples
    --------
    >>> published(6).loc["eq649_slope", ["value", "unit_of_digit"]].tolist()
    [47.221, 0.001]
    """
    return _table(int(chapter)).copy()


def published_value(chapter: int, key: str, digit: bool = False) -> tuple:
    """``(value, provenance)`` of one published number, or ``(value, unit_of_digit, provenance)``.

    Examples
    --------
    >>> value, where = published_value(7, "A_f_lo")
    >>> value
    8917.0
    """
    p = _table(int(chapter)).loc[key]
    if digit:
        return float(p["value"]), float(p["unit_of_digit"]), str(p["provenance"])
    return float(p["value"]), str(p["provenance"])


def published_values(chapter: int, keys) -> tuple:
    """The published values of ``keys`` (ids of ``data/ch{chapter}_published.csv``), as floats.

    Parameters
    ----------
    chapter : int
        4 ... 8.
    keys : iterable of str
        Ids of the chapter's table.

    Returns
    -------
    tuple of float

    Raises
    ------
    KeyError
        An id the table does not have (named).

    Examples
    --------
    >>> published_values(8, ["lead_re_max", "uni_re_max"])
    (107.0, 175.0)
    """
    t = _table(int(chapter))
    keys = list(keys)
    missing = [k for k in keys if k not in t.index]
    if missing:
        raise KeyError(f"data/ch{int(chapter)}_published.csv has no id {missing}")
    return tuple(float(t.loc[k, "value"]) for k in keys)


def unstable_range(chapter: int, prefix: str) -> tuple:
    """``(kc_lo, kc_hi, f_lo, f_hi)`` of one thesis mode's unstable range (MN/m, Hz) as published.

    Reads the ids ``{prefix}kc_lo``, ``{prefix}kc_hi``, ``{prefix}f_lo`` and
    ``{prefix}f_hi``; where the thesis prints one value only (no ``_hi`` id, e.g.
    mode B of Table 7.1: one K_c, one frequency) the upper end is the lower one.

    Parameters
    ----------
    chapter : int
        4 ... 8.
    prefix : str
        The mode's id prefix, e.g. ``'A_'`` (Table 7.1) or ``'ks240_G_'`` (§7.3.2).

    Returns
    -------
    tuple of float

    Examples
    --------
    >>> unstable_range(7, "A_")
    (100.0, 250.0, 8917.0, 9236.0)
    >>> unstable_range(7, "B_")
    (150.0, 150.0, 4799.0, 4799.0)
    """
    t = _table(int(chapter))
    out = []
    for q in ("kc", "f"):
        (lo,) = published_values(chapter, [f"{prefix}{q}_lo"])
        hi = float(t.loc[f"{prefix}{q}_hi", "value"]) if f"{prefix}{q}_hi" in t.index else lo
        out += [lo, hi]
    return tuple(out)
