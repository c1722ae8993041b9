"""§4.3: the disc's FE, reduced and experimental frequencies, its variants and the Guyan reduction.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from squeal.chapters.caching import cached_copy
from squeal.chapters.ch4.models import disc_no_rotary, thesis_disc
from squeal.chapters.ch4.rows import (
    BAND_HZ,
    ORDERS,
    experiment_key,
    experimental_frequencies,
    published4,
    published_row,
)
from squeal.thesis.components import (
    DiscModel,
)
from squeal.validation.published import published
from squeal.validation.table import ComparisonTable, compare

__all__ = ["diametral_frequencies", "disc_frequency_frame", "disc_fe_table", "disc_reduced_table",
           "disc_variants", "disc_guyan", "clear_caches"]


# --------------------------------------------------------------------------- disc
def diametral_frequencies(model: DiscModel, band_hz=(1000.0, 15500.0), orders=ORDERS,
                          modes=None) -> pd.Series:
    """Frequency (Hz) of the lowest mode with n nodal diameters and no nodal circle, per order n.

    ``modes`` (e.g. Guyan modes of the model) replaces the model's own band
    solution.  Orders not found in the band are NaN.
    """
    m = model.modes(*band_hz) if modes is None else modes
    cl = model.classify_shapes(m.shapes)
    out = {}
    for n in orders:
        sel = (cl.order == n) & (cl.nodal_circles == 0)
        out[n] = float(m.freq_hz[sel].min()) if np.any(sel) else np.nan
    return pd.Series(out, name="freq_hz", dtype=float).rename_axis("order")


def disc_frequency_frame() -> pd.DataFrame:
    """2D-8D: thesis FE (Fig 4.7, Table 8.4), ours on the thesis mesh (full, Guyan), experiment."""
    p = published(4)
    full = diametral_frequencies(thesis_disc(), BAND_HZ)
    red = disc_guyan()["guyan_hz"]
    rows = []
    for n in ORDERS:
        rows.append(dict(order=f"{n}D", thesis_fe_hz=p.loc[f"disc_fe_{n}d", "value"],
                         thesis_t84_hz=p.loc["disc_fe_6d_t84", "value"] if n == 6
                         else p.loc[f"disc_fe_{n}d", "value"],
                         ours_hz=full[n], ours_guyan_hz=red[n],
                         experiment_hz=p.loc[experiment_key(n), "value"]))
    df = pd.DataFrame(rows).set_index("order")
    df["ours_vs_thesis_pct"] = 100 * (df["ours_hz"] / df["thesis_fe_hz"] - 1)
    df["ours_vs_exp_pct"] = 100 * (df["ours_hz"] / df["experiment_hz"] - 1)
    df["thesis_vs_exp_pct"] = 100 * (df["thesis_fe_hz"] / df["experiment_hz"] - 1)
    return df


def _n_diametral(model, band):
    m = model.modes(*band)
    cl = model.classify_shapes(m.shapes)
    return int(np.unique(cl.order[(cl.order >= 2) & (cl.nodal_circles == 0)]).size)


def disc_fe_table() -> ComparisonTable:
    """§4.3.2 / Fig 4.7: diametral frequencies of the simplified disc on the thesis mesh."""
    f = diametral_frequencies(thesis_disc(), BAND_HZ)
    rows = []
    why = {"reproduced": "same mesh, material and pinned inner edge as SUBDISC; the two 4-node "
                         "shells (our DKQ plate, ANSYS STIF63) differ by O(h^2)",
           "*": "outside the same-mesh tolerance"}
    for n in ORDERS:
        v, src = published4(f"disc_fe_{n}d")
        rows.append(published_row(f"{n}D, 6 deg mesh", v, f[n], "freq_component", src, why, "Hz"))
        if n == 6:
            v, src = published4("disc_fe_6d_t84")
            rows.append(published_row("6D, 6 deg mesh (Table 8.4 value)", v, f[n], "freq_component", src,
                             "Fig 4.7e prints 6518 Hz, Table 8.4 6578 Hz for the same plain disc; "
                             "ours lies nearer 6518", "Hz"))
    v, src = published4("disc_fe_n_diametral")
    rows.append(published_row("diametral orders (no nodal circle) in 1-14 kHz", v,
                     _n_diametral(thesis_disc(), BAND_HZ), "count", src,
                     "2D ... 8D; 9D lies just above 14 kHz", "-", sig=1))
    return compare("Disc on the thesis mesh (Fig 4.7): thesis FE vs ours", rows)


def disc_reduced_table() -> ComparisonTable:
    """Fig 4.7 against our Guyan reduction onto the SUBDISC masters (the thesis's reduced method)."""
    g = disc_guyan()
    rows = []
    for n in ORDERS:
        v, src = published4(f"disc_fe_{n}d")
        rows.append(published_row(f"{n}D, reduced (300 UZ masters)", v, g.loc[n, "guyan_hz"], "freq_component",
                         src, {"*": "Guyan reduction onto the deck's UZ masters raises each diametral "
                                    f"frequency by {g.loc[n, 'shift_pct']:.2f} %"}, "Hz"))
    return compare("Disc, reduced like the thesis (reduced Householder ~ Guyan): thesis FE vs ours", rows)


# --------------------------------------------------------------------------- disc variants and Guyan
_DISC_VARIANTS = {
    "deck (E 120 GPa, rho 7520, nu 0.3, pinned)": {},
    "rho 7250 kg/m3 (text §8.7)": {"rho": 7250.0},
    "nu 0.25 (Ch 5 / Table 6.2)": {"nu": 0.25},
    "clamped inner edge": {"inner_edge": "clamped"},
    "uniform 10.2 mm": {"thickness_m": 0.0102},
    "no rotary inertia in the shell mass": "no_rotary",
}


@cached_copy(maxsize=1)
def disc_variants() -> pd.DataFrame:
    """2D-8D of labelled disc variants on the thesis mesh, with the deviation from Fig 4.7 (%)."""
    p = published(4)
    th = pd.Series({f"{n}D": float(p.loc[f"disc_fe_{n}d", "value"]) for n in ORDERS})
    exp = experimental_frequencies()
    rows = []
    for name, kw in _DISC_VARIANTS.items():
        model = disc_no_rotary(60, 1) if kw == "no_rotary" else thesis_disc(**kw)
        f = diametral_frequencies(model, (1000.0, 15500.0))
        fr = pd.Series({f"{n}D": f[n] for n in ORDERS})
        dev = 100 * (fr / th - 1)
        rows.append(dict(variant=name, **fr.to_dict(),
                         max_abs_dev_3d8d_pct=float(dev.drop("2D").abs().max()),
                         dev_2d_pct=float(dev["2D"]),
                         max_abs_vs_exp_pct=float((100 * (fr / exp - 1)).abs().max())))
    return pd.DataFrame(rows).set_index("variant")


@cached_copy(maxsize=1)
def disc_guyan() -> pd.DataFrame:
    """Full vs Guyan-reduced (300 UZ masters of SUBDISC) diametral frequencies of the thesis disc."""
    d = thesis_disc()
    g = d.guyan_modes(d.master_dofs(), *BAND_HZ)
    full = diametral_frequencies(d, BAND_HZ)
    red = diametral_frequencies(d, BAND_HZ, modes=g)
    df = pd.DataFrame({"full_hz": full, "guyan_hz": red})
    df["shift_pct"] = 100 * (df["guyan_hz"] / df["full_hz"] - 1)
    df.attrs["n_masters"] = int(d.master_index(d.master_dofs()).size)
    df.attrs["n_full_band"] = len(d.modes(*BAND_HZ))
    df.attrs["n_guyan_band"] = len(g)
    return df


def clear_caches() -> None:
    """Empty this module's caches (the next call recomputes)."""
    for f in (disc_variants, disc_guyan):
        f.cache_clear()
