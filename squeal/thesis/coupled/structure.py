"""The full structure of the coupled model: disc, pads, springs, free DOFs, interface pairs (§7.2)."""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np
import pandas as pd
import scipy.sparse as sp

from squeal.brake.interface import interface_operators, locate_in_quads
from squeal.fe.assembly import assemble, cylindrical_frames
from squeal.fe.mesh import Mesh
from squeal.fe.refine import refine_hex8
from squeal.io import deck
from squeal.thesis.components import pad_mesh
from squeal.thesis.coupled.options import (
    COMPONENTS,
    FULL_FIELDS,
    SIDES,
    CoupledOptions,
    rigid_pad_factor,
)
from squeal.thesis.coupled.springs import add_springs
from squeal.thesis.slotted import SEGMENT_DEG, slotted_disc_mesh

__all__ = ["NEW_PAD_IDS", "Structure", "component_of", "structure_of", "build_structure"]


#: First id of the nodes a pad refinement adds (inboard, outboard): above every deck number.
NEW_PAD_IDS = {"inboard": 100000, "outboard": 200000}


def _merge(parts) -> Mesh:
    mesh = Mesh()
    for p in parts:
        mesh.add_nodes(p.node_ids, p.coords)
    for p in parts:
        for b in p.blocks:
            mesh.add_block(b.kind, b.conn, ids=b.ids, name=b.name, dof=b.options.get("dof"),
                           **b.props)
    return mesh


def _repaired_disc_node(disc_node, steps, q=1):
    """Disc node now at the angular row of deck node ``disc_node`` after rotating the disc.

    ``steps`` x 6 deg rotation; on a disc refined ``q`` times the deck node
    (segment k, station j) is refined node (q k, q j).
    """
    k, rest = divmod(np.asarray(disc_node) - 20010, 100)
    return 20010 + 100 * ((q * (k - steps)) % (60 * q)) + q * rest


def component_of(node_ids) -> np.ndarray:
    """Component of each node id (disc, inboard, outboard), by number range.

    Disc 20000-99999; inboard < 10000 or 100000-199999 (refined pad); outboard
    10000-19999 or >= 200000.
    """
    n = np.asarray(node_ids)
    disc = (n >= 20000) & (n < NEW_PAD_IDS["inboard"])
    out = ((n >= 10000) & (n < 20000)) | (n >= NEW_PAD_IDS["outboard"])
    return np.where(disc, "disc", np.where(out, "outboard", "inboard"))


def _split(labels_node) -> dict:
    """DOF indices of each component from the node label of every DOF."""
    comp = component_of(labels_node)
    return {c: np.flatnonzero(comp == c) for c in COMPONENTS}


@dataclass
class Structure:
    """The full structure: mesh, free-DOF system, K_s, M and the interface pairs.

    ``dofs`` are the free-set DOFs (disc-y or -1, disc-z, pad-y, pad-z) of each
    pair (node-to-node pairs; with ``disc_points='beneath'`` the disc columns
    are -1 and ``G`` holds the interface operators), ``labels`` the (node, dof)
    of every free DOF, ``comp`` the DOF indices of each component; ``T``
    (None: identity) and ``cache`` (bases) make it one of the two spaces a
    :class:`CoupledModel` works in.  ``G = (G_y, G_z)``: sparse (n_pairs, n)
    relative tangential / normal displacement (disc point minus pad node) of
    each pair, or None for node-to-node pairs.  ``refinements``: side or
    ``'disc'`` -> (parent mesh, :class:`squeal.fe.refine.Refinement` or None).
    """

    mesh: Mesh
    system: object
    pairs: pd.DataFrame
    dofs: np.ndarray
    K: sp.csr_matrix
    M: sp.csr_matrix
    labels: tuple
    comp: dict
    T: object = None
    added: pd.DataFrame = field(default_factory=lambda: pd.DataFrame(columns=["component", "node", "dof"]))
    cache: dict = field(default_factory=dict)
    G: object = None
    refinements: dict = field(default_factory=dict)


def _face_nodes(side, pads) -> np.ndarray:
    """Friction-face nodes of a pad (refined: every node on the deck's face), ascending."""
    face = deck.friction_face_nodes(side)
    ref = pads[side][1]
    return face if ref is None else np.sort(ref.inherit(face))


def _frames(mesh, disc, o, pads):
    frames = cylindrical_frames(mesh, disc.node_ids)
    if o.pad_friction_frame == "tangential":
        frames.update(cylindrical_frames(mesh, np.concatenate(
            [_face_nodes(s, pads) for s in SIDES])))
    return frames


def _pair_table(steps, q=1) -> pd.DataFrame:
    rows = []
    for side in SIDES:
        p = deck.interface_pairs(side)[["disc_node", "pad_node"]].copy()
        p.insert(0, "side", side)
        p["disc_node"] = _repaired_disc_node(p["disc_node"].to_numpy(), steps, q)
        rows.append(p.reset_index())
    return pd.concat(rows, ignore_index=True)


def _pair_dofs(system, pairs, disc_inplane) -> np.ndarray:
    disc, pad = pairs["disc_node"].to_numpy(), pairs["pad_node"].to_numpy()
    dy = system.index(disc, "uy") if disc_inplane else np.full(len(pairs), -1)
    return np.stack([dy, system.index(disc, "uz"), system.index(pad, "uy"),
                     system.index(pad, "uz")], axis=1).astype(np.int64)


def _beneath_pairs(disc, o, pads):
    """Pairs of every friction-face node with the disc point beneath it (:mod:`squeal.brake.interface`)."""
    rows = []
    blk = disc.blocks[0]
    quad_xy = disc.coords_of(blk.conn)[:, :, :2]
    for side in SIDES:
        face = _face_nodes(side, pads)
        q, w = locate_in_quads(quad_xy, pads[side][2].coords_of(face)[:, :2])
        nodes = blk.conn[q]
        rows.append(pd.DataFrame({"side": side, "pair": np.arange(1, face.size + 1),
                                  "disc_node": nodes[np.arange(face.size), w.argmax(1)],
                                  "pad_node": face, "_nodes": list(nodes), "_w": list(w)}))
    return pd.concat(rows, ignore_index=True)


def _pads(o: CoupledOptions):
    """Side -> (deck pad mesh, Refinement or None, the pad mesh used)."""
    f = rigid_pad_factor(o.rigid_pads)
    out = {}
    for side in SIDES:
        mats = deck.pad_deck(side).materials
        m = pad_mesh(side, E_backplate_pa=f * mats.loc[2, "E_pa"],
                     E_friction_pa=f * mats.loc[3, "E_pa"], node_reading=o.pad_nodes)
        ref = None if o.pad_refine == 1 else refine_hex8(m, o.pad_refine, NEW_PAD_IDS[side])
        out[side] = (m, ref, m if ref is None else ref.mesh)
    return out


@lru_cache(maxsize=8)
def structure_of(key) -> Structure:
    """The full structure for :meth:`CoupledOptions.full_key` ``key`` (cached)."""
    return build_structure(CoupledOptions(**dict(zip(FULL_FIELDS, key))))


def build_structure(options: CoupledOptions, disc=None):
    """The full structure (mesh, free DOFs, K_s, M, interface pairs) of ``options``; not cached.

    Parameters
    ----------
    options : CoupledOptions
        Only the fields of the full structure are used (not kc, mu,
        distribution, ftot, form, masters).
    disc : (Mesh, Refinement or None), optional
        The disc part to use instead of
        :func:`squeal.thesis.slotted.slotted_disc_mesh` of the options (a
        verification seam: e.g. a slot pattern built another way); it must
        have the deck's node numbering.

    Returns
    -------
    object
        The structure; pass it to :class:`squeal.thesis.coupled.CoupledModel`
        (``structure=``).

    Examples
    --------
    >>> st = build_structure(CoupledOptions())
    >>> st.K.shape[0], len(st.pairs)         # the full model's free DOFs, the 106 pairs
    (2598, 106)
    """
    o = options
    pads = _pads(o)
    if disc is None:
        disc = slotted_disc_mesh(o.slots, o.slot_depth_m, o.slot_rotation_deg,
                                 disc_refine=o.disc_refine, E_pa=o.disc_E_pa, rho=o.disc_rho)
    disc, disc_ref = disc
    mesh = _merge([disc] + [pads[s][2] for s in SIDES])
    add_springs(mesh, o, pads)
    asm = assemble(mesh, frames=_frames(mesh, disc, o, pads))
    r = np.hypot(disc.coords[:, 0], disc.coords[:, 1])
    fixed = [(disc.node_ids[np.isclose(r, r.min())], ("ux", "uy", "uz"))]
    if not o.disc_inplane:
        fixed.append((disc.node_ids, ("ux", "uy", "rz")))
    system = asm.constrain(fixed)
    node, dof = system.parent.dofs.labels()
    labels = (node[system.free], dof[system.free])
    refs = {"disc": (None, disc_ref), **{s: pads[s][:2] for s in SIDES}}
    if o.disc_points == "deck":
        pairs = _pair_table(int(round(o.slot_rotation_deg / SEGMENT_DEG)), o.disc_refine)
        dofs = _pair_dofs(system, pairs, o.disc_inplane)
        dofs.flags.writeable = False     # shared by every model on this structure
        return Structure(mesh, system, pairs, dofs, system.K, system.M, labels,
                          _split(labels[0]), refinements=refs)
    pairs = _beneath_pairs(disc, o, pads)
    G = interface_operators(system, pairs["pad_node"].to_numpy(), np.stack(pairs["_nodes"]),
                            np.stack(pairs["_w"]), o.disc_inplane)
    dofs = np.stack([np.full(len(pairs), -1), np.full(len(pairs), -1),
                     system.index(pairs["pad_node"].to_numpy(), "uy"),
                     system.index(pairs["pad_node"].to_numpy(), "uz")], 1).astype(np.int64)
    dofs.flags.writeable = False         # shared by every model on this structure
    return Structure(mesh, system, pairs.drop(columns=["_nodes", "_w"]), dofs, system.K,
                      system.M, labels, _split(labels[0]), G=G, refinements=refs)
