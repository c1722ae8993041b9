r"""Why each result differs: one cause per ``differs`` row, from evidence the code computes.

Every counted ``differs`` row of the chapter tables (:func:`squeal.chapters.scorecard.
chapter_tables`) gets a cause from one declared list, :data:`CAUSES`, tried in that order;
the first whose evidence holds is the row's cause (``causes`` lists every one that holds):

``reading``
    an open reading of the thesis brings the row within its tolerance (status
    ``reproduced``): a variant of the *Readings* page
    (:func:`squeal.chapters.readings.variant_jobs`, the K_c sweeps at K_s = 24, 2.4 and
    240 MN/m recomputed with that reading alone changed, :func:`squeal.chapters.readings.
    reading_families`; the slot-extent reading for the slotted free discs), or the
    real-part convention (a real part compared as ``sigma`` whose ``sigma/2pi`` row, the
    thesis's most likely convention, is reproduced).  The value of every mapped row is
    first recomputed from the *primary* variant; a mapping that does not give the row's
    own value is not used (``mapping_errors``; the tests require none);
``mesh``
    the row is about a Table 7.1 family at the Ch 7 baseline (K_s = 24 MN/m) that the
    Convergence page finds ``artefact``, ``drifting`` or ``ambiguous``
    (:func:`squeal.chapters.beyond.convergence.mesh_verdicts`, with the page's ladder
    :data:`MESH_LEVELS` and pad step);
``model form``
    the same row is within tolerance on the full FE model (``squeal.chapters.ch7.tables.
    all_tables('full')``, the Ch 8 studies with ``form='full'``) and not on the
    as-run reduced model the chapter tables use;
``thesis inconsistent``
    two statements of the thesis conflict (:data:`CONFLICTS`, both cited) and the row is
    within tolerance of the other statement, or our value *is* the other statement
    evaluated (then the row's difference is the conflict itself);
``unexplained``
    none of the above holds.

The evidence is expensive (every reading's sweeps, the full model's studies, the mesh
ladder): :func:`cause_evidence` computes it once per process (over an executor if given)
and returns a copy.
"""

from __future__ import annotations

import copy
import dataclasses
import re

import numpy as np
import pandas as pd

from squeal.chapters import readings as rd
from squeal.chapters.beyond import convergence as cv
from squeal.chapters.caching import cached_copy, disk_cached
from squeal.chapters.ch7 import tables as ch7_tables
from squeal.chapters.ch8 import studies as pm
from squeal.chapters.ch8 import tables as ch8_tables
from squeal.chapters.scorecard import CHAPTERS
from squeal.validation import claims
from squeal.validation.published import published
from squeal.validation.table import Row

__all__ = ["clear_caches", "CAUSES", "MESH_CAUSE_VERDICTS", "MESH_LEVELS", "MESH_WITH_PADS", "Conflict", "CONFLICTS",
           "CauseEvidence", "cause_evidence", "row_family", "explain", "cause_counts", "family_verdicts"]

#: The declared causes, in the order they are tried.
CAUSES = ("reading", "mesh", "model form", "thesis inconsistent", "unexplained")
#: Mesh verdicts of the Convergence page that make ``mesh`` a cause.
MESH_CAUSE_VERDICTS = ("artefact", "drifting", "ambiguous")
#: The Convergence page's refinement ladder and pad step (``book/src/convergence.py``).
MESH_LEVELS, MESH_WITH_PADS = cv.DISC_LADDER, True
_AS_SIGMA = re.compile(r"^(?P<head>.*) as sigma$")


@dataclasses.dataclass(frozen=True)
class Conflict:
    """Two thesis statements of one quantity that disagree.

    ``pattern`` selects rows of ``table`` in ``chapter``.  ``other`` says where the other
    statement is: ``('thesis', table, pattern)`` -- the thesis value of that row is the
    other statement (our value must be within tolerance of it); ``('twin', table,
    pattern)`` -- that row computes our value under the other statement (it must be
    reproduced); ``None`` -- our value is the other statement evaluated by the code.
    ``statement`` cites both.
    """

    chapter: int
    table: str
    pattern: str
    statement: str
    other: tuple | None = None


_EQ630 = ("eq 6.30 as printed, with the Appendix I inputs (§6.2.3.1 lines 2248-2274), gives our value; "
          "Table 6.2 (line 2385) prints the Omega / beta of the thesis's other computations")
#: The conflicting thesis statements the causes may cite.
CONFLICTS = (
    Conflict(6, "table_6_2", r"eq 6\.30 as printed$", _EQ630),
    Conflict(6, "table_6_4", r"\(printed inputs\)$",
             "Table 6.4's printed inputs of column 3 (a = 0.0415 1/mm, rms 52 um; §6.4.4.4 lines 2454-2468) do "
             "not give its printed outputs; the text's 'half the measured 0.081' (a = 0.0405) with rms 51.74 um does",
             ("twin", "table_6_4", r"\(inferred inputs\)$")),
    Conflict(6, "table_6_4", r"^eta pad, measured pad$",
             "Table 6.4 prints eta pad 0.415 for the measured pad; Table 6.2 prints 0.0415 for the same surface",
             ("thesis", "table_6_2", r"^eta pad \(printed Omega\)$")),
    Conflict(6, "sensitivity", r"^baseline pad E/sigma_y$",
             "§6.4.4.1 (line 2412) holds E/sigma_y = 40; its baseline 8000 MPa / 20 MPa (Table 6.2) is 400, our value"),
    Conflict(6, "nodal", r"^total force, pi/4",
             "§6.4.5 (lines 2478-2482) states 1735 N as pi/4 x 46.84^2 mm^2 x 1 MPa; that product, our value, "
             "is 1723.2 N"),
    Conflict(8, "distribution", r"^uniform: mode C max real part as sigma/2pi$",
             "§8.5 gives the uniform case's largest real part as 175 (line 2966) and as 145 in its discussion "
             "(line 2970)", ("thesis", "distribution", r"^uniform: largest real part \(discussion\) as sigma/2pi$")),
    Conflict(8, "distribution", r"^uniform: largest real part \(discussion\) as sigma/2pi$",
             "§8.5 gives the uniform case's largest real part as 145 in its discussion (line 2970) and as 175 "
             "(line 2966)", ("thesis", "distribution", r"^uniform: mode C max real part as sigma/2pi$")),
    Conflict(8, "distribution", r"^trailing: mode C max real part as sigma/2pi$",
             "§8.5 gives the trailing case's largest real part as 70 (line 2968) and as 73 (line 2970)",
             ("thesis", "distribution", r"^trailing: largest real part \(discussion\) as sigma/2pi$")),
    Conflict(8, "distribution", r"^trailing: largest real part \(discussion\) as sigma/2pi$",
             "§8.5 gives the trailing case's largest real part as 73 (line 2970) and as 70 (line 2968)",
             ("thesis", "distribution", r"^trailing: mode C max real part as sigma/2pi$")),
    Conflict(8, "mu", r"^Kc = 250: minimum critical mu$",
             "§9.1 (ix) (line 3199) puts the critical mu of 0.35 at K_c = 250 MN/m; §8.3 (line 2894) ran the "
             "study, and found 0.35, at K_c = 300 MN/m", ("twin", "mu", r"^Kc = 300: minimum critical mu$")),
)

# ----------------------------------------------------------------------------- families
#: Tables whose rows name a Table 7.1 family at the Ch 7 baseline (K_s = 24 MN/m), and how.
_FAMILY_ROWS = {
    (7, "table_7_1"): re.compile(r"^mode ([A-F]):"),
    (7, "splane"): re.compile(r"^mode ([A-C]) at \d+ MN/m:"),
    (7, "shapes"): re.compile(r"^mode ([A-F]):"),
    (8, "abutment"): re.compile(r"^2\.4 MN/m(?: \(baseline\))?: mode ([C-F])\b"),
    (8, "distribution"): re.compile(r"^leading \(baseline\): mode ([C-F])\b"),
}


def row_family(chapter: int, table: str, quantity: str) -> str:
    """The Table 7.1 letter a row is about at the Ch 7 baseline (K_s = 24 MN/m), or ``''``.

    Only rows of the baseline model count: the §8.3 letters A-C name other modes, and the
    K_s = 2.4 / 240 MN/m and other Ch 8 cases are other models.

    Examples
    --------
    >>> row_family(7, "table_7_1", "mode C: first unstable K_c"), row_family(8, "mu", "mode A: critical mu")
    ('C', '')
    """
    pat = _FAMILY_ROWS.get((int(chapter), table))
    m = pat.match(quantity) if pat else None
    return m.group(1) if m else ""


def family_verdicts(mesh: pd.DataFrame) -> dict:
    """``{letter: (verdict, finest)}`` from :func:`squeal.chapters.beyond.convergence.mesh_verdicts`."""
    return {str(r.letter): (str(r.verdict), str(r.finest)) for r in mesh.itertuples()}


# ----------------------------------------------------------------------------- evidence
@dataclasses.dataclass
class CauseEvidence:
    """What the causes are tested on.

    Attributes
    ----------
    readings : list of (key, role, text, metrics)
        One per job of :func:`squeal.chapters.readings.variant_jobs`; ``metrics`` from
        :func:`squeal.chapters.readings.reading_families`.
    slot_variant : dict
        ``{(slots, order): (f1_hz, f2_hz, split_hz)}`` of the free discs slotted over the
        friction path only (the ``slot_extent`` reading).
    full : dict
        ``{chapter: {name: ComparisonTable}}`` on the full model (chapters 7 and 8).
    mesh : dict
        ``{letter: (verdict, finest)}`` of the Convergence page.
    """

    readings: list
    slot_variant: dict
    full: dict
    mesh: dict


def _slot_variant() -> dict:
    out = {}
    r = rd.reading("slot_extent")
    for n in ch8_tables.SLOT_COUNTS:
        d = pm.doublets(pm.slotted_disc_model(n, slot_r_min_m=r.variant if n else None)).set_index("order")
        for k in range(2, 9):
            out[(n, k)] = (float(d.loc[k, "f1_hz"]), float(d.loc[k, "f2_hz"]), float(d.loc[k, "split_hz"]))
    return out


def _reading_text(key, role) -> str:
    if key == "primary":
        return "primary"
    r = rd.reading(key)
    return f"{r.label}: {r.variant_text}" if role == "variant" else f"{r.label}: context {r.context}"


@disk_cached(ignore=("executor",))
def _compute(executor=None) -> CauseEvidence:
    jobs = rd.variant_jobs()
    items = [tuple(sorted(o.items())) for _, _, o in jobs]
    if executor is None:
        mesh = cv.mesh_verdicts(24.0, levels=MESH_LEVELS, with_pads=MESH_WITH_PADS)
        metrics = [rd.reading_families(i) for i in items]
        res_full = pm.run_cases(pm.study_cases(form="full"))
    else:
        f_mesh = executor.submit(cv.mesh_verdicts, 24.0, MESH_LEVELS, MESH_WITH_PADS)
        f_metrics = [executor.submit(rd.reading_families, i) for i in items]
        res_full = pm.run_cases(pm.study_cases(form="full"), executor=executor)
        metrics = [f.result() for f in f_metrics]
        mesh = f_mesh.result()
    full = {7: ch7_tables.all_tables("full"), 8: ch8_tables.all_tables(res_full)}
    return CauseEvidence(readings=[(k, role, _reading_text(k, role), m) for (k, role, _), m in zip(jobs, metrics)],
                         slot_variant=_slot_variant(), full=full, mesh=family_verdicts(mesh))


@cached_copy(maxsize=1)
def _cached() -> CauseEvidence:
    return _compute()


def cause_evidence(executor=None) -> CauseEvidence:
    """The evidence of every cause (see the module docstring); a copy, safe to change.

    Serially (``executor=None``) it is computed once per process and cached; over an
    executor (two worker processes: a few minutes on a loaded 2-core machine) it is
    computed afresh.
    """
    return copy.deepcopy(_cached() if executor is None else _compute(executor))


# ----------------------------------------------------------------------------- row values
_MODE_ITEM = {"first unstable K_c": 0, "last unstable K_c": 1, "max real part as sigma/2pi": 2,
              "frequency at onset": 3, "frequency at last unstable K_c": 4}
_CH7_MODE = re.compile(r"^(?:Ks = (?P<ks>2\.4|240): )?mode (?P<m>[A-G]): (?P<item>.+)$")
_CH7_COUNT = re.compile(r"^(?:number of significant unstable modes|Ks = (?P<ks>2\.4|240): number of unstable modes)$")


def _ks_key(ks) -> str:
    return "ks24" if ks is None else f"ks{ks}"


def _ch7_value(table, q, m):
    """Our value of a Ch 7 row of ``table_7_1`` / ``support`` from a reading's metrics (KeyError: not mapped)."""
    if table not in ("table_7_1", "support"):
        raise KeyError(q)
    c = _CH7_COUNT.match(q)
    if c:
        return float(m[_ks_key(c["ks"])]["n_significant"])
    if q == "Ks = 240: largest real part (sigma/2pi)":
        return m["ks240"]["re_max"]
    if q == "largest real part lower at Ks = 240 than at 24 (1 = holds)":
        return float(claims.trend(m["ks24"]["re_max"], m["ks240"]["re_max"]) == "lower")
    x = _CH7_MODE.match(q)
    if not x:
        raise KeyError(q)
    fam = m[_ks_key(x["ks"])].get(x["m"])
    if x["item"] == "has an unstable counterpart (1 = yes)":
        return float(fam is not None)
    if x["item"] not in _MODE_ITEM:
        raise KeyError(q)
    return None if fam is None else float(fam[_MODE_ITEM[x["item"]]])


@cached_copy(maxsize=1)
def _slot_quantities() -> dict:
    p = published(8)
    out = {}
    for key, r in p[p["group"] == "table8_4"].iterrows():
        m = re.match(r"t84_s(\d+)_o(\d+)_(f[12])$", key)
        out[str(r["quantity"])] = (int(m[1]), int(m[2]), {"f1": 0, "f2": 1}[m[3]])
    for key in ("sep4_6d", "sep6_6d", "sep12_6d", "s6_sep_fig"):
        out[str(p.loc[key, "quantity"])] = (int(p.loc[key, "slots"]), 6, 2)
    return out


def _with_value(r: Row, v) -> Row:
    return dataclasses.replace(r, ours=v, no_counterpart=False, stand_in=False, reason="")


def _status_with(r: Row, v) -> str:
    if v is None or not np.isfinite(float(v)):
        return "differs"
    return _with_value(r, float(v)).match


def _same(a, b) -> bool:
    if a is None or b is None:
        return a is None and b is None
    return bool(np.isclose(float(a), float(b), rtol=1e-5, atol=1e-9))  # rows keep 6 significant digits


def _fmt(v, unit) -> str:
    if v is None:
        return "none"
    return f"{float(v):.4g}" + (f" {unit}" if unit and unit != "-" else "")


def _reading_cause(ch, table, r, tables, ev, errors):
    """(True, evidence) if a reading brings ``r`` within tolerance."""
    m = _AS_SIGMA.match(r.quantity)
    if m:
        twin = [x for x in tables[ch][table].rows if x.quantity == f"{m['head']} as sigma/2pi"]
        if twin and twin[0].status == "reproduced":
            return True, (f"real-part convention: read as sigma/2pi (the thesis's most likely form) the same "
                          f"number is reproduced (ours {_fmt(twin[0].ours, r.unit)})")
        return False, ""
    if ch == 8 and table == "slots" and r.quantity in _slot_quantities():
        n, k, i = _slot_quantities()[r.quantity]
        v = ev.slot_variant[(n, k)][i]
        if _status_with(r, v) == "reproduced":
            return True, f"reading {rd.reading('slot_extent').variant_text}: ours {_fmt(v, r.unit)} (reproduced)"
        return False, ""
    if ch != 7:
        return False, ""
    try:
        prim = _ch7_value(table, r.quantity, ev.readings[0][3])
    except KeyError:
        return False, ""
    if not _same(prim, r.ours):
        errors.append((ch, table, r.quantity, prim, r.ours))
        return False, ""
    for key, role, text, met in ev.readings[1:]:
        if role != "variant" or met["error"]:
            continue
        v = _ch7_value(table, r.quantity, met)
        if _status_with(r, v) == "reproduced":
            return True, f"reading '{key}' ({text}): ours {_fmt(v, r.unit)} (reproduced)"
    return False, ""


def _mesh_cause(ch, table, r, ev):
    f = row_family(ch, table, r.quantity)
    if f and f in ev.mesh and ev.mesh[f][0] in MESH_CAUSE_VERDICTS:
        v, finest = ev.mesh[f]
        return True, f"family {f} is {v} on the Convergence page (finest mesh: {finest})"
    return False, ""


def _model_form_cause(ch, table, r, ev):
    t = ev.full.get(ch, {}).get(table)
    hit = [x for x in (t.rows if t else []) if x.quantity == r.quantity and x.counted]
    if hit and hit[0].status == "reproduced":
        return True, f"full model: ours {_fmt(hit[0].ours, r.unit)} (reproduced)"
    return False, ""


def _conflict_cause(ch, table, r, tables):
    for c in CONFLICTS:
        if c.chapter != ch or c.table != table or not re.search(c.pattern, r.quantity):
            continue
        if c.other is None:
            return True, f"{c.statement} (ours {_fmt(r.ours, r.unit)}, printed {_fmt(r.thesis, r.unit)})"
        how, t2, pat = c.other
        other = [x for x in tables[ch][t2].rows if re.search(pat, x.quantity) and x.counted]
        if not other:
            raise ValueError(f"conflict {c.pattern!r}: no row {pat!r} in chapter {ch} table {t2!r}")
        o = other[0]
        if how == "twin" and o.status == "reproduced":
            return True, f"{c.statement}: under it ours is {_fmt(o.ours, o.unit)} (reproduced)"
        if how == "thesis" and not _same(o.thesis, r.thesis) and r.ours is not None \
                and _status_with(dataclasses.replace(r, thesis=o.thesis), r.ours) == "reproduced":
            return True, f"{c.statement}: ours {_fmt(r.ours, r.unit)} is within tolerance of {_fmt(o.thesis, r.unit)}"
    return False, ""


def explain(tables: dict, evidence: CauseEvidence) -> pd.DataFrame:
    """One row per counted ``differs`` row of ``tables`` (``{chapter: {name: ComparisonTable}}``).

    Returns
    -------
    DataFrame
        ``chapter, table, quantity, unit, thesis, ours, cause, evidence, causes`` (every
        cause whose evidence holds, in :data:`CAUSES` order).  ``attrs['mapping_errors']``:
        rows whose reading value recomputed on the primary variant is not the row's own.
    """
    out, errors = [], []
    for ch in sorted(tables):
        for name, t in tables[ch].items():
            for r in t.rows:
                if not r.counted or r.status != "differs":
                    continue
                found = {}
                for cause, test in (("reading", lambda: _reading_cause(ch, name, r, tables, evidence, errors)),
                                    ("mesh", lambda: _mesh_cause(ch, name, r, evidence)),
                                    ("model form", lambda: _model_form_cause(ch, name, r, evidence)),
                                    ("thesis inconsistent", lambda: _conflict_cause(ch, name, r, tables))):
                    ok, why = test()
                    if ok:
                        found[cause] = why
                cause = next(iter(found), "unexplained")
                out.append({"chapter": ch, "table": name, "quantity": r.quantity, "unit": r.unit,
                            "thesis": r.thesis, "ours": r.ours, "cause": cause,
                            "evidence": found.get(cause, "none of the declared causes holds"),
                            "causes": ", ".join(found) or "unexplained"})
    frame = pd.DataFrame(out, columns=["chapter", "table", "quantity", "unit", "thesis", "ours", "cause",
                                       "evidence", "causes"])
    frame.attrs["mapping_errors"] = errors
    return frame


def cause_counts(explained: pd.DataFrame) -> pd.DataFrame:
    """Rows per chapter (index) and cause (columns, :data:`CAUSES` order) of :func:`explain`."""
    chapters = sorted(CHAPTERS)
    counts = explained.groupby(["chapter", "cause"]).size().unstack(fill_value=0) if len(explained) else None
    frame = pd.DataFrame(0, index=pd.Index(chapters, name="chapter"), columns=list(CAUSES))
    if counts is not None:
        frame.loc[counts.index, counts.columns] = counts.to_numpy()
    return frame.astype(int)


def clear_caches() -> None:
    """Empty this module's caches (the next call recomputes)."""
    for f in (_cached, _slot_quantities):
        f.cache_clear()
