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
# # Readings of the thesis and what each one changes
#
# The thesis's text and its Appendix II decks do not fix every detail of the model that
# produced its Chapter 7 and 8 results. Where they leave a choice, this book makes one
# *reading* the primary model and keeps the alternative as a labelled variant. The readings
# are decided on the thesis's own evidence (its text, the geometry and commands of its decks)
# before their effect is looked at; the one decided after seeing its effect says so.
#
# This page first lists the readings and the evidence behind each, then changes **one
# reading at a time** from the primary model and shows what moves: the Table 7.1 families
# A–F found at $K_s$ = 24 MN/m and their $K_c$ ranges, the §7.3.2 families at $K_s$ = 2.4
# and 240 MN/m (with the thesis's modes B and G, which decide two of the chapter's verdicts),
# the smallest critical friction coefficient of §8.3 and the 6D splits of Table 8.4. The
# study shows how much each reading matters; it does not choose between them.

# %% tags=["remove-cell"]
from concurrent.futures import ProcessPoolExecutor

import pandas as pd
from IPython.display import HTML, Markdown, display

from squeal.chapters import readings as rd
from squeal.chapters.page import frame

pd.set_option("display.max_colwidth", None)

# %% [markdown]
# ## 1 The readings and their evidence

# %% tags=["remove-input"]
tab = pd.DataFrame([{"reading": r.key, "what": r.label, "primary": r.primary_text,
                     "variant": r.variant_text, "evidence": r.evidence, "decided": r.decided}
                    for r in rd.READINGS])
frame(tab)

# %% [markdown]
# ### Node 838: a copying slip
#
# The pad outline is mirror-symmetric about its centreline at $\theta$ = 30° to within a few
# tenths of a millimetre: nearly every back-face node on the trailing side is the image
# $\theta \to 60° - \theta$ of a leading-side node at the same radius. The check below pairs
# every back-face node of the deck with its mirror partner and lists the ones without a
# partner, as printed. Node 838 is off by 3°, far more than the other three, and its
# printed 60° is the angle of node 848 on the line above it in the deck: the mark of a
# copied value. The primary model therefore puts 838 (and every copy of it through the
# thickness, on both pads) at 57°, the mirror image of node 16; the printed value is the
# variant. The other three offsets have no such signature and stay as printed.

# %% tags=["nbval-check-output"]
for reading in ("literal", "primary", "mirror"):
    un = rd.unpaired_back_face_nodes("inboard", node_reading=reading)
    print(f"{reading:8s}: " + ("none" if un.empty else ", ".join(
        f"{int(n)} ({r.dtheta_deg:+.2f} deg)" if abs(r.dtheta_deg) > 1e-9 else f"{int(n)} ({1e3 * r.dr_m:+.2f} mm)"
        for n, r in un.iterrows())))

# %% [markdown]
# ## 2 One reading at a time
#
# Each row is the primary model with only the named reading changed (the disc-membrane
# reading exists only in the full model, so its comparison is made on the full model: the
# `context` row). All sweeps are those of the chapters: $K_c$ = 50–600 MN/m in the thesis's
# 50 MN/m steps, $\mu$ = 0–0.7 in steps of 0.025 at $K_c$ = 300 MN/m with exact onsets. A
# family letter is listed when one of our significant unstable modes matches it by the
# Chapter 7 rule. Real parts do not enter; $K_c$ in MN/m, splits in Hz. A non-empty `error`
# column would name a variant whose sweeps failed (none did).

# %% tags=["hide-input"]
with ProcessPoolExecutor(2) as pool:
    study = rd.readings_study(executor=pool)

# %% tags=["hide-input"]
view = study.rename(columns={"families_ks24": "Ks 24: families", "n_significant_ks24": "Ks 24: significant",
                             "families_ks2.4": "Ks 2.4: families", "families_ks240": "Ks 240: families",
                             "mu_crit_min_kc300": "min critical mu (300 MN/m)",
                             "split_6d_4slots_hz": "6D split, 4 slots", "split_6d_6slots_hz": "6D split, 6 slots",
                             "split_6d_12slots_hz": "6D split, 12 slots"})
view.columns = [c.replace("_kc_mn", ": Kc range") for c in view.columns]
first = ["reading", "role", "Ks 24: families", "Ks 24: significant"] + [f"{x}: Kc range" for x in "ABCDEF"]
second = ["reading", "role", "Ks 2.4: families", "Ks 240: families", "min critical mu (300 MN/m)",
          "6D split, 4 slots", "6D split, 6 slots", "6D split, 12 slots"] + (["error"] if study["error"].any() else [])
third = ["reading", "role", "max σ/2π, Ks 2.4", "max σ/2π, Ks 24", "max σ/2π, Ks 240", "stiffer support"]
view = view.rename(columns={"re_max_ks2.4": "max σ/2π, Ks 2.4", "re_max_ks24": "max σ/2π, Ks 24",
                            "re_max_ks240": "max σ/2π, Ks 240", "support_trend": "stiffer support"})
HTML(frame(view[first], index=False, caption="Table 7.1 families at Ks = 24 MN/m (Kc in MN/m)").html()
     + frame(view[second], index=False, caption="Sec 7.3.2 families, Sec 8.3 critical μ, Table 8.4 6D splits (Hz)").html()
     + frame(view[third], index=False, caption="Sec 9.1 (v): the largest growth rate (1/s) at each support stiffness, and the "
             "trend from 24 to 240 MN/m judged against the 25 % real-part tolerance").html())

# %% tags=["remove-cell", "nbval-check-output"]
cols = ["reading", "role", "families_ks24", "n_significant_ks24", "A_kc_mn", "B_kc_mn", "C_kc_mn",
        "D_kc_mn", "E_kc_mn", "F_kc_mn", "families_ks2.4", "families_ks240", "mu_crit_min_kc300",
        "split_6d_4slots_hz", "split_6d_6slots_hz", "split_6d_12slots_hz", "re_max_ks2.4", "re_max_ks24",
        "re_max_ks240", "support_trend", "error"]
print(study[cols].to_string(index=False))

# %% [markdown]
# How to read it. The thesis finds A–F at 24 MN/m, A, C and F at 2.4 MN/m, G and F at
# 240 MN/m, a smallest critical $\mu$ of 0.35, and 6D splits of 197, 283 and 536 Hz for 4, 6
# and 12 slots. A reading matters to a verdict when changing it alone moves a letter in or
# out of those columns or moves a number across its tolerance.

# %% [markdown]
# ## 3 What the study shows
#
# * **Node 838 matters most.** With its printed 60° the model finds the thesis's two
#   6-diametral modes D and E (at 350 and 500 MN/m) but loses B, keeps C unstable to the end
#   of the sweep, and its smallest critical μ falls from 0.38 to 0.13. The primary reading
#   (57°) was settled on the deck's geometry before this was seen; the verdicts of Chapters 7
#   and 8 on D, E and the critical μ therefore rest on one coordinate of the deck.
# * **The support reading is second.** Springs of $K_s/20$ each (outboard $1.5K_s$) bring D
#   back, lose B and lower the critical μ to 0.24.
# * **The friction direction** changes the families too (D and E found, F lost, μ 0.26): the
#   deck's literal global-Y direction stays primary.
# * **The reduction, the abutment nodes, the disc's membrane DOFs and the three small mirror
#   offsets** change no family: limits move by at most one grid step and the critical μ by
#   less than 0.1 (the full model: 0.30).
# * **The slot extent** changes only the slotted-disc splits: slotting only the rings under
#   the pad face brings them from 291 / 411 / 790 Hz to 201 / 288 / 524 Hz, within 3 % of the
#   thesis's 197 / 283 / 536 Hz. That variant was examined after the primary splits were
#   seen to be too large, so it is labelled so and is not evidence for the reading.
# * **The pairing rule** (each pad node coupled to the disc point beneath it instead of the
#   deck's node-to-node pairs) brings D back and lowers the critical μ to 0.19.
# * **§9.1 (v), a stiffer support lowers the growth rate**, depends on the readings; the
#   sentence under this list is computed from the study's growth-rate columns.
# * **What no single reading gives back** is mode G at 240 MN/m: none of the variants finds
#   it.

# %% tags=["nbval-check-output", "remove-input"]
display(Markdown(rd.support_claim_text(study)))
