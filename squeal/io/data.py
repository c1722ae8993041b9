"""Access to the CSV tables shipped as package data (``data/`` as ``squeal._data``), checked.

Every table carries units in its column names and a ``provenance`` column
(thesis section, table, equation or appendix line).  This module finds and
reads them (through :mod:`importlib.resources`, so an installed package reads
its own copy); interpretation lives with the module that uses a table.
Nothing is read at import time.

Integrity (``data/MANIFEST.csv``)
    The manifest lists every shipped data file with its SHA-256, its size,
    its columns and which of them are numeric; ``tools/update_manifest.py``
    regenerates it (a test fails if it is stale).  The first time a file is
    located (:func:`data_path`, hence :func:`load_table` and every loader) its
    digest is compared with the manifest's -- once per file and process, so
    later reads cost nothing.  A file that differs is refused with
    :class:`ModifiedDataError` naming it, unless the user opts in to modified
    data, by :func:`allow_modified_data` or the environment variable
    ``SQUEAL_ALLOW_MODIFIED_DATA=1``; then a warning names the file, and every
    comparison table (:class:`squeal.validation.table.ComparisonTable`) says
    "modified data" in its title line (:func:`modified_banner`).  A modified
    table must still have the manifest's columns, the same number of fields on
    every line and numbers in its numeric columns; otherwise
    :class:`MalformedTableError` gives the file name and the line.

Own copies of the tables
    ``SQUEAL_DATA_DIR=/path/to/copy`` makes the package read the tables from
    another directory (e.g. an edited copy of ``data/``); they are checked
    against the *shipped* manifest like the package's own.
"""

from __future__ import annotations

import csv
import hashlib
import io
import os
import re
import warnings
from functools import lru_cache
from importlib import resources
from pathlib import Path

import pandas as pd

__all__ = [
    "DATA_PACKAGE",
    "MANIFEST_NAME",
    "ENV_ALLOW_MODIFIED",
    "ENV_DATA_DIR",
    "DataIntegrityError",
    "ModifiedDataError",
    "MalformedTableError",
    "data_dir",
    "data_path",
    "load_table",
    "read_csv",
    "list_tables",
    "allow_modified_data",
    "modified_data_allowed",
    "modified_tables",
    "modified_banner",
    "manifest",
    "build_manifest",
    "manifest_text",
    "clear_caches",
    "cache_info",
]

#: The package that holds the tables (the checkout's ``data/`` directory).
DATA_PACKAGE = "squeal._data"
#: The manifest of the shipped data files (in the package, never in ``SQUEAL_DATA_DIR``).
MANIFEST_NAME = "MANIFEST.csv"
#: Environment variable that opts in to modified data (``1``, ``true`` or ``yes``).
ENV_ALLOW_MODIFIED = "SQUEAL_ALLOW_MODIFIED_DATA"
#: Environment variable naming another directory to read the tables from.
ENV_DATA_DIR = "SQUEAL_DATA_DIR"
#: File types that the manifest covers.
_SHIPPED_SUFFIXES = (".csv", ".md")

_state = {"allow": None}
_modified: dict[str, str] = {}


class DataIntegrityError(ValueError):
    """A data table is not the shipped one, or is malformed."""


class ModifiedDataError(DataIntegrityError):
    """A data table differs from the shipped manifest and modified data is not allowed."""


class MalformedTableError(DataIntegrityError):
    """A data table cannot be read as the table it should be (file name and line in the message)."""


# ----------------------------------------------------------------------------- locations
def data_dir():
    """The directory of the tables (``SQUEAL_DATA_DIR`` if set, else the package's).

    Returns an :class:`importlib.resources.abc.Traversable` (a :class:`pathlib.Path`
    for ``SQUEAL_DATA_DIR``).

    Examples
    --------
    >>> (data_dir() / "tolerances.csv").is_file()
    True
    """
    other = os.environ.get(ENV_DATA_DIR)
    return Path(other) if other else resources.files(DATA_PACKAGE)


def _stem(name: str) -> str:
    if not isinstance(name, str):
        raise TypeError(f"name (data table) must be a string, got {type(name).__name__} {name!r}")
    return name[:-4] if name.endswith(".csv") else name


def data_path(name: str):
    """Return the location of table ``name`` (with or without ``.csv``), checked against the manifest.

    Raises
    ------
    TypeError
        If ``name`` is not a string.
    FileNotFoundError
        If no such table exists; the message lists the available tables.
    ModifiedDataError
        If the file differs from the shipped manifest and modified data is not allowed.
    MalformedTableError
        If a modified file lacks a column, has a line with another number of
        fields or a non-number in a numeric column.

    Examples
    --------
    >>> data_path("tolerances").name
    'tolerances.csv'
    """
    stem = _stem(name)
    path = data_dir() / f"{stem}.csv"
    if stem == MANIFEST_NAME[:-4] or not path.is_file():
        raise FileNotFoundError(
            f"no data table {stem!r} in {data_dir()}; available: {', '.join(list_tables())}"
        )
    _verify(path)
    return path


def list_tables() -> list[str]:
    """Names (without ``.csv``) of all tables, sorted (the manifest itself is not a table).

    Examples
    --------
    >>> "disc_nodes" in list_tables()
    True
    """
    return sorted(p.name[:-4] for p in data_dir().iterdir()
                  if p.name.endswith(".csv") and p.name != MANIFEST_NAME)


# ----------------------------------------------------------------------------- opting in
def allow_modified_data(allow: bool | None = True):
    """Opt in (``True``) or out (``False``) of modified data tables; ``None``: follow the environment.

    Without a call, ``SQUEAL_ALLOW_MODIFIED_DATA=1`` (or ``true``, ``yes``)
    opts in.  Returns the previous setting.

    Examples
    --------
    >>> previous = allow_modified_data(False)
    >>> modified_data_allowed()
    False
    >>> _ = allow_modified_data(previous)
    """
    if allow is not None and not isinstance(allow, bool):
        raise TypeError(f"allow must be True, False or None, got {allow!r}")
    prev = _state["allow"]
    _state["allow"] = allow
    return prev


def modified_data_allowed() -> bool:
    """Whether modified data tables are accepted (see :func:`allow_modified_data`)."""
    if _state["allow"] is not None:
        return _state["allow"]
    return os.environ.get(ENV_ALLOW_MODIFIED, "").strip().lower() in ("1", "true", "yes")


def modified_tables() -> tuple[str, ...]:
    """File names of the modified tables read so far in this process (sorted)."""
    return tuple(sorted(_modified))


def modified_banner() -> str:
    """``''``, or ``' [modified data: <files>]'`` once a modified table has been read.

    Examples
    --------
    >>> modified_banner()
    ''
    """
    names = modified_tables()
    return f" [modified data: {', '.join(names)}]" if names else ""


# ----------------------------------------------------------------------------- manifest
def _digest(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def manifest() -> dict:
    """The shipped manifest: ``{file: {'sha256', 'bytes', 'columns', 'numeric_columns'}}``.

    Always the package's own ``MANIFEST.csv`` (read on first use, then cached),
    whatever ``SQUEAL_DATA_DIR`` says.  A fresh copy is returned each call, so
    a caller may modify it without changing what the integrity check compares with.

    Returns
    -------
    dict
        ``{file name: {'sha256': str, 'bytes': int, 'columns': tuple, 'numeric_columns': tuple}}``.

    Raises
    ------
    DataIntegrityError
        If the manifest is missing from the package.

    Examples
    --------
    >>> m = manifest()
    >>> m["tolerances.csv"]["columns"][:2]
    ('kind', 'tol_kind')
    >>> m.clear()
    >>> "tolerances.csv" in manifest()
    True
    """
    return {name: dict(entry) for name, entry in _manifest().items()}


@lru_cache(maxsize=1)
def _manifest() -> dict:
    f = resources.files(DATA_PACKAGE) / MANIFEST_NAME
    if not f.is_file():
        raise DataIntegrityError(f"the data manifest {MANIFEST_NAME} is missing from {DATA_PACKAGE}; "
                                 "reinstall squeal (or run tools/update_manifest.py in a checkout)")
    rows = csv.DictReader(line for line in f.read_text(encoding="utf-8").splitlines()
                          if not line.startswith("#"))
    split = lambda s: tuple(s.split("|")) if s else ()  # noqa: E731
    return {r["file"]: dict(sha256=r["sha256"], bytes=int(r["bytes"]), columns=split(r["columns"]),
                            numeric_columns=split(r["numeric_columns"])) for r in rows}


def _csv_columns(text: str, name: str):
    """Columns and numeric columns of a shipped CSV (as pandas reads it)."""
    df = _parse(text, name)
    num = [c for c in df.columns if pd.api.types.is_numeric_dtype(df[c])
           and not pd.api.types.is_bool_dtype(df[c])]
    return list(df.columns), num


def build_manifest(directory) -> list[dict]:
    """Manifest rows of every ``.csv`` / ``.md`` file in ``directory`` (sorted by file name).

    What ``tools/update_manifest.py`` writes and the tests compare with the
    committed ``data/MANIFEST.csv``.
    """
    out = []
    for p in sorted(Path(directory).iterdir(), key=lambda p: p.name):
        if p.suffix not in _SHIPPED_SUFFIXES or p.name == MANIFEST_NAME:
            continue
        raw = p.read_bytes()
        cols, num = _csv_columns(raw.decode("utf-8"), p.name) if p.suffix == ".csv" else ([], [])
        out.append(dict(file=p.name, sha256=_digest(raw), bytes=len(raw), columns="|".join(cols),
                        numeric_columns="|".join(num)))
    return out


def manifest_text(rows) -> str:
    """The text of ``MANIFEST.csv`` for :func:`build_manifest` rows."""
    buf = io.StringIO()
    buf.write("# SHA-256, size, columns and numeric columns of every shipped data file (columns separated by |).\n"
              "# Generated by tools/update_manifest.py; checked by squeal.io.data at load. Do not edit by hand.\n")
    w = csv.DictWriter(buf, ["file", "sha256", "bytes", "columns", "numeric_columns"], lineterminator="\n")
    w.writeheader()
    w.writerows(rows)
    return buf.getvalue()


_checked: dict[str, tuple] = {}


def _digest_status(path):
    """``(matches, text)`` of one file, cached per path: ``text`` only when it differs."""
    key = str(path)
    if key not in _checked:
        raw = path.read_bytes()
        entry = _manifest().get(path.name)
        ok = entry is not None and entry["sha256"] == _digest(raw)
        _checked[key] = (ok, None if ok else raw.decode("utf-8", errors="replace"))
    return _checked[key]


def _verify(path) -> None:
    ok, text = _digest_status(path)
    if ok:
        return
    entry = _manifest().get(path.name)
    _check_structure(text, path.name, entry)
    why = ("is not in the shipped manifest" if entry is None
           else "differs from the shipped data (SHA-256 does not match data/MANIFEST.csv)")
    if not modified_data_allowed():
        raise ModifiedDataError(
            f"data table {path.name} ({path}) {why}: refusing to compute with edited data. "
            f"If the edit is intended, opt in with squeal.io.data.allow_modified_data(True) or "
            f"{ENV_ALLOW_MODIFIED}=1 (results are then marked 'modified data'); otherwise restore the "
            "file (reinstall, or git checkout data/)")
    if path.name not in _modified:
        _modified[path.name] = str(path)
        warnings.warn(f"using modified data table {path.name} ({why}); results are marked 'modified data'",
                      UserWarning, stacklevel=3)


# ----------------------------------------------------------------------------- structure
_NUMBER = re.compile(r"^[+-]?(\d+\.?\d*([eE][+-]?\d+)?|\.\d+([eE][+-]?\d+)?|nan|NaN|inf|-inf)$")


def _data_lines(text: str):
    """(line number, fields) of the non-comment, non-blank lines, fields as pandas splits them."""
    for no, line in enumerate(text.splitlines(), start=1):
        if not line.strip() or line.lstrip().startswith("#"):
            continue
        fields = next(csv.reader([line], skipinitialspace=True))
        yield no, fields


def _check_structure(text: str, file: str, entry) -> None:
    """Field counts on every line, the manifest's columns present, numbers in numeric columns."""
    lines = list(_data_lines(text))
    if not lines:
        raise MalformedTableError(f"data table {file}: no header line (the file is empty or all comments)")
    hno, header = lines[0]
    header = [h.strip() for h in header]
    if entry is not None:
        missing = [c for c in entry["columns"] if c not in header]
        if missing:
            raise MalformedTableError(f"data table {file}, line {hno} (header): missing column(s) "
                                      f"{missing}; expected {list(entry['columns'])}")
    num = {header.index(c) for c in (entry["numeric_columns"] if entry else ()) if c in header}
    for no, fields in lines[1:]:
        if len(fields) != len(header):
            raise MalformedTableError(f"data table {file}, line {no}: {len(fields)} fields, the header "
                                      f"(line {hno}) has {len(header)}")
        for j in num:
            v = fields[j].strip()
            if v and not _NUMBER.match(v):
                raise MalformedTableError(f"data table {file}, line {no}, column {header[j]!r}: "
                                          f"{v!r} is not a number")


def _parse(text: str, name: str, **kwargs) -> pd.DataFrame:
    try:
        return pd.read_csv(io.StringIO(text), comment="#", skipinitialspace=True, **kwargs)
    except (pd.errors.ParserError, pd.errors.EmptyDataError, ValueError) as e:
        m = re.search(r"line (\d+)", str(e))
        where = f", line {m.group(1)} (counted without comment lines)" if m else ""
        raise MalformedTableError(f"data table {name}{where}: {e}") from e


# ----------------------------------------------------------------------------- reading
def read_csv(name: str, **kwargs) -> pd.DataFrame:
    """Read table ``name`` (checked, :func:`data_path`) with :func:`pandas.read_csv` options ``kwargs``.

    ``#`` lines are comments.  Not cached (see :func:`load_table`).

    Raises
    ------
    ModifiedDataError, MalformedTableError, FileNotFoundError
        As :func:`data_path`; a parser error becomes a
        :class:`MalformedTableError` naming the file.
    """
    path = data_path(name)
    return _parse(path.read_text(encoding="utf-8"), path.name, **kwargs)


@lru_cache(maxsize=None)
def _read(where: str, stem: str) -> pd.DataFrame:
    return read_csv(stem)


def clear_caches() -> None:
    """Forget what this process has read: the tables, the manifest, the digests and the modified record.

    The next :func:`load_table` reads and checks its file again (e.g. after
    pointing ``SQUEAL_DATA_DIR`` at an edited copy), :func:`modified_tables`
    starts empty again.  The opt-in of :func:`allow_modified_data` is a setting,
    not a cache: it is kept.

    Examples
    --------
    >>> clear_caches()
    >>> cache_info().currsize
    0
    >>> _ = load_table("tolerances")
    >>> cache_info().currsize
    1
    """
    _read.cache_clear()
    _manifest.cache_clear()
    _checked.clear()
    _modified.clear()


def cache_info():
    """Hits, misses and size of the cache of tables read (:func:`functools.lru_cache` statistics).

    Returns
    -------
    functools._CacheInfo
        ``(hits, misses, maxsize, currsize)``; ``currsize`` is the number of tables held.

    Examples
    --------
    >>> cache_info().maxsize is None
    True
    """
    return _read.cache_info()


def load_table(name: str) -> pd.DataFrame:
    """Read table ``name`` as a :class:`pandas.DataFrame` (checked against the manifest).

    Lines starting with ``#`` are comments.  A fresh copy is returned each call,
    so callers may modify it freely (the file is read once per process and data
    directory; :func:`clear_caches` forgets it).

    Parameters
    ----------
    name : str
        The table's name, with or without ``.csv`` (:func:`list_tables` lists them).

    Returns
    -------
    pandas.DataFrame
        The table, units in the column names, with its ``provenance`` column.

    Raises
    ------
    TypeError
        If ``name`` is not a string.
    FileNotFoundError
        If no such table exists.
    ModifiedDataError
        If the table was edited and modified data is not allowed.
    MalformedTableError
        If the table is malformed (file name and line in the message).

    Examples
    --------
    >>> load_table("disc_nodes").shape[0]
    360
    """
    stem = _stem(name)
    data_path(stem)  # the integrity decision is taken at every call (the digest only once)
    return _read(os.environ.get(ENV_DATA_DIR, ""), stem).copy()
