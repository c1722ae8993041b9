"""Every comparison row of every chapter follows the verdict rules of squeal.validation.table.

No status is pinned here (a pinned ``differs`` would make an improvement fail; nbval pins the
printed tables): for each row of each chapter's tables the status is recomputed from the
thesis value, our value, the tolerance its kind declares in ``data/tolerances.csv`` and the
row's flags, and the replication's verdict rules are checked:

- every row names a kind that ``data/tolerances.csv`` declares, and its tolerance is that kind's;
- a count or diametral order off by one or more is ``differs`` (nothing is ``close`` for them);
- a row about a thesis mode without counterpart in our model is ``differs`` (no value of ours,
  reason "no counterpart ...");
- a stand-in row ("nearest mode to B") is shown but left out of every count;
- ``not reproducible`` only without a value of ours, with a reason naming what the thesis lacks.

The tables of one chapter are built once per module (``-k ch4`` ... ``-k ch8`` runs one
chapter; Ch 7 and Ch 8 run the coupled sweeps: about a minute each).
"""

import math
from concurrent.futures import ProcessPoolExecutor

import numpy as np
import pytest

from squeal.chapters.ch4 import tables as modal_tables
from squeal.chapters.ch8 import studies as parametric
from squeal.chapters.ch8 import tables as parametric_tables
from squeal.chapters.scorecard import chapter_tables
from squeal.validation.table import NO_COUNTERPART, STAND_IN
from squeal.validation.tolerances import STATUSES, tolerances

CHAPTERS = (4, 5, 6, 7, 8)
_SLACK = 1e-6


def _build(ch):
    if ch == 4:
        return {**modal_tables.all_tables(), **modal_tables.supporting_tables()}
    if ch == 8:
        with ProcessPoolExecutor(max_workers=2) as ex:
            res = parametric.run_cases(parametric.study_cases(), executor=ex)
        return parametric_tables.all_tables(res)
    return chapter_tables(ch)


@pytest.fixture(scope="module", params=CHAPTERS, ids=[f"ch{c}" for c in CHAPTERS])
def chapter(request):
    return request.param


@pytest.fixture(scope="module")
def tables(chapter):
    return _build(chapter)


def _rows(tables):
    return [(name, r) for name, t in tables.items() for r in t.rows]


def _abs_tol(r):
    """The row's absolute tolerance, recomputed from its kind's declaration in tolerances.csv."""
    k = tolerances()[r.kind]
    tol = k.tol * r.scale if k.scale_op == "*" else k.tol + r.scale if k.scale_op == "+" else k.tol
    return max(k.floor, tol * abs(r.thesis)) if k.tol_kind == "rel" else tol


def _expected(r):
    """The statuses the rules allow for ``r`` (two where the deviation sits on a limit)."""
    if r.stand_in:
        return {STAND_IN}
    if r.no_counterpart:
        return {"differs"}
    if r.ours is None or (isinstance(r.ours, float) and math.isnan(r.ours)):
        return {"not reproducible"}
    d, tol = abs(float(r.ours) - float(r.thesis)), _abs_tol(r)
    cf = tolerances()[r.kind].close_factor
    out = set()
    for slack in (-_SLACK, _SLACK):
        lim = tol * (1 + slack)
        out.add("reproduced" if d <= lim else "close" if d <= cf * lim else "differs")
    return out


def test_every_row_has_a_declared_kind_and_its_tolerance(tables):
    kinds = tolerances()
    for name, r in _rows(tables):
        assert r.kind in kinds, (name, r.quantity, r.kind)
        k = kinds[r.kind]
        assert r.tolerance == k and r.close_factor == k.close_factor, (name, r.quantity)
        assert (r.scale is not None) == k.scaled, (name, r.quantity)
        assert r.tol == k.value(r.thesis, r.scale), (name, r.quantity)
        want = _abs_tol(r) / abs(r.thesis) if r.tol_kind == "rel" else _abs_tol(r)
        assert r.tol == pytest.approx(want, rel=1e-8, abs=0.0), (name, r.quantity)


def test_status_follows_from_the_rules(tables):
    for name, r in _rows(tables):
        assert r.status in _expected(r), (name, r.quantity, r.thesis, r.ours, r.tol, r.status)


def test_counts_orders_and_claims_are_never_close(tables):
    for name, r in _rows(tables):
        if tolerances()[r.kind].close_factor == 1:
            assert r.status != "close", (name, r.quantity)
        if r.kind in ("count", "diametral_order") and r.ours is not None and not r.stand_in:
            if abs(r.ours - r.thesis) >= 1:
                assert r.status == "differs", (name, r.quantity)


def test_no_counterpart_rows_differ(tables):
    for name, r in _rows(tables):
        if r.no_counterpart:
            assert r.status == "differs" and r.ours is None, (name, r.quantity)
            assert r.reason_text.startswith(NO_COUNTERPART), (name, r.quantity)
        else:
            assert NO_COUNTERPART not in r.reason_text.split(":")[0], (name, r.quantity)


def test_not_reproducible_only_where_the_thesis_lacks_something(tables):
    for name, r in _rows(tables):
        if r.status == "not reproducible":
            assert r.ours is None and not r.no_counterpart, (name, r.quantity)
            assert "thesis" in r.reason_text.lower(), (name, r.quantity, r.reason_text)
            assert "our" not in r.reason_text.lower().split(), (name, r.quantity, r.reason_text)


def test_stand_ins_are_flagged_and_not_counted(tables):
    for name, t in tables.items():
        for r in t.rows:
            said = "nearest mode" in r.quantity or "stand-in" in r.quantity
            assert said == r.stand_in, (name, r.quantity)
            if r.stand_in:
                assert r.status == STAND_IN and r.ours is not None and not r.counted
        counted = [r for r in t.rows if not r.stand_in]
        c = t.counts()
        assert list(c) == list(STATUSES) and sum(c.values()) == len(counted), name
        assert all(c[s] == sum(r.status == s for r in counted) for s in STATUSES), name
        assert t.stand_in_count() == len(t.rows) - len(counted)
        last = t.to_text().splitlines()[-1]
        assert last.startswith("status counts: " + ", ".join(f"{k} {v}" for k, v in c.items())), name
        assert ("stand-in" in last) == bool(t.stand_in_count()), name


def test_rows_are_well_formed(tables):
    for name, t in tables.items():
        quantities = [r.quantity for r in t.rows]
        assert len(quantities) == len(set(quantities)), name
        for r in t.rows:
            assert r.status in (*STATUSES, STAND_IN)
            assert r.source, (name, r.quantity)
            assert np.isfinite(r.thesis), (name, r.quantity)
            assert r.stand_in or r.no_counterpart or r.ours is None or np.isfinite(r.ours), (name, r.quantity)


def test_coupled_rows_give_reasons(chapter, tables):
    """Chapters 7-8 give a reason on every row (what was compared with what)."""
    if chapter < 7:
        pytest.skip("Chapters 4-6 give reasons where the status needs one")
    for name, r in _rows(tables):
        assert r.reason_text, (name, r.quantity)


def test_text_is_deterministic(tables):
    for name, t in tables.items():
        assert t.to_text() == t.to_text(), name
