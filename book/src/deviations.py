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
# # Declared deviations
#
# Every intentional departure of this replication from the thesis is listed here, in one
# place, with the reason and (where measured) its effect. The table is read from
# `data/declared_deviations.csv`; chapter pages refer to its ids.

# %% tags=["remove-input"]
import pandas as pd
from IPython.display import HTML
from squeal import declared_deviations

pd.set_option("display.max_colwidth", None)
dev = declared_deviations()
HTML(dev.to_html(index=False, na_rep="\u2014"))

# %% [markdown]
# The ids by chapter (checked by the test suite, so a deviation cannot disappear unnoticed):

# %% tags=["nbval-check-output"]
for chapter, ids in dev.groupby("chapter")["id"]:
    print(f"Ch {chapter}: {len(ids)} -- " + ", ".join(sorted(ids)))
