r"""The thesis's conclusions, each with the evidence of this book and a computed verdict.

Each conclusion of the thesis (§9.1 (i)–(xvi) and the claims of the abstract that §9.1
does not repeat) is paraphrased as one or more :class:`Conclusion` claims. A claim names
its *evidence*: rows of the chapter comparison tables (:func:`squeal.chapters.scorecard.
chapter_tables`), selected by table name and a pattern on the row's quantity. The verdict
follows from the statuses of those rows by one rule (:func:`verdict`):

* **holds** — every evidence row is ``reproduced`` or ``close``;
* **partly** — some are, some ``differ``;
* **does not hold** — none is;
* **not tested** — the claim names no evidence (a premise or a synthesis the book does
  not test by a number).

Stand-in rows are never evidence (they are not counted anywhere) and ``not reproducible``
rows are left out. Real parts are compared as ``sigma/2pi`` only (the thesis's most likely
form): the rows that compare them as ``sigma`` are excluded, they differ by construction.
So a changed result changes the verdict; ``tests/chapters/test_conclusions.py`` checks it.

The evidence link of a claim is the section of the chapter page that shows it:
:func:`section_anchor` turns the section's heading into the HTML id Sphinx gives it.
"""

from __future__ import annotations

import dataclasses
import re
import unicodedata

import pandas as pd

from squeal.chapters.scorecard import chapter_tables

__all__ = ["VERDICTS", "Evidence", "Conclusion", "CONCLUSIONS", "verdict", "evidence_rows",
           "section_anchor", "conclusions"]

#: The verdicts, strongest first.
VERDICTS = ("holds", "partly", "does not hold", "not tested")
_SUPPORT = ("reproduced", "close")
_EXCLUDED = ("not reproducible", "stand-in")
_AS_SIGMA = r"as sigma$"


@dataclasses.dataclass(frozen=True)
class Evidence:
    """Rows of one chapter table whose quantity matches ``pattern`` (regular expression)."""

    chapter: int
    table: str
    pattern: str
    exclude: str = _AS_SIGMA


@dataclasses.dataclass(frozen=True)
class Conclusion:
    """One claim of the thesis, where this book shows it, and its evidence rows."""

    ref: str
    claim: str
    page: str
    heading: str
    evidence: tuple = ()


def _c(ref, claim, page, heading, *evidence):
    return Conclusion(ref, claim, page, heading, tuple(Evidence(*e) for e in evidence))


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
_IV = ((7, "table_7_1", r"(first|last) unstable K_c"), (7, "splane", r"partner"))
_V = ((7, "support", r"largest real part lower|Ks = 240: (number of unstable|largest real part)"),)
_XIII = ((8, "material", r"number of unstable modes|7-9 kHz|rigid disc band \d: has"),)
_XIV_A = ((8, "rotation", r"modulates"), (8, "slots", r"^6 slots: the orders"))
_XIV_B = ((8, "rotation", r"half-range|smallest max real part|peak angle"),)
_XV = ((8, "material", r"disc carries|every disc material"), (8, "rotation", r"modulates"))

#: Every claim of §9.1 and the abstract, in the thesis's order (paraphrased).
CONCLUSIONS = (
    _c("§9.1 (i)", "A complex eigenvalue analysis of a finite element pad–disc model can predict "
       "squeal if the interface model includes circumferential friction (which makes the stiffness "
       "unsymmetric) and relates the contact stiffness to the applied pressure.",
       "method", _METHOD),
    _c("§9.1 (ii)", "The free-free finite element models of pad and disc describe the components "
       "adequately, within 10 % of the measured frequencies.", "ch4_modal", _CH4_EXP,
       (4, "disc_experiment", r"errors <"), (4, "pad_experiment", r"within 5 %|bent-ears"),
       (4, "pad_fe", r"\((ours|no counterpart)")),
    _c("§9.1 (ii, printed twice) a", "Pad–disc contact is partial, and the contact forces grow "
       "in proportion to the applied pressure because the contact area does not change.",
       "ch5_contact", _CH5_PRESSURE, (5, "pressure", r"contact set independent|forces proportional")),
    _c("§9.1 (ii, printed twice) b", "Friction biases the contact pressure towards the leading "
       "edge under both piston and paw: more force at the leading edge, the trailing edge lifts.",
       "ch5_contact", _CH5_FRICTION,
       (5, "friction", r"leading-edge|trailing edge lifts|trailing-edge nodes"),
       (5, "pressure", r"outer-arc distribution")),
    _c("§9.1 (ii, printed twice) c", "The abutment arrangement changes the distribution little "
       "(any nodal force by less than 4 %).", "ch5_contact", _CH5_ABUT,
       (5, "abutment", r"trailing vs leading|contact count the same")),
    _c("§9.1 (ii, printed twice) d", "A softer friction material gives a larger contact area "
       "and a more uniform pressure.", "ch5_contact", _CH5_MOD,
       (5, "modulus", r"fewer nodes|std rises|softer")),
    _c("abstract", "The contact pressure distribution depends on the friction coefficient, the "
       "friction material's modulus and how the pressure is applied to the backplate.",
       "ch5_contact", _CH5_FRICTION,
       (5, "friction", r"^friction (lowers|adds|removes|raises)"), (5, "modulus", r"std rises")),
    _c("§9.1 (iii) a; abstract", "The contact stiffness computed from the measured surface "
       "roughness (a random-process model) rises linearly with the applied pressure.",
       "ch6_contact_stiffness", _CH6_LOAD,
       (6, "load_stiffness", r"eq 6\.49 slope|^K at")),
    _c("§9.1 (iii) b", "The contact stiffness is most sensitive to the disc's roughness; the "
       "pad's roughness hardly matters, so the pad can be taken as flat and the disc as rigid.",
       "ch6_contact_stiffness", _CH6_SENS,
       (6, "sensitivity", r"Fig 6\.15"), (6, "table_6_4", r"^K 10 bar")),
    _c("§9.1 (iv)", "Each unstable mode needs a minimum contact stiffness of its own: two modes "
       "converge in frequency, one becomes unstable and its partner stable, until at a maximum "
       "stiffness they separate again.", _CH7, _CH7_LOCI, *_IV),
    _c("§9.1 (v)", "A stiffer external support of the backplates stabilises the system: fewer "
       "unstable modes, smaller positive real parts.", _CH7, _CH7_KS, *_V),
    _c("§9.1 (vi); abstract", "Hence squeal favours low pressures: unstable modes occur within "
       "limited contact-stiffness ranges, and the support stiffening with pressure suppresses "
       "the modes that appear at higher stiffness.", _CH7, _CH7_SPLANE,
       (7, "splane", r"lowest K_c with an unstable mode"), *_IV, *_V),
    _c("§9.1 (vii); abstract", "The unstable modes match the squeal experiments in frequency, "
       "mode shape and pressure range.", _CH7, _CH7_SHAPES, (7, "shapes", r"experiment")),
    _c("§9.1 (viii)", "The real part of an unstable mode follows the phase difference between the "
       "pad and disc motions: largest near 180°, zero when they move in phase.", _CH7, _CH7_PHASE,
       (7, "phase", r".")),
    _c("§9.1 (ix); abstract", "Instability needs a friction coefficient above a mode-specific "
       "critical value (0.35 at K_c = 250 MN/m, K_s = 24 MN/m) and grows with friction beyond it.",
       _CH8, _CH8_MU, (8, "mu", r"critical mu|largest real part higher")),
    _c("§9.1 (x); abstract", "A uniform contact pressure is the most unstable, a trailing-edge "
       "biased one the least; the predicted leading-edge bias lies between.", _CH8, _CH8_DIST,
       (8, "distribution", r"uniform > leading > trailing|largest real part \(discussion\)")),
    _c("§9.1 (xi)", "The abutment stiffness matters little; only when it is an order of magnitude "
       "above the contact stiffness does it raise the real part and narrow the unstable range.",
       _CH8, _CH8_ABUT, (8, "abutment", r"^2400 MN/m|grows from")),
    _c("§9.1 (xii); abstract", "A rigid pad reduces the instability (a short, stiff pad should "
       "squeal less).", _CH8, _CH8_PAD, (8, "rigid_pads", r"rigid pads lower|spans at most")),
    _c("§9.1 (xiii)", "The disc's modulus changes the number of unstable modes, but even a rigid "
       "disc is unstable, always within 7–9 kHz: there the pad is responsible.", _CH8, _CH8_DISC,
       *_XIII),
    _c("§9.1 (xiv) a; abstract", "Six equispaced slots affect only the instabilities involving "
       "the disc's sixth diametral mode.", _CH8, _CH8_SLOTS, *_XIV_A),
    _c("§9.1 (xiv) b", "As the slotted disc rotates, the real part fluctuates with the angle "
       "(cyclic squeal).", _CH8, _CH8_ROT, *_XIV_B),
    _c("§9.1 (xv)", "Depending on the mode, the disc (doublet modes, cured by breaking its "
       "symmetry) or the pad (cured by modifying the pad) is responsible for the instability.",
       _CH8, _CH8_DISC, *_XV),
    _c("§9.1 (xvi); abstract", "The approach unifies the two views of the origin of squeal (disc "
       "or pad) and shows which component to target.", _CH8, _CH8_DISC, *_XIII, *_XIV_A, *_XV),
)


def verdict(statuses) -> str:
    """The verdict of a claim from the statuses of its evidence rows (see module docstring).

    Examples
    --------
    >>> verdict(["reproduced", "close"]), verdict(["reproduced", "differs"]), verdict(["differs"])
    ('holds', 'partly', 'does not hold')
    >>> verdict([])
    'not tested'
    """
    bad = set(statuses) - {"reproduced", "close", "differs", *_EXCLUDED}
    if bad:
        raise ValueError(f"statuses must be reproduced, close, differs, not reproducible or "
                         f"stand-in, got {sorted(bad)}")
    assessed = [s for s in statuses if s not in _EXCLUDED]
    if not assessed:
        return "not tested"
    n = sum(s in _SUPPORT for s in assessed)
    return "holds" if n == len(assessed) else "does not hold" if n == 0 else "partly"


def evidence_rows(conclusion: Conclusion, tables: dict) -> pd.DataFrame:
    """The counted rows a claim rests on: ``chapter, table, quantity, status``.

    ``tables`` maps a chapter number to its ``{name: ComparisonTable}``. Raises
    ``ValueError`` if an evidence selector matches no row (a renamed row or table must not
    silently weaken a verdict).
    """
    out = []
    for ev in conclusion.evidence:
        try:
            table = tables[ev.chapter][ev.table]
        except KeyError:
            raise ValueError(f"{conclusion.ref}: no table {ev.table!r} in chapter {ev.chapter}") from None
        hits = [r for r in table.rows if r.counted and re.search(ev.pattern, r.quantity)
                and not (ev.exclude and re.search(ev.exclude, r.quantity))]
        if not hits:
            raise ValueError(f"{conclusion.ref}: pattern {ev.pattern!r} matches no counted row "
                             f"of chapter {ev.chapter} table {ev.table!r}")
        out += [{"chapter": ev.chapter, "table": ev.table, "quantity": r.quantity,
                 "status": r.status} for r in hits]
    frame = pd.DataFrame(out, columns=["chapter", "table", "quantity", "status"])
    return frame.drop_duplicates(["chapter", "table", "quantity"], ignore_index=True)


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


def conclusions(tables: dict | None = None, claims=CONCLUSIONS) -> pd.DataFrame:
    """One row per claim: the claim, where the book shows it, the evidence counts, the verdict.

    Parameters
    ----------
    tables : dict, optional
        ``{chapter: {name: ComparisonTable}}``; default the chapter tables of chapters 4-8
        (:func:`squeal.chapters.scorecard.chapter_tables`, about a minute).
    claims : sequence of Conclusion
        Default :data:`CONCLUSIONS`.

    Returns
    -------
    DataFrame
        ``ref, claim, page, section, anchor, rows, reproduced, close, differs, verdict``.
    """
    if tables is None:
        tables = {ch: chapter_tables(ch) for ch in sorted({e.chapter for c in claims
                                                           for e in c.evidence})}
    rows = []
    for c in claims:
        ev = evidence_rows(c, tables)
        counted = ev[~ev["status"].isin(_EXCLUDED)]
        rows.append({"ref": c.ref, "claim": c.claim, "page": c.page, "section": c.heading,
                     "anchor": section_anchor(c.heading), "rows": len(counted),
                     **{s: int((counted["status"] == s).sum()) for s in ("reproduced", "close", "differs")},
                     "verdict": verdict(ev["status"].tolist())})
    return pd.DataFrame(rows)
