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
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from squeal.fe.elements.interface import side_sign

__all__ = ["locate_in_quads", "interface_operators", "unit_interface_matrices",
           "interface_load_patterns"]


def _bilinear(xi, eta):
    return 0.25 * np.stack([(1 - xi) * (1 - eta), (1 + xi) * (1 - eta),
                            (1 + xi) * (1 + eta), (1 - xi) * (1 + eta)], -1)


def locate_in_quads(quad_xy, xy, tol=1e-9):
    """Quad and bilinear weights of points ``xy`` (m, 2) in the plane quads ``quad_xy`` (n, 4, 2).

    Returns ``(quad_index (m,), weights (m, 4))``.  Raises ``ValueError`` for
    a point outside every quad.
    """
    quad_xy = np.asarray(quad_xy, float)
    lo, hi = quad_xy.min(axis=1), quad_xy.max(axis=1)
    out_q = np.empty(len(xy), np.int64)
    out_w = np.empty((len(xy), 4))
    for i, p in enumerate(np.asarray(xy, float)):
        cand = np.flatnonzero(np.all((p >= lo - 1e-9) & (p <= hi + 1e-9), axis=1))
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
    """Dense (n, p) load patterns: normal and friction row of every active pair, interleaved."""
    Gy, Gz = (g[np.asarray(active, bool)] for g in G)
    L = np.zeros((Gz.shape[1], 2 * Gz.shape[0]))
    L[:, 0::2] = Gz.T.toarray()
    L[:, 1::2] = Gy.T.toarray()
    return L[:, np.abs(L).sum(axis=0) > 0]
