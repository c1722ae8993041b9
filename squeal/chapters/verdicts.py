r"""The verdict box that opens each chapter page: its thesis claims, each with its verdict and a link.

A chapter page (4 to 8) opens with a short box, five to nine lines, that states its result
before the argument (the "Overview" of a QuantEcon lecture).  Nothing in it is typed: each
line is generated from the same claims, rows and functions as the Conclusions page.

* A **claim line** for each claim of :data:`squeal.chapters.conclusions.CONCLUSIONS` whose
  evidence page is this chapter (:func:`chapter_claims`); its text is
  :func:`squeal.chapters.conclusions.verdict_line` -- letter for letter the line of the
  Conclusions page (one statement per claim across the book).
* When a chapter has fewer than :data:`MIN_LINES` claims (Chapters 4 and 6), a **table
  line** for each of its comparison tables that no claim already rests on
  (:data:`TABLE_SECTIONS`): the table's title and the verdict of all its counted rows by
  the same rule (:func:`squeal.chapters.conclusions.verdict`), with the status counts.

Each line links to the section of the page that shows it
(:func:`squeal.chapters.conclusions.section_anchor` of its heading) and, where the section
has one, to its figure (:data:`FIGURES`).  :class:`VerdictBox` renders as HTML in the book
and prints a deterministic text form (what nbval compares).

Only the tables the box needs are computed (:func:`needed_tables`, :func:`box_tables`); the
table functions of the chapters are backed by in-process caches, so the page's later cells
reuse the studies.  Mesh marks (Chapter 7 and 8 claims resting on a Table 7.1 family) need
the Convergence page's mesh verdicts (:func:`squeal.chapters.conclusions.default_mesh`,
about a minute); :func:`needs_mesh` says whether a chapter's lines carry one, so the pages
whose lines cannot (Chapters 4-6) do not compute them.
"""

from __future__ import annotations

import dataclasses
import html

from squeal.chapters import conclusions as cc
from squeal.chapters.ch4 import tables as ch4_tables
from squeal.chapters.ch5 import tables as ch5_tables
from squeal.chapters.ch6 import tables as ch6_tables
from squeal.chapters.ch7 import tables as ch7_tables
from squeal.chapters.ch8 import tables as ch8_tables
from squeal.chapters.scorecard import CHAPTERS

__all__ = ["PAGES", "MIN_LINES", "FIGURES", "TABLE_SECTIONS", "BADGE_COLOURS", "BoxLine", "VerdictBox",
           "chapter_claims", "needed_tables", "needs_mesh", "box_tables", "box_lines", "verdict_box"]

#: Chapter -> its page (the ``page`` of its claims).
PAGES = {4: "ch4_modal", 5: "ch5_contact", 6: "ch6_contact_stiffness", 7: "ch7_stability", 8: "ch8_parametric"}
#: A chapter with fewer claims than this adds a line per comparison table no claim rests on.
MIN_LINES = 5

def _h(ref: str) -> str:
    return cc.claim(ref).heading


_H4 = {"fe": "2 The disc on the thesis mesh (§4.3.2, Fig 4.7)",
       "angular": "3 Angular definition and mesh convergence (§4.3.1, Fig 4.3)",
       "pad": "6 The pad against the thesis (§4.4.2, §4.6) and the experiment (Table 4.3, Fig 4.13)",
       "sizes": "7 Problem sizes and timings (Table 4.1)"}
_H6 = {"inputs": "2 Inputs (Tables 6.1–6.3)", "t62": "3 Table 6.2 and the bandwidth discrepancy",
       "t64": "5 Table 6.4: three pad surfaces", "nodal": "7 Total force and the nodal example (§6.4.5, eq 3.3)"}

#: Section heading -> (figure name, its label): the figure a line links to beside its section.
FIGURES = {
    _h("§9.1 (ii), first"): ("fig-ch4-disc-exp", "Fig 4.6"), _H4["fe"]: ("fig-ch4-disc-modes", "Fig 4.7"),
    _H4["angular"]: ("fig-ch4-angular", "Fig 4.3"), _H4["pad"]: ("fig-ch4-pad-exp", "Fig 4.13"),
    _h("§9.1 (ii), second b"): ("fig-ch5-bars", "Figs 5.5–5.6"), _h("§9.1 (ii), second a"): ("fig-ch5-fig58", "Fig 5.8"),
    _h("§9.1 (ii), second c"): ("fig-ch5-abutments", "Fig 5.9"), _h("§9.1 (ii), second d"): ("fig-ch5-fig511", "Fig 5.11"),
    _H6["t62"]: ("fig-ch6-omega", "Fig 6.B"),
    _h("§9.1 (iii) a"): ("fig-ch6-fig612", "Fig 6.12"), _h("§9.1 (iii) b"): ("fig-ch6-sensitivity", "Figs 6.13–6.15"),
    _h("§9.1 (vi)"): ("fig-ch7-splane", "Figs 7.5–7.6"), _h("§9.1 (iv)"): ("fig-ch7-locus-24", "Fig 7.7"),
    _h("§9.1 (v)"): ("fig-ch7-locus-ks240", "Fig 7.9"), _h("§9.1 (vii)"): ("fig-ch7-shapes", "Fig 7.B"),
    _h("§9.1 (viii)"): ("fig-ch7-phase", "Fig 7.16"),
    _h("§9.1 (ix)"): ("fig-ch8-mu", "Figs 8.1–8.4"), _h("§9.1 (xi)"): ("fig-ch8-abutment", "Fig 8.5"),
    _h("§9.1 (x)"): ("fig-ch8-distribution", "Fig 8.B"), _h("§9.1 (xii)"): ("fig-ch8-rigid-pads", "Fig 8.9"),
    _h("§9.1 (xiii)"): ("fig-ch8-material", "Figs 8.10–8.12"), _h("§9.1 (xiv) b"): ("fig-ch8-rotation", "Fig 8.18"),
}

#: Chapter -> {table name: section heading}: where each comparison table is shown (chapters
#: whose claims are fewer than :data:`MIN_LINES`).
TABLE_SECTIONS = {
    4: {"disc_fe": _H4["fe"], "angular": _H4["angular"], "convergence": _H4["angular"],
        "disc_experiment": _h("§9.1 (ii), first"), "pad_fe": _H4["pad"], "pad_reduction": _H4["pad"],
        "pad_experiment": _H4["pad"], "sizes": _H4["sizes"]},
    6: {"inputs": _H6["inputs"], "table_6_2": _H6["t62"], "load_stiffness": _h("§9.1 (iii) a"),
        "table_6_4": _H6["t64"], "sensitivity": _h("§9.1 (iii) b"), "nodal": _H6["nodal"]},
}

#: Badge colour of each verdict (those of the Conclusions page).
BADGE_COLOURS = {"holds": "#1b7837", "holds approximately": "#5aae61", "partly": "#b35806",
                 "does not hold": "#b2182b", "not tested": "#555555"}

# Table name -> builder, per chapter (the names of ``all_tables``; Chapter 8's take ``res``).
_BUILDERS = {
    4: {"disc_fe": ch4_tables.disc_fe_table, "angular": ch4_tables.angular_table,
        "convergence": ch4_tables.convergence_table, "disc_experiment": ch4_tables.disc_experiment_table,
        "pad_fe": lambda: ch4_tables.pad_fe_table("guyan"), "pad_reduction": ch4_tables.pad_reduction_table,
        "pad_experiment": ch4_tables.pad_experiment_table, "sizes": ch4_tables.sizes_table},
    5: {"friction": ch5_tables.friction_table, "nodewise": ch5_tables.nodewise_table,
        "pressure": ch5_tables.pressure_table, "abutment": ch5_tables.abutment_table,
        "modulus": ch5_tables.modulus_table},
    6: {"inputs": ch6_tables.inputs_table, "table_6_2": ch6_tables.table_6_2,
        "load_stiffness": ch6_tables.load_stiffness_table, "table_6_4": ch6_tables.table_6_4,
        "sensitivity": ch6_tables.sensitivity_table, "nodal": ch6_tables.nodal_example},
    7: {"setup": ch7_tables.setup_table, "splane": ch7_tables.splane_table, "table_7_1": ch7_tables.table_7_1,
        "support": ch7_tables.support_table, "shapes": ch7_tables.shapes_table,
        "phase": ch7_tables.phase_table},
    8: {"setup": ch8_tables.setup_table, "mu": ch8_tables.mu_table, "abutment": ch8_tables.abutment_table,
        "distribution": ch8_tables.distribution_table, "rigid_pads": ch8_tables.rigid_pads_table,
        "material": ch8_tables.material_table, "rotation": ch8_tables.rotation_table},
}
_NO_RES = {(8, "free_disc"): ch8_tables.free_disc_table, (8, "slots"): ch8_tables.slots_table,
           (8, "slots_variant"): ch8_tables.slots_variant_table}


def _check_chapter(chapter) -> int:
    if isinstance(chapter, bool) or not isinstance(chapter, int):
        raise TypeError(f"chapter must be an int (one of {sorted(PAGES)}), got {chapter!r}")
    if chapter not in PAGES:
        raise ValueError(f"chapter must be one of {sorted(PAGES)}, got {chapter!r}")
    return chapter


def chapter_claims(chapter: int) -> tuple:
    """The claims whose evidence page is this chapter's, in the thesis's order.

    Examples
    --------
    >>> [c.ref for c in chapter_claims(6)]
    ['§9.1 (iii) a; abstract', '§9.1 (iii) b']
    """
    page = PAGES[_check_chapter(chapter)]
    return tuple(c for c in cc.CONCLUSIONS if c.page == page)


def _evidence_tables(claims) -> set:
    out = set()
    for c in claims:
        for e in c.evidence:
            if isinstance(e, cc.Relation):
                out |= {e.a[:2], e.b[:2]}
            else:
                out.add((e.chapter, e.table))
    return out


def _table_line_names(chapter: int) -> tuple:
    claims = chapter_claims(chapter)
    if len(claims) >= MIN_LINES:
        return ()
    used = {t for ch, t in _evidence_tables(claims) if ch == chapter}
    return tuple(t for t in TABLE_SECTIONS[chapter] if t not in used)


def needed_tables(chapter: int) -> tuple:
    """``(chapter, table)`` of every table the box of this chapter reads, sorted.

    Examples
    --------
    >>> needed_tables(5)
    ((5, 'abutment'), (5, 'friction'), (5, 'modulus'), (5, 'pressure'))
    """
    names = _evidence_tables(chapter_claims(chapter)) | {(chapter, t) for t in _table_line_names(chapter)}
    return tuple(sorted(names))


def needs_mesh(chapter: int, tables: dict) -> bool:
    """Whether a line of this chapter can carry a mesh mark: a supporting core row rests on a Table 7.1 family.

    ``tables`` as for :func:`box_lines`.  Only then do the lines need the mesh verdicts
    (:func:`squeal.chapters.conclusions.default_mesh`) to be those of the Conclusions page.
    """
    for c in chapter_claims(chapter):
        ev = cc.evidence_rows(c, tables)
        if ((ev["role"] == "core") & ev["status"].isin(("reproduced", "close")) & (ev["family"] != "")).any():
            return True
    return False


def box_tables(chapter: int, res=None) -> dict:
    """``{chapter: {name: ComparisonTable}}`` of :func:`needed_tables` only.

    ``res``: Chapter 8's case results (:func:`squeal.chapters.ch8.studies.run_cases`); the
    Chapter 8 tables are built from them (``None``: run in this process, minutes).
    """
    out = {}
    for ch, name in needed_tables(chapter):
        if (ch, name) in _NO_RES:
            t = _NO_RES[ch, name]()
        elif ch == 8:
            t = _BUILDERS[ch][name](ch8_tables.results(res))
        else:
            t = _BUILDERS[ch][name]()
        out.setdefault(ch, {})[name] = t
    return out


@dataclasses.dataclass(frozen=True)
class BoxLine:
    """One line of a verdict box.

    ``kind`` is ``'claim'`` or ``'table'``; ``label`` the claim's ref or the table's title;
    ``text`` the deterministic line (for a claim, :func:`squeal.chapters.conclusions.verdict_line`).
    """

    kind: str
    label: str
    statement: str
    verdict: str
    text: str
    heading: str
    anchor: str
    figure: str = ""
    figure_label: str = ""


def _table_line(chapter, name, table) -> BoxLine:
    statuses = [r.status for r in table.rows if r.counted]
    counts = {s: statuses.count(s) for s in ("reproduced", "close", "differs", "not reproducible")}
    v = cc.verdict(statuses)
    text = (f"{table.title}: {v} -- {counts['reproduced']} reproduced, {counts['close']} close, "
            f"{counts['differs']} differ of {len(statuses) - counts['not reproducible']}")
    if counts["not reproducible"]:
        text += f"; {counts['not reproducible']} not reproducible"
    heading = TABLE_SECTIONS[chapter][name]
    fig, label = FIGURES.get(heading, ("", ""))
    return BoxLine("table", table.title, "every published number of the table", v, text, heading,
                   cc.section_anchor(heading), fig, label)


def box_lines(chapter: int, tables: dict, mesh: dict | None = None) -> list:
    """The lines of the chapter's box: its claims, then (if fewer than :data:`MIN_LINES`) its other tables.

    Parameters
    ----------
    chapter : int
        4 to 8.
    tables : dict
        ``{chapter: {name: ComparisonTable}}`` holding at least :func:`needed_tables`.
    mesh : dict, optional
        ``{letter: (verdict, finest)}`` (:func:`squeal.chapters.conclusions.default_mesh`);
        ``None`` or ``{}``: no mesh marks (then a Chapter 7 or 8 line may differ from the
        Conclusions page's, see :func:`needs_mesh`).
    """
    out = []
    for c in chapter_claims(chapter):
        a = cc.assess(c, tables, mesh)
        fig, label = FIGURES.get(c.heading, ("", ""))
        out.append(BoxLine("claim", c.ref, c.claim, a["verdict"], cc.verdict_line(c, tables, mesh), c.heading,
                           a["anchor"], fig, label))
    for name in _table_line_names(chapter):
        try:
            table = tables[chapter][name]
        except KeyError:
            raise ValueError(f"tables: chapter {chapter} table {name!r} missing (see needed_tables)") from None
        out.append(_table_line(chapter, name, table))
    return out


@dataclasses.dataclass(frozen=True)
class VerdictBox:
    """A chapter's verdict box: HTML in the book (``_repr_html_``), its lines as text otherwise."""

    chapter: int
    lines: tuple

    def text(self) -> str:
        """The deterministic text form: a head line, then one line per claim or table."""
        counts = {}
        for ln in self.lines:
            counts[ln.verdict] = counts.get(ln.verdict, 0) + 1
        head = (f"Chapter {self.chapter} ({CHAPTERS[self.chapter][0]}): " +
                ", ".join(f"{n} {v}" for v, n in sorted(counts.items(), key=lambda kv: cc.VERDICTS.index(kv[0]))))
        return "\n".join([head, *(ln.text for ln in self.lines)])

    def _summary_parts(self, link: bool) -> list:
        parts = []
        for ln in self.lines:
            where = (f"Section {ln.heading.split(' ', 1)[0]}" if ln.heading[:1].isdigit() else ln.heading)
            if link:
                where = f'<a href="#{ln.anchor}">{html.escape(where)}</a>'
                verdict = f"<em>{html.escape(ln.verdict)}</em>"
                label = html.escape(ln.label)
            else:
                verdict, label = ln.verdict, ln.label
            kind = "claim" if ln.kind == "claim" else "" if ln.label.startswith("Table") else "table"
            parts.append(f"{kind} {label} {verdict} ({where})".lstrip())
        return parts

    def summary(self) -> str:
        """The box as one sentence of prose, for the end of a page (each line's verdict and section)."""
        return (f"In short, the verdicts of Chapter {self.chapter} (the box at the top of the page, the lines "
                "of the Conclusions page): " + "; ".join(self._summary_parts(False)) + ".")

    def summary_html(self) -> str:
        """:meth:`summary` as an HTML paragraph whose sections are links."""
        return ("<p>In short, the verdicts of this chapter (the box at the top of the page, the lines of the "
                '<a href="conclusions.html">Conclusions</a> page): ' + "; ".join(self._summary_parts(True)) + ".</p>")

    def __repr__(self) -> str:
        return self.text()

    def _repr_html_(self) -> str:
        items = []
        for ln in self.lines:
            badge = (f'<span class="squeal-verdict-badge" style="color:#fff;background:{BADGE_COLOURS[ln.verdict]};'
                     'padding:0.1em 0.45em;border-radius:0.3em;white-space:nowrap">'
                     f"{html.escape(ln.verdict)}</span>")
            what = (f"<strong>{html.escape(ln.label)}</strong> {html.escape(ln.statement)}" if ln.kind == "claim"
                    else f"<strong>{html.escape(ln.label)}</strong>")
            detail = ln.text.split(" -- ", 1)[1] if " -- " in ln.text else ""
            detail, _, differing = detail.partition("; differs: ")
            mesh = ln.text.split(" -- ", 1)[0].partition(" [")[2].rstrip("]")
            links = f'<a href="#{ln.anchor}">§&nbsp;{html.escape(ln.heading.split(" ", 1)[0])}</a>'
            if ln.figure:
                links += f', <a href="#{ln.figure}">{html.escape(ln.figure_label)}</a>'
            items.append(f"<li>{badge} {what} <span class=\"squeal-verdict-links\">({links})</span>"
                         + (f"<br><small>{html.escape(mesh)}</small>" if mesh else "")
                         + f'<br><small class="squeal-verdict-detail">{html.escape(detail)}</small>'
                         + (f"<details><summary><small>differing core rows</small></summary><small>"
                            f"{html.escape(differing)}</small></details>" if differing else "") + "</li>")
        return ('<div class="admonition squeal-verdicts" data-chapter="' + str(self.chapter) + '">'
                f'<p class="admonition-title">Verdicts of Chapter {self.chapter}, computed</p>'
                f'<ul style="padding-left:1.1em">{"".join(items)}</ul>'
                '<p><small>The same lines, from the same rows, as on the '
                '<a href="conclusions.html">Conclusions</a> page; each links to the section that shows it.'
                "</small></p></div>")


def verdict_box(chapter: int, tables: dict | None = None, mesh: dict | None = None, res=None) -> VerdictBox:
    """The verdict box of a chapter page.

    Parameters
    ----------
    chapter : int
        4 to 8.
    tables : dict, optional
        ``{chapter: {name: ComparisonTable}}``; default :func:`box_tables` (only the tables
        the box needs).
    mesh : dict, optional
        ``{letter: (verdict, finest)}``; default :func:`squeal.chapters.conclusions.default_mesh`
        when :func:`needs_mesh` (about a minute), else ``{}`` (the same lines).
    res : dict, optional
        Chapter 8's case results, for the default ``tables``.

    Examples
    --------
    >>> box = verdict_box(6)
    >>> [(ln.kind, ln.label) for ln in box.lines][:2]
    [('claim', '§9.1 (iii) a; abstract'), ('claim', '§9.1 (iii) b')]
    >>> len(box.lines) >= MIN_LINES and all(ln.verdict in cc.VERDICTS for ln in box.lines)
    True
    """
    tables = box_tables(chapter, res) if tables is None else tables
    if mesh is None:
        mesh = cc.default_mesh() if needs_mesh(chapter, tables) else {}
    return VerdictBox(chapter, tuple(box_lines(chapter, tables, mesh)))
