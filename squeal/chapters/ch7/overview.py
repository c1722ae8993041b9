"""The verdict box that opens the Chapter 7 page (:func:`squeal.chapters.verdicts.verdict_box`)."""

from __future__ import annotations

from squeal.chapters.verdicts import VerdictBox, box_tables
from squeal.chapters.verdicts import verdict_box as chapter_verdict_box

__all__ = ["verdict_box"]


def verdict_box(tables: dict | None = None, mesh: dict | None = None) -> VerdictBox:
    """The Chapter 7 verdict box: the page's thesis claims with the verdicts of the Conclusions page.

    tables: {7: {name: ComparisonTable}} (default: only the tables the box reads,
    :func:`squeal.chapters.verdicts.box_tables`); mesh as for
    :func:`squeal.chapters.verdicts.verdict_box`.
    """
    return chapter_verdict_box(7, box_tables(7) if tables is None else tables, mesh)
