"""squeal.chapters.page.frame: the one way a page shows a raw data frame."""

import re

import numpy as np
import pandas as pd
import pytest
from IPython.core.formatters import PlainTextFormatter

from squeal.chapters.page import MISSING, frame, header_words


def _headers(h):
    """The header texts of a frame's HTML (its word spans joined)."""
    return [re.sub(r"<[^>]+>", "", x) for x in re.findall(r"<th[^>]*>(.*?)</th>", h)]


def _df():
    return pd.DataFrame({"kc_first_mn": [100.0, 150.0, np.nan], "f_first_hz": [8917.04, None, 1019727.0],
                         "label": ["A", None, "C"], "unstable": [True, False, True]})


def test_text_plain_is_the_frames_repr_or_the_given_text():
    df = _df()
    assert PlainTextFormatter()(frame(df)) == repr(df)
    assert PlainTextFormatter()(frame(df, text=df.to_string(index=False))) == df.to_string(index=False)


def test_html_has_no_nan_no_index_and_headers_in_words():
    h = frame(_df(), headers={"f_first_hz": "f at onset (Hz)"}, digits=1)._repr_html_()
    assert "NaN" not in h and "None" not in h and "nan" not in h
    heads = _headers(h)
    assert heads == ["K_c first (MN/m)", "f at onset (Hz)", "label", "unstable"]
    assert not any("_" in x and "K_c" not in x for x in heads)
    assert h.count(f">{MISSING}<") == 3
    assert ">1019727.0<" in h and ">8917.0<" in h                 # fixed rounding, no wrap-prone exponent
    assert h.startswith('<div class="sq-table-wrap"><table class="sq-frame">')
    assert ">0<" not in h                                          # no 0..n index column


def test_numbers_sit_in_nowrap_cells():
    h = frame(_df(), digits=1)._repr_html_()
    for cls, text in re.findall(r'<td( class="sq-num")?>([^<]*)</td>', h):
        if re.fullmatch(r"-?[0-9.]+", text):
            assert cls
    css = open("book/_static/squeal.css").read()
    assert re.search(r"table\.sq-frame td\.sq-num \{[^}]*white-space: nowrap", css)


def test_a_named_index_is_shown_and_formats_apply_per_column():
    df = pd.DataFrame({"load_ratio": [1.2345e-5, 2e-4], "x": [1.23456, 2.0]},
                      index=pd.Index(["a", "b"], name="rule"))
    h = frame(df, digits={"load_ratio": "{:.3e}", "x": 2})._repr_html_()
    assert ">rule<" in h and ">a<" in h and ">1.234e-05<" in h and ">1.23<" in h and ">2.00<" in h


def test_dash_cells_from_the_pages_are_dashes():
    df = pd.DataFrame({"a": [1.0, "\u2014"]}).astype(object)
    assert frame(df)._repr_html_().count(f">{MISSING}<") == 1


def test_bad_arguments_are_named():
    with pytest.raises(ValueError, match="headers: no such column"):
        frame(_df(), headers={"nope": "x"})
    with pytest.raises(ValueError, match="digits for column"):
        frame(_df(), digits=-1)
    with pytest.raises(TypeError, match="df must be a pandas DataFrame"):
        frame([1, 2])


def test_header_words():
    assert header_words("k_10bar_exact_mn_per_m") == "k 10bar exact (MN/m)"
    assert header_words("eta_disc_per_mm2") == "eta disc (1/mm²)"
    assert header_words("mu_crit") == "μ crit"
    assert header_words("quantity") == "quantity"
    assert header_words("shift along F_t (mm)") == "shift along F_t (mm)"


def test_an_unnamed_index_has_an_empty_header():
    df = pd.DataFrame({"2D": [1145.04], "3D": [1961.0]}, index=["disc frequency (Hz)"])
    h = frame(df, digits=1)._repr_html_()
    assert _headers(h) == ["", "2D", "3D"]
    assert ">disc frequency (Hz)<" in h and ">1145.0<" in h


def test_duplicate_column_names_are_shown():
    df = pd.DataFrame([[1.04, 2.0]], columns=["B2", "B2"])
    assert frame(df, digits=1)._repr_html_().count(">B2<") == 2


def test_long_identifiers_get_break_opportunities_words_do_not():
    h = frame(pd.DataFrame({"why": ["see squeal.chapters.readings.readings_study for it"]})).html()
    assert "squeal.<wbr>chapters.<wbr>readings.<wbr>readings_<wbr>study" in h
    assert "<wbr>" not in h.replace("squeal.<wbr>chapters.<wbr>readings.<wbr>readings_<wbr>study", "")


def test_a_number_in_a_text_column_gets_a_numeric_cell_and_header_words_do_not_break():
    df = pd.DataFrame({"what": ["growth", "-9.909e-06", "12 %"], "critical μ, Routh-Hurwitz": [0.1, 0.2, 0.3]})
    h = frame(df).html()
    assert '<td class="sq-num">-9.909e-06</td>' in h and '<td class="sq-num">12 %</td>' in h
    assert '<td class="sq-num">growth</td>' not in h
    assert '<span class="sq-word">Routh-Hurwitz</span>' in h
