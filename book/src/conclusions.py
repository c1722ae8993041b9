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
# Chapter 9 of the thesis {cite}`thesis1995` lists sixteen conclusions, and its abstract
# states a few more in its own words. Here each of them — split into its separate claims
# where one conclusion makes several — is paraphrased in one row, with the section of this
# book that tests it and a verdict. The verdict is not written by hand: each claim names
# the rows of the chapter comparison tables that bear on it, and
# `squeal.chapters.conclusions.verdict` turns their statuses into
#
# - **holds** — every evidence row is *reproduced* or *close*;
# - **partly** — some are, some *differ*;
# - **does not hold** — none is;
# - **not tested** — no table row tests the claim (a premise of the method, shown on the
#   {doc}`method` page rather than measured).
#
# Stand-in rows and rows the thesis does not give enough to recompute are left out; real
# parts count only in the thesis's most likely units ($\sigma/2\pi$). The selection of rows
# is code (`squeal.chapters.conclusions.CONCLUSIONS`), so it can be read and argued with; a
# changed result changes the verdict (the tests check that). Where a verdict is *partly*,
# the linked section says which part holds.

# %% tags=["remove-cell"]
import pandas as pd
from IPython.display import HTML

from squeal.chapters.conclusions import conclusions

verdicts = conclusions()

# %% tags=["remove-input"]
COLOURS = {"holds": "#1b7837", "partly": "#b35806", "does not hold": "#b2182b",
           "not tested": "#555555"}


def _label(v):
    return (f'<span style="color:#fff;background:{COLOURS[v]};padding:0.1em 0.45em;'
            f'border-radius:0.3em;white-space:nowrap">{v}</span>')


def _evidence(r):
    link = f'<a href="{r.page}.html#{r.anchor}">{r.page.split("_")[0]}: {r.section}</a>'
    if r.rows == 0:
        return link
    return (f"{link}<br><small>{r.rows} rows: {r.reproduced} reproduced, {r.close} close, "
            f"{r.differs} differ</small>")


cells = pd.DataFrame({"thesis": verdicts["ref"], "claim (paraphrased)": verdicts["claim"],
                      "evidence in this book": [_evidence(r) for r in verdicts.itertuples()],
                      "verdict": [_label(v) for v in verdicts["verdict"]]})
HTML(cells.to_html(index=False, escape=False, classes="squeal-conclusions")
     .replace("<table", '<table style="table-layout:auto;width:100%"', 1))

# %% [markdown]
# The same verdicts as text (this is what the tests compare when the notebook is re-run):

# %% tags=["nbval-check-output", "remove-input"]
for r in verdicts.itertuples():
    print(f"{r.ref:<28} {r.verdict:<14} ({r.reproduced} reproduced, {r.close} close, "
          f"{r.differs} differ)")
print()
print(verdicts["verdict"].value_counts().reindex(["holds", "partly", "does not hold", "not tested"],
                                                 fill_value=0).to_string())

# %% [markdown]
# Reading the verdicts. The claims that hold in full are mostly about the pad in contact
# (Chapter 5: proportionality to pressure, the leading-edge bias under friction, the softer
# material) and the pad's rigidity (Chapter 8). Two do not hold: the abutment arrangement
# changes the contact forces by more than the thesis's 4 %, and a stiffer support does not
# lower the largest growth rate in our model. Most verdicts are *partly*, for one of two
# reasons: the stated trend holds while the printed numbers behind it differ (the order
# uniform > leading > trailing of §9.1 x, for example, against its real parts), or the claim
# is made for every mode and the thesis's modes D, E and G have no counterpart in our model
# (Chapter 7), so it fails for those and holds for the others. The chapter pages give the
# reason for every row, and {doc}`readings` shows how much of this depends on readings of
# the thesis that are open.
