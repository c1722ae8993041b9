"""What every book page shares: the parameters note, and how a page shows a data frame.

Each chapter notebook opens with one ``parameters`` cell (papermill convention);
its sections that compare with the thesis always run at the thesis's
parameters.  :class:`ParametersNote` is the one line a page prints under such a
section when the reader has changed the parameters cell (and nothing otherwise).
:func:`frame` is the one way a page shows a raw data frame (headers in words, fixed
rounding, a dash for a missing value, no 0..n index; its text/plain form is the text the
page printed before, what nbval checks).
"""

from __future__ import annotations

import html
import math
import re
from dataclasses import dataclass, field
from typing import Mapping

import numpy as np
import pandas as pd

from squeal.validation.table_html import breakable_html

__all__ = ["ParametersNote", "Frame", "frame", "header_words", "header_html", "HEADER_WORDS", "UNIT_SUFFIXES", "MISSING",
           "NUMBER"]


@dataclass(frozen=True)
class ParametersNote:
    """The page's note: printed when the page's parameters differ from the thesis's.

    Parameters
    ----------
    thesis : dict
        The thesis's value of each page parameter.
    page : dict
        The page's value of each (the notebook's ``parameters`` cell), same keys.
    described : str
        The thesis's parameters in words, e.g. ``"10 bar"``.

    Examples
    --------
    >>> note = ParametersNote(dict(pressure_bar=10.0), dict(pressure_bar=20.0), "10 bar")
    >>> note.changed
    {'pressure_bar': 20.0}
    >>> note()
    Comparison with the thesis: this section runs at the thesis's parameters (10 bar), not at the page's (pressure_bar = 20.0).
    >>> ParametersNote(dict(mu=0.4), dict(mu=0.4), "mu = 0.4")()
    """

    thesis: dict
    page: dict
    described: str
    changed: dict = field(init=False)

    def __post_init__(self):
        unknown = sorted(set(self.page) - set(self.thesis))
        if unknown:
            raise ValueError(f"page: parameters without a thesis value: {unknown}")
        object.__setattr__(self, "changed", {k: v for k, v in self.page.items() if v != self.thesis[k]})

    def text(self) -> str:
        """The note, or ``''`` when the page runs at the thesis's parameters."""
        if not self.changed:
            return ""
        return (f"Comparison with the thesis: this section runs at the thesis's parameters ({self.described}), "
                "not at the page's (" + ", ".join(f"{k} = {v}" for k, v in self.changed.items()) + ").")

    def __call__(self) -> None:
        """Print the note (nothing when the page runs at the thesis's parameters)."""
        if self.changed:
            print(self.text())


# ----------------------------------------------------------------------------- frames
#: Unit suffixes of the package's column names -> the unit printed in a header.
UNIT_SUFFIXES = (
    ("_mn_per_m", "MN/m"), ("_per_mm2", "1/mm²"), ("_per_mm", "1/mm"), ("_per_s", "1/s"), ("_per_MN", "1/MN"),
    ("_um2", "µm²"), ("_um", "µm"), ("_mm", "mm"), ("_khz", "kHz"), ("_hz", "Hz"), ("_mpa", "MPa"),
    ("_gpa", "GPa"), ("_bar", "bar"), ("_deg", "deg"), ("_mn", "MN/m"), ("_n", "N"), ("_pct", "%"), ("_pp", "pp"),
    ("_s", "s"), ("_m", "m"),
)
#: Words of the package's column names -> how a header prints them (the rest print as they are).
HEADER_WORDS = {
    "kc": "K_c", "ks": "K_s", "mu": "μ", "sigma": "σ", "dsigma": "dσ", "freq": "frequency", "f": "f",
    "std": "std", "rms": "rms", "max": "max", "min": "min", "n": "n", "exp": "experiment", "fe": "FE",
    "rel": "relative", "err": "error", "dp": "dp", "ci": "CI", "lo": "low", "hi": "high", "id": "id",
}
#: What a missing value (None, NaN, an empty or dash cell) prints as.
MISSING = "\u2013"
_MISSING_TEXT = ("", "-", "\u2013", "\u2014", "nan", "NaN", "None")


def header_words(name) -> str:
    """A column name in words: ``"kc_first_mn"`` -> ``"K_c first (MN/m)"`` (no snake_case).

    The unit suffix (:data:`UNIT_SUFFIXES`) goes into brackets, the remaining words are
    spelled by :data:`HEADER_WORDS` or printed as they are; a name without an underscore,
    or with a space (already in words), is returned unchanged.  A page passes its own ``headers`` to :func:`frame` for
    anything better said in full.

    Examples
    --------
    >>> header_words("k_10bar_exact_mn_per_m")
    'k 10bar exact (MN/m)'
    >>> header_words("max_sigma"), header_words("status")
    ('max σ', 'status')
    """
    name = str(name)
    if "_" not in name or " " in name:      # already words (a page's own "shift along F_t (mm)")
        return name
    unit = ""
    for suffix, u in UNIT_SUFFIXES:
        if name.endswith(suffix) and len(name) > len(suffix):
            name, unit = name[: -len(suffix)], u
            break
    words = " ".join(HEADER_WORDS.get(w, w) for w in name.split("_") if w)
    return words + (f" ({unit})" if unit else "")


def _is_missing_cell(x) -> bool:
    if x is None:
        return True
    if isinstance(x, float) and math.isnan(x):
        return True
    return isinstance(x, str) and x.strip() in _MISSING_TEXT


def _cell_text(x, fmt) -> tuple[str, bool]:
    """(text, numeric) of one cell."""
    if _is_missing_cell(x):
        return MISSING, True
    if isinstance(x, (bool, np.bool_)):
        return ("yes" if x else "no"), False
    if isinstance(x, (int, np.integer)):
        return (fmt.format(x) if fmt else str(int(x))), True
    if isinstance(x, (float, np.floating)):
        if fmt:
            return fmt.format(float(x)), True
        if float(x).is_integer() and abs(x) < 1e15:
            return str(int(x)), True
        return np.format_float_positional(float(x), precision=6, unique=True, trim="-"), True
    return str(x), False


#: A cell whose whole text is one number (``-9.909e-06``, ``4751.9``, ``12 %``): shown in a
#: numeric cell that never wraps, even in a column of mixed text and numbers.
NUMBER = re.compile(r"[-+\u2212]?\d[\d,.]*(?:[eE][-+]?\d+)?\s?%?")


def header_html(header: str) -> str:
    """A header as HTML that wraps between its words only (each word in a no-wrap span).

    Examples
    --------
    >>> header_html("critical μ, Routh-Hurwitz")
    '<span class="sq-word">critical</span> <span class="sq-word">μ,</span> <span class="sq-word">Routh-Hurwitz</span>'
    """
    return " ".join(f'<span class="sq-word">{html.escape(w)}</span>' for w in str(header).split())


@dataclass(frozen=True)
class Frame:
    """A data frame as a book page shows it (made by :func:`frame`).

    ``text/html``: a ``<table class="sq-frame">`` inside ``<div class="sq-table-wrap">``
    (scrolls sideways when wider than the column), headers in words, no 0..n index,
    missing values as ``–``, numbers right-aligned in cells that never wrap.
    ``text/plain`` (what nbval compares): :attr:`text`.
    """

    df: pd.DataFrame
    headers: tuple
    formats: tuple
    text: str
    caption: str = ""

    def __str__(self) -> str:
        return self.text

    def _repr_pretty_(self, p, cycle) -> None:
        p.text(self.text)

    def _repr_html_(self) -> str:
        return self.html()

    def html(self) -> str:
        """The HTML the book renders (for a page that puts the table inside other HTML)."""
        e = html.escape
        out = ['<div class="sq-table-wrap"><table class="sq-frame">']
        if self.caption:
            out.append(f"<caption>{e(self.caption)}</caption>")
        body = []
        numeric = [True] * len(self.headers)
        for rec in self.df.itertuples(index=False, name=None):
            cells = []
            for j, (x, fmt) in enumerate(zip(rec, self.formats)):
                text, num = _cell_text(x, fmt)
                numeric[j] = numeric[j] and num
                cells.append(text)
            body.append(cells)
        out.append("<thead><tr>" + "".join(
            f'<th class="sq-num">{header_html(h)}</th>' if numeric[j] else f"<th>{header_html(h)}</th>"
            for j, h in enumerate(self.headers)) + "</tr></thead><tbody>")
        for cells in body:
            out.append("<tr>" + "".join(
                f'<td class="sq-num">{e(c)}</td>' if numeric[j] or c == MISSING or NUMBER.fullmatch(c)
                else f"<td>{breakable_html(c)}</td>"
                for j, c in enumerate(cells)) + "</tr>")
        out.append("</tbody></table></div>")
        return "".join(out)


def frame(df: pd.DataFrame, headers: Mapping | None = None, digits=None, text: str | None = None,
          caption: str = "", index: bool | None = None) -> Frame:
    """The one way a page shows a data frame: headers in words, fixed rounding, no NaN, no 0..n index.

    Parameters
    ----------
    df : pandas.DataFrame
        The frame (already rounded or not: ``digits`` fixes the printed decimals).
    headers : mapping, optional
        ``{column: header}`` in words with the unit, e.g.
        ``{"k_10bar_exact_mn_per_m": "K at 10 bar, exact (MN/m)"}``; other columns are
        named by :func:`header_words`.
    digits : int, str or mapping, optional
        Decimals of every float column (an int), or a format (``"{:.3e}"``), or
        ``{column: int or format}``; unset columns print their values as they are
        (at most 6 decimals).
    text : str, optional
        The text/plain form (what nbval checks); default ``repr(df)``, i.e. what the page
        showed when it displayed ``df`` itself.  A page that printed
        ``df.to_string(index=False)`` passes that string.
    caption : str, optional
        A caption above the table.
    index : bool, optional
        Show the index as the first column(s); default: only when it is not a plain 0..n-1
        range.

    Returns
    -------
    Frame
        Displays as HTML in the book and as ``text`` in plain text.

    Examples
    --------
    >>> import pandas as pd
    >>> f = frame(pd.DataFrame({"kc_mn": [100.0, 150.0], "f_hz": [8917.04, float("nan")]}), digits=1)
    >>> f.headers
    ('K_c (MN/m)', 'f (Hz)')
    >>> "NaN" in f._repr_html_(), ">–<" in f._repr_html_(), ">8917.0<" in f._repr_html_()
    (False, True, True)
    """
    if not isinstance(df, pd.DataFrame):
        raise TypeError(f"df must be a pandas DataFrame, got {type(df).__name__}")
    plain = repr(df) if text is None else text
    shown = df
    if index is None:
        index = not (isinstance(df.index, pd.RangeIndex) and df.index.start == 0 and df.index.step == 1
                     and df.index.name is None)
    unnamed = {}
    if index:
        if not isinstance(df.index, pd.MultiIndex) and df.index.name is None:
            unnamed = {"index" if "index" not in df.columns else "level_0": ""}    # an unnamed index: no header
        shown = df.reset_index()
    if isinstance(shown.columns, pd.MultiIndex):
        shown = shown.set_axis([" ".join(str(c) for c in col if str(c)) for col in shown.columns], axis=1)
    headers = dict(headers or {})
    unknown = sorted(set(map(str, headers)) - set(map(str, shown.columns)))
    if unknown:
        raise ValueError(f"headers: no such column(s) {unknown}; columns are {list(map(str, shown.columns))}")
    names = tuple(headers.get(c, headers.get(str(c), unnamed.get(c, header_words(c)))) for c in shown.columns)
    formats = tuple(_format_of(c, shown.iloc[:, j], digits) for j, c in enumerate(shown.columns))
    return Frame(shown, names, formats, plain, caption)


def _format_of(col, values: pd.Series, digits) -> str:
    d = digits.get(col, digits.get(str(col))) if isinstance(digits, Mapping) else digits
    if d is None:
        return ""
    if isinstance(d, str):
        return d
    if not (isinstance(d, (int, np.integer)) and 0 <= d <= 12):
        raise ValueError(f"digits for column {col!r} must be an int in 0..12 or a format string, got {d!r}")
    if not pd.api.types.is_float_dtype(values.dtype) and not values.map(lambda x: isinstance(x, float)).any():
        return ""
    return "{:.%df}" % int(d)
