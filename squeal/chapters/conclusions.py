r"""The thesis's conclusions, each with the evidence of this book and a computed verdict.

Chapter 9 of the thesis numbers sixteen conclusions, (i)-(xvi), and uses (ii) twice:
seventeen items.  Each (and the claims of the abstract that §9.1 does not repeat) is
paraphrased as one or more :class:`Conclusion` claims.  A claim names its evidence: rows of
the chapter comparison tables (:func:`squeal.chapters.scorecard.chapter_tables`) selected by
table name and a pattern on the row's quantity, each in one of two roles:

* **core** rows test the claim as stated -- a trend by a trend row, an ordering by an
  ordering row, a count relation by a :class:`Relation` between two count rows (a derived
  row: ours and the thesis's must agree on the relation);
* **detail** rows are the magnitudes around it (shown, not deciding).

The verdict follows from the statuses of the core rows alone (:func:`verdict`):

* **holds** -- every core row is ``reproduced``;
* **holds approximately** -- every core row is ``reproduced`` or ``close``;
* **partly** -- some are, some ``differ``;
* **does not hold** -- none is;
* **not tested** -- the claim names no core row (a premise the book does not test by a
  number).

Stand-in rows are never evidence and ``not reproducible`` rows are left out.  Real parts
count as ``sigma/2pi`` only (the thesis's most likely form): rows comparing them as
``sigma`` are excluded, they differ by construction.

Mesh.  A core row that supports the verdict (``reproduced`` or ``close``) and is about a
Table 7.1 family at the Ch 7 baseline (:func:`squeal.chapters.causes.row_family`) rests on
that family's mesh verdict on the Convergence page
(:func:`squeal.chapters.beyond.convergence.mesh_verdicts`).  The claim's *mesh mark*
(:func:`mesh_mark`) is the worst of them: ``coarse mesh only`` if any is an ``artefact``,
``not settled by refinement`` if any is ``drifting`` or ``ambiguous``, ``mesh-converged``
if all are ``converged``, and empty when no supporting core row rests on a family.  The
verdict word is not changed; the verdict line (:func:`verdict_line`) carries the mark.

One verdict per claim: the chapter pages print :func:`verdict_line` of the same claims.
The evidence link of a claim is the section of the chapter page that shows it
(:func:`section_anchor`).
"""

from __future__ import annotations

import dataclasses
import re
import unicodedata

import pandas as pd

from squeal.chapters.beyond.convergence import NOT_ON_FULL_MODEL, mesh_verdicts
from squeal.chapters.causes import MESH_LEVELS, MESH_WITH_PADS, family_verdicts, row_family
from squeal.chapters.scorecard import chapter_tables

__all__ = ["VERDICTS", "ROLES", "MESH_MARKS", "Evidence", "Relation", "Conclusion", "CONCLUSIONS", "verdict",
           "mesh_mark", "evidence_rows", "assess", "verdict_line", "section_anchor", "conclusions",
           "default_mesh", "claim"]

#: The verdicts, strongest first.
VERDICTS = ("holds", "holds approximately", "partly", "does not hold", "not tested")
#: The roles of an evidence row.
ROLES = ("core", "detail")
#: The mesh marks, best first ('' = no supporting core row rests on a Table 7.1 family).
MESH_MARKS = ("", "mesh-converged", "not settled by refinement", "coarse mesh only")
_SUPPORT = ("reproduced", "close")
_EXCLUDED = ("not reproducible", "stand-in")
_AS_SIGMA = r"as sigma$"


@dataclasses.dataclass(frozen=True)
class Evidence:
    """Rows of one chapter table whose quantity matches ``pattern`` (regular expression)."""

    chapter: int
    table: str
    pattern: str
    role: str = "core"
    exclude: str = _AS_SIGMA


@dataclasses.dataclass(frozen=True)
class Relation:
    """A derived row: the relation between our values of two rows is the thesis's.

    ``a`` and ``b`` are ``(chapter, table, pattern)`` selecting one counted row each;
    ``relation`` is ``'fewer'`` (b < a), ``'same'`` (b == a) or ``'different'`` (b != a),
    on the thesis values (which must satisfy it) and on ours (``None`` counts as 0).
    """

    label: str
    a: tuple
    b: tuple
    relation: str
    role: str = "core"


@dataclasses.dataclass(frozen=True)
class Conclusion:
    """One claim of the thesis, where this book shows it, and its evidence rows."""

    ref: str
    claim: str
    page: str
    heading: str
    evidence: tuple = ()


def _c(ref, claim, page, heading, *evidence):
    return Conclusion(ref, claim, page, heading,
                      tuple(e if isinstance(e, (Evidence, Relation)) else Evidence(*e) for e in evidence))


def _d(chapter, table, pattern):
    return Evidence(chapter, table, pattern, "detail")


_CH4_EXP = "4 The disc against the experiment (§4.5.1, Table 4.2, §4.6, Fig 4.6)"
_CH4_PAD = "6 The pad against the thesis (§4.4.2, §4.6) and the experiment (Table 4.3, Fig 4.13)"
_CH5_FRICTION = "2 Friction, piston and paw (§5.4.1)"
_CH5_PRESSURE = "4 Line pressure (§5.4.2, Fig 5.8)"
_CH5_ABUT = "5 Abutment arrangement (§5.4.3, Table 5.1)"
_CH5_MOD = "6 Friction-material modulus (§5.4.4, Figs 5.10–5.11)"
_CH6_LOAD = "4 Stiffness against line pressure: Fig 6.12 and eq 6.49"
_CH6_SENS = "6 Sensitivity studies: Figs 6.13–6.15"
_CH7_SPLANE = "3 The s-plane at 100, 150 and 200 MN/m (§7.3.1, Figs 7.5–7.6)"
_CH7_LOCI = "4 Root loci and Table 7.1 (§7.3.1, Fig 7.7)"
_CH7_KS = "5 Support stiffness (§7.3.2, Figs 7.8–7.9)"
_CH7_SHAPES = "6 Mode shapes and diametral content (§7.3.3, §7.4)"
_CH7_PHASE = "7 Phase between the pads and the disc (§7.3.4, Table 7.2, Fig 7.16)"
_CH8_MU = "3 Friction coefficient (§8.3, §9.1 ix)"
_CH8_ABUT = "4 Abutment stiffness (§8.4, §9.1 xi)"
_CH8_DIST = "5 Contact-stiffness distribution (§8.5, §9.1 x)"
_CH8_PAD = "6 Pad flexibility (§8.6, §9.1 xii)"
_CH8_DISC = "7 Disc material (§8.7, Tables 8.1–8.3, §9.1 xiii)"
_CH8_SLOTS = "8 Disc symmetry: slotted discs (§8.8, Table 8.4, Fig 8.13)"
_CH8_ROT = "9 Rotating the slotted disc (§8.8, Figs 8.17–8.18)"
_METHOD = "1 The friction interface element (§3.5.1)"

_CH7, _CH8 = "ch7_stability", "ch8_parametric"
_COUNT24 = (7, "table_7_1", r"^number of significant unstable modes$")
_COUNT240 = (7, "support", r"^Ks = 240: number of unstable modes$")
_IV = ((7, "table_7_1", r"^mode [A-F]: (first|last) unstable K_c$"), (7, "splane", r"partner"),
       _d(7, "table_7_1", r"has an unstable counterpart|frequency at|max real part"))
_V = (Relation("fewer significant unstable modes at Ks = 240 than at 24", _COUNT24, _COUNT240, "fewer"),
      (7, "support", r"^largest real part lower at Ks = 240"),
      _d(7, "support", r"^Ks = 240: (number of unstable|largest real part)"))
_XIII = (Relation("Al-MMC disc: another number of unstable modes than the baseline",
                  (8, "setup", r"^baseline: number of unstable modes$"),
                  (8, "material", r"^Al-MMC: number of unstable modes$"), "different"),
         (8, "material", r"^rigid disc: the disc carries|^every disc material has an unstable mode in 7-9 kHz"),
         _d(8, "material", r"number of unstable modes|rigid disc band \d: has|Al-MMC|E = 8000 GPa"))
_XIV_A = ((8, "rotation", r"^rotation modulates the 6D modes more"),
          _d(8, "slots", r"^6 slots: the orders"), _d(8, "rotation", r"half-range"))
_XIV_B = ((8, "rotation", r"^60 deg rotation reproduces|^mode M: smallest max real part"),
          _d(8, "rotation", r"^mode N: smallest|peak angle|antiphase|half-range"))
_XV = ((8, "material", r"^rigid disc: the disc carries|^every disc material"),
       (8, "rotation", r"^rotation modulates the 6D modes more"))

#: Every claim of §9.1 and the abstract, in the thesis's order (paraphrased).
CONCLUSIONS = (
    _c("§9.1 (i)", "A complex eigenvalue analysis of a finite element pad–disc model can predict "
       "squeal if the interface model includes circumferential friction (which makes the stiffness "
       "unsymmetric) and relates the contact stiffness to the applied pressure.",
       "method", _METHOD),
    _c("§9.1 (ii), first", "The free-free finite element models of pad and disc describe the components "
       "adequately: their frequencies differ from the measured ones by at most 10 %.", "ch4_modal", _CH4_EXP,
       (4, "disc_experiment", r"^errors < 10 %"),
       _d(4, "disc_experiment", r"\(FE - exp\) / exp"), _d(4, "pad_experiment", r"\(FE - exp\) / exp|bent-ears")),
    _c("§9.1 (ii), second a", "Pad–disc contact is partial, and the contact forces grow "
       "in proportion to the applied pressure because the contact area does not change.",
       "ch5_contact", _CH5_PRESSURE, (5, "pressure", r"contact set independent|forces proportional"),
       _d(5, "friction", r"^nodes in contact, (piston|paw), mu = 0\.4$")),
    _c("§9.1 (ii), second b", "Friction biases the contact pressure towards the leading "
       "edge under both piston and paw: more force at the leading edge, the trailing edge lifts.",
       "ch5_contact", _CH5_FRICTION,
       (5, "friction", r"^friction raises the leading-edge force|^trailing edge lifts"),
       (5, "pressure", r"outer-arc distribution"),
       _d(5, "friction", r"leading-edge shift|trailing-edge nodes")),
    _c("§9.1 (ii), second c", "The abutment arrangement (leading, trailing or both) changes the "
       "distribution little: any nodal force by less than 4 %.", "ch5_contact", _CH5_ABUT,
       (5, "abutment", r"^trailing vs leading, max force|^contact count the same"),
       _d(5, "abutment", r"^Table 5\.1|^nodes in contact|^trailing vs leading, std|^order")),
    _c("§9.1 (ii), second d", "A softer friction material gives a larger contact area "
       "and a more uniform pressure.", "ch5_contact", _CH5_MOD,
       (5, "modulus", r"^fewer nodes|^std rises"), _d(5, "modulus", r"^nodes in contact|softer|not linearly")),
    _c("abstract", "The contact pressure distribution depends on the friction coefficient, the "
       "friction material's modulus and how the pressure is applied to the backplate.",
       "ch5_contact", _CH5_FRICTION,
       (5, "friction", r"^friction (lowers|adds|removes|raises)"), (5, "modulus", r"^std rises")),
    _c("§9.1 (iii) a; abstract", "The contact stiffness computed from the measured surface "
       "roughness (a random-process model) rises linearly with the applied pressure.",
       "ch6_contact_stiffness", _CH6_LOAD,
       (6, "load_stiffness", r"^eq 6\.49 slope.*\(exact functions\)|^K at 10 bar, Fig 6\.12 \(exact"),
       _d(6, "load_stiffness", r"^eq 6\.49 slope.*program path|^K at")),
    _c("§9.1 (iii) b", "The contact stiffness is most sensitive to the disc's roughness; the "
       "pad's roughness hardly matters, so the pad can be taken as flat and the disc as rigid.",
       "ch6_contact_stiffness", _CH6_SENS,
       (6, "sensitivity", r"Fig 6\.15"), (6, "table_6_4", r"^K 10 bar program path"),
       _d(6, "table_6_4", r"^K 10 bar exact")),
    _c("§9.1 (iv)", "Each unstable mode needs a minimum contact stiffness of its own: two modes "
       "converge in frequency, one becomes unstable and its partner stable, until at a maximum "
       "stiffness they separate again.", _CH7, _CH7_LOCI, *_IV),
    _c("§9.1 (v); abstract", "A stiffer external support of the backplates stabilises the system: fewer "
       "unstable modes, smaller positive real parts.", _CH7, _CH7_KS, *_V),
    _c("§9.1 (vi); abstract", "Hence squeal favours low pressures: unstable modes occur within "
       "limited contact-stiffness ranges, and the support stiffening with pressure suppresses "
       "the modes that appear at higher stiffness.", _CH7, _CH7_SPLANE,
       (7, "splane", r"lowest K_c with an unstable mode"), (7, "table_7_1", r"^mode [A-F]: last unstable K_c$"),
       *[e for e in _V if not isinstance(e, Evidence) or e.role == "core"],
       _d(7, "table_7_1", r"^mode [A-F]: first unstable K_c$")),
    _c("§9.1 (vii); abstract", "The unstable modes match the squeal experiments in frequency, "
       "mode shape and pressure range.", _CH7, _CH7_SHAPES, (7, "shapes", r"experiment")),
    _c("§9.1 (viii)", "The real part of an unstable mode follows the phase difference between the "
       "pad and disc motions: largest near 180°, zero when they move in phase.", _CH7, _CH7_PHASE,
       (7, "phase", r".")),
    _c("§9.1 (ix); abstract", "Instability needs a friction coefficient above a mode-specific "
       "critical value (0.35 at K_c = 250 MN/m, K_s = 24 MN/m) and grows with friction beyond it.",
       _CH8, _CH8_MU, (8, "mu", r"^Kc = 250: minimum critical mu|^largest real part higher|: critical mu"),
       _d(8, "mu", r"^Kc = 300: minimum critical mu")),
    _c("§9.1 (x); abstract", "A uniform contact pressure is the most unstable, a trailing-edge "
       "biased one the least; the predicted leading-edge bias lies between.", _CH8, _CH8_DIST,
       (8, "distribution", r"uniform > leading > trailing"),
       _d(8, "distribution", r"largest real part \(discussion\)|mode C max real part")),
    _c("§9.1 (xi)", "The abutment stiffness matters little; only when it is an order of magnitude "
       "above the contact stiffness does it raise the real part and narrow the unstable range.",
       _CH8, _CH8_ABUT,
       Relation("0.0024 MN/m per end: as many unstable modes as the baseline",
                (8, "setup", r"^baseline: number of unstable modes$"),
                (8, "abutment", r"^0\.0024 MN/m: number of unstable modes$"), "same"),
       (8, "abutment", r"^2400 MN/m: (largest real part above|mean unstable K_c range narrower)"),
       _d(8, "abutment", r"^2400 MN/m: mode F|grows from|above 5 kHz|mode F max real part")),
    _c("§9.1 (xii); abstract", "A rigid pad reduces the instability (a short, stiff pad should "
       "squeal less).", _CH8, _CH8_PAD, (8, "rigid_pads", r"^rigid pads lower|spans at most"),
       _d(8, "rigid_pads", r"mode at|number of unstable")),
    _c("§9.1 (xiii)", "The disc's modulus changes the number of unstable modes, but even a rigid "
       "disc is unstable, always within 7–9 kHz: there the pad is responsible.", _CH8, _CH8_DISC,
       *_XIII),
    _c("§9.1 (xiv) a; abstract", "Six equispaced slots affect only the instabilities involving "
       "the disc's sixth diametral mode.", _CH8, _CH8_ROT, *_XIV_A),
    _c("§9.1 (xiv) b", "As the slotted disc rotates, the real part fluctuates with the angle "
       "(cyclic squeal).", _CH8, _CH8_ROT, *_XIV_B),
    _c("§9.1 (xv); abstract", "Depending on the mode, the disc (doublet modes, cured by breaking its "
       "symmetry) or the pad (cured by modifying the pad) is responsible for the instability.",
       _CH8, _CH8_DISC, *_XV),
    _c("§9.1 (xvi); abstract", "The approach unifies the two views of the origin of squeal (disc "
       "or pad) and shows which component to target.", _CH8, _CH8_DISC,
       *[e for e in (*_XIII, *_XIV_A, *_XV) if not isinstance(e, Evidence) or e.role == "core"]),
)


def claim(ref: str) -> Conclusion:
    """The :class:`Conclusion` whose ``ref`` is ``ref`` (e.g. ``'§9.1 (x); abstract'``) or starts so."""
    hits = [c for c in CONCLUSIONS if c.ref == ref] or [c for c in CONCLUSIONS if c.ref.startswith(ref)]
    if len(hits) != 1:
        raise ValueError(f"no single claim {ref!r}; known: {[c.ref for c in CONCLUSIONS]}")
    return hits[0]


def verdict(statuses) -> str:
    """The verdict of a claim from the statuses of its *core* rows (see module docstring).

    Examples
    --------
    >>> verdict(["reproduced"]), verdict(["reproduced", "close"]), verdict(["close", "differs"])
    ('holds', 'holds approximately', 'partly')
    >>> verdict(["differs"]), verdict([])
    ('does not hold', 'not tested')
    """
    bad = set(statuses) - {"reproduced", "close", "differs", *_EXCLUDED}
    if bad:
        raise ValueError(f"statuses must be reproduced, close, differs, not reproducible or "
                         f"stand-in, got {sorted(bad)}")
    assessed = [s for s in statuses if s not in _EXCLUDED]
    if not assessed:
        return "not tested"
    if all(s == "reproduced" for s in assessed):
        return "holds"
    n = sum(s in _SUPPORT for s in assessed)
    return "holds approximately" if n == len(assessed) else "does not hold" if n == 0 else "partly"


def mesh_mark(verdicts) -> str:
    """The mesh mark of a claim from the mesh verdicts of the families its supporting core rows rest on.

    Examples
    --------
    >>> mesh_mark([]), mesh_mark(["converged"]), mesh_mark(["converged", "drifting"]), mesh_mark(["artefact"])
    ('', 'mesh-converged', 'not settled by refinement', 'coarse mesh only')
    """
    v = set(verdicts) - {NOT_ON_FULL_MODEL}
    if not v:
        return ""
    if "artefact" in v:
        return "coarse mesh only"
    if v & {"drifting", "ambiguous"}:
        return "not settled by refinement"
    if v == {"converged"}:
        return "mesh-converged"
    raise ValueError(f"unknown mesh verdicts {sorted(v)}")


def _select(tables, chapter, table, pattern, exclude, ref):
    try:
        t = tables[chapter][table]
    except KeyError:
        raise ValueError(f"{ref}: no table {table!r} in chapter {chapter}") from None
    hits = [r for r in t.rows if r.counted and re.search(pattern, r.quantity)
            and not (exclude and re.search(exclude, r.quantity))]
    if not hits:
        raise ValueError(f"{ref}: pattern {pattern!r} matches no counted row of chapter {chapter} table {table!r}")
    return hits


def _relation_holds(rel, a, b) -> bool:
    a, b = (0.0 if x is None else float(x) for x in (a, b))
    return {"fewer": b < a, "same": b == a, "different": b != a}[rel]


_COLUMNS = ["chapter", "table", "quantity", "role", "status", "thesis", "ours", "unit", "family"]


def evidence_rows(conclusion: Conclusion, tables: dict) -> pd.DataFrame:
    """The counted rows a claim rests on: ``chapter, table, quantity, role, status, thesis, ours, unit, family``.

    ``tables`` maps a chapter number to its ``{name: ComparisonTable}``. A row selected as core
    and as detail is core.  Raises ``ValueError`` if an evidence selector matches no row (a
    renamed row or table must not silently weaken a verdict), or if a :class:`Relation` does
    not hold on the thesis's own values.
    """
    out = []
    for ev in conclusion.evidence:
        if isinstance(ev, Relation):
            (ra,), (rb,) = (_select(tables, *x, _AS_SIGMA, conclusion.ref)[:1] for x in (ev.a, ev.b))
            if not _relation_holds(ev.relation, ra.thesis, rb.thesis):
                raise ValueError(f"{conclusion.ref}: relation {ev.label!r} does not hold on the thesis values")
            ok = _relation_holds(ev.relation, ra.ours, rb.ours)
            out.append({"chapter": ev.a[0], "table": "derived", "quantity": f"{ev.label} (1 = holds)",
                        "role": ev.role, "status": "reproduced" if ok else "differs", "thesis": 1.0,
                        "ours": float(ok), "unit": "-", "family": "",
                        "basis": f"{rb.quantity}: thesis {rb.thesis:g}, ours {rb.ours if rb.ours is not None else 0:g}; "
                                 f"{ra.quantity}: thesis {ra.thesis:g}, ours {ra.ours if ra.ours is not None else 0:g}"})
            continue
        for r in _select(tables, ev.chapter, ev.table, ev.pattern, ev.exclude, conclusion.ref):
            out.append({"chapter": ev.chapter, "table": ev.table, "quantity": r.quantity, "role": ev.role,
                        "status": r.status, "thesis": r.thesis, "ours": r.ours, "unit": r.unit,
                        "family": row_family(ev.chapter, ev.table, r.quantity), "basis": ""})
    frame = pd.DataFrame(out, columns=_COLUMNS + ["basis"])
    frame["_core"] = frame["role"] != "core"
    frame = frame.sort_values("_core", kind="stable").drop_duplicates(["chapter", "table", "quantity"])
    return frame.sort_index().drop(columns="_core").reset_index(drop=True)


def _num(v, unit) -> str:
    if v is None or v != v:
        return "none"
    return f"{float(v):.4g}" + (f" {unit}" if unit and unit != "-" and "=" not in unit else "")


def assess(conclusion: Conclusion, tables: dict, mesh: dict | None = None) -> dict:
    """The verdict of one claim: counts of its core and detail rows, the differing rows, the mesh mark.

    ``mesh`` is ``{letter: (verdict, finest)}`` (:func:`squeal.chapters.causes.family_verdicts`);
    ``None`` or ``{}`` leaves the mesh mark empty.
    """
    ev = evidence_rows(conclusion, tables)
    counted = ev[~ev["status"].isin(_EXCLUDED)]
    core, detail = counted[counted["role"] == "core"], counted[counted["role"] == "detail"]
    mesh = mesh or {}
    fams = sorted({f for f, s in zip(core["family"], core["status"]) if f and s in _SUPPORT})
    mark = mesh_mark([mesh[f][0] for f in fams if f in mesh])
    rests = ", ".join(f"{f} {mesh[f][0]}" for f in fams if f in mesh and mesh[f][0] != NOT_ON_FULL_MODEL)
    differing = [f"{r.quantity}: thesis {_num(r.thesis, r.unit)}, ours {_num(r.ours, r.unit)}"
                 for r in core.itertuples() if r.status == "differs"]
    return {"ref": conclusion.ref, "claim": conclusion.claim, "page": conclusion.page,
            "section": conclusion.heading, "anchor": section_anchor(conclusion.heading),
            "core": len(core), **{f"core_{s}": int((core["status"] == s).sum()) for s in ("reproduced", "close", "differs")},
            "detail": len(detail),
            **{f"detail_{s}": int((detail["status"] == s).sum()) for s in ("reproduced", "close", "differs")},
            "verdict": verdict(core["status"].tolist()), "mesh": mark, "rests_on": rests,
            "differing_core": differing}


def verdict_line(conclusion: Conclusion | str, tables: dict, mesh: dict | None = None) -> str:
    """The one-line verdict of a claim, the same on every page (deterministic text).

    Examples
    --------
    The line has the form ``§9.1 (x); abstract: holds -- core 1/1 reproduced; detail 3 of 8
    rows differ``, with ``[coarse mesh only: C artefact]`` after the verdict when the mesh
    mark is set and the differing core rows after ``differs:``.
    """
    c = claim(conclusion) if isinstance(conclusion, str) else conclusion
    a = assess(c, tables, mesh)
    head = f"{c.ref}: {a['verdict']}"
    if a["mesh"]:
        head += f" [{a['mesh']}: {a['rests_on']}]"
    body = (f"core {a['core_reproduced']} reproduced, {a['core_close']} close, {a['core_differs']} differ of "
            f"{a['core']}; detail {a['detail_differs']} of {a['detail']} differ")
    line = f"{head} -- {body}"
    if a["differing_core"]:
        line += "; differs: " + "; ".join(a["differing_core"])
    return line


def section_anchor(heading: str) -> str:
    """The HTML id Sphinx (docutils ``make_id``) gives a section with this heading.

    Examples
    --------
    >>> section_anchor("3 Friction coefficient (§8.3, §9.1 ix)")
    'friction-coefficient-8-3-9-1-ix'
    """
    text = unicodedata.normalize("NFKD", heading.lower()).encode("ascii", "ignore").decode("ascii")
    text = re.sub(r"[^a-z0-9]+", "-", " ".join(text.split()))
    return re.sub(r"^[-0-9]+|-+$", "", text)


def default_mesh(executor=None) -> dict:
    """``{letter: (verdict, finest)}`` of the Convergence page's ladder (about a minute; cached there).

    ``executor``: run the ladder in one of its workers.
    """
    args = (24.0, MESH_LEVELS, MESH_WITH_PADS)
    frame = mesh_verdicts(*args) if executor is None else executor.submit(mesh_verdicts, *args).result()
    return family_verdicts(frame)


def conclusions(tables: dict | None = None, claims=CONCLUSIONS, mesh: dict | None = None) -> pd.DataFrame:
    """One row per claim: the claim, where the book shows it, the core and detail counts, the verdict.

    Parameters
    ----------
    tables : dict, optional
        ``{chapter: {name: ComparisonTable}}``; default the chapter tables of chapters 4-8
        (:func:`squeal.chapters.scorecard.chapter_tables`, minutes).
    claims : sequence of Conclusion
        Default :data:`CONCLUSIONS`.
    mesh : dict, optional
        ``{letter: (verdict, finest)}``; default :func:`default_mesh` (``{}``: no mesh marks).

    Returns
    -------
    DataFrame
        ``ref, claim, page, section, anchor, core, core_reproduced, core_close, core_differs,
        detail, detail_*, verdict, mesh, rests_on, differing_core, line``.
    """
    if tables is None:
        tables = {ch: chapter_tables(ch) for ch in sorted({e.chapter if isinstance(e, Evidence) else e.a[0]
                                                           for c in claims for e in c.evidence})}
    mesh = default_mesh() if mesh is None else mesh
    rows = []
    for c in claims:
        rows.append({**assess(c, tables, mesh), "line": verdict_line(c, tables, mesh)})
    return pd.DataFrame(rows)
