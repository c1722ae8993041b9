# ---
# jupyter:
#   jupytext:
#     text_representation:
#       extension: .py
#       format_name: percent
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
#
# This page reruns every study on our coupled model (the one of the Chapter 7 page), compares
# each published number, and says for each study whether the thesis's *conclusion* survives
# in the replication. Each section opens with the claim, shows root loci in the Chapter 7 style
# (frequency and real part of each unstable branch and its coalescing partner against the swept
# parameter), prints the comparison table and ends with a one-sentence verdict.
#
# Conventions. $s = \sigma + j\omega$ with σ in 1/s inside the package; the thesis prints ANSYS
# output whose real part is most likely $\sigma/2\pi$, so real parts are plotted as
# $\sigma/2\pi$ and every maximum real part is compared both as $\sigma/2\pi$ and as σ.
# $K_c$ in MN/m. "Unstable modes" are *significant* unstable episodes (max $\sigma/2\pi \ge$
# 10 1/s, as on the Chapter 7 page). Tolerances come from the book's one declared table
# (`data/tolerances.csv`, fixed before comparing): one 50 MN/m grid step for $K_c$, 0.05 for
# μ, 3 % for frequencies, 25 % (at least 5 1/s) for real parts and frequency splits, 6° for
# angles; counts and stated trends must agree exactly.

# %% tags=["remove-cell"]
# %matplotlib inline
import time
from concurrent.futures import ProcessPoolExecutor

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from IPython.display import HTML

from squeal import parametric as pm
from squeal import parametric_tables as pt
from squeal import plots_parametric as pp
from squeal.validation import declared_deviations

pd.set_option("display.precision", 1)
pd.set_option("display.width", 140)
plt.rcParams.update({"figure.dpi": 64, "savefig.dpi": 64, "font.size": 8})
TWO_PI = 2 * np.pi


def episodes(name, cols=("p_first", "p_last", "f_first_hz", "f_last_hz", "max_sigma_ansys",
                         "disc_mode_order", "e_disc")):
    """Significant episodes of a case, K_c in MN/m, for display."""
    e = res[name].significant().loc[:, list(cols)].copy()
    if res[name].case.param == "kc":
        for c in ("p_first", "p_last"):
            e[c] = e[c] / 1e6
    return e.rename(columns={"p_first": "from", "p_last": "to", "p_onset": "onset", "f_onset_hz": "f onset (Hz)",
                             "p_at_max": "at max", "f_first_hz": "f from (Hz)",
                             "f_last_hz": "f to (Hz)", "max_sigma_ansys": "max sigma/2pi",
                             "disc_mode_order": "disc mode order", "e_disc": "disc energy"}).round(3)


# %% [markdown]
# ## 1 Running the studies
#
# Each study is a list of *cases* (`squeal.parametric.Case`: options of
# `squeal.coupled.coupled_model`, the swept parameter and its values). A case builds its
# model, its projection basis (component modes plus interface residual-flexibility vectors,
# independent of $K_c$ and μ, so the whole sweep reuses it) and sweeps it; what comes back is
# tables only — the tracked eigenvalues, the unstable episodes and, for every unstable point,
# which disc mode it is made of. The 23 cases are independent, so `run_cases` maps them over
# any `concurrent.futures` executor (here a pool of two processes; a `dask.distributed`
# client's executor works the same way) and returns them in order, identical to a serial run.

# %%
cases = pm.study_cases()
print(len(cases), "cases:", ", ".join(c.name for c in cases))
t0 = time.perf_counter()
with ProcessPoolExecutor(max_workers=2) as ex:
    res = pm.run_cases(cases, executor=ex, progress=True)
wall = time.perf_counter() - t0
print(f"wall time {wall:.0f} s on 2 processes; CPU time of the cases {sum(r.seconds for r in res.values()):.0f} s")

# %% [markdown]
# The tables below recompute everything from `res`; `squeal.parametric_tables.all_tables(res)`
# is also what the tests assert.

# %%
tables = pt.all_tables(res)

# %% [markdown]
# ## 2 The baseline (§8.2)
#
# **Thesis.** The baseline is the Chapter 7 model at $K_s$ = 24 MN/m with both abutments,
# μ = 0.4 and the leading-edge-biased contact stiffness; its $K_c$ sweep (Fig 7.7) has five
# unstable modes.

# %%
# NBVAL_CHECK_OUTPUT
print(tables["setup"])

# %% [markdown]
# Our baseline is the Chapter 7 page's sweep; it too has five significant unstable modes (their
# detailed comparison is Table 7.1 there).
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

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Friction coefficient study at Kc = 300 MN/m (left) and 250 MN/m (right): frequency (top, thick where unstable) and real part sigma/2pi (bottom) of each significant unstable branch and its coalescing partner against mu (cf. thesis Figs 8.1-8.4). Triangles: exact onsets.", "name": "fig-ch8-mu"}}
fig = pp.plot_loci([res["mu_kc300"], res["mu_kc250"]], titles=["Kc = 300 MN/m", "Kc = 250 MN/m"])
plt.show()

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Real part sigma/2pi of the significant unstable branches against mu at Kc = 300 MN/m, with our exact onsets (solid lines) and the thesis's critical mu of its modes A (0.4-0.5, drawn at 0.45), B (0.5) and C (0.35) (dashed).", "name": "fig-ch8-mu-onsets"}}
fig = pp.plot_onsets(res["mu_kc300"], thesis={"A": 0.45, "B": 0.5, "C": 0.35})
plt.show()

# %%
# NBVAL_CHECK_OUTPUT
with pd.option_context("display.precision", 3):
    print(episodes("mu_kc300", ("p_first", "p_onset", "f_onset_hz", "max_sigma_ansys", "p_at_max",
                                "disc_mode_order")).round(3).to_string())
print()
print(tables["mu"])

# %% [markdown]
# Our 8.3 kHz mode is the thesis's C in every frequency (the pair before coalescence and the
# common frequency within 2 %), but it coalesces at μ = 0.17, not 0.35; our 5.9 kHz mode sets in
# at μ = 0.43, inside the thesis's 0.4–0.5 for A, but its lower member comes from 5584 Hz
# (thesis 5970 Hz), its upper member has only just left another coalescence (so it has no
# well-defined starting frequency), and its real part keeps growing to μ = 0.7 instead of
# peaking at 0.6; nothing of ours coalesces near B's 6.55 kHz. Two modes the thesis does not list are also unstable (6.0 kHz
# from μ = 0.16 and 9.9 kHz from 0.40).
#
# **Verdict.** The thesis's qualitative conclusion holds — critical friction coefficients are
# mode-specific and instability grows with μ — but its number does not: our smallest critical μ
# is 0.16 at 300 MN/m and 0.22 at 250 MN/m, not 0.35.
#
# ## 4 Abutment stiffness (§8.4, §9.1 xi)
#
# **Thesis.** With 0.0024 MN/m per pad end there are five unstable modes, all above 5 kHz, with
# essentially the baseline's trends, except that the 10.1–10.6 kHz mode (F) has a maximum real
# part of 71 against 102 at the baseline's 2.4 MN/m. At 2400 MN/m — an order above $K_c$ —
# the unstable $K_c$ ranges narrow, the real parts grow and mode F sets in at 300 instead of
# 400 MN/m. (Per node and direction our springs are half the per-end value.)

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Root loci for abutment stiffness 0.0024, 2.4 (baseline) and 2400 MN/m per pad end (cf. thesis Figs 8.5, 7.7, 8.6). Grey: the thesis's band of mode F (10.1-10.6 kHz) from its stated onset.", "name": "fig-ch8-abutment"}}
boxF = {"F": (400, 600, 10100, 10600)}
fig = pp.plot_loci([res["abutment_low"], res["baseline"], res["abutment_high"]],
                   titles=["0.0024 MN/m per end", "2.4 MN/m (baseline)", "2400 MN/m per end"],
                   boxes=[boxF, boxF, {"F": (300, 600, 10100, 10600)}])
plt.show()

# %%
# NBVAL_CHECK_OUTPUT
for n in ("abutment_low", "abutment_high"):
    print(n)
    print(episodes(n).to_string())
print()
print(tables["abutment"])

# %% [markdown]
# **Verdict.** Conclusion (xi) largely holds: softening the abutments a thousandfold changes
# little (five unstable modes, all above 5 kHz), and stiffening them a thousandfold narrows the
# unstable ranges and brings mode F in at 300 MN/m as the thesis found; but in our model the
# stiff abutments do not raise the largest real part, and F is not more unstable with the
# baseline abutments than with the soft ones.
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

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Root loci for the leading-edge-biased baseline, the uniform and the trailing-edge-biased contact stiffness, and our own Chapter 5 forces (cf. thesis Figs 7.7, 8.7, 8.8). Grey: the thesis's stated Kc ranges at the Table 7.1 frequencies of the lettered modes.", "name": "fig-ch8-distribution"}}
p7 = {m: (pt._ch7_mid_f(m) - 100, pt._ch7_mid_f(m) + 100) for m in "CDEF"}
fig = pp.plot_loci([res["baseline"], res["uniform"], res["trailing"], res["ch5"]],
                   titles=["leading-edge biased (baseline)", "uniform", "trailing-edge biased",
                           "our Ch 5 forces"],
                   boxes=[None, {"C": (250, 400, *p7["C"]), "F": (300, 450, *p7["F"])},
                          {"D": (350, 450, *p7["D"]), "E": (500, 600, *p7["E"]), "C": (550, 600, *p7["C"])},
                          None])
plt.show()

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Largest real part sigma/2pi of each case (ours) and the thesis's largest printed real part where it gives one.", "name": "fig-ch8-maxreal"}}
order = ["baseline", "uniform", "trailing", "ch5", "abutment_low", "abutment_high", "rigid_pads",
         "almmc", "e8000", "rigid_disc"]
thesis_max = {"baseline": 107, "uniform": 175, "trailing": 70, "rigid_pads": 42, "rigid_disc": 245}
fig = pp.plot_max_real_parts({k: res[k].significant()["max_sigma_ansys"].max() for k in order}, thesis_max)
plt.show()

# %%
# NBVAL_CHECK_OUTPUT
for n in ("uniform", "trailing", "ch5"):
    print(n)
    print(episodes(n).to_string())
print()
print(tables["distribution"])

# %% [markdown]
# **Verdict.** Conclusion (x) holds: the largest real part is highest for the uniform
# distribution (332 against 150 for the leading-edge bias) and lowest for the trailing-edge
# bias (55). The details do not: we find six and five unstable modes rather than three, our
# mode C stays unstable to 600 MN/m in the uniform case, and an F-like mode (10.5 kHz at
# 350 MN/m) survives the trailing-edge bias. Our own Chapter 5 forces, leading-edge biased like
# the thesis's, give a largest real part (93) between the two extremes.
#
# ## 6 Pad flexibility (§8.6, §9.1 xii)
#
# **Thesis.** With both pad moduli raised so far that no pad mode lies in the band (and the
# contact stiffness distribution unchanged) only two modes are unstable, at 4227 Hz and
# 6253–6387 Hz, with real parts of 42 and 26, each over less than 50 MN/m of $K_c$; rigid
# pads therefore stabilise. We multiply both moduli by 10³ (the lowest flexible pad mode moves
# to about 80 kHz; 10⁹ would only spoil the conditioning — declared `ch7-rigid-pads`).

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Root loci with rigid pads (cf. thesis Fig 8.9; the flexible-pad baseline is the first panel of the distribution figure). Grey: the thesis's two unstable frequencies (Kc not stated).", "name": "fig-ch8-rigid-pads"}}
fig = pp.plot_loci([res["rigid_pads"]], titles=["rigid pads"],
                   boxes=[{"4227 Hz": (50, 600, 4200, 4250), "6253-6387 Hz": (50, 600, 6253, 6387)}])
plt.show()

# %%
# NBVAL_CHECK_OUTPUT
print(episodes("rigid_pads").to_string())
print()
print(tables["rigid_pads"])

# %% [markdown]
# **Verdict.** Conclusion (xii) holds: with rigid pads every unstable mode is confined to one
# or two $K_c$ steps and the largest real part drops from 150 to 46, and the thesis's two
# frequencies are found (4216 and 6266 Hz); but we find five such modes, not two, and the real
# parts of the two matched ones are swapped in size (14 and 46 against 42 and 26).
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

# %%
# NBVAL_CHECK_OUTPUT
print(tables["free_disc"])

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Root loci for the Al-MMC disc, the 8000 GPa disc and the rigid disc (cf. thesis Figs 8.10-8.12). Grey: the thesis's rigid-disc bands.", "name": "fig-ch8-material"}}
fig = pp.plot_loci([res["almmc"], res["e8000"], res["rigid_disc"]],
                   titles=["Al-MMC (E 120 GPa, rho 2250)", "E = 8000 GPa", "rigid disc (E = 120e3 GPa)"],
                   boxes=[{"thesis": (100, 600, 6950, 7050)}, None,
                          {"1": (50, 600, 5680, 6609), "2": (50, 600, 6975, 7370), "3": (50, 600, 8676, 9419)}])
plt.show()

# %%
# NBVAL_CHECK_OUTPUT
for n in ("almmc", "e8000", "rigid_disc"):
    print(n)
    print(episodes(n).to_string())
print()
print(tables["material"])

# %% [markdown]
# **Verdict.** Conclusion (xiii) holds: stiffening the disc changes the number of unstable
# modes, the 8000 GPa disc has three, all below its 2nd diametral mode, the rigid disc is
# still unstable (near the thesis's 5.7 and 7.0–7.4 kHz bands, with the disc carrying less
# than 1 % of the kinetic energy) and every disc has an instability in 7–9 kHz. What does not
# hold is the Al-MMC result: we find three unstable modes (from 300 MN/m), none starting at
# 7 kHz at 100 MN/m.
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

# %%
# NBVAL_CHECK_OUTPUT
print(tables["slots"])

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Doublet separation f2 - f1 against the number of slots for orders 2-8: our slotted discs (lines), the thesis's Table 8.4 (circles) and the variant with slots only under the friction face (dotted). Cf. thesis Fig 8.13.", "name": "fig-ch8-splits"}}
pub = pt.published()
th_split = {}
for n in pt.SLOT_COUNTS:
    rows = [(k, pub.loc[f"t84_s{n}_o{k}_f2", "value"] - pub.loc[f"t84_s{n}_o{k}_f1", "value"]) for k in range(2, 9)]
    th_split[n] = pd.DataFrame(rows, columns=["order", "split_hz"])
ours_split = {n: pt._doublets(n) for n in pt.SLOT_COUNTS}
var_split = {n: pt._doublets(n, pt.RUBBING_R_MIN_M) if n else pt._doublets(0) for n in pt.SLOT_COUNTS}
fig = pp.plot_slot_splits(ours_split, th_split, variant=var_split)
plt.show()

# %% tags=["hide-input"] mystnb={"figure": {"caption": "The two 6D modes of our six-slot disc (slots hatched, inner hat ring not slotted): the lower has its antinodes over the slots, the upper its nodes (cf. thesis Figs 8.14-8.16).", "name": "fig-ch8-slot-modes"}}
d6 = pm.slotted_disc_model(6)
f6 = pt._doublets(6).set_index("order").loc[6, ["f1_hz", "f2_hz"]].to_list()
fig = pp.plot_slotted_modes(d6, f6, titles=[f"lower 6D, {f6[0]:.0f} Hz", f"upper 6D, {f6[1]:.0f} Hz"])
plt.show()

# %% [markdown]
# Our separations follow the rule and the thesis's trends, but they are about 45 % larger than
# printed; and with four slots our 8D pair splits by 750 Hz instead of 49 Hz, because in our
# disc the 8D mode lies close to the axisymmetric mode with one nodal circle (10.7 kHz), which
# under four-fold symmetry belongs to the same class as one 8D member and repels it. The thesis
# does not say over which rings its slot elements ran. If only the rings under the pad's
# friction face (r ≥ 89.5 mm) are thinned, the separations fall onto the printed ones — a
# reading variant we looked at *after* seeing the discrepancy, so its agreement is a hint about
# the thesis's model, not independent evidence. The coupled rotation study below keeps the
# coupled model's slots (every ring of the rubbing annulus).

# %%
# NBVAL_CHECK_OUTPUT
print(tables["slots_variant"])

# %% [markdown]
# **Verdict.** The thesis's description of doublet splitting holds and is exactly the
# symmetry rule; its split magnitudes are reproduced only by the friction-path slot reading.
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

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Root loci of the six-slot disc at our rotation angles 0, 12 and 24 deg (25 MN/m grid; cf. thesis Fig 8.17 at 0 deg). Grey: the thesis's M and N ranges at 0 deg near the free 6D doublet.", "name": "fig-ch8-rot-loci"}}
fig = pp.plot_loci([res["rot_0"], res["rot_12"], res["rot_24"]],
                   titles=["rotation 0 deg (thesis 3)", "12 deg (thesis 15)", "24 deg (thesis 27)"],
                   boxes=[{"M": (250, 350, 5700, 6000), "N": (375, 450, 6000, 6300)}, None, None])
plt.show()

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Largest real part sigma/2pi over the Kc sweep against the rotation angle: (a) modes M (lower 6D) and N (upper 6D), with the thesis's peak angles as dotted lines of the same colour; (b) modes O (7D) and P (8D), over the sweep and at 550 MN/m (cf. thesis Figs 8.18a/b). Bottom axis: our angle; top axis: the thesis's.", "name": "fig-ch8-rotation"}}
rs = pm.rotation_summary(res)
fig = pp.plot_rotation(rs, thesis_peaks={"M": [0, 30, 60], "N": [18, 48]})
plt.show()

# %%
# NBVAL_CHECK_OUTPUT
print(rs[["angle_deg", "M", "M_kc", "N", "N_kc", "O", "O_at", "P", "P_at"]].round(1).to_string(index=False))
print()
print(tables["rotation"])

# %% [markdown]
# The cyclic behaviour is there — the 6D instability is switched on and off as the slots pass
# the pads, the lower- and upper-doublet modes take turns (their maxima are anticorrelated over
# the cycle), the lower one is fully stable over part of it, and the 60° rotation reproduces
# 0° exactly (a check of the re-pairing). The phases are not the thesis's, though: taking the
# peak of the 30°-periodic part of each curve, our M (lower doublet) peaks near 22° and our N
# near 8° (thesis convention), against 0° and 18°. Neither labelling puts both within one 6°
# step: as defined, 8° and 10° off; with M and N swapped, 8° and 4° off.

# %%
# NBVAL_CHECK_OUTPUT
a = rs[rs["angle_deg"] < 60]
for lab in "MN":
    pk = (pm.cyclic_peak_deg(a["angle_deg"], a[lab]) + pt.THESIS_ANGLE_OFFSET_DEG) % 30
    print(f"our {lab}: peak at {pk:.1f} deg modulo 30 (thesis convention)")
print("thesis: M (lower 6D) peaks at 0 deg, N (upper 6D) at 18 deg, modulo 30")
print(f"correlation of M and N over angle: {np.corrcoef(a['M'], a['N'])[0, 1]:+.2f}")

# %% [markdown]
# Our 6D modes also sit together at 200–425 MN/m rather than at separate low and high $K_c$;
# at 550 MN/m, where the thesis compares O and P, we have no 7D or 8D instability at all, and over
# the whole sweep the 7D mode O varies by ±22 over the cycle while P (near the 11 kHz band edge)
# comes and goes.
#
# **Verdict.** Conclusion (xiv) holds in part: breaking the disc's symmetry makes the 6D
# instability cyclic with the rotation, as the thesis found, with the doublet members taking
# turns and one of them stable over part of the cycle; but in our model the 7D and 8D
# instabilities are modulated too, so "only the sixth diametral instability is affected"
# does not carry over, and the angles at which each doublet member peaks are not the thesis's.
#
# ## 10 The same studies on the full model
#
# Every study above ran on the as-run model (Guyan superelements on the deck's masters, as
# the thesis's Chapter 7 and 8 runs). Here all 23 cases run again on the full
# finite-element model, as a check of which conclusions depend on the reduction. The
# friction study in full, then the status counts of both forms side by side.

# %%
with ProcessPoolExecutor(max_workers=2) as ex:
    res_full = pm.run_cases(pm.study_cases(components="full"), executor=ex)
tables_full = pt.all_tables(res_full)

# %%
# NBVAL_CHECK_OUTPUT
print(tables_full["mu"])

# %%
# NBVAL_CHECK_OUTPUT
both = pd.concat({"reduced (primary)": pd.DataFrame({k: t.counts() for k, t in tables.items()}).T,
                  "full": pd.DataFrame({k: t.counts() for k, t in tables_full.items()}).T}, axis=1)
print(both.to_string())

# %% [markdown]
# ## 11 Summary
#
# Status counts of every Chapter 8 comparison on this page (the as-run model):

# %%
# NBVAL_CHECK_OUTPUT
summary = pd.DataFrame({k: t.counts() for k, t in tables.items()}).T
summary.loc["total"] = summary.sum()
print(summary.to_string())

# %% [markdown]
# | thesis conclusion (§9.1) | in our replication |
# |---|---|
# | (ix) critical μ is mode-specific, 0.35 at baseline; instability grows with μ | trend holds; our smallest critical μ is 0.16–0.22 |
# | (x) uniform contact most unstable, trailing-edge bias least | holds |
# | (xi) insensitive to abutment stiffness unless an order above $K_c$, then narrower ranges and larger real parts | holds except the larger real parts |
# | (xii) an inflexible pad reduces instability | holds |
# | (xiii) disc modulus changes the number of unstable modes; a rigid disc is still unstable; 7–9 kHz instability for every disc | holds (the Al-MMC single mode does not) |
# | (xiv) six slots affect only the 6D instability, which becomes cyclic with rotation | cyclic 6D instability holds; "only 6D" does not |
# | (xv) doublet-mode instabilities respond to disc symmetry, others to pad changes | supported for the 6D and pad-dominated modes; our 7D mode also responds to the slots |
#
# The departures from the thesis that this chapter adds or relies on are declared:

# %% tags=["hide-input"]
dev = declared_deviations("8")
HTML(dev[["id", "item", "replication", "effect"]].to_html(index=False))
