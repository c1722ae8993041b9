"""The pad mode-label rule of §4.4.2 (bending B<k>, twisting T<k>, ear modes BE / TE, in-plane IP)."""

from __future__ import annotations

import numpy as np
import pandas as pd
from numpy.polynomial import legendre as _leg

__all__ = ["PAD_LABEL_RULE", "pad_shape_features"]


#: Thresholds of the pad mode-label rule (:class:`PadModel`, thesis §4.4.2).
PAD_LABEL_RULE = {
    "transverse_min": 0.5,   # below: in-plane mode 'IP'
    "ear_ratio": 0.2,        # rms w(face) / rms w(ears) below: ear mode 'BE' / 'TE'
    "even_min": 0.5,         # even-in-rho share of w(face) at or above: bending
    "floor": 0.05,           # sign changes ignore |values| < floor x max |profile|
    "deg_s": 6,              # Legendre degree along the pad (face fit)
}


def _sign_changes(values, floor):
    v = np.asarray(values, float)
    v = v[np.abs(v) > floor]
    return int(np.sum(np.sign(v[1:]) != np.sign(v[:-1])))


def pad_shape_features(pad, shapes, rule=None) -> pd.DataFrame:
    """Label and the quantities of the §4.4.2 label rule for free-set mode shapes of a pad.

    The rule is stated on :class:`squeal.thesis.components.PadModel`.

    Parameters
    ----------
    pad : PadModel
    shapes : ndarray (n_dof, m)
        Mode shapes over the free DOFs (e.g. ``modes().shapes`` or
        :meth:`guyan_modes` shapes).
    rule : dict, optional
        Overrides of :data:`PAD_LABEL_RULE`.

    Returns
    -------
    pandas.DataFrame
        One row per mode: ``label``, ``transverse`` (share of w^2),
        ``even`` (even-in-rho share on the face), ``centre_changes`` (sign
        changes of c(s)), ``pad_lines`` (nodal lines across the pad incl.
        the ears), ``twist_changes`` (sign changes of phi(s)),
        ``face_ear_ratio`` (rms w face / rms w ears), ``ear_bend_share``
        (bending part / (bending + twisting part) of the ears).
    """
    rr = dict(PAD_LABEL_RULE, **(rule or {}))
    U = np.asarray(shapes, float)
    U = U[:, None] if U.ndim == 1 else U
    f = np.nan_to_num(pad.system.nodal_field(U))
    s, rho, ear = pad.pad_coordinates()
    r, th, _ = pad.mesh.cylindrical()
    face = pad.face_mask()
    deg = int(rr["deg_s"])
    V = _leg.legvander(s[face], deg)[:, :, None] * _leg.legvander(rho[face], 2)[:, None, :]
    A = V.reshape(face.sum(), -1)
    grid = np.linspace(s[face].min(), s[face].max(), 201)
    Pg = _leg.legvander(grid, deg)
    ears = []
    for sel, sgn in ((ear & (s < 0), -1), (ear & (s > 0), 1)):
        t0, r0 = th[sel].mean(), r[sel].mean()
        xs, xr = r[sel] * (th[sel] - t0), r[sel] - r0
        xtip = r0 * ((th[sel].min() if sgn < 0 else th[sel].max()) - t0)
        ears.append((sel, xs, xr, np.column_stack([np.ones(sel.sum()), xs, xr]), xtip))
    rows = []
    for j in range(U.shape[1]):
        w = f[:, 2, j]
        ip2 = float(np.sum(f[:, 0, j] ** 2 + f[:, 1, j] ** 2))
        w2 = float(w @ w)
        trans = w2 / max(w2 + ip2, 1e-300)
        C = np.linalg.lstsq(A, w[face], rcond=None)[0].reshape(deg + 1, 3)
        ev = np.einsum("nij,ij->n", V[:, :, [0, 2]], C[:, [0, 2]])
        od = V[:, :, 1] @ C[:, 1]
        even = float(ev @ ev) / max(float(ev @ ev + od @ od), 1e-300)
        centre = Pg @ (C[:, 0] - 0.5 * C[:, 2])             # P_2(0) = -1/2
        twist = Pg @ C[:, 1]
        vb = vt = 0.0
        tips = []
        for sel, xs, xr, E, xtip in ears:
            a, b, c = np.linalg.lstsq(E, w[sel], rcond=None)[0]
            vb += float(np.sum((b * xs) ** 2))
            vt += float(np.sum((c * xr) ** 2))
            tips.append(a + b * xtip)
        fl = rr["floor"] * np.abs(centre).max(initial=0.0)
        n_c = _sign_changes(centre, fl)
        lines = _sign_changes(np.r_[tips[0], centre, tips[1]], fl)
        n_t = _sign_changes(twist, rr["floor"] * np.abs(twist).max(initial=0.0))
        rms_face = np.sqrt(np.mean(w[face] ** 2))
        rms_ear = np.sqrt(np.mean(w[ear] ** 2))
        ratio = rms_face / max(rms_ear, 1e-300)
        bend = vb / max(vb + vt, 1e-300)
        if trans < rr["transverse_min"]:
            label = "IP"
        elif ratio < rr["ear_ratio"]:
            label = "BE" if bend >= 0.5 else "TE"
        elif even >= rr["even_min"]:
            label = f"B{max(lines - 1, 0)}"
        else:
            label = f"T{n_t}"
        rows.append(dict(label=label, transverse=trans, even=even, centre_changes=n_c,
                         pad_lines=lines, twist_changes=n_t, face_ear_ratio=ratio,
                         ear_bend_share=bend))
    return pd.DataFrame(rows)
