"""The HTML form of a comparison table (what the book renders; nbval checks the text form).

:meth:`squeal.validation.table.ComparisonTable._repr_html_` calls :func:`table_html`.
The rows and their order are those of the text form
(:meth:`~squeal.validation.table.ComparisonTable.to_text`); only the presentation differs:

* deviation and tolerance carry the digits the tolerance justifies
  (:func:`deviation_digits`: one digit finer than the tolerance's leading digit, so a
  deviation of +0.00009009 on a tolerance of 0.0001 prints as ``+0.00009``);
* a yes/no claim (kind ``claim``, 1 = holds) prints as ✓ / ✗ with no numeric deviation;
* consecutive rows whose quantities share a prefix (``"mode A: frequency"``,
  ``"mode A: real part"``; a stand-in ``"nearest mode to A: ..."`` joins ``mode A``) sit
  under one group header row (:func:`group_of`);
* a reason shared by consecutive rows of a group is printed once (``rowspan``); a later
  repeat of a reason already printed refers back to its first row;
* numbers and headers never wrap (``sq-num`` cells, short headers with a ``title``
  tooltip); missing values print as an en dash, never ``NaN``.
"""

from __future__ import annotations

import html
import math
import re

from squeal.validation.tolerances import is_missing

__all__ = ["DASH", "CHECK", "CROSS", "deviation_digits", "format_deviation", "format_tolerance", "group_of",
           "breakable_html", "table_html"]

#: What a missing value prints as.
DASH = "\u2013"
#: A claim that holds / does not hold.
CHECK, CROSS = "\u2713 yes", "\u2717 no"

_HEADERS = (
    ("quantity", "", "What is compared (grouped rows: the group header names the mode or study)"),
    ("thesis", "sq-num", "The thesis's value"),
    ("ours", "sq-num", "Our value"),
    ("dev.", "sq-num", "Deviation: ours - thesis (in % of the thesis value for relative tolerances), "
                       "printed to the digits the tolerance justifies"),
    ("tol.", "sq-num", "Tolerance, declared per kind of quantity (data/tolerances.csv); hover a value for its kind"),
    ("status", "", "reproduced / close / differs / not reproducible; stand-in rows are shown, not counted"),
    ("source", "", "Where the thesis states the number (hover for the full source)"),
    ("reason", "", "Why the status is what it is"),
)
_LONG_TOKEN = re.compile(r"\S{17,}")
_TOKEN_BREAK = re.compile(r"(?<=[_./=,;:)\]])(?=\S)")
_NEAREST = re.compile(r"^nearest mode to (?P<rest>.+)$")
_YES_NOTE = re.compile(r"\s*\(1 = (?:yes|holds)\)")


def breakable_html(text: str) -> str:
    """``text`` HTML-escaped, with a line-break opportunity (``<wbr>``) after ``_ . / = , ; : ) ]`` in long tokens.

    A long identifier or path (``squeal.chapters.readings.readings_study``) would otherwise set
    the width of its table column; words are never broken inside (no ``overflow-wrap: anywhere``).

    Examples
    --------
    >>> breakable_html("see squeal.solve.modal_order & more")
    'see squeal.<wbr>solve.<wbr>modal_<wbr>order &amp; more'
    """
    out, last = [], 0
    for m in _LONG_TOKEN.finditer(text):
        out.append(html.escape(text[last:m.start()]))
        out.append("<wbr>".join(html.escape(p) for p in _TOKEN_BREAK.split(m.group())))
        last = m.end()
    out.append(html.escape(text[last:]))
    return "".join(out)


def deviation_digits(tol: float) -> int:
    """Decimals a deviation on tolerance ``tol`` is printed with: one digit finer than ``tol``'s leading digit.

    Parameters
    ----------
    tol : float
        The tolerance, > 0, in the unit the deviation is printed in.

    Returns
    -------
    int
        Number of decimals (0 for tolerances of 10 and more).

    Examples
    --------
    >>> deviation_digits(0.0001), deviation_digits(3.0), deviation_digits(50.0)
    (5, 1, 0)
    """
    if not (tol > 0 and math.isfinite(tol)):
        raise ValueError(f"tol must be a positive finite number, got {tol!r}")
    return max(0, 1 - math.floor(math.log10(tol)))


def _trim(text: str) -> str:
    if "." in text:
        text = text.rstrip("0").rstrip(".")
    return "0" if text in ("-0", "+0", "") else text


def format_deviation(dev: float, tol: float, signed: bool = True) -> str:
    """``dev`` to :func:`deviation_digits` of ``tol`` decimals, with its sign.

    A whole deviation (a count off by one) and one that rounds to zero print without decimals.

    Examples
    --------
    >>> format_deviation(0.00009009, 0.0001)
    '+0.00009'
    >>> format_deviation(-1.0, 0.5), format_deviation(23.4, 50.0), format_deviation(-1.02, 3.0)
    ('-1', '+23', '-1.0')
    """
    text = f"{dev:.{deviation_digits(tol)}f}"
    text = _trim(text) if float(dev).is_integer() or float(text) == 0 else text
    if signed and text != "0" and not text.startswith("-"):
        text = "+" + text
    return text


def format_tolerance(tol: float) -> str:
    """A tolerance to three significant figures, trailing zeros dropped (``0.0001000`` -> ``0.0001``).

    Examples
    --------
    >>> format_tolerance(0.0001), format_tolerance(319.2), format_tolerance(0.5)
    ('0.0001', '319', '0.5')
    """
    if tol == 0:
        return "0"
    decimals = max(0, 2 - math.floor(math.log10(abs(tol))))
    return _trim(f"{tol:.{decimals}f}")


def group_of(quantity: str) -> tuple[str, str]:
    """Split a quantity into (group, the rest): the text before its last ``": "``.

    Only a ``": "`` outside brackets counts (``"critical mu (thesis: 0.4-0.5)"`` has none).
    A stand-in's ``"nearest mode to X: ..."`` belongs to the group ``"mode X"``, its
    rest reading ``"nearest mode: ..."``; a quantity without ``": "`` has no group (``""``).

    Examples
    --------
    >>> group_of("Ks = 2.4: mode A: first unstable K_c")
    ('Ks = 2.4: mode A', 'first unstable K_c')
    >>> group_of("nearest mode to D: frequency at onset")
    ('mode D', 'nearest mode: frequency at onset')
    >>> group_of("mode A: critical mu (thesis: between 0.4 and 0.5)")
    ('mode A', 'critical mu (thesis: between 0.4 and 0.5)')
    >>> group_of("lowest K_c with an unstable mode")
    ('', 'lowest K_c with an unstable mode')
    """
    cuts = _top_level_colons(quantity)
    if not cuts:
        return "", quantity
    head, rest = quantity[:cuts[-1]], quantity[cuts[-1] + 2:]
    parts = [head[a:b] for a, b in zip([0] + [c + 2 for c in cuts[:-1]], cuts)]
    m = _NEAREST.match(parts[-1])
    if m is not None:
        parts[-1] = "mode " + m["rest"]
        rest = "nearest mode: " + rest
    return ": ".join(parts), rest


def _top_level_colons(text: str) -> list[int]:
    """Positions of the ``": "`` of ``text`` outside brackets."""
    depth, out = 0, []
    for i, ch in enumerate(text):
        if ch in "([":
            depth += 1
        elif ch in ")]":
            depth = max(0, depth - 1)
        elif ch == ":" and depth == 0 and text[i + 1:i + 2] == " ":
            out.append(i)
    return out


def _groups(quantities: list[str]) -> list[tuple[str, list[int]]]:
    """Consecutive runs of rows: ``[(group or '', [row indices])]``; a group needs two rows or more."""
    keys = [group_of(q)[0] for q in quantities]
    runs: list[tuple[str, list[int]]] = []
    for i, k in enumerate(keys):
        if runs and k and runs[-1][0] == k:
            runs[-1][1].append(i)
        else:
            runs.append((k, [i]))
    out: list[tuple[str, list[int]]] = []
    for k, idx in runs:
        if k and len(idx) >= 2:
            out.append((k, idx))
        elif out and not out[-1][0]:
            out[-1][1].extend(idx)
        else:
            out.append(("", idx))
    return out


def _is_claim(r) -> bool:
    return r.kind == "claim"


def _claim_word(x) -> str:
    if is_missing(x):
        return DASH
    return CHECK if float(x) >= 0.5 else CROSS


def _value_cell(x, r, fmt) -> str:
    if is_missing(x):
        return DASH
    if _is_claim(r):
        return _claim_word(x)
    if r.kind in ("count", "diametral_order") and float(x).is_integer():
        return str(int(x))
    return fmt(x, r.sig)


def _dev_tol(r, fmt) -> tuple[str, str]:
    if _is_claim(r):
        return "", "yes/no"
    if r.tol_kind == "rel":
        tol = 100 * r.tol
        if is_missing(r.ours):
            return DASH, format_tolerance(tol) + "\u00a0%"
        return format_deviation(100 * r.deviation, tol) + "\u00a0%", format_tolerance(tol) + "\u00a0%"
    if r.tol > 0:
        dev = DASH if is_missing(r.ours) else format_deviation(r.deviation, r.tol)
        return dev, format_tolerance(r.tol)
    if is_missing(r.ours):
        return DASH, "0"
    dev = fmt(r.deviation, r.sig)
    return (dev if dev.startswith("-") or dev == "0" else "+" + dev), "0"


def _quantity_cell(r, shown: str) -> str:
    e = html.escape
    if _is_claim(r):
        shown = _YES_NOTE.sub("", shown)
    unit = "" if _is_claim(r) or r.unit in ("-", "yes=1") else r.unit
    return breakable_html(shown) + (f' <span class="sq-unit">({e(unit)})</span>' if unit else "")


def table_html(title: str, rows: list, counts_line: str, fmt, short_source) -> str:
    """The HTML of a comparison table (classes styled by ``book/_static/squeal.css``).

    Parameters
    ----------
    title : str
        The caption.
    rows : list of squeal.validation.table.Row
        The rows, in the order of the text form.
    counts_line : str
        The "status counts" line printed under the table.
    fmt : callable
        ``fmt(x, sig) -> str``: the thesis / our value at ``sig`` significant figures.
    short_source : callable
        ``short_source(source) -> str``: the short reference shown for a source.

    Returns
    -------
    str
        A ``<div class="sq-table-wrap">`` holding the table and the counts line.  Stand-in
        rows and real parts read as σ (quantity ending ``as sigma``) follow the table in a
        collapsed ``<details class="sq-reading">`` (one click away; the text form keeps every
        row in place), unless every row is one.
    """
    e = html.escape
    main = [r for r in rows if not _for_reading(r)]
    reading = [r for r in rows if _for_reading(r)] if main else []
    if not reading:
        main = list(rows)
    out = ['<div class="sq-table-wrap">', _table(title, main, fmt, short_source)]
    if reading:
        n_stand = sum(1 for r in reading if not r.counted)
        parts = []
        if n_stand:
            parts.append(f"{n_stand} stand-in row{'s' if n_stand > 1 else ''} (our nearest branch; shown, not counted)")
        if len(reading) - n_stand:
            k = len(reading) - n_stand
            parts.append(f"{k} real part{'s' if k > 1 else ''} read as σ instead of σ/2π "
                         "(counted, never evidence for a conclusion)")
        out.append(f'<details class="sq-reading"><summary>For reading: {e("; ".join(parts))}</summary>'
                   + _table(title + " (rows for reading)", reading, fmt, short_source) + "</details>")
    out.append(f'<p class="sq-counts">{e(counts_line)}</p></div>')
    return "".join(out)


#: A row compares a real part as σ, the thesis's less likely convention (its quantity ends so).
_AS_SIGMA = re.compile(r"as sigma$")


def _for_reading(r) -> bool:
    """A stand-in row or a real part read as σ: shown one click away, below the table."""
    return (not r.counted) or bool(_AS_SIGMA.search(r.quantity))


def _table(title: str, rows: list, fmt, short_source) -> str:
    """One ``<table class="sq-comparison">`` of ``rows`` (groups, shared reasons)."""
    e = html.escape
    cols = len(_HEADERS)
    head = "".join(f'<th class="{c}" title="{e(t)}">{e(h)}</th>' if c else f'<th title="{e(t)}">{e(h)}</th>'
                   for h, c, t in _HEADERS)
    out = ['<table class="sq-comparison">', f"<caption>{e(title)}</caption>",
           f"<thead><tr>{head}</tr></thead><tbody>"]
    first_with: dict[str, str] = {}
    after_group = False
    for group, idx in _groups([r.quantity for r in rows]):
        if group:
            out.append(f'<tr class="sq-group"><th colspan="{cols}" scope="rowgroup">{e(group)}</th></tr>')
        elif after_group:       # rows of no group after a group: a rule, so they do not read as its rows
            out.append(f'<tr class="sq-group sq-group-end"><th colspan="{cols}"></th></tr>')
        after_group = bool(group)
        spans = _reason_spans([rows[i].reason_text for i in idx])
        for i, span in zip(idx, spans):
            r = rows[i]
            shown = group_of(r.quantity)[1] if group else r.quantity
            dev, tol = _dev_tol(r, fmt)
            word = r.status.replace(" ", "-")
            claim = " sq-claim" if _is_claim(r) else ""
            cells = [f'<td class="sq-quantity">{_quantity_cell(r, shown)}</td>',
                     f'<td class="sq-num{claim}">{e(_value_cell(r.thesis, r, fmt))}</td>',
                     f'<td class="sq-num{claim}">{e(_value_cell(r.ours, r, fmt))}</td>',
                     f'<td class="sq-num">{e(dev)}</td>',
                     f'<td class="sq-num" title="kind: {e(r.kind)}">{e(tol)}</td>',
                     f'<td class="sq-status-cell"><span class="sq-status sq-status-{word}">{e(r.status)}</span></td>',
                     f'<td class="sq-source" title="{e(r.source)}">{e(short_source(r.source))}</td>']
            if span:
                text = r.reason_text
                if text and text in first_with:
                    cell = f'<span class="sq-see">as for “{e(first_with[text])}” above</span>'
                else:
                    cell = breakable_html(text)
                    if text:
                        first_with[text] = _YES_NOTE.sub("", r.quantity) if _is_claim(r) else r.quantity
                rs = f' rowspan="{span}"' if span > 1 else ""
                cells.append(f'<td class="sq-reason"{rs}>{cell}</td>')
            out.append(f'<tr class="sq-row-{word}">' + "".join(cells) + "</tr>")
    out.append("</tbody></table>")
    return "".join(out)


def _reason_spans(reasons: list[str]) -> list[int]:
    """Row span of each row's reason cell: a run of equal non-empty reasons spans its rows (0 = spanned)."""
    spans = [1] * len(reasons)
    start = 0
    for i in range(1, len(reasons) + 1):
        if i < len(reasons) and reasons[i] and reasons[i] == reasons[start]:
            spans[i] = 0
            continue
        spans[start] = i - start
        start = i
    return spans
