"""The README's results summary must be what the code computes (squeal.chapters.scorecard)."""

import re
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import pytest

from squeal.chapters.causes import CAUSES, cause_counts, cause_evidence, explain
from squeal.chapters.scorecard import STAND_IN_COLUMN, chapter_tables, markdown_summary, scorecard
from squeal.validation.tolerances import STATUSES

README = Path(__file__).resolve().parents[2] / "README.md"


@pytest.fixture(scope="module")
def computed():
    """The chapter tables and the cause evidence, over two worker processes (minutes)."""
    with ProcessPoolExecutor(max_workers=2) as ex:
        tables = {ch: chapter_tables(ch, executor=ex) for ch in (4, 5, 6, 7, 8)}
        evidence = cause_evidence(executor=ex)
    return tables, explain(tables, evidence)


@pytest.fixture(scope="module")
def card(computed):
    return scorecard(computed[0])


def test_readme_results_summary_is_current(card, computed):
    text = README.read_text()
    m = re.search(r"<!-- scorecard:start -->\n(.*?)\n<!-- scorecard:end -->", text, re.S)
    assert m, "README.md lacks the scorecard markers"
    assert m.group(1).strip() == markdown_summary(card, cause_counts(computed[1])).strip(), (
        "README results summary is stale; regenerate it with "
        "markdown_summary(scorecard(tables), cause_counts(explain(tables, cause_evidence())))")


def test_every_differing_row_has_one_declared_cause(card, computed):
    explained = computed[1]
    assert explained.attrs["mapping_errors"] == []
    assert set(explained["cause"]) <= set(CAUSES)
    counts = cause_counts(explained)
    assert (counts.sum(axis=1).to_numpy() == card.set_index("chapter").loc[counts.index, "differs"].to_numpy()).all()
    # a cause other than unexplained always names its evidence
    named = explained[explained["cause"] != "unexplained"]
    assert named["evidence"].str.len().min() > 20


def test_scorecard_counts_add_up(card):
    assert not card.empty
    assert (card[list(STATUSES)].sum(axis=1) == card["items"]).all()
    # stand-in rows are shown in their own column and left out of the items
    assert STAND_IN_COLUMN in card and (card[STAND_IN_COLUMN] >= 0).all()
    head = markdown_summary(card).splitlines()[0]
    assert head.endswith(f"| {STAND_IN_COLUMN} |") and "| items |" in head
