"""The replication scorecard: status counts of every comparison table, per chapter.

Each chapter's table module (``gw_tables`` for Ch 6, ``contact_tables`` for Ch 5,
...) exposes ``all_tables() -> {name: ComparisonTable}``.  :func:`scorecard`
gathers them, so the book's conclusions page and the README's results summary
show numbers the code computes (``tests/test_scorecard.py`` checks the README).

Stand-in rows (e.g. our nearest mode to a thesis mode we have no counterpart
of) are shown in the chapter tables but never counted: ``items`` and the four
status columns leave them out, the column ``stand-in (not counted)`` says how
many there are.
"""

from __future__ import annotations

import pandas as pd

from squeal.chapters.caching import disk_cached
from squeal.chapters.ch4 import tables as ch4_tables
from squeal.chapters.ch5 import tables as ch5_tables
from squeal.chapters.ch6 import tables as ch6_tables
from squeal.chapters.ch7 import tables as ch7_tables
from squeal.chapters.ch8 import studies as ch8_studies
from squeal.chapters.ch8 import tables as ch8_tables
from squeal.validation.tolerances import STATUSES

__all__ = ["CHAPTERS", "STAND_IN_COLUMN", "chapter_tables", "chapter_counts", "scorecard", "markdown_summary"]

#: Thesis chapter -> (title, table module).
CHAPTERS = {
    4: ("Modal analysis of disc and pad", ch4_tables),
    5: ("Contact pressure analysis of the pad", ch5_tables),
    6: ("Contact stiffness (Greenwood-Williamson)", ch6_tables),
    7: ("Coupled stability analysis", ch7_tables),
    8: ("Parametric studies", ch8_tables),
}
#: Scorecard column of the stand-in rows (shown, not counted).
STAND_IN_COLUMN = "stand-in (not counted)"


@disk_cached(ignore=("executor",))
def chapter_tables(chapter: int, executor=None) -> dict:
    """``{name: ComparisonTable}`` of one chapter (4 to 8), each with ``.frame()``.

    ``executor`` (chapter 8 only) runs the study cases over it
    (:func:`squeal.chapters.ch8.studies.run_cases`); otherwise they run in this process.

    Examples
    --------
    >>> tables = chapter_tables(6)
    >>> all(hasattr(t, "frame") for t in tables.values())
    True
    """
    if chapter not in CHAPTERS:
        raise ValueError(f"chapter must be one of {sorted(CHAPTERS)}, got {chapter!r}")
    if chapter == 8 and executor is not None:
        return ch8_tables.all_tables(ch8_studies.run_cases(ch8_studies.study_cases(), executor=executor))
    return CHAPTERS[chapter][1].all_tables()


def chapter_counts(tables: dict) -> dict:
    """Counted rows per status over ``{name: ComparisonTable}``, and the stand-in rows."""
    counts = {s: 0 for s in STATUSES}
    for t in tables.values():
        for k, v in t.counts().items():
            counts[k] += v
    counts[STAND_IN_COLUMN] = sum(t.stand_in_count() for t in tables.values())
    return counts


def scorecard(tables: dict | None = None) -> pd.DataFrame:
    """One row per replicated chapter: number of published items per status, and the stand-ins.

    ``tables``: ``{chapter: {name: ComparisonTable}}`` already computed (default: computed here).
    """
    rows = []
    for ch, (title, _) in CHAPTERS.items():
        tables_ch = chapter_tables(ch) if tables is None else tables[ch]
        if not tables_ch:
            continue
        counts = chapter_counts(tables_ch)
        rows.append({"chapter": ch, "title": title, "items": sum(counts[s] for s in STATUSES), **counts})
    return pd.DataFrame(rows)


def markdown_summary(card: pd.DataFrame | None = None, causes: pd.DataFrame | None = None) -> str:
    """The scorecard as the Markdown table the README carries.

    ``causes``: the ``differs`` rows per chapter and cause
    (:func:`squeal.chapters.causes.cause_counts`), appended as one column per cause.
    """
    card = scorecard() if card is None else card
    cols = (*STATUSES, STAND_IN_COLUMN)
    extra = [] if causes is None else list(causes.columns)
    head = "| chapter | what | items | " + " | ".join(cols) + " |" + "".join(f" differs: {c} |" for c in extra)
    sep = "|---|---|---|" + "---|" * (len(cols) + len(extra))
    lines = [head, sep]
    for _, r in card.iterrows():
        cells = [str(r[s]) for s in cols] + [str(int(causes.loc[r.chapter, c])) for c in extra]
        lines.append(f"| {r.chapter} | {r.title} | {r['items']} | " + " | ".join(cells) + " |")
    return "\n".join(lines)
