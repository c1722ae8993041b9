"""§5.3-5.4: node-by-node forces, the Fig 5.8 pressure sweep, and the variants and penalty convergence.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from squeal.chapters.ch5.forces import (
    PRESSURES_BAR,
    as_series,
    face_coordinates,
    face_forces,
    published5,
    side_of,
    summary,
    thesis_forces,
)
from squeal.io.data import load_table
from squeal.thesis.pad_contact import ThesisPadContact
from squeal.thesis.pad_contact import pad_contact_cached as solve
from squeal.thesis.pad_contact_variants import pad_contact_variant

__all__ = ["nodewise", "nodewise_stats", "outer_arc_nodes", "specific_reaction_force",
           "pressure_sweep", "column_stiffness", "variants_frame", "penalty_convergence"]


# --------------------------------------------------------------------------- node by node
def nodewise(side: str, mu: float = 0.4) -> pd.DataFrame:
    """Per-node table: coordinates, the thesis's force, ours, difference (N)."""
    t = face_coordinates(side)[["r_m", "theta_deg"]]
    t["thesis_n"] = thesis_forces(side)
    t["ours_n"] = solve(side, mu).normal_forces
    t["diff_n"] = t["ours_n"] - t["thesis_n"]
    return t


def nodewise_stats(side: str, mu: float = 0.4) -> dict:
    """Correlation, rms and largest difference of ours vs the Appendix II forces; contact-set agreement."""
    t = nodewise(side, mu)
    a, b = t["thesis_n"].to_numpy(), t["ours_n"].to_numpy()
    return {
        "correlation": float(np.corrcoef(a, b)[0, 1]),
        "rms_diff_n": float(np.sqrt(np.mean((b - a) ** 2))),
        "max_abs_diff_n": float(np.abs(b - a).max()),
        "contact_both": int(((a > 0) & (b > 0)).sum()),
        "contact_only_thesis": int(((a > 0) & ~(b > 0)).sum()),
        "contact_only_ours": int((~(a > 0) & (b > 0)).sum()),
    }


# --------------------------------------------------------------------------- Fig 5.8
def outer_arc_nodes(side: str = "inboard") -> np.ndarray:
    """Friction-face nodes on the outermost arc (r >= 116 mm), in increasing theta."""
    c = face_forces(side)
    arc = c[c["r_m"] >= 0.116 - 1e-9].sort_values("theta_deg")
    return arc.index.to_numpy()


def specific_reaction_force(forces, side: str | None = None) -> pd.DataFrame:
    """Specific reaction force along the outer arc (§5.4.2, Fig 5.8).

    Between neighbouring outer-arc nodes i, i+1: ``q = (F_i + F_{i+1}) / 2 / d``
    with d their distance (N/m).  Columns ``theta_mid_deg``, ``s_mid_m`` (arc
    position from the first node), ``distance_m``, ``specific_n_per_m``; the
    area under q(s), ``sum q d``, is the trapezoidal total on the arc.
    """
    f = as_series(forces)
    side = side or side_of(f)
    nodes = outer_arc_nodes(side)
    c = face_forces(side).loc[nodes]
    xy = c[["x_m", "y_m"]].to_numpy()
    d = np.linalg.norm(np.diff(xy, axis=0), axis=1)
    F = f.loc[nodes].to_numpy(float)
    s = np.concatenate([[0.0], np.cumsum(d)])
    th = c["theta_deg"].to_numpy()
    return pd.DataFrame({
        "theta_mid_deg": 0.5 * (th[1:] + th[:-1]),
        "s_mid_m": 0.5 * (s[1:] + s[:-1]),
        "distance_m": d,
        "specific_n_per_m": 0.5 * (F[1:] + F[:-1]) / d,
    })


def pressure_sweep(mu: float, side: str = "inboard", pressures=PRESSURES_BAR) -> pd.DataFrame:
    """Nodal forces (N) for each line pressure (bar): index node, one column per pressure."""
    return pd.DataFrame({float(p): solve(side, mu, float(p)).normal_forces for p in pressures})


# --------------------------------------------------------------------------- variants
def column_stiffness(friction_modulus_pa: float = 8e9) -> float:
    """Axial stiffness of the friction-material column under one face node, N/m.

    ``E A0 / (n t)`` with the nominal area A0 = 3212 mm^2 (Appendix I), n = 53
    face nodes and t = 12.5 mm (deck): the scale for a gap-element stiffness.
    """
    a0 = float(load_table("ch6_interface")["nominal_area_mm2"].iloc[0]) * 1e-6
    n, _ = published5("n_face_nodes")
    nodes = load_table("pad_inboard_nodes")
    z = {k: float(nodes.loc[nodes["layer"] == k, "z_m"].iloc[0]) for k in ("backplate_top", "friction_face_layer")}
    t = z["friction_face_layer"] - z["backplate_top"]
    return float(friction_modulus_pa * a0 / (n * t))


def _stats_row(label: str, r: ThesisPadContact) -> dict:
    s = summary(r)
    a = thesis_forces(r.side)
    f = r.normal_forces
    return {
        "side": r.side, "mu": r.mu, "variant": label, "n_contact": s["n_contact"],
        "max_n": s["max_n"], "std_n": s["std_n"], "centre_theta_deg": s["centre_theta_deg"],
        "correlation": float(np.corrcoef(a, f)[0, 1]) if r.mu == 0.4 else np.nan,
        "rms_diff_n": float(np.sqrt(np.mean((f - a) ** 2))) if r.mu == 0.4 else np.nan,
    }


def variants_frame(sides=("inboard", "outboard"), mus=(0.0, 0.4)) -> pd.DataFrame:
    """The faithful model beside labelled variants (see :mod:`squeal.thesis.pad_contact_variants`).

    Variants: nu = 0.3 (the decks' ANSYS default); plain trilinear bricks
    (ABAQUS C3D8-like); gap elements of 10 and 100 column stiffnesses
    (:func:`column_stiffness`), the second with a 10 um initial gap; ears held
    through the backplate thickness.  Correlation and rms are against the
    Appendix II forces (mu = 0.4 rows only).
    """
    k0 = column_stiffness()
    rows = []
    for side in sides:
        for mu in mus:
            rows.append(_stats_row("faithful", solve(side, mu)))
            rows.append(_stats_row("nu = 0.3", pad_contact_variant(side, mu, nu=0.3)))
            rows.append(_stats_row("plain trilinear bricks", pad_contact_variant(side, mu, extra_shapes=None)))
            rows.append(_stats_row("gap elements, k = 10 k0", pad_contact_variant(side, mu, penalty=10 * k0)))
            rows.append(_stats_row("gap elements, k = 100 k0, gap 10 um",
                                   pad_contact_variant(side, mu, penalty=100 * k0, gap=10e-6)))
            rows.append(_stats_row("ears held through thickness",
                                   pad_contact_variant(side, mu, abutment_levels="through")))
    return pd.DataFrame(rows)


def penalty_convergence(side: str = "inboard", mu: float = 0.4, factors=(1, 10, 100, 1000, 10000)) -> pd.DataFrame:
    """Gap-element (penalty) solution against the exact one as the gap stiffness grows.

    ``factors`` multiply :func:`column_stiffness`.  Columns: ``k_over_k0``,
    ``penalty_n_per_m``, ``n_contact``, ``max_n``, ``max_diff_rel`` (largest
    nodal difference from the exact solution over its largest force).
    """
    k0 = column_stiffness()
    ex = solve(side, mu).normal_forces
    rows = []
    for fac in factors:
        r = pad_contact_variant(side, mu, penalty=fac * k0)
        rows.append({"k_over_k0": fac, "penalty_n_per_m": fac * k0, "n_contact": r.n_contact,
                     "max_n": float(r.normal_forces.max()),
                     "max_diff_rel": float((r.normal_forces - ex).abs().max() / ex.max())})
    return pd.DataFrame(rows)
