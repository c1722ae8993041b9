"""The book's renderings of a comparison table: HTML for the page, text for nbval.

IPython shows a displayed table as text/plain (``_repr_pretty_``: the deterministic
:meth:`~squeal.validation.table.ComparisonTable.to_text`, what nbval compares) and
text/html (``_repr_html_``: what the book renders).  Both carry the same rows.
"""

import html
import re

import pytest
from IPython.core.formatters import PlainTextFormatter

from squeal.validation.table import Row, compare, short_source
from squeal.validation.table_html import (
    CHECK,
    CROSS,
    DASH,
    deviation_digits,
    format_deviation,
    format_tolerance,
    group_of,
)


def _table():
    return compare("Table X.1 (test)", [
        Row("f, mode A", 100.0, 102.0, kind="freq_coupled", unit="Hz", source="Table 7.1 line 10",
            reason="a long reason " * 12),
        Row("f, mode B", 100.0, 110.0, kind="freq_coupled", unit="Hz", source="§7.3.2", reason="moved"),
        Row("f, mode C", 100.0, None, kind="freq_coupled", unit="Hz", source="Fig 8.4", reason="missing"),
    ])


def test_text_plain_is_the_deterministic_text():
    t = _table()
    assert PlainTextFormatter()(t) == t.to_text() == t.text() == str(t)


def test_html_has_a_row_per_row_status_labels_and_short_sources():
    t = _table()
    h = t._repr_html_()
    assert h == t._repr_html_()                                  # deterministic
    assert len(re.findall(r"<tr class=\"sq-row-", h)) == len(t.rows)
    for r in t.rows:
        word = r.status.replace(" ", "-")
        assert f'<span class="sq-status sq-status-{word}">{r.status}</span>' in h
        assert html.escape(r.reason_text) in h
        assert f'title="{html.escape(r.source)}"' in h               # full source kept in the tooltip
    assert ">T7.1+<" in h and ">§7.3.2<" in h and ">Fig 8.4<" in h
    assert t.counts_line() in h and "NaN" not in h


def test_html_values_are_the_text_values():
    t = _table()
    h = t._repr_html_()
    head, body = t._cells()
    for cells in body:
        for c in (cells[2], cells[3]):                              # thesis, ours (a dash when missing)
            assert f'>{html.escape(c if c != "-" else DASH)}</td>' in h


def _cells_of(h):
    return re.findall(r'<td class="(sq-[a-z -]+)"[^>]*>(.*?)</td>', h)


def test_numbers_sit_in_nowrap_cells_and_no_nan():
    t = compare("T", [
        Row("a", 100.0, float("nan"), kind="freq_coupled", unit="Hz"),
        Row("b", 1.0, None, kind="count"),
        Row("c", 3.0, 4.0, kind="count"),
    ])
    h = t._repr_html_()
    assert "NaN" not in h and "nan" not in h
    for cls, text in _cells_of(h):
        if re.fullmatch(r"[+\-–]?[0-9.]+( %)?", text):
            assert "sq-num" in cls, (cls, text)
    assert re.search(r"<td class=\"sq-num\">–</td>", h)    # the missing value: a dash
    css = open("book/_static/squeal.css").read()
    assert re.search(r"td\.sq-num[^{]*\{[^}]*white-space: nowrap", css)
    assert re.search(r"thead th \{[^}]*white-space: nowrap", css)


def test_headers_are_short_with_a_tooltip():
    h = _table()._repr_html_()
    heads = re.findall(r"<th[^>]*title=\"([^\"]+)\"[^>]*>([^<]+)</th>", h)
    assert [w for _, w in heads] == ["quantity", "thesis", "ours", "dev.", "tol.", "status", "source", "reason"]
    assert all(len(tip) > len(w) for tip, w in heads)


def test_deviation_digits_follow_the_tolerance():
    assert format_deviation(0.00009009, 0.0001) == "+0.00009"
    assert format_deviation(-0.00009009, 0.0001) == "-0.00009"
    assert format_deviation(0.0312, 0.05) == "+0.031"
    assert format_deviation(-108.1, 319.2) == "-108"
    assert format_deviation(2.0, 0.5) == "+2"
    assert format_tolerance(0.0001000) == "0.0001"
    with pytest.raises(ValueError, match="tol must be a positive"):
        deviation_digits(0.0)


def test_deviation_cell_of_a_relative_row_uses_the_tolerance_digits():
    h = compare("T", [Row("f", 1000.0, 1013.4567, kind="freq_coupled", unit="Hz")])._repr_html_()
    assert ">+1.3 %</td>" in h and ">3 %</td>" in h      # 3 % tolerance: one decimal
    h = compare("T", [Row("K", 100.0, 123.4, kind="kc_grid", unit="MN/m")])._repr_html_()
    assert ">+23</td>" in h and ">50</td>" in h                     # 50 MN/m grid: no decimals


def test_claim_rows_render_as_checks_without_a_deviation():
    t = compare("T", [Row("friction lowers the peak", 1.0, 1.0, kind="claim", unit="yes=1", reason="holds"),
                      Row("mode D: has an unstable counterpart (1 = yes)", 1.0, 0.0, kind="claim", unit="-",
                          reason="none within 8 %"),
                      Row("mode D: frequency at onset", 6166.0, 6142.0, kind="freq_coupled", unit="Hz")])
    h = t._repr_html_()
    assert h.count(CHECK) == 3 and h.count(CROSS) == 1              # thesis yes, yes; ours yes, no
    claim_rows = [r for r in re.findall(r'<tr class="sq-row-[^"]+">(.*?)</tr>', h) if "sq-claim" in r]
    assert len(claim_rows) == 2
    for r in claim_rows:                                           # no numeric deviation (today's "-1")
        dev = re.findall(r'<td class="sq-num">(.*?)</td>', r)[0]
        assert dev == ""
    assert "(1 = yes)" not in h and "yes=1" not in h
    assert "has an unstable counterpart" in h


def test_a_shared_reason_is_said_once():
    same = "the same reason for all of these rows"
    t = compare("T", [Row(f"{n}D", 100.0 * n, 100.0 * n + 1, kind="freq_component", unit="Hz", reason=same)
                      for n in (2, 3, 4)]
                + [Row("5D", 500.0, 501.0, kind="freq_component", unit="Hz", reason="another"),
                   Row("6D", 600.0, 601.0, kind="freq_component", unit="Hz", reason=same)])
    h = t._repr_html_()
    assert h.count(same) == 1
    assert 'rowspan="3"' in h
    assert "as for “2D” above" in h
    assert len(re.findall(r"<tr class=\"sq-row-", h)) == 5


def test_rows_are_grouped_per_mode():
    t = compare("T", [Row("mode A: frequency", 100.0, 101.0, kind="freq_coupled", unit="Hz"),
                      Row("mode A: real part", 10.0, 10.0, kind="real_part", unit="1/s"),
                      Row("mode D: frequency", 200.0, None, kind="freq_coupled", unit="Hz"),
                      Row("nearest mode to D: frequency", 200.0, 201.0, kind="freq_coupled", unit="Hz",
                          stand_in=True),
                      Row("lowest K_c", 100.0, 100.0, kind="kc_grid", unit="MN/m")])
    h = t._repr_html_()
    main, reading = h.split('<details class="sq-reading">')
    groups = re.findall(r'<tr class="sq-group"><th colspan="8" scope="rowgroup">([^<]+)</th></tr>', main)
    assert groups == ["mode A"]            # mode D keeps one row here: no group of one
    assert ">mode D: frequency <" in main and ">lowest K_c <" in main
    # the stand-in row: one click away, below the table, still under its mode
    assert "1 stand-in row" in reading and ">nearest mode to D: frequency <" in reading
    assert "nearest mode" not in main


def test_rows_read_as_sigma_follow_the_table_and_every_row_is_shown_once():
    rows = [Row("mode A: max real part", 10.0, 10.0, kind="real_part", unit="1/s"),
            Row("mode A: max real part as sigma", 10.0, 62.8, kind="real_part", unit="1/s")]
    h = compare("T", rows)._repr_html_()
    main, reading = h.split('<details class="sq-reading">')
    assert "max real part as sigma" in reading and "as sigma" not in main
    assert "1 real part read as σ" in reading
    only = compare("T", rows[1:])._repr_html_()      # nothing left for the table: no split
    assert "<details" not in only and "as sigma" in only
    assert group_of("Ks = 2.4: mode A: first unstable K_c") == ("Ks = 2.4: mode A", "first unstable K_c")


def test_html_changes_nothing_in_the_text_form():
    t = _table()
    before = t.to_text()
    t._repr_html_()
    assert t.to_text() == before


def test_short_source():
    assert short_source("Table 7.1; §7.3.1 line 2300") == "T7.1+"
    assert short_source("Tables 8.2") == "T8.2"
    assert short_source("Figs 8.10-8.12") == "Fig 8.10+"
    assert short_source("eq 6.49") == "eq 6.49"
    assert short_source("Appendix II STABILITY") == "App II+"
    assert short_source("") == ""
    assert len(short_source("a source with no reference at all")) <= 16


def test_a_colon_inside_brackets_does_not_split_a_group():
    t = compare("T", [Row("mode A: has an unstable counterpart (1 = yes)", 1.0, 1.0, kind="claim", unit="-"),
                      Row("mode A: critical mu (thesis: between 0.4 and 0.5)", 0.45, 0.38, kind="critical_mu")])
    h = t._repr_html_()
    assert re.findall(r'scope="rowgroup">([^<]+)<', h) == ["mode A"]
    assert ">critical mu (thesis: between 0.4 and 0.5)<" in h


def test_rows_of_no_group_after_a_group_are_set_off():
    t = compare("T", [Row("mode A: f", 100.0, 101.0, kind="freq_coupled", unit="Hz"),
                      Row("mode A: g", 100.0, 101.0, kind="freq_coupled", unit="Hz"),
                      Row("lowest K_c", 100.0, 100.0, kind="kc_grid", unit="MN/m")])
    h = t._repr_html_()
    assert h.index("sq-group-end") > h.index(">g <") and h.index("sq-group-end") < h.index(">lowest K_c <")
