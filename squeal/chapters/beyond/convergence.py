r"""Mesh convergence of the Chapter 7 unstable modes (issue 13, section 1).

The thesis could afford one coarse model (6-degree disc shells, 5 rings; 144
bricks per pad).  Here the model is refined (:func:`squeal.thesis.coupled.coupled_model`
``disc_refine`` = q: q x 60 segments and q x 5 rings; ``pad_refine`` = p:
every brick split p x p x p; interface pairs and nodal stiffnesses mapped
with the total K_c, the total force and the total K_s kept,
:mod:`squeal.fe.refine`) and the Table 7.1 sweep (K_s = 24 MN/m) and the
§7.3.2 sweeps (K_s = 2.4, 240 MN/m) are recomputed at each level.

Baseline
    The settled readings, i.e. the current defaults of ``coupled_model``
    (node 838 at 57 deg, ``support_mode='total'``, abutments ``'ear_end'``,
    ``distribution='thesis'``, mu = 0.4), with two choices the refinement
    forces: the **full** FE model (``form='full'``: on a refined mesh a
    Guyan reduction is a second approximation whose masters grow with the
    mesh) and ``disc_points='beneath'`` (each friction-face node coupled to
    the disc point beneath it, bilinear interpolation of the disc shell; the
    deck's node-to-node pairs exist only at pad level 1) at *every* level,
    so that the mesh is the only thing that changes.  The as-run model
    (reduced, deck pairs) and the full model with deck pairs are reported
    beside level 1 (:func:`baseline_families`), which separates the effect
    of the pairing rule from that of the mesh.

Families carry the Ch 7 letters: they are the significant episodes of the as-run model
(named by the letters of :func:`squeal.thesis.letters.label_episodes` there), followed model
by model -- full model with deck pairs, full model with disc points beneath (level 0), then
every refined level -- by :func:`follow_families` (same dominant order, nearest frequency,
one-to-one, a near-tie marked ambiguous, never decided); an episode first met on a later
model starts a family named by its frequency.

Verdict (:func:`verdict`, between the two finest levels)
    ``converged``: frequency within 1 % and max sigma/2pi within 10 %;
    ``artefact``: the family vanishes at a finer level, or its dominant
    circumferential order changes; ``drifting``: otherwise (also a family that
    appears only on the finest mesh); ``ambiguous``: its following or one of its
    episodes was cut at a near-tie; ``not on the full model``
    (:data:`NOT_ON_FULL_MODEL`): a Ch 7 family of the as-run model that the full
    model the ladder starts from does not have.  The letters each level's own matching gives are listed per
    level (``letter_L<k>``) for reference.  The observed
    convergence rate is :math:`\log_2(|f_1 - f_0| / |f_2 - f_1|)` over three
    levels refined by 2 each (NaN when it is not defined).

Cost (measured on the 2-core machine, build + 12-point projected K_c sweep per
level and K_s, with the symmetric-ordering basis of :mod:`squeal.solve.projection`):
the default ladder (disc x1, x2, x4, pads x1) takes about 30 s for Table 7.1 and
:func:`support_study`; the pad step (``with_pads=True``: disc x4 with pads 2 x 2 x 2,
24 342 DOF, the interface grows to 370 pairs) about 25 s more.
Results are cached per (level, K_s, options).
"""

from __future__ import annotations

import time

import numpy as np
import pandas as pd

from squeal.chapters.caching import cached_copy, disk_cached
from squeal.solve.tracking import gated_assignment
from squeal.thesis import coupled_analysis as ca
from squeal.thesis import letters
from squeal.thesis.coupled import coupled_model
from squeal.thesis.letters import MATCH_FREQ_GATE
from squeal.validation import claims

__all__ = ["clear_caches", "DISC_LADDER", "PAD_STEP", "FREQ_TOL", "REAL_TOL", "level_families",
           "convergence_table", "summarise", "verdict", "observed_rate", "baseline_families", "support_study",
           "mesh_dependence", "ORDER_MARGIN", "dominant_order", "level_model", "families_of",
           "mesh_verdicts", "follow_families", "CHAIN", "THESIS_LETTERS", "PAGE_WITH_PADS",
           "support_statements", "rests_on_sentence", "NOT_ON_FULL_MODEL"]

#: The verdict of a family of the as-run model (a Ch 7 letter) that reaches no level of the
#: ladder: the full model it starts from has no counterpart of it.
NOT_ON_FULL_MODEL = "not on the full model"

#: Refinement levels (disc_refine, pad_refine) of the default study: the disc x1, x2, x4.
DISC_LADDER = ((1, 1), (2, 1), (4, 1))
#: The pad step added by ``with_pads=True``: pads split 2 x 2 x 2 on the finest disc.
PAD_STEP = (4, 2)
#: Whether the book's Convergence page (and the mesh verdicts the chapter pages quote) add the pad step.
PAGE_WITH_PADS = True
#: Convergence tolerances between the two finest levels (issue 13): frequency, real part.
FREQ_TOL, REAL_TOL = 0.01, 0.10
_LETTERS = {24.0: "ABCDEF", 2.4: "ACF", 240.0: "GF"}


def observed_rate(values) -> float:
    """Observed order log2(|v1 - v0| / |v2 - v1|) of the last three values (h halved each time)."""
    v = np.asarray(values, float)
    if v.size < 3 or not np.all(np.isfinite(v[-3:])):
        return float("nan")
    d1, d2 = abs(v[-2] - v[-3]), abs(v[-1] - v[-2])
    if d1 == 0 or d2 == 0:
        return float("nan")
    return float(np.log2(d1 / d2))


def verdict(freq_hz, real_part, order=None, freq_tol=FREQ_TOL, real_tol=REAL_TOL) -> str:
    """``'converged'``, ``'drifting'`` or ``'artefact'`` of one family over the levels (coarse first).

    Parameters
    ----------
    freq_hz, real_part : sequence of float
        Per level; NaN where the family has no unstable episode.
    order : sequence of int, optional
        Dominant circumferential order per level (-1 / NaN: unknown).
    """
    f, re = np.asarray(freq_hz, float), np.asarray(real_part, float)
    if f.size < 2 or f.size != re.size:
        raise ValueError("need the same number (>= 2) of frequencies and real parts")
    seen = np.isfinite(f) & np.isfinite(re)
    if not seen.any():
        raise ValueError("the family has no episode at any level")
    first = int(np.argmax(seen))
    if not np.all(seen[first:]):
        return "artefact"                        # vanishes on a finer mesh
    if first >= f.size - 1:
        return "drifting"                        # appears only on the finest mesh: not settled
    if order is not None:
        o = np.asarray(order, float)
        o = o[seen & np.isfinite(o) & (o >= 0)]
        if o.size and np.any(o != o[-1]):
            return "artefact"
    df = abs(f[-1] - f[-2]) / f[-1]
    dre = abs(re[-1] - re[-2]) / max(abs(re[-1]), 1e-300)
    return "converged" if df <= freq_tol and dre <= real_tol else "drifting"


#: Two circumferential orders whose harmonic shares differ by less than this are a tie:
#: the dominant order is then unknown (-1) rather than the argmax of round-off.
ORDER_MARGIN = 0.02


def dominant_order(shares, margin=ORDER_MARGIN) -> int:
    """Order with the largest harmonic share, or -1 when the two largest are within ``margin``.

    Examples
    --------
    >>> dominant_order([0.1, 0.2, 0.6, 0.1]), dominant_order([0.0, 0.39, 0.38])
    (2, -1)
    """
    x = np.asarray(shares, float)
    if x.size < 2:
        return int(np.argmax(x)) if x.size else -1
    top = np.sort(x)[-2:]
    return -1 if top[1] - top[0] < margin else int(np.argmax(x))


def level_model(level, ks_mn=24.0, **options):
    """The coupled model of one refinement level ``(disc_refine, pad_refine)`` on the study's baseline."""
    ks = float(ks_mn) * 1e6
    q, p = level
    kw = dict(form="full", disc_points="beneath", disc_refine=q, pad_refine=p, ks=ks)
    kw.update(options)
    return coupled_model(**kw)


def level_families(level, ks_mn=24.0, **options) -> pd.DataFrame:
    """Significant unstable episodes of one level (cached; see :func:`_level_families`)."""
    return _level_cached(tuple(int(v) for v in level), float(ks_mn),
                         tuple(sorted(options.items()))).copy()


@cached_copy(maxsize=32, disk=True)
def _level_cached(level, ks_mn, options):
    return _level_families(level, ks_mn, **dict(options))


def _level_families(level, ks_mn=24.0, **options) -> pd.DataFrame:
    """Significant unstable episodes of one level's K_c sweep, with the thesis letter and order.

    Columns: ``disc_refine, pad_refine, n_dof, letter`` (thesis mode or ''),
    ``f_at_max_hz, f_mid_hz, kc_first_mn, kc_last_mn, max_sigma_ansys, order``
    (dominant circumferential order of the disc motion at the episode's
    maximum, :func:`squeal.thesis.coupled_analysis.disc_harmonics`; -1 where
    two orders tie within :data:`ORDER_MARGIN`), ``cut`` (the episode was cut
    at an ambiguous link, :func:`squeal.thesis.coupled_analysis.unstable_episodes`),
    ``seconds`` (build + sweep; a level loaded from the disk cache of tables,
    :func:`squeal.chapters.caching.cached_copy` with ``disk=True``, keeps the time of the
    run that computed it).
    """
    t0 = time.perf_counter()
    m = level_model(level, ks_mn, **options)
    sw = ca.sweep_kc(model=m)
    seconds = time.perf_counter() - t0
    return families_of(m, sw, level, ks_mn, seconds)


def families_of(m, sw, level, ks_mn=24.0, seconds=float("nan")) -> pd.DataFrame:
    """The rows of :func:`level_families` from a level's model and its K_c sweep.

    Separated from the sweep so that the same decisions can be rebuilt from a
    perturbed sweep (:func:`squeal.thesis.perturb.perturbed_sweep`).
    """
    ep = ca.unstable_episodes(sw)
    cols = ["disc_refine", "pad_refine", "n_dof", "letter", "f_at_max_hz", "f_mid_hz",
            "kc_first_mn", "kc_last_mn", "max_sigma_ansys", "order", "cut", "seconds"]
    if ep.empty:
        return pd.DataFrame(columns=cols)
    lab = {x.row: m_ for m_, x in letters.label_episodes(ep, ks_mn).items() if x.row is not None}
    rows = []
    for j, e in ep.iterrows():
        if letters.significance(e["max_sigma_ansys"]) != "yes":
            continue
        v = sw.vectors(int(e["point_at_max"]))[:, int(e["mode_at_max"])]
        rows.append(dict(disc_refine=level[0], pad_refine=level[1], n_dof=m.n_dof,
                         letter=lab.get(j, ""), f_at_max_hz=e["f_at_max_hz"],
                         f_mid_hz=0.5 * (e["f_first_hz"] + e["f_last_hz"]),
                         kc_first_mn=e["p_first"] / 1e6, kc_last_mn=e["p_last"] / 1e6,
                         max_sigma_ansys=e["max_sigma_ansys"],
                         order=dominant_order(ca.disc_harmonics(m, v)),
                         cut=bool(e["ambiguous_start"] or e["ambiguous_end"]), seconds=seconds))
    return pd.DataFrame(rows, columns=cols)


#: The models before the ladder, through which the Ch 7 letters are carried to level 0:
#: the as-run model of Ch 7 (reduced, deck pairs), then the full model with deck pairs.
CHAIN = (("as run (reduced, deck pairs)", dict(form="reduced", disc_points="deck")),
         ("full, deck pairs", dict(form="full", disc_points="deck")))
#: The thesis's mode letters (family names that are letters).
THESIS_LETTERS = tuple("ABCDEFG")
#: Decision margin of following a family from one model to the next (cost units).
FOLLOW_MARGIN = 0.005
#: Weight of the K_c term in following a family (a K_c range moves more with the mesh than a
#: frequency does), and the cost of leaving a family or an episode unmatched (a link is made
#: only when it costs less than twice this).
FOLLOW_KC_WEIGHT, FOLLOW_UNMATCHED = 0.1, 0.05


def _follow_cost(fam, d):
    """Cost and gates of following family ``fam`` to the episodes ``d`` of the next model."""
    f = d["f_at_max_hz"].to_numpy(float)
    k = 0.5 * (d["kc_first_mn"] + d["kc_last_mn"]).to_numpy(float)
    o = d["order"].to_numpy(float)
    df = np.abs(f - fam["f"]) / fam["f"]
    same = (o == fam["order"]) | (o < 0) | (fam["order"] < 0)
    cost = df + FOLLOW_KC_WEIGHT * np.abs(k - fam["kc"]) / letters.KC_SPAN_MN
    g, gm = MATCH_FREQ_GATE, letters.GATE_MARGIN_REL
    return cost, same & (df <= g), same & (df <= g + gm), same & (df <= g - gm)


def follow_families(chain: list[pd.DataFrame]) -> pd.DataFrame:
    """Families followed along a chain of models (coarse first): one name per physical mode.

    The families are the episodes of the first model, named by their thesis
    letter there (the Ch 7 letters when the chain starts from the as-run model,
    :data:`CHAIN`), else by their frequency.  From each model to the next,
    the families seen last are assigned one-to-one to the next model's episodes
    (:func:`squeal.solve.tracking.gated_assignment`) on
    ``|df|/f + 0.1 |dkc|/550 MN/m`` (a link only below 0.1), allowed within the 8 % frequency gate and
    only between episodes of the same dominant order (or an unknown one).  A
    link within :data:`FOLLOW_MARGIN` of another reading is not made: the
    family ends there, marked ``ambiguous``, and the episode starts a new one.
    Episodes left over start new families named by their frequency.  The
    letters a model's own matching would give (``letter``) are kept for
    reference, never used as names.

    Returns
    -------
    DataFrame
        ``family, level, letter, f_hz, max_sigma_ansys, order, ambiguous``, one
        row per family and model (NaN frequency where the family has no episode;
        ``ambiguous``: the link to this model was not made for want of margin,
        or the episode itself was cut at an ambiguous link).
    """
    fams = []
    for k, d in enumerate(chain):
        d = d.reset_index(drop=True)
        used = set()
        live = [f for f in fams if f["last"] == k - 1]
        if live and len(d):
            parts = [_follow_cost(f, d) for f in live]
            cost, allowed, cand, sure = (np.vstack([p[i] for p in parts]) for i in range(4))
            for i, j, amb in gated_assignment(cost, allowed, FOLLOW_MARGIN, cand, sure,
                                                 unmatched=FOLLOW_UNMATCHED):
                if amb:
                    live[i]["amb"].add(k)
                    continue
                r = d.loc[j]
                live[i].update(f=float(r["f_at_max_hz"]), kc=0.5 * (r["kc_first_mn"] + r["kc_last_mn"]),
                               order=int(r["order"]) if r["order"] >= 0 else live[i]["order"], last=k)
                live[i]["hits"][k] = r
                used.add(j)
        for j, r in d.iterrows():
            if j in used:
                continue
            name = (r["letter"] if k == 0 and r["letter"] else f"{r['f_at_max_hz'] / 1e3:.2f} kHz")
            if any(f["name"] == name for f in fams):
                name = f"{name} (from level {k})"
            fams.append(dict(name=name, f=float(r["f_at_max_hz"]), kc=0.5 * (r["kc_first_mn"] + r["kc_last_mn"]),
                             order=int(r["order"]), last=k, hits={k: r}, amb=set(), lettered=k == 0 and bool(r["letter"])))
    fams.sort(key=lambda f: (not f["lettered"], f["name"] if f["lettered"] else ""))
    rows = []
    for f in fams:
        for k in range(len(chain)):
            r = f["hits"].get(k)
            rows.append(dict(family=f["name"], level=k, letter="" if r is None else r["letter"],
                             f_hz=np.nan if r is None else r["f_at_max_hz"],
                             max_sigma_ansys=np.nan if r is None else r["max_sigma_ansys"],
                             order=int(r["order"]) if r is not None else -1,
                             ambiguous=k in f["amb"] or (r is not None and bool(r.get("cut", False)))))
    return pd.DataFrame(rows)


def convergence_table(ks_mn=24.0, levels=DISC_LADDER, with_pads=False, **options):
    """Per family: frequency and max sigma/2pi per level, observed rates and the verdict.

    Parameters
    ----------
    ks_mn : float
        Support stiffness (24: Table 7.1; 2.4, 240: §7.3.2).
    levels : sequence of (disc_refine, pad_refine)
        Coarse to fine (default :data:`DISC_LADDER`).
    with_pads : bool
        Append :data:`PAD_STEP` (pads 2 x 2 x 2; slow, see module docstring).
    **options
        Passed to ``coupled_model`` (beyond the baseline).

    Returns
    -------
    (table, per_level)
        ``table``: one row per family, ``family``, ``f_L<k>_hz``,
        ``re_L<k>`` (max sigma/2pi, 1/s) for each level k, ``order_L<k>``,
        ``rate_f``, ``rate_re`` (observed orders), ``df_last`` (relative
        frequency change between the two finest levels), ``dre_last``,
        ``verdict``; ``per_level``: the :func:`level_families` rows.
    """
    levels = list(levels) + ([PAD_STEP] if with_pads else [])
    per = [level_families(lv, ks_mn, **options) for lv in levels]
    chain = [level_families((1, 1), ks_mn, **kw) for _, kw in CHAIN]
    return summarise(per, levels, chain), pd.concat(per, ignore_index=True)


def summarise(per_level, levels, chain=()) -> pd.DataFrame:
    """The family table of :func:`convergence_table` from per-level episode tables (coarse first).

    ``per_level``: one DataFrame per level with columns ``letter``,
    ``f_at_max_hz``, ``kc_first_mn``, ``kc_last_mn``, ``max_sigma_ansys``,
    ``order`` (as :func:`level_families`); ``chain``: the same for the models
    through which the families are named before level 0 (:data:`CHAIN`; empty:
    named by the level-0 letters).  A family of the chain that reaches no
    level has the verdict ``'not on the full model'`` (:data:`NOT_ON_FULL_MODEL`); one whose following is cut at
    an ambiguous link on the ladder ``'ambiguous'``.
    """
    if len(per_level) != len(levels) or len(levels) < 2:
        raise ValueError("need one episode table per level and at least two levels")
    n0 = len(chain)
    tr = follow_families(list(chain) + list(per_level))
    rows = []
    for fam, g in tr.groupby("family", sort=False):
        g = g.sort_values("level")
        lad = g[g["level"] >= n0]
        f, re, o = (lad[c].to_numpy(float) for c in ("f_hz", "max_sigma_ansys", "order"))
        if not np.isfinite(f).any() and not (n0 and g["level"].iloc[0] == 0 and
                                             np.isfinite(g["f_hz"].iloc[0]) and g["letter"].iloc[0]):
            continue                        # a family of an intermediate model only
        row = {"family": fam}
        for k in range(len(levels)):
            row[f"f_L{k}_hz"], row[f"re_L{k}"], row[f"order_L{k}"] = f[k], re[k], int(o[k])
            row[f"letter_L{k}"] = lad["letter"].iloc[k]
        disc_only = [k for k, lv in enumerate(levels) if lv[1] == levels[0][1]]
        row["rate_f"] = observed_rate(f[disc_only])
        row["rate_re"] = observed_rate(re[disc_only])
        row["df_last"] = abs(f[-1] - f[-2]) / f[-1] if np.isfinite(f[-2:]).all() else np.nan
        row["dre_last"] = abs(re[-1] - re[-2]) / abs(re[-1]) if np.isfinite(re[-2:]).all() else np.nan
        if not np.isfinite(f).any():
            row["verdict"] = NOT_ON_FULL_MODEL
        elif lad["ambiguous"].any() or (n0 and g[g["level"] < n0]["ambiguous"].any()):
            row["verdict"] = "ambiguous"
        else:
            row["verdict"] = verdict(f, re, np.where(o < 0, np.nan, o))
        rows.append(row)
    table = pd.DataFrame(rows)
    table.attrs["levels"] = [tuple(lv) for lv in levels]
    table.attrs["baseline"] = ("settled readings (coupled_model defaults), form='full', "
                               "disc_points='beneath' at every level")
    return table


def baseline_families(ks_mn=24.0) -> pd.DataFrame:
    """Level-1 families on the as-run model, the full model with deck pairs, and the study baseline.

    ``family``: the name :func:`follow_families` gives along this chain (the Ch 7
    letter where the family starts on the as-run model); ``letter``: what each
    model's own matching would call it (kept for reference).
    """
    names = [name for name, _ in CHAIN] + ["full, disc points beneath (study level 0)"]
    dfs = [level_families((1, 1), ks_mn, **kw) for _, kw in CHAIN] + [level_families((1, 1), ks_mn)]
    tr = follow_families(dfs)
    out = []
    for k, (name, d) in enumerate(zip(names, dfs)):
        at = tr[(tr["level"] == k) & np.isfinite(tr["f_hz"])]
        fam = {float(f): n for f, n in zip(at["f_hz"], at["family"])}
        d = d.copy()
        d.insert(0, "family", [fam.get(float(f), "") for f in d["f_at_max_hz"]])
        d.insert(0, "model", name)
        out.append(d)
    return pd.concat(out, ignore_index=True)


def support_study(levels=DISC_LADDER, with_pads=False) -> pd.DataFrame:
    """§7.3.2 at each level: the largest max sigma/2pi at K_s = 2.4, 24, 240 MN/m and the trend.

    Columns ``disc_refine, pad_refine``, ``re_max_ks<K>`` (1/s), ``n_significant_ks<K>``,
    ``support_trend`` (:func:`squeal.validation.claims.trend` from 24 to 240 MN/m: a
    difference within the real-part tolerance is no trend), ``stiffer_lowers``
    (``support_trend == 'lower'``, the thesis's claim).
    """
    levels = list(levels) + ([PAD_STEP] if with_pads else [])
    rows = []
    for lv in levels:
        row = {"disc_refine": lv[0], "pad_refine": lv[1]}
        for ks in (2.4, 24.0, 240.0):
            d = level_families(lv, ks)
            row[f"re_max_ks{ks:g}"] = float(d["max_sigma_ansys"].max()) if len(d) else 0.0
            row[f"n_significant_ks{ks:g}"] = len(d)
        row["support_trend"] = claims.trend(row["re_max_ks24"], row["re_max_ks240"])
        row["stiffer_lowers"] = row["support_trend"] == "lower"
        rows.append(row)
    return pd.DataFrame(rows)


#: What each family verdict means for the thesis conclusion that rests on that family.
_RESTS_ON = {"converged": "physics", "artefact": "the coarse mesh", "drifting": "not settled",
             "ambiguous": "not settled", NOT_ON_FULL_MODEL: "the as-run model only"}


def mesh_dependence(table: pd.DataFrame, support: pd.DataFrame) -> pd.DataFrame:
    """Which results of Ch 7 rest on physics and which on the thesis's mesh.

    One row per family of ``table`` (:func:`convergence_table`) that carries a
    thesis letter on the coarsest level, plus one row for the §7.3.2 trend of
    ``support`` (:func:`support_study`).  ``rests_on`` is ``'physics'`` for a
    converged family (or a trend that holds at every level), ``'the coarse
    mesh'`` for an artefact (or a trend that changes with the level) and
    ``'not settled'`` for a drifting family.

    Returns
    -------
    DataFrame
        ``result, coarse mesh, finest mesh, verdict, rests_on``.
    """
    if not {"family", "verdict", "f_L0_hz"} <= set(table.columns):
        raise ValueError("table must be a convergence_table() result")
    last = max(int(c[3:-3]) for c in table.columns if c.startswith("f_L") and c.endswith("_hz"))
    rows = []
    for _, r in table.iterrows():
        if r["family"] not in THESIS_LETTERS:
            continue
        fine = (f"{r[f'f_L{last}_hz']:.0f} Hz, {r[f're_L{last}']:.1f} 1/s"
                if np.isfinite(r[f"f_L{last}_hz"]) else "no unstable episode")
        coarse = (f"{r['f_L0_hz']:.0f} Hz, {r['re_L0']:.1f} 1/s" if np.isfinite(r["f_L0_hz"])
                  else "no unstable episode")
        rows.append({"result": f"Table 7.1 mode {r['family']}",
                     "coarse mesh": coarse,
                     "finest mesh": fine, "verdict": r["verdict"],
                     "rests_on": _RESTS_ON[r["verdict"]]})
    words = support["support_trend"] if "support_trend" in support else \
        support["stiffer_lowers"].map({True: "lower", False: "higher"})
    same = words.nunique() == 1
    rows.append({"result": "§7.3.2, §9.1 (v): stiffer support (240 MN/m) lowers the largest growth rate",
                 "coarse mesh": words.iloc[0], "finest mesh": words.iloc[-1],
                 "verdict": "same at every level" if same else "changes with the mesh",
                 "rests_on": ("physics" if same and words.iloc[-1] != "within tolerance"
                              else "not settled" if words.iloc[-1] == "within tolerance"
                              else "the coarse mesh")})
    return pd.DataFrame(rows)


@disk_cached()
def mesh_verdicts(ks_mn=24.0, levels=DISC_LADDER, with_pads=PAGE_WITH_PADS) -> pd.DataFrame:
    """Each thesis letter's mesh verdict, for the chapter pages and the conclusions.

    One row per family of :func:`convergence_table` that is named by a thesis
    letter (the Ch 7 letters carried along :data:`CHAIN`): ``letter``,
    ``verdict`` (converged / drifting / artefact / ambiguous / not on the full model),
    ``rests_on`` (physics / the coarse mesh / not settled / the as-run model
    only) and ``finest`` (frequency and max sigma/2pi on the finest level).
    """
    table, _ = convergence_table(ks_mn, levels=levels, with_pads=with_pads)
    last = len(table.attrs["levels"]) - 1
    rows = []
    for _, r in table.iterrows():
        if r["family"] not in THESIS_LETTERS:
            continue
        f, re = r[f"f_L{last}_hz"], r[f"re_L{last}"]
        rows.append({"letter": r["family"], "verdict": r["verdict"], "rests_on": _RESTS_ON[r["verdict"]],
                     "finest": "no unstable episode" if not np.isfinite(f) else f"{f:.0f} Hz, {re:.1f} 1/s"})
    return pd.DataFrame(rows, columns=["letter", "verdict", "rests_on", "finest"])


#: How :func:`rests_on_sentence` words each category of ``rests_on``.
_RESTS_WORDS = {"physics": "rest on physics (they survive the refinement)",
                "the coarse mesh": "on the coarse mesh (they vanish or change order)",
                "not settled": "are not settled (still drifting, cut at an ambiguous link, or a trend "
                               "within tolerance)",
                "the as-run model only": "exist on the as-run model only (not on the full model "
                                         "the refinement starts from)"}


def rests_on_sentence(dep: pd.DataFrame) -> str:
    """One sentence counting the results of :func:`mesh_dependence` per ``rests_on`` category."""
    counts = dep["rests_on"].value_counts()
    parts = [f"**{counts[k]} {w}**" for k, w in _RESTS_WORDS.items() if counts.get(k, 0)]
    return f"Of the {len(dep)} results, " + ", ".join(parts[:-1]) + (" and " if len(parts) > 1 else "") \
        + parts[-1] + "."


def support_statements(support: pd.DataFrame) -> str:
    """The §9.1 (v) statement at every level of a :func:`support_study` table, one sentence each.

    The words are those of :func:`squeal.validation.claims.support_statement`.
    """
    return " ".join(
        f"Disc ×{q}, pads ×{p}: " + claims.support_statement(a, b, "this level")
        for q, p, a, b in zip(support["disc_refine"], support["pad_refine"], support["re_max_ks24"],
                              support["re_max_ks240"]))


def clear_caches() -> None:
    """Empty this module's caches (the next call recomputes)."""
    for f in (_level_cached,):
        f.cache_clear()
