"""§4.4: the pad's readings (peg elements, materials) and master-DOF sets as variants.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from squeal.chapters.caching import cached_copy
from squeal.chapters.ch4.models import thesis_pad
from squeal.chapters.ch4.pad import master_sets, pair_modes, thesis_pad_list
from squeal.chapters.ch4.rows import BAND_HZ
from squeal.fe.assembly import assemble
from squeal.io import deck
from squeal.thesis.components import (
    PadModel,
    pad_mesh,
)

__all__ = ["PEG", "pad_variants", "pad_master_variants", "clear_caches"]


def _peg_variant():
    """SUBPAD1 with the re-created backplate elements 315-318 as friction material (deck-peg-material)."""
    mesh = pad_mesh("inboard")
    mats = deck.pad_deck("inboard").materials
    b = mesh.blocks[0]
    sel = np.isin(b.ids, [315, 316, 317, 318])
    b.props["E"][sel] = float(mats.loc[3, "E_pa"])
    b.props["rho"][sel] = float(mats.loc[3, "rho_kg_m3"])
    asm = assemble(mesh)
    return PadModel("pad_inboard", mesh, asm, asm.constrain([]), side="inboard")


_PAD_VARIANTS = {
    "deck (207 GPa / 7725, 8 GPa / 2500, nu 0.3, 4.75 mm)": {},
    "text backplate 205 GPa, 7750 kg/m3": {"E_backplate_pa": 205e9, "rho_backplate": 7750.0},
    "text friction density 2250 kg/m3": {"rho_friction": 2250.0},
    "text materials (205 GPa / 7750 / 2250)": {"E_backplate_pa": 205e9, "rho_backplate": 7750.0,
                                               "rho_friction": 2250.0},
    "nu 0.25": {"nu": 0.25},
    "backplate 5 mm (text)": {"backplate_m": 0.005},
    "text materials + 5 mm backplate": {"E_backplate_pa": 205e9, "rho_backplate": 7750.0,
                                        "rho_friction": 2250.0, "backplate_m": 0.005},
    "peg elements 315-318 as friction material": "peg",
}

PEG = "peg elements 315-318 as friction material"


@cached_copy(maxsize=1, disk=True)
def pad_variants() -> pd.DataFrame:
    """Full-model pad frequencies of labelled variants, paired with the thesis FE by label (Hz)."""
    th = thesis_pad_list("pad_fe").reset_index(drop=True)
    out = {}
    for name, kw in _PAD_VARIANTS.items():
        p = _peg_variant() if kw == "peg" else thesis_pad(**kw)
        m = p.mode_features(*BAND_HZ)
        col = pd.Series(np.nan, index=th["label"])
        for i, j in pair_modes(th["label"].tolist(), m["label"].tolist()):
            col.iloc[i] = m.loc[j, "freq_hz"]
        out[name] = col.to_numpy()
    df = pd.DataFrame(out, index=th["label"]).T
    thv = th["freq_hz"].to_numpy()
    df["max_abs_dev_pct"] = (100 * (df[th["label"]].to_numpy() / thv - 1)).__abs__().max(axis=1)
    df["B3_dev_pct"] = 100 * (df["B3"] / float(th.set_index("label").loc["B3", "freq_hz"]) - 1)
    return df


@cached_copy(maxsize=1)
def pad_master_variants() -> pd.DataFrame:
    """Guyan-reduced pad frequencies (1-16 kHz) for three master sets, beside the full model.

    'deck': the 247 SUBPAD1 masters (UZ on 170 nodes, UY on the friction face
    and the ears, UX on the ears); 'UZ + abutment UX/UY' drops the face UY, as
    §4.7 describes the choice; 'UZ only' leaves the pad's in-plane rigid-body
    motions to the slaves, so K_ss is singular and there is no reduced model
    (empty row).  Entries are 'label frequency'.
    """
    p = thesis_pad()
    full = p.mode_features(*BAND_HZ)
    cols = {"full": full["freq_hz"].to_numpy()}
    labels = {"full": full["label"].tolist()}
    n_m = {"full": p.n_dof}
    for name, ms in master_sets(p).items():
        try:
            g = p.mode_features(modes=p.guyan_modes(ms, 1000.0, 16000.0))
        except ValueError:          # K_ss singular: in-plane rigid-body motion left to the slaves
            cols[name], labels[name] = np.zeros(0), []
            n_m[name] = int(p.master_index(ms).size)
            continue
        cols[name] = g["freq_hz"].to_numpy()
        labels[name] = g["label"].tolist()
        n_m[name] = int(p.master_index(ms).size)
    k = max(len(v) for v in cols.values())
    rows = []
    for name in cols:
        f = np.full(k, np.nan)
        f[:len(cols[name])] = cols[name]
        lab = labels[name] + [""] * (k - len(labels[name]))
        rows.append(dict(masters=name, n_dof=n_m[name],
                         **{f"mode {i + 1}": (f"{lab[i]} {f[i]:.0f}" if np.isfinite(f[i]) else "")
                            for i in range(k)}))
    return pd.DataFrame(rows).set_index("masters")


def clear_caches() -> None:
    """Empty this module's caches (the next call recomputes)."""
    for f in (pad_variants, pad_master_variants):
        f.cache_clear()
