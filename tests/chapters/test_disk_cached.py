"""caching.disk_cached: a result shared between processes equals a fresh computation, and only then is reused."""

import numpy as np
import pandas as pd
import pytest

from squeal.chapters import caching
from squeal.chapters import scorecard as sc
from squeal.chapters.ch5 import tables as ch5_tables
from squeal.chapters.ch6 import tables as ch6_tables
from squeal.io import data, diskcache

CALLS = []


@caching.disk_cached(ignore=("executor",))
def counted(n, scale=1.0, executor=None):
    CALLS.append(n)
    return pd.DataFrame({"n": np.arange(n) * scale})


@caching.cached_copy(maxsize=4, disk=True)
def counted_in_memory_too(n):
    CALLS.append(n)
    return pd.DataFrame({"n": np.arange(n)})


@pytest.fixture
def cache(tmp_path, monkeypatch):
    monkeypatch.setenv(diskcache.ENV_TABLE_CACHE, str(tmp_path / "tables"))
    monkeypatch.delenv(data.ENV_DATA_DIR, raising=False)
    monkeypatch.delenv(data.ENV_ALLOW_MODIFIED, raising=False)
    CALLS.clear()
    counted_in_memory_too.cache_clear()
    return tmp_path / "tables"


def test_a_second_call_loads_what_the_first_computed(cache):
    a = counted(5)
    b = counted(5, 1.0, executor=object())     # defaults bound, the executor left out of the key
    assert CALLS == [5] and a is not b
    pd.testing.assert_frame_equal(a, b, check_exact=True)
    counted(5, scale=2.0)
    counted(6)
    assert CALLS == [5, 5, 6] and len(list(cache.iterdir())) == 3


def test_without_the_variable_or_inside_no_disk_cache_every_call_computes(cache, monkeypatch):
    with caching.no_disk_cache():
        counted(3)
        counted(3)
    monkeypatch.delenv(diskcache.ENV_TABLE_CACHE)
    counted(3)
    assert CALLS == [3, 3, 3] and not cache.exists()


def test_an_argument_without_a_stable_text_bypasses_the_disk(cache):
    counted(2, scale=np.float32(1.0))
    counted(2, scale=np.float32(1.0))
    assert CALLS == [2, 2] and not cache.exists()


def test_a_corrupt_entry_is_recomputed(cache):
    want = counted(4)
    (entry,) = cache.iterdir()
    entry.write_bytes(b"\x80\x05garbage")
    got = counted(4)
    assert CALLS == [4, 4]
    pd.testing.assert_frame_equal(got, want, check_exact=True)
    counted(4)
    assert CALLS == [4, 4]                      # the recomputed entry replaced the corrupt one


def test_under_the_in_process_cache(cache):
    counted_in_memory_too(3)
    counted_in_memory_too(3)
    assert CALLS == [3] and counted_in_memory_too.cache_info().hits == 1
    counted_in_memory_too.cache_clear()          # a new process, as far as memory goes
    t = counted_in_memory_too(3)
    assert CALLS == [3]
    t["n"] = -1                                  # a copy: the next caller is not affected
    assert counted_in_memory_too(3)["n"].tolist() == [0, 1, 2]


def test_ignore_must_name_a_parameter():
    with pytest.raises(ValueError, match="does not have"):
        caching.disk_cached(ignore=("pool",))(lambda n: n)


@pytest.mark.parametrize("chapter,module", [(5, ch5_tables), (6, ch6_tables)])
def test_chapter_tables_from_the_disk_equal_a_fresh_computation(cache, monkeypatch, chapter, module):
    with caching.no_disk_cache():
        fresh = sc.chapter_tables(chapter)
    stored = sc.chapter_tables(chapter)          # computed and written
    monkeypatch.setattr(module, "all_tables", lambda *a, **k: pytest.fail("recomputed instead of loaded"))
    loaded = sc.chapter_tables(chapter, executor=object())
    assert list(loaded) == list(fresh) == list(stored)
    for name in fresh:
        pd.testing.assert_frame_equal(loaded[name].frame(), fresh[name].frame(), check_exact=True)
        assert loaded[name].title == fresh[name].title
