"""The README's results summary must be what the code computes (squeal.chapters.scorecard)."""

import re
from pathlib import Path

import pytest

from squeal.chapters.scorecard import STAND_IN_COLUMN, markdown_summary, scorecard
from squeal.validation.tolerances import STATUSES

README = Path(__file__).resolve().parents[2] / "README.md"


@pytest.fixture(scope="module")
def card():
    return scorecard()


def test_readme_results_summary_is_current(card):
    text = README.read_text()
    m = re.search(r"<!-- scorecard:start -->\n(.*?)\n<!-- scorecard:end -->", text, re.S)
    assert m, "README.md lacks the scorecard markers"
    assert m.group(1).strip() == markdown_summary(card).strip(), (
        "README results summary is stale; regenerate it with "
        "`python -c 'from squeal.chapters.scorecard import markdown_summary; print(markdown_summary())'`")


def test_scorecard_counts_add_up(card):
    assert not card.empty
    assert (card[list(STATUSES)].sum(axis=1) == card["items"]).all()
    # stand-in rows are shown in their own column and left out of the items
    assert STAND_IN_COLUMN in card and (card[STAND_IN_COLUMN] >= 0).all()
    head = markdown_summary(card).splitlines()[0]
    assert head.endswith(f"| {STAND_IN_COLUMN} |") and "| items |" in head
