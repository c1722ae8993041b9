"""Every figure of every book page is numbered and captioned in the prose's notation (issue 19 item 3).

The figure cells of the book's sources (``book/src/*.py``, jupytext percent scripts) are the
code cells that draw: they call ``plt.show()``, a ``plot_`` function, ``plt.subplots`` /
``plt.figure`` or show an interactive ``BookFigure``.  Each must carry a myst-nb figure
caption (``mystnb={"figure": {...}}`` in its ``# %%`` header) that starts with its number in
its page's scheme ("Fig 7.7 (ours)", "Figs 5.5–5.6", "Fig B.2", "Fig M.1") and a ``name``
unique in the book; captions write σ/2π, K_c, μ, Ω as the prose does, never
``sigma/2pi``, ``Kc``, ``mu`` or ``O(h^2)``.  An animation's caption (HTML ``figcaption``)
is numbered too.
"""

import json
import re
from pathlib import Path

import pytest

SRC = Path(__file__).resolve().parents[2] / "book" / "src"
DRAWS = re.compile(r"plt\.show\(\)|\.plot_\w+\(|plt\.subplots\(|plt\.figure\(|BookFigure\(")
NUMBER = re.compile(r"^(Figs? [1-9A-Z]\.[0-9A-Z]+(–[0-9]+\.[0-9]+|–[0-9]+)?) ")
ASCII = re.compile(r"\bsigma/2pi\b|\bsigma\b|\bKc\b|\bKs\b|\bmu\b|\bOmega\b|O\(h\^2\)|\bdsigma\b")
HEADER = re.compile(r"^# %%(?P<rest>.*)$", re.M)


def _cells(path):
    """``(header, code)`` of every code cell of a percent script."""
    text = path.read_text()
    heads = list(HEADER.finditer(text))
    for i, h in enumerate(heads):
        end = heads[i + 1].start() if i + 1 < len(heads) else len(text)
        if "[markdown]" not in h.group("rest"):
            yield h.group("rest"), text[h.end():end]


def _figure_options(header):
    m = re.search(r"mystnb=(\{.*?\}\})", header)
    return json.loads(m.group(1))["figure"] if m else None


def _figure_cells():
    return [(p.name, head, code) for p in sorted(SRC.glob("*.py")) for head, code in _cells(p)
            if DRAWS.search(code) and "remove-cell" not in head]


def test_the_book_has_figure_cells_to_check():
    cells = _figure_cells()
    assert len(cells) >= 40
    assert {name for name, _, _ in cells} >= {"ch4_modal.py", "ch5_contact.py", "ch7_stability.py",
                                              "ch8_parametric.py", "beyond.py", "convergence.py",
                                              "explore.py", "method.py"}


_CELLS = _figure_cells()


@pytest.mark.parametrize("page, head, code", _CELLS, ids=[f"{p}-{i}" for i, (p, _, _) in enumerate(_CELLS)])
def test_every_figure_cell_has_a_numbered_caption_and_a_name(page, head, code):
    opts = _figure_options(head)
    assert opts is not None, f"{page}: figure cell without a mystnb figure caption:\n{code[:200]}"
    cap = opts.get("caption", "")
    assert NUMBER.match(cap), f"{page}: caption does not start with its figure number: {cap[:80]!r}"
    assert str(opts.get("name", "")).startswith("fig-"), f"{page}: figure without a name: {cap[:60]!r}"
    bad = ASCII.findall(re.sub(r"\$[^$]*\$", "", cap))          # outside MyST math
    assert not bad, f"{page}: caption in ASCII notation {bad}: {cap[:80]!r}"


def test_figure_names_and_numbers_are_unique():
    opts = [_figure_options(h) for _, h, _ in _figure_cells()]
    names = [o["name"] for o in opts if o]
    numbers = [NUMBER.match(o["caption"]).group(1) for o in opts if o and NUMBER.match(o["caption"])]
    assert len(names) == len(set(names))
    assert len(numbers) == len(set(numbers)), sorted(n for n in numbers if numbers.count(n) > 1)


def test_animations_are_numbered():
    anim = [(p.name, code) for p in sorted(SRC.glob("*.py")) for _, code in _cells(p) if "animation_html(" in code]
    assert anim
    for page, code in anim:
        assert re.search(r"<figcaption>\"?\s*\n?\s*f?\"Animation [0-9]\.", code) or \
            re.search(r"Animation [0-9]\.\{", code), f"{page}: animation without a numbered caption"
