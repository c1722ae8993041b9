"""The thesis disc refined q times (q x the 60 segments, q x the 5 rings) and its parent weights."""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from squeal.fe.refine import Refinement, check_refine
from squeal.thesis.components.disc import disc_mesh, disc_radii_m, disc_thickness_m

__all__ = ["refined_disc_stations", "refined_disc_mesh"]


def refined_disc_stations(q: int):
    """Radial stations and ring thicknesses of the thesis disc refined ``q`` times (m).

    Each deck ring (68-78.5-89.5-98.5-107.5-120 mm) is split into ``q`` equal
    rings that keep its thickness (real set 13 / 14), so the refined disc has
    the deck's geometry exactly; ``q = 1`` gives the deck's stations.
    """
    q = check_refine("disc_refine", q)
    r0, t0 = disc_radii_m(), disc_thickness_m()
    radii = np.concatenate([np.linspace(a, b, q + 1)[:-1] for a, b in zip(r0[:-1], r0[1:])]
                           + [r0[-1:]])
    return radii, np.repeat(t0, q)


def refined_disc_mesh(q: int, E_pa=None, rho=None):
    """The thesis disc with q x 60 segments and q x 5 rings, and its parent weights.

    Returns ``(mesh, refinement)``: ``mesh`` as :func:`disc_mesh` (node ids
    20010 + 100 k + 2 j on the refined grid), ``refinement`` a
    :class:`squeal.fe.refine.Refinement` whose ``W`` holds the bilinear
    weights in (r, theta) of each refined node on the four deck nodes of its
    parent segment (None for ``q = 1``, when ``mesh`` is the deck's).
    """
    q = check_refine("disc_refine", q)
    if q == 1:
        return disc_mesh(E_pa=E_pa, rho=rho), None
    radii, thick = refined_disc_stations(q)
    mesh = disc_mesh(radii, thick, 60 * q, E_pa, None, rho)
    n0, j0 = 60, disc_radii_m().size
    nr = radii.size
    k, j = np.divmod(np.arange(mesh.n_nodes), nr)          # refined (segment, station)
    ka, t = np.divmod(k, q)
    ja, u = np.divmod(j, q)
    t, u = t / q, u / q
    jb = np.minimum(ja + 1, j0 - 1)
    rows, cols, vals = [], [], []
    for kk, wt in ((ka, 1 - t), ((ka + 1) % n0, t)):
        for jj, wu in ((ja, 1 - u), (jb, u)):
            rows.append(np.arange(mesh.n_nodes))
            cols.append(kk * j0 + jj)
            vals.append(wt * wu)
    W = sp.csr_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))),
                      shape=(mesh.n_nodes, n0 * j0))
    W.eliminate_zeros()
    parent_ids = disc_mesh().node_ids
    return mesh, Refinement(mesh, parent_ids, W)
