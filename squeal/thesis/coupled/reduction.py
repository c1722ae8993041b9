"""Guyan superelements of the disc and the two pads on the decks' masters (§4.2.2, §7.2)."""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np
import pandas as pd
import scipy.sparse as sp

from squeal.io import deck
from squeal.solve.modal import guyan
from squeal.thesis.coupled.options import COMPONENTS, SIDES, CoupledOptions
from squeal.thesis.coupled.structure import Structure, component_of, structure_of

__all__ = ["Reduced", "reduce_structure", "reduction_of", "model_space"]


@dataclass
class Reduced:
    """Guyan superelements of the disc and the two pads on their masters (§4.2.2, §7.2).

    Attributes
    ----------
    full : Structure
    masters : ndarray of int
        Full free-set index of each reduced DOF (component by component, ascending).
    T : sparse (n_full, n_red)
        u = T u_m (block-diagonal over the components; identity rows at the masters).
    K, M : sparse (n_red, n_red)
        ``K_hat = T^T K_s T``, ``M_hat = T^T M T`` (eqs 4.7, 4.11).
    dofs, labels, comp, added, cache
        As :class:`Structure`, in reduced coordinates; ``added``: masters
        beyond the deck's.
    """

    full: Structure
    masters: np.ndarray
    T: sp.csr_matrix
    K: sp.csr_matrix
    M: sp.csr_matrix
    dofs: np.ndarray
    labels: tuple
    comp: dict
    added: pd.DataFrame
    cache: dict = field(default_factory=dict)
    G: object = None


def _deck_masters(st: Structure) -> np.ndarray:
    """Free-set indices of the deck's master DOFs (M commands of SUBDISC, SUBPAD1, SUBPAD2).

    On a refined component a node is a master in a DOF iff every deck node
    with weight at it (the corners of the deck vertex / edge / face it lies on,
    :meth:`squeal.fe.refine.Refinement.inherit`) is: the refined disc's masters
    are UZ at r >= 78.5 mm, the refined pads' the back-face UZ, the ears' UX /
    UY and the friction-face UY / UZ on every new node of those faces.
    """
    if "deck_masters" not in st.cache:
        parts = {"disc": deck.disc_deck().master_dofs,
                 **{s: deck.pad_deck(s).master_dofs for s in SIDES}}
        idx = []
        for comp, md in parts.items():
            ref = st.refinements.get(comp, (None, None))[1]
            for d, g in md.groupby("dof"):
                nodes = g["node"].to_numpy()
                nodes = nodes[np.isin(nodes, st.mesh.node_ids if ref is None else ref.parent_ids)]
                if ref is not None:                      # 1115, 1148 (+10000): no element
                    nodes = ref.inherit(nodes)
                idx.append(st.system.index(nodes, d.lower()))
        st.cache["deck_masters"] = np.unique(np.concatenate(idx))
    return st.cache["deck_masters"]


def _required_masters(st: Structure, active) -> np.ndarray:
    """Free-set DOFs the STABILITY deck's elements act on: loaded interface pairs, abutments."""
    d = st.dofs[np.asarray(active, bool)]
    req = [d[d >= 0]]
    if st.G is not None:
        req += [np.unique(g[np.asarray(active, bool)].indices) for g in st.G]
    for b in st.mesh.blocks:
        if b.name and b.name.startswith("abutment_"):
            req.append(st.system.index(b.conn.ravel(), b.options["dof"]))
    return np.unique(np.concatenate(req))


def _guyan_block(st: Structure, dofs, chosen):
    """Guyan reduction (T, K_hat, M_hat) of one component onto the ``chosen`` DOFs in it."""
    loc = np.flatnonzero(np.isin(dofs, chosen))
    K, M = st.K[dofs][:, dofs], st.M[dofs][:, dofs]
    if loc.size == dofs.size:
        return dofs, sp.identity(dofs.size, format="coo"), K.tocsr(), M.tocsr()
    g = guyan(K, M, loc)
    return dofs[g.masters], sp.coo_matrix(g.T), sp.csr_matrix(g.K), sp.csr_matrix(g.M)


def _added_table(st: Structure, extra) -> pd.DataFrame:
    node, dof = st.labels[0][extra], st.labels[1][extra]
    return pd.DataFrame({"component": component_of(node), "node": node.astype(np.int64),
                         "dof": dof})


@lru_cache(maxsize=8)
def reduction_of(key, masters, extra) -> Reduced:
    """Guyan superelements for full-structure ``key``; ``masters`` 'deck' (+ ``extra``) or 'all'."""
    return reduce_structure(structure_of(key), masters, extra)


def reduce_structure(st: Structure, masters, extra) -> Reduced:
    """Guyan superelements of ``st``; ``masters`` 'deck' (+ ``extra``) or 'all'."""
    n = st.K.shape[0]
    extra = np.asarray(extra, np.int64)
    chosen = np.arange(n) if masters == "all" else np.union1d(_deck_masters(st), extra)
    blocks = [_guyan_block(st, st.comp[c], chosen) for c in COMPONENTS]
    sizes = [b[0].size for b in blocks]
    offs = np.concatenate([[0], np.cumsum(sizes)])
    rows = np.concatenate([st.comp[c][b[1].row] for c, b in zip(COMPONENTS, blocks)])
    cols = np.concatenate([o + b[1].col for o, b in zip(offs, blocks)])
    vals = np.concatenate([b[1].data for b in blocks])
    T = sp.csr_matrix((vals, (rows, cols)), shape=(n, offs[-1]))
    mast = np.concatenate([b[0] for b in blocks])
    g2r = np.full(n, -1, np.int64)
    g2r[mast] = np.arange(mast.size)
    dofs = np.where(st.dofs >= 0, g2r[st.dofs], -1)
    dofs.flags.writeable = False
    labels = (st.labels[0][mast], st.labels[1][mast])
    comp = {c: np.arange(offs[i], offs[i + 1]) for i, c in enumerate(COMPONENTS)}
    red = Reduced(st, mast, T, sp.block_diag([b[2] for b in blocks], format="csr"),
                   sp.block_diag([b[3] for b in blocks], format="csr"), dofs, labels, comp,
                   _added_table(st, extra))
    if st.G is not None:                 # the interface acts on masters only (required masters)
        red.G = tuple(g[:, mast].tocsr() for g in st.G)
    return red


def model_space(st: Structure, o: CoupledOptions, active, cached=True):
    """The structure the model works in: the full one or its reduction (cached if ``cached``)."""
    if o.form == "full":
        return st
    extra = () if o.masters == "all" else tuple(
        np.setdiff1d(_required_masters(st, active), _deck_masters(st)).tolist())
    if not cached:
        return reduce_structure(st, o.masters, extra)
    return reduction_of(o.full_key(), o.masters, extra)
