# ---
# jupyter:
#   jupytext:
#     formats: ipynb,src//py:percent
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
# # The thesis's conclusions, tested
#
# Chapter 9 of the thesis {cite}`thesis1995` numbers sixteen conclusions, (i)–(xvi), and
# prints the number (ii) twice, so it draws seventeen conclusions in all; its abstract states
# a few more in its own words. Here each of them — split into its separate claims where one
# conclusion makes several — is paraphrased in one row, with the section of this book that
# tests it and a verdict. The verdict is not written by hand. Each claim names rows of the
# chapter comparison tables in two roles: *core* rows test the claim as stated (a trend by a
# trend row, an ordering by an ordering row, a change in a count by a derived row comparing
# two counts), *detail* rows are the magnitudes around it. The verdict follows from the core
# rows alone (`squeal.chapters.conclusions.verdict`):
#
# - **holds** — every core row is *reproduced*;
# - **holds approximately** — every core row is *reproduced* or *close*;
# - **partly** — some are, some *differ*;
# - **does not hold** — none is;
# - **not tested** — no table row tests the claim (a premise of the method, shown on the
#   {doc}`method` page rather than measured).
#
# **Mesh.** Where a core row that supports the verdict is about one of the Table 7.1
# families at the Chapter 7 baseline, the verdict line carries that family's mesh verdict
# from the {doc}`convergence` page: *coarse mesh only* if any such family is an artefact of
# the coarse mesh, *not settled by refinement* if any is drifting or ambiguous,
# *mesh-converged* if all converge. The verdict word itself stays that of the rows.
#
# Stand-in rows and rows the thesis does not give enough to recompute are left out; real
# parts count only in the thesis's most likely units ($\sigma/2\pi$). The selection of rows
# is code (`squeal.chapters.conclusions.CONCLUSIONS`), so it can be read and argued with; a
# changed result changes the verdict (the tests check that), and the Chapter 8 page prints
# the same verdict lines from the same function. Why each differing row differs is on the
# {doc}`scorecard` page.

# %% tags=["remove-cell"]
from concurrent.futures import ProcessPoolExecutor

import pandas as pd
from IPython.display import HTML, Markdown, display

from squeal.chapters.ch7 import tables as ch7_tables
from squeal.chapters.conclusions import conclusions, default_mesh
from squeal.chapters.scorecard import chapter_tables

with ProcessPoolExecutor(max_workers=2) as ex:
    mesh_future = ex.submit(default_mesh)
    tables = {ch: chapter_tables(ch, executor=ex) for ch in (4, 5, 6, 7, 8)}
    mesh = mesh_future.result()
verdicts = conclusions(tables, mesh=mesh)

# %% tags=["remove-input"]
COLOURS = {"holds": "#1b7837", "holds approximately": "#5aae61", "partly": "#b35806",
           "does not hold": "#b2182b", "not tested": "#555555"}


def _label(r):
    out = (f'<span style="color:#fff;background:{COLOURS[r.verdict]};padding:0.1em 0.45em;'
           f'border-radius:0.3em;white-space:nowrap">{r.verdict}</span>')
    if r.mesh:
        out += f"<br><small>{r.mesh}: {r.rests_on}</small>"
    return out


def _evidence(r):
    link = f'<a href="{r.page}.html#{r.anchor}">{r.page.split("_")[0]}: {r.section}</a>'
    if r.core == 0:
        return link
    text = (f"{link}<br><small>core {r.core}: {r.core_reproduced} reproduced, {r.core_close} close, "
            f"{r.core_differs} differ; detail {r.detail}: {r.detail_differs} differ</small>")
    if r.differing_core:
        text += "<br><small>differing core rows: " + "; ".join(r.differing_core) + "</small>"
    return text


cells = pd.DataFrame({"thesis": verdicts["ref"], "claim (paraphrased)": verdicts["claim"],
                      "evidence in this book": [_evidence(r) for r in verdicts.itertuples()],
                      "verdict": [_label(r) for r in verdicts.itertuples()]})
HTML(cells.to_html(index=False, escape=False, classes="squeal-conclusions")
     .replace("<table", '<table style="table-layout:auto;width:100%"', 1))

# %% [markdown]
# The same verdicts as text, one line per claim (this is what the tests compare when the
# notebook is re-run, and what the Chapter 8 page prints for its claims):

# %% tags=["nbval-check-output", "remove-input"]
for line in verdicts["line"]:
    print(line)
print()
print(verdicts["verdict"].value_counts().reindex(["holds", "holds approximately", "partly", "does not hold",
                                                 "not tested"], fill_value=0).to_string())

# %% [markdown]
# §9.1 (v) is stated once for the book, in the same words on Chapter 7, the {doc}`convergence`
# page and here (the largest growth rate at K_s = 24 and 240 MN/m, a difference within the
# real-part tolerance counting as no trend):

# %% tags=["nbval-check-output", "remove-input"]
display(Markdown("**§9.1 (v).** " + ch7_tables.support_sentence()))

# %% [markdown]
# Reading the verdicts. A *partly* means that the claim's core rows split: the linked
# section says which part holds, and the differing core rows are listed beside the claim.
# Detail rows — the printed magnitudes behind a trend — do not decide a verdict, so a claim
# can hold while most of its numbers differ (the ordering of §9.1 (x), for example); the
# chapter pages give the reason for every row, the {doc}`scorecard` page the cause of every
# difference, and {doc}`readings` how much of this depends on readings of the thesis that are
# open. A mesh mark says that the support of a verdict comes from a family the
# {doc}`convergence` page does not find converged.
