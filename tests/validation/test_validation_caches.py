"""The tolerance table's cache: what a caller gets is a copy (or frozen); clear_caches() re-reads it."""

import dataclasses

import pytest

from squeal.validation import tolerances as tl


def test_mutating_the_tolerance_table_does_not_change_the_next_one():
    table = tl.tolerances()
    kinds = set(table)
    tol = table["freq_component"].tol
    table.pop("freq_component")
    table["made_up"] = None
    again = tl.tolerances()
    assert set(again) == kinds and again["freq_component"].tol == tol
    with pytest.raises(dataclasses.FrozenInstanceError):
        tl.tolerance("freq_component").tol = 1.0
    assert tl.tolerance("freq_component").tol == tol


def test_clear_caches_reads_the_same_table():
    before = tl.tolerances()
    tl.clear_caches()
    assert tl.tolerances() == before
