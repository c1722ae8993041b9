"""§4.4: the pad's modes (full, Guyan on the deck's or other master sets) and their pairing with the thesis's labels.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from squeal.chapters.caching import cached_copy
from squeal.chapters.ch4.models import thesis_pad
from squeal.chapters.ch4.rows import BAND_HZ, base_label, published_group
from squeal.io import deck
from squeal.thesis.components import (
    PadModel,
)

__all__ = ["thesis_pad_list", "pad_modes", "pair_modes", "pad_pairing", "master_sets",
           "clear_caches"]


# --------------------------------------------------------------------------- pad
def thesis_pad_list(group: str) -> pd.DataFrame:
    g = published_group(group)
    g = g[g["label"].notna() & (g["unit"] == "Hz")]
    if group == "pad_exp":
        g = g.drop(index="pad_exp_t2b_text")
    return g[["label", "value", "provenance"]].rename(columns={"value": "freq_hz"})


@cached_copy(maxsize=8)
def pad_modes(kind: str = "full", masters: str = "deck") -> pd.DataFrame:
    """Modes of the inboard pad in 1-14 kHz with their labels and label features.

    ``kind`` 'full' (sparse solution of all 789 DOFs) or 'guyan' (reduced onto
    ``masters``: 'deck' = the SUBPAD1 masters, see :func:`pad_master_variants`).
    """
    p = thesis_pad()
    if kind == "full":
        return p.mode_features(*BAND_HZ)
    if kind != "guyan":
        raise ValueError(f"kind must be 'full' or 'guyan', got {kind!r}")
    return p.mode_features(modes=p.guyan_modes(master_sets(p)[masters], *BAND_HZ))


def pair_modes(thesis_labels, ours_labels) -> list[tuple[int, int]]:
    """Pairs (thesis index, ours index) by the rule of the module docstring.

    Both lists are in frequency order.  (i) a label occurring exactly once in
    each list pairs directly; (ii) the remaining modes pair in frequency
    order, as far as both lists reach.
    """
    tl = [base_label(x) for x in thesis_labels]
    ol = list(ours_labels)
    pairs = []
    for lab in dict.fromkeys(tl):
        if tl.count(lab) == 1 and ol.count(lab) == 1:
            pairs.append((tl.index(lab), ol.index(lab)))
    rest_t = [i for i in range(len(tl)) if i not in {a for a, _ in pairs}]
    rest_o = [j for j in range(len(ol)) if j not in {b for _, b in pairs}]
    pairs += list(zip(rest_t, rest_o))
    return sorted(pairs)


@cached_copy(maxsize=1)
def pad_pairing() -> pd.DataFrame:
    """Thesis FE modes (§4.4.2) with their experimental (Table 4.3) and our full / Guyan partners."""
    th = thesis_pad_list("pad_fe").reset_index(drop=True)
    ex = thesis_pad_list("pad_exp").reset_index(drop=True)
    out = th.rename(columns={"label": "thesis_label", "freq_hz": "thesis_hz"})
    out["exp_label"] = None
    out["exp_hz"] = np.nan
    for i, lab in enumerate(out["thesis_label"]):
        hit = ex.index[ex["label"] == lab]
        if hit.size:
            out.loc[i, "exp_label"] = lab
            out.loc[i, "exp_hz"] = ex.loc[hit[0], "freq_hz"]
    for kind in ("full", "guyan"):
        m = pad_modes(kind)
        out[f"{kind}_label"] = None
        out[f"{kind}_hz"] = np.nan
        for i, j in pair_modes(out["thesis_label"].tolist(), m["label"].tolist()):
            out.loc[i, f"{kind}_label"] = m.loc[j, "label"]
            out.loc[i, f"{kind}_hz"] = m.loc[j, "freq_hz"]
    out["guyan_shift_pct"] = 100 * (out["guyan_hz"] / out["full_hz"] - 1)
    return out.drop(columns="provenance")


def master_sets(p: PadModel) -> dict:
    deckm = p.master_dofs()
    uz = [(n, d) for n, d in deckm if d == "uz"]
    face = set(deck.friction_face_nodes(p.side).tolist())
    no_face_uy = [(n if d != "uy" else np.array([x for x in n if x not in face]), d) for n, d in deckm]
    return {"deck": deckm, "UZ + abutment UX/UY (§4.7)": no_face_uy, "UZ only": uz}


def clear_caches() -> None:
    """Empty this module's caches (the next call recomputes)."""
    for f in (pad_modes, pad_pairing):
        f.cache_clear()
