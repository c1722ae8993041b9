"""Tests of the Chapter 6 comparison tables (squeal.chapters.ch6.tables) and the printed precision."""

import pytest

from squeal.chapters.ch6 import tables as gt
from squeal.validation.published import printed_unit


# ----------------------------------------------------------------------------- comparison tables
# (statuses are not pinned: tests/test_verdicts.py checks that each follows from the verdict rules)
@pytest.fixture(scope="module")
def tables():
    return gt.all_tables()


def test_tables_text_is_deterministic(tables):
    again = gt.all_tables()
    for k, t in tables.items():
        assert t.to_text() == again[k].to_text()


def test_printed_unit():
    assert printed_unit("0.4220") == pytest.approx(1e-4)
    assert printed_unit("1063627") == 1.0
    assert printed_unit("2e-4") == pytest.approx(1e-4)
    assert printed_unit("1.59e-2") == pytest.approx(1e-4)
