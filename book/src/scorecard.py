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
# # Replication scorecard
#
# How many of the thesis's published numbers each chapter page reproduces. The counts are
# computed from the same comparison tables the chapter pages print (and the tests assert);
# the README's results summary is this table. A status means:
#
# - **reproduced**: our value is within the declared tolerance of the thesis value;
# - **close**: within the kind's close factor (three times the tolerance; for counts, diametral
#   orders and stated claims there is no "close": they agree or they differ);
# - **differs**: further away, or the thesis's mode has no counterpart among ours — each
#   chapter page gives the reason;
# - **not reproducible**: the thesis does not give what is needed to recompute the number.
#
# Rows that compare a thesis number with a *stand-in* (our nearest mode, where the thesis's
# mode has no counterpart) are shown on the chapter pages for information but are not
# counted. Tolerances come from one declared table, `data/tolerances.csv` (kind of quantity,
# tolerance, close factor and why), set before comparing and shared by every chapter; no row
# sets its own.

# %% tags=["remove-input"]
from IPython.display import HTML
from squeal.chapters.scorecard import scorecard

card = scorecard()
HTML(card.to_html(index=False, na_rep="\u2014", classes="sq-frame", border=0))

# %% tags=["remove-cell", "nbval-check-output"]
print(card.to_string(index=False))

# %% [markdown]
# Where the departures from the thesis are deliberate (a reading of an ambiguous deck line,
# a reconstructed elided part, an exact solver in place of the thesis's approximation), they
# are listed with their measured effect on the page {doc}`deviations`.

# %% [markdown]
# ## The declared tolerances
#
# Every comparison row names the kind of quantity it compares and takes its tolerance from
# this table (`data/tolerances.csv`); the tests check that each row's status follows from its
# values by these rules.

# %% tags=["remove-input"]
import pandas as pd
from IPython.display import HTML
from squeal import load_table

pd.set_option("display.max_colwidth", None)
HTML(load_table("tolerances").fillna("").to_html(index=False, na_rep="\u2014"))
