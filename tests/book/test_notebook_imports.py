"""A notebook imports only ``squeal`` (curated names) and its own chapter package.

Chapter pages ``chN_*`` may import from ``squeal.chapters.chN``; the other
pages (readings, scorecard, deviations) from ``squeal.chapters``.
"""

import ast
import re
from pathlib import Path

import pytest

import squeal

SOURCES = sorted((Path(__file__).resolve().parents[2] / "book" / "src").glob("*.py"))


def _squeal_imports(path):
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.ImportFrom) and node.module and node.module.split(".")[0] == "squeal":
            yield node.module, [a.name for a in node.names]
        elif isinstance(node, ast.Import):
            for a in node.names:
                if a.name.split(".")[0] == "squeal":
                    yield a.name, []


@pytest.mark.parametrize("src", SOURCES, ids=[p.stem for p in SOURCES])
def test_notebook_imports_only_the_api_and_its_chapter(src):
    m = re.match(r"ch(\d)_", src.stem)
    own = f"squeal.chapters.ch{m.group(1)}" if m else "squeal.chapters"
    for module, names in _squeal_imports(src):
        if module == "squeal":
            assert set(names) <= set(squeal.__all__), (src.name, names)
        else:
            assert module == own or module.startswith(own + "."), (src.name, module)
