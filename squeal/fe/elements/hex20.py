r"""Twenty-node serendipity brick (the CalculiX / Abaqus C3D20 element), full 3x3x3 Gauss.

Shape functions on the parent cube :math:`[-1, 1]^3`, corner a at
:math:`(\xi_a, \eta_a, \zeta_a)`:

.. math::  N_a = \tfrac18 (1 + \xi\xi_a)(1 + \eta\eta_a)(1 + \zeta\zeta_a)
               (\xi\xi_a + \eta\eta_a + \zeta\zeta_a - 2),

and for a mid-side node with :math:`\xi_a = 0` (edges along :math:`\xi`)

.. math::  N_a = \tfrac14 (1 - \xi^2)(1 + \eta\eta_a)(1 + \zeta\zeta_a),

likewise for the edges along :math:`\eta` and :math:`\zeta`.  The element is
isoparametric (curved edges through the mid-side nodes are represented).

Stiffness :math:`K = \int B^T C B\,dV` and consistent mass
:math:`M = \rho\int N^T N\,dV`, both with the 27-point (3x3x3) Gauss rule:
this is CalculiX's C3D20 (C3D20R is the 8-point reduced rule, not offered
here).  Isotropic linear elasticity, DOFs per node ux, uy, uz.

Node order (:data:`HEX20_NODES`): the 8 corners as the 8-node brick
(bottom face counter-clockwise seen from the top, then the top face), then
the mid-sides of edges 1-2, 2-3, 3-4, 4-1 (bottom), 5-6, 6-7, 7-8, 8-5 (top),
1-5, 2-6, 3-7, 4-8 (vertical): the Abaqus / CalculiX C3D20 order, which is
also meshio's and VTK's ``hexahedron20`` order.
"""

from __future__ import annotations

import numpy as np

from squeal.fe.elements.brick import isotropic_3d
from squeal.fe.elements.quadrature import HEX_CORNERS, btdb, strain_operator

__all__ = ["HEX20_NODES", "HEX20_EDGES", "gauss_3x3x3", "hex20_shape", "hex20_jacobian",
           "hex20_matrices", "quad8_shape"]

#: Corner pairs of the 12 edges, in the order of the mid-side nodes 9-20.
HEX20_EDGES = np.array([[0, 1], [1, 2], [2, 3], [3, 0], [4, 5], [5, 6], [6, 7], [7, 4],
                        [0, 4], [1, 5], [2, 6], [3, 7]])

#: Parent coordinates of the 20 nodes.
HEX20_NODES = np.vstack([HEX_CORNERS, 0.5 * (HEX_CORNERS[HEX20_EDGES[:, 0]]
                                             + HEX_CORNERS[HEX20_EDGES[:, 1]])])


def gauss_3x3x3():
    """Points (27, 3) and weights (27,) of the 3x3x3 Gauss rule on [-1, 1]^3."""
    x = np.array([-np.sqrt(0.6), 0.0, np.sqrt(0.6)])
    w = np.array([5.0, 8.0, 5.0]) / 9.0
    a, b, c = np.meshgrid(x, x, x, indexing="ij")
    wa, wb, wc = np.meshgrid(w, w, w, indexing="ij")
    return np.stack([a.ravel(), b.ravel(), c.ravel()], 1), (wa * wb * wc).ravel()


def hex20_shape(pts):
    """Shape functions N (p, 20) and parent derivatives dN (p, 3, 20) at points pts (p, 3).

    Examples
    --------
    >>> N, dN = hex20_shape(np.random.default_rng(0).uniform(-1, 1, (5, 3)))
    >>> bool(np.allclose(N.sum(1), 1) and np.allclose(dN.sum(2), 0))
    True
    """
    p = np.atleast_2d(np.asarray(pts, float))
    g = [p[:, k:k + 1] for k in range(3)]                      # (p, 1) each
    c = HEX20_NODES.T                                          # (3, 20)
    N = np.zeros((p.shape[0], 20))
    dN = np.zeros((p.shape[0], 3, 20))
    f = [1 + g[k] * c[k] for k in range(3)]                    # (p, 20)
    corner = np.all(c != 0, axis=0)
    s = g[0] * c[0] + g[1] * c[1] + g[2] * c[2] - 2
    prod = f[0] * f[1] * f[2]
    N[:, corner] = (0.125 * prod * s)[:, corner]
    for k in range(3):
        o = [m for m in range(3) if m != k]
        d = 0.125 * c[k] * f[o[0]] * f[o[1]] * (s + f[k])
        dN[:, k, corner] = d[:, corner]
    for k in range(3):                                         # edges along parent axis k
        sel = (c[k] == 0)
        o = [m for m in range(3) if m != k]
        q = 1 - g[k] ** 2
        N[:, sel] = (0.25 * q * f[o[0]] * f[o[1]])[:, sel]
        dN[:, k, sel] = (-0.5 * g[k] * f[o[0]] * f[o[1]])[:, sel]
        for a, b in ((o[0], o[1]), (o[1], o[0])):
            dN[:, a, sel] = (0.25 * q * c[a] * f[b])[:, sel]
    return N, dN


def quad8_shape(xi, eta):
    """8-node serendipity functions N (m, 8) and derivatives dN (m, 2, 8) on a face.

    Corners in the order (-1, -1), (1, -1), (1, 1), (-1, 1), then the mid-sides
    of edges 1-2, 2-3, 3-4, 4-1 (the face of a 20-node brick).

    Examples
    --------
    >>> N, _ = quad8_shape(np.array([0.0]), np.array([-1.0]))
    >>> (N.round(12) + 0.0).tolist()
    [[0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0]]
    """
    x, y = np.atleast_1d(np.asarray(xi, float))[:, None], np.atleast_1d(np.asarray(eta, float))[:, None]
    a = np.array([-1.0, 1.0, 1.0, -1.0])
    b = np.array([-1.0, -1.0, 1.0, 1.0])
    fa, fb = 1 + x * a, 1 + y * b
    Nc = 0.25 * fa * fb * (x * a + y * b - 1)
    dcx = 0.25 * a * fb * (2 * x * a + y * b)
    dcy = 0.25 * b * fa * (x * a + 2 * y * b)
    x, y = x[:, 0], y[:, 0]
    Nm = 0.5 * np.stack([(1 - x**2) * (1 - y), (1 + x) * (1 - y**2), (1 - x**2) * (1 + y),
                         (1 - x) * (1 - y**2)], 1)
    dmx = np.stack([-x * (1 - y), 0.5 * (1 - y**2), -x * (1 + y), -0.5 * (1 - y**2)], 1)
    dmy = np.stack([-0.5 * (1 - x**2), -y * (1 + x), 0.5 * (1 - x**2), -y * (1 - x)], 1)
    return np.hstack([Nc, Nm]), np.stack([np.hstack([dcx, dmx]), np.hstack([dcy, dmy])], 1)


def hex20_jacobian(X, pts):
    """J (n, p, 3, 3), det J (n, p), dN/dx (n, p, 3, 20); ``ValueError`` if det J <= 0 somewhere."""
    _, dN = hex20_shape(pts)
    J = np.einsum("pak,nkb->npab", dN, X)
    det = np.linalg.det(J)
    if np.any(det <= 0):
        bad = np.unique(np.nonzero(det <= 0)[0])
        raise ValueError("hex20: non-positive Jacobian at an integration point (inverted, badly "
                         f"distorted or wrongly ordered element) at element positions "
                         f"{bad[:10].tolist()}")
    inv = np.linalg.inv(J)
    return J, det, np.einsum("npab,pbk->npak", inv, dN)


def hex20_matrices(X, E, nu, rho):
    """Stiffness and consistent mass of 20-node bricks (C3D20), 3x3x3 Gauss.

    Parameters
    ----------
    X : ndarray, shape (n, 20, 3)
        Node coordinates (m), order of :data:`HEX20_NODES`.
    E, nu, rho : array_like, shape (n,) or scalar
        Young's modulus (Pa), Poisson's ratio, density (kg/m^3).

    Returns
    -------
    K, M : ndarray, shape (n, 60, 60)
        DOF order per node (ux, uy, uz).

    Examples
    --------
    >>> X = HEX20_NODES[None] * 0.5 + 0.5                      # the unit cube
    >>> K, M = hex20_matrices(X, 200e9, 0.3, 7800.0)
    >>> ev = np.linalg.eigvalsh(K[0])
    >>> round(float(M[0].sum()) / 3, 6), int(np.sum(ev < 1e-9 * ev.max()))
    (7800.0, 6)
    """
    X = np.asarray(X, float)
    if X.ndim != 3 or X.shape[1:] != (20, 3):
        raise ValueError(f"X: shape must be (n, 20, 3), got {X.shape}")
    n = X.shape[0]
    E, nu, rho = (np.broadcast_to(np.asarray(v, float), (n,)) for v in (E, nu, rho))
    pts, w = gauss_3x3x3()
    N, _ = hex20_shape(pts)
    _, det, d = hex20_jacobian(X, pts)
    wd = det * w
    K = btdb(wd, strain_operator(d), isotropic_3d(E, nu))
    NN = np.einsum("np,pa,pb->nab", wd, N, N)
    M = np.einsum("nab,ij->naibj", rho[:, None, None] * NN, np.eye(3)).reshape(n, 60, 60)
    return 0.5 * (K + np.swapaxes(K, 1, 2)), M
