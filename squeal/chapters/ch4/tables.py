r"""Chapter 4 replication: modal analysis of the disc and the pad, and the comparison tables.

Each ``*_table`` function recomputes one group of published Chapter 4 numbers
(``data/ch4_published.csv``) and returns a
:class:`squeal.validation.table.ComparisonTable`; the other functions give the
studies behind them (angular definition, converged mesh, Kirchhoff reference,
model variants, Guyan reduction, problem sizes, timings, the CalculiX
cross-check).  The notebook ``book/ch4_modal.ipynb`` prints them and
``tests/test_modal_tables.py`` asserts their statuses.

Models (:mod:`squeal.thesis.components`)
    the simplified disc of SUBDISC (60 x 6 degree segments, 5 rings of 4-node
    shells, inner periphery pinned) and the inboard pad of SUBPAD1 (144
    bricks), free-free, deck materials (E = 120 GPa, rho = 7520 kg/m^3 disc;
    207 GPa / 7725 kg/m^3 backplate; 8 GPa / 2500 kg/m^3 friction material;
    nu = 0.3).

Diametral frequency of order n
    the lowest mode (of an exact doublet) that
    :func:`squeal.solve.modal.disc_mode_order` classifies as n nodal diameters with
    no nodal circle (:func:`diametral_frequencies`).

Pad labels and pairing
    labels by the rule of :class:`squeal.thesis.components.PadModel`.  Our modes are paired
    with a list of thesis modes by :func:`pair_modes`: (i) a label that occurs
    exactly once in both lists pairs those two modes (the thesis suffix b of
    T2b is dropped: it only means the second T2); (ii) the modes left over pair
    in frequency order.  The experiment of Table 4.3 is paired with the thesis
    FE modes by the thesis's own labels (its Fig 4.13), and so with ours.

Reduction (thesis §4.2, §4.6)
    the thesis solved the disc and the pads with ANSYS's reduced Householder
    method onto the decks' master DOFs; our counterpart is the Guyan reduction
    onto the same masters (:meth:`squeal.thesis.components.ComponentModel.guyan_modes`),
    solved densely.  "Full" means the sparse eigen-solution of the whole model
    (the thesis's full subspace method).

Tolerances
    the kinds of ``data/tolerances.csv`` (:func:`squeal.validation.tolerances`,
    where each is justified): ``freq_component`` (3 %, the disc on the
    thesis's mesh), ``freq_pad`` (5 %), ``error_vs_exp_pp`` /
    ``error_vs_exp_pp_pad`` (3 / 5 points on (FE - exp) / exp) and their Hz
    forms ``error_vs_exp_hz`` / ``error_vs_exp_hz_pad`` (scaled by the
    experimental frequency), ``reduction_shift_pp``, ``count``, ``exact``,
    ``claim`` (``yes=1`` rows).

Counterparts and stand-ins
    a thesis pad mode whose partner by the pairing rule has another label
    (another type of mode by our label rule, e.g. the thesis's twisting T2
    against our in-plane IP) has no counterpart: its rows are ``differs``
    ("no counterpart"), and the comparison with the partner is shown as a
    stand-in row, not counted.
"""

from __future__ import annotations

import statistics
import time
from functools import partial

import numpy as np
import pandas as pd

from squeal.chapters.caching import cached_copy
from squeal.fe.assembly import assemble, cylindrical_frames
from squeal.io import deck
from squeal.io.export import ccx_available, inp_text, run_calculix
from squeal.physics.analytic import annular_plate_frequencies
from squeal.solve.modal import disc_mode_order
from squeal.solve.tracking import mac_matrix
from squeal.thesis.components import (
    DiscModel,
    PadModel,
    disc_mesh,
    disc_model,
    disc_radii_m,
    pad_mesh,
    pad_model,
    pad_model_backplate,
)
from squeal.validation.published import published, published_value
from squeal.validation.table import NO_COUNTERPART, ComparisonTable, Row, compare, row
from squeal.validation.tolerances import round_sig

__all__ = [
    "clear_caches",
    "base_label",
    "experimental_frequencies",
    "ANGLES_DEG",
    "REFINEMENTS",
    "ORDERS",
    "thesis_disc",
    "thesis_pad",
    "diametral_frequencies",
    "disc_frequency_frame",
    "disc_fe_table",
    "disc_reduced_table",
    "disc_experiment_table",
    "angular_study",
    "angular_table",
    "refined_radii",
    "convergence_study",
    "convergence_table",
    "kirchhoff_reference",
    "disc_variants",
    "disc_guyan",
    "pad_modes",
    "pair_modes",
    "pad_pairing",
    "pad_fe_table",
    "pad_reduction_table",
    "pad_experiment_table",
    "pad_variants",
    "pad_master_variants",
    "problem_sizes",
    "sizes_table",
    "solve_timings",
    "calculix_crosscheck",
    "all_tables",
    "supporting_tables",
]

#: angular definitions of the Fig 4.3 study (degrees per segment)
ANGLES_DEG = (20, 15, 12, 10, 8, 6)
#: refinement factors q of the converged-mesh study: q x 60 segments, each deck ring split in q
REFINEMENTS = (1, 2, 4)
#: diametral orders of Fig 4.7 / Table 4.2
ORDERS = (2, 3, 4, 5, 6, 7, 8)
_BAND = (1000.0, 14000.0)
_YES = "yes=1"


# --------------------------------------------------------------------------- data
_pub = partial(published_value, 4)


def _group(group: str) -> pd.DataFrame:
    p = published(4)
    return p[p["group"] == group]


_sig = round_sig


def _row(quantity, thesis, ours, kind, source, reason, unit, sig=4, scale=None, **flags) -> Row:
    return row(kind, quantity, thesis, ours, source=source, reason=reason, unit=unit, sig=sig,
               scale=None if scale is None else _sig(scale), **flags)


def _claim(quantity, holds: bool, source, reason) -> Row:
    return Row(quantity, 1.0, 1.0 if holds else 0.0, kind="claim", source=source, reason=reason, unit=_YES, sig=1)


def _has_counterpart(thesis_label, *ours_labels) -> bool:
    """Our partner(s) of a thesis pad mode carry its label (suffix a/b dropped)."""
    return all(o is not None and base_label(thesis_label) == o for o in ours_labels)


def _paired_rows(quantity, thesis_label, ours_labels, thesis, ours, kind, source, reason, unit, sig=4,
                 scale=None) -> list[Row]:
    """The row of a paired pad mode, or, without a counterpart, a no-counterpart and a stand-in row.

    ``ours_labels``: our partner's label(s) the value is made of (full and/or
    Guyan).  ``quantity`` gets the suffix ``(ours X)``, ``(no counterpart)`` or
    ``(stand-in: ours X)``.
    """
    labs = tuple(ours_labels)
    ours_txt = "/".join(dict.fromkeys(str(o) for o in labs))
    if _has_counterpart(thesis_label, *labs):
        return [_row(f"{quantity} (ours {ours_txt})", thesis, ours, kind, source, reason, unit, sig, scale)]
    why = (f"{NO_COUNTERPART}: no mode of ours of the thesis's type ({base_label(thesis_label)}) is paired "
           f"with it; the pairing rule gives our {ours_txt}, by our label rule another type of mode")
    out = [_row(f"{quantity} (no counterpart)", thesis, None, kind, source, why, unit, sig, scale,
                no_counterpart=True)]
    if all(o is not None for o in labs) and ours is not None and np.isfinite(ours):
        out.append(_row(f"{quantity} (stand-in: ours {ours_txt})", thesis, ours, kind, source, reason, unit, sig,
                        scale, stand_in=True))
    return out


def _exp_key(n):
    return f"disc_exp_{n}d"


# --------------------------------------------------------------------------- models
@cached_copy(maxsize=32)
def thesis_disc(n_segments: int = 60, refine: int = 1, **kw) -> DiscModel:
    """Cached :func:`squeal.thesis.components.disc_model` (``refine`` splits each deck ring in ``refine``)."""
    radii = None if refine == 1 else refined_radii(refine)
    return disc_model(radii_m=radii, n_segments=n_segments, **kw)


@cached_copy(maxsize=32)
def thesis_pad(side: str = "inboard", backplate_m: float | None = None, **kw) -> PadModel:
    """Cached :func:`squeal.thesis.components.pad_model` (or :func:`pad_model_backplate`)."""
    if backplate_m is None:
        return pad_model(side, **kw)
    return pad_model_backplate(backplate_m, side, **kw)


def refined_radii(q: int) -> np.ndarray:
    """Radial stations with every deck ring (68, 78.5, 89.5, 98.5, 107.5, 120 mm) split in ``q``.

    The thickness step at 78.5 mm stays a station, so the default thickness
    rule of :func:`squeal.thesis.components.disc_mesh` (8.3 mm inside 78.5 mm) keeps the
    deck's two thicknesses.
    """
    if not (isinstance(q, (int, np.integer)) and 1 <= q <= 9):
        raise ValueError(f"q (refinement factor) must be an integer in [1, 9], got {q!r}")
    R = disc_radii_m()
    return np.unique(np.concatenate([np.linspace(a, b, q + 1) for a, b in zip(R[:-1], R[1:])]))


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
    full = diametral_frequencies(thesis_disc(), _BAND)
    red = disc_guyan()["guyan_hz"]
    rows = []
    for n in ORDERS:
        rows.append(dict(order=f"{n}D", thesis_fe_hz=p.loc[f"disc_fe_{n}d", "value"],
                         thesis_t84_hz=p.loc["disc_fe_6d_t84", "value"] if n == 6
                         else p.loc[f"disc_fe_{n}d", "value"],
                         ours_hz=full[n], ours_guyan_hz=red[n],
                         experiment_hz=p.loc[_exp_key(n), "value"]))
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
    f = diametral_frequencies(thesis_disc(), _BAND)
    rows = []
    why = {"reproduced": "same mesh, material and pinned inner edge as SUBDISC; the two 4-node "
                         "shells (our DKQ plate, ANSYS STIF63) differ by O(h^2)",
           "*": "outside the same-mesh tolerance"}
    for n in ORDERS:
        v, src = _pub(f"disc_fe_{n}d")
        rows.append(_row(f"{n}D, 6 deg mesh", v, f[n], "freq_component", src, why, "Hz"))
        if n == 6:
            v, src = _pub("disc_fe_6d_t84")
            rows.append(_row("6D, 6 deg mesh (Table 8.4 value)", v, f[n], "freq_component", src,
                             "Fig 4.7e prints 6518 Hz, Table 8.4 6578 Hz for the same plain disc; "
                             "ours lies nearer 6518", "Hz"))
    v, src = _pub("disc_fe_n_diametral")
    rows.append(_row("diametral orders (no nodal circle) in 1-14 kHz", v,
                     _n_diametral(thesis_disc(), _BAND), "count", src,
                     "2D ... 8D; 9D lies just above 14 kHz", "-", sig=1))
    return compare("Disc on the thesis mesh (Fig 4.7): thesis FE vs ours", rows)


def disc_reduced_table() -> ComparisonTable:
    """Fig 4.7 against our Guyan reduction onto the SUBDISC masters (the thesis's reduced method)."""
    g = disc_guyan()
    rows = []
    for n in ORDERS:
        v, src = _pub(f"disc_fe_{n}d")
        rows.append(_row(f"{n}D, reduced (300 UZ masters)", v, g.loc[n, "guyan_hz"], "freq_component",
                         src, {"*": "Guyan reduction onto the deck's UZ masters raises each diametral "
                                    f"frequency by {g.loc[n, 'shift_pct']:.2f} %"}, "Hz"))
    return compare("Disc, reduced like the thesis (reduced Householder ~ Guyan): thesis FE vs ours", rows)


def disc_experiment_table() -> ComparisonTable:
    """§4.6, Table 4.2, Fig 4.6: the simplified disc against the experiment."""
    df = disc_frequency_frame()
    rows = []
    for n in ORDERS:
        e, src = _pub(_exp_key(n))
        k = f"{n}D"
        rows.append(_row(f"{k}: (FE - exp) / exp", df.loc[k, "thesis_vs_exp_pct"],
                         df.loc[k, "ours_vs_exp_pct"], "error_vs_exp_pp", f"Table 4.2; Fig 4.7 ({src})",
                         {"*": "the thesis's FE is 0.2-1.4 % from ours, so its offset from the "
                               "experiment carries over"}, "%", sig=3))
    e2, _ = _pub("disc_exp_2d")
    e8, _ = _pub("disc_exp_8d")
    v, src = _pub("diff_2d_hz")
    rows.append(_row("2D: experiment - FE", v, e2 - df.loc["2D", "ours_hz"], "error_vs_exp_hz", src,
                     {"*": "the thesis blames its boundary model; the simplified annulus, pinned at 68 mm "
                           "without the top hat, is too soft in 2D (the clamped variant overshoots, "
                           "see the variants)"}, "Hz", scale=e2))
    for key, n in (("diff_2d_pct", 2), ("diff_3d_pct", 3), ("diff_8d_pct", 8)):
        v, src = _pub(key)
        rows.append(_row(f"{n}D: |FE - exp| / exp", v, abs(df.loc[f"{n}D", "ours_vs_exp_pct"]),
                         "error_vs_exp_pp", src, "", "%", sig=3))
    v, src = _pub("diff_8d_hz")
    stiff = 100 * (df.loc["8D", "ours_hz"] / convergence_study().loc["extrapolated", "8D"] - 1)
    rows.append(_row("8D: FE - experiment", v, df.loc["8D", "ours_hz"] - e8, "error_vs_exp_hz", src,
                     f"the 6 deg mesh is {stiff:.1f} % stiffer than the converged shell in 8D "
                     "(convergence study): most of the 8D error is discretisation", "Hz", scale=e8))
    err = df["ours_vs_exp_pct"].abs()
    _, src = _pub("claim_err_lt10")
    rows.append(_claim("errors < 10 % except 2D and 3D", bool((err.drop(["2D", "3D"]) < 10).all()), src,
                       f"largest of 4D-8D: {err.drop(['2D', '3D']).max():.1f} %"))
    _, src = _pub("claim_err_lt5_5d8d")
    hi = ["5D", "6D", "7D", "8D"]
    rows.append(_claim("5D-8D errors < 5 %", bool((err.loc[hi] < 5).all()), src,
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


def experimental_frequencies() -> pd.Series:
    """The thesis's experimental free-disc frequencies (Hz) by diametral order (``'2D'`` ... ``'8D'``; Fig 4.3).

    Returns
    -------
    Series
        From ``data/ch4_published.csv`` (ids ``disc_exp_<n>d``), indexed by order label.
    """
    p = published(4)
    return pd.Series({f"{n}D": float(p.loc[_exp_key(n), "value"]) for n in ORDERS})


def angular_table() -> ComparisonTable:
    """The four statements of §4.3.1 about Fig 4.3, tested on our angular study."""
    a = angular_study()
    exp = experimental_frequencies()
    below = ["2D", "3D", "4D"]
    above = ["6D", "7D", "8D"]
    err = (a[exp.index] - exp).abs() / exp
    rows = []
    _, src = _pub("claim_fig43_below")
    bad = [(d, k) for d in a.index for k in below if a.loc[d, k] >= exp[k]]
    rows.append(_claim("below 5D, every angular definition under the experiment", not bad, src,
                       {"*": "exceptions: " + ", ".join(f"{k} at {d} deg" for d, k in bad) if bad else
                        "coarse meshes stiffen every mode, but 2D-4D stay below the experiment"}))
    _, src = _pub("claim_fig43_above")
    bad = [(d, k) for d in a.index for k in above if a.loc[d, k] <= exp[k]]
    rows.append(_claim("above 5D, every angular definition over the experiment", not bad, src,
                       "refinement lowers 6D-8D towards, but not below, the experiment" if not bad else
                       "exceptions: " + ", ".join(f"{k} at {d} deg" for d, k in bad)))
    _, src = _pub("claim_fig43_converge")
    grow = [k for k in exp.index if not np.all(np.diff(err[k].to_numpy()) <= 1e-12)]
    rows.append(_claim("refining the angle reduces the difference from experiment", not grow, src,
                       {"*": "our frequencies fall monotonically as the angle is refined (the DKQ shell "
                             "converges from above), which moves the orders that already lie below the "
                             "experiment further away: the differences of " + ", ".join(grow)
                             + " grow; the thesis's coarse STIF63 meshes must have been softer"}))
    _, src = _pub("claim_fig43_best6")
    best = err.sum(axis=1).idxmin()
    rows.append(_claim("the least total difference at 6 deg", best == 6, src,
                       f"sum of relative differences is smallest at {best} deg"))
    return compare("Angular definition (Fig 4.3, §4.3.1): the thesis's statements", rows)


@cached_copy(maxsize=1)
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
    v, src = _pub("full_8d_hz")
    rows.append(_row("8D: refined model - experiment", v, conv["8D"] - exp["8D"],
                     "error_vs_exp_hz", src,
                     "thesis: full brick disc with the top hat (1380 bricks); ours: the same shell "
                     "annulus converged (Richardson). Both put a better-resolved disc near +1-2.4 % "
                     "in 8D", "Hz", scale=exp["8D"]))
    v, src = _pub("full_8d_pct")
    rows.append(_row("8D: refined model, relative difference", v, 100 * (conv["8D"] / exp["8D"] - 1),
                     "error_vs_exp_pp", src, "", "%", sig=3))
    _, src = _pub("claim_full_better")
    hi = ["5D", "6D", "7D", "8D"]
    closer = (conv[hi] - exp[hi]).abs() < (coarse[hi] - exp[hi]).abs()
    better = bool(closer.all())
    rows.append(_claim("refined model closer to the experiment (5D-8D)", better, src,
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
    fe6 = diametral_frequencies(_disc_no_rotary(60, 1, t), (1000.0, 12500.0))
    fef = diametral_frequencies(_disc_no_rotary(60 * qf, qf, t), (1000.0, 12500.0))
    fer = diametral_frequencies(thesis_disc(n_segments=60 * qf, refine=qf, thickness_m=t),
                                (1000.0, 12500.0))
    rows = []
    for n in ORDERS:
        fa = float(annular_plate_frequencies(a, b, t, E, nu, rho, n, inner="pinned", outer="free")[0])
        rows.append(dict(order=f"{n}D", kirchhoff_hz=fa, fe_6deg_hz=fe6[n], fe_fine_hz=fef[n],
                         err_6deg_pct=100 * (fe6[n] / fa - 1), err_fine_pct=100 * (fef[n] / fa - 1),
                         rotary_inertia_pct=100 * (fer[n] / fef[n] - 1)))
    return pd.DataFrame(rows).set_index("order")


@cached_copy(maxsize=8)
def _disc_no_rotary(n_segments: int, refine: int, thickness_m=None, **kw) -> DiscModel:
    """The thesis disc assembled without the shells' rotary inertia (Kirchhoff mass)."""
    radii = None if refine == 1 else refined_radii(refine)
    mesh = disc_mesh(radii, thickness_m, n_segments, **kw)
    asm = assemble(mesh, frames=cylindrical_frames(mesh), shell_options={"rotary_inertia": False})
    r, _, _ = mesh.cylindrical()
    inner = mesh.node_ids[np.isclose(r, r.min())]
    return DiscModel("disc", mesh, asm, asm.constrain([(inner, ("ux", "uy", "uz"))]))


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
        model = _disc_no_rotary(60, 1) if kw == "no_rotary" else thesis_disc(**kw)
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
    g = d.guyan_modes(d.master_dofs(), *_BAND)
    full = diametral_frequencies(d, _BAND)
    red = diametral_frequencies(d, _BAND, modes=g)
    df = pd.DataFrame({"full_hz": full, "guyan_hz": red})
    df["shift_pct"] = 100 * (df["guyan_hz"] / df["full_hz"] - 1)
    df.attrs["n_masters"] = int(d.master_index(d.master_dofs()).size)
    df.attrs["n_full_band"] = len(d.modes(*_BAND))
    df.attrs["n_guyan_band"] = len(g)
    return df


# --------------------------------------------------------------------------- pad
def _thesis_pad_list(group: str) -> pd.DataFrame:
    g = _group(group)
    g = g[g["label"].notna() & (g["unit"] == "Hz")]
    if group == "pad_exp":
        g = g.drop(index="pad_exp_t2b_text")
    return g[["label", "value", "provenance"]].rename(columns={"value": "freq_hz"})


@cached_copy(maxsize=8)
def pad_modes(kind: str = "full", masters: str = "deck") -> pd.DataFrame:
    """Modes of the inboard pad in 1-14 kHz with their labels and label features.

    ``kind`` 'full' (sparse solution of all 789 DOFs) or 'guyan' (reduced onto
    ``masters``: 'deck' = the SUBPAD1 masters, see :func:`pad_master_variants`).
    """
    p = thesis_pad()
    if kind == "full":
        return p.mode_features(*_BAND)
    if kind != "guyan":
        raise ValueError(f"kind must be 'full' or 'guyan', got {kind!r}")
    return p.mode_features(modes=p.guyan_modes(_master_sets(p)[masters], *_BAND))


def base_label(lab: str) -> str:
    """A thesis pad-mode label without its doublet suffix (``'3Ba'`` -> ``'3B'``), the type pairing compares.

    Examples
    --------
    >>> base_label("3Ba"), base_label("3B"), base_label("Ta")
    ('3B', '3B', 'Ta')
    """
    return lab[:-1] if len(lab) > 2 and lab[-1] in "ab" else lab


def pair_modes(thesis_labels, ours_labels) -> list[tuple[int, int]]:
    """Pairs (thesis index, ours index) by the rule of the module docstring.

    Both lists are in frequency order.  (i) a label occurring exactly once in
    each list pairs directly; (ii) the remaining modes pair in frequency
    order, as far as both lists reach.
    """
    tl = [base_label(x) for x in thesis_labels]
    ol = list(ours_labels)
    pairs = []
    for lab in dict.fromkeys(tl):
        if tl.count(lab) == 1 and ol.count(lab) == 1:
            pairs.append((tl.index(lab), ol.index(lab)))
    rest_t = [i for i in range(len(tl)) if i not in {a for a, _ in pairs}]
    rest_o = [j for j in range(len(ol)) if j not in {b for _, b in pairs}]
    pairs += list(zip(rest_t, rest_o))
    return sorted(pairs)


@cached_copy(maxsize=1)
def pad_pairing() -> pd.DataFrame:
    """Thesis FE modes (§4.4.2) with their experimental (Table 4.3) and our full / Guyan partners."""
    th = _thesis_pad_list("pad_fe").reset_index(drop=True)
    ex = _thesis_pad_list("pad_exp").reset_index(drop=True)
    out = th.rename(columns={"label": "thesis_label", "freq_hz": "thesis_hz"})
    out["exp_label"] = None
    out["exp_hz"] = np.nan
    for i, lab in enumerate(out["thesis_label"]):
        hit = ex.index[ex["label"] == lab]
        if hit.size:
            out.loc[i, "exp_label"] = lab
            out.loc[i, "exp_hz"] = ex.loc[hit[0], "freq_hz"]
    for kind in ("full", "guyan"):
        m = pad_modes(kind)
        out[f"{kind}_label"] = None
        out[f"{kind}_hz"] = np.nan
        for i, j in pair_modes(out["thesis_label"].tolist(), m["label"].tolist()):
            out.loc[i, f"{kind}_label"] = m.loc[j, "label"]
            out.loc[i, f"{kind}_hz"] = m.loc[j, "freq_hz"]
    out["guyan_shift_pct"] = 100 * (out["guyan_hz"] / out["full_hz"] - 1)
    return out.drop(columns="provenance")


def pad_fe_table(kind: str = "guyan") -> ComparisonTable:
    """§4.4.2: the thesis's (reduced) pad modes against ours, paired by label."""
    pp = pad_pairing()
    prov = _thesis_pad_list("pad_fe")["provenance"].to_numpy()
    m = pad_modes(kind)
    rows = []
    for i, r in pp.iterrows():
        ours_lab = r[f"{kind}_label"]
        same = ours_lab is not None and base_label(r["thesis_label"]) == ours_lab
        note = {
            "IP": "our partner is an in-plane mode (transverse share below 0.5); compare its Guyan "
                  "shift with the thesis's reduced-vs-full gap for T2a (pad_reduction_table)",
        }.get(ours_lab, "")
        reason = {"*": ("same label" if same else f"paired by frequency order with our {ours_lab}")
                  + (f"; {note}" if note else "")}
        if r["thesis_label"] == "B3":
            pv = pad_variants()
            peg = pv.loc[_PEG, "B3"]
            reason = {"*": "same label; the deck's literal MAT,2 for the 'peg' elements 315-318 is used; "
                           f"read as friction material (MAT 3) B3 falls to {peg:.0f} Hz "
                           f"({100 * (peg / r['thesis_hz'] - 1):+.1f} %, pad variants)"}
        if r["thesis_label"] == "T3" and ours_lab == "IP":
            reason = {"*": "paired by frequency order with our Guyan IP mode; the full model's partner "
                           f"by the same rule is our {r['full_label']} at {r['full_hz']:.0f} Hz "
                           f"({100 * (r['full_hz'] / r['thesis_hz'] - 1):+.1f} %): the deck's masters "
                           "mix our full IP and TE modes of this range, so the reduced and full partners "
                           "need not be one mode; the thesis calls its mode twisting: the pairing of "
                           "this group (T2-T3) is uncertain"}
        rows += _paired_rows(r["thesis_label"], r["thesis_label"], [ours_lab], r["thesis_hz"], r[f"{kind}_hz"],
                             "freq_pad", prov[i], reason, "Hz")
    if kind == "guyan":
        v, src = _pub("pad_fe_n_modes")
        n_ip = int((m["label"] == "IP").sum())
        rows.append(_row("modes in 1-14 kHz", v, len(m), "count", src,
                         {"*": f"count of the reduced model in the band ({n_ip} of them in-plane, IP): "
                               + ", ".join(f"{lab} {f:.0f}" for lab, f in zip(m["label"], m["freq_hz"]))},
                         "-", sig=1))
    title = {"guyan": "Pad (§4.4.2): thesis reduced FE vs our Guyan reduction (SUBPAD1 masters)",
             "full": "Pad (§4.4.2): thesis reduced FE vs our full model"}[kind]
    return compare(title, rows)


def pad_reduction_table() -> ComparisonTable:
    """§4.6: reduced Householder vs full subspace for the pad's T2a mode."""
    pp = pad_pairing().set_index("thesis_label")
    rows = []
    full_t2, src = _pub("pad_t2a_full_hz")
    t2 = pp.loc["T2"]
    rows += _paired_rows("T2a, full model", "T2", [t2["full_label"]], full_t2, t2["full_hz"], "freq_pad", src,
                         {"*": f"our partner of T2a is the {t2['full_label']} mode; the thesis's "
                               "full solution shows T2a 12-14 % below its reduced value, and only our "
                               "in-plane modes move that much under the deck's masters"}, "Hz")
    red_t2 = float(published(4).loc["pad_fe_t2", "value"])
    for key, red, what in (("pad_fe_t2", red_t2, "§4.4.2 value 9579"),
                           ("derived_t2a_reduced", _pub("derived_t2a_reduced")[0], "§4.6 implied 9479")):
        rows += _paired_rows(f"T2a: reduced / full - 1 ({what})", "T2", [t2["full_label"], t2["guyan_label"]],
                             100 * (red / full_t2 - 1), t2["guyan_shift_pct"], "reduction_shift_pp", _pub(key)[1],
                             {"*": "ours: Guyan onto the 247 SUBPAD1 masters; every transverse mode of ours "
                                   "shifts by less than 1.7 %"}, "%", sig=3)
    tw = pp.loc["T2b"]
    rows += _paired_rows("T2b: reduced / full - 1", "T2b", [tw["full_label"], tw["guyan_label"]], 0.0,
                         tw["guyan_shift_pct"], "reduction_shift_pp", "§4.6 (line 1848): only T2a is quoted as moved",
                         "the thesis quotes a reduced/full gap for T2a alone; a transverse mode barely moves",
                         "%", sig=3)
    return compare("Pad: reduced vs full (§4.6)", rows)


def pad_experiment_table() -> ComparisonTable:
    """Table 4.3, §4.6, Fig 4.13: the pad against the experiment, reduced against reduced.

    Our Guyan-reduced modes (the counterpart of the thesis's reduced
    Householder results of §4.4.2) are paired with the experiment through the
    thesis FE modes (:func:`pad_pairing`); the T2a rows of §4.6 also use our
    full model.
    """
    pp = pad_pairing()
    rows = []
    ex = _thesis_pad_list("pad_exp").set_index("label")
    for _, r in pp.iterrows():
        if r["exp_label"] is None:
            continue
        e = r["exp_hz"]
        rows += _paired_rows(f"{r['thesis_label']}: (FE - exp) / exp", r["thesis_label"], [r["guyan_label"]],
                             100 * (r["thesis_hz"] / e - 1), 100 * (r["guyan_hz"] / e - 1), "error_vs_exp_pp_pad",
                             str(ex.loc[r["exp_label"], "provenance"]),
                             {"*": "thesis FE and ours, both reduced onto the deck masters, against the "
                                   "same measurement"}, "%", sig=3)
    e_t2, _ = _pub("pad_exp_t2a")
    t2 = pp.set_index("thesis_label").loc["T2"]
    v, src = _pub("pad_t2a_reduced_diff_hz")
    rows += _paired_rows("T2a: reduced FE - experiment", "T2", [t2["guyan_label"]], v, t2["guyan_hz"] - e_t2,
                         "error_vs_exp_hz_pad", src,
                         "ours: Guyan-reduced partner minus Table 4.3's 8770 Hz; the thesis's 529 Hz and "
                         "5.90 % imply an experimental 8950 Hz, not 8770", "Hz", scale=e_t2)
    v, src = _pub("pad_t2a_full_diff_hz")
    rows += _paired_rows("T2a: experiment - full FE", "T2", [t2["full_label"]], v, e_t2 - t2["full_hz"],
                         "error_vs_exp_hz_pad", src,
                         "561 Hz is 8950 - 8389 (the implied reference); from 8770 it would be 381 Hz",
                         "Hz", scale=e_t2)
    _, src = _pub("pad_claim_be_missing")
    full = pad_modes("full")
    rows.append(_claim("no FE mode for the bent-ears mode (BE)", "BE" not in set(full["label"]), src,
                       "our rule finds no BE mode in 1-14 kHz either; our ear-dominated modes twist the ears"))
    _, src = _pub("pad_claim_others_lt5")
    paired = pp[pp["exp_label"].notna() & (pp["thesis_label"] != "T2")]
    dev = (100 * (paired["guyan_hz"] / paired["exp_hz"] - 1)).abs()
    tdev = (100 * (paired["thesis_hz"] / paired["exp_hz"] - 1)).abs()
    rows.append(_claim("all modes but T2a within 5 % of the experiment", bool((dev < 5).all()), src,
                       {"*": "ours: " + ", ".join(f"{lab} {d:.1f} %" for lab, d in
                                                  zip(paired["thesis_label"], dev))
                             + "; the thesis's own §4.4.2 values give "
                             + ", ".join(f"{lab} {d:.1f} %" for lab, d in zip(paired["thesis_label"], tdev)
                                         if d >= 5)
                             + ": the claim fails for the thesis's printed numbers as well"}))
    return compare("Pad against the experiment (Table 4.3, §4.6)", rows)


def _peg_variant():
    """SUBPAD1 with the re-created backplate elements 315-318 as friction material (deck-peg-material)."""
    mesh = pad_mesh("inboard")
    mats = deck.pad_deck("inboard").materials
    b = mesh.blocks[0]
    sel = np.isin(b.ids, [315, 316, 317, 318])
    b.props["E"][sel] = float(mats.loc[3, "E_pa"])
    b.props["rho"][sel] = float(mats.loc[3, "rho_kg_m3"])
    asm = assemble(mesh)
    return PadModel("pad_inboard", mesh, asm, asm.constrain([]), side="inboard")


_PAD_VARIANTS = {
    "deck (207 GPa / 7725, 8 GPa / 2500, nu 0.3, 4.75 mm)": {},
    "text backplate 205 GPa, 7750 kg/m3": {"E_backplate_pa": 205e9, "rho_backplate": 7750.0},
    "text friction density 2250 kg/m3": {"rho_friction": 2250.0},
    "text materials (205 GPa / 7750 / 2250)": {"E_backplate_pa": 205e9, "rho_backplate": 7750.0,
                                               "rho_friction": 2250.0},
    "nu 0.25": {"nu": 0.25},
    "backplate 5 mm (text)": {"backplate_m": 0.005},
    "text materials + 5 mm backplate": {"E_backplate_pa": 205e9, "rho_backplate": 7750.0,
                                        "rho_friction": 2250.0, "backplate_m": 0.005},
    "peg elements 315-318 as friction material": "peg",
}
_PEG = "peg elements 315-318 as friction material"


@cached_copy(maxsize=1)
def pad_variants() -> pd.DataFrame:
    """Full-model pad frequencies of labelled variants, paired with the thesis FE by label (Hz)."""
    th = _thesis_pad_list("pad_fe").reset_index(drop=True)
    out = {}
    for name, kw in _PAD_VARIANTS.items():
        p = _peg_variant() if kw == "peg" else thesis_pad(**kw)
        m = p.mode_features(*_BAND)
        col = pd.Series(np.nan, index=th["label"])
        for i, j in pair_modes(th["label"].tolist(), m["label"].tolist()):
            col.iloc[i] = m.loc[j, "freq_hz"]
        out[name] = col.to_numpy()
    df = pd.DataFrame(out, index=th["label"]).T
    thv = th["freq_hz"].to_numpy()
    df["max_abs_dev_pct"] = (100 * (df[th["label"]].to_numpy() / thv - 1)).__abs__().max(axis=1)
    df["B3_dev_pct"] = 100 * (df["B3"] / float(th.set_index("label").loc["B3", "freq_hz"]) - 1)
    return df


def _master_sets(p: PadModel) -> dict:
    deckm = p.master_dofs()
    uz = [(n, d) for n, d in deckm if d == "uz"]
    face = set(deck.friction_face_nodes(p.side).tolist())
    no_face_uy = [(n if d != "uy" else np.array([x for x in n if x not in face]), d) for n, d in deckm]
    return {"deck": deckm, "UZ + abutment UX/UY (§4.7)": no_face_uy, "UZ only": uz}


@cached_copy(maxsize=1)
def pad_master_variants() -> pd.DataFrame:
    """Guyan-reduced pad frequencies (1-16 kHz) for three master sets, beside the full model.

    'deck': the 247 SUBPAD1 masters (UZ on 170 nodes, UY on the friction face
    and the ears, UX on the ears); 'UZ + abutment UX/UY' drops the face UY, as
    §4.7 describes the choice; 'UZ only' leaves the pad's in-plane rigid-body
    motions to the slaves, so K_ss is singular and there is no reduced model
    (empty row).  Entries are 'label frequency'.
    """
    p = thesis_pad()
    full = p.mode_features(*_BAND)
    cols = {"full": full["freq_hz"].to_numpy()}
    labels = {"full": full["label"].tolist()}
    n_m = {"full": p.n_dof}
    for name, ms in _master_sets(p).items():
        try:
            g = p.mode_features(modes=p.guyan_modes(ms, 1000.0, 16000.0))
        except ValueError:          # K_ss singular: in-plane rigid-body motion left to the slaves
            cols[name], labels[name] = np.zeros(0), []
            n_m[name] = int(p.master_index(ms).size)
            continue
        cols[name] = g["freq_hz"].to_numpy()
        labels[name] = g["label"].tolist()
        n_m[name] = int(p.master_index(ms).size)
    k = max(len(v) for v in cols.values())
    rows = []
    for name in cols:
        f = np.full(k, np.nan)
        f[:len(cols[name])] = cols[name]
        lab = labels[name] + [""] * (k - len(labels[name]))
        rows.append(dict(masters=name, n_dof=n_m[name],
                         **{f"mode {i + 1}": (f"{lab[i]} {f[i]:.0f}" if np.isfinite(f[i]) else "")
                            for i in range(k)}))
    return pd.DataFrame(rows).set_index("masters")


# --------------------------------------------------------------------------- sizes and timings
def problem_sizes() -> pd.DataFrame:
    """Sizes of our disc and pad models beside Table 4.1."""
    d = thesis_disc()
    p = thesis_pad()
    rows = [
        dict(model="disc, simplified (shells)", elements=d.mesh.blocks[0].n_el, nodes=d.mesh.n_nodes,
             total_dof=d.assembly.dofs.n_dof, free_dof=d.n_dof,
             masters=int(d.master_index(d.master_dofs()).size)),
        dict(model="pad (bricks)", elements=p.mesh.blocks[0].n_el, nodes=p.mesh.n_nodes,
             total_dof=p.assembly.dofs.n_dof, free_dof=p.n_dof,
             masters=int(p.master_index(p.master_dofs()).size)),
    ]
    return pd.DataFrame(rows).set_index("model")


def sizes_table() -> ComparisonTable:
    """Table 4.1 (problem sizes; timings are printed separately, unchecked)."""
    s = problem_sizes()
    d = s.loc["disc, simplified (shells)"]
    rows = []
    v, src = _pub("t41_angle_simple")
    n_seg = np.unique(np.round(thesis_disc().mesh.cylindrical()[1], 9)).size
    rows.append(_row("simplified disc: angular definition", v, 360 / n_seg, "exact", src, "", "deg",
                     sig=1))
    v, src = _pub("t41_elements_simple")
    rows.append(_row("simplified disc: elements", v, d["elements"], "count", src, "the SUBDISC shells", "-",
                     sig=3))
    v, src = _pub("t41_dof_simple")
    rows.append(_row("simplified disc: total DOFs", v, d["free_dof"], "count", src,
                     {"*": f"ours: {d['total_dof']:.0f} DOFs (360 nodes x 6), {d['free_dof']:.0f} free after "
                           "pinning the 60 inner nodes; 1800 = 300 nodes x 6 (the nodes off the inner edge) "
                           "or 360 x 5 (no drilling DOF): the thesis's count cannot be told apart"},
                     "-"))
    for key, what in (("t41_elements_full", "full disc: elements"), ("t41_dof_full", "full disc: total DOFs")):
        v, src = _pub(key)
        rows.append(_row(what, v, None, "count", src,
                         "the thesis does not give the full model's top-hat geometry (Fig 4.1, lost from the "
                         "text); not rebuilt", "-"))
    v, src = _pub("masters_limit")
    for name in s.index:
        rows.append(_claim(f"{name}: masters within the ~310 limit", s.loc[name, "masters"] <= v, src,
                           f"{s.loc[name, 'masters']:.0f} master DOFs"))
    return compare("Problem sizes (Table 4.1, §4.2.4)", rows)


def _median(fn, repeats):
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def solve_timings(repeats: int = 3) -> pd.DataFrame:
    """Median wall time (s) of the modal solves of Table 4.1 and the pad (fresh models, no cache)."""
    def disc_solve():
        disc_model().modes(*_BAND)

    def pad_solve():
        pad_model().modes(*_BAND)

    def disc_guyan_solve():
        d = disc_model()
        d.guyan_modes(d.master_dofs(), *_BAND)

    def pad_guyan_solve():
        p = pad_model()
        p.guyan_modes(p.master_dofs(), *_BAND)

    def fine_disc():
        q = REFINEMENTS[-1]
        disc_model(radii_m=refined_radii(q), n_segments=60 * q).modes(1000.0, 11500.0)

    s = problem_sizes()
    q = REFINEMENTS[-1]
    rows = [
        dict(solve="disc, full, 1-14 kHz (build + solve)", dof=s.iloc[0]["free_dof"],
             seconds=_median(disc_solve, repeats), thesis_cpu_s=74.56),
        dict(solve="disc, Guyan onto 300 masters", dof=s.iloc[0]["masters"],
             seconds=_median(disc_guyan_solve, repeats), thesis_cpu_s=74.56),
        dict(solve=f"disc, q = {q} mesh ({60 * q} x {5 * q})", dof=thesis_disc(60 * q, q).n_dof,
             seconds=_median(fine_disc, 1), thesis_cpu_s=np.nan),
        dict(solve="pad, full, 1-14 kHz", dof=s.iloc[1]["free_dof"],
             seconds=_median(pad_solve, repeats), thesis_cpu_s=np.nan),
        dict(solve="pad, Guyan onto 247 masters", dof=s.iloc[1]["masters"],
             seconds=_median(pad_guyan_solve, repeats), thesis_cpu_s=np.nan),
    ]
    return pd.DataFrame(rows).set_index("solve")


# --------------------------------------------------------------------------- CalculiX
def calculix_crosscheck(n_modes_disc: int = 30, n_modes_pad: int = 18) -> dict:
    """Run the thesis disc (S4) and pad (C3D8I / C3D6) through CalculiX, if ``ccx`` is on PATH.

    Returns ``{'disc': DataFrame, 'pad': DataFrame}``: the disc's diametral
    frequencies (CalculiX modes classified by :func:`squeal.solve.modal.disc_mode_order`
    on the mid-surface average of its expanded shell nodes) and the pad's
    modes paired with ours by the largest MAC of the nodal translations.
    Raises ``RuntimeError`` if ccx is missing.
    """
    if ccx_available() is None:
        raise RuntimeError("ccx (CalculiX) is not on PATH")
    d = thesis_disc()
    r, _, _ = d.mesh.cylindrical()
    inner = d.mesh.node_ids[np.isclose(r, r.min())]
    res = run_calculix(inp_text(d.mesh, [(inner, ("ux", "uy", "uz"))], frames=cylindrical_frames(d.mesh),
                                n_modes=n_modes_disc))
    xyz = res.coords
    rr, tt = np.round(np.hypot(xyz[:, 0], xyz[:, 1]), 6), np.round(np.arctan2(xyz[:, 1], xyz[:, 0]), 6)
    key = pd.MultiIndex.from_arrays([rr, tt])
    mid = [pd.DataFrame(res.displacements[:, :, c].T, index=key).groupby(level=[0, 1]).mean()
           for c in range(3)]                          # mid-surface averages of the expanded nodes
    w = mid[2]
    cl = disc_mode_order(w.to_numpy(), w.index.get_level_values(1).to_numpy(),
                         radius=w.index.get_level_values(0).to_numpy(),
                         inplane=np.hypot(mid[0].to_numpy(), mid[1].to_numpy()))
    ours = diametral_frequencies(d, _BAND)
    drow = []
    for n in ORDERS:
        sel = (cl.order == n) & (cl.nodal_circles == 0)
        fc = float(res.freq_hz[sel].min()) if np.any(sel) else np.nan
        drow.append(dict(order=f"{n}D", ours_hz=ours[n], ccx_s4_hz=fc, diff_pct=100 * (fc / ours[n] - 1)))
    p = thesis_pad()
    resp = run_calculix(inp_text(p.mesh, [], n_modes=n_modes_pad))
    feat = p.mode_features(*_BAND)
    m = p.modes(*_BAND)
    order = np.argsort(m.freq_hz, kind="stable")
    pos = p.mesh.index_of(resp.node_ids)
    U = np.zeros((p.assembly.dofs.n_dof, resp.displacements.shape[0]))
    tab = p.assembly.dofs.table[pos][:, :3]
    for k in range(resp.displacements.shape[0]):
        U[tab.ravel(), k] = resp.displacements[k].ravel()
    U = U[p.system.free]
    C = mac_matrix(m.shapes[:, order], U, p.system.M)
    prow = []
    for i in range(len(feat)):
        j = int(np.argmax(C[i]))
        prow.append(dict(label=feat.loc[i, "label"], ours_hz=feat.loc[i, "freq_hz"],
                         ccx_c3d8i_hz=resp.freq_hz[j], mac=C[i, j],
                         diff_pct=100 * (resp.freq_hz[j] / feat.loc[i, "freq_hz"] - 1)))
    return {"disc": pd.DataFrame(drow).set_index("order"), "pad": pd.DataFrame(prow)}


def all_tables() -> dict[str, ComparisonTable]:
    """The Chapter 4 comparison tables, by name: each published number once (for the scorecard).

    The pad's §4.4.2 values are compared with our Guyan reduction (like with
    like: the thesis's values are reduced); :func:`supporting_tables` holds the
    same numbers against our full pad and reduced disc.
    """
    return {
        "disc_fe": disc_fe_table(),
        "angular": angular_table(),
        "convergence": convergence_table(),
        "disc_experiment": disc_experiment_table(),
        "pad_fe": pad_fe_table("guyan"),
        "pad_reduction": pad_reduction_table(),
        "pad_experiment": pad_experiment_table(),
        "sizes": sizes_table(),
    }


def supporting_tables() -> dict[str, ComparisonTable]:
    """Second views of numbers already in :func:`all_tables` (reduced disc, full pad)."""
    return {"disc_reduced": disc_reduced_table(), "pad_fe_full": pad_fe_table("full")}


def clear_caches() -> None:
    """Empty this module's caches (the next call recomputes)."""
    for f in (thesis_disc, thesis_pad, angular_study, convergence_study, kirchhoff_reference, _disc_no_rotary, disc_variants, disc_guyan, pad_modes, pad_pairing, pad_variants, pad_master_variants):
        f.cache_clear()
