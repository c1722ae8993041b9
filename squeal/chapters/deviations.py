"""The Declared deviations page: the declared departures, grouped by chapter and kind.

``data/declared_deviations.csv`` (:func:`squeal.validation.table.declared_deviations`)
holds one row per intentional departure from the thesis.  The page shows them per
chapter (a section each) and, inside a chapter, per kind of departure, told by the
id's prefix (:data:`KINDS`): a reading of the thesis's input decks (``deck-``), an
element formulation (``fe-``), or the chapter's own method or data (``chN-``).
"""

from __future__ import annotations

import html

import pandas as pd

from squeal.validation.table import declared_deviations

__all__ = ["KINDS", "kind_of", "grouped", "chapter_html"]

#: Id prefix -> kind of departure, in the order the page shows them ("ch" = the chapter's own).
KINDS = {
    "deck": "Readings of the thesis's input decks (Appendix II)",
    "fe": "Element formulations",
    "ch": "The chapter's method and data",
}
_FIELDS = (("thesis", "Thesis"), ("replication", "Here"), ("reason", "Why"), ("effect", "Effect"),
           ("provenance", "Source"))


def kind_of(dev_id: str) -> str:
    """The kind of a declared deviation from its id: a key of :data:`KINDS`.

    Examples
    --------
    >>> kind_of("deck-node-838"), kind_of("fe-shell-formulation"), kind_of("ch7-slots")
    ('deck', 'fe', 'ch')
    """
    head = str(dev_id).split("-", 1)[0]
    if head in ("deck", "fe"):
        return head
    if head.startswith("ch") and head[2:].isdigit():
        return "ch"
    raise ValueError(f"declared deviation id {dev_id!r}: must start with 'deck-', 'fe-' or 'chN-'")


def grouped(table: pd.DataFrame | None = None) -> dict[int, dict[str, pd.DataFrame]]:
    """``{chapter: {kind: rows}}`` in chapter order and :data:`KINDS` order, rows in file order.

    Examples
    --------
    >>> g = grouped()
    >>> sorted(g), list(g[4])
    ([4, 5, 6, 7, 8], ['deck', 'fe', 'ch'])
    """
    dev = declared_deviations() if table is None else table
    kinds = dev["id"].map(kind_of)
    out: dict[int, dict[str, pd.DataFrame]] = {}
    for chapter in sorted(dev["chapter"].astype(int).unique()):
        in_ch = dev["chapter"].astype(int) == chapter
        out[int(chapter)] = {k: dev[in_ch & (kinds == k)].reset_index(drop=True)
                             for k in KINDS if (in_ch & (kinds == k)).any()}
    return out


def _text(x) -> str:
    return "" if x is None or (isinstance(x, float) and x != x) else str(x).strip()


def chapter_html(chapter: int, table: pd.DataFrame | None = None) -> str:
    """One chapter's declared deviations as HTML: a subheading per kind, one entry per deviation.

    Each entry names the item and its id, then what the thesis has, what the replication
    does, why, the measured effect and the thesis source (a field without text is left out).

    Raises
    ------
    ValueError
        If ``chapter`` has no declared deviation.
    """
    groups = grouped(table)
    if chapter not in groups:
        raise ValueError(f"chapter must be one of {sorted(groups)}, got {chapter!r}")
    e = html.escape
    out = ['<div class="sq-deviations">']
    for kind, rows in groups[chapter].items():
        out.append(f'<p class="sq-subhead">{e(KINDS[kind])} ({len(rows)})</p><dl class="sq-deviation-list">')
        for rec in rows.to_dict("records"):
            out.append(f'<dt id="dev-{e(rec["id"])}">{e(_text(rec["item"]))} <code>{e(rec["id"])}</code></dt><dd>')
            for col, label in _FIELDS:
                text = _text(rec.get(col))
                if text:
                    out.append(f'<p><span class="sq-field">{label}:</span> {e(text)}</p>')
            out.append("</dd>")
        out.append("</dl>")
    out.append("</div>")
    return "".join(out)
