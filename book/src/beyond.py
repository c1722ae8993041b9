# ---
# jupyter:
#   jupytext:
#     text_representation:
#       extension: .py
#       format_name: percent
#       format_version: '1.3'
#       jupytext_version: 1.19.7
#   kernelspec:
#     display_name: Python 3
#     language: python
#     name: python3
# ---

# %% [markdown]
# # Beyond the thesis
#
# The thesis could afford one coarse model and a few solves of many hours each. One projected
# solve of our as-run model takes a few hundredths of a second, so this page asks questions
# the thesis could not: which parameters and which contact nodes feed each instability, what
# damping does to the onset of mode coupling (the thesis's §9.2 (i) recommendation), and how
# likely an instability is when the inputs are uncertain.
#
# **Baseline of every study**: `squeal.coupled_model()` with its defaults, i.e. the settled
# readings of the page {doc}`readings` (pad node 838 at 57°, $K_s$ per pad, literal friction
# direction, reconstructed abutments) in the *reduced* form the thesis ran (Guyan
# superelements, §7.2), μ = 0.4, $K_s$ = 24 MN/m and the leading-edge-biased Appendix II
# contact forces. Each section first verifies its solver on the two-degree-of-freedom
# friction model, whose eigenvalues are known in closed form, then checks the thesis-model
# numbers against an independent computation.

# %% tags=["remove-cell"]
# %matplotlib inline
import time

import numpy as np
import pandas as pd
from IPython.display import display

from squeal import coupled_model
from squeal.chapters.beyond import damping_study as ds
from squeal.chapters.beyond import probability as pr
from squeal.chapters.beyond import sensitivity_study as ss
from squeal.chapters.page import frame
from squeal.chapters.style import use_book_style

use_book_style()  # the book style for the session (the plot functions also apply it around each figure)

pd.set_option("display.width", 160)
T0 = time.perf_counter()

# %% [markdown]
# ## Eigenvalue sensitivities
#
# For the quadratic eigenproblem $(s^2 M + s C + K)\varphi = 0$ with left eigenvector
# $\psi$ ($\psi^H(s^2M + sC + K) = 0$), differentiating and multiplying by $\psi^H$ removes
# the unknown derivative of $\varphi$:
#
# $$\frac{ds}{dp} = -\frac{\psi^H (K' + s C' + s^2 M')\varphi}{\psi^H (2 s M + C)\varphi},$$
#
# and $d\sigma/dp$ is its real part (`squeal.solve.sensitivity`). One left and one right
# vector give the sensitivity to every parameter at once. The denominator vanishes where two
# eigenvalues coalesce (the onset of mode coupling is an exceptional point): there
# $s - s_c \propto \sqrt{p - p_c}$ and the derivative diverges like $1/\sqrt{p - p_c}$.
#
# **Verification on the 2-DOF model** (`HoffmannModel`, closed-form eigenvalues): the
# adjoint derivative $ds/d\mu$ against the derivative of the closed form and against central
# differences, and, just past the coalescence $\mu_c$, the product
# $d\sigma/d\mu \cdot \sqrt{\mu - \mu_c}$ against its analytical limit.

# %% tags=["nbval-check-output"]
chk = ss.hoffmann_check()
chk_show = chk.assign(s=chk["s"].round(6), ds_dmu=chk["ds_dmu"].round(6),
                      fd_agrees_1e4=chk["rel_err"] <= 1e-4)[["mu", "s", "ds_dmu", "fd_agrees_1e4"]]
display(frame(chk_show, headers={"s": "s (closed form)", "ds_dmu": "ds/dμ (adjoint)",
                                 "fd_agrees_1e4": "central difference agrees to 1e-4"},
              text=chk_show.to_string(index=False)))
co = ss.hoffmann_coalescence()
print(f"\nmu_c = {co.attrs['mu_c']:.6f}; limit of dsigma/dmu * sqrt(mu - mu_c) = {co.attrs['limit']:.6f}")
for _, r in co.iterrows():
    print(f"mu - mu_c = {r.mu_minus_mu_c:.0e}: dsigma/dmu = {r.dsigma_dmu:12.3f}, times sqrt = {r.scaled:.6f}")

# %% [markdown]
# The derivative grows without bound at the onset and the scaled product converges to its
# limit: at the coalescence a first-order sensitivity is meaningless, and a finite-difference
# check of it can only fail. Away from it (every operating point below lies well past
# the onset) adjoint and finite differences agree to better than $10^{-4}$.
#
# **Thesis model.** Each Table 7.1 family our model reproduces (A, B, C, F; matching rule of the
# Chapter 7 page) is taken at the $K_c$ of its largest growth rate on the thesis's 50 MN/m grid.
# The derivatives: $\partial K/\partial\mu = K_c K_\mu$, $\partial K/\partial K_c = K_n + \mu K_\mu$
# (every $k_i = F_i K_c / F_{TOT}$ scales), $\partial K/\partial K_s$ = the support springs per unit
# $K_s$, and for the friction-material modulus $E_f$ (both pads) the derivative of the Guyan
# superelements, $\hat K' = T^T K' T$ and $\hat M' = T'^T M T + T^T M T'$ with
# $T' = [0; -K_{ss}^{-1}(K'T)_s]$. The last column normalises: $p\,d\sigma/dp$ is the change of
# $\sigma$ (1/s) for a 100 % change of the parameter, to first order.

# %% tags=["nbval-check-output"]
study = ss.sensitivity_study(fd_check=False)
par = study["params"]
show = par.assign(f_khz=(par["f_hz"] / 1e3).round(3), sigma=par["sigma"].round(1),
                  dsigma_dp=par["dsigma_dp"].map(lambda v: f"{v:.4g}"),
                  p_dsigma_dp=par["p_dsigma_dp"].round(0))
show = show[["family", "kc_mn", "f_khz", "sigma", "parameter", "dsigma_dp", "p_dsigma_dp"]]
frame(show, headers={"sigma": "σ (1/s)", "dsigma_dp": "dσ/dp", "p_dsigma_dp": "p dσ/dp (1/s)"},
      text=show.to_string(index=False))

# %% [markdown]
# **Check against central differences** (direct solves of the 794-DOF model; $K_s$ rebuilds the
# model, $E_f$ re-does the pads' Guyan reductions) for family C, the strongest, and for its
# most sensitive contact node:

# %% tags=["nbval-check-output"]
model_c = coupled_model(kc=float(par.loc[par["family"] == "C", "kc_mn"].iloc[0]) * 1e6)
s_c, phi_c, psi_c = ss.mode_at(model_c, float(par.loc[par["family"] == "C", "f_hz"].iloc[0]))
sens_c = ss.parameter_sensitivities(model_c, s_c, phi_c, psi_c)
nodes_c = ss.node_sensitivities(model_c, s_c, phi_c, psi_c)
i_top = int(nodes_c["dsigma_dk"].abs().idxmax())
checks = [(name, sens_c[name], ss.finite_difference_check(model_c, s_c, name)) for name in ss.PARAMETERS]
ds_top = nodes_c.loc[i_top, "dsigma_dk"]
fd_top = ss.finite_difference_check(model_c, s_c, "k", pair=i_top)
checks.append((f"k_i, pad node {nodes_c.loc[i_top, 'pad_node']}", complex(ds_top), fd_top))
for name, a, fd in checks:
    rel = abs(fd.real - a.real) / abs(a.real)
    print(f"{name:24s} adjoint {a.real: .5e}  central difference {fd.real: .5e}  agree to 1e-4: {rel < 1e-4}")

# %% [markdown]
# Every parameter acts differently on each family. Friction feeds all four, as it must for
# mode coupling; a stiffer contact (higher $K_c$) weakens A, B and F at their operating points
# but strengthens C; a stiffer friction material strengthens B and F and weakens A and C. No
# single design change stabilises everything, as the thesis concludes from its parametric
# studies (§8.9).
#
# **Which contact nodes feed the instability.** The map shows $d\sigma/dk_i$ over both pad
# friction faces (red: stiffening the node raises the growth rate; marker size: the node's
# Appendix II force; crosses: the unloaded nodes 4824/14824, which carry no master DOF in the
# reduced model). The dashed line is the pad centreline; the leading edge (where the disc
# enters the pad, the edge the Appendix II forces favour, Ch 5) is at small $\theta$.

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Fig B.1 (ours, no thesis counterpart). Growth-rate sensitivity \u2202\u03c3/\u2202k_i (1/s per MN/m of nodal contact stiffness) over the inboard and outboard pad friction faces, one row per reproduced Table 7.1 family at its $K_c$ of largest growth.", "name": "fig-beyond-node-maps"}}
ss.plot_node_maps(study["nodes"]);

# %% tags=["nbval-check-output"]
bias = pd.concat({k: v for k, v in study["bias"].items()}, names=["family"]).reset_index(level=0)
bias["sum_per_MN"] = bias["sum_per_MN"].round(1)
bias = bias[["family", "side", "region", "sum_per_MN", "n_feeding", "n_nodes"]]
frame(bias, index=False, headers={"sum_per_MN": "sum of dσ/dk_i (1/s per MN/m)", "n_feeding": "nodes feeding",
                     "n_nodes": "nodes"}, text=bias.to_string(index=False))

# %% [markdown]
# The thesis's §8.5 finds the trailing-edge-biased distribution the least unstable and the
# uniform one the most, and reads this as support for moving the centre of pressure away from
# the leading edge. The sensitivities say that this is not a property of the edges as such:
# for family C (the strongest, 8 kHz) the *trailing*-edge nodes of the outboard pad feed the
# instability most, so moving stiffness there would, to first order, make C grow; for F
# the outboard leading edge damps the mode and its trailing edge feeds it; for A (at
# 250 MN/m, its largest growth) and B both edges of both pads mostly stabilise, A's outboard
# trailing edge most of all. The thesis's finding compares whole distributions over the
# whole $K_c$ range, in which different modes take the lead; its direction at one operating point
# depends on the mode. For a chamfer or a slot the map per mode is the relevant datum, not the
# edge.
#
# ## Damping and the destabilisation paradox
#
# With a viscous damping matrix the modes solve $(s^2M + sC + K)\varphi = 0$, solved in
# first-order form by `squeal.solve.cea.complex_modes`. `squeal.solve.damping` builds $C$ —
# Rayleigh $\alpha M + \beta K$, or modal damping of each component,
# $C = M\Phi\,\mathrm{diag}(2\zeta\omega_j)\Phi^T M$ on the component's modes, so disc and pads
# can be damped differently — and finds the critical friction coefficient by a scan and
# bisection of the largest real part in a band (`critical_mu`).
#
# **Verification on the 2-DOF model.** With dampers $c_1$ (tangential) and $c_2$ (normal) the
# characteristic polynomial is a quartic with closed-form coefficients
# (`squeal.chapters.beyond.damping_study`); its roots check the solver, and the Routh–Hurwitz
# condition gives the damped critical μ in closed form. For vanishing damping
# $c_i = \epsilon r_i$ the critical μ tends to a limit *below* the undamped coalescence value
# unless $r_1 = r_2$ (damping proportional to the mass here): an arbitrarily small but unequal
# damping lowers the onset — the destabilisation paradox.

# %% tags=["nbval-check-output"]
hc = ds.hoffmann_damped_check()
hc_show = hc.assign(mu_crit_solver=hc["mu_crit_solver"].round(6), mu_crit_hurwitz=hc["mu_crit_hurwitz"].round(6))
display(frame(hc_show, headers={"mu_crit_solver": "critical μ, solver", "mu_crit_hurwitz": "critical μ, Routh-Hurwitz"},
              text=hc_show.to_string(index=False)))
print(f"undamped mu_c = {co.attrs['mu_c']:.6f}")
par2 = ds.hoffmann_paradox()
paradox = par2.pivot(index="c", columns="case", values="mu_crit").round(4).sort_index(ascending=False)
display(frame(paradox, caption="Critical μ of the 2-DOF model against the damping scale c", text=paradox.to_string()))

# %% [markdown]
# The solver's onset sits slightly above the Hurwitz value (by a few $10^{-5}$) because it
# calls a mode unstable only when $\sigma > 10^{-6}|s|$ (the package's threshold); with a zero
# threshold they agree to $10^{-7}$ (`tests/solve/test_damping.py`).
#
# **Thesis model.** At $K_c$ = 300 MN/m (the §8.3 case) the main unstable modes are taken from an
# undamped μ sweep (episodes with $\sigma/2\pi \ge 10$); each mode's critical μ in its frequency
# window is followed as the modal damping ratio grows — equal on disc and pads, on the disc
# only, on the pads only — on the model's projection basis ($C$ projected like $K$). The scan
# steps μ by 0.1 over 0–0.8 before bisecting to 0.002.

# %% tags=["nbval-check-output"]
damp = ds.damping_study(zetas=(0.0, 0.002, 0.01, 0.02), n_scan=9, tol=2e-3)
damp["window_khz"] = damp.apply(lambda r: f"{r.f_lo_hz / 1e3:.2f}-{r.f_hi_hz / 1e3:.2f}", axis=1)
crit = damp.pivot_table(index=["window_khz", "case"], columns="zeta", values="mu_crit", sort=False).round(2)
frame(crit.set_axis([f"critical μ, ζ = {z:g}" for z in crit.columns], axis=1), headers={"window_khz": "window (kHz)"},
      caption="Critical μ of the main unstable modes at Kc = 300 MN/m (–: stable up to μ = 0.8)", text=crit.to_string())

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Fig B.2 (ours, no thesis counterpart). Critical friction coefficient against damping: 2-DOF model (closed form, left) and the main unstable modes of the thesis model at $K_c$ = 300 MN/m (open triangles: stable up to \u03bc = 0.8). Two panels per row, so that the text is shown at its 9\u201310 pt.", "name": "fig-beyond-damping"}}
ds.plot_damping(damp, par2);

# %% [markdown]
# Equal damping of disc and pads raises every critical μ, and 2 % of critical damping removes
# the 8 kHz and 9.8 kHz instabilities from the range altogether. Damping on one component only
# is a different matter: damping the disc alone drops the onset of the 5.9 kHz mode from 0.38 to
# about 0.11, and damping the pads alone (or the disc alone) lowers the onset of the 9.8 kHz
# mode at small ratios before raising it (for the 8.3 kHz mode the dip is below 0.01) — the destabilisation paradox on the thesis
# model. Adding damping to a brake model is therefore not a safe simplification in either
# direction: the thesis's undamped onsets are neither upper nor lower bounds.
#
# ## Probability of instability
#
# The inputs are uncertain: μ ~ U(0.3, 0.5) around the thesis's 0.4; $K_c$ ~ U(50, 600) MN/m,
# the range of every Chapter 7/8 sweep; $K_s$ log-uniform on 2.4–240 MN/m, the three values of
# §7.3.2; the friction-material modulus factor ~ U(0.5, 1.5) on the deck's 8 GPa (Ch 5 studies
# a softer material), stratified into 8 equiprobable levels so that each level's pad
# superelements and projection basis are built once; and the contact distribution — every
# loaded node's force times a log-normal factor (σ = 0.3), rescaled to keep each pad's total, as
# the §8.5 variants do. The four scalars follow a scrambled Sobol sequence. Each sample is one
# dense eigen-solve of the projected model (basis: the level's structure modes to 33 kHz plus
# residual vectors of the interface pairs and of the support springs, so that $K_s$ changes are
# represented); the samples run through the sweep executor (`squeal.sweep`; serial here, a
# process pool in `benchmarks/bench_probability.py`, which runs 1 024 samples).
#
# **Check**: one sample against a direct solve of the 794-DOF model with the same inputs.

# %% tags=["nbval-check-output"]
pm = pr.ProbabilityModel()
r = pr.sample_inputs(4, seed=1).iloc[3]
dc = pr.direct_check(pm, r)
print(f"sample: mu {r['mu']:.3f}, Kc {r['kc'] / 1e6:.0f} MN/m, Ks {r['ks'] / 1e6:.1f} MN/m, E_f x {r['pad_E']:.4f}")
print(f"modes in 2-11 kHz: direct {dc['n_direct']}, projected {dc['n_projected']}; "
      f"unstable (direct): {dc['n_unstable']}; max |dsigma| < 0.5 1/s: {dc['max_dsigma'] < 0.5}")

# %% tags=["nbval-check-output"]
N_PAGE = 256
smp, tab = pr.run_samples(N_PAGE, seed=0, pm=pm)
prob = pr.band_probabilities(smp, tab)
print(f"{N_PAGE} Sobol samples")
prob_show = prob.assign(p=prob["p"].round(3), ci_lo=prob["ci_lo"].round(3), ci_hi=prob["ci_hi"].round(3),
                        spearman=prob["spearman"].round(2))
display(frame(prob_show, headers={"ci_lo": "95 % CI, low", "ci_hi": "95 % CI, high"},
              text=prob_show.to_string(index=False)))
print(f"P(any unstable mode in 2-11 kHz) = {np.mean(tab.groupby('point')['unstable'].any().reindex(range(N_PAGE), fill_value=False)):.3f}")

# %% [markdown]
# With these input ranges most samples have an unstable mode somewhere in the band, and the
# upper bands (8–11 kHz, the 7D/8D families A, C, F) are the most likely to squeal; the
# intervals are Wilson 95 % intervals for the page's 256 samples. The input most correlated
# (Spearman) with a band's largest growth rate is mostly $K_c$ (the pressure) — the thesis's
# central parameter — and the friction-material modulus in the others; the perturbation of the
# contact distribution leads in none. The probabilities depend on the stated input
# distributions, which are ours, not the thesis's: they show what the model makes of plausible
# scatter, not a prediction for a real brake.

# %% tags=["remove-cell"]
print(f"page computed in {time.perf_counter() - T0:.0f} s")
