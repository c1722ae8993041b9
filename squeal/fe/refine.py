r"""Uniform refinement of brick meshes and the mapping of nodal quantities to the refined mesh.

Brick refinement (:func:`refine_hex8`)
    Each 8-node brick is split into p x p x p bricks on the regular grid
    :math:`\xi, \eta, \zeta \in \{-1, -1 + 2/p, \dots, 1\}` of its parent
    coordinates.  A new node is placed at :math:`x_j = \sum_i N_i(\xi_j)\,x_i`
    (trilinear :math:`N_i`), so every sub-brick is the parent's own trilinear
    map restricted to a parametric sub-box: the refined mesh has exactly the
    parent geometry (volume and mass are preserved to rounding).  Degenerate
    bricks (wedges written I,J,K,K,M,N,O,O) give sub-bricks of the same kind
    where they touch the collapsed face.  Nodes are shared between elements by
    their parent weights (the non-zero :math:`N_i(\xi_j)` lie on the parent's
    smallest vertex / edge / face containing the node, so two elements sharing
    that entity generate the same key).

    The weights are returned as the sparse matrix ``W`` (new node x parent
    node, rows sum to 1): :meth:`Refinement.interpolate` maps nodal values, and
    :meth:`Refinement.inherit` maps node sets and master-DOF sets by the rule
    *a new node belongs to a set iff every parent node carrying weight at it
    does* (a node inside a face of the set is in the set; a node inside an
    element is in no face set).

Nodal quantities on a face (:func:`map_face_quantity`)
    A nodal force (or spring stiffness) :math:`F_i` on a face is read as the
    nodal pressure :math:`p_i = F_i / A_i`, :math:`A_i = \int N_i\,dA` the
    node's tributary area; the pressure is interpolated bilinearly to the
    refined face nodes and integrated back with their tributary areas,
    :math:`F'_j = A'_j \sum_i W_{ji}\,p_i`, then scaled so that
    :math:`\sum_j F'_j = \sum_i F_i` exactly (the scale differs from 1 by the
    nodal-quadrature error of :math:`\int p\,dA`; it is returned).  Nodes with
    zero force surrounded by zero force stay at zero; the total is kept, and a
    uniform pressure stays uniform.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from squeal.fe.elements.quadrature import HEX_CORNERS, trilinear
from squeal.fe.mesh import Mesh
from squeal.io import checks

__all__ = ["MAX_REFINE", "Refinement", "refine_hex8", "face_quads", "tributary_areas",
           "map_face_quantity", "check_refine"]

#: Largest refinement factor accepted (p = 4: 64 sub-bricks per brick).
MAX_REFINE = 8
#: The six faces of a brick (positions in the I..P corner order).
_HEX_FACES = ((0, 1, 2, 3), (4, 5, 6, 7), (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7))


def check_refine(name, value, bound=MAX_REFINE) -> int:
    """Check a refinement factor: an integer in ``[1, bound]`` (1 = the unrefined mesh).

    Parameters
    ----------
    name : str
        The parameter's name (it starts every message).
    value : object
        The refinement factor.
    bound : int
        Largest factor accepted (default :data:`MAX_REFINE`).

    Returns
    -------
    int

    Raises
    ------
    TypeError
        ``value`` is not an integer (a float, a bool, a string), as :func:`squeal.io.checks.integer`.
    ValueError
        ``value`` is outside ``[1, bound]``.

    Examples
    --------
    >>> check_refine("pad_refine", 2)
    2
    >>> check_refine("pad_refine", 9)
    Traceback (most recent call last):
    ...
    ValueError: pad_refine must be an integer in [1, 8] (1 = the unrefined mesh), got 9
    """
    v = checks.integer(name, value)
    if not 1 <= v <= bound:
        raise ValueError(f"{name} must be an integer in [1, {bound}] (1 = the unrefined mesh), got {v!r}")
    return v


@dataclass
class Refinement:
    """A refined mesh and its parent weights.

    Attributes
    ----------
    mesh : Mesh
        The refined mesh (parent nodes first, same ids; new nodes numbered
        from ``first_id``), hex8 blocks split p x p x p (same names, per-element
        properties of the parent).
    parent_ids : ndarray of int
        Node ids of the parent mesh (columns of ``W``).
    W : scipy.sparse.csr_matrix (n_new_nodes, n_parent_nodes)
        Trilinear parent weights of every refined node (rows sum to 1).
    parent_element : dict
        Block name -> parent element index of every sub-element.
    """

    mesh: Mesh
    parent_ids: np.ndarray
    W: sp.csr_matrix

    def interpolate(self, values) -> np.ndarray:
        """Values at the refined nodes of values (n_parent[, ...]) at the parent nodes."""
        return self.W @ np.asarray(values, float)

    def inherit(self, member_ids) -> np.ndarray:
        """Refined node ids in the set: every parent node with weight at them is in ``member_ids``."""
        inside = np.isin(self.parent_ids, np.asarray(member_ids, np.int64)).astype(float)
        W = self.W.copy()
        W.data = np.ones_like(W.data)
        n_par = np.diff(W.indptr)
        n_in = W @ inside
        return self.mesh.node_ids[(n_par > 0) & (n_in == n_par)]


def refine_hex8(mesh: Mesh, p: int, first_id: int) -> Refinement:
    """Split every brick of ``mesh`` into p x p x p (module docstring).

    Parameters
    ----------
    mesh : Mesh
        Only ``'hex8'`` blocks (add springs after refining).
    p : int
        Divisions per edge, 1 <= p <= :data:`MAX_REFINE` (1 returns a copy).
    first_id : int
        Id of the first new node (must exceed every id of ``mesh``).

    Raises
    ------
    ValueError
        For a non-brick block, a bad ``p`` or ``first_id``.
    """
    p = check_refine("p (pad refinement)", p)
    bad = [b.name for b in mesh.blocks if b.kind != "hex8"]
    if bad:
        raise ValueError(f"refine_hex8: only hex8 blocks can be refined, got {bad}")
    if mesh.n_nodes and first_id <= int(mesh.node_ids.max()):
        raise ValueError(f"first_id must exceed the largest node id {int(mesh.node_ids.max())}")
    g = np.arange(p + 1)
    A, B, C = np.meshgrid(g, g, g, indexing="ij")
    grid = np.stack([A.ravel(), B.ravel(), C.ravel()], 1)            # (p+1)^3 points
    N, _ = trilinear(-1.0 + 2.0 * grid / p)
    key_of = {(int(i), 1.0): int(i) for i in mesh.node_ids}           # parent vertices keep ids
    rows = {int(i): ((int(i),), (1.0,)) for i in mesh.node_ids}
    order = [int(i) for i in mesh.node_ids]
    nxt = first_id
    corner = ((HEX_CORNERS + 1) // 2).astype(int)                      # 0/1 offset per corner
    sub = np.stack(np.meshgrid(np.arange(p), np.arange(p), np.arange(p), indexing="ij"),
                   -1).reshape(-1, 3)
    lin = lambda a: (a[..., 0] * (p + 1) + a[..., 1]) * (p + 1) + a[..., 2]   # noqa: E731
    sub_conn_local = lin(sub[:, None, :] + corner[None, :, :])         # (p^3, 8)
    out = Mesh()
    new_blocks = []
    for b in mesh.blocks:
        conn_new = np.empty((b.n_el, p ** 3, 8), np.int64)
        for e, c in enumerate(b.conn):
            ids_e = np.empty(grid.shape[0], np.int64)
            for q in range(grid.shape[0]):
                w = {}
                for i, nw in zip(c.tolist(), N[q]):
                    if nw > 1e-14:
                        w[i] = w.get(i, 0.0) + float(nw)
                key = tuple(sorted((i, round(v, 12)) for i, v in w.items()))
                if len(key) == 1:
                    key = (key[0][0], 1.0)
                nid = key_of.get(key)
                if nid is None:
                    nid = key_of[key] = nxt
                    tot = sum(w.values())
                    rows[nid] = (tuple(w), tuple(v / tot for v in w.values()))
                    order.append(nid)
                    nxt += 1
                ids_e[q] = nid
            conn_new[e] = ids_e[sub_conn_local]
        parent = np.repeat(np.arange(b.n_el), p ** 3)
        new_blocks.append((b, conn_new.reshape(-1, 8), parent))
    pos = {int(i): k for k, i in enumerate(mesh.node_ids)}
    r_idx, c_idx, vals = [], [], []
    for k, nid in enumerate(order):
        par, w = rows[nid]
        r_idx += [k] * len(par)
        c_idx += [pos[i] for i in par]
        vals += list(w)
    W = sp.csr_matrix((vals, (r_idx, c_idx)), shape=(len(order), mesh.n_nodes))
    out.add_nodes(np.asarray(order, np.int64), W @ mesh.coords)
    for b, conn, parent in new_blocks:
        props = {k: v[parent] for k, v in b.props.items()}
        out.add_block("hex8", conn, name=b.name, **props)
    return Refinement(out, mesh.node_ids.copy(), W)


def face_quads(mesh: Mesh, member_ids) -> np.ndarray:
    """Brick faces (n, 4 node ids) whose four nodes all lie in ``member_ids`` (each face once).

    Faces of fewer than three distinct nodes are dropped; a face with a repeated
    node (of a wedge) is kept as a triangle written as a quad.
    """
    members = set(np.asarray(member_ids, np.int64).tolist())
    seen, out = set(), []
    for b in mesh.blocks_of("hex8"):
        for c in b.conn.tolist():
            for f in _HEX_FACES:
                q = [c[i] for i in f]
                if len(set(q)) < 3 or not all(n in members for n in q):
                    continue
                k = tuple(sorted(set(q)))
                if k not in seen:
                    seen.add(k)
                    out.append(q)
    return np.asarray(out, np.int64).reshape(-1, 4)


def tributary_areas(mesh: Mesh, quads) -> tuple[np.ndarray, np.ndarray]:
    r"""Tributary areas :math:`A_i = \int N_i\,dA` (2 x 2 Gauss, bilinear quads) of the face nodes.

    Returns ``(node_ids, areas)``, ids ascending; the areas sum to the face area.
    """
    quads = np.asarray(quads, np.int64).reshape(-1, 4)
    X = mesh.coords_of(quads)                                  # (n, 4, 3)
    g = 1 / np.sqrt(3.0)
    ids = np.unique(quads)
    pos = np.searchsorted(ids, quads)
    A = np.zeros(ids.size)
    xi_c = np.array([-1.0, 1.0, 1.0, -1.0])
    eta_c = np.array([-1.0, -1.0, 1.0, 1.0])
    for xi in (-g, g):
        for eta in (-g, g):
            Nq = 0.25 * (1 + xi * xi_c) * (1 + eta * eta_c)
            dxi = 0.25 * xi_c * (1 + eta * eta_c)
            deta = 0.25 * eta_c * (1 + xi * xi_c)
            J = np.linalg.norm(np.cross(np.einsum("a,nak->nk", dxi, X),
                                        np.einsum("a,nak->nk", deta, X)), axis=1)
            np.add.at(A, pos, J[:, None] * Nq[None, :])
    return ids, A


def map_face_quantity(coarse: Mesh, refinement: Refinement, face_ids, values):
    """Map nodal ``values`` (forces, N, or spring stiffnesses, N/m) on a face to the refined face.

    Parameters
    ----------
    coarse : Mesh
        The parent mesh.
    refinement : Refinement
        From :func:`refine_hex8` of ``coarse``.
    face_ids : array_like of int
        Parent node ids of the face (node set).
    values : pandas.Series or dict
        Value per parent node id; nodes of ``face_ids`` not given count as 0.

    Returns
    -------
    (node_ids, values, scale)
        Refined face node ids (ascending), their values, and the factor that
        made the total exact (module docstring).
    """
    face_ids = np.asarray(face_ids, np.int64)
    v = dict(values.items()) if hasattr(values, "items") else dict(values)
    c_ids, c_area = tributary_areas(coarse, face_quads(coarse, face_ids))
    lost = sorted(int(i) for i, x in v.items() if x != 0 and int(i) not in set(c_ids.tolist()))
    if lost:
        raise ValueError(f"values at nodes {lost[:5]} are not on a face of the node set")
    pressure = np.zeros(coarse.n_nodes)
    pos = coarse.index_of(c_ids)
    pressure[pos] = [float(v.get(int(i), 0.0)) / a for i, a in zip(c_ids, c_area)]
    fine_face = refinement.inherit(face_ids)
    f_ids, f_area = tributary_areas(refinement.mesh, face_quads(refinement.mesh, fine_face))
    p_f = refinement.interpolate(pressure)[refinement.mesh.index_of(f_ids)]
    out = f_area * p_f
    total = float(sum(float(v.get(int(i), 0.0)) for i in c_ids))
    s = out.sum()
    scale = total / s if s > 0 else 1.0
    return f_ids, out * scale, scale
