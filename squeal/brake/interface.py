r"""The friction interface of a general brake: disc points beneath pad nodes, operators, loads.

Each friction-face node of a pad is paired with the disc point beneath it
(same x, y on the disc's mid-plane).  The point lies in one shell quad of the
disc; its parent coordinates :math:`(\xi, \eta)` are found by inverting the
quad's bilinear map, and the disc displacement there is the bilinear
interpolation :math:`u = \sum_a N_a(\xi, \eta)\,u_a` of the quad's four corner
nodes (by virtue of virtual work the contact force is shared by those nodes
with the same weights).  A pad node above a disc node pairs with that node
alone (weights 1, 0, 0, 0) -- the thesis's node-to-node element (§3.5.1)
is the special case.

With the relative displacements of the pairs written as
:math:`g_z = G_z u` (normal: disc point minus pad node) and
:math:`g_y = G_y u` (tangential), the interface elements of eqs 3.17 / 3.18
assemble to

.. math::  K_n = G_z^T\,\mathrm{diag}(k_i)\,G_z,\qquad
           K_\mu = G_y^T\,\mathrm{diag}(s_i\,k_i)\,G_z,

:math:`s_i = +1` outboard, :math:`-1` inboard
(:mod:`squeal.fe.elements.interface`); the force patterns of pair i are the
rows of :math:`G_z` and :math:`G_y` (the columns of the projection basis's
load matrix, :func:`interface_load_patterns`).

Directions from the geometry (an own brake, :func:`directional_operators`)
    The thesis's decks fix the directions by the nodal frames (global Y at the
    pad nodes, z normal, and the side sign s).  For a brake of one's own the
    directions of pair i follow from the coordinates: :math:`n_i` is the unit
    normal of the friction face pointing from the pad towards the disc, and
    :math:`t_i` the direction in which the disc surface slides past the pad
    node (:func:`sliding_directions`), or a fixed global direction.  With
    :math:`g_n = G_n u = n_i\cdot(u_d(x_i) - u_{p,i})` and
    :math:`g_t = G_t u = t_i\cdot(u_d(x_i) - u_{p,i})` the compressive
    normal-force increment is :math:`dN_i = -k_i g_{n,i}`; friction drags the pad
    along :math:`+t_i` and the disc along :math:`-t_i` with
    :math:`dF_i = \mu\,dN_i` (eqs 3.4-3.11), so the stiffness (minus the force
    matrix, eq 3.64) is

    .. math::  K_n = G_n^T\,\mathrm{diag}(k_i)\,G_n,\qquad
               K_\mu = -\,G_t^T\,\mathrm{diag}(k_i)\,G_n .

    For the thesis's directions (:math:`t = +y`, outboard :math:`n = -z`,
    inboard :math:`n = +z`) this is the form above with :math:`s_i = -n_i\cdot e_z`.
    A DOF that is fixed (or absent) contributes nothing: its displacement is zero.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from squeal.fe.elements.interface import side_sign

__all__ = ["locate_in_quads", "interface_operators", "unit_interface_matrices",
           "interface_load_patterns", "sliding_directions", "directional_operators",
           "directional_interface_matrices"]


def _bilinear(xi, eta):
    return 0.25 * np.stack([(1 - xi) * (1 - eta), (1 + xi) * (1 - eta),
                            (1 + xi) * (1 + eta), (1 - xi) * (1 + eta)], -1)


def _bbox_candidates(lo, hi, xy):
    """``f(i)``: the boxes ``lo <= xy[i] <= hi`` (ascending index), from a uniform grid of cells.

    Each box is listed in every cell it overlaps, so a point's cell lists every box that
    holds it (``floor`` is monotone): the same boxes as testing them all, in O(boxes + points).
    """
    if len(lo) == 0:
        return lambda i: np.zeros(0, np.int64)
    h = float(np.median(np.max(hi - lo, axis=1)))
    h = h if h > 0 else 1.0
    x0 = lo.min(axis=0)
    clo = np.floor((lo - x0) / h).astype(np.int64)
    chi = np.floor((hi - x0) / h).astype(np.int64)
    ny = int(chi[:, 1].max()) + 2
    span = chi - clo + 1
    cells, boxes = [], []
    for dx in range(int(span[:, 0].max())):
        for dy in range(int(span[:, 1].max())):
            k = np.flatnonzero((dx < span[:, 0]) & (dy < span[:, 1]))
            cells.append((clo[k, 0] + dx) * ny + clo[k, 1] + dy)
            boxes.append(k)
    cells, boxes = np.concatenate(cells), np.concatenate(boxes)
    by = np.lexsort((boxes, cells))
    cells, boxes = cells[by], boxes[by]
    c = np.floor((xy - x0) / h).astype(np.int64)
    inside = np.all((c >= 0) & (c[:, 1:] < ny - 1), axis=1)
    key = np.where(inside, c[:, 0] * ny + c[:, 1], -1)
    first, last = np.searchsorted(cells, key), np.searchsorted(cells, key, side="right")

    def candidates(i):
        k = boxes[first[i]:last[i]]
        return k[np.all((xy[i] >= lo[k]) & (xy[i] <= hi[k]), axis=1)]
    return candidates


def locate_in_quads(quad_xy, xy, tol=1e-9, *, missing="raise"):
    """Quad and bilinear weights of points ``xy`` (m, 2) in the plane quads ``quad_xy`` (n, 4, 2).

    Returns ``(quad_index (m,), weights (m, 4))``.  A point outside every quad
    raises ``ValueError`` (``missing='raise'``) or gets quad index -1 and zero
    weights (``missing='mark'``: the caller names it).
    """
    quad_xy = np.asarray(quad_xy, float)
    xy = np.asarray(xy, float).reshape(-1, 2)
    lo, hi = quad_xy.min(axis=1) - 1e-9, quad_xy.max(axis=1) + 1e-9
    candidates = _bbox_candidates(lo, hi, xy)
    out_q = np.empty(len(xy), np.int64)
    out_w = np.empty((len(xy), 4))
    for i, p in enumerate(xy):
        cand = candidates(i)
        best = None
        for q in cand:
            X = quad_xy[q]
            xi = eta = 0.0
            for _ in range(20):
                N = _bilinear(xi, eta)
                r = N @ X - p
                dxi = 0.25 * np.array([-(1 - eta), (1 - eta), (1 + eta), -(1 + eta)])
                deta = 0.25 * np.array([-(1 - xi), -(1 + xi), (1 + xi), (1 - xi)])
                J = np.column_stack([dxi @ X, deta @ X])
                step = np.linalg.solve(J, r)
                xi, eta = xi - step[0], eta - step[1]
                if np.abs(step).max() < 1e-14:
                    break
            if max(abs(xi), abs(eta)) <= 1 + tol:
                best = (q, np.clip(xi, -1, 1), np.clip(eta, -1, 1))
                break
        if best is None and missing == "mark":
            out_q[i], out_w[i] = -1, 0.0
            continue
        if best is None:
            raise ValueError(f"point {p.tolist()} (a pad friction-face node) lies on no disc "
                             "shell: the pad must sit over the disc")
        w = _bilinear(best[1], best[2])
        w[np.abs(w) < 1e-12] = 0.0
        out_q[i], out_w[i] = best[0], w / w.sum()
    return out_q, out_w


def interface_operators(system, pad_nodes, disc_nodes, weights, disc_inplane=False):
    """``(G_y, G_z)``, sparse (n_pairs, n_free): disc point minus pad node, tangential and normal.

    ``disc_nodes``, ``weights`` (n_pairs, 4) from :func:`locate_in_quads`;
    DOFs ``uy`` / ``uz`` in the nodal frames of ``system``
    (:class:`squeal.fe.assembly.Constrained`).  Without ``disc_inplane`` the
    disc side has no tangential DOF (``G_y`` acts on the pads only).
    """
    n, m = system.K.shape[0], len(pad_nodes)
    nodes, w = np.asarray(disc_nodes), np.asarray(weights, float)
    out = []
    for dof in ("uy", "uz"):
        rows, cols, vals = [np.arange(m)], [system.index(np.asarray(pad_nodes), dof)], [-np.ones(m)]
        if dof == "uz" or disc_inplane:
            keep = w > 0
            rows.append(np.broadcast_to(np.arange(m)[:, None], w.shape)[keep])
            cols.append(system.index(nodes[keep], dof))
            vals.append(w[keep])
        out.append(sp.csr_matrix((np.concatenate(vals), (np.concatenate(rows),
                                                         np.concatenate(cols))), shape=(m, n)))
    return tuple(out)


def unit_interface_matrices(G, unit, side):
    """``K_n``, ``K_mu`` at nodal stiffnesses ``unit`` (N/m per pair) and mu = 1 (module docstring)."""
    Gy, Gz = G
    unit = np.asarray(unit, float)
    K_n = (Gz.T @ sp.diags(unit) @ Gz).tocsr()
    K_mu = (Gy.T @ sp.diags(side_sign(side) * unit) @ Gz).tocsr()
    return K_n, K_mu


def interface_load_patterns(G, active):
    """Sparse (n, p) load patterns (csc): normal and friction row of every active pair, interleaved.

    Columns that are all zero are dropped.  Sparse, because a refined interface has thousands
    of pairs: the dense patterns of the 250 000-DOF hat brake would take 6.4 GB.
    """
    Gy, Gz = (sp.csr_matrix(g[np.asarray(active, bool)]) for g in G)
    m = Gz.shape[0]
    rows = np.empty(2 * m, dtype=np.int64)
    rows[0::2], rows[1::2] = np.arange(m), m + np.arange(m)
    L = sp.csc_matrix(sp.vstack([Gz, Gy], format="csr")[rows].T)
    used = np.asarray(abs(L).sum(axis=0)).ravel() > 0
    return L[:, np.flatnonzero(used)]


def sliding_directions(xyz, axis=(0.0, 0.0, 1.0), centre=(0.0, 0.0, 0.0)) -> np.ndarray:
    r"""Unit direction in which the disc surface slides at points ``xyz`` (m, 3).

    The disc turns with angular velocity along the unit vector ``axis`` (right-hand
    rule), about the line through ``centre``; the surface velocity at x is
    :math:`v = \omega\,a \times (x - c)`, so

    .. math::  t(x) = \frac{a \times (x - c)}{\lVert a \times (x - c)\rVert}.

    ``axis = (0, 0, 1)`` is the thesis's sense (the disc surface moves along +y
    past its pads at 2-58 degrees, eqs 3.17 / 3.18); ``(0, 0, -1)`` reverses it.

    Raises
    ------
    ValueError
        A point on the axis (no sliding direction there) or a zero axis.

    Examples
    --------
    >>> sliding_directions([[0.1, 0.0, 0.0]]).round(12).tolist()
    [[0.0, 1.0, 0.0]]
    """
    a = np.asarray(axis, float)
    if a.shape != (3,) or not np.all(np.isfinite(a)) or np.linalg.norm(a) == 0:
        raise ValueError(f"rotation axis must be a non-zero 3-vector, got {axis!r}")
    a = a / np.linalg.norm(a)
    v = np.cross(a, np.atleast_2d(np.asarray(xyz, float)) - np.asarray(centre, float))
    n = np.linalg.norm(v, axis=1)
    if np.any(n <= 1e-12):
        raise ValueError("a contact point lies on the rotation axis: no sliding direction there")
    return v / n[:, None]


def _projected(system, nodes, weights, directions):
    """Rows, columns, values of sum_a w_a d . u_a with u_a in the nodal frames (fixed DOFs skipped)."""
    asm = system.parent
    m = len(nodes)
    F = asm.frames[asm.mesh.index_of(nodes)]                    # (m, k, 3, 3), columns local axes
    comp = np.einsum("mkji,mj->mki", F, directions)             # Lambda^T d per node
    rows, cols, vals = [], [], []
    for c, dof in enumerate(("ux", "uy", "uz")):
        w = weights * comp[:, :, c]
        keep = w != 0
        if not keep.any():
            continue
        idx = system.index(nodes[keep], dof, strict=False)
        ok = idx >= 0
        rows.append(np.broadcast_to(np.arange(m)[:, None], w.shape)[keep][ok])
        cols.append(idx[ok])
        vals.append(w[keep][ok])
    return rows, cols, vals


def directional_operators(system, pad_nodes, disc_nodes, weights, normal, tangent):
    r"""``(G_t, G_n)``, sparse (n_pairs, n_free): disc point minus pad node along t_i and n_i.

    Row i of :math:`G_d` gives :math:`d_i\cdot\big(\sum_a w_{ia} u_a - u_{p,i}\big)`
    with each nodal displacement in its nodal frame (:math:`d\cdot u = (\Lambda^T d)
    \cdot u_\text{nodal}`, :mod:`squeal.fe.assembly`); fixed and dropped DOFs
    contribute nothing (module docstring).

    Parameters
    ----------
    system : squeal.fe.assembly.Constrained
    pad_nodes : array_like of int (n_pairs,)
    disc_nodes, weights : array_like (n_pairs, 4)
        From :func:`locate_in_quads`.
    normal, tangent : array_like (n_pairs, 3)
        Unit vectors (global): friction-face normal towards the disc, sliding direction.
    """
    n, m = system.K.shape[0], len(pad_nodes)
    pad = np.asarray(pad_nodes, np.int64)[:, None]
    out = []
    for d in (np.asarray(tangent, float), np.asarray(normal, float)):
        r1, c1, v1 = _projected(system, np.asarray(disc_nodes, np.int64),
                                np.asarray(weights, float), d)
        r2, c2, v2 = _projected(system, pad, -np.ones((m, 1)), d)
        rows, cols, vals = r1 + r2, c1 + c2, v1 + v2
        out.append(sp.csr_matrix((np.concatenate(vals), (np.concatenate(rows),
                                                         np.concatenate(cols))), shape=(m, n)))
    return tuple(out)


def directional_interface_matrices(G, unit):
    r"""``K_n = G_n^T diag(k) G_n`` and ``K_mu = -G_t^T diag(k) G_n`` at mu = 1 (module docstring).

    ``G = (G_t, G_n)`` from :func:`directional_operators`, ``unit`` the nodal
    contact stiffnesses (N/m) at unit total K_c.
    """
    Gt, Gn = G
    D = sp.diags(np.asarray(unit, float))
    return (Gn.T @ D @ Gn).tocsr(), (-(Gt.T @ D @ Gn)).tocsr()
