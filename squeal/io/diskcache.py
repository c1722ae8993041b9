"""An opt-in disk cache of computed tables, shared by processes: :func:`lookup`, :func:`store`.

Off unless the environment variable ``SQUEAL_TABLE_CACHE`` names a directory (the
Makefile sets ``book/_build/.squeal_tables``, a git-ignored build directory, for
``make book`` and ``make test``; a notebook run interactively without it computes
everything as before).  The directory may not lie inside the package or its data
(their bytes are part of every key).

Key
    :func:`entry_key` hashes (SHA-256) the function's module and qualified name, a
    stable text of its arguments (:func:`stable_repr`: numbers by ``repr``, strings,
    tuples, lists, dicts, sets, enums and dataclasses of those; anything else is not
    keyable and the caller computes without the cache) and :func:`stamp`, computed once
    per process: the bytes of every file of the package ``squeal/`` and of its data
    tables (``squeal._data``, i.e. ``data/``), the versions of Python, numpy, scipy and
    pandas, the BLAS-thread variables (``OPENBLAS_NUM_THREADS``, ``OMP_NUM_THREADS``,
    ``MKL_NUM_THREADS``), the BLAS kernel (``OPENBLAS_CORETYPE``) and where ``ccx`` is
    found.  Any change of code, data or environment therefore gives new keys: an entry
    is never served for a tree it was not computed from.

Bypass
    :func:`enabled` is false (nothing read, nothing written) when the variable is unset
    or empty, inside :func:`no_disk_cache`, and whenever the data may differ from the
    shipped tables: ``SQUEAL_DATA_DIR`` set, modified data allowed
    (:func:`squeal.io.data.modified_data_allowed`) or modified tables read.

Entries
    One pickle file per key, written to a temporary file in the same directory and
    moved into place with :func:`os.replace`, so that concurrent writers and readers
    see either no entry or a whole one.  An entry that cannot be read (truncated,
    corrupt, from another pickle protocol) counts as absent: the caller recomputes and
    overwrites it.
"""

from __future__ import annotations

import contextlib
import dataclasses
import enum
import functools
import hashlib
import os
import pickle
import shutil
import sys
import tempfile
from importlib import metadata, resources
from pathlib import Path

from squeal.io import data

__all__ = ["ENV_TABLE_CACHE", "MISSING", "STAMP_VARIABLES", "cache_dir", "digest", "enabled", "entry_key",
           "environment", "lookup", "no_disk_cache", "package_files", "stable_repr", "stamp", "store"]

#: The environment variable naming the cache directory.
ENV_TABLE_CACHE = "SQUEAL_TABLE_CACHE"
#: What :func:`lookup` returns for an absent or unreadable entry.
MISSING = object()
#: Environment variables that change results and are part of :func:`stamp`.
STAMP_VARIABLES = ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS", "OPENBLAS_CORETYPE")
_PACKAGE = Path(__file__).resolve().parents[1]
_SKIP_PARTS = {"__pycache__", ".ipynb_checkpoints", ".pytest_cache"}
_SUFFIX = ".pkl"
_switch = {"off": 0}  # depth of no_disk_cache() blocks in this process


def package_files():
    """``(relative name, bytes)`` of every file of the package and of its data tables, sorted.

    Examples
    --------
    >>> names = [n for n, _ in package_files()]
    >>> "squeal/io/diskcache.py" in names and "data/tolerances.csv" in names
    True
    """
    for p in sorted(_PACKAGE.rglob("*")):
        rel = p.relative_to(_PACKAGE.parent)
        if p.is_file() and not _SKIP_PARTS & set(rel.parts) and p.suffix != ".pyc":
            yield rel.as_posix(), p.read_bytes()
    shipped = resources.files(data.DATA_PACKAGE)
    for entry in sorted(shipped.iterdir(), key=lambda e: e.name):
        if entry.is_file():
            yield f"data/{entry.name}", entry.read_bytes()


def environment() -> tuple[str, ...]:
    """The environment part of :func:`stamp`: Python, numpy, scipy, pandas, BLAS variables, ``ccx``.

    Examples
    --------
    >>> any(e.startswith("numpy=") for e in environment())
    True
    """
    env = [f"python={sys.version}", f"ccx={shutil.which('ccx')}"]
    env += [f"{d}={metadata.version(d)}" for d in ("numpy", "scipy", "pandas")]
    env += [f"{v}={os.environ.get(v)}" for v in STAMP_VARIABLES]
    return tuple(env)


def digest(files, env=()) -> str:
    """SHA-256 over ``(name, bytes)`` pairs (name and content of each) and the strings ``env``.

    Examples
    --------
    >>> digest([("a", b"1")]) == digest([("a", b"2")])
    False
    """
    h = hashlib.sha256()
    for name, content in files:
        h.update(name.encode() + b"\0" + hashlib.sha256(content).digest())
    h.update("\0".join(env).encode())
    return h.hexdigest()


@functools.lru_cache(maxsize=1)
def stamp() -> str:
    """:func:`digest` of :func:`package_files` and :func:`environment`, computed once per process.

    Examples
    --------
    >>> len(stamp()), stamp() == stamp()
    (64, True)
    """
    return digest(package_files(), environment())


def stable_repr(value) -> str:
    """A text of ``value`` that is the same in every process for equal values.

    Raises
    ------
    TypeError
        For a value with no such text (an executor, a model, an array): the caller
        then computes without the disk cache.

    Examples
    --------
    >>> stable_repr((1, 2.5, "a", None, {"b": True}))
    "(1,2.5,'a',None,{'b':True})"
    >>> stable_repr(object())
    Traceback (most recent call last):
    ...
    TypeError: no stable text for an argument of type object
    """
    if isinstance(value, enum.Enum):
        return f"{type(value).__module__}.{type(value).__qualname__}.{value.name}"
    if value is None or isinstance(value, (bool, int, float, str, bytes)):
        return repr(value)
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        fields = ",".join(f"{f.name}={stable_repr(getattr(value, f.name))}" for f in dataclasses.fields(value))
        return f"{type(value).__module__}.{type(value).__qualname__}({fields})"
    if type(value) in (tuple, list):
        inner = ",".join(stable_repr(v) for v in value)
        return f"({inner})" if type(value) is tuple else f"[{inner}]"
    if type(value) is dict:
        items = sorted((stable_repr(k), stable_repr(v)) for k, v in value.items())
        return "{" + ",".join(f"{k}:{v}" for k, v in items) + "}"
    if type(value) in (set, frozenset):
        return "{" + ",".join(sorted(stable_repr(v) for v in value)) + "}"
    raise TypeError(f"no stable text for an argument of type {type(value).__name__}")


def entry_key(name: str, arguments: str) -> str:
    """The key of one entry: SHA-256 of :func:`stamp`, ``name`` (module.qualname) and ``arguments``.

    Examples
    --------
    >>> entry_key("m.f", "(1,)") != entry_key("m.f", "(2,)")
    True
    """
    return hashlib.sha256("\0".join((stamp(), name, arguments)).encode()).hexdigest()


def cache_dir() -> Path | None:
    """The directory ``SQUEAL_TABLE_CACHE`` names, or None when unset or empty.

    Raises
    ------
    ValueError
        If it lies inside the package (its files are hashed into every key).
    """
    value = os.environ.get(ENV_TABLE_CACHE, "").strip()
    if not value:
        return None
    path = Path(value).resolve()
    if path == _PACKAGE or _PACKAGE in path.parents:
        raise ValueError(f"{ENV_TABLE_CACHE} must name a directory outside the package {_PACKAGE}, got {value!r}")
    return path


def enabled() -> bool:
    """Whether the disk cache is read and written now (see the module docstring)."""
    if _switch["off"] or cache_dir() is None:
        return False
    return not (os.environ.get(data.ENV_DATA_DIR) or data.modified_data_allowed() or data.modified_tables())


@contextlib.contextmanager
def no_disk_cache():
    """Within the block, :func:`enabled` is false (every cached function computes afresh).

    Examples
    --------
    >>> with no_disk_cache():
    ...     enabled()
    False
    """
    _switch["off"] += 1
    try:
        yield
    finally:
        _switch["off"] -= 1


def _path(key: str) -> Path:
    return cache_dir() / f"{key}{_SUFFIX}"


def lookup(key: str):
    """The value stored under ``key``, or :data:`MISSING` (absent, unreadable or disabled)."""
    if not enabled():
        return MISSING
    try:
        with open(_path(key), "rb") as f:
            return pickle.load(f)
    except Exception:  # absent, truncated or corrupt: recomputed by the caller
        return MISSING


def store(key: str, value) -> bool:
    """Write ``value`` under ``key`` atomically; False if disabled or ``value`` cannot be pickled."""
    if not enabled():
        return False
    try:
        payload = pickle.dumps(value, protocol=pickle.HIGHEST_PROTOCOL)
    except Exception:
        return False
    d = cache_dir()
    d.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=d, prefix=".tmp-", suffix=_SUFFIX)
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(payload)
        os.chmod(tmp, 0o644)  # mkstemp's 0600 would hide the entry from other users of the directory
        os.replace(tmp, _path(key))
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise
    return True
