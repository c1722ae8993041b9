r"""Trends between two computed values, judged against the declared tolerance.

Also the one statement of the §9.1 (v) support-stiffness claim that every page uses.

A difference inside the tolerance of the compared kind (``data/tolerances.csv``) is no
evidence of a trend either way: :func:`trend` says ``'within tolerance'`` then, and the
pages say so in words (:func:`support_statement`).
"""

from __future__ import annotations

import math

from squeal.validation.tolerances import tolerance

__all__ = ["TRENDS", "trend", "support_statement"]

#: The words of :func:`trend`.
TRENDS = ("lower", "higher", "within tolerance")


def trend(before: float, after: float, kind: str = "real_part") -> str:
    """``'lower'`` / ``'higher'`` if ``after`` differs from ``before`` by more than the tolerance.

    The tolerance is that of ``kind`` at ``before`` (relative kinds: ``tol *
    |before|``, at least the kind's floor); otherwise ``'within tolerance'``.

    Examples
    --------
    >>> trend(114.0, 85.0), trend(99.0, 93.5), trend(60.0, 90.0)
    ('lower', 'within tolerance', 'higher')
    """
    before, after = float(before), float(after)
    if not (math.isfinite(before) and math.isfinite(after)):
        raise ValueError(f"before and after must be finite, got {before!r}, {after!r}")
    t = tolerance(kind)
    tol = max(t.tol * abs(before), t.floor) if t.tol_kind == "rel" else t.tol
    if abs(after - before) <= tol:
        return "within tolerance"
    return "lower" if after < before else "higher"


def support_statement(max_24: float, max_240: float, model: str) -> str:
    """The §9.1 (v) claim on one model, in one sentence (the same words on every page).

    ``max_24``, ``max_240``: the largest sigma/2pi (1/s) over the K_c sweep at
    K_s = 24 and 240 MN/m; ``model``: which model and pairing rule they come from.
    """
    w = trend(max_24, max_240)
    pct = f"{100 * tolerance('real_part').tol:.0f} %"
    head = f"On {model}, the largest growth rate is {max_24:.1f} 1/s at K_s = 24 MN/m and {max_240:.1f} 1/s at 240 MN/m"
    if w == "lower":
        return f"{head}: the stiffer support lowers it, as §9.1 (v) says."
    if w == "higher":
        return f"{head}: the stiffer support raises it, against §9.1 (v)."
    return (f"{head}: the difference is within the {pct} real-part tolerance, so it is no evidence "
            "of a trend either way.")
