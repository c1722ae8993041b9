"""Thesis-versus-replication comparison tables.

Every published number the book tests gets one row: the quantity, the thesis
value, our value, the deviation, the tolerance, a status and a reason.  The
same rows are displayed in the notebooks (cells tagged ``nbval-check-output``; the
text/plain form is :meth:`ComparisonTable.to_text`, the book renders the HTML form)
and checked against the rules below in ``tests/test_verdicts.py``.

Tolerances (:mod:`squeal.validation.tolerances`)
    come from one declared table, ``data/tolerances.csv``, with one row per
    *kind* of quantity (coupled frequency, K_c on the thesis's 50 MN/m grid,
    count, ...; :func:`tolerances`).  A :class:`Row` names its ``kind`` and
    gets its tolerance from there; no row sets its own.  A kind may declare a
    per-row *scale* (``scale_by``: e.g. one unit of the last printed digit of
    the thesis value, or the graph-reading uncertainty of a value), which the
    row must supply and which multiplies (``scale_op = '*'``) or is added to
    (``'+'``) the declared ``tol``.  Relative kinds with a ``floor`` compare
    in absolute terms against ``max(floor, tol |thesis|)``.

Status rules (:meth:`Row.status`, in this order):

``differs`` (no counterpart)
    the row is about a thesis mode / instability for which our model has no
    counterpart (``no_counterpart=True``; our value is ``None`` and the reason
    starts with "no counterpart").
``not reproducible``
    we have no value (``None`` / NaN) because the thesis does not give what
    the number needs; the reason says what is missing.
``reproduced``
    |deviation| <= tolerance.
``close``
    tolerance < |deviation| <= ``close_factor`` x tolerance (declared per kind).
``differs``
    |deviation| larger than that.

A *stand-in* row (``stand_in=True``: e.g. our nearest mode to a thesis mode we
do not have) is shown, with its deviation, but its status column reads
``stand-in`` and it is left out of every count (:meth:`ComparisonTable.counts`,
the scorecard, the "status counts" line).
"""

from __future__ import annotations

import math
import re
from dataclasses import KW_ONLY, dataclass, field
from typing import Iterable, Mapping

import pandas as pd

from squeal.io.data import load_table, modified_banner
from squeal.validation.table_html import table_html
from squeal.validation.tolerances import STATUSES, Tolerance, is_missing, round_sig, status_of, tolerance

__all__ = [
    "STAND_IN",
    "NO_COUNTERPART",
    "Row",
    "row",
    "ComparisonTable",
    "compare",
    "declared_deviations",
    "short_source",
]

#: Status column of a stand-in row (shown, never counted).
STAND_IN = "stand-in"
#: The words a no-counterpart row's reason starts with.
NO_COUNTERPART = "no counterpart"


# ----------------------------------------------------------------------------- rows
@dataclass
class Row:
    """One published number and our value for it.

    Parameters
    ----------
    quantity : str
        What is compared (short, e.g. ``"beta, disc (um)"``).
    thesis : float
        The published value.
    ours : float or None
        Our computed value; ``None`` when there is none (not reproducible, or
        no counterpart).
    kind : str
        Kind of quantity: the row's tolerance is ``data/tolerances.csv``'s
        row of that kind (keyword only).
    source : str
        Where the thesis states the number (section / table / line).
    reason : str or mapping
        Why the status is what it is.  A mapping ``{status: text}`` lets the
        text follow the computed status; a key ``"*"`` is the fallback.
    unit : str
        Unit of ``thesis`` and ``ours``.
    sig : int
        Significant figures printed for ``thesis`` and ``ours``.
    scale : float or None
        The per-row quantity the kind declares (``scale_by``); required for
        such kinds and refused for the others.
    stand_in : bool
        Our value is a stand-in (e.g. our nearest mode to a thesis mode we
        have no counterpart of): shown, status ``stand-in``, not counted.
    no_counterpart : bool
        The row is about a thesis mode our model has no counterpart of:
        ``differs``, ``ours`` is ``None`` and the reason starts with
        "no counterpart".
    """

    quantity: str
    thesis: float
    ours: float | None
    _: KW_ONLY
    kind: str
    source: str = ""
    reason: str | Mapping[str, str] = ""
    unit: str = ""
    sig: int = 4
    scale: float | None = None
    stand_in: bool = False
    no_counterpart: bool = False

    def __post_init__(self):
        t = tolerance(self.kind)
        if t.scaled and (self.scale is None or not (float(self.scale) >= 0)):
            raise ValueError(f"{self.quantity!r}: kind {self.kind!r} needs scale = {t.scale_by}")
        if not t.scaled and self.scale is not None:
            raise ValueError(f"{self.quantity!r}: kind {self.kind!r} takes no per-row scale")
        if t.display_kind() == "rel" and float(self.thesis) == 0.0:
            raise ValueError(f"relative tolerance needs a non-zero thesis value ({self.quantity!r})")
        self._check_flags()

    def _check_flags(self):
        if self.stand_in and self.no_counterpart:
            raise ValueError(f"{self.quantity!r}: a row is a stand-in or has no counterpart, not both")
        if self.stand_in and is_missing(self.ours):
            raise ValueError(f"{self.quantity!r}: a stand-in row needs our (stand-in) value")
        if self.no_counterpart and not is_missing(self.ours):
            raise ValueError(f"{self.quantity!r}: a no-counterpart row has no value of ours")
        if self.no_counterpart and not self.reason_text.startswith(NO_COUNTERPART):
            raise ValueError(f"{self.quantity!r}: a no-counterpart row's reason starts with {NO_COUNTERPART!r}")

    @property
    def tolerance(self) -> Tolerance:
        """The declared tolerance of this row's kind."""
        return tolerance(self.kind)

    @property
    def tol_kind(self) -> str:
        """'rel' (deviation and tolerance as fractions) or 'abs' (in the unit)."""
        return self.tolerance.display_kind()

    @property
    def tol(self) -> float:
        """The row's tolerance (fraction for 'rel', unit for 'abs'), from its kind."""
        return self.tolerance.value(self.thesis, self.scale)

    @property
    def close_factor(self) -> float:
        """Multiple of the tolerance still ``close`` (declared per kind)."""
        return self.tolerance.close_factor

    @property
    def deviation(self) -> float:
        """Relative deviation (fraction) or absolute deviation (unit); NaN if no value."""
        if is_missing(self.ours):
            return math.nan
        d = float(self.ours) - float(self.thesis)
        return d / abs(float(self.thesis)) if self.tol_kind == "rel" else d

    @property
    def match(self) -> str:
        """The status the deviation alone gives (ignores the stand-in / no-counterpart flags)."""
        return status_of(self.deviation, self.tol, self.close_factor)

    @property
    def status(self) -> str:
        """The row's verdict by the module's rules (``stand-in`` for a stand-in row)."""
        if self.stand_in:
            return STAND_IN
        if self.no_counterpart:
            return "differs"
        return self.match

    @property
    def counted(self) -> bool:
        """Whether the row enters the status counts (stand-ins do not)."""
        return not self.stand_in

    @property
    def reason_text(self) -> str:
        """The reason for the row's status."""
        if not isinstance(self.reason, Mapping):
            return self.reason
        key = "differs" if self.no_counterpart else (STAND_IN if self.stand_in else self.match)
        return self.reason.get(key, self.reason.get("*", ""))


def _value_or_none(x):
    if is_missing(x) or (isinstance(x, (int, float)) and not math.isfinite(float(x))):
        return None
    return round_sig(x)


def row(kind: str, quantity: str, thesis: float, ours, **kw) -> Row:
    """A :class:`Row` of ``kind`` with ``ours`` rounded to 9 significant figures (NaN -> None).

    ``kw`` are the other keywords of :class:`Row` (``source``, ``reason``,
    ``unit``, ``sig``, ``scale``, ``stand_in``, ``no_counterpart``).
    """
    return Row(quantity, float(thesis), _value_or_none(ours), kind=kind, **kw)


# ----------------------------------------------------------------------------- tables
def _fmt(x, sig: int) -> str:
    if is_missing(x):
        return "-"
    if isinstance(x, str):
        return x
    x = float(x)
    if x == 0:
        return "0"
    mag = math.floor(math.log10(abs(x)))
    decimals = max(sig - 1 - mag, 0)
    return f"{round(x, decimals):.{decimals}f}"


def _dev_tol_cells(r: Row) -> tuple[str, str]:
    if r.tol_kind == "rel":
        dev = "-" if is_missing(r.ours) else f"{100 * r.deviation:+.1f} %"
        return dev, f"{100 * r.tol:.3g} %"
    dev = "-" if is_missing(r.ours) else _fmt(r.deviation, r.sig).lstrip()
    if dev != "-" and not dev.startswith("-"):
        dev = "+" + dev
    return dev, _fmt(r.tol, r.sig)


@dataclass
class ComparisonTable:
    """A list of :class:`Row` with deterministic text and DataFrame views."""

    title: str
    rows: list[Row] = field(default_factory=list)

    def frame(self) -> pd.DataFrame:
        """The table as a DataFrame with unrounded numbers."""
        cols = {
            "quantity": "quantity", "unit": "unit", "thesis": "thesis", "ours": "ours",
            "deviation": "deviation", "kind": "kind", "tol_kind": "tol_kind", "tolerance": "tol",
            "status": "status", "match": "match", "stand_in": "stand_in",
            "no_counterpart": "no_counterpart", "source": "source", "reason": "reason_text",
        }
        return pd.DataFrame({c: [getattr(r, a) for r in self.rows] for c, a in cols.items()})

    def statuses(self) -> dict[str, str]:
        """``{quantity: status}`` (stand-in rows as ``stand-in``)."""
        return {r.quantity: r.status for r in self.rows}

    def counts(self) -> dict[str, int]:
        """Number of counted rows per status (all four keys present; stand-ins left out)."""
        out = {s: 0 for s in STATUSES}
        for r in self.rows:
            if r.counted:
                out[r.status] += 1
        return out

    def stand_in_count(self) -> int:
        """Number of stand-in rows (shown, not counted)."""
        return sum(1 for r in self.rows if not r.counted)

    def _cells(self):
        head = ["quantity", "unit", "thesis", "ours", "deviation", "tolerance", "kind", "status", "source"]
        body = []
        for r in self.rows:
            dev, tol = _dev_tol_cells(r)
            body.append([r.quantity, r.unit, _fmt(r.thesis, r.sig), _fmt(r.ours, r.sig), dev, tol, r.kind,
                         r.status, r.source])
        return head, body

    def counts_line(self) -> str:
        """The "status counts" line of the text form (stand-ins named separately)."""
        line = "status counts: " + ", ".join(f"{k} {v}" for k, v in self.counts().items())
        n = self.stand_in_count()
        return line + (f"; stand-in rows shown, not counted: {n}" if n else "")

    def to_text(self, reasons: bool = True) -> str:
        """Fixed-width text with fixed rounding (what the notebooks print)."""
        head, body = self._cells()
        widths = [max(len(str(c)) for c in col) for col in zip(head, *body)]
        line = lambda cells: "  ".join(str(c).ljust(w) for c, w in zip(cells, widths)).rstrip()  # noqa: E731
        out = [self.title + modified_banner(), line(head), line(["-" * w for w in widths])]
        out += [line(b) for b in body]
        if reasons:
            out.append("")
            out += [f"[{i + 1}] {r.quantity}: {r.reason_text}" for i, r in enumerate(self.rows) if r.reason_text]
        out += ["", self.counts_line()]
        return "\n".join(out)

    def text(self, reasons: bool = True) -> str:
        """The deterministic text form (same as :meth:`to_text`; what nbval checks)."""
        return self.to_text(reasons)

    def __str__(self) -> str:
        return self.to_text()

    def _repr_pretty_(self, p, cycle) -> None:
        # IPython's text/plain form of a displayed table: the deterministic text that
        # nbval compares (the book renders the text/html form instead).
        p.text(self.to_text())

    def _repr_html_(self) -> str:
        """The table as HTML for the book (:func:`squeal.validation.table_html.table_html`).

        The rows of :meth:`to_text` in the same order: quantity with its unit (grouped per
        mode / study under a group header), thesis and our values at the row's significant
        figures (claims as ✓ / ✗), deviation and tolerance to the digits the tolerance
        justifies, the status as a labelled badge (class ``sq-status-<word>``), the thesis
        source as a short reference (full source in the tooltip) and the reason, said once
        for consecutive rows that share it.
        """
        return table_html(self.title + modified_banner(), self.rows, self.counts_line(), _fmt, short_source)


_REF = re.compile(
    r"(?P<table>Tables?\s+(?P<tn>[0-9]+\.[0-9]+))"
    r"|(?P<fig>Figs?\.?\s+(?P<fn>[0-9]+\.[0-9]+[a-z]?))"
    r"|(?P<sec>§\s*(?P<sn>[0-9]+(?:\.[0-9]+)*))"
    r"|(?P<eq>eqs?\.?\s+(?P<en>[0-9]+\.[0-9]+))"
    r"|(?P<app>Appendix\s+(?P<an>[IVX]+))")


def short_source(source: str) -> str:
    """A short reference for a thesis source: ``"Table 7.1 lines 2010-2040"`` -> ``"T7.1"``.

    The first table / figure / section / equation / appendix reference found, as
    ``T7.1``, ``Fig 8.4``, ``§7.3.2``, ``eq 6.49``, ``App II``, followed by ``+`` when the
    source names more than that; sources without such a reference are returned cut to
    16 characters.

    Examples
    --------
    >>> short_source("Table 7.1; §7.3.1 line 2300")
    'T7.1+'
    >>> short_source("§7.3.2")
    '§7.3.2'
    """
    source = (source or "").strip()
    m = _REF.search(source)
    if m is None:
        return source if len(source) <= 16 else source[:15] + "\u2026"
    if m["table"]:
        ref = "T" + m["tn"]
    elif m["fig"]:
        ref = "Fig " + m["fn"]
    elif m["sec"]:
        ref = "§" + m["sn"]
    elif m["eq"]:
        ref = "eq " + m["en"]
    else:
        ref = "App " + m["an"]
    rest = (source[:m.start()] + source[m.end():]).strip(" ;,.")
    return ref + ("+" if rest else "")


def compare(title: str, rows: Iterable[Row | Mapping]) -> ComparisonTable:
    """Build a :class:`ComparisonTable` from rows or keyword mappings."""
    built = [r if isinstance(r, Row) else Row(**r) for r in rows]
    return ComparisonTable(title, built)


def declared_deviations(chapter: str | None = None) -> pd.DataFrame:
    """The single table of intentional departures from the thesis.

    Read from ``data/declared_deviations.csv``; ``chapter`` (e.g. ``"6"``)
    filters to one chapter.  A fresh table each call (the caller may modify it).

    Parameters
    ----------
    chapter : str or int, optional
        A chapter (compared as text with the table's ``chapter`` column); all chapters if omitted.

    Returns
    -------
    pandas.DataFrame
        One row per declared deviation: ``id, chapter, item, thesis, replication, reason, effect,
        provenance``; index 0..n-1.

    Raises
    ------
    FileNotFoundError, squeal.io.data.ModifiedDataError, squeal.io.data.MalformedTableError
        As :func:`squeal.io.data.load_table` for ``data/declared_deviations.csv``.

    Examples
    --------
    >>> declared_deviations("4")["id"].iloc[0]
    'deck-node-838'
    """
    df = load_table("declared_deviations")
    if chapter is not None:
        df = df[df["chapter"].astype(str) == str(chapter)]
    return df.reset_index(drop=True)
