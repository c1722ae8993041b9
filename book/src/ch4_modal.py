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
# # Chapter 4: modal analysis of the disc and the pad
#
# Chapter 4 of the thesis builds the two component models on which every later chapter
# rests — a simplified shell model of the disc's rubbing surface and a brick model of the
# pad — and validates their free vibration against the holographic measurements of Fieldhouse
# and Newcomb. It also introduces the Guyan reduction that the thesis needs to fit its models
# into a 400-wavefront educational ANSYS licence.

# %% tags=["parameters", "hide-input"]
# The page's parameters (papermill's "parameters" cell). The exploration near the end (the models at these
# parameters) follows them; Sections 2-8 compare with the thesis and always use its mesh,
# band and pad (they say so when these differ).
n_segments = 60              # disc segments around the circumference (§4.3.1: 60 of 6 deg)
band_hz = [1000.0, 14000.0]  # modal band, Hz (§4.3.2, §4.4.2: 1-14 kHz)
pad_side = "inboard"         # pad deck: "inboard" (SUBPAD1) or "outboard" (SUBPAD2)

# %% tags=["remove-cell"]
# %matplotlib inline
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from IPython.display import Markdown, display

from squeal import ccx_available, declared_deviations
from squeal.chapters.ch4 import ParametersNote, frame
from squeal.chapters.ch4 import overview as ov
from squeal.chapters.ch4 import plots as pm
from squeal.chapters.ch4 import tables as mt

pd.set_option("display.precision", 1)
pd.set_option("display.max_colwidth", None)
pm.use_book_style()  # the book style: 100 dpi, >= 9 pt, Okabe-Ito colours, constrained layout
disc = mt.thesis_disc()
pad = mt.thesis_pad()
exp = mt.experimental_frequencies()


THESIS = dict(n_segments=60, band_hz=[1000.0, 14000.0], pad_side="inboard")
PAGE = dict(n_segments=n_segments, band_hz=[float(b) for b in band_hz], pad_side=pad_side)
thesis_parameters_note = ParametersNote(THESIS, PAGE, "60 disc segments, 1-14 kHz, inboard pad")

# %% tags=["nbval-check-output", "remove-input"]
ov.verdict_box()

# %% [markdown]
# This page recomputes the chapter:
#
# 1. the models and the declared deviations;
# 2. the disc's diametral modes on the thesis's own mesh (§4.3.2, Fig 4.7), with contour plots;
# 3. the angular-definition study (§4.3.1, Fig 4.3) and a mesh converged well beyond the thesis,
#    with the Kirchhoff annular plate as a reference;
# 4. the disc against the experiment (§4.5.1, Table 4.2, §4.6, Fig 4.6), labelled variants
#    (density, Poisson's ratio, inner edge, rotary inertia) and the reduced model;
# 5. the pad: a stated rule for its mode labels, the modes in 1–14 kHz (§4.4.2, Fig 4.10);
# 6. the pad against the thesis FE, full against reduced (§4.6) and against the experiment
#    (Table 4.3, Fig 4.13), with material, thickness and master-DOF variants;
# 7. problem sizes and timings beside Table 4.1, and a CalculiX cross-check;
# 8. what differs and why.
#
# The logic is in `squeal.chapters.ch4.tables` (studies and comparison tables, with each tolerance
# justified in its docstring) and `squeal.thesis.components` (the disc and pad builders, the pad label
# rule, the Guyan modes); the figures come from `squeal.chapters.ch4.plots`. Tolerances: 3 % for the
# disc on the thesis mesh, 5 % for the pad modes the thesis lists, 3 (disc) or 5 (pad)
# percentage points on a relative difference from the experiment, exact for counts and
# yes/no claims.

# %% [markdown]
# ## 1 The models
#
# **Thesis (§4.3.1, §4.4.1, Appendix II).** Only the rubbing surface of the plain grey-iron disc
# and its link to the top hat are modelled: an annulus from 68 to 120 mm of 4-node shells
# (ANSYS STIF63), 60 segments of 6°, four elements across the rubbing surface plus one inner
# ring, pinned at the inner periphery. The pad is a 60° sector (45° at the inner edge) of
# 8-node bricks (STIF45), a steel backplate with two abutment "ears" and 12.5 mm of friction
# material, with its friction-face nodes on the disc's (r, θ) grid. Both are analysed
# free-free with the reduced Householder method onto master DOFs.
#
# **Ours.** The decks as transcribed (`squeal.thesis.components.disc_model`, `pad_model`): disc
# E = 120 GPa, ρ = 7520 kg/m³ (deck; the text of §8.7 says 7250), 8.3 mm inner ring and
# 10.2 mm rubbing surface; pad backplate 207 GPa / 7725 kg/m³ / 4.75 mm (deck; the text says
# 205 GPa / 7750 / 5 mm), friction material 8 GPa / 2500 kg/m³ (text 2250); ν = 0.3, the ANSYS
# default, since no deck sets it. Our shell is a discrete-Kirchhoff plate with an
# incompatible-mode membrane, our brick the Taylor-modified incompatible-mode hexahedron
# (ANSYS's own STIF45 option). The deviations of this chapter:

# %% tags=["hide-input", "hide-output"]
dev = declared_deviations("4")
frame(dev[["id", "item", "thesis", "replication", "effect"]])

# %% [markdown]
# ## 2 The disc on the thesis mesh (§4.3.2, Fig 4.7)
#
# **Thesis.** Seven diametral modes lie in 1–14 kHz, from the 2nd (1145 Hz) to the 8th
# (11 225 Hz); each shows 2n equally spaced nodal lines. Fig 4.7e gives the 6th as 6518 Hz,
# Table 8.4 (printed as a second "Table 8.3") gives 6578 Hz for the same plain disc.
#
# **Ours.** The same mesh, classified by the circumferential Fourier content of the transverse
# displacement ring by ring (`squeal.solve.modal.disc_mode_order`): the frequency of nD is the
# lowest doublet with n nodal diameters and no nodal circle.

# %% tags=["remove-input"]
thesis_parameters_note()

# %% mystnb={"figure": {"caption": "Fig 4.7 (ours). Equal-displacement contours of the transverse displacement of the diametral modes 2D-8D on the thesis mesh (one mode of each doublet, scaled to a largest magnitude of 1). The heavy lines are the nodal lines (the thesis's lines marked E): 2n of them, equally spaced, as in Fig 4.7.", "name": "fig-ch4-disc-modes"}} tags=["hide-input"]
fig, axes = plt.subplots(2, 4, figsize=(8.4, 4.6))
pm.disc_mode_shapes(disc, axes=axes)
fig.colorbar(axes.flat[0].collections[0], ax=axes, shrink=0.6, label="w / max |w|")
plt.show()

# %% tags=["nbval-check-output"]
mt.disc_fe_table()

# %% [markdown]
# Every diametral frequency is within 1.4 % of the thesis's: our 4-node shell and STIF63
# differ by terms of order h², and the two sides of the 6518 / 6578 Hz disagreement are both
# within tolerance (ours, 6506 Hz, sits with Fig 4.7). The thesis solved the disc reduced
# onto the UZ DOFs of the 300 nodes outside the inner ring; reducing ours the same way (Guyan,
# eqs 4.7 and 4.11) changes nothing visible — a plate's diametral modes live in its
# transverse DOFs:

# %% tags=["nbval-check-output"]
mt.disc_reduced_table()

# %% [markdown]
# ## 3 Angular definition and mesh convergence (§4.3.1, Fig 4.3)
#
# **Thesis.** With four elements across the rubbing surface, the angular definition was varied
# from 20° to 6°. Below the 5th diametral mode every model lay below the experiment, above it
# every model lay above; refining the angle reduced the difference, and 6° was best.
#
# **Ours.** The same study, and a second one that refines both directions together well beyond
# the thesis (each deck ring split in q, 60 q segments, up to q = 4: 1.5°, 20 rings, 29 520
# DOFs), with a Richardson extrapolation from the two finest meshes.

# %% tags=["remove-input"]
thesis_parameters_note()

# %% mystnb={"figure": {"caption": "Fig 4.3 (ours). Left: difference of each diametral frequency from the experiment (Table 4.2) against the angular definition, four elements across the rubbing surface (the study of Fig 4.3); crosses: the thesis's 6 degree values. Right: difference from the extrapolated frequency against the number of DOFs when both directions are refined (q = 1, 2, 4); the dashed line is the $O(h^2)$ rate.", "name": "fig-ch4-angular"}} tags=["hide-input"]
fig, (a1, a2) = plt.subplots(1, 2, figsize=(8.4, 3.8))
thesis_fe = mt.disc_frequency_frame()["thesis_fe_hz"]
pm.angular_study_plot(mt.angular_study()[exp.index], exp, thesis_fe, ax=a1)
pm.convergence_plot(mt.convergence_study(), ax=a2)
plt.show()

# %% tags=["hide-input"]
frame(mt.angular_study().round(0), digits=0)

# %% tags=["nbval-check-output"]
mt.angular_table()

# %% [markdown]
# Our frequencies fall monotonically as the angle is refined, for every order: the shell
# converges from above. For 6D–8D, which the coarse meshes put above the experiment, that is
# the improvement the thesis describes; for 2D–5D, which are already below the experiment,
# refinement makes the difference *larger*, so two of the four statements fail for our model
# (and at 20° even 4D lies above the experiment). The thesis's coarse STIF63 meshes must have
# been softer than ours. On the converged mesh the 6° model turns out to be 4.6 % stiff in 8D
# and 2.4 % in 6D — most of the thesis's 8D error against the experiment is discretisation:

# %% tags=["hide-input"]
frame(mt.convergence_study().round(1), digits=1)

# %% [markdown]
# **Kirchhoff reference.** The analytical annular plate (`squeal.physics.analytic`, simply supported at
# 68 mm, free at 120 mm) has one thickness, the thesis disc two, so the check uses the uniform
# 10.2 mm variant of the mesh, assembled without the shell's rotary inertia because Kirchhoff
# theory has none. The fine mesh matches the plate to 0.3 % in every order; the rotary inertia
# ρt³/12 of the default shell lowers 8D by 2.9 % — on the 6° mesh it happens to offset most of
# the mesh's over-stiffness.

# %% tags=["hide-input"]
frame(mt.kirchhoff_reference().round(2), digits=2)

# %% tags=["nbval-check-output"]
mt.convergence_table()

# %% [markdown]
# ## 4 The disc against the experiment (§4.5.1, Table 4.2, §4.6, Fig 4.6)
#
# **Thesis.** All diametral shapes of the experiment are reproduced; the frequencies follow the
# experiment, with the largest differences at the ends of the range: 2D 255 Hz (18.2 %) low,
# 8D 585 Hz (5.5 %) high; 3D is 13.9 % low; every other order is within 10 %, 5D–8D within
# 5 %. The thesis attributes the low-order errors to the boundary model, and finds that a
# full brick model of the disc with its top hat (1380 bricks) reduces the 8D error to 253 Hz
# (2.38 %).

# %% tags=["remove-input"]
thesis_parameters_note()

# %% mystnb={"figure": {"caption": "Fig 4.6 (ours). Diametral frequencies against the experiment (Table 4.2), as in Fig 4.6: the thesis's simplified model, ours on the same mesh, ours converged, and the pinned and clamped limits of the inner edge on the thesis mesh.", "name": "fig-ch4-disc-exp"}} tags=["hide-input"]
var = mt.disc_variants()
conv = mt.convergence_study().loc["extrapolated", exp.index]
fig, ax = plt.subplots(figsize=(6, 3.2))
pm.frequency_comparison(list(exp.index), {
    "thesis FE (6 deg)": thesis_fe.to_numpy(),
    "ours, 6 deg": var.iloc[0][exp.index].to_numpy(),
    "ours, converged": conv.to_numpy(),
    "ours, clamped inner edge": var.loc["clamped inner edge", exp.index].to_numpy(),
}, reference=exp.to_numpy(), ax=ax)
ax.set_ylim(-30, 60)
plt.show()

# %% tags=["nbval-check-output"]
mt.disc_experiment_table()

# %% [markdown]
# We reproduce the thesis's offsets from the experiment order by order (within 1.2
# percentage points), including the 18 % error of 2D. Its own claim that 5D–8D are within
# 5 % fails on its own numbers (8D is 5.5 % off, as the same section says). The inner edge is
# the main lever on the low orders: pinned (the deck) leaves 2D 19 % low, clamped makes it
# 58 % high, so the real support by the top hat lies in between; no material variant moves
# 2D by more than 2 %:

# %% tags=["hide-input"]
frame(var.round(1), digits=1)

# %% [markdown]
# Against the thesis's FE, ν = 0.25 (the value of Ch 5 and Table 6.2) fits slightly better
# than the deck's default 0.3 (largest deviation 0.7 % instead of 1.4 %), and the text's
# density 7250 kg/m³ slightly worse (2.4 %): the deck density is what produced Fig 4.7.
#
# ## 5 The pad: mode labels (§4.4.2, Fig 4.10)
#
# **Thesis.** Nine modes in 1–14 kHz, named from their contour plots: bending B1 (2608 Hz),
# B2 (4625), B3 (7147), B4 (11 693), twisting T1 (5813), T2 (9579), T2b (9992), T3 (11 765) and
# "twisting ears" TE (10 723).
#
# **Ours: a stated rule** (`squeal.thesis.components.PadModel`, thresholds in `PAD_LABEL_RULE`). With w
# the transverse displacement, s the position along the pad (the 60° sector maps to −1 … 1,
# the ears lie beyond) and ρ the position across the friction face:
#
# 1. **IP** (in-plane) if w carries less than half of the displacement norm over the pad;
# 2. **BE / TE** (ear mode) if the friction face moves less than a fifth of the ears
#    (rms w); bent ears if a plane fitted to each ear varies more along the pad than across
#    it, twisted ears otherwise;
# 3. otherwise w on the 53 friction-face nodes is fitted with Legendre products
#    P_i(s) P_j(ρ); if the part even in ρ dominates the mode is **B_k**, with k + 1 the number
#    of nodal lines across the whole pad (sign changes of the centre-line profile, extended by
#    the bending part of each ear at its tip — B1 has two nodal lines, B4 five, one in each
#    ear, as §4.4.2 and Table 4.3 count them); else **T_k**, k the sign changes of the twist
#    profile along the pad.
#
# The ears carry most of the motion of almost every mode (the thesis notes it for B1), which
# is why they are excluded from the bending/twisting decision and only count nodal lines.
# The rule's quantities for our full model:

# %% tags=["remove-input"]
thesis_parameters_note()

# %% tags=["hide-input"]
frame(mt.pad_modes("full").round(2), digits=2)

# %% mystnb={"figure": {"caption": "Fig 4.10 (ours; cf. thesis Fig 4.10). Equal-displacement contours of the transverse displacement of our pad modes in 1\u201314 kHz (full model), over the back face unrolled along the pad (the ears at both upper corners), scaled to 1 on the central part of the pad so that the ears saturate; heavy lines: nodal lines. Labels by the rule above.", "name": "fig-ch4-pad-modes"}} tags=["hide-input"]
fig, axes = plt.subplots(4, 3, figsize=(8.4, 7.5), constrained_layout=True)
pm.pad_mode_shapes(pad, axes=axes)
plt.show()

# %% [markdown]
# ## 6 The pad against the thesis (§4.4.2, §4.6) and the experiment (Table 4.3, Fig 4.13)
#
# **Pairing.** A label that occurs once in the thesis's list and once in ours pairs those two
# modes; the rest pair in frequency order (`mt.pair_modes`). B1, B2, T1, B3 and B4 pair by
# label. The thesis's T2, T2b, TE and T3 (9.6–11.8 kHz) have no one-to-one counterparts: in
# that range we find two ear-dominated modes with twisted ears and two in-plane modes, and
# pair them in order. A thesis mode paired in this way with one of ours of another type has
# no counterpart (`differs`); the comparison with our partner is shown as a stand-in row and
# not counted. The experiment is paired with the thesis FE by the thesis's own labels. The
# pad is the primary reading of its deck, with node 838 at 57° (see {doc}`readings`; the
# printed 60° stiffens B2 by 3.8 % and B3 by 5.4 %).
# Since the thesis solved the pad reduced onto the deck's masters, the like-for-like
# comparison is with our Guyan reduction onto the same 247 master DOFs:

# %% tags=["remove-input"]
thesis_parameters_note()

# %% tags=["hide-input"]
frame(mt.pad_pairing().round(1), digits=1)

# %% tags=["nbval-check-output"]
mt.pad_fe_table("guyan")

# %% tags=["nbval-check-output"]
mt.pad_fe_table("full")

# %% [markdown]
# **Full against reduced (§4.6).** The thesis compared its reduced solution with a full
# subspace one for one mode only: T2a, reduced 9579 Hz in §4.4.2 (9479 Hz implied by the
# differences quoted in §4.6), full 8389 Hz — reduction stiffened it by 13–14 %. Under the
# deck's masters our transverse modes move by at most 1 %; only the in-plane modes move that
# much (7849 → 8645 Hz, +10.1 %, and 10 414 → 11 618 Hz), because the masters hold the in-plane
# motion only through the UY DOFs of the face and the ears. That makes an in-plane mode the
# only candidate of ours for the thesis's T2a, and with node 838 fixed it still needs that
# partner: between B3 and the first ear mode we have no transverse mode. The match is looser
# than with the printed 60° — our full in-plane mode is 6.4 % below the thesis's full 8389 Hz
# and its reduction shift 10.1 % against 13–14 % — so the evidence that T2a is in-plane is
# suggestive, not strong; its reduced shape still shows a twisting pattern of w. Above 10 kHz
# the Guyan modes mix our full in-plane and ear modes (MAC about 0.5 each), so reduced and
# full partners of TE and T3 need not be the same mode.

# %% mystnb={"figure": {"caption": "Fig 4.A (ours). Transverse displacement of our in-plane mode in the full model and in the Guyan-reduced model (expanded), beside the first ear mode (full). Seen through w alone, as in the thesis's contour plots, the in-plane mode looks like a twisting mode.", "name": "fig-ch4-pad-ip"}} tags=["hide-input"]
full_m = pad.modes(1000, 14000)
red_m = pad.guyan_modes(pad.master_dofs(), 1000, 14000)
fig, axes = plt.subplots(1, 3, figsize=(8.4, 2.6), constrained_layout=True)
pm.pad_mode_contour(pad, full_m.shapes[:, 4], f"IP, full  {full_m.freq_hz[4]:.0f} Hz", ax=axes[0])
pm.pad_mode_contour(pad, red_m.shapes[:, 4], f"IP, Guyan  {red_m.freq_hz[4]:.0f} Hz", ax=axes[1])
pm.pad_mode_contour(pad, full_m.shapes[:, 5], f"TE, full  {full_m.freq_hz[5]:.0f} Hz", ax=axes[2])
plt.show()

# %% tags=["nbval-check-output"]
mt.pad_reduction_table()

# %% [markdown]
# The master set decides how much an in-plane mode is stiffened. Without the face's UY masters
# (UZ everywhere plus UX/UY at the abutments, as §4.7 describes the choice) the in-plane mode
# rises to 10 kHz; with UZ masters alone the pad's in-plane rigid-body motions are left to the
# slaves, K_ss is singular and there is no reduced model at all:

# %% tags=["hide-input"]
frame(mt.pad_master_variants())

# %% mystnb={"figure": {"caption": "Fig 4.13 (ours). Pad frequencies against the experiment of Table 4.3, as in Fig 4.13: the thesis FE (reduced) and ours (Guyan-reduced and full), each paired with the measured mode through the thesis's labels. BE (7615 Hz) has no FE partner in the thesis or in ours.", "name": "fig-ch4-pad-exp"}} tags=["hide-input"]
pp = mt.pad_pairing()
pe = pp[pp["exp_label"].notna()]
fig, ax = plt.subplots(figsize=(6, 3.2))
pm.frequency_comparison(pe["thesis_label"].tolist(), {
    "thesis FE (reduced)": pe["thesis_hz"].to_numpy(),
    "ours, Guyan (deck masters)": pe["guyan_hz"].to_numpy(),
    "ours, full": pe["full_hz"].to_numpy(),
}, reference=pe["exp_hz"].to_numpy(), ax=ax)
plt.show()

# %% tags=["nbval-check-output"]
mt.pad_experiment_table()

# %% [markdown]
# **Variants.** The text's materials (205 GPa, 7750 and 2250 kg/m³) and its 5 mm backplate
# (realised by stretching the deck's backplate layer from 4.75 to 5 mm through the thickness,
# friction layer unchanged) all stiffen the pad and move it *away* from the thesis's
# frequencies; ν = 0.25 changes little. The one reading that brings B1, B2, T1, B3, TE and B4
# within 3.3 % of the thesis is the deck's "peg" comment: four backplate elements (315–318,
# two at each end of the pad) that the deck deletes and re-creates with MAT,2 although its
# comment says they become friction material. Read as friction material they soften the
# backplate near both ends, and every mode falls (B3 from +6.0 % to −2.7 %, B2 from +3.5 % to
# −3.3 %): the thesis's numbers lie between the two readings. The default stays the literal
# deck.

# %% tags=["hide-input"]
frame(mt.pad_variants().round(0), digits=0)

# %% [markdown]
# ## 7 Problem sizes and timings (Table 4.1)
#
# **Thesis.** The simplified disc had 300 shells and 1800 DOFs and took 74.56 s of CPU
# (201 s real time) with the reduced Householder method; the full brick disc, 1380 elements
# and 25 920 DOFs, took 8124.5 s of CPU (5 h 28 min) with subspace iteration.

# %% tags=["remove-input"]
thesis_parameters_note()

# %% tags=["hide-input"]
frame(mt.problem_sizes())

# %% tags=["nbval-check-output"]
mt.sizes_table()

# %% [markdown]
# Timings of this machine (median of repeated runs on fresh models; not checked, they depend
# on the machine). `benchmarks/bench_modal.py` measures the same solves.

# %% tags=["hide-input"]
frame(mt.solve_timings(repeats=3).round(3), digits=3)  # no thesis value: a dash

# %% [markdown]
# ## CalculiX cross-check
#
# The thesis disc exported as CalculiX S4 shells and the pad as C3D8I bricks (C3D6 for the
# wedges) through `squeal.io.export`, solved by `ccx` if it is installed (this cell is not
# checked: a build machine may lack CalculiX). CalculiX expands S4 into one layer of 3-D
# incompatible-mode bricks, so its disc includes the transverse shear that our Kirchhoff
# shell and STIF63 leave out. What the comparison shows is written from the run below.

# %% tags=["hide-input"]
if ccx_available():
    cc = mt.calculix_crosscheck()
    display(frame(cc["disc"].round(1), digits=1))
    display(frame(cc["pad"].round(3), digits=3))
    dd, dp = cc["disc"]["diff_pct"].dropna(), cc["pad"]["diff_pct"]
    display(Markdown(
        f"CalculiX's diametral frequencies differ from ours by {dd.min():+.1f} to {dd.max():+.1f} % "
        f"(2D {dd.iloc[0]:+.1f} %, 8D {dd.iloc[-1]:+.1f} %). A gap growing with the order is what the "
        "transverse shear of the expanded brick layer would give; a gap already present in 2D, where "
        "shear is negligible, points to how the expanded layer carries the pinned edge: a cross-check "
        f"of the trend, not of the digits. Its pad modes differ from ours by {dp.min():+.1f} to "
        f"{dp.max():+.1f} % (MAC {cc['pad']['mac'].min():.2f} or more for every pair)."))
else:
    display(Markdown("CalculiX (`ccx`) is not installed on the machine that built this page, so the "
                     "cross-check was not run here and no CalculiX numbers are quoted."))

# %% [markdown]
# ## Exploration: the models at the page's parameters
#
# The disc with the parameters cell's number of segments (the thesis mesh's radii) and the
# chosen pad, solved in the chosen band (by default the thesis's: 60 segments, 1–14 kHz,
# the inboard pad). Exploration, not comparison: the other sections use the
# thesis's mesh, band and pad.

# %%
disc_page = mt.thesis_disc(n_segments=n_segments)
pad_page = mt.thesis_pad(side=pad_side)
print(f"disc, {n_segments} segments: {disc_page.n_dof} DOFs; {pad_side} pad: {pad_page.n_dof} DOFs; "
      f"band {band_hz[0]:g}-{band_hz[1]:g} Hz")
f_page = mt.diametral_frequencies(disc_page, band_hz=tuple(band_hz))
pad_feat = pad_page.mode_features(*band_hz)
display(frame(pd.DataFrame({"order": [f"{n}D" for n in f_page.index],
                            "disc frequency (Hz)": f_page.round(1).to_numpy()}).set_index("order").T, digits=1))
frame(pad_feat[["label", "freq_hz"]].round(1).set_index("label").rename(columns={"freq_hz": "pad frequency (Hz)"}).T,
      digits=1)

# %% [markdown]
# ## 8 What differs and why
#
# * **Disc, same mesh.** 2D–8D within 1.4 % of the thesis's FE (target 3 %), reduced or not;
#   the 6518 / 6578 Hz disagreement of the thesis's own tables is inside the tolerance.
# * **Angular study.** Our shell converges monotonically from above, so refinement moves
#   2D–5D away from the experiment; two of the thesis's four statements about Fig 4.3 fail
#   for our element. The converged mesh shows that the 6° mesh is 4.6 % stiff in 8D, i.e.
#   most of the thesis's 5.5 % error of 8D is discretisation, and the refined model puts 8D
#   within 1.4 % of the experiment, like the thesis's full brick model (2.38 %).
# * **Disc against the experiment.** The thesis's offsets are reproduced order by order,
#   including the 18 % of 2D; the pinned annulus without top hat is too soft at low orders
#   (clamped is far too stiff), as the thesis says of its boundary model.
# * **Pad.** With node 838 at 57° (the primary reading) B1, B2, T1, B3, B4 and, in the
#   reduced model, TE are reproduced within 2 %; the printed 60° had B3 and TE 6–7 % high.
#   The thesis's T2, T2b and T3 (and TE in the full model) have no partner of their type: in
#   9.6–11.8 kHz we find two ear-dominated modes with twisted ears and two in-plane modes, so
#   those rows differ and the frequency-order partners are stand-ins; our reduced model has
#   one mode more than the thesis's nine in 1–14 kHz (T2 at 13.9 kHz). The thesis's own
#   reduced-vs-full gap for T2a (13–14 %) is approached only by our in-plane mode under the
#   deck's masters (+10.1 %). The thesis's §4.6 arithmetic implies an experimental T2a of
#   8950 Hz instead of Table 4.3's 8770 Hz, and Table 4.3 and §4.5.2 disagree on T2b
#   (9667 / 10 595 Hz).
# * **Not rebuilt.** The full brick disc (Fig 4.1's top-hat geometry is lost with the figure).

# %% tags=["remove-input"]
thesis_parameters_note()
