"""Access to the CSV tables under ``data/``.

Every table carries units in its column names and a ``provenance`` column
(thesis section, table, equation or appendix line).  This module only finds
and reads them; interpretation lives with the module that uses a table.
"""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path

import pandas as pd

__all__ = ["DATA_DIR", "data_path", "load_table", "list_tables"]

#: Directory holding the CSV tables (``<repo>/data``).
DATA_DIR = Path(__file__).resolve().parent.parent / "data"


def data_path(name: str) -> Path:
    """Return the path of table ``name`` (with or without ``.csv``).

    Raises
    ------
    FileNotFoundError
        If no such table exists; the message lists the available tables.
    """
    stem = name[:-4] if name.endswith(".csv") else name
    path = DATA_DIR / f"{stem}.csv"
    if not path.is_file():
        raise FileNotFoundError(
            f"no data table {stem!r} in {DATA_DIR}; available: {', '.join(list_tables())}"
        )
    return path


def list_tables() -> list[str]:
    """Names (without ``.csv``) of all tables under ``data/``, sorted."""
    return sorted(p.stem for p in DATA_DIR.glob("*.csv"))


@lru_cache(maxsize=None)
def _read(path: Path) -> pd.DataFrame:
    return pd.read_csv(path, comment="#", skipinitialspace=True)


def load_table(name: str) -> pd.DataFrame:
    """Read table ``name`` from ``data/`` as a :class:`pandas.DataFrame`.

    Lines starting with ``#`` are comments.  A fresh copy is returned each call,
    so callers may modify it freely.
    """
    return _read(data_path(name)).copy()
