"""§5.3: the interface forces of the thesis's pad contact and their summaries (centre of force, asymmetry, moment arm).
"""

from __future__ import annotations

from functools import partial

import numpy as np
import pandas as pd

from squeal.chapters.caching import cached_copy
from squeal.io import deck
from squeal.thesis import pad_contact as ct
from squeal.thesis.pad_contact import ThesisPadContact
from squeal.thesis.pad_contact import pad_contact_cached as solve
from squeal.validation.published import published_value

__all__ = ["MODULI_PA", "PRESSURES_BAR", "published5", "thesis_forces", "face_forces",
           "face_coordinates", "as_series", "side_of", "force_std", "std_definitions",
           "centre_of_force", "mirror_asymmetry", "implied_moment_arm", "trailing_edge_gaps",
           "summary", "summary_frame", "clear_caches"]


#: friction material moduli of §5.4.4 (18.75 %, 50 %, 100 %, 125 % of 8 GPa)
MODULI_PA = (1.5e9, 4.0e9, 8.0e9, 10.0e9)


#: line pressures of §5.4.2 (1 to 10 bar in 1 bar steps)
PRESSURES_BAR = tuple(float(p) for p in range(1, 11))


# --------------------------------------------------------------------------- data and solves
published5 = partial(published_value, 5)


def thesis_forces(side: str) -> pd.Series:
    """The thesis's nodal forces (Appendix II, mu = 0.4, 10 bar, both abutments), N, by node."""
    return deck.nodal_forces(side)


@cached_copy(maxsize=2)
def face_forces(side: str) -> pd.DataFrame:
    d = deck.pad_deck(side)
    face = deck.friction_face_nodes(side)
    t = d.nodes.loc[face, ["r_m", "theta_deg", "x_m", "y_m"]].copy()
    t.index.name = "node"
    return t


def face_coordinates(side: str) -> pd.DataFrame:
    """Friction-face nodes of a pad: ``r_m``, ``theta_deg``, ``x_m``, ``y_m`` by ANSYS node."""
    return face_forces(side).copy()


def as_series(forces) -> pd.Series:
    return forces.normal_forces if isinstance(forces, ThesisPadContact) else forces


def side_of(forces: pd.Series) -> str:
    return "inboard" if int(forces.index[0]) < 10000 else "outboard"


def force_std(forces) -> float:
    """Population standard deviation of the nodal forces over all face nodes (zeros included), N."""
    return float(np.std(as_series(forces).to_numpy(float), ddof=0))


def std_definitions(side: str = "inboard") -> pd.DataFrame:
    """Standard deviation of the Appendix II forces under candidate definitions (vs Table 5.1)."""
    f = thesis_forces(side).to_numpy(float)
    nz = f[f > 0]
    target, _ = published5("t51_std_both")
    rows = [
        ("population, all 53 nodes (used)", np.std(f, ddof=0)),
        ("sample, all 53 nodes", np.std(f, ddof=1)),
        ("population, nodes in contact", np.std(nz, ddof=0)),
        ("sample, nodes in contact", np.std(nz, ddof=1)),
    ]
    out = pd.DataFrame(rows, columns=["definition", "std_n"])
    out["vs_table_5_1_pct"] = 100 * (out["std_n"] / target - 1)
    return out


def centre_of_force(forces, side: str | None = None) -> tuple[float, float]:
    """Centre of the nodal forces in the disc plane: (r in m, theta in deg)."""
    f = as_series(forces)
    c = face_forces(side or side_of(f)).loc[f.index]
    w = f.to_numpy(float)
    x = float(np.dot(w, c["x_m"])) / w.sum()
    y = float(np.dot(w, c["y_m"])) / w.sum()
    return float(np.hypot(x, y)), float(np.degrees(np.arctan2(y, x)))


def mirror_asymmetry(forces, side: str | None = None) -> tuple[float, int]:
    """Largest |F_i - F_i'| over nodes i with a mirror node i' about theta = 30 deg, / max F.

    Mirror pairs have the same radius and theta' = 60 deg - theta; a face node
    without one is skipped (with the deck's node 838 read at 57 deg, as its
    mirror partner 16 implies, every friction-face node has one).  Returns the
    fraction and the node where it occurs.
    """
    f = as_series(forces)
    c = face_forces(side or side_of(f)).loc[f.index]
    key = {(round(r * 1e5), round(t, 6)): n for n, r, t in zip(c.index, c["r_m"], c["theta_deg"])}
    worst, node = 0.0, int(f.index[0])
    for n, r, t in zip(c.index, c["r_m"], c["theta_deg"]):
        m = key.get((round(r * 1e5), round(60.0 - t, 6)))
        if m is not None and abs(f[n] - f[m]) > worst:
            worst, node = float(abs(f[n] - f[m])), int(n)
    return worst / float(f.max()), node


def _load_centre(side: str) -> np.ndarray:
    return deck.pad_deck(side).xyz(ct.load_nodes(side))[:, :2].mean(axis=0)


def _thickness(side: str) -> float:
    z = deck.z_layout()
    return abs(z[f"{side}_friction_face"] - z[f"{side}_back"])


def implied_moment_arm(forces, mu: float = 0.4, side: str | None = None) -> dict:
    """Friction moment arm implied by a force distribution, from moment equilibrium.

    About in-plane axes through the back face, where the piston/paw loads and
    the (in-plane) abutment reactions act, the contact forces N_i and the
    friction forces mu N_i e_theta at the friction face (a height h above it)
    balance the applied load: ``P (c_N - c_L) = -h F_t`` with
    ``F_t = mu sum N_i e_theta,i``, ``P = sum N_i`` and c_L the centre of the
    load nodes of our reconstruction.  Returns the least-squares h and the part
    of the shift perpendicular to F_t (zero for an exact solution of our model),
    and, read the other way, the load centre ``c_N + h F_t / P`` that the
    forces imply with the model's thickness h.

    Returns
    -------
    dict
        ``h_m`` (implied arm), ``h_model_m`` (pad thickness), ``perpendicular_m``
        (shift component normal to F_t), ``shift_m`` (|c_N - c_L|),
        ``load_centre_r_m`` (ours), ``inferred_load_centre_r_m`` and
        ``inferred_load_centre_theta_deg`` (implied by the forces).
    """
    f = as_series(forces)
    side = side or side_of(f)
    c = face_forces(side).loc[f.index]
    N = f.to_numpy(float)
    P = N.sum()
    th = np.radians(c["theta_deg"].to_numpy())
    Ft = mu * np.array([np.dot(N, -np.sin(th)), np.dot(N, np.cos(th))])
    cN = np.array([np.dot(N, c["x_m"]), np.dot(N, c["y_m"])]) / P
    d = cN - _load_centre(side)
    e = Ft / np.linalg.norm(Ft)
    h = -float(np.dot(d, e)) * P / float(np.linalg.norm(Ft))
    perp = float(d[0] * e[1] - d[1] * e[0])
    cl = _load_centre(side)
    cl_inf = cN + _thickness(side) * Ft / P
    return {"h_m": h, "h_model_m": _thickness(side), "perpendicular_m": abs(perp),
            "shift_m": float(np.linalg.norm(d)),
            "load_centre_r_m": float(np.hypot(*cl)),
            "inferred_load_centre_r_m": float(np.hypot(*cl_inf)),
            "inferred_load_centre_theta_deg": float(np.degrees(np.arctan2(cl_inf[1], cl_inf[0])))}


def trailing_edge_gaps(result: ThesisPadContact) -> pd.Series:
    """Gap (m) opened between each friction-face node and the disc face (0 in contact)."""
    return pd.Series(np.maximum(result.result.gaps, 0.0), index=result.normal_forces.index, name="gap_m")


def summary(forces, side: str | None = None) -> dict:
    """Statistics of one nodal force distribution (ours: a result or Series; the thesis's: a Series).

    Keys: ``n_contact``, ``max_n``, ``std_n`` (population), ``sum_n``,
    ``centre_r_m``, ``centre_theta_deg``, ``leading_n`` (sum over theta < 6 deg),
    ``trailing_n`` (sum over theta > 54 deg), ``trailing_in_contact``, and for a
    result also ``trailing_lift_m`` (smallest gap over the trailing-edge nodes).
    """
    f = as_series(forces)
    side = side or side_of(f)
    th = face_forces(side).loc[f.index, "theta_deg"]
    lead, _ = published5("leading_edge_deg")
    trail, _ = published5("trailing_edge_deg")
    r, t = centre_of_force(f, side)
    out = {
        "n_contact": int((f > 0).sum()),
        "max_n": float(f.max()),
        "std_n": force_std(f),
        "sum_n": float(f.sum()),
        "centre_r_m": r,
        "centre_theta_deg": t,
        "leading_n": float(f[th < lead].sum()),
        "trailing_n": float(f[th > trail].sum()),
        "trailing_in_contact": int((f[th > trail] > 0).sum()),
    }
    if isinstance(forces, ThesisPadContact):
        g = trailing_edge_gaps(forces)
        out["trailing_lift_m"] = float(g[th > trail].min())
    return out


def summary_frame() -> pd.DataFrame:
    """:func:`summary` of the Appendix II forces and of ours (mu = 0, 0.4) for both pads."""
    rows = []
    for side in deck.SIDES:
        rows.append({"side": side, "case": "thesis (App. II), mu = 0.4", **summary(thesis_forces(side), side)})
        for mu in (0.0, 0.4):
            rows.append({"side": side, "case": f"ours, mu = {mu:g}", **summary(solve(side, mu))})
    return pd.DataFrame(rows)


def clear_caches() -> None:
    """Empty this module's caches (the next call recomputes)."""
    for f in (face_forces,):
        f.cache_clear()
