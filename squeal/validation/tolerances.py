"""The declared tolerance table (``data/tolerances.csv``) and the status rule.

One row per *kind* of compared quantity: ``tol_kind`` (rel / abs), ``tol``,
``floor``, ``close_factor``, an optional per-row ``scale_by`` / ``scale_op``,
``unit`` and ``why``; set before comparing and shared by every chapter
(:mod:`squeal.validation.table` builds the rows on it).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache
from typing import Mapping

from squeal.io.data import load_table

__all__ = ["STATUSES", "Tolerance", "tolerances", "tolerance", "status_of", "round_sig", "is_missing",
           "clear_caches"]

#: The four statuses that are counted, in order from best to worst.
STATUSES = ("reproduced", "close", "differs", "not reproducible")
_SCALE_OPS = ("*", "+")


def is_missing(x) -> bool:
    """Whether ``x`` stands for "no value": ``None`` or a float NaN (as pandas reads an empty cell).

    Parameters
    ----------
    x : object
        A value of a comparison row or a table cell.

    Returns
    -------
    bool

    Examples
    --------
    >>> is_missing(None), is_missing(float("nan")), is_missing(0.0), is_missing("")
    (True, True, False, False)
    """
    return x is None or (isinstance(x, float) and math.isnan(x))


def round_sig(x, digits: int = 9) -> float:
    """Round ``x`` to ``digits`` significant figures (0 and non-finite values unchanged).

    The chapter tables round computed values before comparing and printing, so
    the printed tables stay identical across platforms and BLAS builds.
    """
    x = float(x)
    if x == 0 or not math.isfinite(x):
        return x
    return round(x, digits - 1 - math.floor(math.log10(abs(x))))


@dataclass(frozen=True)
class Tolerance:
    """One row of ``data/tolerances.csv``: the tolerance of one kind of quantity.

    Parameters
    ----------
    kind : str
        Name of the kind (what a :class:`Row` refers to).
    tol_kind : {'rel', 'abs'}
        Relative (``tol`` a fraction of the thesis value) or absolute (``tol``
        in the quantity's unit).
    tol : float
        The declared tolerance (before any per-row scale).
    floor : float
        For relative kinds, the smallest absolute tolerance (quantity's unit);
        0 for none.
    close_factor : float
        Multiple of the tolerance still counted as ``close``.
    scale_by : str
        What a row of this kind supplies as ``scale`` ("" for nothing).
    scale_op : {'', '*', '+'}
        How the scale enters: ``tol * scale`` or ``tol + scale``.
    unit : str
        Unit of ``tol``.
    why : str
        Why this tolerance (set before comparing).
    """

    kind: str
    tol_kind: str
    tol: float
    floor: float
    close_factor: float
    scale_by: str
    scale_op: str
    unit: str
    why: str

    def __post_init__(self):
        if self.tol_kind not in ("rel", "abs"):
            raise ValueError(f"tolerance kind {self.kind!r}: tol_kind must be 'rel' or 'abs', got {self.tol_kind!r}")
        if not (self.tol >= 0 and self.floor >= 0 and self.close_factor >= 1):
            raise ValueError(f"tolerance kind {self.kind!r}: need tol >= 0, floor >= 0, close_factor >= 1")
        if bool(self.scale_by) != (self.scale_op in _SCALE_OPS):
            raise ValueError(f"tolerance kind {self.kind!r}: scale_by and scale_op ('*' or '+') go together")

    @property
    def scaled(self) -> bool:
        """Whether a row of this kind must supply a ``scale``."""
        return bool(self.scale_by)

    def display_kind(self) -> str:
        """'abs' for kinds compared in absolute terms (absolute, or relative with a floor), else 'rel'."""
        return "abs" if self.tol_kind == "abs" or self.floor > 0 else "rel"

    def value(self, thesis: float, scale: float | None = None) -> float:
        """The tolerance of one row: a fraction (``display_kind`` 'rel') or in the unit ('abs')."""
        t = self.tol
        if self.scale_op == "*":
            t = t * scale
        elif self.scale_op == "+":
            t = t + scale
        if self.tol_kind == "rel" and self.floor > 0:
            t = max(self.floor, t * abs(float(thesis)))
        return round_sig(t)


def _text(x) -> str:
    return "" if is_missing(x) else str(x).strip()


def _tolerance_of(rec: Mapping) -> Tolerance:
    return Tolerance(kind=_text(rec["kind"]), tol_kind=_text(rec["tol_kind"]), tol=float(rec["tol"]),
                     floor=0.0 if is_missing(rec["floor"]) else float(rec["floor"]),
                     close_factor=float(rec["close_factor"]), scale_by=_text(rec["scale_by"]),
                     scale_op=_text(rec["scale_op"]), unit=_text(rec["unit"]), why=_text(rec["why"]))


@lru_cache(maxsize=1)
def _tolerance_table() -> dict:
    df = load_table("tolerances")
    if not df["kind"].is_unique:
        raise ValueError("data/tolerances.csv: kinds must be unique")
    return {t.kind: t for t in (_tolerance_of(r) for r in df.to_dict("records"))}


def clear_caches() -> None:
    """Forget the tolerance table read from ``data/tolerances.csv`` (it is read again on next use).

    Examples
    --------
    >>> clear_caches()
    >>> tolerance("freq_component").tol
    0.03
    """
    _tolerance_table.cache_clear()


def tolerances() -> dict[str, Tolerance]:
    """``{kind: Tolerance}`` from ``data/tolerances.csv`` (read once, on first use)."""
    return dict(_tolerance_table())


def tolerance(kind: str) -> Tolerance:
    """The declared :class:`Tolerance` of ``kind``; ``KeyError`` naming the known kinds if unknown."""
    table = _tolerance_table()
    if kind not in table:
        raise KeyError(f"unknown tolerance kind {kind!r}: data/tolerances.csv declares {', '.join(sorted(table))}")
    return table[kind]


def status_of(deviation: float, tol: float, close_factor: float = 3.0) -> str:
    """Status for a deviation (NaN means no value) against a tolerance."""
    if is_missing(deviation):
        return "not reproducible"
    a = abs(deviation)
    # A tiny slack absorbs the rounding of values that sit exactly on the limit.
    if a <= tol * (1 + 1e-9):
        return "reproduced"
    if a <= close_factor * tol * (1 + 1e-9):
        return "close"
    return "differs"


