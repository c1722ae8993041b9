"""tools/book_notebooks.py runs the Scorecard and Conclusions pages after the notebooks whose tables they reuse."""

import importlib.util
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
_spec = importlib.util.spec_from_file_location("book_notebooks_order", ROOT / "tools" / "book_notebooks.py")
book_notebooks = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(book_notebooks)


def _paths(*names):
    return [ROOT / "book" / n for n in names]


def test_every_name_is_a_notebook_and_every_chapter_produces():
    names = {p.name for p in book_notebooks.notebooks()}
    assert set(book_notebooks.PRODUCERS) <= names and set(book_notebooks.REUSES) <= names
    assert {n for n in names if n.startswith("ch")} <= set(book_notebooks.PRODUCERS)
    reuses = book_notebooks.REUSES
    for page, needs in reuses.items():
        assert page not in needs and not any(page in reuses.get(n, ()) for n in needs)   # no cycle
    assert "scorecard.ipynb" in reuses["conclusions.ipynb"]      # loads the chapter tables the Scorecard stores


def test_a_reusing_page_waits_for_pending_and_running_producers():
    pending = _paths("scorecard.ipynb", "beyond.ipynb", "conclusions.ipynb")
    ready = book_notebooks.ready
    assert [p.name for p in ready(pending, _paths("ch8_parametric.ipynb"))] == ["beyond.ipynb"]
    assert [p.name for p in ready(pending + _paths("readings.ipynb"), [])] == ["beyond.ipynb", "readings.ipynb"]
    assert [p.name for p in ready(pending, _paths("explore.ipynb"))] == ["scorecard.ipynb", "beyond.ipynb"]
    assert [p.name for p in ready(pending[1:], [])] == ["beyond.ipynb", "conclusions.ipynb"]
    only = _paths("scorecard.ipynb")          # its producers current in the cache: it runs at once
    assert ready(only, []) == only
