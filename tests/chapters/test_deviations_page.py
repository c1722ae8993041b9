"""squeal.chapters.deviations: the Declared deviations page, grouped by chapter and kind."""

import html
import re
from pathlib import Path

import pytest

from squeal import declared_deviations
from squeal.chapters.deviations import KINDS, chapter_html, grouped, kind_of

PAGE = Path(__file__).resolve().parents[2] / "book" / "src" / "deviations.py"


def test_every_deviation_is_shown_once_under_its_chapter_and_kind():
    dev = declared_deviations()
    g = grouped(dev)
    assert sum(len(rows) for kinds in g.values() for rows in kinds.values()) == len(dev)
    for chapter, kinds in g.items():
        assert list(kinds) == [k for k in KINDS if k in kinds]          # the declared kind order
        h = chapter_html(chapter, dev)
        for kind, rows in kinds.items():
            assert html.escape(KINDS[kind]) in h
            for i in rows["id"]:
                assert h.count(f'id="dev-{i}"') == 1
        assert "NaN" not in h and "nan<" not in h
    ids = [i for c in g for i in re.findall(r'id="dev-([^"]+)"', chapter_html(c, dev))]
    assert sorted(ids) == sorted(dev["id"])


def test_the_page_shows_every_chapter():
    src = PAGE.read_text(encoding="utf-8")
    assert sorted(int(c) for c in re.findall(r"dv\.chapter_html\((\d), dev\)", src)) == sorted(grouped())


def test_kinds_and_errors():
    assert kind_of("deck-mu") == "deck" and kind_of("ch8-slot-extent") == "ch"
    with pytest.raises(ValueError, match="must start with"):
        kind_of("misc-thing")
    with pytest.raises(ValueError, match="chapter must be one of"):
        chapter_html(3)
