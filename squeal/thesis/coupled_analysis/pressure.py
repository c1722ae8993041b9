"""K_c as line pressure (the Ch 6 relation) and the pressure-frequency loci of Fig 7.17."""

from __future__ import annotations

import numpy as np
import pandas as pd

from squeal.io.data import load_table
from squeal.io.deferred import brentq
from squeal.thesis.coupled_analysis.sweeps import CoupledSweep
from squeal.thesis.interface_stiffness import thesis_contact_stiffness

__all__ = ["line_pressure_bar", "pressure_frequency"]

def line_pressure_bar(kc, relation="gw"):
    """Line pressure (bar) at which the Ch 6 contact stiffness equals ``kc`` (N/m).

    ``relation='gw'``: the inverse of :func:`squeal.thesis.interface_stiffness.thesis_contact_stiffness`
    (exact Greenwood–Williamson functions, not proportional to P), by
    Brent's method; ``'eq6.49'``: the thesis's linear fit K = 47.221 MN/m per
    bar (eq 6.49, as read in ``data/ch6_published.csv``), which the thesis used
    to convert K_c to line pressure for Fig 7.17.
    """
    kc_arr = np.atleast_1d(np.asarray(kc, float))
    if not np.all(np.isfinite(kc_arr)) or np.any(kc_arr <= 0):
        raise ValueError(f"kc must be finite and > 0 (N/m), got {kc!r}")
    if relation == "eq6.49":
        slope = float(load_table("ch6_published").set_index("id").loc["eq649_slope", "value"]) * 1e6
        out = kc_arr / slope
    elif relation == "gw":
        hi = 2000.0
        kmax = float(thesis_contact_stiffness(hi, allow_extreme=True))
        if np.any(kc_arr >= kmax):
            raise ValueError(f"kc must be below {kmax:.4g} N/m (K at {hi:g} bar)")
        out = np.array([brentq(lambda p, k=k: float(thesis_contact_stiffness(p, allow_extreme=True)) - k, 1e-6, hi,
                               xtol=1e-10) for k in kc_arr])
    else:
        raise ValueError(f"relation must be 'gw' or 'eq6.49', got {relation!r}")
    return float(out[0]) if np.ndim(kc) == 0 else out


def pressure_frequency(sw: CoupledSweep, branch: int, relation="gw") -> pd.DataFrame:
    """Line pressure (bar), frequency and stability of one branch along a K_c sweep (Fig 7.17)."""
    g = sw.branch(branch)
    kc = g["param"].to_numpy(float)
    ok = kc > 0
    return pd.DataFrame({"kc_mn_per_m": kc[ok] / 1e6, "p_bar": line_pressure_bar(kc[ok], relation),
                         "f_hz": g["f_hz"].to_numpy()[ok], "sigma_ansys": g["sigma_ansys"].to_numpy()[ok],
                         "unstable": g["unstable"].to_numpy()[ok]})
