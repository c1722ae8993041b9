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
# # Mesh convergence of the unstable modes
#
# The thesis ran one mesh: a disc of 6° shell segments in five rings and pads of 144 bricks
# each (§4.2, §4.3). Its instabilities are coalescences of two modes, and a coalescence is
# sensitive to the distance between the two frequencies — a few per cent, the size of a
# coarse-mesh error. This page refines the model and asks, family by family, whether the
# Table 7.1 instabilities and the §7.3.2 support-stiffness trend survive.
#
# **Refinement** (`coupled_model(disc_refine=q, pad_refine=p)`): the disc gets q × the 60
# segments and q × the rings (radii and thickness interpolated on the deck's geometry); each
# pad brick is split p × p × p on its own trilinear map, so volume and mass are kept. The
# nodal contact forces are moved to the refined friction face as a pressure (force over
# tributary area, interpolated, integrated back) and rescaled so that the total force and
# the total $K_c$ are exact; supports and abutments are spread the same way (total $K_s$
# kept).
#
# **Baseline.** The settled readings of the {doc}`readings` page (the defaults of
# `coupled_model`), with two choices the refinement forces on every level, so that only the
# mesh changes between levels: the *full* finite-element model (a Guyan reduction on a
# refined mesh would be a second approximation whose master set grows with the mesh) and
# interface pairs that couple each friction-face node to the disc point beneath it
# (bilinear interpolation on the disc shell; the deck's node-to-node pairs exist only on the
# unrefined pads). The first table below shows what these two choices do on the thesis's own
# mesh. μ = 0.4 and the $K_c$ ladder of Table 7.1 (50–600 MN/m) throughout.
#
# **One name per family.** A family keeps the letter it has in Chapter 7: the families
# start on the as-run model with the Chapter 7 letters and are followed model by model — as
# run, full model with the deck pairs, full model with disc points beneath (level 0), then
# each refined level — by dominant disc order and nearest frequency, one-to-one, with a
# decision margin: where two readings of the same numbers are within the margin the link is
# not made and the family is marked *ambiguous*. A family met first on a later model is
# named by its frequency there.
#
# **Verdict per family**, between the two finest levels: *converged* (frequency within 1 %
# and largest σ/2π within 10 %), *drifting* (still changing), *artefact* (vanishes on a
# finer mesh or changes its circumferential order), *ambiguous* (its following, or one of its
# episodes, was cut at a near-tie), *not on the full model* (a Chapter 7 family of the
# as-run model that the full model the ladder starts from does not have).

# %% tags=["parameters"]
# Refinement ladder (disc_refine, pad_refine), coarse to fine, and whether to add the pad
# step (pads split 2 x 2 x 2 on the finest disc, about 24 000 DOF).
LEVELS = ((1, 1), (2, 1), (4, 1))
WITH_PADS = True

# %% tags=["remove-cell"]
import time

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from IPython.display import HTML, Markdown, display

from squeal.chapters.beyond import convergence as cv
from squeal.chapters.style import LETTER_STYLE, UNLABELLED_CYCLE, UNLETTERED_MARKERS, letter_style, use_book_style
from squeal.chapters.page import header_words

use_book_style()
T0 = time.perf_counter()


def html(df, **kw):
    """A DataFrame as an HTML table without its index, missing values as a dash, scrolling sideways when wide."""
    df = df.rename(columns=header_words)  # no snake_case header ("rests_on" -> "rests on")
    return HTML('<div class="sq-table-wrap">' + df.to_html(index=False, na_rep="\u2014", **kw) + "</div>")


# %% [markdown]
# ## The pairing rule on the thesis's mesh
#
# Three models on the unrefined mesh: as run (Guyan superelements, deck pairs — the primary
# model of Chapter 7), the full model with the deck pairs, and the full model with the
# disc point beneath each pad node (level 0 of this study). The significant unstable
# episodes of the Table 7.1 sweep, with the family each belongs to (followed from the as-run
# model) and, for reference, the letter each model's own matching would give:

# %% tags=["nbval-check-output", "hide-input"]
base = cv.baseline_families(24.0)
html(base[["model", "family", "letter", "f_at_max_hz", "kc_first_mn", "kc_last_mn", "max_sigma_ansys", "order"]]
     .rename(columns={"letter": "own matching", "f_at_max_hz": "f at max σ (Hz)",
                      "kc_first_mn": "Kc from (MN/m)", "kc_last_mn": "Kc to (MN/m)",
                      "max_sigma_ansys": "max σ/2π (1/s)", "order": "disc order"}).round(1))

# %% [markdown]
# ## Table 7.1 families against refinement ($K_s$ = 24 MN/m)

# %% tags=["nbval-check-output", "hide-input"]
table, per_level = cv.convergence_table(24.0, levels=LEVELS, with_pads=WITH_PADS)
levels = table.attrs["levels"]
dofs = per_level.groupby(["disc_refine", "pad_refine"])["n_dof"].first()
heads = [f"L{k}: disc ×{q}, pads ×{p} ({dofs[(q, p)]} DOF)" for k, (q, p) in enumerate(levels)]


def cell(f, re):
    """One level of one family: frequency and largest growth rate, or a dash if stable."""
    return "—" if not np.isfinite(f) else f"{f:.0f} Hz, {re:.1f} 1/s"


fam = pd.DataFrame({"family": table["family"]})
for k, head in enumerate(heads):
    fam[head] = [cell(f, r) for f, r in zip(table[f"f_L{k}_hz"], table[f"re_L{k}"])]
fam["Δf last (%)"] = (100 * table["df_last"]).round(2)
fam["Δσ last (%)"] = (100 * table["dre_last"]).round(1)
fam["rate (f)"] = table["rate_f"].round(2)
fam["verdict"] = table["verdict"]
html(fam)

# %% tags=["hide-input"] mystnb={"figure": {"caption": "Fig B.3 (ours, no thesis counterpart). Frequency (left) and largest growth rate (right) of each unstable family against the refinement level; a missing point: the family has no unstable episode at that level. Thesis letters in the book's colour and marker of each letter, on both panels; the other families in colours no letter has.", "name": "fig-convergence-families"}}
fig, (a1, a2) = plt.subplots(1, 2, figsize=(8.4, 4.8), constrained_layout=True)
x = np.arange(len(levels))
n_plain = 0
for i, r in table.iterrows():
    f = np.array([r[f"f_L{k}_hz"] for k in x], float) / 1e3
    re = np.array([r[f"re_L{k}"] for k in x], float)
    lettered = str(r["family"]).split("/")[0] in LETTER_STYLE
    if lettered:                                     # the book's colour and marker of each thesis letter
        colour, marker = letter_style(r["family"])
    else:                                            # other families: colours no letter has
        colour, marker = UNLABELLED_CYCLE[n_plain % len(UNLABELLED_CYCLE)], UNLETTERED_MARKERS[n_plain % len(UNLETTERED_MARKERS)]
        n_plain += 1
    a1.plot(x, f, "-", marker=marker, color=colour, label=f"{r['family']} ({r['verdict']})")
    a2.plot(x, re, "-", marker=marker, color=colour)
    last = np.flatnonzero(np.isfinite(re))
    if lettered and last.size:                        # the letter on the growth-rate panel too
        a2.annotate(r["family"], (x[last[-1]], re[last[-1]]), xytext=(4, 0), textcoords="offset points",
                    color=colour, fontsize=9, fontweight="bold", va="center")
a1.set_ylabel("frequency at max σ (kHz)")
a2.set_ylabel("max σ/2π (1/s)")
for a in (a1, a2):
    a.set_xticks(x, [f"disc ×{q}\npads ×{p}" for q, p in levels])
    a.set_xlabel("refinement level")
fig.legend(*a1.get_legend_handles_labels(), loc="outside lower center", ncol=3, fontsize=9, frameon=False)
plt.show()

# %% [markdown]
# ## The §7.3.2 trend against refinement
#
# The thesis found that a stiffer support (240 MN/m against 24) lowers the instability
# (§7.3.2, §9.1 (v)). Chapter 7 states the claim once for the book: the as-run model
# (reduced, the deck's node-to-node pairs) contradicts it, the three other combinations of
# model form and pairing rule leave the difference within the 25 % real-part tolerance (no
# evidence either way), and node 838 at its printed 60° gives the thesis's trend. The
# study baseline here pairs each pad node
# with the disc point beneath it. The largest σ/2π over the $K_c$ sweep at each support
# stiffness and level, and the trend judged against the same tolerance:

# %% tags=["nbval-check-output", "hide-input"]
support = cv.support_study(levels=LEVELS, with_pads=WITH_PADS)
html(pd.DataFrame({
    "level": [f"disc ×{q}, pads ×{p}" for q, p in zip(support.disc_refine, support.pad_refine)],
    **{f"max σ/2π at Ks {ks} MN/m (1/s)": support[f"re_max_ks{ks}"].round(1) for ks in ("2.4", "24", "240")},
    **{f"episodes at Ks {ks}": support[f"n_significant_ks{ks}"] for ks in ("2.4", "24", "240")},
    "stiffer support": support["support_trend"]}))

# %% tags=["nbval-check-output", "remove-input"]
display(Markdown(cv.support_statements(support)))

# %% [markdown]
# ## What rests on physics and what on the mesh
#
# Each Chapter 7 family (by its Chapter 7 letter), and the §7.3.2 trend, with what the
# refinement says about it:

# %% tags=["nbval-check-output", "remove-input"]
dep = cv.mesh_dependence(table, support)
display(Markdown(
    cv.rests_on_sentence(dep) + " "
    + ("The two finest levels differ in the pad mesh (every pad brick split 2 × 2 × 2), so a "
       "family that is not converged here is sensitive to the pad discretisation."
       if WITH_PADS else "The pad mesh is not refined in this run (`WITH_PADS = False`).")))
display(html(dep))

# %% [markdown]
# ## Verification
#
# The refinement itself is checked in `tests/thesis/test_refine.py`: refinement level 1 is
# bit-identical to the unrefined model; the total $K_c$, the total contact force, the total
# $K_s$ and the abutment stiffness per ear are preserved at every level; disc and pad masses
# are preserved; refined components keep six rigid-body modes; and a disc built from
# geometry converges at second order to the clamped annular plate. The verdict rule and the
# family tracking are tested on synthetic ladders in `tests/chapters/beyond/test_convergence.py`.

# %% tags=["remove-cell"]
print(f"page computed in {time.perf_counter() - T0:.0f} s")
