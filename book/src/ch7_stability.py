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
# # Chapter 7: stability of the coupled pad–disc system
#
# Chapter 7 is the heart of the thesis. The disc of Chapter 4, the two pads of Chapter 4 and
# the contact-force distribution of Chapter 5 are coupled through the friction interface
# element of §3.5 (eqs 3.17/3.18), with nodal contact stiffnesses $k_i = (F_i/F_{TOT})K_c$
# (eq 3.3) scaled by the total stiffness $K_c$ of Chapter 6. Because friction makes the
# stiffness matrix unsymmetric, the eigenvalues $s = \sigma + j\omega$ of
# $M\ddot u + (K_s + K_c(\hat K_n + \mu\hat K_\mu))u = 0$ can be complex, and a positive
# $\sigma$ flags a mode that could squeal. The thesis sweeps $K_c$ from 50 to 600 MN/m for
# three support stiffnesses $K_s$ and reports six unstable modes (A–F), their
# frequencies, $K_c$ ranges and growth rates (Table 7.1), their mode shapes and, for one of
# them, the phase relations between disc and pads (Table 7.2).

# %% tags=["parameters", "hide-input"]
# The page's parameters (papermill's "parameters" cell). Sections 1 and 2 (the model and
# its solution) and the exploration near the end (its eigenvalues) follow them; Sections 3-10 compare with the thesis and
# always run at the thesis's parameters (they say so when these differ).
mu = 0.4               # friction coefficient (thesis §7.2: 0.4)
kc_mn = 350.0          # total contact stiffness K_c for the single-point studies, MN/m (deck: 350)
ks_mn = 24.0           # support stiffness K_s per pad, MN/m (§7.2: 24)
band_hz = [2000.0, 11000.0]  # eigenvalue band, Hz (§7.2: 2-11 kHz)
form = "reduced"  # model form: "reduced" (Guyan superelements, as the thesis ran) or "full"

# %% tags=["remove-cell"]
# %matplotlib inline
import time

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from IPython.display import HTML, Markdown, display

from squeal import complex_modes, coupled_model, declared_deviations, match_modes
from squeal.chapters.ch7 import ParametersNote, frame
from squeal.chapters.ch7 import analysis as ca
from squeal.chapters.ch7 import overview as ov
from squeal.chapters.ch7 import plots as ps
from squeal.chapters.ch7 import tables as st

pd.set_option("display.precision", 1)
pd.set_option("display.width", 140)
ps.use_book_style()  # the book style: 100 dpi, >= 9 pt, Okabe-Ito colours, constrained layout
TWO_PI = 2 * np.pi


def mn(x):
    return np.round(np.asarray(x) / 1e6, 1)


THESIS = dict(mu=0.4, kc_mn=350.0, ks_mn=24.0, band_hz=[2000.0, 11000.0], form="reduced")
PAGE = dict(mu=mu, kc_mn=kc_mn, ks_mn=ks_mn, band_hz=[float(b) for b in band_hz], form=form)
thesis_parameters_note = ParametersNote(THESIS, PAGE, "mu = 0.4, Kc = 350 MN/m, Ks = 24 MN/m, 2-11 kHz, reduced form")

# %% tags=["nbval-check-output", "remove-input"]
ov.verdict_box()

# %% [markdown]
# This page rebuilds that analysis from the Appendix II decks (see the transcription note),
# solves it directly and by modal projection, and compares every published number. The
# primary model is the one the thesis ran: the disc and the two pads are Guyan-reduced onto
# the decks' master DOFs (§7.2: the *substructured* models are coupled), with the readings
# settled on the page {doc}`readings` (pad node 838 at 57°, the support stiffness $K_s$ per
# pad). The same studies on the full finite-element model (every DOF of disc and pads) are
# shown beside it (Section 9) as a check of which conclusions survive the reduction. What to
# expect: the *structure* (how many modes, in which bands, of which diametral order, how they
# change with $K_s$) can be compared; digits cannot, because several parts of the deck were
# elided and had to be reconstructed and our elements are not ANSYS's.
#
# Conventions. $s$ is in 1/s and rad/s inside the package; the thesis prints ANSYS output
# "real + j f" with f in Hz, whose real part is most likely $\sigma/2\pi$. Real parts are
# shown as $\sigma/2\pi$ (and compared both ways in Table 7.1). $K_c$, $K_s$ in MN/m.

# %% [markdown]
# ## 1 The coupled model
#
# **Thesis (§7.2, Appendix II STABILITY).** The reduced disc and pad substructures are
# coupled by 53 + 53 MATRIX27 interface elements; the piston and the paw are stiff springs to
# ground (24 MN/m), the abutments springs at the pad ears (1.2 MN/m per node); μ = 0.4;
# $K_c$ = 350 MN/m in the printed deck; the damped eigensolver of ANSYS 5.0A over 2–11 kHz.
#
# `squeal.thesis.coupled.coupled_model()` builds the same system: the disc (shells, cylindrical
# nodal axes as NROTAT makes them, inner edge pinned), the two pads (bricks, Cartesian nodal
# axes — the pad decks rotate only their ground nodes), the support springs (each pad's
# springs sum to $K_s$: the deck's spring constant set is never defined, so the text's
# "24 MN/m for both" governs), the reconstructed abutment springs, and the interface elements
# with the Appendix II nodal forces. By default (`form='reduced'`) each component is
# Guyan-reduced onto the deck's master DOFs — disc UZ; pads back-face UZ, ear UX/UY and
# friction-face UY/UZ — and the springs and interface elements act on those masters, as in the
# thesis's run; `form='full'` keeps every DOF. Every parameter is an argument.

# %%
model = coupled_model(kc=kc_mn * 1e6, ks=ks_mn * 1e6, mu=mu, form=form)
print(model)
print("DOFs per component:", {k: len(v) for k, v in model.component_dofs().items()})
print("full model DOFs per component:",
      {k: len(v) for k, v in coupled_model(form="full").component_dofs().items()})
k_side = model.pairs.groupby("side")["k_n_per_m"].sum() / 1e6
print(f"sum of nodal contact stiffness at Kc = {kc_mn:g} MN/m (MN/m):", k_side.round(2).to_dict())
A = model.K - model.K.T
Kf = model.options.kc * model.options.mu * model.K_friction_unit
print("max |K - K^T - (K_f - K_f^T)| / max |K| =",
      f"{abs(A - (Kf - Kf.T)).max() / abs(model.K).max():.1e}  (only friction is unsymmetric)")

# %% [markdown]
# The readings and departures that matter here are declared (the book's deviations page
# lists all of them):

# %% tags=["hide-input", "hide-output"]
dev = declared_deviations("7")
frame(dev[["id", "item", "replication", "effect"]])

# %% [markdown]
# ## 2 Solving it: direct and projected
#
# The thesis needed 6–12 hours per complex eigenvalue solve (§7.2). Here a *direct* solve —
# sparse shift-invert Arnoldi on all master DOFs, shifts placed until the 2–11 kHz band is
# covered — takes a fraction of a second (Section 11). A sweep goes faster still on a
# projection basis that does not depend on $K_c$ or μ: the real modes of the three uncoupled
# components (disc on its inner edge, pads on their springs) up to 33 kHz plus the
# residual-flexibility vectors of the two force patterns of every loaded interface pair, which
# span every force the interface can apply. Each sweep point is then a small dense
# eigenproblem. Projecting on real modes alone would misplace the real parts; the table shows
# how the error falls as the basis grows (largest differences from the direct solve over the
# whole thesis sweep).

# %%
direct = {kc: model.complex_modes(kc=kc, vectors=False)[0] for kc in ca.THESIS_KC_N_PER_M}
rows = []
for cf in (1.5, 2.0, 3.0):
    fam = model.reduced_family(cutoff_factor=cf)
    err_s, err_f = 0.0, 0.0
    for kc, sd in direct.items():
        s, _ = complex_modes(*fam(kc), fmin_hz=1800, fmax_hz=11500, vectors=False)
        i, j = match_modes(sd, s)
        err_s = max(err_s, np.abs(s[j].real - sd[i].real).max())
        err_f = max(err_f, np.abs(s[j].imag - sd[i].imag).max() / TWO_PI)
    b = model.basis(cutoff_factor=cf)
    rows.append(dict(cutoff_kHz=11 * cf, modes=b.n_modes, interface_vectors=b.n_static,
                     basis=b.size, max_dsigma_per_s=round(err_s, 3), max_df_hz=round(err_f, 3)))
frame(pd.DataFrame(rows), headers={"cutoff_kHz": "cut-off (kHz)", "max_dsigma_per_s": "max |Δσ| (1/s)",
                                   "max_df_hz": "max |Δf| (Hz)"}, digits={"cutoff_kHz": 1})

# %% [markdown]
# The default basis (33 kHz) keeps the real parts within about 0.1 1/s of the direct
# solution everywhere in the sweep — two orders of magnitude below the smallest real part
# the thesis discusses. With μ = 0 the stiffness is symmetric and no eigenvalue has a real
# part above round-off (the tests check $|\sigma|/|s| < 10^{-9}$; the package's instability
# threshold is $10^{-6}|s|$).

# %% [markdown]
# ## 3 The s-plane at 100, 150 and 200 MN/m (§7.3.1, Figs 7.5–7.6)
#
# **Thesis claim.** The lowest $K_c$ with an instability is 100 MN/m, where one mode (A,
# 7.5 + 8917j) is unstable, paired with a stable mode of the same frequency. At 150 MN/m two
# more appear — B (13 + 4799j) and C (60 + 7753j) — and A has grown to 32 + 9063j; at
# 200 MN/m B has restabilised while A (26 + 9241j) and C (100 + 7954j) remain unstable.

# %% tags=["remove-input"]
thesis_parameters_note()

# %%
sw24 = st.thesis_sweep(24.0)
matches = st.mode_matches(24.0)
print("our episodes matched to the thesis letters (K_c range, MN/m):",
      {m: f"{e.kc_first:g}-{e.kc_last:g}" for m, e in matches.items() if e is not None})

# %% mystnb={"figure": {"caption": "Figs 7.5\u20137.6 (ours; cf. thesis Figs 7.5\u20137.6). Our eigenvalues in 2\u201311 kHz at $K_c$ = 100, 150 and 200 MN/m ($K_s$ = 24 MN/m). Unstable modes are red diamonds; the letters mark the branches matched to the thesis's modes.", "name": "fig-ch7-splane"}} tags=["hide-input"]
fig, axs = plt.subplots(1, 3, figsize=(8.4, 3.8), sharey=True)
for ax, kc in zip(axs, (100e6, 150e6, 200e6)):
    pt = int(np.argmin(np.abs(sw24.values - kc)))
    s = sw24.result.modes[pt][0]
    lab = {m: ca.episode_eig(sw24, e, kc)[0] for m, e in matches.items()
           if e is not None and e.kc_first <= kc / 1e6 <= e.kc_last}
    ps.plot_splane(s, ax=ax, title=f"$K_c$ = {kc / 1e6:.0f} MN/m", labels=lab)
plt.show()

# %% tags=["nbval-check-output"]
st.splane_table()

# %% [markdown]
# On the as-run model the picture at low $K_c$ is close to the thesis's but shifted by one
# grid step. Our counterpart of A (a 7-diametral coupled mode near 9.1 kHz) coalesces at
# 120 MN/m on the fine grid below, so on the thesis's grid it is first unstable at 150 MN/m,
# not 100; at 100 MN/m its branch is still stable (the nearest-mode rows, shown but not
# counted, give its frequency). Mode B is reproduced: at 150 MN/m a 4752 Hz pair coalesces
# with a real part of 13.1 1/s (thesis 13 + 4799j) and separates again before 200 MN/m, as
# the thesis says. Our C sets in at 160 MN/m, between the grid points, so it is stable at
# 150 and strongly unstable at 200 MN/m (84.6 against the thesis's 100). A weak 3.4 kHz
# instability at 50 MN/m (7.7 1/s, below the threshold for counting) makes our lowest
# unstable $K_c$ 50 MN/m and the counts differ at every $K_c$ shown.

# %% [markdown]
# ## 4 Root loci and Table 7.1 (§7.3.1, Fig 7.7)
#
# **Thesis claim.** Over 50–600 MN/m there are five significant unstable modes (A, C, D, E,
# F) plus the minor B. Each becomes unstable when two modes of different frequency converge
# and restabilises when they diverge; the real part rises to a maximum in between. Mode C has
# the largest real part (107), followed by F (101); C occurs at low $K_c$, F at high.
#
# Below: our tracked branches on a 10 MN/m grid. Thick lines mark where a branch is
# unstable, thin lines its coalescing partner; grey boxes are the thesis's unstable ranges.
# The figure shows the significant episodes (max $\sigma/2\pi \ge$ 10 1/s); the table
# under it lists all.

# %% tags=["remove-input"]
thesis_parameters_note()

# %%
t0 = time.perf_counter()
fine = {ks: ca.sweep_kc(ca.FINE_KC_N_PER_M, ks=ks * 1e6, mu=THESIS["mu"]) for ks in (2.4, 24.0, 240.0)}
fine_ep = {ks: ca.unstable_episodes(sw) for ks, sw in fine.items()}
t_fine = time.perf_counter() - t0

# the letters of the thesis-grid matching, carried to the fine grid (never decided anew)
named = {ks: st.letters_on(fine[ks], ks) for ks in fine}


BOXES = {ks: st.thesis_boxes(ks) for ks in (24.0, 2.4, 240.0)}   # Table 7.1, §7.3.2 (data/ch7_published.csv)

# %% mystnb={"figure": {"caption": "Fig 7.7 (ours). $K_s$ = 24 MN/m: frequency (top) and real part \u03c3/2\u03c0 (bottom) of our unstable branches and their coalescing partners against $K_c$ (cf. thesis Fig 7.7). Letters: our episodes matched to the thesis modes; grey boxes: the thesis's unstable $K_c$ and frequency ranges.", "name": "fig-ch7-locus-24"}} tags=["hide-input"]
ps.plot_root_locus(fine[24.0], fine_ep[24.0], names=named[24.0], thesis_boxes=BOXES[24.0],
                   min_sigma_ansys=st.SIGNIFICANT_SIGMA_ANSYS, title=r"$K_s$ = 24 MN/m")
plt.show()

# %% tags=["hide-input"]
show = fine_ep[24.0].assign(kc_first=lambda d: mn(d.p_first), kc_last=lambda d: mn(d.p_last),
                            kc_at_max=lambda d: mn(d.p_at_max),
                            letter=lambda d: d.episode.map(named[24.0]).fillna("-"))
frame(show[["episode", "letter", "kc_first", "kc_last", "f_first_hz", "f_last_hz", "max_sigma_ansys",
            "max_sigma", "kc_at_max"]].round(1), digits=1,
      headers={"kc_first": "first K_c (MN/m)", "kc_last": "last K_c (MN/m)", "f_first_hz": "f at first (Hz)",
               "f_last_hz": "f at last (Hz)", "max_sigma_ansys": "max σ/2π (1/s)", "max_sigma": "max σ (1/s)",
               "kc_at_max": "K_c at max (MN/m)"})

# %% tags=["nbval-check-output"]
st.table_7_1()

# %% [markdown]
# **Does each family survive a finer mesh?** The page {doc}`convergence` refines disc and
# pads and follows every family, by the letter it carries here, from this as-run model to
# the full model and up the refinement ladder. Its verdict for each thesis letter:

# %% tags=["nbval-check-output"]
frame(st.mesh_verdict_table(24.0))

# %% [markdown]
# What holds: four of the thesis's six modes are found, each a coalescence of two branches,
# with the thesis's $K_c$ limits to within one grid step for A, B and C and its frequencies
# to within 3 % (C's onset +3.2 %): A at 9.07–9.11 kHz (150–250 MN/m, the thesis's upper
# limit exactly), B at 4.75 kHz (150 MN/m), C at 8.0–8.26 kHz (200–300 MN/m) with the
# largest real part of the four (84.6 against 107 as $\sigma/2\pi$), F at 10.2 kHz. An
# episode is one unstable mode followed from grid point to grid point by its mode shape
# (only the unstable eigenvalues are linked, so the swap of the two members of a coalesced
# pair cannot split it); A's unstable points at 150, 200 and 250 MN/m are one such mode,
# and no link of the book is within the decision margin of another reading here (no
# episode is marked as cut). What differs: the two 6-diametral modes D and E have no
# counterpart — our branches at their frequencies (6.14–6.34 and 6.66–6.76 kHz, stand-in
# rows) stay stable on the grid; the 5.9 kHz pair that is weakly unstable at 300 MN/m
# (8.3 1/s, below the counting threshold) is too weak to be D, and the figure's letters,
# carried from this table, do not call it D. Our F is unstable only around 360–420 MN/m,
# not to the end of the sweep. Two further unstable modes (9.29 kHz at 200 MN/m and 8.5 kHz
# at 600 MN/m) make six significant modes against five. Read as $\sigma$ rather than
# $\sigma/2\pi$ our maxima would be 2π times larger and far from the thesis's; as
# $\sigma/2\pi$ they are of the same order, which supports the ANSYS reading. Refined, no
# family is converged (table below): B and F vanish on a finer mesh, C's episode is cut at
# an ambiguous continuation on the refined disc, and A is *not on the full model* the
# refinement starts from.

# %% [markdown]
# ## 5 Support stiffness (§7.3.2, Figs 7.8–7.9)
#
# **Thesis claim.** With $K_s$ = 2.4 MN/m three modes are unstable (A 125–250 MN/m, C from
# 200 MN/m and F from 350 MN/m to the end of the sweep); raising $K_s$ to 24 MN/m adds D and
# E and narrows C; at 240 MN/m only G (3.5–3.6 kHz, 200–250 MN/m) and F (9.3–9.5 kHz,
# 400–600 MN/m) remain, with real parts of at most 40: stiffer supports stabilise.

# %% tags=["remove-input"]
thesis_parameters_note()

# %% mystnb={"figure": {"caption": "Fig 7.8 (ours). Root loci for $K_s$ = 2.4 MN/m, as in the previous figure (cf. thesis Fig 7.8).", "name": "fig-ch7-locus-ks2"}} tags=["hide-input"]
ps.plot_root_locus(fine[2.4], fine_ep[2.4], names=named[2.4], thesis_boxes=BOXES[2.4],
                   min_sigma_ansys=st.SIGNIFICANT_SIGMA_ANSYS, title=r"$K_s$ = 2.4 MN/m")
plt.show()

# %% mystnb={"figure": {"caption": "Fig 7.9 (ours). Root loci for $K_s$ = 240 MN/m, as in the previous figures (cf. thesis Fig 7.9).", "name": "fig-ch7-locus-ks240"}} tags=["hide-input"]
ps.plot_root_locus(fine[240.0], fine_ep[240.0], names=named[240.0], thesis_boxes=BOXES[240.0],
                   min_sigma_ansys=st.SIGNIFICANT_SIGMA_ANSYS, title=r"$K_s$ = 240 MN/m")
plt.show()

# %% tags=["nbval-check-output"]
st.support_table()

# %% tags=["nbval-check-output"]
frame(st.support_by_model())

# %% tags=["nbval-check-output", "remove-input"]
display(Markdown("**§9.1 (v), stated once for the book.** " + st.support_sentence()))

# %% [markdown]
# Half of the $K_s$ picture holds. At 240 MN/m the low-$K_c$ modes A, B and C vanish, as in
# the thesis, and F remains (our 8.9–9.2 kHz at 350–600 MN/m against the thesis's
# 9.3–9.5 kHz at 400–600). But the thesis's conclusion that stiffer supports stabilise does
# not hold on the as-run model: our F grows to 114 1/s at 240 MN/m (the largest real part
# at 24 MN/m is 85), and a 10.4–10.7 kHz mode is unstable from 300 MN/m; G (3.5 kHz) has no
# counterpart. On the three other combinations of model form and pairing rule the two
# largest growth rates differ by less than the real-part tolerance (the table above), so
# they show no trend either way; only with pad node 838 at its printed 60° does the stiffer
# support lower the largest growth rate, as the thesis says. At 2.4 MN/m A, C and F are found, but C and F restabilise
# (at 300 and 350 MN/m) instead of persisting to the end of the sweep, and weaker extra
# modes make six counted modes against three.

# %% [markdown]
# ## 6 Mode shapes and diametral content (§7.3.3, §7.4)
#
# **Thesis claim.** Every unstable mode involves diametral deformation of the disc: A and F
# the 7th diametral mode, B the 5th, D and E the 6th; C is not a pure diametral mode — outside
# the 93° caliper arc its nodes are 27° apart (11 nodes, 10 antinodes), which would mean 6.67
# diameters, with 4 nodes and 3 antinodes under the pad. Mode F has 11 nodes and 12
# antinodes outside the arc, 23° apart, and 14 nodes in all (7th diametral). The holograms
# show 10 nodes / 11 antinodes (27°) for the low-pressure squeal and 11 / 12 (24°) for the
# high-pressure squeal. In all modes the outboard pad moves more than the inboard pad.
#
# Our shapes are real parts at the *principal phase* (the instant of largest real part);
# each matched mode is shown at the thesis's $K_c$ or, where ours is stable there, at its
# nearest unstable $K_c$.

# %% tags=["remove-input"]
thesis_parameters_note()

# %% tags=["hide-input"]
SHAPES = {m: st.unstable_mode(24.0, m, kc) for m, kc in (("A", 150), ("C", 150), ("D", 350), ("E", 500), ("F", 500))
          if matches.get(m) is not None}

# %% mystnb={"figure": {"caption": "Fig 7.B (ours). One panel for each of the thesis's modes A, C, D, E and F (its Figs 7.10\u20137.15): the real shape of our unstable mode matched to it, developed around the disc \u2014 transverse displacement of the disc's outer edge and mid-radius and of the pads' friction-face rows against angle (grey: caliper arc). A mode without an unstable counterpart of ours says so on its panel.", "name": "fig-ch7-shapes"}} tags=["hide-input"]
SHAPE_LETTERS = ("A", "C", "D", "E", "F")
heights = [1.0 if m in SHAPES else 0.3 for m in SHAPE_LETTERS]     # a letter without a shape: one line
fig, axs = plt.subplots(len(SHAPE_LETTERS), 1, figsize=(7.5, 2.5 * sum(heights) + 0.6), sharex=True,
                        gridspec_kw=dict(height_ratios=heights))
for ax, m in zip(axs, SHAPE_LETTERS):
    if m not in SHAPES:
        ax.text(0.5, 0.5, f"mode {m}: no unstable counterpart of ours (Table 7.1 matching, Section 4)", ha="center",
                va="center", transform=ax.transAxes, color=ps.letter_style(m)[0], fontsize=10)
        ax.set_yticks([])
        ax.tick_params(labelbottom=False)
        continue
    mdl, s, v, kc = SHAPES[m]
    h = ca.disc_harmonics(mdl, v)
    ps.plot_mode_shape(mdl, v, ax=ax, title=f"mode {m}: $K_c$ = {kc:g} MN/m, {s.imag / TWO_PI:.0f} Hz, "
                       f"$\\sigma/2\\pi$ = {s.real / TWO_PI:.1f} 1/s; disc {np.argmax(h)}D share {h.max():.2f}")
    ax.title.set_color(ps.letter_style(m)[0])
    if m != [x for x in SHAPE_LETTERS if x in SHAPES][-1]:
        ax.set_xlabel("")
        ax.get_legend().remove()
plt.show()

# %% mystnb={"figure": {"caption": "Fig 7.C (ours). Equal-displacement contours of the real shape of our mode C (cf. thesis Fig 7.19a-c) and mode F (Fig 7.21a-c): disc with the caliper arc (bold lines), outboard and inboard pad back faces (developed, leading edge left). Each panel has its own colour scale.", "name": "fig-ch7-contours"}} tags=["hide-input"]
cf = [m for m in ("C", "F") if m in SHAPES]
fig, axs = plt.subplots(len(cf), 3, figsize=(8.4, 3.4 * len(cf)), squeeze=False,
                        gridspec_kw=dict(width_ratios=[1.25, 1, 1]))
for row, m in zip(axs, cf):
    mdl, s, v, kc = SHAPES[m]
    ps.plot_contours(mdl, v, axs=row, title=f"mode {m}: {kc:g} MN/m, {s.imag / TWO_PI:.0f} Hz")
plt.show()

# %% [markdown]
# Which components carry each mode? The kinetic-energy shares, and the largest projections of
# each component's motion on its own modes (disc with its inner-edge constraint, pads
# free-free as in Chapter 4):

# %% tags=["hide-input"]
part = {m: ca.participation(mdl, v) for m, (mdl, s, v, kc) in SHAPES.items()}
shares = pd.DataFrame({m: p.drop_duplicates("component").set_index("component")["energy_share"]
                       for m, p in part.items()}).T
top = pd.concat({m: p[p["rank"] == 1].set_index("component")[["mode_label", "mode_freq_hz", "mode_share"]]
                 for m, p in part.items()})
frame(shares.round(2).rename_axis("mode"), digits=2, caption="Kinetic-energy share of each component")

# %% tags=["hide-input"]
frame(top.round(2).rename_axis(["mode", "component"]), digits=2,
      headers={"mode_label": "largest component mode", "mode_freq_hz": "its frequency (Hz)",
               "mode_share": "its share"})

# %% mystnb={"figure": {"caption": "Fig 7.D (ours). Kinetic-energy share of disc, inboard pad and outboard pad in each of our matched unstable modes.", "name": "fig-ch7-participation"}} tags=["hide-input"]
ps.plot_participation(shares, title="energy shares of the unstable modes")
plt.show()

# %% tags=["nbval-check-output"]
st.shapes_table()

# %% [markdown]
# The disc content agrees for every mode that has a counterpart: A and F are 7-diametral and
# B 5-diametral, as the thesis says (the stable branches nearest D and E are 6-diametral, as
# its D and E). Mode C reproduces the thesis's central observation: outside the caliper arc
# it looks like a diametral mode of 6.68 diameters with nodes 26.9° apart — the hologram's
# 27° — so it cannot be predicted from the free disc's 6- or 7-diametral frequencies; node
# and antinode counts under and outside the arc differ by one or two. The claim that the
# outboard pad always moves more than the inboard pad does not hold: in our A and F the
# inboard pad carries more kinetic energy than the outboard pad.

# %% [markdown]
# ## 7 Phase between the pads and the disc (§7.3.4, Table 7.2, Fig 7.16)
#
# **Thesis claim.** Following mode C from 100 to 425 MN/m, the normal displacements of the
# representative pad and disc nodes are in phase when the mode is stable and out of phase
# when it is unstable, the largest real part coinciding with the phase difference closest to
# 180°; the inboard pad leads the outboard pad by about 43° throughout the unstable range.
#
# The printed phase angles mix quadrant conventions (the thesis's stable points are printed
# as 0° although disc and pad move in anti-phase), so we recompute them with atan2 from the
# printed eigenvector components and compare the *fold* $\min(|d|, 180° - |d|)$ of each
# phase difference $d$: its distance from a standing (in- or anti-phase) relation, zero for
# any real mode and independent of the eigenvector's arbitrary phase. Nodes: 4430 (inboard),
# 20520 (disc), 14430 (outboard) — the printed 4480/14480 do not exist.

# %% tags=["remove-input"]
thesis_parameters_note()

# %% mystnb={"figure": {"caption": "Fig 7.16 (ours). Phase folds of the normal displacements at nodes 4430 / 20520 / 14430 in our mode C against $K_c$ (circles) and the thesis's Table 7.2 recomputed with atan2 (crosses), with our real part (dotted). Cf. thesis Fig 7.16.", "name": "fig-ch7-phase"}} tags=["hide-input"]
kcs = np.array([100, 150, 200, 250, 300, 350, 425.0])
sw_ph = st.thesis_sweep(24.0, st.PHASE_GRID_MN)
eC = st.mode_matches(24.0, st.PHASE_GRID_MN)["C"]
ph = ca.phase_study(sw_ph, int(eC["branch"]), kcs * 1e6)
th = pd.DataFrame({kc: st.thesis_phase_folds(kc) for kc in kcs}).T.rename(columns={
    "in_out": "fold_inboard_outboard_deg", "in_disc": "fold_inboard_disc_deg",
    "out_disc": "fold_outboard_disc_deg"})
ps.plot_phase(ph, th, title="mode C")
plt.show()

# %% tags=["nbval-check-output"]
st.phase_table()

# %% [markdown]
# In our model too the pad–disc phase relations open up only while the mode is unstable (the
# folds are zero at 100, 150, 350 and 425 MN/m, where our C is stable), and the two pads move
# out of phase across the unstable range — by 26.5° on average against the thesis's 43°.
# Point by point the folds differ mainly because our C is unstable over 160–300 MN/m rather
# than 150–350 MN/m. The thesis's statement that the real part peaks where the phase
# difference is nearest 180° rests on its mixed quadrant convention; with consistent phases
# the stable points sit at 0° *or* 180°.

# %% [markdown]
# ## 8 Line pressure and frequency (Fig 7.17)
#
# **Thesis claim.** Converting $K_c$ to line pressure with the Chapter 6 relation, the
# unstable range of mode C matches the experiment's low-pressure squeal (7850 Hz, §7.4.1) and
# mode F lies somewhat above the high-pressure squeal. The experimental pressure ranges of
# Fig 7.17 are not given in the text, so only the frequency can be shown. We convert with the
# exact GW relation of Chapter 6 (`squeal.thesis_contact_stiffness`, not proportional to
# pressure) and with the thesis's linear eq 6.49 for comparison.

# %% tags=["remove-input"]
thesis_parameters_note()

# %% mystnb={"figure": {"caption": "Fig 7.17 (ours). Line pressure against frequency of our modes C and F ($K_s$ = 24 MN/m; thick: unstable), converted with the exact Chapter 6 relation (solid) and with eq 6.49 (dashed, thin); dashed vertical line: the experimental low-pressure squeal frequency (cf. thesis Fig 7.17).", "name": "fig-ch7-pressure"}} tags=["hide-input"]
lab24 = named[24.0]
inv = {v: k for k, v in lab24.items()}
curves = {}
for m in ("C", "F"):
    if m in inv:
        b = int(fine_ep[24.0].set_index("episode").loc[inv[m], "branch"])
        curves[f"mode {m} (GW)"] = ca.pressure_frequency(fine[24.0], b, "gw")
fig = ps.plot_pressure_frequency(curves, experiment={"low-pressure squeal 7850 Hz": 7850.0},
                                 letters={f"mode {m} (GW)": m for m in ("C", "F")})
for m in ("C", "F"):
    if m in inv:
        b = int(fine_ep[24.0].set_index("episode").loc[inv[m], "branch"])
        d = ca.pressure_frequency(fine[24.0], b, "eq6.49")
        fig.axes[0].plot(d["f_hz"], d["p_bar"], "k--", lw=0.6)
plt.show()
for name, d in curves.items():
    u = d[d["unstable"]]
    print(f"{name}: unstable {u.p_bar.min():.1f}-{u.p_bar.max():.1f} bar, "
          f"{u.f_hz.min():.0f}-{u.f_hz.max():.0f} Hz")

# %% [markdown]
# Our mode C starts at 7.8 kHz near 3 bar, within 0.5 % of the 7850 Hz low-pressure squeal,
# and rises to about 8.3 kHz; its branch is unstable again near 8.5 kHz at the top of the
# pressure range (the printed range spans both). Our F is unstable at 10.1–10.2 kHz between
# about 7 and 8.5 bar, above the high-pressure squeal as in the thesis.

# %% [markdown]
# ## 9 The full model beside the as-run model
#
# The thesis's eigenvalues are those of the reduced (Guyan) superelements, so the primary
# model above is reduced too. Guyan reduction stiffens each component a little (by less than
# 0.5 % for the first 30 modes of the coupled system at $K_c$ = 0, more for the pads' in-plane
# modes), and mode coupling is sensitive to where two branches meet. The same sweeps on the
# full finite-element model say which of the conclusions rest on the physics and which on
# the reduction. The tables below are Table 7.1 and the §7.3.2 comparison on the full model;
# the effect of every other open reading, one at a time, is on the page {doc}`readings`.

# %% tags=["remove-input"]
thesis_parameters_note()

# %% tags=["hide-input"]
frame(st.family_table(24.0), digits=1)

# %% tags=["nbval-check-output"]
FULL = st.all_tables("full")
FULL["table_7_1"]

# %% tags=["nbval-check-output"]
FULL["support"]

# %% [markdown]
# Both forms find the same four families A, B, C and F at 24 MN/m, and neither finds D, E or
# G. The reduction moves their limits by about one grid step (the full model's C ends at
# 350 MN/m, as the thesis's; its F starts at 350 instead of 400 MN/m) and its real parts by
# 10–20 %; at 240 MN/m the full model, too, has a larger growth rate than at 24 MN/m. So the
# verdicts of this page do not depend on the reduction.

# %% [markdown]
# ## 10 The complex modes in motion
#
# A complex mode is not a standing shape: every point moves with its own phase (eq 7.6).
# The animations show one cycle of our modes C and F (growth removed): the disc's transverse
# displacement (left) and the outer edge of the disc with the pads' outer friction-face rows
# (right; grey: caliper arc). The nodes drift around the disc — the travelling part of the
# wave that the hologram freezes.

# %% tags=["remove-input"]
thesis_parameters_note()

# %% tags=["hide-input", "strip-stored-output"]
for m in ("C", "F"):
    if m in SHAPES:
        mdl, s, v, kc = SHAPES[m]
        anim = ps.animate_mode(mdl, s, v, frames=20, title=f"mode {m}, $K_c$ = {kc:g} MN/m, "
                               f"{s.imag / TWO_PI:.0f} Hz")
        display(HTML('<figure class="sq-animation">' + ps.animation_html(anim) + "<figcaption>"
                     f"Animation 7.{'E' if m == 'C' else 'F'} (ours): one cycle of our complex mode {m} at "
                     f"<i>K</i><sub>c</sub> = {kc:g} MN/m ({s.imag / TWO_PI:.0f} Hz, growth removed; thesis parameters). Left: "
                     "disc transverse displacement on the disc's own colour scale; right: the disc's outer "
                     "edge (left axis) and the pads' outer friction-face rows (right axis, the pads' own "
                     "scale) against angle; grey: caliper arc.</figcaption></figure>"))

# %% [markdown]
# ## 11 How long it takes
#
# Timings on this machine (single-threaded BLAS; not checked by the tests). The thesis needed
# 60 hours on an Apollo DN4500 and 6–12 hours on a Sun server for each solve.

# %% tags=["hide-input"]
t0 = time.perf_counter()
model.complex_modes(kc=350e6)
t_direct = time.perf_counter() - t0
fam = model.reduced_family()
t0 = time.perf_counter()
complex_modes(*fam(350e6), fmin_hz=1500, fmax_hz=12000)
t_point = time.perf_counter() - t0
print(f"direct solve ({model.n_dof} DOFs, 2-11 kHz):   {t_direct:.2f} s")
print(f"projected point (basis {model.basis().size}):        {t_point * 1e3:.0f} ms")
print(f"three fine sweeps (3 x 56 points):    {t_fine:.1f} s")

# %% [markdown]
# ## Exploration: the eigenvalues at the page's parameters
#
# The model of Section 1 at the parameters cell's $K_c$, μ, $K_s$ and band (at the thesis's
# values by default: μ = 0.4, $K_c$ = 350 MN/m, $K_s$ = 24 MN/m, 2–11 kHz), solved directly:
# every mode in the band on the s-plane, the unstable and least damped ones listed, and the
# unstable branches over the thesis's $K_c$ grid at the same μ and $K_s$. This part is
# exploration, not comparison: the thesis prints no eigenvalue list at $K_c$ = 350 MN/m.

# %%
s_page, _ = model.complex_modes(fmin_hz=band_hz[0], fmax_hz=band_hz[1], vectors=False)
unst = s_page[s_page.real > 1e-6 * np.abs(s_page)]
print(f"eigenvalues at mu = {mu:g}, Kc = {kc_mn:g} MN/m, Ks = {ks_mn:g} MN/m ({form} form),\n"
      f"  {band_hz[0] / 1e3:g}-{band_hz[1] / 1e3:g} kHz: {len(s_page)} modes, {len(unst)} unstable")
top = s_page[np.argsort(-s_page.real)][:max(6, len(unst))]  # the unstable modes and the least damped
frame(pd.DataFrame({"f (Hz)": np.round(top.imag / TWO_PI, 1), "σ/2π (1/s)": np.round(top.real / TWO_PI, 2),
                    "unstable": top.real > 1e-6 * np.abs(top)}), digits={"f (Hz)": 1, "σ/2π (1/s)": 2})

# %% mystnb={"figure": {"caption": "Fig 7.A (ours, at the page's parameters). Left: eigenvalues in the band at the parameters cell's $K_c$, \u03bc and $K_s$ (unstable: vermillion diamonds). Right: frequency of the unstable branches over the thesis's $K_c$ grid at the same \u03bc and $K_s$ (thick where unstable; in the book's letter colours where they are the thesis's lettered modes, i.e. at the thesis's parameters).", "name": "fig-ch7-page-parameters"}} tags=["hide-input"]
sw_page = ca.sweep_kc(ca.THESIS_KC_N_PER_M, model=model)
ep_page = ca.unstable_episodes(sw_page, band_hz=tuple(band_hz))
fig, (a0, a1) = plt.subplots(1, 2, figsize=(8.4, 3.4))
ps.plot_splane(s_page, ax=a0, title=f"$K_c$ = {kc_mn:g} MN/m, $\\mu$ = {mu:g}", band_hz=tuple(band_hz))
# the thesis letters where the page's sweep shares the thesis-grid eigenvalues (thesis parameters)
lt_page = st.letters_on(sw_page, ks_mn, form) if float(ks_mn) in (2.4, 24.0, 240.0) else {}
n_plain = 0
for _, e in ep_page.iterrows():
    g = sw_page.branch(int(e["branch"]))
    kc_g = g["param"].to_numpy() / 1e6
    letter = lt_page.get(int(e["episode"]))
    colour, marker = ps.letter_style(letter, n_plain)
    n_plain += letter is None
    a1.plot(kc_g, g["f_hz"], color="0.8", lw=0.8)
    a1.plot(np.where(g["unstable"], kc_g, np.nan), np.where(g["unstable"], g["f_hz"], np.nan), lw=3,
            color=colour, marker=marker, ms=4,
            label=(f"{letter}: " if letter else "") + f"{0.5 * (e.f_first_hz + e.f_last_hz):.0f} Hz")
a1.set_xlabel(r"contact stiffness $K_c$ (MN/m)")
a1.set_ylabel("frequency (Hz)")
a1.set_title(f"unstable branches, $\\mu$ = {mu:g}, $K_s$ = {ks_mn:g} MN/m")
if len(ep_page):
    a1.legend(fontsize=9, loc="upper left", bbox_to_anchor=(1.01, 1.0))
plt.show()

# %% [markdown]
# ## Summary
#
# Rebuilt from the decks as the thesis ran them (Guyan superelements, node 838 at 57°, $K_s$
# per pad), the coupled model reproduces part of the thesis's results and not the rest. What
# holds: instabilities arise only with friction, always as coalescences of two modes; modes
# A, B, C and F are found at the thesis's frequencies (within 3 %) and, for A, B and C, its
# $K_c$ ranges (within one grid step), with its diametral orders (A and F 7D, B 5D) and
# mode C's non-integer (6.7) diametral pattern outside the caliper, 27° between nodes, as in
# the hologram; stiffer supports remove the low-$K_c$ modes. What does not: the two
# 6-diametral modes D and E and the 3.5 kHz mode G have no unstable counterpart, extra
# modes make the counts differ, on the as-run model stiffer supports raise the largest
# growth rate (on the other three combinations of form and pairing rule the difference is
# within tolerance; it falls only with node 838 at its printed 60°), and the outboard pad does not dominate
# every mode. The full model (Section 9) finds the same four families with slightly
# different ranges, so these conclusions do not rest on the reduction; none of the four is
# converged under mesh refinement (page {doc}`convergence`); the page {doc}`readings` shows which readings they do rest on (above all node
# 838: its printed 60° brings D and E back and lowers the smallest critical μ to 0.13).
