r"""DOF numbering, sparse global assembly, nodal coordinate rotation and constraints.

DOF convention
    Every node carries the subset of ``('ux', 'uy', 'uz', 'rx', 'ry', 'rz')``
    its elements need: shell nodes all six, brick and spring nodes the three
    translations, a spring on a rotational DOF adds that rotation.  Nodes no
    element references carry none.  Global numbering is node-major, in the
    order of ``mesh.node_ids``, with the DOFs of one node in the order above.
    :class:`DofMap` turns (node id, DOF name) into global indices.

Nodal coordinate systems (ANSYS ``NROTAT``)
    A rotated node has its DOFs in a local frame Lambda (3x3, columns = local
    axes in global components): u_global = Lambda u_nodal, and the same for the
    rotation vector.  The assembled matrices are K_n = T^T K T, M_n = T^T M T
    with T block-diagonal.  :func:`cylindrical_frames` gives the frames of
    ``NROTAT`` in ``CSYS,1`` (the thesis decks): local x = radial e_r,
    y = circumferential e_theta, z = global z.  The thesis constrains and
    couples the disc and pads in these frames (Appendix II).

Constraints
    Fixed DOFs (zero displacement) are eliminated: K_ff, M_ff over the free
    DOFs.  DOFs with an empty row in both K and M (nothing attached in that
    direction) are dropped too and listed in ``Constrained.dropped``.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import scipy.sparse as sp

from squeal.fe.elements.brick import hex8_matrices
from squeal.fe.elements.hex20 import hex20_matrices
from squeal.fe.elements.mindlin import mindlin_shell_matrices
from squeal.fe.elements.shell import shell_matrices
from squeal.fe.elements.spring import dof_spring_matrices, ground_spring_matrices, spring_direction, spring_matrices
from squeal.fe.mesh import BRICK_FORMULATIONS, Mesh
from squeal.io.deck import DOF_NAMES

__all__ = ["DOF_NAMES", "DofMap", "Assembly", "Constrained", "assemble",
           "cylindrical_frames", "constrain"]

_DOF_POS = {d: i for i, d in enumerate(DOF_NAMES)}


def _dof_list(dofs):
    if isinstance(dofs, str):
        dofs = {"all": DOF_NAMES, "u": DOF_NAMES[:3], "r": DOF_NAMES[3:]}.get(dofs, (dofs,))
    dofs = tuple(dofs)
    bad = [d for d in dofs if d not in _DOF_POS]
    if bad:
        raise ValueError(f"dof: unknown DOF names {bad}; valid are {DOF_NAMES}, 'u', 'r', 'all'")
    return dofs


class DofMap:
    """Global DOF numbering of a mesh.

    Attributes
    ----------
    node_ids : ndarray (n_nodes,)
    active : ndarray of bool (n_nodes, 6)
    table : ndarray of int (n_nodes, 6)
        Global index of each (node, DOF), -1 where the node lacks the DOF.
    n_dof : int
    """

    def __init__(self, mesh: Mesh, active: np.ndarray):
        self.mesh = mesh
        self.node_ids = mesh.node_ids
        self.active = np.asarray(active, bool)
        self.table = -np.ones(self.active.shape, np.int64)
        self.table[self.active] = np.arange(int(self.active.sum()))
        self.n_dof = int(self.active.sum())

    def __call__(self, node_ids, dof):
        """Global indices of DOF ``dof`` ('ux'...'rz') at ``node_ids`` (same shape).

        Raises ``ValueError`` if a node does not carry the DOF.
        """
        if dof not in _DOF_POS:
            raise ValueError(f"dof: must be one of {DOF_NAMES}, got {dof!r}")
        idx = self.table[self.mesh.index_of(node_ids), _DOF_POS[dof]]
        if np.any(idx < 0):
            bad = np.asarray(node_ids).ravel()[np.ravel(idx < 0)]
            raise ValueError(f"node_ids: nodes {bad[:5].tolist()} carry no {dof} DOF")
        return idx

    def node_dofs(self, node_ids, dofs=DOF_NAMES[:3]):
        """Global indices (n, len(dofs)) of several DOFs per node."""
        return np.stack([self(node_ids, d) for d in _dof_list(dofs)], axis=-1)

    def labels(self):
        """(node id, DOF name) of every global DOF, as two arrays."""
        nodes, comp = np.nonzero(self.active)
        return self.node_ids[nodes], np.array(DOF_NAMES)[comp]

    def node_blocks(self, node_pos, base):
        """Global indices of 3-component blocks (translations base=0, rotations base=3)."""
        return self.table[node_pos][:, base:base + 3]


def cylindrical_frames(mesh: Mesh, node_ids=None, origin=(0.0, 0.0, 0.0)):
    """Nodal frames of ANSYS ``NROTAT`` in the cylindrical system ``CSYS,1``.

    Columns e_r, e_theta, e_z (global components) for each node; the axis is the
    global z axis through ``origin``.  Nodes on the axis raise ``ValueError``.

    Returns
    -------
    dict
        node id -> 3x3 frame, ready for :func:`assemble` ``frames``.
    """
    ids = mesh.node_ids if node_ids is None else np.asarray(node_ids, np.int64).ravel()
    xyz = mesh.coords_of(ids) - np.asarray(origin, float)
    r = np.hypot(xyz[:, 0], xyz[:, 1])
    if np.any(r <= 1e-12 * max(1.0, r.max(initial=0))):
        raise ValueError("node_ids: a node on the cylinder axis has no radial direction")
    c, s = xyz[:, 0] / r, xyz[:, 1] / r
    F = np.zeros((ids.size, 3, 3))
    F[:, 0, 0], F[:, 1, 0] = c, s
    F[:, 0, 1], F[:, 1, 1] = -s, c
    F[:, 2, 2] = 1.0
    return {int(i): F[k] for k, i in enumerate(ids.tolist())}


@dataclass
class Assembly:
    """Global K and M of a mesh, in the nodal coordinate systems.

    Attributes
    ----------
    K, M : scipy.sparse.csr_matrix (n_dof, n_dof)
    dofs : DofMap
    frames : ndarray (n_nodes, 3, 3)
        Nodal frames (identity for unrotated nodes).
    mesh : Mesh
    """

    K: sp.csr_matrix
    M: sp.csr_matrix
    dofs: DofMap
    frames: np.ndarray
    mesh: Mesh

    def constrain(self, fixed=(), drop_empty=True):
        """Eliminate fixed DOFs; see :func:`constrain`."""
        return constrain(self, fixed, drop_empty=drop_empty)

    def nodal_field(self, u, frame="global"):
        """Per-node field (n_nodes, 6[, m]) of a global DOF vector, NaN where absent.

        ``frame='global'`` rotates translations and rotations back to global
        Cartesian axes; ``'nodal'`` leaves them in the nodal frames.
        """
        u = np.asarray(u)
        extra = u.shape[1:]
        out = np.full((self.dofs.node_ids.size, 6) + extra, np.nan, dtype=u.dtype)
        out[self.dofs.active] = u
        if frame == "nodal":
            return out
        if frame != "global":
            raise ValueError("frame: must be 'global' or 'nodal'")
        res = out.copy()
        for base in (0, 3):
            blk = np.nan_to_num(out[:, base:base + 3])
            rot = np.einsum("nij,nj...->ni...", self.frames, blk)
            has = self.dofs.active[:, base:base + 3].any(axis=1)
            res[has, base:base + 3] = rot[has]
        return res

    def mass(self, direction=(1.0, 0.0, 0.0)):
        """Translational mass along a global direction: r^T M r for a rigid translation."""
        r = np.zeros(self.dofs.n_dof)
        d = np.asarray(direction, float)
        has = self.dofs.active[:, 0:3].all(axis=1)
        loc = np.einsum("nji,j->ni", self.frames[has], d)   # Lambda^T d
        r[self.dofs.table[has, 0:3].ravel()] = loc.ravel()
        return float(r @ (self.M @ r))


@dataclass
class Constrained:
    """Free-free partition of an :class:`Assembly` after eliminating fixed DOFs.

    Attributes
    ----------
    K, M : scipy.sparse.csr_matrix (n_free, n_free)
    free : ndarray of int
        Global index of each free DOF.
    fixed : ndarray of int
        Global indices removed (given as fixed).
    dropped : ndarray of int
        Global indices removed because both K and M rows were empty.
    parent : Assembly
    """

    K: sp.csr_matrix
    M: sp.csr_matrix
    free: np.ndarray
    fixed: np.ndarray
    dropped: np.ndarray
    parent: Assembly = field(repr=False)

    def index(self, node_ids, dof, strict=True):
        """Reduced (free-set) indices of DOF ``dof`` at ``node_ids``.

        A fixed or dropped DOF raises ``ValueError`` (``strict=True``) or gets -1.
        """
        g = np.asarray(self.parent.dofs(node_ids, dof))
        pos = self._g2f[g]
        if strict and np.any(pos < 0):
            raise ValueError(f"node_ids: some {dof} DOFs are fixed or dropped")
        return pos

    @property
    def _g2f(self):
        m = -np.ones(self.parent.dofs.n_dof, np.int64)
        m[self.free] = np.arange(self.free.size)
        return m

    def expand(self, x):
        """Global DOF vector(s) from free-set vector(s), zeros at removed DOFs."""
        x = np.asarray(x)
        out = np.zeros((self.parent.dofs.n_dof,) + x.shape[1:], dtype=x.dtype)
        out[self.free] = x
        return out

    def nodal_field(self, x, frame="global"):
        """:meth:`Assembly.nodal_field` of an expanded free-set vector."""
        return self.parent.nodal_field(self.expand(x), frame)


def _active_dofs(mesh: Mesh):
    act = np.zeros((mesh.n_nodes, 6), bool)
    for b in mesh.blocks:
        pos = mesh.index_of(b.conn).ravel()
        if b.kind == "shell4":
            act[pos, :] = True
        elif b.kind == "hex8" or "dof" not in b.options:
            act[pos, :3] = True
        else:
            act[pos, _DOF_POS[b.options["dof"]]] = True
    return act


def _scatter(rows, cols, vals, n):
    return sp.coo_matrix((vals.ravel(), (rows.ravel(), cols.ravel())), shape=(n, n)).tocsr()


def assemble(mesh: Mesh, frames=None, *, shell_options=None, brick_options=None) -> Assembly:
    """Assemble global stiffness and mass of a mesh.

    Parameters
    ----------
    mesh : Mesh
    frames : dict node id -> 3x3 array, optional
        Nodal coordinate systems (columns = local axes in global components),
        e.g. from :func:`cylindrical_frames`.  Unlisted nodes use global axes.
    shell_options : dict, optional
        Passed to :func:`squeal.fe.elements.shell.shell_matrices`
        (``incompatible``, ``drilling``, ``rotary_inertia``).
    brick_options : dict, optional
        Passed to :func:`squeal.fe.elements.brick.hex8_matrices` (``extra_shapes``).

    Returns
    -------
    Assembly
        K and M (CSR) in the nodal frames, DOF map and frames.
    """
    shell_options = dict(shell_options or {})
    brick_options = dict(brick_options or {})
    act = _active_dofs(mesh)
    dofs = DofMap(mesh, act)
    n = dofs.n_dof
    tab = dofs.table
    rows, cols, kv, mv = [], [], [], []
    dof_springs = []
    for b in mesh.blocks:
        pos = mesh.index_of(b.conn)
        X = mesh.coords[pos]
        p = b.props
        if b.kind == "shell4":
            shell = mindlin_shell_matrices if b.options.get("plate") == "mindlin" else shell_matrices
            Ke, Me = shell(X, p["E"], p["nu"], p["rho"], p["thickness"], **shell_options)
            idx = tab[pos].reshape(b.n_el, 24)
        elif b.kind == "hex20":
            Ke, Me = hex20_matrices(X, p["E"], p["nu"], p["rho"])
            idx = tab[pos][:, :, :3].reshape(b.n_el, 60)
        elif b.kind == "hex8":
            deg = np.array([np.unique(c).size < 8 for c in b.conn])
            opts = dict(brick_options)
            if "brick" in b.options:
                opts["extra_shapes"] = BRICK_FORMULATIONS[b.options["brick"]]
            Ke, Me = hex8_matrices(X, p["E"], p["nu"], p["rho"], degenerate=deg, **opts)
            idx = tab[pos][:, :, :3].reshape(b.n_el, 24)
        elif "dof" in b.options:
            dof_springs.append(b)
            continue
        elif b.kind == "spring":
            d = spring_direction(X, p.get("direction"))
            Ke = spring_matrices(p["k"], d)
            Me = np.zeros_like(Ke)
            idx = tab[pos][:, :, :3].reshape(b.n_el, 6)
        else:  # spring_ground with direction
            Ke = ground_spring_matrices(p["k"], p["direction"])
            Me = np.zeros_like(Ke)
            idx = tab[pos][:, :, :3].reshape(b.n_el, 3)
        if np.any(idx < 0):
            raise RuntimeError("internal DOF numbering error")
        rows.append(np.repeat(idx[:, :, None], idx.shape[1], 2))
        cols.append(np.repeat(idx[:, None, :], idx.shape[1], 1))
        kv.append(Ke)
        mv.append(Me)
    if rows:
        R = np.concatenate([r.ravel() for r in rows])
        C = np.concatenate([c.ravel() for c in cols])
        K = _scatter(R, C, np.concatenate([k.ravel() for k in kv]), n)
        M = _scatter(R, C, np.concatenate([m.ravel() for m in mv]), n)
    else:
        K = sp.csr_matrix((n, n))
        M = sp.csr_matrix((n, n))

    F = np.broadcast_to(np.eye(3), (mesh.n_nodes, 3, 3)).copy()
    if frames:
        ids = np.fromiter(frames.keys(), np.int64)
        mats = np.array([np.asarray(frames[int(i)], float) for i in ids])
        if mats.shape[1:] != (3, 3):
            raise ValueError("frames: each frame must be a 3x3 matrix")
        err = np.abs(np.einsum("nki,nkj->nij", mats, mats) - np.eye(3)).max(initial=0)
        if err > 1e-9:
            raise ValueError("frames: nodal frames must be orthonormal")
        F[mesh.index_of(ids)] = mats
        # T maps nodal DOFs to global DOFs: u_g = T u_n
        tr, tc, tv = [], [], []
        rot = mesh.index_of(ids)
        for base in (0, 3):
            blk = tab[rot, base:base + 3]
            ok = (blk >= 0).all(axis=1)
            partial = (blk >= 0).any(axis=1) & ~ok
            if np.any(partial):
                raise ValueError("frames: a rotated node must carry all three "
                                 f"{'translations' if base == 0 else 'rotations'} "
                                 "(or none)")
            b_ = blk[ok]
            tr.append(np.repeat(b_[:, :, None], 3, 2).ravel())
            tc.append(np.repeat(b_[:, None, :], 3, 1).ravel())
            tv.append(mats[ok].ravel())
        untouched = np.setdiff1d(np.arange(n), np.concatenate(tr))
        T = sp.coo_matrix((np.concatenate(tv + [np.ones(untouched.size)]),
                           (np.concatenate(tr + [untouched]), np.concatenate(tc + [untouched]))),
                          shape=(n, n)).tocsr()
        K = (T.T @ K @ T).tocsr()
        M = (T.T @ M @ T).tocsr()

    for b in dof_springs:  # springs acting in the nodal coordinate systems
        pos = mesh.index_of(b.conn)
        idx = tab[pos, _DOF_POS[b.options["dof"]]]
        Ke = dof_spring_matrices(b.props["k"], b.conn.shape[1])
        m = idx.shape[1]
        K = K + _scatter(np.repeat(idx[:, :, None], m, 2), np.repeat(idx[:, None, :], m, 1),
                         Ke, n)
    K = ((K + K.T) * 0.5).tocsr()
    M = ((M + M.T) * 0.5).tocsr()
    K.eliminate_zeros()
    M.eliminate_zeros()
    return Assembly(K, M, dofs, F, mesh)


def constrain(assembly: Assembly, fixed=(), *, drop_empty=True) -> Constrained:
    """Eliminate fixed DOFs (zero prescribed displacement).

    Parameters
    ----------
    assembly : Assembly
    fixed : iterable of (node_ids, dofs) pairs, or array of global indices
        ``dofs`` is a name, a tuple of names, ``'u'`` (translations), ``'r'``
        (rotations) or ``'all'``; names a node does not carry are ignored.
        The DOFs are those of the nodal frames (as ANSYS ``D`` after NROTAT).
    drop_empty : bool
        Also remove DOFs whose K and M rows are both empty.

    Returns
    -------
    Constrained
    """
    dm = assembly.dofs
    n = dm.n_dof
    mask = np.zeros(n, bool)
    fixed_list = list(fixed) if not isinstance(fixed, np.ndarray) else fixed
    if isinstance(fixed_list, np.ndarray):
        idx = np.asarray(fixed_list, np.int64).ravel()
        if np.any((idx < 0) | (idx >= n)):
            raise ValueError(f"fixed: global indices must lie in [0, {n})")
        mask[idx] = True
    else:
        for item in fixed_list:
            if len(item) != 2:
                raise ValueError("fixed: give (node_ids, dofs) pairs")
            ids, dofs = item
            pos = assembly.mesh.index_of(np.atleast_1d(ids))
            for d in _dof_list(dofs):
                g = dm.table[pos, _DOF_POS[d]]
                mask[g[g >= 0]] = True
    fixed_idx = np.nonzero(mask)[0]
    dropped = np.zeros(0, np.int64)
    if drop_empty:
        kk = np.asarray(abs(assembly.K).sum(axis=1)).ravel()
        mm = np.asarray(abs(assembly.M).sum(axis=1)).ravel()
        empty = (kk == 0) & (mm == 0) & ~mask
        dropped = np.nonzero(empty)[0]
        mask |= empty
    free = np.nonzero(~mask)[0]
    K = assembly.K[free][:, free].tocsr()
    M = assembly.M[free][:, free].tocsr()
    return Constrained(K, M, free, fixed_idx, dropped, assembly)
