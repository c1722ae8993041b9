"""Shared quadrature and shape-function helpers for the quadrilateral and brick elements."""

from __future__ import annotations

import numpy as np

__all__ = ["GAUSS2", "QUAD_CORNERS", "HEX_CORNERS", "bilinear", "trilinear", "btdb", "strain_operator", "gauss_2x2",
           "gauss_2x2x2"]

#: Two-point Gauss abscissae (weights 1).
GAUSS2 = np.array([-1.0, 1.0]) / np.sqrt(3.0)

#: Parent coordinates of the 4 corners of a quadrilateral (counter-clockwise).
QUAD_CORNERS = np.array([[-1, -1], [1, -1], [1, 1], [-1, 1]], float)

#: Parent coordinates of the 8 corners of a brick (ANSYS / VTK / Abaqus order).
HEX_CORNERS = np.array([[-1, -1, -1], [1, -1, -1], [1, 1, -1], [-1, 1, -1],
                        [-1, -1, 1], [1, -1, 1], [1, 1, 1], [-1, 1, 1]], float)


def gauss_2x2():
    """Points (4, 2) and weights (4,) of the 2x2 Gauss rule on [-1, 1]^2."""
    xi, eta = np.meshgrid(GAUSS2, GAUSS2, indexing="ij")
    return np.stack([xi.ravel(), eta.ravel()], axis=1), np.ones(4)


def gauss_2x2x2():
    """Points (8, 3) and weights (8,) of the 2x2x2 Gauss rule on [-1, 1]^3."""
    a, b, c = np.meshgrid(GAUSS2, GAUSS2, GAUSS2, indexing="ij")
    return np.stack([a.ravel(), b.ravel(), c.ravel()], axis=1), np.ones(8)


def bilinear(pts):
    """Bilinear shape functions N (p, 4) and parent derivatives dN (p, 2, 4)."""
    pts = np.atleast_2d(pts)
    xi, eta = pts[:, :1], pts[:, 1:2]
    a, b = QUAD_CORNERS[:, 0], QUAD_CORNERS[:, 1]
    N = 0.25 * (1 + xi * a) * (1 + eta * b)
    dN = np.stack([0.25 * a * (1 + eta * b), 0.25 * b * (1 + xi * a)], axis=1)
    return N, dN


def trilinear(pts):
    """Trilinear shape functions N (p, 8) and parent derivatives dN (p, 3, 8)."""
    pts = np.atleast_2d(pts)
    xi, eta, zeta = pts[:, :1], pts[:, 1:2], pts[:, 2:3]
    a, b, c = HEX_CORNERS.T
    fa, fb, fc = 1 + xi * a, 1 + eta * b, 1 + zeta * c
    N = 0.125 * fa * fb * fc
    dN = np.stack([0.125 * a * fb * fc, 0.125 * b * fa * fc, 0.125 * c * fa * fb], axis=1)
    return N, dN


def btdb(wd, B, C, G=None):
    """sum_p wd_p B_p^T C G_p for stacks B (n, p, a, i), C (n, a, b), G (n, p, b, j).

    ``G`` defaults to ``B``; implemented with batched matrix products.
    """
    G = B if G is None else G
    n, p, a, i = B.shape
    CG = np.matmul(C[:, None], G)                          # (n, p, a, j)
    Bw = (B * wd[:, :, None, None]).transpose(0, 3, 1, 2).reshape(n, i, p * a)
    return np.matmul(Bw, CG.reshape(n, p * a, -1))


def strain_operator(d):
    """Strain-displacement operator B (..., 6, 3m) from gradients d (..., 3, m) of m shape functions.

    Voigt order (xx, yy, zz, xy, yz, zx) with engineering shear strains; the columns are the
    nodes' (u_x, u_y, u_z) in node order. Shared by the 8- and 20-node bricks.

    Examples
    --------
    >>> strain_operator(np.eye(3)[:, :1]).shape
    (6, 3)
    """
    sh = d.shape[:-2]
    m = d.shape[-1]
    B = np.zeros(sh + (6, m, 3))
    dx, dy, dz = d[..., 0, :], d[..., 1, :], d[..., 2, :]
    B[..., 0, :, 0] = dx
    B[..., 1, :, 1] = dy
    B[..., 2, :, 2] = dz
    B[..., 3, :, 0] = dy
    B[..., 3, :, 1] = dx
    B[..., 4, :, 1] = dz
    B[..., 4, :, 2] = dy
    B[..., 5, :, 0] = dz
    B[..., 5, :, 2] = dx
    return B.reshape(sh + (6, 3 * m))
