"""Shapes of complex modes: principal real part, disc harmonics and nodal pattern (§7.4.1), phases (Table 7.2)."""

from __future__ import annotations

import numpy as np
import pandas as pd

from squeal.thesis.coupled import CoupledModel
from squeal.thesis.coupled_analysis.sweeps import CoupledSweep

__all__ = [
    "CALIPER_ARC_DEG",
    "PHASE_NODES",
    "principal_real",
    "disc_harmonics",
    "disc_nodal_pattern",
    "phase_study",
]

#: Caliper arc over the disc (§7.4), degrees, centred on the pad centreline (30 deg).
CALIPER_ARC_DEG = 93.0
_PAD_CENTRE_DEG = 30.0
#: Representative nodes of §7.3.4 as used here (the printed 4480/21220/14480 do not
#: exist or lie outside the pad; see data/declared_deviations.csv, ch7-phase-nodes).
PHASE_NODES = {"inboard": 4430, "disc": 20520, "outboard": 14430}


def principal_real(v) -> np.ndarray:
    r"""Real shape of a complex mode at the phase that maximises ``||Re(e^{-j a} v)||``.

    ``Re(e^{-ja} v)`` is the displaced shape of eq 7.6 at one instant; the
    maximising ``a`` solves ``tan 2a = 2 Re(v)·Im(v) / (|Re v|^2 - |Im v|^2)``.
    """
    v = np.asarray(v, complex)
    x, y = v.real, v.imag
    a = 0.5 * np.arctan2(2 * np.sum(x * y, axis=0), np.sum(x * x, axis=0) - np.sum(y * y, axis=0))
    return np.real(v * np.exp(-1j * a))


def _disc_w(model: CoupledModel, v):
    """Transverse (global z) displacement of the disc nodes, and their r, theta (rad)."""
    nodes = model.component_nodes()["disc"]
    f = model.nodal_field(np.asarray(v), frame="global")
    pos = model.mesh.index_of(nodes)
    w = np.nan_to_num(f[pos, 2])
    r, th, _ = model.mesh.cylindrical(nodes)
    return w, r, th


def disc_harmonics(model: CoupledModel, v, n_max=29) -> np.ndarray:
    r"""Share of the disc's transverse mean-square motion in each circumferential order n.

    On each ring of nodes ``w(theta) = sum_n (a_n cos n theta + b_n sin n theta)``
    (complex ``a_n, b_n``: a complex mode can travel); the share of order n
    is ``sum_rings (|a_n|^2 + |b_n|^2)/2`` (``|a_0|^2`` for n = 0) over the
    total, weighted by the number of nodes.  Rings of 60 nodes resolve
    n <= 29.

    Returns
    -------
    ndarray (n_max + 1,) or (n_max + 1, m) for several modes (columns sum to <= 1).
    """
    w, r, th = _disc_w(model, v)
    W = w if w.ndim == 2 else w[:, None]
    power = np.zeros((n_max + 1, W.shape[1]))
    total = np.zeros(W.shape[1])
    for rr in np.unique(np.round(r, 6)):
        idx = np.flatnonzero(np.isclose(r, rr))
        A = np.column_stack([np.ones(idx.size)] + [f(n * th[idx]) for n in range(1, n_max + 1)
                                                    for f in (np.cos, np.sin)])
        c = np.linalg.lstsq(A, W[idx], rcond=None)[0]
        power[0] += idx.size * np.abs(c[0]) ** 2
        power[1:] += idx.size * 0.5 * (np.abs(c[1::2]) ** 2 + np.abs(c[2::2]) ** 2)
        total += np.sum(np.abs(W[idx]) ** 2, axis=0)
    share = power / np.where(total > 0, total, 1.0)
    return share[:, 0] if w.ndim == 1 else share


def _crossings(theta_deg, x):
    """Angles (deg) where x changes sign along increasing theta, linear interpolation."""
    s = np.sign(x)
    i = np.flatnonzero(s[:-1] * s[1:] < 0)
    t = theta_deg[i] + (theta_deg[i + 1] - theta_deg[i]) * x[i] / (x[i] - x[i + 1])
    return t


def disc_nodal_pattern(model: CoupledModel, v, arc_deg=CALIPER_ARC_DEG,
                       centre_deg=_PAD_CENTRE_DEG) -> dict:
    """Nodes and antinodes of the disc's real shape on its outer edge (§7.4.1, §7.4.2).

    The shape is :func:`principal_real` of ``v``; its transverse displacement on
    the outer ring (r = 120 mm, 60 nodes) is scanned along theta.  Nodes are
    sign changes, antinodes the extrema between consecutive nodes.  Counted
    separately outside and inside the caliper arc ``centre +/- arc/2``.

    Returns
    -------
    dict
        ``nodes_outside, antinodes_outside, nodes_inside, antinodes_inside,
        nodes_total, spacing_outside_deg`` (mean angle between successive nodes
        outside the arc), ``implied_order`` (360 / (2 x spacing), the §7.4.1
        argument), ``dominant_order`` (largest :func:`disc_harmonics` share)
        and ``dominant_share``.
    """
    w, r, th = _disc_w(model, principal_real(v))
    outer = np.isclose(r, r.max())
    thd = np.degrees(th[outer]) % 360.0
    o = np.argsort(thd)
    # start the scan at the end of the caliper arc so that the outside run is contiguous
    start = (centre_deg + arc_deg / 2) % 360.0
    t = (thd[o] - start) % 360.0
    o2 = np.argsort(t)
    t, x = t[o2], w[outer][o][o2]
    t = np.r_[t, 360.0]
    x = np.r_[x, x[0]]
    nodes = _crossings(t, x)
    outside_len = 360.0 - arc_deg
    inside = nodes > outside_len
    # antinodes: extremum of |x| between consecutive nodes (cyclic)
    anti = []
    if nodes.size >= 2:
        bounds = np.r_[nodes, nodes[0] + 360.0]
        tt = np.r_[t, t[1:] + 360.0]
        xx = np.r_[x, x[1:]]
        for a, b in zip(bounds[:-1], bounds[1:]):
            sel = (tt > a) & (tt < b)
            if np.any(sel):
                anti.append(tt[sel][np.argmax(np.abs(xx[sel]))] % 360.0)
    anti = np.array(anti)
    out_nodes = nodes[~inside]
    spacing = float(np.mean(np.diff(out_nodes))) if out_nodes.size >= 2 else np.nan
    h = disc_harmonics(model, v)
    return dict(nodes_outside=int(out_nodes.size), antinodes_outside=int(np.sum(anti <= outside_len)),
                nodes_inside=int(inside.sum()), antinodes_inside=int(np.sum(anti > outside_len)),
                nodes_total=int(nodes.size), spacing_outside_deg=spacing,
                implied_order=360.0 / (2 * spacing) if spacing == spacing else np.nan,
                dominant_order=int(np.argmax(h)), dominant_share=float(np.max(h)))


def phase_study(sw: CoupledSweep, branch: int, values=None, nodes=PHASE_NODES) -> pd.DataFrame:
    r"""Normal-displacement phases at the representative nodes along a branch (Table 7.2).

    For each parameter value the branch's eigenvector component UZ at the
    inboard-pad, disc and outboard-pad nodes is taken as computed (unit
    modal mass, arbitrary global phase); phases ``phi = atan2(Im, Re)`` (eq 7.7 with the quadrant), and
    the differences (wrapped to (-180, 180]) pad - disc and inboard - outboard,
    which do not depend on the global phase.  ``fold`` columns give the
    distance from a standing (0 or 180 deg) relation, ``min(|d|, 180 - |d|)``,
    zero for a real (uncoupled, stable) mode.
    """
    values = sw.values if values is None else np.atleast_1d(values)
    rows = []
    m = sw.model
    idx = {k: m.index([n], "uz")[0] for k, n in nodes.items()}
    for val in values:
        pt = int(np.argmin(np.abs(sw.values - val)))
        s, v = sw.mode(branch, point=pt)
        c = {k: v[i] for k, i in idx.items()}
        ph = {k: np.degrees(np.angle(z)) for k, z in c.items()}
        row = dict(param=sw.values[pt], sigma=s.real, sigma_ansys=s.real / (2 * np.pi),
                   f_hz=s.imag / (2 * np.pi))
        for k in nodes:
            row[f"{k}_re"], row[f"{k}_im"], row[f"{k}_phase_deg"] = c[k].real, c[k].imag, ph[k] % 360
        for a, b in (("inboard", "disc"), ("outboard", "disc"), ("inboard", "outboard")):
            d = (ph[a] - ph[b] + 180.0) % 360.0 - 180.0
            row[f"d_{a}_{b}_deg"] = d
            row[f"fold_{a}_{b}_deg"] = min(abs(d), 180.0 - abs(d))
        rows.append(row)
    return pd.DataFrame(rows)
