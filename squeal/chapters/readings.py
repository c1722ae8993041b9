r"""The open model readings of the thesis and how much each one matters (Ch 4, 7, 8).

Several things the thesis's results depend on are not fixed by its text and
decks alone: a node coordinate that breaks the pad's mirror symmetry, a real
constant set that is never defined, the substructuring of the coupled run, the
direction of the pad friction force, the elided abutment springs, the disc's
membrane DOFs and the radial extent of the slots.  Each is a
:class:`Reading`: the primary choice (decided on the thesis's own evidence --
text, deck geometry -- before its effect was seen, unless ``decided`` says
otherwise) and one alternative.

:func:`readings_study` changes one reading at a time from the primary model
and reports its effect on the numbers that carry the book's verdicts:

* the Table 7.1 families A-F found at K_s = 24 MN/m and their K_c ranges
  (matching rule of :func:`squeal.thesis.matching.episode_letters`);
* the §7.3.2 results: the families found at K_s = 2.4 MN/m (A, C, F) and at
  K_s = 240 MN/m (G, F), and whether thesis mode B is found at 24 MN/m;
* the §8.3 smallest critical mu at K_c = 300 MN/m (exact onsets,
  :func:`squeal.chapters.ch8.studies.critical_value`);
* the Table 8.4 splits of the 6D doublet for 4, 6 and 12 slots.

Every variant runs the same sweeps as the chapters (the thesis's 50 MN/m K_c
grid, mu in 0.025 steps) on the projection basis; a variant point that fails
is reported in the ``error`` column, never dropped.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import pandas as pd

from squeal.chapters.caching import disk_cached
from squeal.chapters.ch8 import studies as pm
from squeal.io.data import load_table
from squeal.io.deck import unpaired_back_face_nodes
from squeal.thesis import coupled_analysis as ca
from squeal.thesis.matching import episode_letters
from squeal.validation import claims

__all__ = [
    "reading_row",
    "unpaired_back_face_nodes",
    "Reading",
    "READINGS",
    "reading",
    "variant_options",
    "reading_metrics",
    "reading_families",
    "variant_jobs",
    "disc_splits",
    "readings_study",
    "thesis_row",
    "SPLIT_SLOTS",
    "support_claim_text",
]

#: Slot counts of Table 8.4 whose 6D split the study reports.
SPLIT_SLOTS = (4, 6, 12)
_MU_GRID = tuple(np.round(np.arange(0.0, 0.7001, 0.025), 3))
_FAMILIES = {24.0: "ABCDEF", 2.4: "ACF", 240.0: "GF"}


@dataclass(frozen=True)
class Reading:
    """One open reading of the thesis.

    Attributes
    ----------
    key : str
        Short name.
    label : str
        What is read.
    option : str
        The option of :func:`squeal.thesis.coupled.coupled_model` it sets
        (``'slot_r_min_m'`` is an option of :func:`squeal.chapters.ch8.studies.slotted_disc_model`).
    primary, variant : object
        The option's value in the primary reading and in the alternative.
    primary_text, variant_text : str
        The two readings in words.
    evidence : str
        What decides the primary reading (thesis section, deck line).
    decided : str
        ``'on thesis evidence'`` (before its effect was seen), or a
        statement of what was chosen after seeing an effect.
    context : dict
        Other options the comparison needs (e.g. the full form for a
        reading that only exists in the full model).
    """

    key: str
    label: str
    option: str
    primary: object
    variant: object
    primary_text: str
    variant_text: str
    evidence: str
    decided: str = "on thesis evidence"
    context: dict = field(default_factory=dict)


READINGS = (
    Reading("node_838", "pad node 838 (and copies)", "pad_nodes", "primary", "literal",
            "theta = 57 deg (mirror of node 16)", "theta = 60 deg as printed",
            "Appendix II lines 3659 / 4008: 60 deg breaks the pad's mirror symmetry by 3 deg and "
            "repeats node 848 of the line above (a copying slip); data/transcription_fixes.csv"),
    Reading("mirror_nodes", "pad nodes 842, 1042, 1048", "pad_nodes", "primary", "mirror",
            "as printed (off the mirror pattern by 1 deg, 0.5 mm, 1.33 deg)",
            "moved onto the mirror pattern",
            "small offsets without a slip signature: the printed values stand (Appendix II 3663, 3677, 3683)"),
    Reading("support", "support stiffness K_s per pad", "support_mode", "total", "per_node",
            "each pad's springs sum to K_s (24 MN/m both)",
            "deck spring count: each spring K_s/20 (outboard 1.5 K_s)",
            "the real constant set of the springs is never defined (R,10 lines 3852/4174); "
            "the text governs: '24 MN/m for both' (§7.2) and 'total stiffness K_s' (§7.3.2)"),
    Reading("components", "substructuring of the coupled run", "form", "reduced", "full",
            "Guyan superelements on the deck masters (as run)", "full FE DOFs of disc and pads",
            "§7.2: the reduced (substructured) pad and disc models are coupled; deck M commands"),
    Reading("friction_frame", "direction of the pad friction force", "pad_friction_frame",
            "literal", "tangential",
            "global Y (friction-face nodes not rotated)", "tangential (e_theta at each node)",
            "NROTAT in the pad decks selects only ground nodes (lines 3853, 4175)"),
    Reading("abutment_nodes", "nodes of the abutment springs", "abutment_nodes", "ear_end",
            "ear_outer", "ear-end nodes 1, 2 / 1040, 1042", "next pair 2, 3 / 1042, 1044",
            "elided in the STABILITY deck; §8.4 (line 2926): two nodes at each ear end; the "
            "extreme-theta nodes carry UX/UY masters (3892-3893)"),
    Reading("disc_membrane", "disc membrane DOFs and disc-side friction", "disc_inplane", False, True,
            "left out (SUBDISC masters are UZ only)", "kept, with the disc-side friction row",
            "deck M commands of SUBDISC (lines 3566-3570); exists only in the full model",
            context={"form": "full"}),
    Reading("disc_points", "interface pairing rule", "disc_points", "deck", "beneath",
            "the deck's node-to-node pairs (each friction-face node to its disc node)",
            "each friction-face node to the disc point beneath it (bilinear interpolation)",
            "the STABILITY deck couples pad and disc by MATRIX27 elements between node pairs "
            "(Appendix II lines 4503-4529); the deck's pairs are the model as run"),
    Reading("slot_extent", "radial extent of the slots (Table 8.4)", "slot_r_min_m", None, 0.0895,
            "every ring of the rubbing annulus (r >= 78.5 mm)", "only the rings under the pad face "
            "(r >= 89.5 mm)", "§8.8: slots 'in the disc surface', rings not stated",
            decided="primary on evidence; variant examined after seeing its effect"),
)


def reading(key: str) -> Reading:
    """The :class:`Reading` named ``key``."""
    for r in READINGS:
        if r.key == key:
            return r
    raise ValueError(f"unknown reading {key!r}; valid: {[r.key for r in READINGS]}")


def _primary_options() -> dict:
    return {r.option: r.primary for r in READINGS if r.option != "slot_r_min_m"}


def variant_options(key: str | None) -> dict:
    """Coupled-model options of the primary model with only reading ``key`` changed.

    ``None`` gives the primary model itself; a reading's ``context`` options
    are applied to both sides of its comparison.
    """
    opts = _primary_options()
    if key is None:
        return opts
    r = reading(key)
    opts.update(r.context)
    if r.option != "slot_r_min_m":
        opts[r.option] = r.variant
    return opts


def _families(opts: dict, ks_mn: float) -> dict:
    sw = ca.sweep_kc(ca.THESIS_KC_N_PER_M, ks=ks_mn * 1e6, **opts)
    ep = ca.unstable_episodes(sw)
    lab = episode_letters(ep, ks_mn)
    out = {}
    for m in _FAMILIES[ks_mn]:
        j = lab.get(m)
        if j is None:
            out[m] = None
        else:
            e = ep.iloc[j]
            out[m] = (float(e["p_first"]) / 1e6, float(e["p_last"]) / 1e6,
                      float(e["max_sigma_ansys"]), float(e["f_first_hz"]), float(e["f_last_hz"]))
    out["n_significant"] = int(np.sum(ep["max_sigma_ansys"] >= pm.SIGNIFICANT_SIGMA_ANSYS))
    out["re_max"] = float(ep["max_sigma_ansys"].max()) if len(ep) else 0.0
    return out


def _min_critical_mu(opts: dict, kc: float = 300e6) -> float:
    case = pm.Case.make("mu", param="mu", values=_MU_GRID, kc=kc, onsets=True, **opts)
    res = pm.run_case(case)
    ep = res.significant()
    if not len(ep):
        return float("nan")
    p = np.where(np.isfinite(ep["p_onset"]), ep["p_onset"], ep["p_first"])
    return float(np.min(p))


@disk_cached()
def reading_families(options) -> dict:
    """The K_c-sweep part of :func:`reading_metrics` alone (no friction sweep; a picklable job).

    Returns
    -------
    dict
        ``ks24``, ``ks2.4``, ``ks240``: ``{letter: (kc_first, kc_last, max sigma/2pi,
        f_first_hz, f_last_hz) or None, 'n_significant': int, 're_max': float}`` (K_c in
        MN/m); ``error``: '' or the failure.
    """
    opts = dict(options)
    out = {"error": ""}
    try:
        for ks in (24.0, 2.4, 240.0):
            out[f"ks{ks:g}"] = _families(opts, ks)
    except Exception as exc:  # reported, never dropped
        out["error"] = f"{type(exc).__name__}: {exc}"
    return out


def reading_metrics(options) -> dict:
    """The study's numbers for one set of coupled-model options (a picklable job).

    Parameters
    ----------
    options : dict or tuple of (name, value)

    Returns
    -------
    dict
        :func:`reading_families` and ``mu_crit_min``: smallest critical mu at 300 MN/m;
        ``error``: '' or the failure.
    """
    out = reading_families(options)
    if out["error"]:
        return out
    try:
        out["mu_crit_min"] = _min_critical_mu(dict(options))
    except Exception as exc:  # reported in the table, never dropped
        out["error"] = f"{type(exc).__name__}: {exc}"
    return out


def disc_splits(slot_r_min_m=None, reduced: bool = False) -> dict:
    """6D split (Hz) of the slotted free disc for each of :data:`SPLIT_SLOTS` slots (Table 8.4).

    ``reduced=True`` takes the disc modes of the Guyan reduction onto the
    SUBDISC masters (UZ), as the thesis's substructure; otherwise the full
    shell model.
    """
    out = {}
    for n in SPLIT_SLOTS:
        disc = pm.slotted_disc_model(n, slot_r_min_m=slot_r_min_m)
        d = pm.doublets(disc, reduced=reduced).set_index("order")
        out[n] = float(d.loc[6, "split_hz"])
    return out


def _fmt_range(v):
    return "-" if v is None else f"{v[0]:g}-{v[1]:g}"


def reading_row(key: str, role: str, m: dict, splits: dict) -> dict:
    """One row of :func:`readings_study`: a reading's metrics as the table prints them.

    Parameters
    ----------
    key, role : str
        The reading's name and its role (``'primary'``, ``'variant'``, ...).
    m : dict
        :func:`reading_metrics` of the reading (with ``error`` set, the row
        carries only the error: a failing variant is reported, not dropped).
    splits : dict
        ``{slots: 6D frequency split (Hz)}`` of the slotted discs.

    Returns
    -------
    dict
    """
    row = {"reading": key, "role": role}
    if m.get("error"):
        row["error"] = m["error"]
        return row
    k24 = m["ks24"]
    row["families_ks24"] = "".join(x for x in "ABCDEF" if k24[x] is not None)
    for x in "ABCDEF":
        row[f"{x}_kc_mn"] = _fmt_range(k24[x])
    row["n_significant_ks24"] = k24["n_significant"]
    row["families_ks2.4"] = "".join(x for x in "ACF" if m["ks2.4"][x] is not None)
    row["families_ks240"] = "".join(x for x in "GF" if m["ks240"][x] is not None)
    for ks in ("2.4", "24", "240"):
        row[f"re_max_ks{ks}"] = round(m[f"ks{ks}"]["re_max"], 1)
    row["support_trend"] = claims.trend(m["ks24"]["re_max"], m["ks240"]["re_max"])
    row["mu_crit_min_kc300"] = round(m["mu_crit_min"], 3)
    for n, v in splits.items():
        row[f"split_6d_{n}slots_hz"] = round(v, 1)
    row["error"] = ""
    return row


def thesis_row() -> dict:
    """The thesis's own values of the study's columns (Table 7.1, §7.3.2, §8.3, Table 8.4)."""
    p7 = load_table("ch7_published").set_index("id")["value"]
    p8 = load_table("ch8_published").set_index("id")
    row = {"reading": "thesis", "role": "thesis", "families_ks24": "ABCDEF"}
    for x in "ABCDEF":
        row[f"{x}_kc_mn"] = f"{p7[f'{x}_kc_lo']:g}-{p7[f'{x}_kc_hi']:g}"
    row["n_significant_ks24"] = int(p7["n_significant_ks24"])
    row["families_ks2.4"], row["families_ks240"] = "ACF", "GF"
    for ks in ("2.4", "24", "240"):
        keys = {"2.4": [], "24": [f"{x}_re_max" for x in "ABCDEF"], "240": ["ks240_re_max"]}[ks]
        row[f"re_max_ks{ks}"] = max(float(p7[k]) for k in keys) if keys else float("nan")
    row["support_trend"] = "lower"
    row["mu_crit_min_kc300"] = float(p8.loc["mu_crit_min", "value"])
    for n in SPLIT_SLOTS:
        f1 = float(p8.loc[f"t84_s{n}_o6_f1", "value"])
        f2 = float(p8.loc[f"t84_s{n}_o6_f2", "value"])
        row[f"split_6d_{n}slots_hz"] = round(f2 - f1, 1)
    row["error"] = ""
    return row


def variant_jobs(keys=None) -> list:
    """``[(reading key, role, coupled-model options)]`` of the study: the primary model first.

    One job per reading of ``keys`` (default all) that is a coupled-model option (role
    ``'variant'``), preceded by its ``'context'`` job where it has a context.
    """
    keys = [r.key for r in READINGS] if keys is None else list(keys)
    for k in keys:
        reading(k)
    jobs = [("primary", "primary", variant_options(None))]
    for k in keys:
        r = reading(k)
        if r.option == "slot_r_min_m":
            continue
        if r.context:
            jobs.append((k, "context", dict(variant_options(None), **r.context)))
        jobs.append((k, "variant", variant_options(k)))
    return jobs


def readings_study(executor=None, keys=None) -> pd.DataFrame:
    """The effect of each reading alone on the verdict numbers (one row per model).

    Parameters
    ----------
    executor : concurrent.futures.Executor, optional
        Runs the variants' sweeps in parallel (``None``: serially).
    keys : iterable of str, optional
        Readings to vary (default all of :data:`READINGS`).

    Returns
    -------
    DataFrame
        Row ``thesis`` (the thesis's values, :func:`thesis_row`), row
        ``primary`` (every reading primary), then one row per reading
        with only that reading changed (``role`` 'variant'; a reading with a
        ``context`` also gets its own context row, ``role`` 'context').
        Columns: ``families_ks24`` (thesis letters with an unstable
        counterpart), ``<X>_kc_mn`` (their K_c range), ``n_significant_ks24``,
        ``families_ks2.4``, ``families_ks240``, ``re_max_ks<K>`` (the largest
        sigma/2pi at K_s = 2.4, 24, 240 MN/m), ``support_trend``
        (:func:`squeal.validation.claims.trend` from 24 to 240: the §9.1 (v)
        claim), ``mu_crit_min_kc300``,
        ``split_6d_<n>slots_hz``, ``error``.
    """
    keys = [r.key for r in READINGS] if keys is None else list(keys)
    jobs = variant_jobs(keys)
    items = [tuple(sorted(o.items())) for _, _, o in jobs]
    if executor is None:
        results = [reading_metrics(i) for i in items]
    else:
        futures = [executor.submit(reading_metrics, i) for i in items]
        results = [f.result() for f in futures]
    prim = _primary_options()
    base_splits = disc_splits(None, reduced=prim.get("form") == "reduced")
    rows = []
    for (k, role, o), m in zip(jobs, results):
        red = o.get("form") == "reduced"
        rows.append(reading_row(k, role, m, base_splits if red == (prim.get("form") == "reduced")
                         else disc_splits(None, reduced=red)))
    if "slot_extent" in keys:
        r = reading("slot_extent")
        row = dict(rows[0], reading="slot_extent", role="variant")
        for n, v in disc_splits(r.variant, reduced=prim.get("form") == "reduced").items():
            row[f"split_6d_{n}slots_hz"] = round(v, 1)
        rows.append(row)
    return pd.DataFrame([thesis_row()] + rows)


def support_claim_text(study: pd.DataFrame) -> str:
    """§9.1 (v) across the readings: which reading, changed alone, gives which trend (from ``study``).

    ``study``: a :func:`readings_study` table.  The trend is
    :func:`squeal.validation.claims.trend` from K_s = 24 to 240 MN/m (a difference
    within the real-part tolerance is no trend).
    """
    rows = study[study["role"].isin(["primary", "variant"])]
    rows = rows[rows["error"] == ""] if "error" in rows else rows
    prim = rows[rows["role"] == "primary"].iloc[0]
    parts = []
    for word in ("lower", "within tolerance", "higher"):
        keys = [f"{r['reading']} ({r['re_max_ks24']:.0f} to {r['re_max_ks240']:.0f} 1/s)"
                for _, r in rows[rows["role"] == "variant"].iterrows() if r["support_trend"] == word]
        if keys:
            parts.append(f"{word}: " + ", ".join(keys))
    return (f"On the primary model the largest growth rate goes from {prim['re_max_ks24']:.0f} to "
            f"{prim['re_max_ks240']:.0f} 1/s as K_s rises from 24 to 240 MN/m ({prim['support_trend']}). "
            "With one reading changed: " + "; ".join(parts) + ".")
