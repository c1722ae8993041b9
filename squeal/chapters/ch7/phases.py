"""Table 7.2 / Fig 7.16: the phase relations of the normal displacements in mode C.
"""

from __future__ import annotations

import numpy as np

from squeal.chapters.ch7.rows import NO_MODE, TWO_PI, published7, six_figures
from squeal.thesis import coupled_analysis as ca
from squeal.thesis.matching import mode_matches, thesis_sweep
from squeal.validation.published import published
from squeal.validation.table import NO_COUNTERPART, ComparisonTable, Row, compare

__all__ = ["PHASE_KC_MN", "PHASE_GRID_MN", "thesis_phase_folds", "phase_table"]


# ----------------------------------------------------------------------------- phases
PHASE_KC_MN = (100.0, 150.0, 200.0, 250.0, 300.0, 350.0, 425.0)

PHASE_GRID_MN = tuple(sorted(set(np.arange(50.0, 601.0, 50.0)) | {425.0}))


def thesis_phase_folds(kc):
    """Phase folds (deg) of Table 7.2 at ``kc`` (MN/m), recomputed with atan2 from the printed components."""
    p = published(7)
    z = {}
    for n in ("in", "d", "out"):
        z[n] = complex(p.loc[f"p{kc:g}_{n}_re", "value"], p.loc[f"p{kc:g}_{n}_im", "value"])
    ph = {k: np.degrees(np.angle(v)) for k, v in z.items()}

    def fold(a, b):
        d = (ph[a] - ph[b] + 180.0) % 360.0 - 180.0
        return min(abs(d), 180.0 - abs(d))
    return {"in_out": fold("in", "out"), "in_disc": fold("in", "d"), "out_disc": fold("out", "d")}


_FOLDS = (("in_out", "fold_inboard_outboard_deg", "inboard vs outboard"),
          ("in_disc", "fold_inboard_disc_deg", "inboard vs disc"),
          ("out_disc", "fold_outboard_disc_deg", "outboard vs disc"))


def _phase_row(q, thesis, ours, src, reason):
    """A phase row (thesis value computed from Table 7.2; ``ours`` None: no counterpart)."""
    if ours is None:
        return Row(q, six_figures(thesis, 4), None, kind="phase", source=src, unit="deg", sig=3,
                   reason=f"{NO_COUNTERPART}: {reason}", no_counterpart=True)
    return Row(q, six_figures(thesis, 4), six_figures(ours, 4), kind="phase", source=src, unit="deg", sig=3, reason=reason)


def _mean_lag(ph):
    """Mean inboard-outboard fold over the unstable points of our mode C (None if it has none)."""
    uns = ph[ph["sigma"] > 1e-6 * np.abs(ph["sigma"] + 1j * ph["f_hz"] * TWO_PI)]
    return float(uns["fold_inboard_outboard_deg"].mean()) if len(uns) else None


def phase_table(form: str = "reduced") -> ComparisonTable:
    """Table 7.2 / Fig 7.16: phase relations of the normal displacements in mode C.

    Phases are recomputed with atan2 from the printed components (the printed
    angles mix quadrant conventions).  Compared: the *fold*
    ``min(|d|, 180 - |d|)`` of each phase difference d (distance from a
    standing, in- or anti-phase relation; 0 for a real, uncoupled mode), which
    does not depend on the eigenvector's global phase.  Nodes 4430 / 20520 / 14430.

    Parameters
    ----------
    form : {'reduced', 'full'}
        The coupled model's form (:data:`squeal.thesis.forms.FORMS`): the as-run
        superelements (primary) or every FE DOF.

    Returns
    -------
    ComparisonTable
    """
    sw = thesis_sweep(24.0, PHASE_GRID_MN, form)
    e = mode_matches(24.0, PHASE_GRID_MN, form).get("C")
    ph = None if e is None else ca.phase_study(sw, int(e["branch"]), np.array(PHASE_KC_MN) * 1e6).set_index("param")
    why = "fold = distance from an in/anti-phase relation (atan2 phases)" if e is not None else \
        f"of the thesis's mode C: {NO_MODE}"
    rows = []
    for kc in PHASE_KC_MN:
        th = thesis_phase_folds(kc)
        src = str(published(7).loc[f"p{kc:g}_in_re", "provenance"])
        for k, col, lab in _FOLDS:
            rows.append(_phase_row(f"{kc:g} MN/m: phase fold {lab}", th[k],
                                   None if ph is None else ph.loc[kc * 1e6, col], src, why))
    v, src = published7("pad_lag_deg")
    lag = None if ph is None else _mean_lag(ph)
    rows.append(_phase_row("mean inboard-outboard phase fold over the unstable points", v, lag, src,
                           "the thesis: about 43 deg throughout its unstable range" if lag is not None else
                           (why if ph is None else "our mode C is not unstable at any K_c of Table 7.2")))
    return compare("Table 7.2 / Fig 7.16: phases of the normal displacements in mode C "
                   "(nodes 4430, 20520, 14430)", rows)
