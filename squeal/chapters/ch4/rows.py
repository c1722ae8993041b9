"""The row makers and published values of the Chapter 4 comparison tables (``data/ch4_published.csv``).
"""

from __future__ import annotations

from functools import partial

import numpy as np
import pandas as pd

from squeal.validation.published import published, published_value
from squeal.validation.table import NO_COUNTERPART, Row, row
from squeal.validation.tolerances import round_sig

__all__ = ["ANGLES_DEG", "REFINEMENTS", "ORDERS", "BAND_HZ", "published4", "published_group",
           "published_row", "claim_row", "paired_rows", "experiment_key",
           "experimental_frequencies", "base_label"]


#: angular definitions of the Fig 4.3 study (degrees per segment)
ANGLES_DEG = (20, 15, 12, 10, 8, 6)


#: refinement factors q of the converged-mesh study: q x 60 segments, each deck ring split in q
REFINEMENTS = (1, 2, 4)


#: diametral orders of Fig 4.7 / Table 4.2
ORDERS = (2, 3, 4, 5, 6, 7, 8)

BAND_HZ = (1000.0, 14000.0)

_YES = "yes=1"


# --------------------------------------------------------------------------- data
published4 = partial(published_value, 4)


def published_group(group: str) -> pd.DataFrame:
    p = published(4)
    return p[p["group"] == group]


_sig = round_sig


def published_row(quantity, thesis, ours, kind, source, reason, unit, sig=4, scale=None, **flags) -> Row:
    return row(kind, quantity, thesis, ours, source=source, reason=reason, unit=unit, sig=sig,
               scale=None if scale is None else _sig(scale), **flags)


def claim_row(quantity, holds: bool, source, reason) -> Row:
    return Row(quantity, 1.0, 1.0 if holds else 0.0, kind="claim", source=source, reason=reason, unit=_YES, sig=1)


def _has_counterpart(thesis_label, *ours_labels) -> bool:
    """Our partner(s) of a thesis pad mode carry its label (suffix a/b dropped)."""
    return all(o is not None and base_label(thesis_label) == o for o in ours_labels)


def paired_rows(quantity, thesis_label, ours_labels, thesis, ours, kind, source, reason, unit, sig=4,
                 scale=None) -> list[Row]:
    """The row of a paired pad mode, or, without a counterpart, a no-counterpart and a stand-in row.

    ``ours_labels``: our partner's label(s) the value is made of (full and/or
    Guyan).  ``quantity`` gets the suffix ``(ours X)``, ``(no counterpart)`` or
    ``(stand-in: ours X)``.
    """
    labs = tuple(ours_labels)
    ours_txt = "/".join(dict.fromkeys(str(o) for o in labs))
    if _has_counterpart(thesis_label, *labs):
        return [published_row(f"{quantity} (ours {ours_txt})", thesis, ours, kind, source, reason, unit, sig, scale)]
    why = (f"{NO_COUNTERPART}: no mode of ours of the thesis's type ({base_label(thesis_label)}) is paired "
           f"with it; the pairing rule gives our {ours_txt}, by our label rule another type of mode")
    out = [published_row(f"{quantity} (no counterpart)", thesis, None, kind, source, why, unit, sig, scale,
                no_counterpart=True)]
    if all(o is not None for o in labs) and ours is not None and np.isfinite(ours):
        out.append(published_row(f"{quantity} (stand-in: ours {ours_txt})", thesis, ours, kind, source, reason, unit, sig,
                        scale, stand_in=True))
    return out


def experiment_key(n):
    return f"disc_exp_{n}d"


def experimental_frequencies() -> pd.Series:
    """The thesis's experimental free-disc frequencies (Hz) by diametral order (``'2D'`` ... ``'8D'``; Fig 4.3).

    Returns
    -------
    Series
        From ``data/ch4_published.csv`` (ids ``disc_exp_<n>d``), indexed by order label.
    """
    p = published(4)
    return pd.Series({f"{n}D": float(p.loc[experiment_key(n), "value"]) for n in ORDERS})


def base_label(lab: str) -> str:
    """A thesis pad-mode label without its doublet suffix (``'3Ba'`` -> ``'3B'``), the type pairing compares.

    Examples
    --------
    >>> base_label("3Ba"), base_label("3B"), base_label("Ta")
    ('3B', '3B', 'Ta')
    """
    return lab[:-1] if len(lab) > 2 and lab[-1] in "ab" else lab
