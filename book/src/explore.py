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
# # Explore: the stability analysis, live
#
# Mode coupling is easiest to understand by watching it happen: raise the contact stiffness
# $K_c$ or the friction coefficient μ and two modes of the pad–disc system move towards each
# other in frequency, merge, and split into a pair whose real parts leave zero with opposite
# signs — one of them grows, the brake squeals. This page shows the root loci of Chapter 7
# ($K_c$) and Chapter 8 (μ) as figures to hover, zoom and filter, and, run in JupyterLab,
# a live explorer that answers each slider with a new complex eigenvalue solution of the
# thesis's model.
#
# **In JupyterLab** (`make lab`, open `explore.ipynb`, *Run → Run All Cells*) the last cell
# shows the live explorer: sliders for μ, $K_c$, $K_s$ and the friction-material modulus,
# choices of the contact distribution, the model form (as run, or the full FE model) and the
# direction of the friction force. A change of $K_c$ or μ is one projected eigen-solve of the
# as-run model (269 basis vectors); a change of the structure rebuilds the model and its
# basis (about half a minute; the status line says so). From any notebook:
#
# ```python
# from squeal.chapters.explore import explore
# explore()
# ```

# %% tags=["remove-cell"]
from IPython.display import display

from squeal.chapters.explore import loci

# %% [markdown]
# ## Chapter 7: the root locus over the contact stiffness
#
# The as-run model at $K_s$ = 24 MN/m and μ = 0.4, $K_c$ from 50 to 600 MN/m in steps of
# 10 MN/m, every mode of the thesis's 2–11 kHz band. Each unstable episode (one unstable mode
# followed from grid point to grid point by its shape) is drawn thick, the tracked branch it
# lies on thin; the families carry the thesis's letters where the book's one labelling rule
# gives them (the same letters as the Chapter 7 tables), otherwise a number. Click a family in
# the legend to hide it, double-click to show it alone; drag to zoom, double-click the plot to
# reset.

# %% tags=["remove-input", "strip-stored-output"] mystnb={"figure": {"caption": "Fig B.4 (ours, interactive). Root locus of the as-run model over $K_c$ (50\u2013600 MN/m, 10 MN/m steps; $K_s$ = 24 MN/m, \u03bc = 0.4): frequency (top) and real part \u03c3/2\u03c0 (bottom) of every unstable episode (thick) and its tracked branch (thin), in the book's colour of each thesis letter.", "name": "fig-explore-locus-ch7"}}
fig7, sw7, letters7 = loci.ch7_locus_figure(24.0)
display(loci.BookFigure(fig7, first=True, div_id="sq-locus-ch7"))

# %% tags=["remove-input", "nbval-check-output"]
print(loci.locus_summary(sw7, letters7))

# %% [markdown]
# ## Chapter 8: the root locus over the friction coefficient
#
# §8.3 holds $K_c$ at 300 MN/m and raises μ from 0 to 0.7 (here in steps of 0.025). Below
# about μ = 0.35 every mode is stable; the modes that then couple carry the thesis's §8.3
# letters A–C where the Chapter 8 tables match them (the same labelling rule, each episode
# compared at its exact onset with the thesis's coalescence frequency and critical μ),
# otherwise a number in the order in which they become unstable.

# %% tags=["remove-input", "strip-stored-output"] mystnb={"figure": {"caption": "Fig B.5 (ours, interactive). Root locus of the as-run model over \u03bc (0\u20130.7, steps of 0.025) at $K_c$ = 300 MN/m (\u00a78.3): frequency (top) and real part \u03c3/2\u03c0 (bottom), the \u00a78.3 letters A\u2013C where the Chapter 8 tables match them.", "name": "fig-explore-locus-ch8"}}
fig8, sw8, letters8 = loci.ch8_locus_figure(300.0)
display(loci.BookFigure(fig8, first=False, div_id="sq-locus-ch8"))

# %% tags=["remove-input", "nbval-check-output"]
print(loci.locus_summary(sw8, letters8))

# %% [markdown]
# ## The live explorer
#
# Runs only with a kernel (in the HTML book this section shows no figure). Left: the
# s-plane at the current point — real part σ/2π against frequency, unstable modes as
# diamonds, the selected mode ringed, thesis letters where the labelling rule gives them (on
# the thesis's model: over $K_c$ the Chapter 7 letters at μ = 0.4 and a $K_c$ of its
# 50 MN/m grid, over μ the §8.3 letters at $K_c$ = 300 MN/m and a μ of the 0.05 grid).
# Right: the root locus over $K_c$ or μ through the current point (dashed line). Below: the
# selected mode's shape — equal-displacement contours of the disc and the two pads' back
# faces, as in the Chapter 7 figures — and how its kinetic energy is shared between disc and
# pads.

# %% tags=["strip-stored-output"]
from squeal.chapters.explore import explore

explore()
