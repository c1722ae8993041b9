"""The book's renderings of a comparison table: HTML for the page, text for nbval.

IPython shows a displayed table as text/plain (``_repr_pretty_``: the deterministic
:meth:`~squeal.validation.table.ComparisonTable.to_text`, what nbval compares) and
text/html (``_repr_html_``: what the book renders).  Both carry the same rows.
"""

import html
import re

from IPython.core.formatters import PlainTextFormatter

from squeal.validation.table import Row, compare, short_source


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


def test_html_cells_are_the_text_cells():
    t = _table()
    h = t._repr_html_()
    head, body = t._cells()
    for cells in body:
        for c in (cells[2], cells[3], cells[4], cells[5]):          # thesis, ours, deviation, tolerance
            assert f'>{html.escape(c)}</td>' in h


def test_short_source():
    assert short_source("Table 7.1; §7.3.1 line 2300") == "T7.1+"
    assert short_source("Tables 8.2") == "T8.2"
    assert short_source("Figs 8.10-8.12") == "Fig 8.10+"
    assert short_source("eq 6.49") == "eq 6.49"
    assert short_source("Appendix II STABILITY") == "App II+"
    assert short_source("") == ""
    assert len(short_source("a source with no reference at all")) <= 16
