"""Table 7.1 and §7.3.2: the unstable K_c and frequency ranges and largest real parts per thesis mode.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from squeal.chapters.ch7.rows import (
    NEAREST,
    NO_MODE,
    SIGNIFICANT_SIGMA_ANSYS,
    TWO_PI,
    WHY_FREQ,
    WHY_KC,
    WHY_REAL,
    count_row,
    freq_row,
    kc_row,
    nearest_eig,
    published7,
    real_row,
    with_stand_in,
)
from squeal.thesis import letters
from squeal.thesis.matching import mode_matches, thesis_episodes, thesis_sweep
from squeal.validation import claims
from squeal.validation.published import published, unstable_range
from squeal.validation.table import ComparisonTable, Row, compare

__all__ = ["thesis_boxes", "table_7_1", "support_table", "largest_growth", "support_trend", "family_table"]


# ----------------------------------------------------------------------------- sweeps
#: Id prefix in ``data/ch7_published.csv`` of the modes of each support stiffness (MN/m).
_RANGE_PREFIX = {24.0: "", 2.4: "ks2_", 240.0: "ks240_"}


def thesis_boxes(ks_mn: float = 24.0) -> dict:
    """The thesis's unstable K_c and frequency range of each mode at ``ks_mn`` (Table 7.1, §7.3.2).

    Parameters
    ----------
    ks_mn : float
        2.4, 24 or 240 MN/m (the thesis's runs).

    Returns
    -------
    dict
        ``{letter: (kc_lo, kc_hi, f_lo, f_hi)}`` in MN/m and Hz
        (:func:`squeal.validation.published.unstable_range`; a single printed
        value is a range of zero width), the grey boxes of the root-locus figures.

    Raises
    ------
    ValueError
        A support stiffness the thesis has no letters for.

    Examples
    --------
    >>> thesis_boxes(240.0)
    {'G': (200.0, 250.0, 3500.0, 3600.0), 'F': (400.0, 600.0, 9262.0, 9496.0)}
    """
    ks = float(ks_mn)
    if ks not in _RANGE_PREFIX:
        raise ValueError(f"ks_mn must be one of {sorted(_RANGE_PREFIX)} MN/m (the thesis's runs), got {ks_mn!r}")
    return {m: unstable_range(7, f"{_RANGE_PREFIX[ks]}{m}_") for m in letters.MODES_AT[ks]}


def _range_values(e):
    return dict(kc_lo=e["kc_first"], kc_hi=e["kc_last"], f_lo=e["f_first_hz"], f_hi=e["f_last_hz"],
                re_max=e["max_sigma_ansys"], re_sigma=e["max_sigma"], kc_at_max=e["kc_at_max"])


def _range_stand_ins(ks_mn, keys, have, form):
    """Our nearest-frequency eigenvalues at the thesis's first (and last) unstable K_c."""
    sw = thesis_sweep(ks_mn, form=form)
    kc_lo = published7(keys["kc_lo"])[0]
    kc_hi = published7(keys["kc_hi"])[0] if have["kc_hi"] else kc_lo
    s_lo = nearest_eig(sw, kc_lo, published7(keys["f_lo"])[0])
    s_hi = nearest_eig(sw, kc_hi, published7(keys["f_hi"])[0]) if have["f_hi"] else s_lo
    return dict(f_lo=s_lo.imag / TWO_PI, f_hi=s_hi.imag / TWO_PI, re_max=s_lo.real / TWO_PI, re_sigma=s_lo.real)


#: (value, published key suffix, quantity, row maker, reason) of one thesis mode's range rows.
_RANGE_ITEMS = (("kc_lo", "kc_lo", "first unstable K_c", kc_row, WHY_KC),
                ("kc_hi", "kc_hi", "last unstable K_c", kc_row, WHY_KC),
                ("f_lo", "f_lo", "frequency at onset", freq_row, WHY_FREQ),
                ("f_hi", "f_hi", "frequency at last unstable K_c", freq_row, WHY_FREQ),
                ("re_max", "re_max", "max real part as sigma/2pi", real_row, WHY_REAL),
                ("re_sigma", "re_max", "max real part as sigma", real_row,
                 {"*": "the same real part read as sigma (1/s), the other convention"}),
                ("kc_at_max", "kc_at_max", "K_c of the max real part", kc_row, WHY_KC))


def _range_rows(ks_mn, letter, prefix, label, form):
    """K_c / frequency / real-part rows of one thesis mode (Table 7.1 or §7.3.2).

    A matched mode is compared on its unstable episode.  A mode without
    counterpart gets ``differs`` (no counterpart) rows for every published
    number, and stand-in rows with our nearest-frequency eigenvalue at the
    thesis's K_c (first unstable K_c for the onset and the maximum, last for
    the end) for its frequencies and real parts (not counted).
    """
    p = published(7)
    e = mode_matches(ks_mn, form=form).get(letter)
    keys = {k: prefix + k for k in ("kc_lo", "kc_hi", "f_lo", "f_hi", "re_max", "kc_at_max")}
    have = {k: v in p.index for k, v in keys.items()}
    ours = _range_values(e) if e is not None else {}
    stand = {} if e is not None else _range_stand_ins(ks_mn, keys, have, form)
    near = label.replace("mode", "nearest mode to")
    rows = []
    for item, k, lab, maker, why in _RANGE_ITEMS:
        if have[k]:
            rows += with_stand_in(maker, f"{label} {letter}: {lab}", keys[k], ours.get(item), why, NO_MODE,
                                   stand.get(item), f"{near} {letter}: {lab}", NEAREST)
    return rows


def _exists_row(ks_mn, letter, label, form):
    e = mode_matches(ks_mn, form=form).get(letter)
    p = published(7)
    src = p[(p["mode"] == letter) & np.isclose(p["ks_mn_per_m"], ks_mn)]["provenance"].iloc[0]
    return Row(f"{label} {letter}: has an unstable counterpart (1 = yes)", 1.0,
               0.0 if e is None else 1.0, kind="claim", source=src,
               reason={"reproduced": "an unstable mode of ours is within 8 % in frequency",
                       "differs": NO_MODE}, unit="-")


def _significant(ks_mn, form):
    ep = thesis_episodes(ks_mn, form=form)
    return int(np.sum(ep["max_sigma_ansys"] >= SIGNIFICANT_SIGMA_ANSYS))


def table_7_1(form: str = "reduced") -> ComparisonTable:
    """Table 7.1 (K_s = 24 MN/m): K_c range, frequency range and maximum real part per mode.

    Parameters
    ----------
    form : {'reduced', 'full'}
        The coupled model's form (:data:`squeal.thesis.forms.FORMS`): the as-run
        superelements (primary) or every FE DOF.

    Returns
    -------
    ComparisonTable
    """
    rows = [count_row("number of significant unstable modes", "n_significant_ks24", _significant(24.0, form),
                     {"*": f"episodes with max sigma/2pi >= {SIGNIFICANT_SIGMA_ANSYS:g} 1/s "
                           "(the thesis: A, C, D, E, F)"})]
    for m in "ABCDEF":
        rows.append(_exists_row(24.0, m, "mode", form))
        rows += _range_rows(24.0, m, f"{m}_", "mode", form)
    return compare("Table 7.1: unstable modes, Ks = 24 MN/m (thesis 50 MN/m grid)", rows)


def support_table(form: str = "reduced") -> ComparisonTable:
    """§7.3.2, Figs 7.8-7.9: the sweeps at K_s = 2.4 and 240 MN/m and the K_s trend.

    Parameters
    ----------
    form : {'reduced', 'full'}
        The coupled model's form (:data:`squeal.thesis.forms.FORMS`): the as-run
        superelements (primary) or every FE DOF.

    Returns
    -------
    ComparisonTable
    """
    rows = [count_row("Ks = 2.4: number of unstable modes", "ks2_n_unstable", _significant(2.4, form),
                     {"*": f"significant episodes (max sigma/2pi >= {SIGNIFICANT_SIGMA_ANSYS:g} 1/s)"})]
    for m in "ACF":
        rows.append(_exists_row(2.4, m, "Ks = 2.4: mode", form))
        rows += _range_rows(2.4, m, f"ks2_{m}_", "Ks = 2.4: mode", form)
    rows.append(count_row("Ks = 240: number of unstable modes", "ks240_n_unstable", _significant(240.0, form),
                         {"*": f"significant episodes (max sigma/2pi >= {SIGNIFICANT_SIGMA_ANSYS:g} 1/s)"}))
    for m in "GF":
        rows.append(_exists_row(240.0, m, "Ks = 240: mode", form))
        rows += _range_rows(240.0, m, f"ks240_{m}_", "Ks = 240: mode", form)
    ep240 = thesis_episodes(240.0, form=form)
    rows.append(real_row("Ks = 240: largest real part (sigma/2pi)", "ks240_re_max",
                        ep240["max_sigma_ansys"].max() if len(ep240) else 0.0, WHY_REAL))
    w = support_trend(form)
    v, src = published7("ks_trend")
    why = {"lower": "stiffer supports lower the largest growth rate",
           "higher": "the largest growth rate rises with Ks",
           "within tolerance": "the two largest growth rates differ by less than the real-part tolerance: "
                               "no evidence of a trend either way"}[w]
    rows.append(Row("largest real part lower at Ks = 240 than at 24 (1 = holds)", v, float(w == "lower"),
                    kind="claim", source=src, reason={"*": why}, unit="-"))
    return compare("Sec 7.3.2, Figs 7.8-7.9: support stiffness Ks = 2.4 and 240 MN/m", rows)


def largest_growth(ks_mn: float, form: str = "reduced") -> float:
    """Largest sigma/2pi (1/s) of any unstable episode in 2-11 kHz over the K_c sweep at ``ks_mn``.

    Parameters
    ----------
    ks_mn : float
        Support stiffness per pad, MN/m.
    form : {'reduced', 'full'}
        The coupled model's form (:data:`squeal.thesis.forms.FORMS`): the as-run
        superelements (primary) or every FE DOF.

    Returns
    -------
    float
        sigma/2pi, 1/s (0 without unstable episode).
    """
    ep = thesis_episodes(ks_mn, form=form)
    return float(ep["max_sigma_ansys"].max()) if len(ep) else 0.0


def support_trend(form: str = "reduced") -> str:
    """§7.3.2 / §9.1 (v) on ``form``: :func:`squeal.validation.claims.trend` from 24 to 240 MN/m.

    Parameters
    ----------
    form : {'reduced', 'full'}
        The coupled model's form (:data:`squeal.thesis.forms.FORMS`): the as-run
        superelements (primary) or every FE DOF.

    Returns
    -------
    str
        'lower', 'higher' or 'within tolerance'.
    """
    return claims.trend(largest_growth(24.0, form), largest_growth(240.0, form))


def family_table(ks_mn: float = 24.0) -> pd.DataFrame:
    """Each thesis letter's matched episode on the reduced and the full model, side by side.

    Columns (model, quantity): the K_c range (MN/m) and frequency range (Hz) of the episode and its
    largest sigma/2pi (1/s), "-" without counterpart; a row "significant" counts the episodes
    whose sigma/2pi reaches :data:`~squeal.chapters.ch7.rows.SIGNIFICANT_SIGMA_ANSYS`.
    """
    rows = []
    for form in ("reduced", "full"):
        ep = thesis_episodes(ks_mn, form=form)
        for m, e in mode_matches(ks_mn, form=form).items():
            rows.append({"model": form, "letter": m,
                         "Kc (MN/m)": "-" if e is None else f"{e.kc_first:.0f}-{e.kc_last:.0f}",
                         "f (Hz)": "-" if e is None else f"{e.f_first_hz:.0f}-{e.f_last_hz:.0f}",
                         "max sigma/2pi (1/s)": None if e is None else round(e.max_sigma_ansys, 1)})
        rows.append({"model": form, "letter": "significant",
                     "Kc (MN/m)": str(int((ep.max_sigma_ansys >= SIGNIFICANT_SIGMA_ANSYS).sum()))})
    return pd.DataFrame(rows).pivot(index="letter", columns="model").swaplevel(axis=1).sort_index(axis=1)
