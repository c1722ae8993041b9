"""The verdict box of the chapter pages: the Conclusions page's lines, links that exist, no typing.

``squeal.chapters.verdicts`` builds each chapter page's opening box from the claims of
``squeal.chapters.conclusions`` (and, for a chapter with fewer than five claims, one line per
other comparison table).  These tests check that a claim line is the Conclusions page's line,
that the box reads only the tables it names, that a changed row changes the box, and that every
link names a section (and a figure of that section) of the page.
"""

import dataclasses
import json
import re
from pathlib import Path

import pytest
from docutils.nodes import make_id

from squeal.chapters import conclusions as cc
from squeal.chapters import verdicts as vb
from squeal.chapters.scorecard import chapter_tables

BOOK = Path(__file__).resolve().parents[2] / "book"


def _sections(page):
    """``{heading: source text of the section}`` of a book page (its ``## `` / ``### `` headings)."""
    text = (BOOK / "src" / f"{page}.py").read_text(encoding="utf-8")
    heads = list(re.finditer(r"^# #+ (.+)$", text, re.M))
    return {m.group(1).strip(): text[m.end():(heads[i + 1].start() if i + 1 < len(heads) else len(text))]
            for i, m in enumerate(heads)}


@pytest.mark.parametrize("chapter", sorted(vb.PAGES))
def test_every_link_names_a_section_and_a_figure_of_that_section(chapter):
    page = vb.PAGES[chapter]
    sections = _sections(page)
    headings = {c.heading for c in vb.chapter_claims(chapter)} | set(vb.TABLE_SECTIONS.get(chapter, {}).values())
    for h in headings:
        assert h in sections, (page, h)
        assert cc.section_anchor(h) == make_id(h)
        if h in vb.FIGURES:
            name, label = vb.FIGURES[h]
            caption = re.search(rf'"caption": "([^"]*)", "name": "{re.escape(name)}"', sections[h])
            assert caption, (page, h, name)
            text = json.loads(f'"{caption.group(1)}"')  # the cell metadata is JSON (\\u2013 for an en dash)
            assert text.startswith(label), (name, text[:40], label)


@pytest.mark.parametrize("chapter", sorted(vb.PAGES))
def test_each_page_opens_with_its_box_before_any_table(chapter):
    text = (BOOK / "src" / f"{vb.PAGES[chapter]}.py").read_text(encoding="utf-8")
    cells = re.split(r"(?m)^# %%", text)[1:]
    box = [i for i, c in enumerate(cells) if "verdict_box(" in c]
    assert len(box) == 1, "one verdict-box cell"
    code_before = [c for c in cells[:box[0]] if not c.startswith(" [markdown]")]
    assert all("_table(" not in c and ".frame(" not in c for c in code_before)
    assert '"nbval-check-output"' in cells[box[0]].splitlines()[0]
    md_before = [c for c in cells[:box[0]] if c.startswith(" [markdown]")]
    assert len(md_before) == 1 and not re.search(r"^# ##", md_before[0], re.M), "title and intro only"
    sentences = re.split(r"(?<=[.!?])\s+(?=[A-Z])", " ".join(md_before[0].split("\n")[2:]))
    assert len(sentences) <= 6


def test_a_chapter_without_five_claims_adds_its_other_tables():
    assert len(vb.chapter_claims(6)) < vb.MIN_LINES
    names = {t for _, t in vb.needed_tables(6)}
    assert names == set(chapter_tables(6))                     # every Ch 6 table is read
    assert len(vb.chapter_claims(5)) >= vb.MIN_LINES
    assert {t for _, t in vb.needed_tables(5)} < set(chapter_tables(5))   # Ch 5 reads only the claims'


@pytest.fixture(scope="module")
def ch5():
    return {5: chapter_tables(5)}


@pytest.mark.parametrize("chapter", [5, 6])
def test_claim_lines_are_the_conclusions_lines(chapter):
    full = {chapter: chapter_tables(chapter)}
    box = vb.verdict_box(chapter)                              # computes only the tables it needs
    lines = box.text().splitlines()
    claims = vb.chapter_claims(chapter)
    assert lines[1:1 + len(claims)] == [cc.verdict_line(c, full, {}) for c in claims]
    assert vb.MIN_LINES <= len(lines) - 1 <= 8
    assert not vb.needs_mesh(chapter, full)
    head = {v: int(n) for n, v in re.findall(r"(\d+) ([a-z ]+?)(?:,|$)", lines[0].split(": ", 1)[1])}
    assert head == {v: [ln.verdict for ln in box.lines].count(v) for v in {ln.verdict for ln in box.lines}}


def test_a_changed_row_changes_the_table_line():
    tables = vb.box_tables(6)
    t = tables[6]["inputs"]
    before = vb.verdict_box(6, tables, {})
    far = [dataclasses.replace(r, ours=r.thesis * 10 + 7) if r.counted and r.status != "not reproducible"
           and isinstance(r.thesis, (int, float)) else r for r in t.rows]
    assert all(r.status in ("differs", "not reproducible") for r in far if r.counted)
    t.rows = far
    after = vb.verdict_box(6, tables, {})
    line = [ln for ln in after.lines if ln.label == t.title]
    assert len(line) == 1 and line[0].verdict == "does not hold"
    assert [ln for ln in before.lines if ln.label == t.title][0].verdict != "does not hold"


def test_html_has_a_badge_and_the_links_of_every_line(ch5):
    box = vb.verdict_box(5, ch5, {})
    html = box._repr_html_()
    assert html.count("<li>") == len(box.lines) == 5
    for ln in box.lines:
        assert f'href="#{ln.anchor}"' in html and f'href="#{ln.figure}"' in html
    assert re.findall(r'squeal-verdict-badge[^>]*>([^<]+)<', html) == [ln.verdict for ln in box.lines]
    assert 'class="admonition squeal-verdicts"' in html


def test_a_missing_table_is_named(ch5):
    with pytest.raises(ValueError, match=r"pattern|table"):
        vb.box_lines(5, {5: {k: v for k, v in ch5[5].items() if k != "modulus"}}, {})


@pytest.mark.parametrize("bad, err", [(3, ValueError), (9, ValueError), ("5", TypeError), (True, TypeError)])
def test_bad_chapter(bad, err):
    with pytest.raises(err, match="chapter must be"):
        vb.chapter_claims(bad)


def test_the_closing_summary_names_every_verdict(ch5):
    box = vb.verdict_box(5, ch5, {})
    text, html = box.summary(), box.summary_html()
    assert text.count(";") == len(box.lines) - 1
    for ln in box.lines:
        assert f"{ln.label} {ln.verdict} (Section {ln.heading.split(' ', 1)[0]})" in text
        assert f'href="#{ln.anchor}"' in html
