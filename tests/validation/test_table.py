"""Tests of the comparison-table rules (squeal.validation.table) on synthetic rows."""

import math

import pytest

from squeal.validation.table import NO_COUNTERPART, STAND_IN, Row, compare, declared_deviations, row
from squeal.validation.tolerances import STATUSES, status_of, tolerance, tolerances


def test_status_thresholds():
    assert status_of(0.02, 0.03) == "reproduced"
    assert status_of(-0.05, 0.03) == "close"
    assert status_of(0.2, 0.03) == "differs"
    assert status_of(math.nan, 0.03) == "not reproducible"
    assert status_of(1.0, 0.5, close_factor=1) == "differs"


def test_tolerance_table_is_declared_and_cached():
    t = tolerances()
    assert {"kc_grid", "count", "diametral_order", "freq_coupled", "real_part", "claim"} <= set(t)
    assert tolerances() == t and tolerance("kc_grid") is tolerance("kc_grid")
    for k, v in t.items():
        assert v.kind == k and v.why, k
        assert v.tol_kind in ("rel", "abs") and v.close_factor >= 1
    # counts and diametral orders: half a unit, nothing is close
    for k in ("count", "diametral_order"):
        assert (t[k].tol_kind, t[k].tol, t[k].close_factor) == ("abs", 0.5, 1.0)
    assert (t["kc_grid"].tol_kind, t["kc_grid"].tol, t["kc_grid"].unit) == ("abs", 50.0, "MN/m")
    assert "grid" in t["kc_grid"].why and "one grid step" in t["kc_grid"].why


def test_unknown_kind_raises_a_clear_error():
    with pytest.raises(KeyError, match="unknown tolerance kind 'frequency'.*kc_grid"):
        tolerance("frequency")
    with pytest.raises(KeyError, match="unknown tolerance kind"):
        Row("f", 100.0, 101.0, kind="frequency")


def test_rows_take_their_tolerance_from_the_kind():
    r = Row("f", 100.0, 102.0, kind="freq_coupled")
    assert r.tol == tolerance("freq_coupled").tol and r.tol_kind == "rel"
    assert r.deviation == pytest.approx(0.02) and r.status == "reproduced"
    assert Row("f", 100.0, 105.0, kind="freq_coupled").status == "close"
    assert Row("f", 100.0, 110.0, kind="freq_coupled").status == "differs"
    with pytest.raises(TypeError):
        Row("f", 100.0, 102.0, 0.5, kind="freq_coupled")      # no positional tolerance
    with pytest.raises(TypeError):
        Row("f", 100.0, 102.0, kind="freq_coupled", tol=0.5)  # no per-row override


def test_relative_kind_with_floor_compares_absolutely():
    small = Row("re", 8.0, 12.0, kind="real_part")           # 25 % of 8 = 2 < floor 5
    assert small.tol_kind == "abs" and small.tol == 5.0 and small.status == "reproduced"
    big = Row("re", 100.0, 130.0, kind="real_part")
    assert big.tol == 25.0 and big.status == "close"
    assert Row("re", 0.0, 4.0, kind="real_part").status == "reproduced"


def test_scaled_kinds_need_their_scale():
    r = Row("beta", 0.4220, 0.42205, kind="printed_digit", scale=1e-4)
    assert r.tol == pytest.approx(1e-4) and r.status == "reproduced"
    assert Row("beta", 0.4220, 0.4223, kind="printed_digit", scale=1e-4).status == "close"
    plus = Row("K", 496.0, 500.0, kind="gw_figure_exact", scale=0.005)
    assert plus.tol == pytest.approx(0.015)
    with pytest.raises(ValueError, match="needs scale"):
        Row("beta", 0.4220, 0.4221, kind="printed_digit")
    with pytest.raises(ValueError, match="no per-row scale"):
        Row("f", 100.0, 101.0, kind="freq_coupled", scale=2.0)


def test_a_count_off_by_one_differs():
    assert Row("n", 5.0, 5.0, kind="count").status == "reproduced"
    assert Row("n", 5.0, 6.0, kind="count").status == "differs"
    assert Row("n", 39.0, 38.0, kind="count").status == "differs"
    assert Row("order", 6.0, 7.0, kind="diametral_order").status == "differs"
    assert Row("order", 6.67, 6.5, kind="diametral_order").status == "reproduced"


def test_no_counterpart_rows_differ():
    r = Row("mode B: frequency", 4799.0, None, kind="freq_coupled", reason=f"{NO_COUNTERPART}: none within 8 %",
            no_counterpart=True)
    assert r.status == "differs" and math.isnan(r.deviation)
    assert r.reason_text.startswith(NO_COUNTERPART)
    mapped = Row("mode B", 4799.0, None, kind="freq_coupled", no_counterpart=True,
                 reason={"differs": f"{NO_COUNTERPART}: none", "reproduced": "matched"})
    assert mapped.reason_text == f"{NO_COUNTERPART}: none"
    with pytest.raises(ValueError, match="no value of ours"):
        Row("mode B", 4799.0, 4800.0, kind="freq_coupled", reason=f"{NO_COUNTERPART}: x", no_counterpart=True)
    with pytest.raises(ValueError, match="starts with"):
        Row("mode B", 4799.0, None, kind="freq_coupled", reason="our model has no such mode", no_counterpart=True)


def test_not_reproducible_only_without_a_value():
    r = Row("full disc: elements", 1380.0, None, kind="count", reason="the thesis does not give the geometry")
    assert r.status == "not reproducible"


def test_stand_ins_are_shown_but_not_counted():
    rows = [Row("mode B: frequency", 4799.0, None, kind="freq_coupled", reason=f"{NO_COUNTERPART}: none",
                no_counterpart=True),
            Row("nearest mode to B: frequency", 4799.0, 4800.0, kind="freq_coupled", stand_in=True,
                reason="our nearest eigenvalue"),
            Row("mode A: frequency", 8917.0, 8950.0, kind="freq_coupled")]
    t = compare("T", rows)
    assert rows[1].status == STAND_IN and rows[1].match == "reproduced" and not rows[1].counted
    assert t.counts() == {"reproduced": 1, "close": 0, "differs": 1, "not reproducible": 0}
    assert sum(t.counts().values()) == len(rows) - 1 and t.stand_in_count() == 1
    assert t.statuses()["nearest mode to B: frequency"] == STAND_IN
    text = t.to_text()
    assert "status counts: reproduced 1, close 0, differs 1, not reproducible 0; stand-in rows shown, " \
           "not counted: 1" in text
    assert STAND_IN in text.splitlines()[4]
    with pytest.raises(ValueError, match="stand-in row needs"):
        Row("nearest", 1.0, None, kind="freq_coupled", stand_in=True)
    with pytest.raises(ValueError, match="not both"):
        Row("x", 1.0, None, kind="freq_coupled", reason=f"{NO_COUNTERPART}", stand_in=True, no_counterpart=True)


def test_row_builder_rounds_and_maps_nan():
    r = row("freq_coupled", "f", 100.0, 100.1234567891234)
    assert r.ours == 100.123457  # 9 significant figures
    assert row("count", "n", 3, float("nan"), reason="thesis lacks it").ours is None


def test_reason_follows_status():
    r = Row("f", 1.0, 2.0, kind="freq_coupled", reason={"differs": "why it differs", "*": "fine"})
    assert r.reason_text == "why it differs"


def test_table_text_is_deterministic_and_counts():
    t = compare("T", [Row("a", 1.2345, 1.2346, kind="freq_coupled", unit="mm"),
                      Row("b", 10.0, 20.0, kind="freq_coupled", reason="r")])
    text = t.to_text()
    assert text == t.to_text()
    assert "reproduced 1" in text and "differs 1" in text and "freq_coupled" in text
    assert t.statuses() == {"a": "reproduced", "b": "differs"}
    assert list(t.counts()) == list(STATUSES)
    df = t.frame()
    assert list(df["kind"]) == ["freq_coupled"] * 2 and not df["stand_in"].any()


def test_bad_rows_rejected():
    with pytest.raises(ValueError, match="non-zero"):
        Row("a", 0.0, 1.0, kind="freq_coupled")


def test_declared_deviations_table_has_required_columns():
    df = declared_deviations()
    for col in ("id", "chapter", "item", "thesis", "replication", "reason", "provenance"):
        assert col in df.columns
    assert df["id"].is_unique
