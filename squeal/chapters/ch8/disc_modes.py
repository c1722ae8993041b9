"""§8.8: the free disc's doublets, their splitting by slots and the rotation study's disc modes.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from squeal.thesis.components import DiscModel

__all__ = ["doublets", "splits_expected", "antinode_offset_deg", "cyclic_peak_deg",
           "rotation_summary"]


# ----------------------------------------------------------------------------- slotted disc
def doublets(disc: DiscModel, orders=range(2, 9), fmax_hz=14000.0, reduced=False) -> pd.DataFrame:
    """Lower and upper frequency of the first diametral pair of each order.

    The two lowest-frequency modes classified as order k
    (:meth:`squeal.thesis.components.DiscModel.classify`) form the pair (no nodal
    circle); ``split_hz = f2 - f1``, ``rel_split = split / mean``.
    ``reduced=True`` uses the modes of the Guyan reduction onto the SUBDISC
    masters (UZ, :meth:`squeal.thesis.components.ComponentModel.guyan_modes`), the disc
    substructure of the thesis's coupled run; otherwise the full shell model.
    """
    if reduced:
        md = disc.guyan_modes(disc.master_dofs(), 0.0, fmax_hz)
        f, o = np.asarray(md.freq_hz), disc.classify_shapes(md.shapes).order
    else:
        f = np.asarray(disc.modes(0.0, fmax_hz).freq_hz)
        o = disc.classify(0.0, fmax_hz).order
    rows = []
    for k in orders:
        ff = np.sort(f[o == k])
        if ff.size < 2:
            rows.append(dict(order=k, f1_hz=np.nan, f2_hz=np.nan, split_hz=np.nan, rel_split=np.nan))
            continue
        f1, f2 = ff[:2]
        rows.append(dict(order=k, f1_hz=f1, f2_hz=f2, split_hz=f2 - f1, rel_split=2 * (f2 - f1) / (f1 + f2)))
    return pd.DataFrame(rows)


def splits_expected(slots: int, order: int) -> bool:
    """True if an order-``order`` diametral pair splits with ``slots`` equispaced slots (2k = 0 mod n)."""
    return slots > 0 and (2 * order) % slots == 0


def antinode_offset_deg(disc: DiscModel, freq_hz: float, order: int, slot_axis_deg: float = 3.0,
                        slots: int = 6) -> float:
    """Angle between the nearest antinode of a disc mode and a slot axis, deg (0 .. 90/order).

    The transverse displacement on the outer ring is fitted with
    ``a cos k theta + b sin k theta``; antinodes lie at ``atan2(b, a)/k +
    m 180/k``.  0 means antinodes over the slots, ``90/k`` nodes over them.
    """
    md = disc.modes(0.0, max(2 * freq_hz, 100.0))
    j = int(np.argmin(np.abs(md.freq_hz - freq_hz)))
    fld = disc.system.nodal_field(md.shapes[:, j])
    r, th, _ = disc.mesh.cylindrical()
    outer = np.isclose(r, r.max())
    w = fld[outer, 2]
    t = th[outer]
    A = np.column_stack([np.cos(order * t), np.sin(order * t)])
    a, b = np.linalg.lstsq(A, w, rcond=None)[0]
    phase = np.degrees(np.arctan2(b, a)) / order
    period = 180.0 / order
    d = (phase - slot_axis_deg) % period
    return float(min(d, period - d))


# ----------------------------------------------------------------------------- rotation
def cyclic_peak_deg(angles_deg, values, period_deg=30.0) -> float:
    r"""Angle (mod ``period_deg``) at which the first harmonic of period ``period_deg`` peaks.

    ``c = sum_i v_i exp(-2 pi j theta_i / P)``; for ``v = cos(2 pi (theta -
    phi) / P)`` it is ``(N/2) exp(-2 pi j phi / P)``, so the peak is at
    ``-arg(c) P / 2 pi`` (mod P).  The samples must cover whole periods evenly (e.g. 0..54 deg in
    6-degree steps for P = 30).  NaN if the harmonic vanishes.
    """
    a = np.asarray(angles_deg, float)
    v = np.asarray(values, float)
    if a.shape != v.shape or a.size < 3:
        raise ValueError("angles_deg and values need the same shape, at least 3 samples")
    c = np.sum(v * np.exp(-2j * np.pi * a / period_deg))
    if abs(c) < 1e-12 * max(1.0, np.abs(v).sum()):
        return float("nan")
    return float((-np.angle(c) * period_deg / (2 * np.pi)) % period_deg)


def rotation_summary(results: dict, kc_op=550e6, window=0.08, min_share=0.3) -> pd.DataFrame:
    """Modes M, N, O, P of the rotated six-slot disc (Figs 8.18a/b), one row per angle.

    Each unstable point is assigned by the free disc mode that carries the
    largest share (at least ``min_share``) of the disc's motion
    (:class:`CaseResult` ``points``): the *lower* 6D doublet member -> M, the
    *upper* -> N (the thesis's definition of M and N, §8.8), a 7D mode -> O,
    an 8D mode -> P.  6D points are kept only within ``window`` (8 %) of the
    free doublet frequencies.  Columns: ``angle_deg``; ``M``, ``N`` (largest
    sigma/2pi over the K_c sweep, 0 if stable throughout) with ``M_kc``,
    ``M_kc_lo``, ``M_kc_hi`` (MN/m, K_c of the max and the unstable range) and
    the same for N; ``O``, ``P`` (largest over K_c) and ``O_at``, ``P_at`` at
    ``kc_op`` (550 MN/m, the thesis's comparison point).

    ``results``: ``{name: CaseResult}`` of cases ``rot_<angle>``.
    """
    rows = []
    for name, res in results.items():
        if not name.startswith("rot_"):
            continue
        ang = float(dict(res.case.options).get("slot_rotation_deg", 0.0))
        dm = res.disc_modes
        six = dm[dm["order"] == 6].sort_values("freq_hz")["freq_hz"].to_numpy()[:2]
        p = res.points
        p = p[p["disc_mode_share"] >= min_share]
        row = dict(angle_deg=ang)
        for lab, sel in (("M", np.isclose(p["disc_mode_hz"], six[0]) if six.size else False),
                         ("N", np.isclose(p["disc_mode_hz"], six[1]) if six.size > 1 else False),
                         ("O", p["disc_mode_order"] == 7), ("P", p["disc_mode_order"] == 8)):
            q = p[sel] if not isinstance(sel, bool) else p.iloc[0:0]
            if lab in "MN" and len(q):
                q = q[(q["f_hz"] >= (1 - window) * six[0]) & (q["f_hz"] <= (1 + window) * six[-1])]
            row[lab] = float(q["sigma_ansys"].max()) if len(q) else 0.0
            row[f"{lab}_kc"] = float(q.loc[q["sigma_ansys"].idxmax(), "param"]) / 1e6 if len(q) else np.nan
            row[f"{lab}_kc_lo"] = float(q["param"].min()) / 1e6 if len(q) else np.nan
            row[f"{lab}_kc_hi"] = float(q["param"].max()) / 1e6 if len(q) else np.nan
            at = q[np.isclose(q["param"].astype(float), kc_op)]
            row[f"{lab}_at"] = float(at["sigma_ansys"].max()) if len(at) else 0.0
        rows.append(row)
    return pd.DataFrame(rows).sort_values("angle_deg").reset_index(drop=True)
