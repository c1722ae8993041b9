r"""Probability of instability of the thesis model under uncertain inputs (issue 13 §4).

Baseline: :func:`squeal.coupled_model` defaults (settled readings, reduced
form).  Inputs and their distributions (:data:`INPUTS`), drawn by a scrambled
Sobol sequence (``scipy.stats.qmc``) for the four scalars:

* ``mu`` ~ U(0.3, 0.5): around the thesis's 0.4 (§7.2); §8.3 finds the
  critical values of the main modes in 0.35-0.6;
* ``kc`` ~ U(50, 600) MN/m: the K_c range of every Ch 7/8 sweep (§7.3.1);
* ``ks`` log-uniform on [2.4, 240] MN/m: the three support stiffnesses of §7.3.2;
* ``pad_E`` (friction-material modulus factor) ~ U(0.5, 1.5) x 8 GPa
  (deck MAT 3), Ch 5 studying a softer friction material; it is
  *stratified* into :data:`N_LEVELS` equiprobable levels (the midpoint
  quantiles) so that each level's pad superelements and projection basis
  are built once and reused;
* contact forces: each loaded node's Appendix II force times a log-normal
  factor (``sigma_ln = 0.3``), then rescaled so that each pad's total is
  unchanged (as the Ch 8.5 uniform and mirrored distributions keep it);
  unloaded nodes stay unloaded, so the contact set -- and the basis -- do
  not change.  Reported as the sample's leading-edge share of the force.

Each sample is one dense eigen-solve of the projected system

.. math:: K_r = \Phi^T K_s(E_f) \Phi + (K_s - K_{s0}) \Phi^T S \Phi
          + A\,\mathrm{diag}(k)\,A^T + \mu\,B\,\mathrm{diag}(s_i k)\,A^T,

``A`` / ``B`` the projected normal / friction directions of the pairs
(:mod:`squeal.fe.elements.interface`), ``S = dK/dK_s`` (support springs
act on master DOFs).  The basis of each level
(:func:`squeal.solve.projection.build_basis`) holds the modes of the level's
structure up to 33 kHz plus residual-flexibility vectors for the interface
pairs *and* the support-spring DOFs (so that K_s changes are represented).

Output per 1 kHz band in 2-11 kHz: probability that the band holds an
unstable mode, Wilson 95 % interval, and the input with the largest |Spearman
rho| against the band's largest growth rate.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
from scipy import stats
from scipy.stats import qmc

from squeal.chapters.beyond.sensitivity_study import (
    friction_material_stiffness,
    pad_modulus_structure,
    support_derivative,
)
from squeal.fe.elements.interface import assemble_interface
from squeal.solve.cea import complex_modes, instability_threshold
from squeal.solve.projection import build_basis
from squeal.solve.sweeps import sweep
from squeal.thesis.coupled import coupled_model

__all__ = ["INPUTS", "N_LEVELS", "FORCE_SIGMA_LN", "BANDS_HZ", "sample_inputs",
           "perturbed_forces", "ProbabilityModel", "run_samples", "wilson_interval",
           "band_probabilities", "direct_check"]

#: Input distributions (see module docstring): name -> (kind, lo, hi).
INPUTS = {"mu": ("uniform", 0.3, 0.5), "kc": ("uniform", 50e6, 600e6),
          "ks": ("log-uniform", 2.4e6, 240e6), "pad_E": ("uniform (stratified)", 0.5, 1.5)}
#: Equiprobable levels of the friction-material modulus factor.
N_LEVELS = 8
#: Log-normal spread of each loaded node's contact force.
FORCE_SIGMA_LN = 0.3
#: 1 kHz bands of the thesis's 2-11 kHz CEA band.
BANDS_HZ = tuple((f, f + 1000.0) for f in range(2000, 11000, 1000))


def _levels():
    lo, hi = INPUTS["pad_E"][1:]
    return lo + (hi - lo) * (np.arange(N_LEVELS) + 0.5) / N_LEVELS


def sample_inputs(n: int, seed: int = 0) -> pd.DataFrame:
    """``n`` samples: mu, kc, ks, pad_E (level value), level, seed (of the force noise)."""
    if int(n) < 1:
        raise ValueError(f"n (number of samples) must be >= 1, got {n!r}")
    u = qmc.Sobol(d=4, scramble=True, seed=seed).random(int(n))
    lo, hi = INPUTS["mu"][1:]
    mu = lo + (hi - lo) * u[:, 0]
    lo, hi = INPUTS["kc"][1:]
    kc = lo + (hi - lo) * u[:, 1]
    lo, hi = INPUTS["ks"][1:]
    ks = np.exp(np.log(lo) + (np.log(hi) - np.log(lo)) * u[:, 2])
    level = np.minimum((u[:, 3] * N_LEVELS).astype(int), N_LEVELS - 1)
    return pd.DataFrame({"mu": mu, "kc": kc, "ks": ks, "pad_E": _levels()[level], "level": level,
                         "seed": seed * 1_000_003 + np.arange(int(n))})


def perturbed_forces(forces, sides, seed, sigma_ln=FORCE_SIGMA_LN) -> np.ndarray:
    """Forces times log-normal factors, rescaled so each side's total is kept; zeros stay zero."""
    f = np.asarray(forces, float)
    rng = np.random.default_rng(seed)
    g = f * rng.lognormal(0.0, sigma_ln, f.size)
    sides = np.asarray(sides)
    for s in np.unique(sides):
        sel = sides == s
        g[sel] *= f[sel].sum() / g[sel].sum()
    return g


class ProbabilityModel:
    """Projected thesis model, one basis per friction-material level (picklable worker).

    Calling it with a row of :func:`sample_inputs` (as a tuple ``(mu, kc, ks,
    level, seed)``) returns ``(s, None)``: the eigenvalues in 2-11 kHz.
    """

    def __init__(self, band_hz=(2000.0, 11000.0), cutoff_factor=3.0):
        model = coupled_model()
        D = friction_material_stiffness(model)
        self.band = band_hz
        p = model.pairs
        self.forces = p["force_n"].to_numpy()
        self.sides = p["side"].to_numpy()
        self.sign = np.where(self.sides == "outboard", 1.0, -1.0)
        self.ftot = model.options.ftot
        self.ks0 = model.options.ks
        xyz = model.mesh.coords_of(p["pad_node"].to_numpy())
        th = np.degrees(np.arctan2(xyz[:, 1], xyz[:, 0]))
        self.leading = th < 30.0
        active = self.forces > 0
        self.active = active
        dofs = model.interface_dofs[active]
        S = support_derivative(model)
        sup = np.flatnonzero(S.diagonal())
        n = model.n_dof
        Nv = np.zeros((n, dofs.shape[0]))
        Tv = np.zeros((n, dofs.shape[0]))
        j = np.arange(dofs.shape[0])
        for col, dof, sign in ((Nv, dofs[:, 1], 1.0), (Nv, dofs[:, 3], -1.0),
                               (Tv, dofs[:, 0], 1.0), (Tv, dofs[:, 2], -1.0)):
            ok = dof >= 0
            col[dof[ok], j[ok]] += sign
        self.levels = []
        for factor in _levels():
            Ks, M = pad_modulus_structure(model, factor, D)
            b = build_basis(Ks, M, band_hz[1], interface_dofs=sup, pairs=dofs,
                            cutoff_factor=cutoff_factor)
            Phi = b.Phi
            self.levels.append(dict(K0=b.reduce(Ks), S=b.reduce(S), M=b.Mr, A=Phi.T @ Nv,
                                    B=Phi.T @ Tv, size=b.size))

    def matrices(self, mu, kc, ks, level, seed):
        """Projected ``(K, M)`` of one sample (``seed=None``: the Appendix II forces)."""
        L = self.levels[int(level)]
        f = self.forces if seed is None else perturbed_forces(self.forces, self.sides, seed)
        k = (f / self.ftot * kc)[self.active]
        sk = self.sign[self.active] * k
        K = L["K0"] + (ks - self.ks0) * L["S"] + (L["A"] * k) @ L["A"].T \
            + mu * (L["B"] * sk) @ L["A"].T
        return K, L["M"]

    def leading_share(self, seed):
        """Leading-edge share (theta < 30 deg) of the perturbed total force."""
        f = perturbed_forces(self.forces, self.sides, seed)
        return float(f[self.leading].sum() / f.sum())

    def __call__(self, row):
        """Eigenvalues in the band of one sample ``(mu, kc, ks, level, seed)``: ``(s, None)``."""
        mu, kc, ks, level, seed = row
        K, M = self.matrices(mu, kc, ks, level, seed)
        s, _ = complex_modes(K, M, None, self.band[0], self.band[1], vectors=False)
        return s, None


class _Worker:
    """Picklable sample index -> eigenvalues (the sweep's values are the indices)."""

    def __init__(self, pm, rows):
        self.pm, self.rows = pm, rows

    def __call__(self, i):
        return self.pm(self.rows[int(i)])


def run_samples(n: int, seed: int = 0, executor=None, pm: ProbabilityModel | None = None):
    """Solve ``n`` samples through :func:`squeal.solve.sweeps.sweep` (any executor).

    Returns ``(samples, table)``: the inputs (plus ``leading_share``) and the
    sweep table (``point, sigma, f_hz, unstable`` per eigenvalue).
    """
    pm = ProbabilityModel() if pm is None else pm
    smp = sample_inputs(n, seed)
    rows = list(smp[["mu", "kc", "ks", "level", "seed"]].itertuples(index=False, name=None))
    res = sweep(_Worker(pm, rows), range(len(rows)), kind="modes", executor=executor, track=False)
    if len(res.errors):
        raise RuntimeError(f"{len(res.errors)} samples failed: {res.errors['error'].iloc[0]}")
    smp["leading_share"] = [pm.leading_share(sd) for sd in smp["seed"]]
    return smp, res.table


def wilson_interval(k, n, z=1.959963984540054):
    """Wilson score interval ``(lo, hi)`` for ``k`` successes in ``n`` trials (95 % default)."""
    k, n = np.asarray(k, float), np.asarray(n, float)
    if np.any(n <= 0) or np.any((k < 0) | (k > n)):
        raise ValueError("need 0 <= k <= n and n > 0")
    p = k / n
    den = 1 + z**2 / n
    c = (p + z**2 / (2 * n)) / den
    h = z * np.sqrt(p * (1 - p) / n + z**2 / (4 * n**2)) / den
    return c - h, c + h


def band_probabilities(samples: pd.DataFrame, table: pd.DataFrame, bands=BANDS_HZ) -> pd.DataFrame:
    """Per band: n_unstable, p, Wilson 95 % interval, most correlated input and its Spearman rho.

    The correlation is with the band's largest ``sigma - sigma_thr`` per sample
    (the margin to instability; -1e9 if the band holds no eigenvalue).
    """
    n = len(samples)
    t = table.copy()
    t["margin"] = t["sigma"] - instability_threshold(t["sigma"] + 1j * t["omega"])
    inputs = ["mu", "kc", "ks", "pad_E", "leading_share"]
    rows = []
    for lo, hi in bands:
        sel = t[(t["f_hz"] >= lo) & (t["f_hz"] < hi)]
        g = sel.groupby("point")["margin"].max().reindex(range(n), fill_value=-1e9)
        unst = g.to_numpy() > 0
        k = int(unst.sum())
        wl, wh = wilson_interval(k, n)
        rho = {c: stats.spearmanr(samples[c], g.to_numpy()).statistic for c in inputs}
        rho = {c: (0.0 if not np.isfinite(r) else r) for c, r in rho.items()}
        top = max(rho, key=lambda c: abs(rho[c]))
        rows.append(dict(band_khz=f"{lo / 1e3:.0f}-{hi / 1e3:.0f}", n_unstable=k, p=k / n,
                         ci_lo=float(wl), ci_hi=float(wh), top_input=top, spearman=rho[top]))
    return pd.DataFrame(rows)


def direct_check(pm: ProbabilityModel, sample) -> dict:
    """One sample projected (``pm``) and by a direct solve of the 794-DOF model, same inputs.

    Returns counts of modes in the band, unstable count (direct) and max |d sigma| (1/s)
    between each direct eigenvalue and its nearest projected one.
    """
    m = coupled_model()
    Ks, M = pad_modulus_structure(m, sample["pad_E"])
    f = perturbed_forces(pm.forces, pm.sides, int(sample["seed"]))
    K = (Ks + (sample["ks"] - m.options.ks) * support_derivative(m)
         + assemble_interface(m.interface_dofs, f / m.options.ftot * sample["kc"], sample["mu"],
                              m.pairs["side"].to_numpy(), m.n_dof))
    sd, _ = complex_modes(K, M, None, *pm.band, vectors=False)
    sp_, _ = pm((sample["mu"], sample["kc"], sample["ks"], int(sample["level"]), int(sample["seed"])))
    dsig = max(abs(sp_[np.argmin(np.abs(sp_ - x))].real - x.real) for x in sd)
    return dict(n_direct=int(sd.size), n_projected=int(sp_.size),
                n_unstable=int(np.sum(sd.real > instability_threshold(sd))), max_dsigma=float(dsig))
