"""Each notebook ``book/<name>.ipynb`` holds the same cells as its source ``book/src/<name>.py``.

The two are paired by ``book/jupytext.toml`` (``formats = "ipynb,src//py:percent"``):
``jupytext --sync book/src/<name>.py`` after an edit updates the notebook and keeps
its cell ids and outputs (README, "Working on the book").
"""

from pathlib import Path

import jupytext
import nbformat
import pytest

BOOK = Path(__file__).resolve().parents[2] / "book"
SOURCES = sorted((BOOK / "src").glob("*.py"))


def _cells(nb):
    return [(c.cell_type, c.source.strip(), tuple(c.metadata.get("tags", ()))) for c in nb.cells]


def test_every_notebook_has_a_source_and_back():
    assert {p.stem for p in SOURCES} == {p.stem for p in BOOK.glob("*.ipynb")}


def test_pairing_is_configured():
    cfg = (BOOK / "jupytext.toml").read_text()
    assert 'formats = "ipynb,src//py:percent"' in cfg


@pytest.mark.parametrize("src", SOURCES, ids=[p.stem for p in SOURCES])
def test_notebook_holds_the_source_cells(src):
    text = jupytext.read(src)
    nb = nbformat.read(BOOK / f"{src.stem}.ipynb", as_version=4)
    assert _cells(nb) == _cells(text)
