"""Support springs (piston ring, paw fingers) and abutment springs of the pads, to ground (§7.2, rule R-AB)."""

from __future__ import annotations

import numpy as np
import pandas as pd

from squeal.fe.refine import map_face_quantity
from squeal.io import deck
from squeal.thesis.coupled.options import ABUTMENT_NODES, SIDES, SUPPORT_NODES_REFERENCE, CoupledOptions

__all__ = ["add_springs"]


def _support_each(o: CoupledOptions, n_springs: int) -> float:
    """Stiffness of one support spring: ks / n ('total') or ks / 20 ('per_node'), N/m."""
    return o.ks / (n_springs if o.support_mode == "total" else SUPPORT_NODES_REFERENCE)


def _back_face(side) -> np.ndarray:
    nodes = deck.pad_deck(side).nodes
    return nodes.index[(nodes["layer"] == "back_face") & nodes["in_elements"]].to_numpy()


def _on_refined(pads, side, nodes, k):
    """Spring nodes and stiffnesses on the refined pad (back-face tributary map, total kept)."""
    coarse, ref, _ = pads[side]
    if ref is None:
        return np.asarray(nodes, np.int64), np.broadcast_to(float(k), (len(nodes),)) \
            if np.ndim(k) == 0 else np.asarray(k, float)
    vals = pd.Series(np.broadcast_to(np.asarray(k, float), (len(nodes),)), index=nodes)
    ids, kk, _ = map_face_quantity(coarse, ref, _back_face(side), vals)
    keep = kk > 0
    return ids[keep], kk[keep]


def add_springs(mesh, o: CoupledOptions, pads):
    """Support springs (UZ) and abutment springs (UX, UY) to ground, in the pad nodal axes.

    On a refined pad (``pad_refine > 1``) each set of springs is spread over the
    refined back-face nodes by :func:`squeal.fe.refine.map_face_quantity`
    (tributary areas), which keeps each pad's total support stiffness and each
    ear's total abutment stiffness.
    """
    for side in SIDES:
        sp_ = deck.pad_deck(side).springs
        sup = sp_[sp_["role"].str.startswith("support")]
        k_each = _support_each(o, len(sup))
        if k_each > 0:
            nodes, k = _on_refined(pads, side, sup["pad_node"].to_numpy(), k_each)
            k = k_each if pads[side][1] is None else k
            mesh.add_block("spring_ground", nodes, name=f"support_{side}", dof="uz", k=k)
        nodes = _abutment_nodes(side, o)
        if o.abutment_stiffness > 0 and len(nodes):
            nodes, k = _on_refined(pads, side, nodes, o.abutment_stiffness)
            k = o.abutment_stiffness if pads[side][1] is None else k
            for dof in ("ux", "uy"):
                mesh.add_block("spring_ground", nodes, name=f"abutment_{side}_{dof}",
                               dof=dof, k=k)


def _abutment_nodes(side, o: CoupledOptions) -> np.ndarray:
    """Pad nodes carrying the UX and UY abutment springs (``abutments``, ``abutment_nodes``).

    ``'ear_end'`` gives the reconstructed deck springs (rule R-AB,
    ``data/model_springs.csv``); ``'ear_outer'`` the pair next to them along
    each ear's end edge.  ``abutments`` keeps both ears, the leading one
    (theta < 30 deg), the trailing one or none.
    """
    off = 10000 if side == "outboard" else 0
    if o.abutment_nodes == "ear_end":
        sp_ = deck.pad_deck(side).springs
        ab = sp_[(sp_["role"] == "abutment") & (sp_["dof"] == "UX")]
        lead = [n for n in ab["pad_node"].to_numpy() if n - off < 1000]
        trail = [n for n in ab["pad_node"].to_numpy() if n - off >= 1000]
    else:
        lead_b, trail_b = ABUTMENT_NODES[o.abutment_nodes]
        lead, trail = [n + off for n in lead_b], [n + off for n in trail_b]
    keep = {"both": lead + trail, "leading": lead, "trailing": trail, "none": []}[o.abutments]
    return np.asarray(sorted(keep), np.int64)
