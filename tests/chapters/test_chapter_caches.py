"""Cached chapter tables: a caller's edit never reaches the next caller; every cache can be cleared."""

import ast
import importlib
from pathlib import Path

import pytest

from squeal.chapters.ch4 import tables as mt
from squeal.chapters.ch7 import tables as st

pytestmark = pytest.mark.usefixtures("no_table_cache")   # in-process caches alone
CHAPTERS = Path(__file__).resolve().parents[2] / "squeal" / "chapters"


def test_editing_a_cached_table_does_not_change_the_next_result():
    t = mt.pad_modes("full")
    n, first = len(t), t.iloc[0].copy()
    del t[t.columns[-1]]                          # in place, as the drop that cut later results (issue 18)
    t.loc[t.index[0], t.columns[0]] = -1
    again = mt.pad_modes("full")
    assert len(again) == n and again.shape[1] == len(first) and again.iloc[0].equals(first)


def test_editing_a_cached_support_table_does_not_change_the_next_result():
    t = st.support_by_model()
    t["stiffer support"] = "edited"
    assert "edited" not in set(st.support_by_model()["stiffer support"])


def _cached_modules():
    for p in sorted(CHAPTERS.rglob("*.py")):
        tree = ast.parse(p.read_text(encoding="utf-8"))
        decorators = {ast.unparse(d).split("(")[0] for n in ast.walk(tree)
                      if isinstance(n, (ast.FunctionDef, ast.AsyncFunctionDef)) for d in n.decorator_list}
        if decorators & {"lru_cache", "functools.lru_cache", "cache", "functools.cache", "cached_copy"}:
            yield p, decorators


@pytest.mark.parametrize("path,decorators", list(_cached_modules()),
                         ids=[str(p.relative_to(CHAPTERS)) for p, _ in _cached_modules()])
def test_every_cache_returns_copies_and_can_be_cleared(path, decorators):
    assert not decorators & {"lru_cache", "functools.lru_cache", "cache", "functools.cache"}, \
        f"{path.name}: use squeal.chapters.caching.cached_copy (a copy per call)"
    name = ".".join(path.relative_to(CHAPTERS.parents[1]).with_suffix("").parts)
    mod = importlib.import_module(name)
    assert callable(getattr(mod, "clear_caches", None)) and "clear_caches" in mod.__all__, name
    mod.clear_caches()
