"""A chapter page run with other parameters is coherent (papermill, Ch 7 at mu = 0.3).

Each chapter notebook opens with one cell tagged ``parameters`` (papermill's
convention).  Executed with mu = 0.3 into a temporary directory, the Ch 7 page must
(1) build its exploratory model and eigenvalue table at mu = 0.3, (2) announce, once per
comparison section, that the section runs at the thesis's parameters, and (3) leave every
comparison with the thesis (the nbval-checked cells) exactly as at the thesis's
parameters.  One run of the whole page: about a minute on an idle core.
"""

import ast
from pathlib import Path

import nbformat
import pytest

papermill = pytest.importorskip("papermill")

BOOK = Path(__file__).resolve().parents[2] / "book"
CHAPTERS = sorted(BOOK.glob("ch[4-8]_*.ipynb"))
TAG = "nbval-check-output"
NOTE = "runs at the thesis's parameters"


def _text(cell):
    out = []
    for o in cell.get("outputs", []):
        if o.output_type == "stream":
            out.append(o.text)
        elif o.output_type in ("execute_result", "display_data"):
            out.append(o.get("data", {}).get("text/plain", ""))
    return "".join(out)


@pytest.mark.parametrize("path", CHAPTERS, ids=[p.stem for p in CHAPTERS])
def test_each_chapter_opens_with_one_parameters_cell(path):
    nb = nbformat.read(path, as_version=4)
    code = [c for c in nb.cells if c.cell_type == "code"]
    tagged = [c for c in code if "parameters" in c.metadata.get("tags", [])]
    assert len(tagged) == 1 and code[0] is tagged[0], path.name
    for stmt in ast.parse(tagged[0].source).body:                 # plain assignments of literals
        assert isinstance(stmt, ast.Assign), (path.name, ast.dump(stmt))
        ast.literal_eval(stmt.value)


@pytest.fixture(scope="module")
def ch7_mu03(tmp_path_factory):
    out = tmp_path_factory.mktemp("papermill") / "ch7_mu03.ipynb"
    papermill.execute_notebook(str(BOOK / "ch7_stability.ipynb"), str(out), parameters={"mu": 0.3},
                               cwd=str(BOOK), kernel_name="python3", progress_bar=False)
    return nbformat.read(out, as_version=4), nbformat.read(BOOK / "ch7_stability.ipynb", as_version=4)


def test_exploratory_part_follows_the_parameters(ch7_mu03):
    run, stored = ch7_mu03
    injected = [c for c in run.cells if "injected-parameters" in c.metadata.get("tags", [])]
    assert len(injected) == 1 and "mu = 0.3" in injected[0].source
    lines = [ln for c in run.cells for ln in _text(c).splitlines() if ln.startswith("eigenvalues at mu =")]
    assert len(lines) == 1 and lines[0].startswith("eigenvalues at mu = 0.3, Kc = 350 MN/m"), lines
    assert any("mu=0.3" in _text(c) or "mu = 0.3" in _text(c) for c in run.cells[:8] if c.cell_type == "code")
    # the eigenvalue table of the page's parameters is not the thesis-parameter one
    tab = [i for i, c in enumerate(run.cells) if "s_page, _ = model.complex_modes" in c.source]
    tab_st = [i for i, c in enumerate(stored.cells) if "s_page, _ = model.complex_modes" in c.source]
    assert len(tab) == len(tab_st) == 1
    assert _text(run.cells[tab[0]]) != _text(stored.cells[tab_st[0]])


def test_comparison_sections_announce_and_keep_the_thesis_parameters(ch7_mu03):
    run, stored = ch7_mu03
    notes = [c for c in run.cells if NOTE in _text(c)]
    assert len(notes) == 8                                      # Sections 3-10, one line each
    assert all(_text(c).count("\n") == 1 and "mu = 0.3" in _text(c) for c in notes)
    assert not any(NOTE in _text(c) for c in stored.cells)      # silent at the thesis's parameters
    a = [_text(c) for c in run.cells if TAG in c.metadata.get("tags", [])]
    b = [_text(c) for c in stored.cells if TAG in c.metadata.get("tags", [])]
    assert len(a) == len(b) >= 7 and a == b                     # every comparison unchanged
