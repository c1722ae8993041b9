"""The row makers of the Chapter 5 comparison tables (``data/ch5_published.csv``).
"""

from __future__ import annotations

from squeal.io.data import read_csv
from squeal.validation.table import Row, row
from squeal.validation.tolerances import round_sig

__all__ = ["published_row", "count_row", "claim_row", "printed_half_units"]


_YES = "yes=1"


# --------------------------------------------------------------------------- rows
_sig = round_sig


def published_row(quantity, thesis, ours, kind, source, reason, unit, sig=4, scale=None) -> Row:
    return row(kind, quantity, thesis, ours, source=source, reason=reason, unit=unit, sig=sig,
               scale=None if scale is None else _sig(scale))


def count_row(quantity, thesis, ours, source, reason) -> Row:
    return published_row(quantity, thesis, ours, "count", source, reason, "nodes", sig=2)


def claim_row(quantity, holds: bool, source, reason) -> Row:
    return Row(quantity, 1.0, 1.0 if holds else 0.0, kind="claim", source=source, reason=reason, unit=_YES, sig=1)


def printed_half_units(side: str) -> float:
    raw = read_csv("pad_nodal_forces", dtype=str)
    v = raw.loc[raw["side"] == side, "force_n"].str.strip()
    out = 0.0
    for t in v:
        if float(t) == 0:
            continue
        mant = t.lower().split("e")[0]
        dec = len(mant.split(".")[1]) if "." in mant else 0
        out += 0.5 * 10.0 ** (-dec)
    return out
