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

# %% tags=["remove-cell"]
from concurrent.futures import ProcessPoolExecutor

import pandas as pd
from IPython.display import HTML

from squeal.chapters.causes import cause_counts, cause_evidence, explain
from squeal.chapters.page import frame
from squeal.chapters.scorecard import chapter_tables, scorecard

ex = ProcessPoolExecutor(max_workers=2)
tables = {ch: chapter_tables(ch, executor=ex) for ch in (4, 5, 6, 7, 8)}
card = scorecard(tables)

# %% tags=["remove-cell"]
# The evidence of the causes (every reading's sweeps, the full model's studies, the mesh ladder).
evidence = cause_evidence(executor=ex)
ex.shutdown()
explained = explain(tables, evidence)
counts = cause_counts(explained)

# %% tags=["remove-input"]
frame(card, index=False)

# %% tags=["remove-cell", "nbval-check-output"]
print(card.to_string(index=False))

# %% [markdown]
# ## Why each difference differs
#
# Every *differs* row gets a cause from one declared list, tried in this order, with evidence
# the code computes (`squeal.chapters.causes`):
#
# - **reading** — an open reading of the thesis brings the row within its tolerance: a
#   variant of the {doc}`readings` page recomputed with that reading alone changed, or the
#   real-part convention (a real part compared as σ whose σ/2π twin is reproduced);
# - **mesh** — the row is about a Table 7.1 family that the {doc}`convergence` page finds an
#   artefact of the coarse mesh, drifting or ambiguous;
# - **model form** — the same row is within tolerance on the full finite element model;
# - **thesis inconsistent** — two statements of the thesis conflict (both cited) and ours
#   agrees with the other one, or our value is the other statement evaluated;
# - **unexplained** — none of these holds: the open questions of this replication.
#
# Differing rows per chapter and cause:

# %% tags=["remove-input"]
frame(counts)

# %% tags=["remove-cell", "nbval-check-output"]
print(counts.to_string())
print("mapping errors:", len(explained.attrs["mapping_errors"]))

# %% [markdown]
# Every differing row with its cause and the evidence (the first cause that holds; `causes`
# lists all that hold):

# %% tags=["remove-input"]
pd.set_option("display.max_colwidth", None)
show = explained.assign(thesis=explained["thesis"].map(lambda v: f"{v:.4g}"),
                        ours=explained["ours"].map(lambda v: "none" if v is None or v != v else f"{v:.4g}"))
HTML('<details><summary>The differing rows (click to open)</summary>'
     + frame(show[["chapter", "table", "quantity", "unit", "thesis", "ours", "cause", "evidence", "causes"]], index=False).html()
     + "</details>")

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
from squeal import load_table
from squeal.chapters.page import frame

frame(load_table("tolerances"), headers={"tol_kind": "relative / absolute", "tol": "tolerance",
                                         "close_factor": "close factor", "scale_by": "scaled by",
                                         "scale_op": "scaled how", "why": "why this tolerance"})
