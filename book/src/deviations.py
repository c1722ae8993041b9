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

# %% tags=["remove-cell"]
from IPython.display import HTML
from squeal import declared_deviations
from squeal.chapters import deviations as dv

dev = declared_deviations()

# %% [markdown]
# ## Chapter 4: modal analysis of disc and pad

# %% tags=["remove-input"]
HTML(dv.chapter_html(4, dev))

# %% [markdown]
# ## Chapter 5: contact pressure analysis of the pad

# %% tags=["remove-input"]
HTML(dv.chapter_html(5, dev))

# %% [markdown]
# ## Chapter 6: contact stiffness

# %% tags=["remove-input"]
HTML(dv.chapter_html(6, dev))

# %% [markdown]
# ## Chapter 7: coupled stability analysis

# %% tags=["remove-input"]
HTML(dv.chapter_html(7, dev))

# %% [markdown]
# ## Chapter 8: parametric studies

# %% tags=["remove-input"]
HTML(dv.chapter_html(8, dev))

# %% [markdown]
# ## The ids by chapter
#
# The ids by chapter (checked by the test suite, so a deviation cannot disappear unnoticed):

# %% tags=["nbval-check-output"]
for chapter, ids in dev.groupby("chapter")["id"]:
    print(f"Ch {chapter}: {len(ids)} -- " + ", ".join(sorted(ids)))
