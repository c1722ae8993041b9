r"""Linear springs (ANSYS COMBIN14 analogue, no damping).

The thesis supports the pads on the caliper with COMBIN14 springs between the
abutment nodes and fully constrained ground nodes (Appendix II, SUBPAD1,
``R,4,1.2E6``).

Two-node spring along a unit direction d (global Cartesian):

.. math::  K_e = k \begin{bmatrix} d d^T & -d d^T \\ -d d^T & d d^T \end{bmatrix},

DOFs (ux, uy, uz) of node 1 then node 2 (COMBIN14 KEYOPT(2) = 0, 3-D
longitudinal; the direction defaults to the line joining the nodes).
Grounded spring: K_e = k d d^T on one node.

A spring acting on one named nodal DOF (COMBIN14 KEYOPT(2) = 1..6, in the
*nodal* coordinate system, i.e. after NROTAT) is simply k [[1, -1], [-1, 1]]
between the two DOFs (or k on one DOF); it is assembled by
:mod:`squeal.fe.assembly` directly in nodal coordinates.
"""

from __future__ import annotations

import numpy as np

__all__ = ["spring_direction", "spring_matrices", "ground_spring_matrices",
           "dof_spring_matrices"]


def spring_direction(X, direction=None):
    """Unit directions (n, 3): the given ones, or node 1 -> node 2 of X (n, 2, 3)."""
    if direction is not None:
        d = np.asarray(direction, float)
        return d / np.linalg.norm(d, axis=-1, keepdims=True)
    X = np.asarray(X, float)
    d = X[:, 1] - X[:, 0]
    L = np.linalg.norm(d, axis=1)
    if np.any(L <= 0):
        raise ValueError("direction: coincident spring nodes need an explicit direction")
    return d / L[:, None]


def spring_matrices(k, direction):
    """Two-node spring stiffness (n, 6, 6) along unit directions (n, 3)."""
    k = np.asarray(k, float)
    d = np.asarray(direction, float)
    dd = np.einsum("ni,nj->nij", d, d) * np.broadcast_to(k, d.shape[:1])[:, None, None]
    return np.block([[dd, -dd], [-dd, dd]])


def ground_spring_matrices(k, direction):
    """Grounded spring stiffness (n, 3, 3) = k d d^T."""
    d = np.asarray(direction, float)
    k = np.broadcast_to(np.asarray(k, float), d.shape[:1])
    return np.einsum("ni,nj->nij", d, d) * k[:, None, None]


def dof_spring_matrices(k, n_nodes=2):
    """Spring on one DOF: (n, 2, 2) = k [[1, -1], [-1, 1]] or (n, 1, 1) = k."""
    k = np.atleast_1d(np.asarray(k, float))
    if n_nodes == 1:
        return k[:, None, None].copy()
    return k[:, None, None] * np.array([[1.0, -1.0], [-1.0, 1.0]])
