"""The disk cache of tables (squeal.io.diskcache): off unless asked, keys that follow the tree, safe entries."""

import dataclasses
import multiprocessing
import os
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

import squeal
from squeal.io import data, diskcache

PACKAGE = Path(squeal.__file__).resolve().parent


@pytest.fixture
def cache(tmp_path, monkeypatch):
    """The disk cache enabled on an empty directory (shipped data, nothing modified)."""
    monkeypatch.setenv(diskcache.ENV_TABLE_CACHE, str(tmp_path / "tables"))
    monkeypatch.delenv(data.ENV_DATA_DIR, raising=False)
    monkeypatch.delenv(data.ENV_ALLOW_MODIFIED, raising=False)
    return tmp_path / "tables"


def _frame(tag: int) -> pd.DataFrame:
    return pd.DataFrame({"tag": np.full(20_000, tag), "x": np.arange(20_000) * 0.5})


def test_disabled_when_the_variable_is_unset_or_empty(monkeypatch):
    for value in (None, "", "  "):
        if value is None:
            monkeypatch.delenv(diskcache.ENV_TABLE_CACHE, raising=False)
        else:
            monkeypatch.setenv(diskcache.ENV_TABLE_CACHE, value)
        assert diskcache.cache_dir() is None and not diskcache.enabled()
        assert diskcache.store("k", 1) is False and diskcache.lookup("k") is diskcache.MISSING


def test_enabled_with_a_directory_and_refused_inside_the_package(cache, monkeypatch):
    assert diskcache.enabled() and diskcache.cache_dir() == cache.resolve()
    monkeypatch.setenv(diskcache.ENV_TABLE_CACHE, str(PACKAGE / "tables"))
    with pytest.raises(ValueError, match=diskcache.ENV_TABLE_CACHE):
        diskcache.enabled()


def test_bypassed_inside_no_disk_cache_and_when_the_data_may_differ(cache, monkeypatch, tmp_path):
    with diskcache.no_disk_cache():
        assert not diskcache.enabled()
        with diskcache.no_disk_cache():
            assert not diskcache.enabled()
        assert not diskcache.enabled()
    assert diskcache.enabled()
    monkeypatch.setenv(data.ENV_DATA_DIR, str(tmp_path))
    assert not diskcache.enabled()
    monkeypatch.delenv(data.ENV_DATA_DIR)
    previous = data.allow_modified_data(True)
    try:
        assert not diskcache.enabled()
    finally:
        data.allow_modified_data(previous)
    monkeypatch.setenv(data.ENV_ALLOW_MODIFIED, "1")
    assert not diskcache.enabled()


def test_a_stored_table_comes_back_exactly(cache):
    t = _frame(3).assign(s=lambda d: d["x"].astype(str), f=lambda d: d["x"] / 3.0)
    assert diskcache.store("k", {"t": t, "n": 1})
    got = diskcache.lookup("k")
    pd.testing.assert_frame_equal(got["t"], t, check_exact=True)
    assert got["n"] == 1 and got["t"] is not t
    assert [p.name for p in cache.iterdir()] == ["k.pkl"]   # no temporary file left behind


def test_a_corrupt_or_truncated_entry_is_missing(cache):
    assert diskcache.store("k", _frame(1))
    path = cache / "k.pkl"
    whole = path.read_bytes()
    for broken in (whole[: len(whole) // 2], b"not a pickle", b""):
        path.write_bytes(broken)
        assert diskcache.lookup("k") is diskcache.MISSING
    assert diskcache.store("k", _frame(2))                  # overwritten by the recomputation
    assert int(diskcache.lookup("k")["tag"].iloc[0]) == 2


def test_a_value_that_cannot_be_pickled_is_not_stored(cache):
    assert diskcache.store("k", lambda: 1) is False
    assert diskcache.lookup("k") is diskcache.MISSING


def _write_many(tag):
    for _ in range(15):
        diskcache.store("shared", _frame(tag))
    return tag


def _read_many(_):
    seen = set()
    for _ in range(60):
        v = diskcache.lookup("shared")
        if v is not diskcache.MISSING:
            assert v.shape == (20_000, 2) and v["tag"].nunique() == 1
            pd.testing.assert_frame_equal(v, _frame(int(v["tag"].iloc[0])), check_exact=True)
            seen.add(int(v["tag"].iloc[0]))
    return seen


def test_concurrent_writers_and_readers_see_whole_entries(cache):
    ctx = multiprocessing.get_context("fork")
    with ProcessPoolExecutor(max_workers=4, mp_context=ctx) as pool:
        writers = [pool.submit(_write_many, tag) for tag in (1, 2, 3)]
        readers = [pool.submit(_read_many, 0) for _ in range(2)]
        assert sorted(f.result() for f in writers) == [1, 2, 3]
        seen = set().union(*(f.result() for f in readers))
    assert seen <= {1, 2, 3}
    assert int(diskcache.lookup("shared")["tag"].iloc[0]) in (1, 2, 3)
    assert [p.name for p in cache.iterdir()] == ["shared.pkl"]


def test_the_stamp_covers_every_package_source_and_data_file():
    names = {n for n, _ in diskcache.package_files()}
    sources = {p.relative_to(PACKAGE.parent).as_posix() for p in PACKAGE.rglob("*.py")
               if "__pycache__" not in p.parts}
    assert sources and sources <= names
    shipped = {f"data/{n}" for n in data.manifest()} | {"data/MANIFEST.csv"}
    assert shipped <= names
    env = diskcache.environment()
    for part in ("python=", "ccx=", "numpy=", "scipy=", "pandas=", *(f"{v}=" for v in diskcache.STAMP_VARIABLES)):
        assert any(e.startswith(part) for e in env), part


@pytest.mark.parametrize("changed", ["squeal/chapters/scorecard.py", "data/tolerances.csv"])
def test_the_stamp_changes_when_a_source_or_data_file_changes(changed):
    files = list(diskcache.package_files())
    assert changed in dict(files)
    edited = [(n, c + b"\n# edited" if n == changed else c) for n, c in files]
    env = diskcache.environment()
    assert diskcache.digest(files, env) == diskcache.stamp()
    assert diskcache.digest(edited, env) != diskcache.stamp()


def test_the_stamp_changes_with_the_environment():
    files = list(diskcache.package_files())
    env = diskcache.environment()
    other = tuple(e if not e.startswith("OPENBLAS_NUM_THREADS=") else "OPENBLAS_NUM_THREADS=2" for e in env)
    assert other != env and diskcache.digest(files, other) != diskcache.digest(files, env)


def test_the_key_changes_with_the_function_the_arguments_and_the_stamp(monkeypatch):
    k = diskcache.entry_key("m.f", "(1,)")
    assert k == diskcache.entry_key("m.f", "(1,)")
    assert k != diskcache.entry_key("m.g", "(1,)") and k != diskcache.entry_key("m.f", "(2,)")
    monkeypatch.setattr(diskcache, "stamp", lambda: "0" * 64)
    assert diskcache.entry_key("m.f", "(1,)") != k


@dataclasses.dataclass(frozen=True)
class _Case:
    name: str
    values: tuple = (1.0, 2.0)


def test_stable_text_of_arguments():
    r = diskcache.stable_repr
    assert r({"a": 1, "b": 2}) == r({"b": 2, "a": 1})
    assert len({r(1), r(1.0), r("1"), r(True), r(None), r((1,)), r([1])}) == 7
    assert r(0.1 + 0.2) != r(0.3)                      # every bit of a float
    assert r(_Case("a")) == r(_Case("a")) != r(_Case("a", (1.0, 2.5)))
    assert r(frozenset({"b", "a"})) == r(frozenset({"a", "b"}))
    for bad in (np.arange(3), object(), ProcessPoolExecutor, os.environ):
        with pytest.raises(TypeError, match="no stable text"):
            r(bad)
