r"""Damping and the destabilisation paradox on the 2-DOF model and the thesis model (issue 13 §3).

The thesis's CEA is undamped; §9.2 (i) lists damping among the extensions.
Here the complex modes of :math:`(s^2 M + s C + K) \varphi = 0` are found
with modal damping of each component (:func:`squeal.solve.damping.component_damping`:
ratio :math:`\zeta_d` on every mode of the disc superelement,
:math:`\zeta_p` on every mode of each pad on its springs), and the critical
friction coefficient of the main unstable modes is followed as the damping
grows -- equal on disc and pads, on the disc only, on the pads only.

2-DOF model (:class:`squeal.physics.lumped.HoffmannModel`, dampers c1 on x, c2 on y)
    :math:`\det(s^2 M + s C + K(\mu)) = a_4 s^4 + a_3 s^3 + a_2 s^2 + a_1 s + a_0`,
    :math:`a_4 = m^2`, :math:`a_3 = m(c_1 + c_2)`,
    :math:`a_2 = m(k_{11} + K_{22}) + c_1 c_2`, :math:`a_1 = c_1 K_{22} + c_2 k_{11}`,
    :math:`a_0 = k_{11} K_{22} - k_{12}(k_{12} + \mu k_3)`, :math:`K_{22} = k_{22} + k_3`.
    The Routh--Hurwitz condition :math:`a_3 a_2 a_1 - a_3^2 a_0 - a_4 a_1^2 > 0`
    fails first when :math:`a_0` reaches :math:`(a_3 a_2 a_1 - a_4 a_1^2) / a_3^2`:
    a closed form for the damped critical :math:`\mu` (:func:`hoffmann_damped_mu_crit`).
    For vanishing damping :math:`c_i = \epsilon r_i` this tends to
    :math:`a_0 = q (T - q)`, :math:`q = (r_1 K_{22} + r_2 k_{11})/(r_1 + r_2)`,
    :math:`T = k_{11} + K_{22}`, which is below the undamped coalescence value
    :math:`T^2/4` unless :math:`r_1 = r_2`: an arbitrarily small unequal damping
    lowers the critical :math:`\mu` (the destabilisation paradox).

Thesis model baseline: :func:`squeal.coupled_model` defaults (settled
readings, reduced form), K_s = 24 MN/m, at K_c = 300 MN/m (the §8.3 case),
projected on the model's basis (the same one for every mu and damping: C is
projected like K).
"""

from __future__ import annotations

import math

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from squeal.chapters.style import OKABE_ITO, book_style
from squeal.physics.lumped import HoffmannModel
from squeal.solve.cea import complex_modes
from squeal.solve.damping import component_damping, critical_mu, shift_invert_margin
from squeal.thesis import coupled_analysis as ca
from squeal.thesis.coupled import coupled_model

__all__ = ["hoffmann_damped_mu_crit", "hoffmann_paradox", "KC_STUDY", "ZETAS", "CASES",
           "main_modes", "ThesisDamping", "damping_study", "plot_damping", "hoffmann_damped_check"]

#: K_c of the thesis-model study (the §8.3 mu study), N/m.
KC_STUDY = 300e6
#: Damping ratios examined.
ZETAS = (0.0, 0.002, 0.005, 0.01, 0.02)
#: Which components carry the ratio: name -> (disc factor, pad factor).
CASES = {"equal": (1.0, 1.0), "disc only": (1.0, 0.0), "pads only": (0.0, 1.0)}


def hoffmann_damped_mu_crit(h: HoffmannModel) -> float:
    """Routh-Hurwitz critical mu of the damped 2-DOF model (module docstring); needs c1 + c2 > 0.

    Returns ``inf`` when the flutter boundary is not reached for mu > 0.
    """
    if h.c1 + h.c2 <= 0:
        raise ValueError("c1 + c2 must be > 0 (use HoffmannModel.mu_crit for the undamped model)")
    k11, k12, k22 = h.k_struct
    K22 = k22 + h.k3
    m, c1, c2 = h.m, h.c1, h.c2
    a4, a3 = m * m, m * (c1 + c2)
    a2, a1 = m * (k11 + K22) + c1 * c2, c1 * K22 + c2 * k11
    a0c = (a3 * a2 * a1 - a4 * a1**2) / a3**2
    if k12 >= 0:
        return math.inf
    mu = (k11 * K22 - k12**2 - a0c) / (k12 * h.k3)
    return mu if mu > 0 else 0.0


def hoffmann_paradox(eps=(1e-1, 3e-2, 1e-2, 3e-3, 1e-3, 1e-4), h: HoffmannModel | None = None):
    """Critical mu of the 2-DOF model against damping size for c on x only, y only and both."""
    h = HoffmannModel() if h is None else h
    rows = []
    for e in eps:
        for case, (r1, r2) in {"x only": (1, 0), "y only": (0, 1), "equal": (1, 1)}.items():
            hd = HoffmannModel(h.m, h.k1, h.k2, h.alpha1_deg, h.alpha2_deg, h.k3, e * r1, e * r2)
            rows.append(dict(c=e, case=case, mu_crit=hoffmann_damped_mu_crit(hd)))
    out = pd.DataFrame(rows)
    out.attrs["mu_crit_undamped"] = h.mu_crit
    return out


def main_modes(model, mu_values=tuple(np.round(np.arange(0.0, 0.801, 0.025), 3)),
               min_sigma_ansys=10.0) -> pd.DataFrame:
    """The undamped unstable episodes of a mu sweep with max sigma/2pi >= ``min_sigma_ansys``.

    One row per mode (first episode of each branch): ``f_lo_hz, f_hi_hz`` (its
    frequency range widened by 2 %), ``mu_first`` on the grid.
    """
    sw = ca.sweep_mu(mu_values, model=model)
    ep = ca.unstable_episodes(sw)
    ep = ep[ep["max_sigma_ansys"] >= min_sigma_ansys].drop_duplicates("branch")
    return pd.DataFrame({"f_lo_hz": 0.98 * ep["f_min_hz"].to_numpy(),
                         "f_hi_hz": 1.02 * ep["f_max_hz"].to_numpy(),
                         "mu_first": ep["p_first"].to_numpy(),
                         "max_sigma_ansys": ep["max_sigma_ansys"].to_numpy()})


class ThesisDamping:
    """The projected mu family of the thesis model with component modal damping.

    ``K(mu) = Phi^T (K_s + K_c K_n) Phi + mu Phi^T K_c K_mu Phi``, ``M_r = Phi^T M Phi``
    and ``C_r = Phi^T C(zeta_d, zeta_p) Phi`` on the model's basis.
    """

    def __init__(self, model):
        self.model = model
        self.basis = model.basis()
        fam = self.basis.reduce_family(model.family("mu"))
        self.K0, self.K1, self.M = fam.K0, fam.K1, fam.M
        comps = model.component_dofs()
        Ks, M = model.K_struct, model.M
        self._C = {c: self.basis.reduce(component_damping(Ks, M, comps, {c: 1e-2}))
                   for c in comps}

    def C(self, zeta_disc, zeta_pads):
        """Projected damping for ratios zeta_disc (disc modes) and zeta_pads (each pad's modes)."""
        z = {"disc": zeta_disc, "inboard": zeta_pads, "outboard": zeta_pads}
        if any(not (0 <= v < 1) for v in z.values()):
            raise ValueError("zeta_disc and zeta_pads must lie in [0, 1)")
        return sum(self._C[c] * (z[c] / 1e-2) for c in self._C)

    def critical_mu(self, zeta_disc, zeta_pads, band_hz, mu_range=(0.0, 0.8), n_scan=17,
                    tol=1e-3):
        """:func:`squeal.solve.damping.critical_mu` in ``band_hz`` (banded shift-invert solves)."""
        C = self.C(zeta_disc, zeta_pads)
        return critical_mu(self.K0, self.K1, self.M, C if np.any(C) else None, band_hz,
                           mu_range, n_scan, tol, margin=shift_invert_margin())


def damping_study(kc=KC_STUDY, zetas=ZETAS, cases=CASES, modes=None, n_scan=17,
                  tol=1e-3) -> pd.DataFrame:
    """Critical mu of the main unstable modes against the damping ratio, per case.

    Returns one row per (mode, case, zeta): ``f_lo_hz, f_hi_hz, case, zeta,
    mu_crit`` (NaN: stable up to mu = 0.8), ``f_hz`` at the onset, ``status``,
    ``shift`` (mu_crit minus the undamped value).  ``n_scan`` values of mu in
    [0, 0.8] are scanned (an instability window narrower than the step can
    be missed), then the onset is bisected to ``tol``.
    """
    model = coupled_model(kc=kc)
    td = ThesisDamping(model)
    modes = main_modes(model) if modes is None else modes
    rows = []
    for j, m in modes.iterrows():
        band = (float(m["f_lo_hz"]), float(m["f_hi_hz"]))
        r0 = td.critical_mu(0.0, 0.0, band, n_scan=n_scan, tol=tol)
        for case, (fd, fp) in cases.items():
            for z in zetas:
                r = r0 if z == 0 else td.critical_mu(fd * z, fp * z, band, n_scan=n_scan, tol=tol)
                rows.append(dict(mode=j, f_lo_hz=band[0], f_hi_hz=band[1], case=case, zeta=z,
                                 mu_crit=r.mu, f_hz=r.f_hz, status=r.status,
                                 shift=r.mu - r0.mu))
    return pd.DataFrame(rows)


@book_style()
def plot_damping(table: pd.DataFrame, paradox: pd.DataFrame | None = None, ncol: int = 2):
    """Critical mu against damping ratio per mode and case (and the 2-DOF curves).

    ``ncol`` panels per row (at most 8.4 in wide, the book's column at 100 dpi, so that
    the 9-10 pt text of the book style is shown at that size); the thesis-model panels
    share one legend below them, off the data.  A mode stable up to the top of the scan
    (``mu_crit`` NaN) is marked by an open triangle at mu = 0.8.
    """
    if not 1 <= int(ncol) <= 3:
        raise ValueError(f"plot_damping: ncol must be 1, 2 or 3; got {ncol!r}")
    modes = list(dict.fromkeys(table["mode"]))
    n = len(modes) + (paradox is not None)
    ncol = min(int(ncol), n)
    nrow = -(-n // ncol)
    fig, axs = plt.subplots(nrow, ncol, figsize=(8.4 if ncol > 1 else 4.6, 2.9 * nrow), squeeze=False)
    axs = axs.ravel()
    for ax in axs[n:]:
        ax.set_visible(False)
    k = 0
    if paradox is not None:
        ax = axs[0]
        for case, g in paradox.groupby("case"):
            ax.semilogx(g["c"], g["mu_crit"], "o-", ms=4, label=case)
        ax.axhline(paradox.attrs["mu_crit_undamped"], color="k", ls="--", lw=0.8, label="undamped")
        ax.set_xlabel("damper c (N s/m)")
        ax.set_ylabel(r"critical $\mu$")
        ax.set_title("2-DOF model", fontsize=10)
        ax.legend(fontsize=9, ncol=2, loc="lower center", bbox_to_anchor=(0.5, 0.1))   # in the empty band
        k = 1
    cases = list(dict.fromkeys(table["case"]))
    colours = {c: OKABE_ITO[i % len(OKABE_ITO)] for i, c in enumerate(cases)}
    for i, mode in enumerate(modes):
        ax = axs[k + i]
        t = table[table["mode"] == mode]
        for case, g in t.groupby("case", sort=False):
            ax.plot(100 * g["zeta"], g["mu_crit"], "o-", ms=4, color=colours[case], label=case)
            stable = g[g["mu_crit"].isna()]
            ax.plot(100 * stable["zeta"], np.full(len(stable), 0.8), "^", mfc="none", ms=7, color=colours[case])
        ax.set_xlabel("damping ratio (%)")
        ax.set_ylabel(r"critical $\mu$")
        ax.set_ylim(0.0, 0.85)
        ax.set_title(f"{t['f_lo_hz'].iloc[0] / 1e3:.2f}–{t['f_hi_hz'].iloc[0] / 1e3:.2f} kHz", fontsize=10)
    if modes:
        h, lab = axs[k].get_legend_handles_labels()
        h.append(plt.Line2D([], [], ls="none", marker="^", mfc="none", color="0.3", ms=7))
        lab.append(r"stable up to $\mu$ = 0.8")
        fig.legend(h, lab, loc="outside lower center", ncol=len(lab), fontsize=9, frameon=False,
                   title="thesis model, damped:", title_fontsize=9)
    return fig


def hoffmann_damped_check(cases=((0.02, 0.0), (0.0, 0.02), (0.01, 0.03), (0.02, 0.02)), mu=0.4):
    """Damped 2-DOF model: solver roots vs the quartic's, critical_mu vs Routh-Hurwitz."""
    rows = []
    for c1, c2 in cases:
        h = HoffmannModel(c1=c1, c2=c2)
        k11, k12, k22 = h.k_struct
        K22 = k22 + h.k3
        coeffs = [h.m**2, h.m * (c1 + c2), h.m * (k11 + K22) + c1 * c2, c1 * K22 + c2 * k11,
                  k11 * K22 - k12 * (k12 + mu * h.k3)]
        r = np.roots(coeffs)
        r = np.sort_complex(r[r.imag > 0])
        s, _ = complex_modes(h.K(mu), h.M, h.C)
        K1 = np.array([[0.0, h.k3], [0.0, 0.0]])
        res = critical_mu(h.K(0.0), K1, h.M, h.C, tol=1e-9)
        rows.append(dict(c1=c1, c2=c2, roots_agree=bool(np.allclose(np.sort_complex(s), r, rtol=1e-10)),
                         mu_crit_solver=res.mu, mu_crit_hurwitz=hoffmann_damped_mu_crit(h)))
    return pd.DataFrame(rows)
