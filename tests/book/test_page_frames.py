"""Every raw frame a page shows goes through ``squeal.chapters.page.frame`` (or is a comparison table).

A page's shown cells (not tagged ``remove-cell``) neither print a frame as fixed-width text
(``print(df.to_string())``) nor render pandas' own HTML (``df.to_html``, ``df.style``): those
carry a 0..n index, snake_case headers and ``NaN``.  Exceptions, each with its reason, are listed.
"""

import re
from pathlib import Path

import pytest

SOURCES = sorted((Path(__file__).resolve().parents[2] / "book" / "src").glob("*.py"))
#: page -> why it still renders pandas' HTML itself.
EXCEPTIONS = {
    "conclusions": "the claims table carries links and verdict badges (HTML cells, escape=False)",
    "convergence": "its checked cells' text form is the HTML object's; moving them to frame() changes what nbval checks",
}
RAW = re.compile(r"\.to_html\(|\.style\.|print\([^\n]*\.to_string\(")


def _shown_cells(src: str):
    for cell in re.split(r"^# %%", src, flags=re.M)[1:]:
        head, _, body = cell.partition("\n")
        if "[markdown]" in head or "remove-cell" in head:
            continue
        yield head, body


@pytest.mark.parametrize("src", SOURCES, ids=[p.stem for p in SOURCES])
def test_pages_show_frames_through_frame(src):
    if src.stem in EXCEPTIONS:
        pytest.skip(EXCEPTIONS[src.stem])
    raw = [body.strip().splitlines()[0] for head, body in _shown_cells(src.read_text(encoding="utf-8"))
           if RAW.search(body)]
    assert raw == [], f"{src.name}: cells showing a raw frame (use frame(df, ...)): {raw}"


def test_the_checker_sees_a_raw_frame():
    src = '# %%\nx = 1\n# %% tags=["hide-input"]\nprint(df.to_string())\n# %% tags=["remove-cell"]\nprint(d.to_string())\n'
    assert [b for _, b in _shown_cells(src) if RAW.search(b)] == ["print(df.to_string())\n"]
