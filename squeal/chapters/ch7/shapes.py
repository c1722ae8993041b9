"""§7.3.3, §7.4: the diametral content and disc node patterns of the unstable modes.
"""

from __future__ import annotations

import numpy as np

from squeal.chapters.ch7.rows import (
    NO_MODE,
    SIGNIFICANT_SIGMA_ANSYS,
    TWO_PI,
    freq_row,
    nearest_eig,
    no_counterpart_row,
    order_row,
    published7,
    published_row,
)
from squeal.thesis import coupled_analysis as ca
from squeal.thesis.matching import mode_matches, thesis_episodes, thesis_sweep
from squeal.validation.published import published
from squeal.validation.table import NO_COUNTERPART, ComparisonTable, Row, compare
from squeal.validation.tolerances import round_sig

__all__ = ["unstable_point", "unstable_mode", "shapes_table"]


# ----------------------------------------------------------------------------- shapes
def unstable_point(ks_mn, letter, kc_mn, form="reduced"):
    """(sweep, branch, kc in MN/m) of our matched mode at the thesis's K_c, or at its nearest unstable point.

    Parameters
    ----------
    ks_mn : float
        Support stiffness per pad, MN/m.
    letter : str
        Thesis mode.
    kc_mn : float
        The thesis's K_c, MN/m.
    form : {'reduced', 'full'}
        The coupled model's form (:data:`squeal.thesis.forms.FORMS`): the as-run
        superelements (primary) or every FE DOF.

    Returns
    -------
    tuple
        ``(sweep, branch or None, kc_mn)``: the sweep, our matched branch (None without
        counterpart) and the K_c it is taken at.
    """
    sw = thesis_sweep(ks_mn, form=form)
    e = mode_matches(ks_mn, form=form).get(letter)
    if e is None:
        return sw, None, kc_mn
    g = ca.episode_points(sw, e)            # the episode's own unstable points
    kcs = g["param"].to_numpy(float) / 1e6
    k = int(np.argmin(np.abs(kcs - kc_mn)))   # the first of two equally near points
    return sw, int(g["branch"].iloc[k]), float(kcs[k])


def unstable_mode(ks_mn, letter, kc_mn, form="reduced"):
    """``(model, s, v, kc_mn)``: our mode matched to ``letter`` at :func:`unstable_point` (Fig 7.B).

    The eigenvalue ``s`` (1/s) and vector ``v`` of the matched branch at the K_c it is
    taken at; raises ``KeyError`` for a letter without counterpart (callers check
    :func:`~squeal.thesis.matching.mode_matches` first).
    """
    sw, b, kc = unstable_point(ks_mn, letter, kc_mn, form)
    if b is None:
        raise KeyError(f"mode {letter}: no unstable counterpart of ours at Ks = {ks_mn:g} MN/m")
    s, v = sw.mode(b, value=kc * 1e6)
    return sw.model, s, v, kc


def _r_shape(kind, q, key, ours, reason, unit, **flags):
    return published_row(kind, q, key, None if ours is None else round_sig(ours, 4), reason, unit, sig=3, **flags)


def _nearest_vector(sw, kc, f_t):
    """(frequency, eigenvector) of our eigenvalue nearest ``f_t`` at ``kc``."""
    s_n = nearest_eig(sw, kc, f_t)
    pt = int(np.argmin(np.abs(sw.values - kc * 1e6)))
    g = sw.table[sw.table["point"] == pt]
    k = int(g["mode"].to_numpy()[np.argmin(np.abs(g["sigma"] + 1j * g["omega"] - s_n))])
    return s_n.imag / TWO_PI, sw.vectors(pt)[:, k]


def _order_rows(m, form):
    """Dominant diametral order of thesis mode ``m``: ours, or no counterpart and our nearest mode."""
    p = published(7)
    key = f"{m}_order"
    sw, b, kc = unstable_point(24.0, m, float(p.loc[key, "kc_mn_per_m"]), form)
    q = f"mode {m}: dominant disc diametral order"
    if b is not None:
        ours = ca.disc_nodal_pattern(sw.model, sw.mode(b, value=kc * 1e6)[1])["dominant_order"]
        return [order_row(q, key, float(ours),
                         {"*": f"largest circumferential harmonic (at {kc:g} MN/m)", "differs":
                          f"largest circumferential harmonic (at {kc:g} MN/m): another order, another mode"})]
    f_t = float(p[(p["mode"] == m) & (p["unit"] == "Hz") & (p["group"] == "table71")]["value"].iloc[0])
    f_n, vec = _nearest_vector(sw, kc, f_t)
    ours = ca.disc_nodal_pattern(sw.model, vec)["dominant_order"]
    return [no_counterpart_row(order_row, q, key, NO_MODE),
            order_row(f"nearest mode to {m}: dominant disc diametral order", key, float(ours),
                     {"*": f"our nearest mode ({f_n:.0f} Hz) at {kc:g} MN/m, stable or not; shown, not counted"},
                     stand_in=True)]


_PATTERN_ITEMS = (("nodes_out", "nodes_outside", "count"), ("antinodes_out", "antinodes_outside", "count"),
                  ("nodes_in", "nodes_inside", "count"), ("antinodes_in", "antinodes_inside", "count"),
                  ("nodes_total", "nodes_total", "count"), ("spacing_out", "spacing_outside_deg", "node_spacing"),
                  ("implied_order", "implied_order", "diametral_order"))

_EXP_ITEMS = (("nodes_out", "nodes_outside", "count"), ("antinodes_out", "antinodes_outside", "count"),
              ("spacing", "spacing_outside_deg", "node_spacing"))


def _pattern(m, kc_ref, form):
    sw, b, kc = unstable_point(24.0, m, kc_ref, form)
    return kc, None if b is None else ca.disc_nodal_pattern(sw.model, sw.mode(b, value=kc * 1e6)[1])


def _pattern_rows(m, kc_ref, form):
    """Node pattern of our mode ``m`` on the outer ring against §7.4 (no counterpart: differs)."""
    kc, pat = _pattern(m, kc_ref, form)
    rows = []
    for k, col, kind in _PATTERN_ITEMS:
        key = f"{m}_{k}"
        if key not in published(7).index:
            continue
        q = f"mode {m}: {k.replace('_', ' ')} (outer edge, 93 deg arc)"
        unit = "deg" if kind == "node_spacing" else "-"
        if pat is None:
            rows.append(_r_shape(kind, q, key, None, f"{NO_COUNTERPART}: {NO_MODE}", unit, no_counterpart=True))
        else:
            rows.append(_r_shape(kind, q, key, float(pat[col]),
                                 f"our mode at {kc:g} MN/m, outer ring, principal-phase real shape", unit))
    return rows


def _experiment_rows(m, kc_ref, pref, form):
    """Holographic fringes outside the caliper (Fieldhouse and Newcomb) against our mode ``m``."""
    kc, pat = _pattern(m, kc_ref, form)
    rows = []
    for k, col, kind in _EXP_ITEMS:
        q = f"experiment vs our mode {m}: {k.replace('_', ' ')}"
        unit = "deg" if kind == "node_spacing" else "-"
        if pat is None:
            rows.append(_r_shape(kind, q, f"{pref}_{k}", None, f"{NO_COUNTERPART} of the thesis's mode {m}: "
                                 f"{NO_MODE}", unit, no_counterpart=True))
        else:
            rows.append(_r_shape(kind, q, f"{pref}_{k}", float(pat[col]),
                                 "holographic fringes outside the caliper (Fieldhouse and Newcomb) vs our mode", unit))
    return rows


def _outboard_dominates(form):
    """1 if the outboard pad carries more kinetic energy than the inboard in every significant mode."""
    ep = thesis_episodes(24.0, form=form)
    sw = thesis_sweep(24.0, form=form)
    holds = 1.0
    for _, e in ep[ep["max_sigma_ansys"] >= SIGNIFICANT_SIGMA_ANSYS].iterrows():
        part = ca.participation(sw.model, sw.mode(int(e["branch"]), value=e["kc_at_max"] * 1e6)[1])
        share = part.drop_duplicates("component").set_index("component")["energy_share"]
        holds = min(holds, float(share["outboard"] > share["inboard"]))
    return holds


def shapes_table(form: str = "reduced") -> ComparisonTable:
    """§7.3.3, §7.4.1-7.4.2: diametral content and disc node patterns of the unstable modes.

    Each matched mode is taken at the thesis's K_c if it is unstable there,
    else at its nearest unstable K_c; real shape at the principal phase.  A
    thesis mode without counterpart gets ``differs`` (no counterpart) rows; its
    order is also shown for our nearest mode, as a stand-in (not counted).

    Parameters
    ----------
    form : {'reduced', 'full'}
        The coupled model's form (:data:`squeal.thesis.forms.FORMS`): the as-run
        superelements (primary) or every FE DOF.

    Returns
    -------
    ComparisonTable
    """
    rows = []
    for m in "ABDEF":
        rows += _order_rows(m, form)
    for m, kc_ref in (("C", 150.0), ("F", 500.0)):
        rows += _pattern_rows(m, kc_ref, form)
    for m, kc_ref, pref in (("C", 150.0, "exp_low"), ("F", 500.0, "exp_high")):
        rows += _experiment_rows(m, kc_ref, pref, form)
    e = mode_matches(24.0, form=form).get("C")
    q = "experiment low-pressure squeal frequency vs our mode C onset"
    rows.append(freq_row(q, "exp_low_squeal_hz", e["f_first_hz"],
                        {"*": "our mode C frequency at its first unstable K_c (the thesis's C: 7753 Hz)"})
                if e is not None else no_counterpart_row(freq_row, q, "exp_low_squeal_hz", f"of the thesis's mode C: {NO_MODE}"))
    v, src = published7("outboard_dominates")
    rows.append(Row("outboard pad moves more than inboard in every unstable mode (1 = holds)", v,
                    _outboard_dominates(form), kind="claim", source=src,
                    reason={"reproduced": "kinetic-energy share outboard > inboard for each significant mode",
                            "differs": "in at least one significant mode the inboard pad carries more energy"},
                    unit="-"))
    return compare("Sec 7.3.3, 7.4: disc diametral content and node patterns (Ks = 24 MN/m)", rows)
