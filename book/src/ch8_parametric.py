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
# # Chapter 8: parametric studies of the coupled pad–disc system
#
# Chapter 8 of the thesis takes the Chapter 7 model at its baseline — both abutments,
# μ = 0.4, the leading-edge-biased contact stiffness of the Appendix II forces,
# $K_s$ = 24 MN/m, abutment springs of 1.2 MN/m per node (2.4 MN/m per pad end) — and changes
# one thing at a time: the friction coefficient (§8.3), the abutment stiffness (§8.4), the
# distribution of the contact stiffness over the pad face (§8.5), the pad flexibility (§8.6),
# the disc material (§8.7) and the symmetry of the disc, by cutting equispaced slots and then
# rotating the slotted disc against the pads (§8.8). From these it draws conclusions (ix)–(xv)
# of Chapter 9 about which component "owns" which instability.

# %% tags=["parameters", "hide-input"]
# The page's parameters (papermill's "parameters" cell). The exploration near the end (a friction sweep at
# these parameters) follows them; Sections 2-11 compare with the thesis and always run its
# studies at its baseline (they say so when these differ).
kc_mn = 300.0     # contact stiffness of the friction sweep, MN/m (§8.3: 300)
ks_mn = 24.0      # support stiffness per pad, MN/m (§8.2: 24)
mu_max = 0.7      # friction sweep 0 .. mu_max (§8.3: 0-0.7)
mu_step = 0.05    # its step (§8.3 prints onsets to 0.05)

# %% tags=["remove-cell"]
# %matplotlib inline
import time
from concurrent.futures import ProcessPoolExecutor

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from IPython.display import display

from squeal import declared_deviations, published
from squeal.chapters.ch8 import ParametersNote, frame
from squeal.chapters.ch8.episode_tables import episode_tables
from squeal.chapters.ch8 import plots as pp
from squeal.chapters.ch8 import studies as pm
from squeal.chapters.ch8 import tables as pt
from squeal.chapters.ch8 import verdicts as pv

pd.set_option("display.precision", 1)
pd.set_option("display.width", 140)
pp.use_book_style()  # the book style: 100 dpi, >= 9 pt, Okabe-Ito colours, constrained layout
TWO_PI = 2 * np.pi


THESIS = dict(kc_mn=300.0, ks_mn=24.0, mu_max=0.7, mu_step=0.05)
PAGE = dict(kc_mn=kc_mn, ks_mn=ks_mn, mu_max=mu_max, mu_step=mu_step)
thesis_parameters_note = ParametersNote(THESIS, PAGE, "Kc = 300 MN/m, Ks = 24 MN/m, mu 0-0.7")


# %% tags=["hide-input"]
# The 23 studies of Sections 2-10 and the Convergence page's mesh verdicts, run first so that
# the page opens with its verdicts (Section 1 says how).
cases = pm.study_cases()
t0 = time.perf_counter()
with ProcessPoolExecutor(max_workers=2) as ex:
    mesh_future = pv.submit_mesh_verdicts(ex)  # the Convergence page's mesh verdicts, beside the cases
    res = pm.run_cases(cases, executor=ex)
    mesh = mesh_future.result()
wall = time.perf_counter() - t0

# %% tags=["nbval-check-output", "remove-input"]
pv.verdict_box(res, mesh)

# %% [markdown]
# This page reruns every study on the primary coupled model of the Chapter 7 page: the as-run
# model, in which disc and pads are Guyan-reduced onto the decks' master DOFs as in the
# thesis's own runs, with the readings settled on the page {doc}`readings` (pad node 838 at
# 57°, the support stiffness $K_s$ applied per pad). It compares each published number and
# says for each study whether the thesis's *conclusion* survives in the replication. Each
# section opens with the claim, shows root loci in the Chapter 7 style (frequency and real
# part of each unstable branch and its coalescing partner against the swept parameter),
# prints the comparison table and ends with a verdict. Section 10 repeats all the studies on
# the full finite-element model, to show which verdicts depend on the reduction.
#
# Conventions. $s = \sigma + j\omega$ with σ in 1/s inside the package; the thesis prints ANSYS
# output whose real part is most likely $\sigma/2\pi$, so real parts are plotted as
# $\sigma/2\pi$ and every maximum real part is compared both as $\sigma/2\pi$ and as σ.
# $K_c$ in MN/m. "Unstable modes" are *significant* unstable episodes (max $\sigma/2\pi \ge$
# 10 1/s, as on the Chapter 7 page). Tolerances come from the book's one declared table
# (`data/tolerances.csv`, fixed before comparing): one 50 MN/m grid step for $K_c$, 0.05 for
# μ, 3 % for frequencies, 25 % (at least 5 1/s) for real parts and frequency splits, 6° for
# angles; counts and stated trends must agree exactly. A thesis mode for which none of our
# significant unstable modes lies within 8 % of its frequency has no counterpart, and every
# row about it is counted as "differs"; rows that only show our nearest stable branch
# ("stand-in") are for reading and are not counted.


# %% [markdown]
# ## 1 Running the studies
#
# Each study is a list of *cases* (`squeal.chapters.ch8.studies.Case`: options of
# `squeal.thesis.coupled.coupled_model`, the swept parameter and its values). Unless told otherwise
# (Section 10 passes `form='full'`), every case is a variant of the primary as-run
# model: Guyan-reduced disc and pads, pad node 838 at 57°, $K_s$ per pad. A case builds its
# model, its projection basis (component modes plus interface residual-flexibility vectors,
# independent of $K_c$ and μ, so the whole sweep reuses it) and sweeps it; what comes back is
# tables only — the tracked eigenvalues, the unstable episodes and, for every unstable point,
# which disc mode it is made of. The 23 cases are independent, so `run_cases` maps them over
# any `concurrent.futures` executor (here a pool of two processes; a `dask.distributed`
# client's executor works the same way) and returns them in order, identical to a serial run.

# %%
# the cases were run at the top of the page (its first hidden code cell), as
# res = pm.run_cases(pm.study_cases(), executor=ProcessPoolExecutor(max_workers=2))
print(len(cases), "cases:", ", ".join(c.name for c in cases))
print(f"wall time {wall:.0f} s on 2 processes; CPU time of the cases {sum(r.seconds for r in res.values()):.0f} s")

# %% [markdown]
# The tables below recompute everything from `res`; `squeal.chapters.ch8.tables.all_tables(res)`
# is also what the tests assert.

# %%
tables = pt.all_tables(res)

# %% [markdown]
# ## 2 The baseline (§8.2)
#
# **Thesis.** The baseline is the Chapter 7 model at $K_s$ = 24 MN/m with both abutments,
# μ = 0.4 and the leading-edge-biased contact stiffness; its $K_c$ sweep (Fig 7.7) has five
# unstable modes.

# %% tags=["remove-input"]
thesis_parameters_note()

# %% tags=["nbval-check-output"]
tables["setup"]

# %% [markdown]
# The Chapter 8 studies discuss the Chapter 7 modes by their Table 7.1 letters (C–F in §8.4
# and §8.5). Each family's *mesh verdict* from the {doc}`convergence` page — whether it
# survives refining the disc and the pads — goes with it: a family that is an artefact of
# the coarse mesh, or not settled by refinement, is a property of the thesis's mesh rather
# than of the brake, and the verdict lines below say so where a claim rests on one.

# %% tags=["nbval-check-output"]
frame(mesh, headers={"rests_on": "rests on", "finest": "on the finest mesh"}, text=mesh.to_string(index=False))

# %% [markdown]
# Every input of the baseline matches the thesis; its outcome does not. On the 50 MN/m grid
# used for all the studies here, our baseline sweep has six significant unstable modes, one
# more than the thesis's five, so the count row differs. Four of them are thesis modes — B at
# 4.75 kHz (150 MN/m), A at 9.1 kHz (150–250 MN/m on this grid), C at 8.0–8.26 kHz (200–300
# MN/m, the largest real part, 84.6 as $\sigma/2\pi$) and F at 10.2 kHz (400 MN/m only, 38.9) —
# and the other two, at 9.3 kHz (200 MN/m) and 8.5 kHz (600 MN/m), have no thesis counterpart;
# the two 6-diametral modes D and E are not unstable at all. The Chapter 7 page, sweeping the
# same model on a finer $K_c$ grid with its own tracker, counts seven; its Table 7.1 has the
# mode-by-mode comparison. These six modes and the 84.6 maximum are the reference for every
# "baseline" comparison below.
#
# ## 3 Friction coefficient (§8.3, §9.1 ix)
#
# **Thesis.** At $K_c$ = 300 MN/m, μ from 0.1 to 0.7 gives three unstable modes, each born
# when two modes coalesce: A (5970 and 6090 Hz meeting at 5975 Hz) somewhere between μ = 0.4
# and 0.5, with a real part of 30 at 0.5 that peaks at 0.6; B (6530 and 6709 Hz → 6551 Hz) at
# 0.5; C (8120 and 8340 Hz → 8231 Hz) at 0.35. The smallest critical μ is 0.35 (also quoted
# for $K_c$ = 250 MN/m in the conclusions), and instability grows with μ.
#
# We sweep μ from 0 to 0.7 in steps of 0.025 at both $K_c$ values and locate every onset
# exactly: between the last stable and the first unstable grid point, Brent's method finds
# where the largest σ among the eigenvalues near the coalescing pair crosses the instability
# threshold (in this undamped system σ is exactly zero before coalescence and grows like
# $\sqrt{\mu-\mu_c}$ after it).

# %% tags=["remove-input"]
thesis_parameters_note()

# %% mystnb={"figure": {"caption": "Figs 8.1\u20138.4 (ours). Friction coefficient study at $K_c$ = 300 MN/m (left) and 250 MN/m (right): frequency (top, thick where unstable) and real part \u03c3/2\u03c0 (bottom) of each significant unstable branch and its coalescing partner against \u03bc (cf. thesis Figs 8.1\u20138.4). Triangles: exact onsets; letters: our episodes the \u00a78.3 table matches to the thesis's modes A\u2013C.", "name": "fig-ch8-mu"}} tags=["hide-input"]
fig = pp.plot_loci([res["mu_kc300"], res["mu_kc250"]], titles=[r"$K_c$ = 300 MN/m", r"$K_c$ = 250 MN/m"],
                   names=[pt.episode_names(res, n) for n in ("mu_kc300", "mu_kc250")])
plt.show()

# %% mystnb={"figure": {"caption": "Fig 8.A (ours). Real part \u03c3/2\u03c0 of the significant unstable branches against \u03bc at $K_c$ = 300 MN/m, with our exact onsets (solid lines) and the thesis's critical \u03bc of its modes A (0.4\u20130.5, drawn at 0.45), B (0.5) and C (0.35) (dashed).", "name": "fig-ch8-mu-onsets"}} tags=["hide-input"]
fig = pp.plot_onsets(res["mu_kc300"], thesis={"A": 0.45, "B": 0.5, "C": 0.35},
                     names=pt.episode_names(res, "mu_kc300"))
plt.show()

# %% tags=["nbval-check-output"]
with pd.option_context("display.precision", 3):
    (mu_episodes,) = episode_tables(res, ["mu_kc300"], lambda e: e.round(3).to_string(),
                                    cols=("p_first", "p_onset", "f_onset_hz", "max_sigma_ansys", "p_at_max",
                                          "disc_mode_order"),
                                    headers={"from": "from (μ)", "onset": "onset (μ)", "at max": "at max (μ)",
                                             "max sigma/2pi": "max σ/2π (1/s)"},
                                    digits={"from": 3, "onset": 3, "f onset (Hz)": 1, "max sigma/2pi": 1, "at max": 2})
display(mu_episodes)
print()
display(tables["mu"])

# %% [markdown]
# At 300 MN/m we find three significant unstable modes, as the thesis does, but they are not
# the same three. Our 8.26 kHz mode (7-diametral) is the thesis's C in every respect checked:
# its pair starts at 8118 and 8314 Hz at μ = 0.1 (thesis 8120 and 8340), coalesces at
# 8255 Hz (thesis 8231) at μ = 0.384 (thesis 0.35) and then grows monotonically, to 112 1/s
# as $\sigma/2\pi$ at μ = 0.7. Our 5.9 kHz mode (6-diametral) stands for A: it sets in at
# μ = 0.377 at 5923 Hz (thesis 5975 Hz, "between 0.4 and 0.5"), its real part is 18.3 at
# μ = 0.5 (thesis 30, close as $\sigma/2\pi$; read as σ it would be 115) and peaks at
# μ = 0.55 (thesis 0.6) at 20.1 before falling back, stable again by μ = 0.7 — the thesis's
# rise-and-fall shape. Its two members, however, start together at 5935 Hz at μ = 0.1 rather
# than 120 Hz apart. Nothing of ours is unstable within 8 % of B's 6551 Hz, so all five B
# rows differ; the third mode is instead a 9.8 kHz (7-diametral) coalescence from μ = 0.603,
# reaching 31.4 at μ = 0.7. At 250 MN/m, the value the conclusions quote, five significant
# modes become unstable; the first, at 9.1 kHz, already at μ = 0.109, and C follows at about
# μ = 0.3 (figure).
#
# **Verdict** (computed, the same line as on the {doc}`conclusions` page):

# %% tags=["nbval-check-output"]
print(pv.verdict_lines(tables, "mu", mesh))

# %% [markdown]
# **Reading the verdict.** At 300 MN/m the numbers of conclusion (ix) hold: the critical μ depends on the mode
# (0.377, 0.384 and 0.603), the smallest of them (0.377) is within tolerance of the thesis's
# 0.35, and the largest real part is higher at μ = 0.7 than at 0.4. At 250 MN/m, the case
# the conclusion actually names, it does not: our smallest critical μ there is 0.11, far below
# 0.35. Mode B has no counterpart. Status counts: 13 reproduced, 2 close, 7 differ.
#
# ## 4 Abutment stiffness (§8.4, §9.1 xi)
#
# **Thesis.** With 0.0024 MN/m per pad end there are five unstable modes, all above 5 kHz, with
# essentially the baseline's trends, except that the 10.1–10.6 kHz mode (F) has a maximum real
# part of 71 against 102 at the baseline's 2.4 MN/m. At 2400 MN/m — an order above $K_c$ —
# the unstable $K_c$ ranges narrow, the real parts grow and mode F sets in at 300 instead of
# 400 MN/m. (Per node and direction our springs are half the per-end value.)

# %% tags=["remove-input"]
thesis_parameters_note()

# %% mystnb={"figure": {"caption": "Fig 8.5 (ours). Root loci for abutment stiffness 0.0024, 2.4 (baseline) and 2400 MN/m per pad end (cf. thesis Figs 8.5, 7.7, 8.6). Grey: the thesis's band of mode F (10.1\u201310.6 kHz) from its stated onset; F: our episode the \u00a78.4 table matches to it (the book's colour and marker of F).", "name": "fig-ch8-abutment"}} tags=["hide-input"]
abut_boxes = pt.abutment_boxes()   # §8.4 (data/ch8_published.csv)
fig = pp.plot_loci([res["abutment_low"], res["baseline"], res["abutment_high"]],
                   titles=["0.0024 MN/m per end", "2.4 MN/m (baseline)", "2400 MN/m per end"],
                   boxes=[abut_boxes[n] for n in ("abutment_low", "baseline", "abutment_high")],
                   names=[pt.episode_names(res, n) for n in ("abutment_low", "baseline", "abutment_high")])
plt.show()

# %% tags=["nbval-check-output"]
display(*episode_tables(res, ["abutment_low", "abutment_high"]))
print()
display(tables["abutment"])

# %% [markdown]
# With the abutments softened a thousandfold we find six significant modes (thesis five; our
# own baseline also has six on this grid), and one of them, at 4.75 kHz and 150 MN/m
# (12.4 1/s, the counterpart of the baseline's mode B), lies below 5 kHz, so both rows on the
# soft case differ. Mode F is weaker than in the thesis in both cases — 31.5 at 0.0024 MN/m
# and 38.9 at 2.4 MN/m as $\sigma/2\pi$, against 71 and 102 — but it does grow from the soft
# to the baseline abutments, as stated. With the abutments stiffened a thousandfold, F's
# onset moves from 400 to 300 MN/m (10.54 kHz), exactly as in the thesis, and the largest real
# part rises to 151 (a 5.5–6.6 kHz mode unstable over 150–400 MN/m) against 84.6 at the
# baseline. The unstable ranges, however, do not narrow: with eight significant modes their
# mean $K_c$ range is 106 MN/m against the baseline's 83.
#
# **Verdict** (computed):

# %% tags=["nbval-check-output"]
print(pv.verdict_lines(tables, "abutment", mesh))
print("mesh verdicts of the families discussed (Convergence page):", pv.mesh_of(mesh, "F"))

# %% [markdown]
# **Reading the verdict.** Its two specific claims about very stiff
# abutments split: larger real parts and F's earlier onset (300 instead of 400 MN/m) are
# reproduced, narrower unstable ranges are not (they widen). Softening the abutments leaves
# the mode count unchanged, in line with "not very sensitive", but does not remove every mode
# below 5 kHz. Status counts: 4 reproduced, 2 close, 5 differ.
#
# ## 5 Contact-stiffness distribution (§8.5, §9.1 x)
#
# **Thesis.** With the same total stiffness spread uniformly over the 53 + 53 node pairs there
# are three unstable modes (D very narrow, C at 250–400 MN/m, F at 300–450 MN/m) and the
# largest real part rises to 175 (C), against 107 for the leading-edge-biased baseline. With
# the baseline mirrored about the pad centreline (trailing-edge bias) there are again three
# (D 350–450, E 500–600, C 550–600 MN/m), the largest real part falls to 70, and F disappears.
# (The discussion quotes 145 / 100 / 73.) Uniform is the most unstable, trailing the least.
#
# We also run our own Chapter 5 contact forces (μ = 0.4, 10 bar, both abutments) as a fourth
# distribution; the thesis has no such case.

# %% tags=["remove-input"]
thesis_parameters_note()

# %% mystnb={"figure": {"caption": "Fig 8.B (ours). Root loci for the leading-edge-biased baseline, the uniform and the trailing-edge-biased contact stiffness, and our own Chapter 5 forces (cf. thesis Figs 7.7, 8.7, 8.8). Grey: the thesis's stated $K_c$ ranges at the Table 7.1 frequencies of the lettered modes; letters: our episodes the \u00a78.4\u20138.5 tables match to the thesis's modes, in the book's colour of each letter.", "name": "fig-ch8-distribution"}} tags=["hide-input"]
p7 = {m: (pt.ch7_mid_frequency(m) - 100, pt.ch7_mid_frequency(m) + 100) for m in "CDEF"}
fig = pp.plot_loci([res["baseline"], res["uniform"], res["trailing"], res["ch5"]],
                   titles=["leading-edge biased (baseline)", "uniform", "trailing-edge biased",
                           "our Ch 5 forces"],
                   boxes=[None, {"C": (250, 400, *p7["C"]), "F": (300, 450, *p7["F"])},
                          {"D": (350, 450, *p7["D"]), "E": (500, 600, *p7["E"]), "C": (550, 600, *p7["C"])},
                          None],
                   names=[pt.episode_names(res, n) for n in ("baseline", "uniform", "trailing", "ch5")])
plt.show()

# %% mystnb={"figure": {"caption": "Fig 8.C (ours). Largest real part \u03c3/2\u03c0 of each case (ours) and the thesis's largest printed real part where it gives one.", "name": "fig-ch8-maxreal"}} tags=["hide-input"]
order = ["baseline", "uniform", "trailing", "ch5", "abutment_low", "abutment_high", "rigid_pads",
         "almmc", "e8000", "rigid_disc"]
thesis_max = pt.thesis_max_real_parts()   # §8.5-8.7 (data/ch8_published.csv)
fig = pp.plot_max_real_parts({k: res[k].significant()["max_sigma_ansys"].max() for k in order}, thesis_max)
plt.show()

# %% tags=["nbval-check-output"]
display(*episode_tables(res, ["uniform", "trailing", "ch5"]))
print()
display(tables["distribution"])

# %% [markdown]
# Uniform contact gives six significant modes against the thesis's three. Its D, C and F all
# have counterparts: a 5.9 kHz mode at 150 MN/m only (71 1/s), an 8.09–8.40 kHz mode C at
# 300–450 MN/m (thesis 250–400) with a largest real part of 115 (thesis 175) and a 9.8–10.6 kHz
# mode F at 350–550 MN/m (thesis 300–450). The largest real part of the case, 337, belongs to
# none of them: a 3.7–7.2 kHz branch unstable over the whole range 100–600 MN/m, in which the
# disc carries only 0.5 % of the kinetic energy — a pad-dominated instability with no thesis
# counterpart; two weak 9.1 kHz episodes make up the six. The trailing-edge bias leaves only
# two significant modes (thesis three), at 10.16 kHz (300 MN/m, 26.6) and 4.84–4.88 kHz
# (450–500 MN/m, 13.7): none of the thesis's D, E and C has a counterpart, and the 10.2 kHz
# mode is F's frequency, so F does not disappear. Our own Chapter 5 forces, leading-edge biased
# like the thesis's, give four modes with a largest real part of 45 (8.30–8.37 kHz at 550–600
# MN/m), between the trailing-edge and the baseline values.
#
# **Verdict** (computed):

# %% tags=["nbval-check-output"]
print(pv.verdict_lines(tables, "distribution", mesh))
print("mesh verdicts of the families discussed (Convergence page):", pv.mesh_of(mesh, "CDEF"))

# %% [markdown]
# **Reading the verdict.** The ordering of conclusion (x) holds, and more strongly than in the thesis: the largest real
# part is 337 for uniform contact, 84.6 for the leading-edge-biased baseline and 26.6 for the
# trailing-edge bias (thesis, in its discussion, 145 / 100 / 73). Almost none of the detail
# holds: the mode counts are six and two instead of three and three, the trailing-edge case
# has no counterpart for any of its three thesis modes, F survives the trailing-edge bias,
# and the uniform case's strongest instability is a mode the thesis does not report. Status
# counts: 9 reproduced, 3 close, 20 differ.
#
# ## 6 Pad flexibility (§8.6, §9.1 xii)
#
# **Thesis.** With both pad moduli raised so far that no pad mode lies in the band (and the
# contact stiffness distribution unchanged) only two modes are unstable, at 4227 Hz and
# 6253–6387 Hz, with real parts of 42 and 26, each over less than 50 MN/m of $K_c$; rigid
# pads therefore stabilise. We multiply both moduli by 10³ (the lowest flexible pad mode moves
# to about 80 kHz; 10⁹ would only spoil the conditioning — declared `ch7-rigid-pads`).

# %% tags=["remove-input"]
thesis_parameters_note()

# %% mystnb={"figure": {"caption": "Fig 8.9 (ours). Root loci with rigid pads (cf. thesis Fig 8.9; the flexible-pad baseline is the first panel of the distribution figure). Grey: the thesis's two unstable frequencies ($K_c$ not stated), R1 = 4227 Hz and R2 = 6253\u20136387 Hz; R1 and R2 also label our episodes the \u00a78.6 table matches to them.", "name": "fig-ch8-rigid-pads"}} tags=["hide-input"]
fig = pp.plot_loci([res["rigid_pads"]], titles=["rigid pads"], names=[pt.episode_names(res, "rigid_pads")],
                   boxes=[{"R1": (50, 600, 4200, 4250), "R2": (50, 600, 6253, 6387)}])
plt.show()

# %% tags=["nbval-check-output"]
display(*episode_tables(res, ["rigid_pads"]))
print()
display(tables["rigid_pads"])

# %% [markdown]
# **Verdict** (computed):

# %% tags=["nbval-check-output"]
print(pv.verdict_lines(tables, "rigid_pads", mesh))

# %% [markdown]
# **Reading the verdict.** With rigid pads no mode is unstable over more than one
# 50 MN/m step, and the largest real part falls from 84.6 to 51.1. Both of the thesis's
# frequencies are found — 4168 Hz (thesis 4227 Hz) with 33.9 1/s (thesis 42) and 6243 Hz
# (thesis 6253–6387 Hz) with 44.5 (thesis 26, close) — but we have four such modes, not two:
# the other two are at 2.80 kHz (50 MN/m, 34.5) and 4.62–4.82 kHz (250–300 MN/m, 51.1, the
# strongest). Status counts: 8 reproduced, 1 close, 3 differ.
#
# ## 7 Disc material (§8.7, Tables 8.1–8.3, §9.1 xiii)
#
# **Thesis.** (i) An Al-MMC disc (E = 120 GPa, ρ = 2250 kg/m³) has diametral modes only up to
# order six below 12 kHz (Table 8.1) and a single unstable mode, from 100 MN/m at 7 kHz,
# rising with $K_c$. (ii) With E = 8000 GPa only the 2nd diametral mode is left in the band
# (Table 8.2) and three modes are unstable, all below it (5.5–6.5 and 8–9 kHz). (iii) An
# effectively rigid disc (E = 120 × 10³ GPa, Table 8.3) still has three unstable bands,
# 5680–6609, 6975–7370 and 8676–9419 Hz, with real parts 179, 145 and 245, and no diametral
# disc motion. For every disc an instability lies in 7–9 kHz: the pad owns it.
#
# The free-disc tables first (our disc of Chapter 4 with the deck's density 7520 kg/m³; the
# thesis's tables are exact scalings of its plain disc by $\sqrt{E/\rho}$ with that density,
# see `ch8-disc-density-evidence`):

# %% tags=["remove-input"]
thesis_parameters_note()

# %% tags=["nbval-check-output"]
tables["free_disc"]

# %% mystnb={"figure": {"caption": "Figs 8.10\u20138.12 (ours). Root loci for the Al-MMC disc, the 8000 GPa disc and the rigid disc (cf. thesis Figs 8.10\u20138.12). Grey: the thesis's Al-MMC onset frequency and its three rigid-disc bands RD1\u2013RD3; RD1\u2013RD3 also label our episodes the \u00a78.7 table matches to them.", "name": "fig-ch8-material"}} tags=["hide-input"]
fig = pp.plot_loci([res["almmc"], res["e8000"], res["rigid_disc"]],
                   titles=["Al-MMC (E 120 GPa, rho 2250)", "E = 8000 GPa", "rigid disc (E = 120e3 GPa)"],
                   boxes=[{"thesis": (100, 600, 6950, 7050)}, None,
                          {"RD1": (50, 600, 5680, 6609), "RD2": (50, 600, 6975, 7370), "RD3": (50, 600, 8676, 9419)}],
                   names=[pt.episode_names(res, n) for n in ("almmc", "e8000", "rigid_disc")])
plt.show()

# %% tags=["nbval-check-output"]
display(*episode_tables(res, ["almmc", "e8000", "rigid_disc"]))
print()
display(tables["material"])

# %% [markdown]
# The free-disc tables are reproduced to within 1.4 %. Coupled, the 8000 GPa disc has three
# significant modes, as in the thesis, all below its 2nd diametral mode (9219 Hz): 6.78–7.42
# kHz (400–600 MN/m, 164 1/s), 8.51–8.79 kHz (450–600 MN/m, 150) and 9.06–9.10 kHz (400–600
# MN/m, 35); none of them lies in the 5.5–6.5 kHz band the thesis's summary names. The rigid
# disc has five significant episodes, in every one of which the disc carries at most 0.15 % of
# the kinetic energy: 5.61–5.88 kHz (250–300 MN/m, 114; thesis band 5680–6609 Hz, 179),
# 6.78–7.37 kHz (400–600 MN/m, 224; thesis 6975–7370 Hz, 145), two at 9.03–9.13 kHz (450–500
# and 500–550 MN/m, 87 and 103; thesis 8676–9419 Hz, 245) and a weak one at 8.48 kHz (350 MN/m,
# 13). The Al-MMC disc has two modes, 7.80–7.85 kHz at 350–400 MN/m (26.7) and 8.35 kHz at 600
# MN/m (76.7), and nothing that starts near 7 kHz at 100 MN/m, so the thesis's single mode has
# no counterpart.
#
# **Verdict** (computed):

# %% tags=["nbval-check-output"]
print(pv.verdict_lines(tables, "material", mesh))

# %% [markdown]
# **Reading the verdict.** The number of unstable modes changes with the disc
# (two for Al-MMC, six for the baseline, three for 8000 GPa, five for the rigid disc), a
# rigid disc is still unstable with the pads carrying essentially all the motion, and every
# disc has an instability in 7–9 kHz. The Al-MMC result does not hold (two modes from
# 350 MN/m instead of one from 100 MN/m at 7 kHz, though still fewer than the baseline's
# six), nor does the 8000 GPa disc's 5.5–6.5 kHz mode. Status counts: 11 reproduced, 5 close,
# 9 differ.
#
# ## 8 Disc symmetry: slotted discs (§8.8, Table 8.4, Fig 8.13)
#
# **Thesis.** Slots — 6° sectors of the shell thinned by 5.5 mm, symmetric about the mid-plane —
# split the diametral doublets, but only of certain orders: with four slots the 2nd, 4th, 6th
# and 8th; with five only the 5th. The split grows with the number of slots (6D: 197, 283 and
# 536 Hz for 4, 6 and 12 slots), and with six slots the lower 6D member (5979 Hz) has its
# antinodes over the slots, the upper (6263 Hz) its nodes.
#
# The rule behind "certain orders": with $n$ equispaced identical slots the disc is invariant
# under rotations by $360°/n$ and reflections through a slot axis. A pair $\cos k\theta$,
# $\sin k\theta$ stays degenerate unless both members are separately invariant, which needs
# $k \cdot 360°/n$ to be a multiple of 180°, i.e. $2k \equiv 0 \pmod n$: then one member puts
# its antinodes on the slots (lower frequency), the other its nodes. The thesis's own Table 8.4
# obeys this exactly (4 slots: 2, 4, 6, 8; 5 and 10 slots: 5; 6 slots: 3 and 6; 12 slots: 6).

# %% tags=["remove-input"]
thesis_parameters_note()

# %% tags=["nbval-check-output"]
tables["slots"]

# %% mystnb={"figure": {"caption": "Fig 8.13 (ours). Doublet separation f\u2082 \u2212 f\u2081 against the number of slots for orders 2\u20138: our slotted discs (lines), the thesis's Table 8.4 (circles) and the variant with slots only under the friction face (dotted). Cf. thesis Fig 8.13.", "name": "fig-ch8-splits"}} tags=["hide-input"]
pub = published(8)
th_split = {}
for n in pt.SLOT_COUNTS:
    rows = [(k, pub.loc[f"t84_s{n}_o{k}_f2", "value"] - pub.loc[f"t84_s{n}_o{k}_f1", "value"]) for k in range(2, 9)]
    th_split[n] = pd.DataFrame(rows, columns=["order", "split_hz"])
ours_split = {n: pt.slotted_doublets(n) for n in pt.SLOT_COUNTS}
var_split = {n: pt.slotted_doublets(n, pt.RUBBING_R_MIN_M) if n else pt.slotted_doublets(0) for n in pt.SLOT_COUNTS}
fig = pp.plot_slot_splits(ours_split, th_split, variant=var_split)
plt.show()

# %% mystnb={"figure": {"caption": "Figs 8.14\u20138.16 (ours). The two 6D modes of our six-slot disc (slots hatched, inner hat ring not slotted): the lower has its antinodes over the slots, the upper its nodes (cf. thesis Figs 8.14\u20138.16).", "name": "fig-ch8-slot-modes"}} tags=["hide-input"]
d6 = pm.slotted_disc_model(6)
f6 = pt.slotted_doublets(6).set_index("order").loc[6, ["f1_hz", "f2_hz"]].to_list()
fig = pp.plot_slotted_modes(d6, f6, titles=[f"lower 6D, {f6[0]:.0f} Hz", f"upper 6D, {f6[1]:.0f} Hz"])
plt.show()

# %% [markdown]
# Our separations follow the rule and the thesis's trends, but they are 45–48 % larger than
# printed (6D: 291, 411 and 790 Hz for 4, 6 and 12 slots); and with four slots our 8D pair
# splits by 750 Hz instead of 49 Hz, because in our disc the 8D mode lies close to the
# axisymmetric mode with one nodal circle (10.7 kHz), which under four-fold symmetry belongs to
# the same class as one 8D member and repels it. The thesis does not say over which rings its
# slot elements ran. If only the rings under the pad's friction face (r ≥ 89.5 mm) are thinned,
# seven of the nine printed separations are matched within 25 % (the 6D ones by 201, 288 and
# 524 Hz against 197, 283 and 536), while the four-slot 4D and 8D pairs still are not (21 and
# 610 Hz against 8 and 49) — a reading variant we looked at *after* seeing the discrepancy, so
# its agreement is a hint about the thesis's model, not independent evidence. The coupled
# rotation study below keeps the coupled model's slots (every ring of the rubbing annulus).

# %% tags=["nbval-check-output"]
tables["slots_variant"]

# %% [markdown]
# **Verdict.** The thesis's description of doublet splitting holds and is exactly the symmetry
# rule: for 4, 5, 6, 10 and 12 slots the orders that split are those the rule predicts, the 6D
# split grows with the number of slots, and with six slots the lower 6D member (5690 Hz, thesis
# 5979) has its antinodes over the slots. Our slotted-disc frequencies run up to 10 % below the
# printed ones, more so the more slots (50 rows close, one — the twelve-slot lower 6D, 4919
# against 5470 Hz — differs), and the split magnitudes are reproduced only by the friction-path
# slot reading, and there not for the four-slot 4D and 8D pairs. These free disc results do not
# depend on the coupled model and are the same in Section 10.
#
# ## 9 Rotating the slotted disc (§8.8, Figs 8.17–8.18)
#
# **Thesis.** The six-slot disc is rotated against the pads in 6° steps over one 60° period, with
# a $K_c$ sweep 50–600 MN/m at each angle. Two unstable modes involve the 6D doublet — M (lower
# member, 250–350 MN/m) and N (upper member, 375–450 MN/m) — and two others the 7D (O, from
# 200 MN/m) and 8D (P, from 500 MN/m) modes. The largest real part of M peaks at 0, 30 and 60°
# and that of N at 18 and 48°, M's peaks on N's troughs; M drops to zero at some angles, N only
# to 15; O and P (at 550 MN/m) vary by only ±8. Limiting the symmetry thus acts only on the
# instability of the order it matches, and more at low pressure.
#
# `slot_rotation_deg` rotates the disc mesh (and its cylindrical nodal axes) and re-pairs each
# pad node with the disc node now under it. Each unstable point is labelled by the free-disc
# mode carrying most of the disc's motion: lower 6D → M, upper 6D → N, 7D → O, 8D → P. Our 0°
# puts the slot axes 27° and 33° from the pad centreline (6° sectors cannot be centred on the
# 30° node line), so our angle $a$ is the thesis's $a + 3°$.

# %% tags=["remove-input"]
thesis_parameters_note()

# %% mystnb={"figure": {"caption": "Fig 8.17 (ours). Root loci of the six-slot disc at our rotation angles 0, 12 and 24\u00b0 (25 MN/m grid; cf. thesis Fig 8.17 at 0\u00b0). Grey: the thesis's M and N ranges at 0\u00b0 near the free 6D doublet.", "name": "fig-ch8-rot-loci"}} tags=["hide-input"]
fig = pp.plot_loci([res["rot_0"], res["rot_12"], res["rot_24"]],
                   titles=["rotation 0 deg (thesis 3)", "12 deg (thesis 15)", "24 deg (thesis 27)"],
                   boxes=[{"M": (250, 350, 5700, 6000), "N": (375, 450, 6000, 6300)}, None, None])
plt.show()

# %% mystnb={"figure": {"caption": "Fig 8.18 (ours). Largest real part \u03c3/2\u03c0 over the $K_c$ sweep against the rotation angle: (a) modes M (lower 6D) and N (upper 6D), with the thesis's peak angles as dotted lines of the same colour; (b) modes O (7D) and P (8D), over the sweep and at 550 MN/m (cf. thesis Figs 8.18a/b). Bottom axis: our angle; top axis: the thesis's.", "name": "fig-ch8-rotation"}} tags=["hide-input"]
rs = pm.rotation_summary(res)
fig = pp.plot_rotation(rs, thesis_peaks={"M": [0, 30, 60], "N": [18, 48]})
plt.show()

# %% tags=["nbval-check-output"]
rot = rs[["angle_deg", "M", "M_kc", "N", "N_kc", "O", "O_at", "P", "P_at"]].round(1)
display(frame(rot, headers={"angle_deg": "angle (deg)", "M": "M max σ/2π", "M_kc": "M at K_c (MN/m)",
                            "N": "N max σ/2π", "N_kc": "N at K_c (MN/m)", "O": "O max σ/2π",
                            "O_at": "O σ/2π at 550 MN/m", "P": "P max σ/2π", "P_at": "P σ/2π at 550 MN/m"},
              digits=1, text=rot.to_string(index=False)))
print()
display(tables["rotation"])

# %% [markdown]
# At our 0° (thesis 3°) the lettered modes are all present but sit at lower $K_c$ than in the
# thesis: M (lower 6D) is unstable at 225–250 MN/m (thesis 250–350), N (upper 6D) only at
# 275 MN/m (thesis 375–450), O (7D) from 125 MN/m (thesis 200) and P (8D) from 375 MN/m
# (thesis 500). Over the rotation the 6D instability is clearly cyclic: both members are
# unstable at 0° and 30° (M 59 and 64, N 46 and 62 1/s as $\sigma/2\pi$) and at 36°, M also
# at 54°, and both are fully stable at 6–24° and 42–48°; the 60° rotation reproduces 0°
# exactly (a check of the re-pairing). Taking the peak of the 30°-periodic part of each curve,
# our M peaks at 2.7° modulo 30 (thesis convention), within a step of the thesis's 0°, and our
# N at 3.5°, not at the thesis's 18°: the two members rise and fall together (correlation
# +0.85) instead of taking turns.

# %% tags=["nbval-check-output"]
a = rs[rs["angle_deg"] < 60]
for lab in "MN":
    pk = (pm.cyclic_peak_deg(a["angle_deg"], a[lab]) + pt.THESIS_ANGLE_OFFSET_DEG) % 30
    print(f"our {lab}: peak at {pk:.1f} deg modulo 30 (thesis convention)")
print("thesis: M (lower 6D) peaks at 0 deg, N (upper 6D) at 18 deg, modulo 30")
print(f"correlation of M and N over angle: {np.corrcoef(a['M'], a['N'])[0, 1]:+.2f}")

# %% [markdown]
# Both doublet members drop to zero, so N does not keep the thesis's floor of 15. The 7D mode O
# is unstable at every angle, its maximum over the sweep moving between 49 and 84 (±17.5,
# thesis ±8); at 550 MN/m, where the thesis compares O and P, O is unstable only at 30° and 36°
# (48 and 60) and P not at all. P's maximum over the sweep (at most 13.9) also switches on and
# off with the angle, so relative to its size the 8D instability is modulated as fully as the
# 6D one.
#
# **Verdicts** (computed; (xv) and (xvi) rest on this section and Section 7):

# %% tags=["nbval-check-output"]
print(pv.verdict_lines(tables, "rotation", mesh))

# %% [markdown]
# **Reading the verdicts.** The second half of (xiv) holds: breaking the disc's symmetry makes the 6D
# instability cyclic with the rotation, on near our 0° and 30° and off in between, with the
# lower member peaking where the thesis's does. It does not hold that only the sixth
# diametral instability is affected — the 7D and 8D instabilities are modulated too — and
# the two 6D members peak together rather than alternately. Status counts: 5 reproduced,
# 8 close, 4 differ.
#
# ## 10 The same studies on the full model
#
# Every study above ran on the as-run model (Guyan superelements on the deck's masters, as
# the thesis's Chapter 7 and 8 runs). Here all 23 cases run again on the full
# finite-element model, as a check of which conclusions depend on the reduction. The
# friction study in full, then the status counts of both forms side by side.

# %% tags=["remove-input"]
thesis_parameters_note()

# %%
with ProcessPoolExecutor(max_workers=2) as ex:
    res_full = pm.run_cases(pm.study_cases(form="full"), executor=ex)
tables_full = pt.all_tables(res_full)

# %% tags=["nbval-check-output"]
tables_full["mu"]

# %% tags=["nbval-check-output"]
both = pd.concat({"reduced (primary)": pd.DataFrame({k: t.counts() for k, t in tables.items()}).T,
                  "full": pd.DataFrame({k: t.counts() for k, t in tables_full.items()}).T}, axis=1)
frame(both.rename_axis("table"), index=True, text=both.to_string())

# %% [markdown]
# The friction study is where the two forms part most (13 / 2 / 7 reproduced / close / differ
# on the reduced model, 8 / 5 / 9 on the full one). On the full model the counterpart of A
# sets in only at μ = 0.697, from a pair at 5328 and 5927 Hz meeting at 5729 Hz, and is
# still stable at μ = 0.5, whereas C sets in earlier than on the reduced model, at μ = 0.297
# (8115 and 8242 Hz meeting at 8214 Hz). Its smallest critical μ is 0.30 at 300 MN/m and 0.27 at 250 MN/m, both close to
# the thesis's 0.35; the reduced model's 0.38 at 300 MN/m is nearer, but its 0.11 at
# 250 MN/m is not, so the failure of conclusion (ix) at 250 MN/m is a property of the
# reduced model. Elsewhere the counts move by only one to four rows: the abutment study
# (3 / 2 / 6) and the material study (11 / 4 / 10) are one row worse on the full model, the
# distribution study is better (11 / 5 / 16 against 9 / 3 / 20), the rotation study has one
# more row differing (5 / 7 / 5), and the baseline setup, the rigid pads and the free-disc and
# slot tables are identical. Over all tables the full model scores 117 / 74 / 53 against
# the reduced model's 121 / 71 / 52. The tally is nearly the same, but the counts alone do not
# say which rows moved; only the friction study is printed in full here, and the verdicts
# below are those of the primary, reduced model.

# %% [markdown]
# ## Exploration: a friction sweep at the page's parameters
#
# One more case, outside the thesis's studies: μ from 0 to the parameters cell's `mu_max` at
# its $K_c$ and $K_s$ (by default the thesis's §8.3 sweep: 300 MN/m, 24 MN/m, 0–0.7, on a
# 0.05 grid with exact onsets). Exploration, not comparison: Sections 2–11 run the thesis's
# cases.

# %% mystnb={"figure": {"caption": "Fig 8.D (ours, at the page's parameters). Real part \u03c3/2\u03c0 of the significant unstable branches against \u03bc at the parameters cell's $K_c$ and $K_s$, with our exact onsets (solid vertical lines).", "name": "fig-ch8-page-parameters"}} tags=["hide-input"]
mus = tuple(np.round(np.arange(0.0, mu_max + 1e-9, mu_step), 6))
page = pm.run_cases([pm.Case.make("page", param="mu", values=mus, kc=kc_mn * 1e6, onsets=True,
                                  ks=ks_mn * 1e6)])["page"]
sig = page.significant()
print(f"mu 0-{mu_max:g} at Kc = {kc_mn:g} MN/m, Ks = {ks_mn:g} MN/m: {len(sig)} significant unstable modes"
      + ("; onsets " + ", ".join(f"{o:.3f}" for o in sig["p_onset"]) if len(sig) else ""))
pp.plot_onsets(page)
plt.show()

# %% [markdown]
# ## Declared deviations of this chapter
#
# The departures from the thesis that this chapter adds or relies on:

# %% tags=["hide-input", "hide-output"]
dev = declared_deviations("8")
frame(dev[["id", "item", "replication", "effect"]])

# %% [markdown]
# ## 11 Summary
#
# Status counts of every Chapter 8 comparison on this page (the as-run model):

# %% tags=["remove-input"]
thesis_parameters_note()

# %% tags=["nbval-check-output"]
summary = pd.DataFrame({k: t.counts() for k, t in tables.items()}).T
summary.loc["total"] = summary.sum()
frame(summary.rename_axis("table"), index=True, text=summary.to_string())

# %% [markdown]
# Of the 244 comparisons, 121 are reproduced, 71 close and 52 differ; 50 of the close ones
# are in the slotted-disc table (46 frequencies 3–9 % below Table 8.4, four 6D splits 45–48 %
# above it). The verdicts of the conclusions this chapter tests, computed (the lines of the
# {doc}`conclusions` page):

# %% tags=["nbval-check-output"]
for section in pv.CH8_CLAIMS:
    print(pv.verdict_lines(tables, section, mesh))

# %% [markdown]
# Conclusion by conclusion, which parts hold and which do not:
#
# | thesis conclusion (§9.1) | the parts, in our replication |
# |---|---|
# | (ix) critical μ is mode-specific, 0.35 at baseline; instability grows with μ | holds at 300 MN/m (onsets 0.38, 0.38, 0.60; smallest within tolerance of 0.35; growth with μ); does not hold at the 250 MN/m the conclusion names (smallest 0.11); mode B has no counterpart |
# | (x) uniform contact most unstable, trailing-edge bias least | holds (largest real part 337 / 85 / 27 for uniform / leading / trailing); mode counts (six and two, not three and three) and the disappearance of F do not |
# | (xi) insensitive to abutment stiffness unless an order above $K_c$, then narrower ranges and larger real parts | in part: stiff abutments raise the largest real part (151 against 85) and bring F in at 300 MN/m, but widen the unstable ranges (mean 106 against 83 MN/m); soft abutments keep a mode below 5 kHz |
# | (xii) an inflexible pad reduces instability | holds (every mode within one 50 MN/m step, largest real part 51 against 85); four modes, not two |
# | (xiii) disc modulus changes the number of unstable modes; a rigid disc is still unstable; 7–9 kHz instability for every disc | holds (2 / 6 / 3 / 5 modes for Al-MMC / baseline / 8000 GPa / rigid disc; rigid-disc modes with ≤ 0.15 % disc energy); the Al-MMC single mode from 100 MN/m and the 8000 GPa 5.5–6.5 kHz mode do not |
# | (xiv) six slots affect only the 6D instability, which becomes cyclic with rotation | cyclic 6D instability holds (lower member peaks at the thesis's angle); "only 6D" does not (7D and 8D are modulated too), and the two 6D members peak together, not alternately |
# | (xv) doublet-mode instabilities respond to disc symmetry, others to pad changes | in part: pad-dominated instabilities survive a rigid disc and respond strongly to the pads (rigid pads, contact distribution); but the slots modulate the 7D and 8D instabilities as well as the 6D one, so the division by component is not clean |
