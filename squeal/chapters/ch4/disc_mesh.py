"""§4.3.1, Fig 4.3: the disc's angular study, mesh convergence, the Kirchhoff reference and the experiment.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from squeal.chapters.caching import cached_copy
from squeal.chapters.ch4.disc import diametral_frequencies, disc_frequency_frame
from squeal.chapters.ch4.models import disc_no_rotary, thesis_disc
from squeal.chapters.ch4.rows import (
    ANGLES_DEG,
    ORDERS,
    REFINEMENTS,
    claim_row,
    experiment_key,
    experimental_frequencies,
    published4,
    published_row,
)
from squeal.io import deck
from squeal.physics.analytic import annular_plate_frequencies
from squeal.thesis.components import (
    disc_radii_m,
)
from squeal.validation.table import ComparisonTable, compare

__all__ = ["disc_experiment_table", "angular_study", "angular_table", "convergence_study",
           "convergence_table", "kirchhoff_reference", "clear_caches"]


def disc_experiment_table() -> ComparisonTable:
    """§4.6, Table 4.2, Fig 4.6: the simplified disc against the experiment."""
    df = disc_frequency_frame()
    rows = []
    for n in ORDERS:
        e, src = published4(experiment_key(n))
        k = f"{n}D"
        rows.append(published_row(f"{k}: (FE - exp) / exp", df.loc[k, "thesis_vs_exp_pct"],
                         df.loc[k, "ours_vs_exp_pct"], "error_vs_exp_pp", f"Table 4.2; Fig 4.7 ({src})",
                         {"*": "the thesis's FE is 0.2-1.4 % from ours, so its offset from the "
                               "experiment carries over"}, "%", sig=3))
    e2, _ = published4("disc_exp_2d")
    e8, _ = published4("disc_exp_8d")
    v, src = published4("diff_2d_hz")
    rows.append(published_row("2D: experiment - FE", v, e2 - df.loc["2D", "ours_hz"], "error_vs_exp_hz", src,
                     {"*": "the thesis blames its boundary model; the simplified annulus, pinned at 68 mm "
                           "without the top hat, is too soft in 2D (the clamped variant overshoots, "
                           "see the variants)"}, "Hz", scale=e2))
    for key, n in (("diff_2d_pct", 2), ("diff_3d_pct", 3), ("diff_8d_pct", 8)):
        v, src = published4(key)
        rows.append(published_row(f"{n}D: |FE - exp| / exp", v, abs(df.loc[f"{n}D", "ours_vs_exp_pct"]),
                         "error_vs_exp_pp", src, "", "%", sig=3))
    v, src = published4("diff_8d_hz")
    stiff = 100 * (df.loc["8D", "ours_hz"] / convergence_study().loc["extrapolated", "8D"] - 1)
    rows.append(published_row("8D: FE - experiment", v, df.loc["8D", "ours_hz"] - e8, "error_vs_exp_hz", src,
                     f"the 6 deg mesh is {stiff:.1f} % stiffer than the converged shell in 8D "
                     "(convergence study): most of the 8D error is discretisation", "Hz", scale=e8))
    err = df["ours_vs_exp_pct"].abs()
    _, src = published4("claim_err_lt10")
    rows.append(claim_row("errors < 10 % except 2D and 3D", bool((err.drop(["2D", "3D"]) < 10).all()), src,
                       f"largest of 4D-8D: {err.drop(['2D', '3D']).max():.1f} %"))
    _, src = published4("claim_err_lt5_5d8d")
    hi = ["5D", "6D", "7D", "8D"]
    rows.append(claim_row("5D-8D errors < 5 %", bool((err.loc[hi] < 5).all()), src,
                       {"*": f"ours: {', '.join(f'{x:.1f}' for x in err.loc[hi])} %; the thesis's own "
                             f"numbers give {', '.join(f'{x:.1f}' for x in df.loc[hi, 'thesis_vs_exp_pct'].abs())} "
                             "%, so its 8D (5.5 %, quoted in the same section) breaks the claim too"}))
    return compare("Disc against the experiment (Table 4.2, §4.6)", rows)


# --------------------------------------------------------------------------- Fig 4.3 and convergence
@cached_copy(maxsize=1)
def angular_study() -> pd.DataFrame:
    """Fig 4.3: 2D-8D for 20, 15, 12, 10, 8, 6 degree segments (deck radial stations)."""
    rows = []
    for deg in ANGLES_DEG:
        m = thesis_disc(n_segments=360 // deg)
        f = diametral_frequencies(m, (1000.0, 15500.0))
        rows.append(dict(angle_deg=deg, n_segments=360 // deg, n_dof=m.n_dof,
                         **{f"{n}D": f[n] for n in ORDERS}))
    return pd.DataFrame(rows).set_index("angle_deg")


def angular_table() -> ComparisonTable:
    """The four statements of §4.3.1 about Fig 4.3, tested on our angular study."""
    a = angular_study()
    exp = experimental_frequencies()
    below = ["2D", "3D", "4D"]
    above = ["6D", "7D", "8D"]
    err = (a[exp.index] - exp).abs() / exp
    rows = []
    _, src = published4("claim_fig43_below")
    bad = [(d, k) for d in a.index for k in below if a.loc[d, k] >= exp[k]]
    rows.append(claim_row("below 5D, every angular definition under the experiment", not bad, src,
                       {"*": "exceptions: " + ", ".join(f"{k} at {d} deg" for d, k in bad) if bad else
                        "coarse meshes stiffen every mode, but 2D-4D stay below the experiment"}))
    _, src = published4("claim_fig43_above")
    bad = [(d, k) for d in a.index for k in above if a.loc[d, k] <= exp[k]]
    rows.append(claim_row("above 5D, every angular definition over the experiment", not bad, src,
                       "refinement lowers 6D-8D towards, but not below, the experiment" if not bad else
                       "exceptions: " + ", ".join(f"{k} at {d} deg" for d, k in bad)))
    _, src = published4("claim_fig43_converge")
    grow = [k for k in exp.index if not np.all(np.diff(err[k].to_numpy()) <= 1e-12)]
    rows.append(claim_row("refining the angle reduces the difference from experiment", not grow, src,
                       {"*": "our frequencies fall monotonically as the angle is refined (the DKQ shell "
                             "converges from above), which moves the orders that already lie below the "
                             "experiment further away: the differences of " + ", ".join(grow)
                             + " grow; the thesis's coarse STIF63 meshes must have been softer"}))
    _, src = published4("claim_fig43_best6")
    best = err.sum(axis=1).idxmin()
    rows.append(claim_row("the least total difference at 6 deg", best == 6, src,
                       f"sum of relative differences is smallest at {best} deg"))
    return compare("Angular definition (Fig 4.3, §4.3.1): the thesis's statements", rows)


@cached_copy(maxsize=1, disk=True)
def convergence_study() -> pd.DataFrame:
    """2D-8D on meshes refined q times in both directions (q x 60 segments, q x 5 rings).

    Adds a Richardson extrapolation from the two finest meshes assuming the
    O(h^2) rate of the shell (``extrapolated``).
    """
    rows = []
    for q in REFINEMENTS:
        m = thesis_disc(n_segments=60 * q, refine=q)
        f = diametral_frequencies(m, (1000.0, 11500.0))
        rows.append(dict(q=q, angle_deg=6 / q, n_rings=5 * q, n_dof=m.n_dof,
                         **{f"{n}D": f[n] for n in ORDERS}))
    df = pd.DataFrame(rows).set_index("q")
    qa, qb = REFINEMENTS[-2], REFINEMENTS[-1]
    r2 = (qb / qa) ** 2
    cols = [f"{n}D" for n in ORDERS]
    ext = (r2 * df.loc[qb, cols] - df.loc[qa, cols]) / (r2 - 1)
    df.loc["extrapolated"] = [np.nan, np.nan, np.nan] + ext.tolist()
    return df


def convergence_table() -> ComparisonTable:
    """A better disc model against the experiment (§4.3.1: the full brick model, Fig 4.6)."""
    c = convergence_study()
    conv = c.loc["extrapolated"]
    exp = experimental_frequencies()
    coarse = c.loc[1]
    rows = []
    v, src = published4("full_8d_hz")
    rows.append(published_row("8D: refined model - experiment", v, conv["8D"] - exp["8D"],
                     "error_vs_exp_hz", src,
                     "thesis: full brick disc with the top hat (1380 bricks); ours: the same shell "
                     "annulus converged (Richardson). Both put a better-resolved disc near +1-2.4 % "
                     "in 8D", "Hz", scale=exp["8D"]))
    v, src = published4("full_8d_pct")
    rows.append(published_row("8D: refined model, relative difference", v, 100 * (conv["8D"] / exp["8D"] - 1),
                     "error_vs_exp_pp", src, "", "%", sig=3))
    _, src = published4("claim_full_better")
    hi = ["5D", "6D", "7D", "8D"]
    closer = (conv[hi] - exp[hi]).abs() < (coarse[hi] - exp[hi]).abs()
    better = bool(closer.all())
    rows.append(claim_row("refined model closer to the experiment (5D-8D)", better, src,
                       {"*": "refinement lowers every frequency: closer for "
                             + ", ".join(closer.index[closer]) + ", farther for "
                             + ", ".join(closer.index[~closer]) + " (and 2D-4D), which the 6 deg mesh "
                             "already puts below the experiment; the thesis's full model also changed "
                             "the boundary (top hat), ours only the mesh"}))
    return compare("Converged disc against the experiment (§4.3.1, Fig 4.6)", rows)


@cached_copy(maxsize=1)
def kirchhoff_reference() -> pd.DataFrame:
    """Kirchhoff annular plate (uniform 10.2 mm, pinned at 68 mm, free at 120 mm) against the FE.

    The thesis disc has two thicknesses (8.3 mm inner ring, 10.2 mm rubbing
    surface), the analytical plate one, so the FE here is the *uniform*
    10.2 mm variant of the thesis mesh (6 degrees) and of the q = 4 mesh.
    Analytical frequencies from :func:`squeal.physics.analytic.annular_plate_frequencies`
    (simply supported inner edge, free outer edge; Kirchhoff theory without
    rotary inertia), so the FE here is assembled without the shell's rotary
    inertia too; ``rotary_inertia_pct`` is what the rotary inertia rho t^3/12
    of the default shell changes on the fine mesh (about -(k t)^2 / 24 with k
    the wavenumber: -2.7 % at 8D).
    """
    mat = deck.disc_deck().materials.loc[1]
    E, rho, nu = float(mat["E_pa"]), float(mat["rho_kg_m3"]), float(mat["nu_ansys_default"])
    a, b = float(disc_radii_m()[0]), float(disc_radii_m()[-1])
    t = 0.0102
    qf = REFINEMENTS[-1]
    fe6 = diametral_frequencies(disc_no_rotary(60, 1, t), (1000.0, 12500.0))
    fef = diametral_frequencies(disc_no_rotary(60 * qf, qf, t), (1000.0, 12500.0))
    fer = diametral_frequencies(thesis_disc(n_segments=60 * qf, refine=qf, thickness_m=t),
                                (1000.0, 12500.0))
    rows = []
    for n in ORDERS:
        fa = float(annular_plate_frequencies(a, b, t, E, nu, rho, n, inner="pinned", outer="free")[0])
        rows.append(dict(order=f"{n}D", kirchhoff_hz=fa, fe_6deg_hz=fe6[n], fe_fine_hz=fef[n],
                         err_6deg_pct=100 * (fe6[n] / fa - 1), err_fine_pct=100 * (fef[n] / fa - 1),
                         rotary_inertia_pct=100 * (fer[n] / fef[n] - 1)))
    return pd.DataFrame(rows).set_index("order")


def clear_caches() -> None:
    """Empty this module's caches (the next call recomputes)."""
    for f in (angular_study, convergence_study, kirchhoff_reference):
        f.cache_clear()
