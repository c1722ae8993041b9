"""Access to the CSV tables shipped as package data (``data/`` as ``squeal._data``).

Every table carries units in its column names and a ``provenance`` column
(thesis section, table, equation or appendix line).  This module only finds
and reads them (through :mod:`importlib.resources`, so an installed package
reads its own copy); interpretation lives with the module that uses a table.
Nothing is read at import time.
"""

from __future__ import annotations

from functools import lru_cache
from importlib import resources

import pandas as pd

__all__ = ["DATA_PACKAGE", "data_dir", "data_path", "load_table", "list_tables"]

#: The package that holds the tables (the checkout's ``data/`` directory).
DATA_PACKAGE = "squeal._data"


def data_dir():
    """The directory of the tables, a :class:`importlib.resources.abc.Traversable`.

    Examples
    --------
    >>> (data_dir() / "tolerances.csv").is_file()
    True
    """
    return resources.files(DATA_PACKAGE)


def data_path(name: str):
    """Return the location of table ``name`` (with or without ``.csv``).

    Raises
    ------
    FileNotFoundError
        If no such table exists; the message lists the available tables.

    Examples
    --------
    >>> data_path("tolerances").name
    'tolerances.csv'
    """
    stem = name[:-4] if name.endswith(".csv") else name
    path = data_dir() / f"{stem}.csv"
    if not path.is_file():
        raise FileNotFoundError(
            f"no data table {stem!r} in {DATA_PACKAGE}; available: {', '.join(list_tables())}"
        )
    return path


def list_tables() -> list[str]:
    """Names (without ``.csv``) of all tables, sorted.

    Examples
    --------
    >>> "disc_nodes" in list_tables()
    True
    """
    return sorted(p.name[:-4] for p in data_dir().iterdir() if p.name.endswith(".csv"))


@lru_cache(maxsize=None)
def _read(stem: str) -> pd.DataFrame:
    with data_path(stem).open("r", encoding="utf-8") as f:
        return pd.read_csv(f, comment="#", skipinitialspace=True)


def load_table(name: str) -> pd.DataFrame:
    """Read table ``name`` as a :class:`pandas.DataFrame`.

    Lines starting with ``#`` are comments.  A fresh copy is returned each call,
    so callers may modify it freely.

    Examples
    --------
    >>> load_table("disc_nodes").shape[0]
    360
    """
    stem = name[:-4] if name.endswith(".csv") else name
    return _read(stem).copy()
