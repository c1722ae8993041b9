"""§7.3.1, Figs 7.5-7.6: the eigenvalues at K_c = 100, 150, 200 MN/m against the thesis's s-plane plots.
"""

from __future__ import annotations

import numpy as np

from squeal.chapters.ch7.rows import (
    NEAREST,
    NO_MODE,
    TWO_PI,
    WHY_FREQ,
    WHY_KC,
    WHY_REAL,
    branch_eig,
    count_row,
    freq_row,
    kc_row,
    nearest_eig,
    no_counterpart_row,
    published7,
    real_row,
    with_stand_in,
)
from squeal.thesis import coupled_analysis as ca
from squeal.thesis.matching import mode_matches, thesis_episodes, thesis_sweep
from squeal.validation.published import published
from squeal.validation.table import ComparisonTable, compare

__all__ = ["splane_table"]


def _n_unstable(ks_mn, kc_mn, form):
    sw = thesis_sweep(ks_mn, form=form)
    t = sw.table
    pt = int(np.argmin(np.abs(sw.values - kc_mn * 1e6)))
    g = t[(t["point"] == pt) & t["unstable"] & (t["f_hz"] >= ca.BAND_HZ[0])
          & (t["f_hz"] <= ca.BAND_HZ[1])]
    return len(g)


def _splane_values(sw, e, kc, items):
    """``{item: (value, why missing)}`` of our matched mode and its partner at ``kc``."""
    if e is None:
        return {i: (None, NO_MODE) for i in items}
    out = {}
    hit = ca.episode_eig(sw, e, kc * 1e6)
    own = None if hit is None else hit[0]
    why = "our matched branch has no eigenvalue at this K_c"
    out["f"] = (None if own is None else own.imag / TWO_PI, why)
    out["re"] = (None if own is None else own.real / TWO_PI, why)
    if {"pair_re", "pair_f"} & set(items):
        sp = branch_eig(sw, int(e["partner"]), kc)
        why = "our matched mode has no coalescing partner" if int(e["partner"]) < 0 else \
            "our partner branch has no eigenvalue at this K_c"
        out["pair_re"] = (None if sp is None else sp.real / TWO_PI, why)
        out["pair_f"] = (None if sp is None else sp.imag / TWO_PI, why)
    return out


def _splane_stand_ins(sw, kc, key):
    """Our nearest-frequency eigenvalues to the thesis mode and its partner at ``kc``."""
    p = published(7).index
    s = nearest_eig(sw, kc, published7(f"{key}_f")[0])
    sp = nearest_eig(sw, kc, published7(f"{key}_pair_f")[0] if f"{key}_pair_f" in p else published7(f"{key}_f")[0])
    return {"f": s.imag / TWO_PI, "re": s.real / TWO_PI, "pair_re": sp.real / TWO_PI,
            "pair_f": sp.imag / TWO_PI}


_SPLANE_ITEMS = (("f", "frequency", freq_row, WHY_FREQ), ("re", "real part", real_row, WHY_REAL),
                 ("pair_re", "partner real part", real_row, {"*": "real part of the branch our mode coalesces with"}),
                 ("pair_f", "partner frequency", freq_row, WHY_FREQ))


def _splane_mode_rows(sw, m, kc, e):
    """Rows of thesis mode ``m`` at ``kc``: matched values, or no-counterpart and stand-in rows."""
    key = f"{m}{kc}"
    items = [it for it in _SPLANE_ITEMS if f"{key}_{it[0]}" in published(7).index]
    ours = _splane_values(sw, e, kc, [it[0] for it in items])
    stand = _splane_stand_ins(sw, kc, key)
    rows = []
    for item, lab, maker, why in items:
        value, what = ours[item]
        rows += with_stand_in(maker, f"mode {m} at {kc} MN/m: {lab}", f"{key}_{item}", value, why,
                               what, stand[item], f"nearest mode to {m} at {kc} MN/m: {lab}", NEAREST)
    return rows


def splane_table(form: str = "reduced") -> ComparisonTable:
    """§7.3.1, Figs 7.5-7.6: eigenvalues at K_c = 100, 150, 200 MN/m (K_s = 24 MN/m).

    Our value for a thesis mode is the eigenvalue of the matched branch at that
    K_c (stable or not), its partner the matched episode's coalescing branch.
    A thesis mode without counterpart (B) gets ``differs`` (no counterpart)
    rows, and our nearest-frequency eigenvalues are shown beside them as
    stand-in rows (not counted).  Real parts as sigma/2pi.

    Parameters
    ----------
    form : {'reduced', 'full'}
        The coupled model's form (:data:`squeal.thesis.forms.FORMS`): the as-run
        superelements (primary) or every FE DOF.

    Returns
    -------
    ComparisonTable
    """
    sw = thesis_sweep(24.0, form=form)
    mm = mode_matches(24.0, form=form)
    first = thesis_episodes(24.0, form=form)["kc_first"].min()
    rows = [kc_row("lowest K_c with an unstable mode", "kc_lowest_unstable", first, WHY_KC)
            if np.isfinite(first) else no_counterpart_row(kc_row, "lowest K_c with an unstable mode", "kc_lowest_unstable",
                                              "none of our modes is unstable")]
    for kc in (100, 150, 200):
        rows.append(count_row(f"number of unstable modes at {kc} MN/m", f"n_unstable_kc{kc}",
                             _n_unstable(24.0, kc, form), {"*": "count of unstable eigenvalues in 2-11 kHz on our sweep"}))
        for m in "ABC":
            if f"{m}{kc}_f" in published(7).index:
                rows += _splane_mode_rows(sw, m, kc, mm.get(m))
    return compare("Sec 7.3.1, Figs 7.5-7.6: eigenvalues at Kc = 100, 150, 200 MN/m (Ks = 24 MN/m; "
                   "real parts as sigma/2pi)", rows)
