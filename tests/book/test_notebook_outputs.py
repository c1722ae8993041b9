"""Every notebook runs without error and its checked cells compute today what is stored.

This is what ``pytest --nbval-lax`` did, on one execution shared with the book build
(``tools/book_notebooks.py``): the executed notebook is the record of
``book/_build/.jupyter_cache`` when it is current (same code cells, same package, data,
pins and environment: the record's stamp), and otherwise the notebook is executed here
(jupyter-cache's execution, as myst-nb runs it: in ``book/``, no errors allowed, one BLAS
thread). Then, for every code cell, nbval's own rules and comparison are applied to the
stored and the executed outputs: nbval's collector reads the stored notebook and gives each
cell its options from the cell's tags and comment markers (lax mode: only cells tagged
``nbval-check-output`` or marked ``# NBVAL_CHECK_OUTPUT`` are compared), and
``IPyNbCell.compare_outputs`` compares the coalesced streams and every MIME type but those
nbval skips (images, metadata, execution counts), sanitised by ``--nbval-sanitize-with`` if
given. A cell whose stored outputs differ from what the code computes now fails the test.
"""

import copy
import importlib.util
from pathlib import Path

import nbformat
import pytest
from nbval.plugin import IPyNbFile, coalesce_streams

ROOT = Path(__file__).resolve().parents[2]
_spec = importlib.util.spec_from_file_location("book_notebooks", ROOT / "tools" / "book_notebooks.py")
book_notebooks = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(book_notebooks)

NOTEBOOKS = book_notebooks.notebooks()


def _executed(path):
    nb = book_notebooks.current_execution(path)
    if nb is not None:
        return nb, "the current cached execution"
    nb, seconds, err = book_notebooks.execute(path)
    if err is not None:
        pytest.fail(f"{path.name}: execution failed after {seconds:.1f} s\n{err}", pytrace=False)
    return nb, f"an execution here ({seconds:.1f} s)"


def _nbval_cells(session, path):
    """nbval's cell items of the stored notebook, with lax-mode options."""
    nbfile = IPyNbFile.from_parent(session, path=path)
    nbfile.compare_outputs = False  # --nbval-lax: compare only the cells marked for it
    nbfile.setup_sanitize_files()
    return list(nbfile.collect())


def test_every_notebook_is_tested():
    assert [p.name for p in NOTEBOOKS] and all(p.suffix == ".ipynb" for p in NOTEBOOKS)


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.stem for p in NOTEBOOKS])
def test_checked_cells_match_the_stored_outputs(path, request):
    items = _nbval_cells(request.session, path)
    executed, source = _executed(path)
    code = [c for c in executed.cells if c.cell_type == "code"]
    assert len(code) == len(items), f"{len(items)} stored code cells, {len(code)} executed"
    problems, n_checked = [], 0
    for item, new in zip(items, code):
        assert item.cell.source == new.source, f"cell {item.cell_num}: executed source differs"
        if item.options["skip"]:
            continue
        unrun = item.cell.execution_count is None
        if unrun and item.cell.outputs:
            problems.append(f"Cell {item.cell_num}: unrun reference cell has outputs")
        if item.options["check"] and not unrun:
            n_checked += 1
            test_outs = coalesce_streams(copy.deepcopy(new.outputs))
            ref_outs = coalesce_streams(copy.deepcopy(item.cell.outputs))
            if not item.compare_outputs(test_outs, ref_outs):
                problems.append(f"Cell {item.cell_num} (id {item.cell.get('id')}): outputs differ\n"
                                + "\n".join(item.comparison_traceback))
    assert not problems, (f"{path.name}, compared with {source}: {len(problems)} of {n_checked} "
                          "checked cells differ\n\n" + "\n\n".join(problems))


def test_a_changed_checked_output_fails(request, tmp_path):
    """The comparison is not vacuous: a stored checked output edited by one character differs."""
    path = next(p for p in NOTEBOOKS if any(
        "nbval-check-output" in c.metadata.get("tags", []) and c.outputs
        for c in nbformat.read(p, as_version=4).cells))
    nb = nbformat.read(path, as_version=4)
    cell = next(c for c in nb.cells if "nbval-check-output" in c.metadata.get("tags", []) and c.outputs)
    out = copy.deepcopy(cell.outputs)
    edited = copy.deepcopy(out)
    o = edited[0]
    if o.output_type == "stream":
        o.text = o.text + "x"
    else:
        o.data["text/plain"] = o.data.get("text/plain", "") + "x"
    bad = tmp_path / path.name
    nbformat.write(nb, bad)
    item = next(i for i in _nbval_cells(request.session, bad) if i.cell.get("id") == cell.get("id"))
    assert item.options["check"]
    assert item.compare_outputs(coalesce_streams(copy.deepcopy(out)), coalesce_streams(copy.deepcopy(out)))
    assert not item.compare_outputs(coalesce_streams(edited), coalesce_streams(copy.deepcopy(out)))
