"""Checked cells are marked by nbval's cell tag, never by a comment a reader would see.

nbval (``--nbval-lax``) compares the outputs of cells tagged ``nbval-check-output``;
jupytext keeps the tag in the percent source (``# %% tags=["nbval-check-output"]``).
The old ``# NBVAL_CHECK_OUTPUT`` comment showed on every rendered page.
"""

from pathlib import Path

import nbformat
import pytest

BOOK = Path(__file__).resolve().parents[2] / "book"
NOTEBOOKS = sorted(BOOK.glob("*.ipynb"))
TAG = "nbval-check-output"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.stem for p in NOTEBOOKS])
def test_checked_cells_are_tagged_not_commented(path):
    nb = nbformat.read(path, as_version=4)
    assert not any("NBVAL_CHECK_OUTPUT" in c.source for c in nb.cells), path.name
    checked = [c for c in nb.cells if TAG in c.metadata.get("tags", [])]
    assert checked, f"{path.name}: no cell tagged {TAG}"
    for c in checked:
        assert c.cell_type == "code"
        assert "strip-stored-output" not in c.metadata.get("tags", [])   # its outputs are stored
        assert c.outputs, f"{path.name}: checked cell {c.get('id')} has no stored output"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.stem for p in NOTEBOOKS])
def test_no_nan_or_progress_log_in_stored_outputs(path):
    nb = nbformat.read(path, as_version=4)
    for c in nb.cells:
        for o in c.get("outputs", []):
            if o.output_type == "stream":
                assert o.name != "stderr" or "cases:" not in o.text, f"{path.name}: progress log"
            html = o.get("data", {}).get("text/html", "")
            for bad in (">NaN<", ">nan<", ">None<"):
                assert bad not in html, f"{path.name}: {bad[1:-1]} cell in cell {c.get('id')}"
