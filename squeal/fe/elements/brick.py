r"""Eight-node brick with incompatible modes (ANSYS STIF45 analogue, thesis §4.4.1).

The thesis pads are meshed with ANSYS STIF45 8-node isoparametric bricks,
several of them degenerate prisms written with repeated nodes
(``I, J, K, K, M, N, O, O``, Appendix II, SUBPAD1/SUBPAD2).

Stiffness
    K = int B^T C B dV, 2x2x2 Gauss, isotropic linear elasticity.  With
    ``extra_shapes='taylor'`` (default) the nine incompatible ("extra")
    displacement shapes u_c += a_{c1}(1-xi^2) + a_{c2}(1-eta^2) + a_{c3}(1-zeta^2)
    (Wilson et al. 1973) are added and condensed statically,
    K = Kuu - Kua Kaa^-1 Kau, with the Taylor-Beresford-Wilson (1976)
    modification: their derivatives are mapped with the centre Jacobian J0 and
    scaled by det J0 / det J, which makes int G dV = 0 so that the
    constant-strain patch test is passed on distorted meshes.  This is the
    "modified extra shape functions" option of ANSYS SOLID45 (KEYOPT(1) = 0).
    ``'wilson'`` keeps the original, unmodified modes (fails the patch test on
    distorted meshes; kept for demonstration); ``None`` is the plain trilinear
    brick.

Degenerate elements (prisms, tetrahedra with repeated nodes)
    The ANSYS theory reference for SOLID45 states that the modified extra
    shape functions are used only when the element has 8 unique nodes; mass and
    stress stiffness always use the plain trilinear functions.  We do the same:
    an element with repeated nodes is the plain trilinear brick with
    coincident nodes (for the prism form ``K = L, O = P`` this is exactly the
    linear wedge, triangle x line), integrated with the same 2x2x2 rule.  The
    Gauss points are interior, so det J does not vanish there for a valid
    prism; a vanishing or sign-changing det J raises ``ValueError``.

Node order
    ANSYS accepts the two faces in either order (I-J-K-L counter-clockwise
    seen from M-N-O-P, or the mirror order); an element with det J < 0 at all
    Gauss points is integrated with |det J|, which gives exactly the matrices
    of the re-ordered element.

Mass
    Consistent, M = rho int N^T N dV with the trilinear functions (exact for
    the volume with 2x2x2 Gauss).

DOFs per node: ux, uy, uz (global axes).
"""

from __future__ import annotations

import numpy as np

from squeal.fe.elements.quadrature import btdb, gauss_2x2x2, strain_operator, trilinear

__all__ = ["isotropic_3d", "hex8_jacobian", "hex8_strain_operator", "hex8_matrices",
           "repeated_nodes"]

_EXTRA = ("taylor", "wilson", None)


def isotropic_3d(E, nu):
    """Isotropic elasticity matrix (..., 6, 6), Voigt order xx, yy, zz, xy, yz, zx
    (engineering shear strains)."""
    E, nu = np.asarray(E, float), np.asarray(nu, float)
    lam = E * nu / ((1 + nu) * (1 - 2 * nu))
    mu = E / (2 * (1 + nu))
    C = np.zeros(E.shape + (6, 6))
    for i in range(3):
        for j in range(3):
            C[..., i, j] = lam
        C[..., i, i] = lam + 2 * mu
        C[..., 3 + i, 3 + i] = mu
    return C


def hex8_jacobian(X, pts):
    """J (n, p, 3, 3) with J_ab = dx_b / dxi_a, |det J| (n, p), inverse, dN/dx (n, p, 3, 8).

    An element whose Jacobian is negative at every point (faces I-L and M-P
    interchanged: ANSYS accepts both orders) is integrated with |det J|; a
    Jacobian that changes sign or vanishes raises ``ValueError``.
    """
    _, dN = trilinear(pts)
    J = np.einsum("pak,nkb->npab", dN, X)
    det = np.linalg.det(J)
    ok = np.all(det > 0, axis=1) | np.all(det < 0, axis=1)
    if not np.all(ok):
        bad = np.nonzero(~ok)[0]
        raise ValueError("hex8: Jacobian changes sign or vanishes at a Gauss point (self-"
                         "intersecting, badly distorted or wrongly collapsed element) at "
                         f"element positions {bad[:10].tolist()}")
    inv = np.linalg.inv(J)
    return J, np.abs(det), inv, np.einsum("npab,pbk->npak", inv, dN)


def hex8_strain_operator(X, pts):
    """B (n, p, 6, 24) of the compatible trilinear field and det J (n, p)."""
    _, det, _, d = hex8_jacobian(X, pts)
    return strain_operator(d), det


def repeated_nodes(X, rtol=1e-9):
    """True for elements with coincident corner coordinates (degenerate forms)."""
    X = np.asarray(X, float)
    size = np.ptp(X, axis=1).max(axis=1)
    dist = np.linalg.norm(X[:, :, None, :] - X[:, None, :, :], axis=-1)
    iu = np.triu_indices(8, 1)
    return np.any(dist[:, iu[0], iu[1]] <= rtol * size[:, None], axis=1)


def hex8_matrices(X, E, nu, rho, *, extra_shapes="taylor", degenerate=None):
    """Stiffness and mass of 8-node bricks.

    Parameters
    ----------
    X : ndarray, shape (n, 8, 3)
        Node coordinates (m), ANSYS order I..P (bottom face, then top face).
    E, nu, rho : array_like, shape (n,) or scalar
        Young's modulus (Pa), Poisson's ratio, density (kg/m^3).
    extra_shapes : {'taylor', 'wilson', None}
        Incompatible-mode variant (see module docstring).
    degenerate : array_like of bool, shape (n,), optional
        Elements without 8 unique nodes (no extra shapes).  Default: detected
        from coincident coordinates.

    Returns
    -------
    K, M : ndarray, shape (n, 24, 24)
        DOF order per node (ux, uy, uz).
    """
    X = np.asarray(X, float)
    if X.ndim != 3 or X.shape[1:] != (8, 3):
        raise ValueError(f"X: shape must be (n, 8, 3), got {X.shape}")
    if extra_shapes is True:
        extra_shapes = "taylor"
    if extra_shapes is False:
        extra_shapes = None
    if extra_shapes not in _EXTRA:
        raise ValueError(f"extra_shapes: must be one of {_EXTRA}, got {extra_shapes!r}")
    n = X.shape[0]
    E, nu, rho = (np.broadcast_to(np.asarray(v, float), (n,)) for v in (E, nu, rho))
    pts, w = gauss_2x2x2()
    N, _ = trilinear(pts)
    _, det, inv, d = hex8_jacobian(X, pts)
    B = strain_operator(d)
    C = isotropic_3d(E, nu)
    wd = det * w
    K = btdb(wd, B, C, B)
    if extra_shapes is not None:
        deg = repeated_nodes(X) if degenerate is None else np.asarray(degenerate, bool)
        full = ~deg
        if np.any(full):
            dP = np.zeros((8, 3, 3))                     # (point, parent dir, mode)
            for a in range(3):
                dP[:, a, a] = -2 * pts[:, a]
            if extra_shapes == "taylor":
                _, det0, inv0, _ = hex8_jacobian(X[full], np.zeros((1, 3)))
                g = np.einsum("nab,pbm->npam", inv0[:, 0], dP) \
                    * (det0[:, :1] / det[full])[..., None, None]
            else:
                g = np.einsum("npab,pbm->npam", inv[full], dP)
            G = strain_operator(g)                                 # (nf, p, 6, 9)
            Bf, Cf, wf = B[full], C[full], wd[full]
            Kua = btdb(wf, Bf, Cf, G)
            Kaa = btdb(wf, G, Cf, G)
            K[full] -= Kua @ np.linalg.solve(Kaa, np.swapaxes(Kua, 1, 2))
    NN = np.einsum("np,pa,pb->nab", wd, N, N)
    M = np.einsum("nab,ij->naibj", rho[:, None, None] * NN, np.eye(3)).reshape(n, 24, 24)
    return 0.5 * (K + np.swapaxes(K, 1, 2)), M
