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
# # Chapter 6: contact stiffness from surface roughness
#
# Chapter 6 of the thesis turns the roughness of the pad and the disc into a single number,
# the normal stiffness $K$ of the pad–disc interface, and makes it a function of the brake
# line pressure. Chapter 7 then spreads $K$ over the interface nodes in proportion to the
# nodal contact forces (eq 3.3).

# %% tags=["parameters", "hide-input"]
# The page's parameters (papermill's "parameters" cell). The exploration near the end (the interface at this
# line pressure) follows them; Sections 2-7 compare with the thesis and always use its
# inputs (they say so when these differ).
pressure_bar = 10.0   # line pressure, bar (§6.4.5: 10)

# %% tags=["remove-cell"]
# %matplotlib inline
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from IPython.display import HTML

from squeal import declared_deviations, load_table, published
from squeal.chapters.ch6 import ParametersNote, frame
from squeal.chapters.ch6 import overview as ov
from squeal.chapters.ch6 import appendix as ap
from squeal.chapters.ch6 import gw, interface_stiffness, use_book_style
from squeal.chapters.ch6 import tables as gt

pd.set_option("display.precision", 4)
use_book_style()  # the book style: 100 dpi, >= 9 pt, Okabe-Ito colours, constrained layout


THESIS = dict(pressure_bar=10.0)
PAGE = dict(pressure_bar=pressure_bar)
thesis_parameters_note = ParametersNote(THESIS, PAGE, "10 bar")

# %% tags=["nbval-check-output", "remove-input"]
box = ov.verdict_box()
box

# %% [markdown]
# This page recomputes every number of the chapter:
#
# 1. the Greenwood–Williamson (GW) integrals $F_n(h)$, exactly, beside the two graphs the
#    thesis's program read them from;
# 2. the surface parameters of Table 6.2 (summit radius $\beta$, density $\eta$, bandwidth
#    $\Omega$) — and why the stated materials do not give the stated $\Omega$;
# 3. the stiffness–pressure line of Fig 6.12 and eq 6.49 (and the three different values the
#    thesis gives for 10 bar);
# 4. Table 6.4 (three pad surfaces);
# 5. the sensitivity studies of Figs 6.13–6.15;
# 6. the total force and the nodal example of §6.4.5.
#
# Two computational paths run side by side throughout: **exact** ($F_n$ evaluated to
# ~1e-14, module `squeal.physics.gw`) and **program** (a re-implementation of the thesis's Appendix I
# program, which reads $h(P/c)$ and $F_{1/2}/F_{3/2}$ off digitised graphs; module
# `squeal.thesis.gw_appendix`). The comparison tables are built in `squeal.chapters.ch6.tables`, where each
# tolerance is explained; in short: one unit of the last printed digit for numbers the thesis
# computed, the ~1 % graph-reading uncertainty of the program when exact values are compared
# with the program's, and 1 % for values the thesis read off its own figures.

# %% [markdown]
# ## 1 The Greenwood–Williamson integrals
#
# **Thesis claim (§6.2.3.1).** For a rough surface with Gaussian summit heights pressed on a
# smooth flat, the load is $P = c\,F_{3/2}(h)$ (eq 6.21), with
# $c = \tfrac43 E'\beta^{1/2}\eta A_0\sigma^{3/2}$ (eq 6.22) and
# $F_n(h) = (2\pi)^{-1/2}\int_h^\infty (s-h)^n e^{-s^2/2}\,ds$ (eq 6.20). Differentiating with
# respect to the separation $d = \sigma h$ gives the contact stiffness
# $K = \frac{3}{2\sigma}\frac{F_{1/2}(h)}{F_{3/2}(h)}P$ (eq 6.24). The separation must stay
# positive, which caps $P/c$ (the thesis says at 0.4; exactly it is $F_{3/2}(0) = 0.4300$).
#
# `gw.gw_integral(n, h)` evaluates $F_n$ for any $n \ge 0$ (closed form for $n = 0$, the
# parabolic cylinder function $F_n = \Gamma(n+1)e^{-h^2/4}D_{-n-1}(h)/\sqrt{2\pi}$ for
# moderate $h$, Gauss–Laguerre quadrature for $h \ge 2.5$); the tests check it against
# quadrature, the closed form of $F_1$, the recurrence $F_{n+1} = nF_{n-1} - hF_n$ and the
# large-$h$ series. The thesis's program instead interpolates between points read off two
# graphs (Figs 6.6 and 6.7, after Thomas & Sayles); those readings are stored as data and
# plotted here against the exact curves.

# %% mystnb={"figure": {"caption": "Fig 6.A (ours). Left: the GW integrals. Middle and right: the two graphs the Appendix I program digitised (points, joined as the program interpolates) against the exact functions (lines). The shaded band is the range of loads the thesis used (1\u201311 bar on the disc surface).", "name": "fig-ch6-gw-functions"}} tags=["hide-input"]
h = np.linspace(-1.5, 4.5, 301)
fig, ax = plt.subplots(1, 3, figsize=(8.4, 3.4))
for n in (0, 0.5, 1, 1.5):
    ax[0].semilogy(h, gw.gw_integral(n, h), label=f"$F_{{{n:g}}}$")
ax[0].set(xlabel="h", ylabel="$F_n(h)$", title="GW integrals (eq 6.20)", ylim=(1e-6, 5))
ax[0].legend()
gh = ap.graph_h()
lr = np.linspace(-5, np.log10(0.999 * gw.separation_limit()), 200)
ax[1].plot(lr, gw.separation(10**lr), "k-", label="exact, eq 6.21")
g = gh[gh.log10_load_ratio <= 0.5]
ax[1].plot(g.log10_load_ratio, g.h, "o--", color="C3", ms=4, label="Appendix I readings")
run = gt.program_run()
band = np.log10(run.load_ratio.agg(["min", "max"]))
ax[1].axvspan(*band, color="0.85")
ax[1].axhline(0, color="0.5", lw=0.8)
ax[1].set(xlabel="log10(P/c)", ylabel="h", title="Fig 6.6: separation")
ax[1].legend()
gr = ap.graph_ratio()
hh = np.linspace(-3, 3.5, 200)
ax[2].plot(hh, gw.stiffness_ratio(hh), "k-", label="exact")
ax[2].plot(gr.h, gr.ratio, "o--", color="C3", ms=4, label="Appendix I readings")
ax[2].axvspan(run.h_graph.min(), run.h_graph.max(), color="0.85")
ax[2].set(xlabel="h", ylabel="$F_{1/2}/F_{3/2}$", title="Fig 6.7: stiffness ratio")
ax[2].legend()
plt.show()

# %%
hb = np.linspace(run.h_graph.min(), run.h_graph.max(), 201)
print(f"over 1-11 bar: max |h_graph - h_exact|         = {np.abs(run.h_graph - run.h_exact).max():.3f}")
print(f"               max ratio reading error          = {100 * np.abs(ap.appendix_ratio(hb) / gw.stiffness_ratio(hb) - 1).max():.1f} %")
print(f"               K, program vs exact              = {100 * (run.k_graph_n_per_m / run.k_exact_n_per_m - 1).min():+.1f} % to "
      f"{100 * (run.k_graph_n_per_m / run.k_exact_n_per_m - 1).max():+.1f} %")
print(f"               reading uncertainty of K (0.5 mm) = {100 * run.reading_uncertainty.min():.2f} % to {100 * run.reading_uncertainty.max():.2f} %")
print(f"at P/c = 1e-5: h_graph - h_exact                 = {ap.appendix_separation(1e-5) - gw.separation(1e-5):+.3f}")

# %% [markdown]
# Over the loads the thesis used (shaded) the program's readings are within 0.06 of the exact
# separation and within 2 % of the exact ratio; the two errors partly cancel in $K$. A
# reading error of 0.5 mm on each figure (the program's readings are given to 0.5 mm; 35 mm
# per unit of $h$, 35.6 mm per unit of the ratio) propagates to about 1 % in $K$ — the
# tolerance used below when exact values meet the program's. Outside the shaded band the
# graphs drift further, which does not matter for any thesis number.

# %% [markdown]
# ## 2 Inputs (Tables 6.1–6.3)
#
# **Thesis claim (§6.4.3–6.4.4).** The measured roughness (Talysurf profiles, digitised) is
# $\sigma = 11.38$ µm, $a = 0.057$ /mm for the disc and $\sigma = 51.78$ µm, $a = 0.081$ /mm
# for the pad (Table 6.1); the moduli are 120 and 8 GPa with $\nu = 0.25$ (Table 6.2); the
# yield strengths are 345 MPa (cast iron, Table 6.3) and 20 MPa (friction material, §6.4.4.1).
# The effective modulus (eq 6.9) is 8.000 GPa, i.e. the disc is effectively rigid.
#
# The Appendix I program uses the same numbers, with the disc rms to one more digit
# (11.384 µm) and — unused — the two variances, whose square roots confirm Table 6.1.

# %% tags=["remove-input"]
thesis_parameters_note()

# %%
s = load_table("ch6_surfaces")
frame(s[["surface", "rms_um", "rms_program_um", "variance_program_um2", "decay_per_mm", "modulus_mpa", "poisson", "yield_mpa"]],
      headers={"rms_um": "rms roughness (µm)", "rms_program_um": "rms, program (µm)",
               "variance_program_um2": "variance, program (µm²)", "decay_per_mm": "decay a (1/mm)",
               "modulus_mpa": "modulus E (MPa)", "poisson": "Poisson's ratio", "yield_mpa": "yield stress (MPa)"})

# %% tags=["nbval-check-output"]
gt.inputs_table()

# %% [markdown]
# ## 3 Table 6.2 and the bandwidth discrepancy
#
# **Thesis claim (§6.2.3.1, §6.4.4).** Thomas & Sayles's model needs a bandwidth
# $\Omega = \omega_u/a$: the rms slope of the surface is capped by plasticity,
# $\tan\theta \approx \sigma_y/E$ (eqs 6.28–6.29), giving $m_2 = \frac{2}{\pi}(\sigma_y/E)^2$
# (eq 6.30), and eq 6.32, $m_2 = 4a^2\sigma^2(\Omega - \tan^{-1}\Omega)$, is solved for
# $\Omega$. Then $m_4 = 4a^4\sigma^2(\Omega^3/3 - \Omega + \tan^{-1}\Omega)$ (eq 6.33),
# $\eta = m_4/(6\pi\sqrt3\,m_2)$ (eq 6.25) and $\beta = 1/(1.50\sqrt{m_4})$ (eq 6.27). The
# thesis reports $\Omega = 24.148$ (pad) and $1088.3$ (disc), and the $\beta$, $\eta$ of
# Table 6.2.
#
# The OCR text of these equations is clean; only the constant of eq 6.27 is a rounding
# (Nayak's $8/(3\sqrt\pi) = 1.5045$; the thesis's numbers need 1.50, which is what we use).
# Note also that the prefactor 4 of eqs 6.31–6.33 makes $m_0 \to 2\pi\sigma^2$ rather than
# $\sigma^2$ for a wide band; the thesis's $\beta$ and $\eta$ follow from it, so we keep it.
#
# **Finding.** The printed $\beta$ and $\eta$ follow exactly from the printed $\Omega$. But the
# stated materials do **not** give those $\Omega$ by eq 6.30 as printed (which is also what
# the Appendix I listing does, with $E' = 8$ GPa for both surfaces): that gives
# $\Omega = 0.588$ for the pad and 704.5 for the disc. Both printed values are reproduced to
# all their digits by $m_2 = \frac{2}{\pi}\,\sigma_y/E$ — the ratio *not* squared — with each
# surface's *own* modulus (20 MPa / 8 GPa, 345 MPa / 120 GPa). Keeping eq 6.30 as printed,
# the thesis's $\Omega$ would need $\sigma_y = 400$ MPa for the pad and 429 MPa for the disc.
# This "reconstructed" rule is an inference from the outputs (target: the printed $\Omega$);
# it is labelled as such wherever it is used (Table 6.4 and the sensitivity studies, which
# need $\Omega$ from the materials). The baseline uses the printed $\Omega$ themselves.

# %% tags=["remove-input"]
thesis_parameters_note()

# %% tags=["hide-input"]
om = gt.omega_paths()
OM_DIGITS = {"omega": 3, "beta_mm": 4, "eta_per_mm2": 5, "c_disc_n": 0, "k_10bar_exact_mn_per_m": 1,
             "k_10bar_program_mn_per_m": 1}
frame(om[["rule", "surface", *OM_DIGITS]].round(OM_DIGITS), digits=OM_DIGITS,
      headers={"omega": "Ω", "beta_mm": "β (mm)", "eta_per_mm2": "η (1/mm²)", "c_disc_n": "c, disc (N)",
               "k_10bar_exact_mn_per_m": "K at 10 bar, exact (MN/m)",
               "k_10bar_program_mn_per_m": "K at 10 bar, program (MN/m)"})

# %% tags=["hide-input"]
frame(gt.omega_yield_needed().round(2), digits=2,
      headers={"omega_thesis": "Ω, thesis", "yield_needed_eq630_mpa": "yield stress needed, eq 6.30 (MPa)",
               "yield_needed_unsquared_own_e_mpa": "yield stress needed, unsquared with own E (MPa)"})

# %% mystnb={"figure": {"caption": "Fig 6.B (ours). Bandwidth \u03a9 from the yield strength for both rules (eq 6.30 as printed with E' = 8 GPa; unsquared ratio with the surface's own modulus). Horizontal: the thesis's printed \u03a9; vertical: the stated yield strengths. Only the unsquared rule meets the printed \u03a9 at the stated yield strengths.", "name": "fig-ch6-omega"}} tags=["hide-input"]
fig, ax = plt.subplots(1, 2, figsize=(8.4, 4.2))
t2 = load_table("ch6_table6_2").set_index("surface")
sf = load_table("ch6_surfaces").set_index("surface")
base = interface_stiffness.thesis_interface()
for a_, w in zip(ax, ("pad", "disc")):
    srf = base.surface(w)
    ys = np.logspace(0, 3.3, 120) * 1e6
    for squared, e, lab in ((True, base.modulus, "eq 6.30 as printed, E'"), (False, sf.loc[w, "modulus_mpa"] * 1e6, "unsquared, own E")):
        omg = [gw.Surface.from_material(srf.rms, srf.decay, y, e, squared=squared).omega for y in ys]
        a_.loglog(ys / 1e6, omg, label=lab)
    a_.axhline(t2.loc[w, "omega"], color="k", ls="--", lw=0.8, label=f"printed $\\Omega$ = {t2.loc[w, 'omega']:g}")
    a_.axvline(sf.loc[w, "yield_mpa"], color="0.4", ls=":", label=f"stated yield {sf.loc[w, 'yield_mpa']:g} MPa")
    a_.set(xlabel="yield strength (MPa)", ylabel=r"bandwidth $\Omega$", title=w)
    a_.legend(fontsize=9, ncol=2, loc="upper center", bbox_to_anchor=(0.5, -0.2), frameon=False)  # off the data
plt.show()

# %% tags=["nbval-check-output"]
gt.table_6_2()

# %% [markdown]
# With eq 6.30 as printed the disc summit radius doubles (0.83 instead of 0.43 mm), the pad's
# becomes meaningless (9 m), and $K$ at 10 bar falls by 4.4 % (465.9 instead of 487.2 MN/m,
# exact functions). It also reverses the trend of Fig 6.13 (section 6 below). See declared
# deviation `ch6-omega-rule`.

# %% [markdown]
# ## 4 Stiffness against line pressure: Fig 6.12 and eq 6.49
#
# **Thesis claim (§6.4.4).** Only the disc surface's $c$ and $\sigma$ enter eqs 6.21 and
# 6.24 (the small disc asperities dominate; the composite radius is still used in $c$). At
# 1 bar (173 N) $P/c$ is $1.59\times10^{-2}$ for the pad surface and $2\times10^{-4}$ for the
# disc, and the pad summits are 33 times larger than the disc's. Computed from 1 to 11 bar,
# the stiffness "can be approximated" by $K = 47221\,P$ (eq 6.49, $P$ in bar, printed unit
# N/m — the program works in N/mm, so this is 47.2 MN/m per bar). Elsewhere the thesis quotes
# 496 MN/m at 10 bar "from figure 6.12" (§6.4.5) and 279.90 MN/m at 5.7 bar (about 1 kN).
#
# The program's load loop, re-run with the thesis's inputs (printed $\Omega$), beside the
# exact functions:

# %% tags=["remove-input"]
thesis_parameters_note()

# %% tags=["hide-input"]
run = gt.program_run()
show = run.assign(
    k_graph_mn_per_m=run.k_graph_n_per_m * 1e-6,
    k_exact_mn_per_m=run.k_exact_n_per_m * 1e-6,
    exact_minus_graph_pct=100 * (run.k_exact_n_per_m / run.k_graph_n_per_m - 1),
    reading_uncertainty_pct=100 * run.reading_uncertainty,
)[["pressure_bar", "load_n", "load_ratio", "h_graph", "h_exact", "ratio_graph", "ratio_exact", "k_graph_mn_per_m", "k_exact_mn_per_m",
   "exact_minus_graph_pct", "reading_uncertainty_pct"]]
frame(show, digits={"load_ratio": "{:.3e}", "load_n": 1, "pressure_bar": 0, "h_graph": 3, "h_exact": 3,
                    "ratio_graph": 3, "ratio_exact": 3, "k_graph_mn_per_m": 3, "k_exact_mn_per_m": 3,
                    "exact_minus_graph_pct": 3, "reading_uncertainty_pct": 3},
      headers={"pressure_bar": "line pressure (bar)", "load_n": "load (N)", "load_ratio": "load ratio P/c",
               "h_graph": "separation h, graph", "h_exact": "h, exact", "ratio_graph": "ratio, graph",
               "ratio_exact": "ratio, exact", "k_graph_mn_per_m": "K, program (MN/m)",
               "k_exact_mn_per_m": "K, exact (MN/m)", "exact_minus_graph_pct": "exact − program (%)",
               "reading_uncertainty_pct": "reading uncertainty (%)"})

# %% [markdown]
# Straight lines through these points, which is what eq 6.49 is:

# %% tags=["hide-input"]
fits = pd.concat(
    [gt.linear_fits(run.pressure_bar, run.k_graph_n_per_m).assign(path="program"),
     gt.linear_fits(run.pressure_bar, run.k_exact_n_per_m).assign(path="exact")]
)
frame(fits.round(2).set_index(["path", "fit"]), digits=2,
      headers={"slope_mn_per_m_per_bar": "slope (MN/m per bar)", "intercept_mn_per_m": "intercept (MN/m)",
               "k_10bar_mn_per_m": "K at 10 bar (MN/m)", "k_5p7bar_mn_per_m": "K at 5.7 bar (MN/m)"})

# %% mystnb={"figure": {"caption": "Fig 6.12 recomputed. Left: K against line pressure (program path: points; exact functions: line), with eq 6.49, the least-squares line through the origin, and the three single values the thesis quotes. Right: K/P, which falls by 17 % from 1 to 11 bar: K is not proportional to P.", "name": "fig-ch6-fig612"}} tags=["hide-input"]
pub = published(6)
p = np.linspace(0.5, 11.5, 200)
fig, ax = plt.subplots(1, 2, figsize=(8.4, 3.6))
ax[0].plot(p, interface_stiffness.thesis_contact_stiffness(p) * 1e-6, "k-", label="exact functions")
ax[0].plot(run.pressure_bar, run.k_graph_n_per_m * 1e-6, "o", color="C3", ms=4, label="program path (Appendix I)")
ax[0].plot(p, pub.loc["eq649_slope", "value"] * p, "C0--", label="eq 6.49: 47.221 P")
s0 = fits[(fits.path == "program")].slope_mn_per_m_per_bar.iloc[0]
ax[0].plot(p, s0 * p, "C2:", label=f"least squares through origin: {s0:.2f} P")
ax[0].plot(10, pub.loc["k_10bar_fig612", "value"], "s", mfc="none", color="C1", ms=7, label="496 at 10 bar (§6.4.5)")
ax[0].plot(pub.loc["p_similar_load", "value"], pub.loc["k_similar_load", "value"], "D", mfc="none", color="C4", ms=6, label="279.9 at 5.7 bar (§6.4.4)")
ax[0].plot(10, load_table("ch6_table6_4").set_index("case").loc["measured pad", "k_10bar_mn_per_m"], "x", color="k", ms=7, label="481.4 at 10 bar (Table 6.4)")
ax[0].set(xlabel="line pressure (bar)", ylabel="K (MN/m)", xlim=(0, 11.5), ylim=(0, 580))
ax[0].legend(fontsize=9)
ax[1].plot(p, interface_stiffness.thesis_contact_stiffness(p) * 1e-6 / p, "k-", label="exact functions")
ax[1].plot(run.pressure_bar, run.k_graph_n_per_m * 1e-6 / run.pressure_bar, "o", color="C3", ms=4, label="program path")
ax[1].axhline(pub.loc["eq649_slope", "value"], color="C0", ls="--", label="eq 6.49")
ax[1].set(xlabel="line pressure (bar)", ylabel="K / P (MN/m per bar)", xlim=(0, 11.5))
ax[1].legend(fontsize=9)
plt.show()

# %% tags=["nbval-check-output"]
gt.load_stiffness_table()

# %% [markdown]
# **Which 10-bar value do our numbers support?** The program path gives 481.4 MN/m at 10 bar
# — exactly Table 6.4's value — and the exact functions 487.2 MN/m (+1.2 %, the graph-reading
# error). Neither supports 496 MN/m (§6.4.5; 2.9 % above the program's own curve) or the
# 472.2 MN/m implied by eq 6.49 (1.9 % below). The two statements are each consistent with
# a *different* straight line: the slope 47.2 MN/m per bar is close to that of a line with an
# intercept (least squares: 46.5 MN/m per bar with 19 MN/m at 0 bar; the 1–10 bar secant:
# 47.1 MN/m per bar) whose intercept eq 6.49 drops,
# while 279.9 MN/m at 5.7 bar matches the least-squares line *through the origin*
# (279.3 MN/m), whose 10-bar value is 489.9 MN/m. Read literally as a proportional law fitted
# to the computed curve, eq 6.49's slope differs (49.0 vs 47.2). In any case $K/P$ falls from
# 57.6 to 47.8 MN/m per bar over 1–11 bar, so a single proportional law is a rough summary.
#
# The positive-separation limit is far away: with the disc constant $c = 1.06$ MN it is
# reached only at about 2 600 bar (`interface_stiffness.max_pressure_bar()`); beyond it the functions raise a
# `ValueError`.

# %%
print(f"largest line pressure with h > 0: {interface_stiffness.max_pressure_bar():.0f} bar")
try:
    interface_stiffness.thesis_contact_stiffness(3000.0)
except ValueError as err:
    print("ValueError:", err)

# %% [markdown]
# ## 5 Table 6.4: three pad surfaces
#
# **Thesis claim (§6.4.4.4).** Halving the pad rms (25 µm) or lowering the pad's decay
# constant shrinks the pad summits and the composite radius, but since $c$ and $\eta$ are the
# disc's the stiffness hardly changes (479.7, 481.4, 480.9 MN/m at 10 bar).
#
# All pad Omega here come from the materials (the reconstructed rule of section 3). For the
# third column the printed inputs ($a = 0.0415$ /mm, rms "52" µm in the header, "51.74" µm in
# the text) do not give the printed column; $a = 0.0405$ /mm — exactly half the measured
# 0.081 — with rms 51.74 µm reproduces every printed cell to its last digit. Both input sets
# are shown, the second labelled as inferred (declared deviation `ch6-table64-case3`). The
# thesis's tables truncate (e.g. $c = 1019727.9$ N is printed 1019727), hence the tolerance of
# one unit of the last digit. The printed pad density of the measured column, 0.415, is a
# decimal slip for Table 6.2's 0.0415.

# %% tags=["remove-input"]
thesis_parameters_note()

# %% tags=["nbval-check-output"]
gt.table_6_4()

# %% [markdown]
# ## 6 Sensitivity studies: Figs 6.13–6.15
#
# **Thesis claims.**
# *§6.4.4.1 (Fig 6.13):* varying the friction-material modulus at constant $E/\sigma_y$
# ("40"; the baseline is 8000/20 = 400) leaves the pad summit radius at 14.33 mm and changes
# $K$ only through $E'$: from 10 000 to 1 000 MPa, $K$ at 10 bar drops by 104 MN/m, about 20 %.
# *§6.4.4.2 (Fig 6.14):* over the disc materials of Table 6.3, $K$ changes little, and a lower
# $E/\sigma_y$ gives a higher $K$. *§6.4.4.3 (Fig 6.15):* $K$ rises markedly as the disc rms
# falls (15, 11.38, 10, 7.5 µm), while the disc summit radius grows with the rms.
#
# The figure values themselves are not printed, so the checks are the stated numbers and the
# stated trends (counted as pairs out of order). The moduli named are 10 000, 8 000, 2 000 and
# 1 000 MPa (at $E/\sigma_y = 400$, declared deviation `ch6-modulus-ratio`).

# %% tags=["remove-input"]
thesis_parameters_note()

# %% mystnb={"figure": {"caption": "Figs 6.13\u20136.15 recomputed (exact functions, \u03a9 from the materials by the reconstructed rule; points: program path). Left: friction-material modulus at E/\u03c3_y = 400. Middle: disc materials of Table 6.3. Right: disc rms roughness.", "name": "fig-ch6-sensitivity"}} tags=["hide-input"]
cur = gt.sensitivity_curves()
fig, ax = plt.subplots(1, 3, figsize=(8.4, 3.5), sharey=True)
for a_, (study, title) in zip(ax, (("fig6.13", "Fig 6.13: pad modulus"), ("fig6.14", "Fig 6.14: disc material"), ("fig6.15", "Fig 6.15: disc rms"))):
    d = cur[cur.study == study]
    for i, (lab, g) in enumerate(d.groupby("label", sort=False)):
        a_.plot(g.pressure_bar, g.k_exact_mn_per_m, "-", color=f"C{i}", label=lab)
        a_.plot(g.pressure_bar, g.k_program_mn_per_m, "o", color=f"C{i}", ms=3)
    a_.set(title=title, xlabel="line pressure (bar)")
    a_.legend(fontsize=9)
ax[0].set_ylabel("K (MN/m)")
plt.show()

# %% tags=["hide-input"]
at10 = cur[cur.pressure_bar == 10][["study", "label", "beta_pad_mm", "beta_disc_mm", "eta_disc_per_mm2", "k_exact_mn_per_m", "k_program_mn_per_m"]]
frame(at10.round(4).set_index(["study", "label"]), digits=4,
      headers={"label": "case", "beta_pad_mm": "β, pad (mm)", "beta_disc_mm": "β, disc (mm)",
               "eta_disc_per_mm2": "η, disc (1/mm²)", "k_exact_mn_per_m": "K, exact (MN/m)",
               "k_program_mn_per_m": "K, program (MN/m)"})

# %% tags=["nbval-check-output"]
gt.sensitivity_table()

# %% [markdown]
# The trends are all reproduced with the reconstructed $\Omega$ rule. With eq 6.30 as printed
# they are not: a softer friction material then gives a *higher* stiffness and the disc
# materials fall out of the $E/\sigma_y$ order — more evidence that the thesis's calculations
# used the unsquared rule:

# %%
gt.sensitivity_table("eq6.30")

# %% [markdown]
# The 104 MN/m difference is not reproduced (94 MN/m on the program path, 93 exact); the
# relative change ("about 20 %") is. The thesis does not say which other inputs it changed for
# this study, so the cause is open. Its "14.33 mm" for the pad radius at 10 000 and 2 000 MPa
# sits 0.03 mm below the value it prints for the same surface in Table 6.2 (14.35); at
# constant $E/\sigma_y$ the pad $\Omega$ and hence $\beta$ do not change at all.

# %% [markdown]
# ## 7 Total force and the nodal example (§6.4.5, eq 3.3)
#
# **Thesis claim (§6.4.5, §3.4).** The nodal stiffness is the total stiffness shared in
# proportion to the nodal contact force, $k_i = (F_i/F)\,K$ (eq 3.3), so the $k_i$ add up to
# $K$. Example: the most loaded inboard node (109.5 N, from Ch 5) at 10 bar, with the total
# force $F = 1\ \text{MPa}\times\pi/4\times46.84^2 = 1735$ N and $K = 496$ MN/m (Fig 6.12),
# has $k = 31.3$ MN/m.
#
# **Finding.** $\pi/4\times46.84^2$ mm² × 1 MPa is 1723.2 N, not 1735 N. The force the thesis
# actually used everywhere — 173.5 N per bar in Appendix I, 1734.9 N in the Ch 7 stability
# deck — is $\pi/4\times(47.0\ \text{mm})^2\times1$ MPa. We use 1734.9 N at 10 bar
# (`interface_stiffness.line_force`, declared deviation `ch6-piston-force`); with 1723.2 N the stiffness at
# 10 bar would be 0.6 % lower.

# %% tags=["remove-input"]
thesis_parameters_note()

# %% tags=["hide-input"]
frame(gt.piston_force().round(2), digits=2,
      headers={"piston_diameter_mm": "piston diameter (mm)", "force_10bar_n": "force at 10 bar (N)",
               "k_10bar_exact_mn_per_m": "K at 10 bar, exact (MN/m)"})

# %% tags=["nbval-check-output"]
gt.nodal_example()

# %% [markdown]
# The arithmetic of eq 3.3 reproduces 31.3 MN/m from the thesis's own inputs; with our total
# stiffness the node gets 30.75 MN/m (exact) or 30.38 MN/m (program path), the difference
# being that between 496 MN/m and our 487.2 / 481.4 MN/m. `gw.nodal_stiffness(forces, K)`
# distributes any total stiffness over a set of nodal forces; with the default $F = \sum F_i$
# the nodal values sum to $K$ exactly.

# %% [markdown]
# ## Exploration: the interface at the page's line pressure
#
# The thesis's baseline interface (Table 6.1 roughness, §6.4.4 bandwidths, Table 6.2
# materials) at the parameters cell's line pressure (by default the thesis's 10 bar), by the
# exact functions. Exploration, not comparison: the other sections use the
# thesis's inputs and pressures.

# %%
print(f"line pressure {pressure_bar:g} bar: pad load {interface_stiffness.line_force(pressure_bar):.1f} N, "
      f"total contact stiffness K = {interface_stiffness.thesis_contact_stiffness(pressure_bar) / 1e6:.1f} MN/m "
      "(exact functions)")

# %% [markdown]
# ## Declared deviations (Chapter 6)

# %% tags=["remove-input", "hide-output"]
frame(declared_deviations("6").drop(columns=["chapter"]))

# %% [markdown]
# ## Summary

# %% tags=["nbval-check-output"]
tables = gt.all_tables()
summary = pd.DataFrame({name: t.counts() for name, t in tables.items()}).T
summary.loc["total"] = summary.sum()
frame(summary.rename_axis("table"), index=True, text=summary.to_string())

# %% tags=["remove-input"]
HTML(box.summary_html())
