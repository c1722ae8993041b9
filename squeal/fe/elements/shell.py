r"""Four-node flat shell element, 6 DOF per node (ANSYS STIF63 analogue, thesis §4.3.1).

The thesis's simplified disc is built from ANSYS STIF63 elastic thin shells.
This element is the classical flat-facet combination of

membrane
    bilinear u, v with the four Wilson incompatible modes (1 - xi^2),
    (1 - eta^2) in each direction, in the Taylor-Beresford-Wilson form (the
    mode derivatives use the centre Jacobian, scaled by det J0 / det J, so the
    constant-strain patch test is passed on distorted meshes), condensed
    statically.  ``incompatible=False`` gives the plain bilinear membrane.
plate bending
    Discrete Kirchhoff quadrilateral (DKQ, Batoz & Ben Tahar 1982): the
    slopes g = (w_x, w_y) are interpolated with 8-node serendipity functions;
    at the corners they equal the nodal slopes, at each mid-side k between
    corners i -> j (length L, unit tangent t)

    .. math::  g_k = \frac{3}{2L}(w_j - w_i)\,t + (\tfrac12 I - \tfrac34 t t^T)(g_i + g_j),

    which states that w is cubic along the edge (Hermite, tangential slope at
    the mid-side) and the normal slope varies linearly.  Curvatures
    kappa = (g_x,x, g_y,y, g_x,y + g_y,x), bending energy
    1/2 int kappa^T D_b kappa dA with D_b = E t^3 / (12 (1 - nu^2)) [...];
    2x2 Gauss.  Thin (Kirchhoff) theory: no transverse shear deformation,
    as in STIF63.
drilling
    a small penalty tying the normal rotation rz at each corner to the
    membrane in-plane rotation omega = (v_x - u_y)/2 evaluated there:
    energy 1/2 (k_d / 4) sum_i (rz_i - omega_i)^2 with k_d = alpha G t A
    (default alpha = 1e-3).  Rigid rotations cost nothing, so a free element
    keeps exactly six zero-energy modes.

Nodal DOFs (per node, in the element's global frame): ux, uy, uz, rx, ry, rz
(rotations about the global axes, right-hand rule).  Slopes relate to the
local rotations by w_x = -ry, w_y = rx.

Mass (consistent with the bilinear interpolation): translations
rho t int N N^T dA for u, v, w; rotary inertia rho t^3/12 int N N^T dA for
the two in-plane-axis rotations (``rotary_inertia=True``); none for the
drilling rotation, so M is positive semi-definite.  Kirchhoff plate theory
(and the analytical solutions in :mod:`squeal.physics.analytic`) neglect rotary
inertia; pass ``rotary_inertia=False`` to compare with them.

Each element is flat in its own frame: e3 along the cross product of the
diagonals, e1 along side 1-2 projected on the element plane.  A warped
element is projected on that plane; its global stiffness is then made exactly
invariant under rigid motions of the true (warped) nodes with the projector
P = I - Psi (Psi^T Psi)^-1 Psi^T (Rankin & Nour-Omid 1988).  The disc is flat,
so this only matters for other geometries.
"""

from __future__ import annotations

import numpy as np

from squeal.fe.elements.quadrature import QUAD_CORNERS, bilinear, btdb, gauss_2x2

__all__ = [
    "shell_frames",
    "membrane_stiffness",
    "bending_stiffness",
    "drilling_stiffness",
    "dkq_curvature_operator",
    "membrane_strain_operator",
    "shell_mass",
    "shell_matrices",
    "rigid_body_projection",
]

_EDGES = np.array([[0, 1], [1, 2], [2, 3], [3, 0]])


def shell_frames(X):
    """Element frames and local coordinates of flat 4-node shells.

    Parameters
    ----------
    X : ndarray, shape (n, 4, 3)
        Global node coordinates.

    Returns
    -------
    R : ndarray, shape (n, 3, 3)
        Rows e1, e2, e3 (global components); local = R @ global.
    xy : ndarray, shape (n, 4, 2)
        In-plane local coordinates about the centroid.
    warp : ndarray, shape (n,)
        Out-of-plane offset of the nodes divided by the element size.
    """
    X = np.asarray(X, float)
    e3 = np.cross(X[:, 2] - X[:, 0], X[:, 3] - X[:, 1])
    n3 = np.linalg.norm(e3, axis=1)
    if np.any(n3 <= 0):
        raise ValueError("shell4: degenerate element (zero area) in X")
    e3 /= n3[:, None]
    d12 = X[:, 1] - X[:, 0]
    e1 = d12 - np.sum(d12 * e3, axis=1)[:, None] * e3
    e1 /= np.linalg.norm(e1, axis=1)[:, None]
    e2 = np.cross(e3, e1)
    R = np.stack([e1, e2, e3], axis=1)
    rel = X - X.mean(axis=1, keepdims=True)
    loc = np.einsum("nij,naj->nai", R, rel)
    size = np.sqrt(0.5 * n3)
    return R, loc[:, :, :2], np.abs(loc[:, :, 2]).max(axis=1) / size


def _jacobian(xy, dN):
    """J (n, p, 2, 2), det (n, p), dN/dx (n, p, 2, 4) for a bilinear map."""
    J = np.einsum("pak,nkb->npab", dN, xy)
    det = J[..., 0, 0] * J[..., 1, 1] - J[..., 0, 1] * J[..., 1, 0]
    if np.any(det <= 0):
        bad = np.unique(np.nonzero(det <= 0)[0])
        raise ValueError(f"shell4: non-positive Jacobian (inverted or non-convex quad) "
                         f"in elements at positions {bad[:10].tolist()}")
    inv = np.stack([np.stack([J[..., 1, 1], -J[..., 0, 1]], -1),
                    np.stack([-J[..., 1, 0], J[..., 0, 0]], -1)], -2) / det[..., None, None]
    dNdx = np.einsum("npab,pbk->npak", inv, dN)
    return J, det, inv, dNdx


def _plane_stress(E, nu):
    E, nu = np.asarray(E, float), np.asarray(nu, float)
    f = E / (1 - nu**2)
    C = np.zeros(E.shape + (3, 3))
    C[..., 0, 0] = C[..., 1, 1] = f
    C[..., 0, 1] = C[..., 1, 0] = f * nu
    C[..., 2, 2] = f * (1 - nu) / 2
    return C


def membrane_strain_operator(xy, pts):
    """Membrane B (n, p, 3, 8) for DOFs (u1, v1, ..., u4, v4) at parent points pts."""
    _, dN = bilinear(pts)
    _, det, _, d = _jacobian(xy, dN)
    n, p = det.shape
    B = np.zeros((n, p, 3, 8))
    B[..., 0, 0::2] = d[..., 0, :]
    B[..., 1, 1::2] = d[..., 1, :]
    B[..., 2, 0::2] = d[..., 1, :]
    B[..., 2, 1::2] = d[..., 0, :]
    return B, det


def membrane_stiffness(xy, E, nu, t, incompatible=True):
    """Membrane stiffness (n, 8, 8), DOFs (u1, v1, ..., u4, v4), local frame.

    K = int B^T C B t dA (plane stress), 2x2 Gauss; with ``incompatible`` the
    Taylor-modified Wilson modes are condensed: K = Kuu - Kua Kaa^-1 Kau.
    """
    pts, w = gauss_2x2()
    B, det = membrane_strain_operator(xy, pts)
    C = _plane_stress(E, nu) * np.asarray(t, float)[..., None, None]
    wd = det * w
    K = btdb(wd, B, C, B)
    if not incompatible:
        return K
    # incompatible modes P1 = 1 - xi^2, P2 = 1 - eta^2, derivatives with J0
    _, dN0 = bilinear(np.zeros((1, 2)))
    _, det0, inv0, _ = _jacobian(xy, dN0)
    dP = np.zeros((4, 2, 2))                     # (point, parent dir, mode)
    dP[:, 0, 0] = -2 * pts[:, 0]
    dP[:, 1, 1] = -2 * pts[:, 1]
    dPdx = np.einsum("nab,pbm->npam", inv0[:, 0], dP) * (det0[:, :1] / det)[..., None, None]
    G = np.zeros(B.shape[:2] + (3, 4))
    G[..., 0, 0:2] = dPdx[..., 0, :]
    G[..., 1, 2:4] = dPdx[..., 1, :]
    G[..., 2, 0:2] = dPdx[..., 1, :]
    G[..., 2, 2:4] = dPdx[..., 0, :]
    Kua = btdb(wd, B, C, G)
    Kaa = btdb(wd, G, C, G)
    return K - Kua @ np.linalg.solve(Kaa, np.swapaxes(Kua, 1, 2))


def _serendipity(pts):
    """8-node serendipity parent derivatives dS (p, 2, 8)."""
    pts = np.atleast_2d(pts)
    x, y = pts[:, 0:1], pts[:, 1:2]
    a, b = QUAD_CORNERS[:, 0], QUAD_CORNERS[:, 1]
    dc_x = 0.25 * a * (1 + y * b) * (2 * x * a + y * b)
    dc_y = 0.25 * b * (1 + x * a) * (x * a + 2 * y * b)
    x, y = x[:, 0], y[:, 0]
    dm_x = np.stack([-x * (1 - y), 0.5 * (1 - y**2), -x * (1 + y), -0.5 * (1 - y**2)], 1)
    dm_y = np.stack([-0.5 * (1 - x**2), -y * (1 + x), 0.5 * (1 - x**2), -y * (1 - x)], 1)
    return np.stack([np.hstack([dc_x, dm_x]), np.hstack([dc_y, dm_y])], axis=1)


def _dkq_slope_map(xy):
    """A (n, 16, 12): slopes (g_x, g_y) at the 8 serendipity nodes from (w, rx, ry) x 4."""
    n = xy.shape[0]
    A = np.zeros((n, 8, 2, 4, 3))
    for i in range(4):                          # corners: g_x = -ry, g_y = rx
        A[:, i, 0, i, 2] = -1.0
        A[:, i, 1, i, 1] = 1.0
    for k, (i, j) in enumerate(_EDGES):
        d = xy[:, j] - xy[:, i]
        L = np.linalg.norm(d, axis=1)
        tv = d / L[:, None]
        P = 0.5 * np.eye(2) - 0.75 * np.einsum("na,nb->nab", tv, tv)   # acts on g_i + g_j
        c = 1.5 / L[:, None] * tv
        A[:, 4 + k, :, j, 0] += c
        A[:, 4 + k, :, i, 0] -= c
        for m in (i, j):
            A[:, 4 + k, :, m, 2] += -P[:, :, 0]     # g_x = -ry
            A[:, 4 + k, :, m, 1] += P[:, :, 1]      # g_y = rx
    return A.reshape(n, 16, 12)


def dkq_curvature_operator(xy, pts):
    """DKQ curvature operator B_b (n, p, 3, 12) for DOFs (w, rx, ry) x 4, local frame.

    kappa = (w_xx, w_yy, 2 w_xy) in the discrete-Kirchhoff sense.
    """
    _, dN = bilinear(pts)
    _, det, inv, _ = _jacobian(xy, dN)
    dS = np.einsum("npab,pbk->npak", inv, _serendipity(pts))   # (n, p, 2, 8)
    n, p = det.shape
    Bg = np.zeros((n, p, 3, 8, 2))
    Bg[..., 0, :, 0] = dS[..., 0, :]
    Bg[..., 1, :, 1] = dS[..., 1, :]
    Bg[..., 2, :, 0] = dS[..., 1, :]
    Bg[..., 2, :, 1] = dS[..., 0, :]
    return np.einsum("npck,nkj->npcj", Bg.reshape(n, p, 3, 16), _dkq_slope_map(xy)), det


def bending_stiffness(xy, E, nu, t):
    """DKQ bending stiffness (n, 12, 12), DOFs (w1, rx1, ry1, ..., w4, rx4, ry4)."""
    pts, w = gauss_2x2()
    B, det = dkq_curvature_operator(xy, pts)
    t = np.asarray(t, float)
    Db = _plane_stress(E, nu) * (t**3 / 12.0)[..., None, None]
    return btdb(det * w, B, Db, B)


def drilling_stiffness(xy, E, nu, t, alpha=1e-3):
    """Drilling penalty (n, 12, 12), DOFs (u1, v1, rz1, ..., u4, v4, rz4).

    Energy 1/2 (k_d/4) sum_i (rz_i - omega_i)^2, omega_i = (v_x - u_y)/2 of the
    bilinear field at corner i, k_d = alpha G t A.
    """
    _, dN = bilinear(QUAD_CORNERS)
    _, det, _, d = _jacobian(xy, dN)                    # (n, 4 corners, 2, 4)
    n = xy.shape[0]
    c = np.zeros((n, 4, 4, 3))                          # (corner, node, [u, v, rz])
    c[..., 0] = 0.5 * d[:, :, 1, :]                     # -(-u_y / 2)
    c[..., 1] = -0.5 * d[:, :, 0, :]
    c[:, np.arange(4), np.arange(4), 2] = 1.0
    c = c.reshape(n, 4, 12)
    pts, w = gauss_2x2()
    _, dNg = bilinear(pts)
    area = np.einsum("np,p->n", _jacobian(xy, dNg)[1], w)
    G = np.asarray(E, float) / (2 * (1 + np.asarray(nu, float)))
    kd = alpha * G * np.asarray(t, float) * area / 4.0
    return kd[:, None, None] * np.einsum("nci,ncj->nij", c, c)


def shell_mass(xy, rho, t, rotary_inertia=True):
    """Consistent mass (n, 24, 24) in the local frame, DOFs (u, v, w, rx, ry, rz) x 4."""
    pts, w = gauss_2x2()
    N, dN = bilinear(pts)
    det = _jacobian(xy, dN)[1]
    NN = np.einsum("np,pa,pb->nab", det * w, N, N)       # int N N^T dA
    rho, t = np.asarray(rho, float), np.asarray(t, float)
    n = xy.shape[0]
    M = np.zeros((n, 4, 6, 4, 6))
    m_t = (rho * t)[:, None, None] * NN
    for c in range(3):
        M[:, :, c, :, c] = m_t
    if rotary_inertia:
        m_r = (rho * t**3 / 12.0)[:, None, None] * NN
        for c in (3, 4):
            M[:, :, c, :, c] = m_r
    return M.reshape(n, 24, 24)


def rigid_body_projection(K, X):
    """P^T K P with P = I - Psi (Psi^T Psi)^-1 Psi^T, Psi the 6 rigid motions of the nodes X.

    Restores exact rigid-body invariance of flat-projected *warped* elements
    (Rankin & Nour-Omid's projector); for flat elements K Psi = 0 already and
    the projection changes nothing.  K (n, 24, 24) global, X (n, 4, 3).
    """
    n = X.shape[0]
    rel = X - X.mean(axis=1, keepdims=True)
    Psi = np.zeros((n, 4, 6, 6))
    eye = np.eye(3)
    for j in range(3):
        Psi[:, :, j, j] = 1.0
        Psi[:, :, 0:3, 3 + j] = np.cross(eye[j], rel)
        Psi[:, :, 3 + j, 3 + j] = 1.0
    Psi = Psi.reshape(n, 24, 6)
    G = np.swapaxes(Psi, 1, 2) @ Psi
    P = np.eye(24) - Psi @ np.linalg.solve(G, np.swapaxes(Psi, 1, 2))
    return np.swapaxes(P, 1, 2) @ K @ P


def _to_global(Kl, R):
    """T^T K T with T = blockdiag(R) over the 8 three-component blocks."""
    n = Kl.shape[0]
    K5 = Kl.reshape(n, 8, 3, 8, 3)
    return np.einsum("nki,nakbl,nlj->naibj", R, K5, R, optimize=True).reshape(n, 24, 24)


def shell_matrices(X, E, nu, rho, t, *, incompatible=True, drilling=1e-3,
                   rotary_inertia=True):
    """Stiffness and mass of flat 4-node shells in global coordinates.

    Parameters
    ----------
    X : ndarray, shape (n, 4, 3)
        Node coordinates (m), nodes in order around the element.
    E, nu, rho, t : array_like, shape (n,) or scalar
        Young's modulus (Pa), Poisson's ratio, density (kg/m^3), thickness (m).
    incompatible : bool
        Include the membrane incompatible modes (STIF63 default).
    drilling : float
        alpha of the drilling penalty k_d = alpha G t A (>= 0).
    rotary_inertia : bool
        Include rho t^3 / 12 rotary inertia.

    Returns
    -------
    K, M : ndarray, shape (n, 24, 24)
        DOF order per node (ux, uy, uz, rx, ry, rz), global axes.
    """
    X = np.asarray(X, float)
    if X.ndim != 3 or X.shape[1:] != (4, 3):
        raise ValueError(f"X: shape must be (n, 4, 3), got {X.shape}")
    if drilling < 0:
        raise ValueError("drilling: must be >= 0")
    n = X.shape[0]
    E, nu, rho, t = (np.broadcast_to(np.asarray(v, float), (n,)) for v in (E, nu, rho, t))
    R, xy, warp = shell_frames(X)
    Kl = np.zeros((n, 4, 6, 4, 6))
    Km = membrane_stiffness(xy, E, nu, t, incompatible).reshape(n, 4, 2, 4, 2)
    Kl[:, :, :2, :, :2] += Km
    Kb = bending_stiffness(xy, E, nu, t).reshape(n, 4, 3, 4, 3)
    Kl[:, :, 2:5, :, 2:5] += Kb
    if drilling > 0:
        Kd = drilling_stiffness(xy, E, nu, t, drilling).reshape(n, 4, 3, 4, 3)
        sel = [0, 1, 5]
        for a, ia in enumerate(sel):
            for b, ib in enumerate(sel):
                Kl[:, :, ia, :, ib] += Kd[:, :, a, :, b]
    Kl = Kl.reshape(n, 24, 24)
    Ml = shell_mass(xy, rho, t, rotary_inertia)
    K = _to_global(Kl, R)
    M = _to_global(Ml, R)
    warped = warp > 1e-10
    if np.any(warped):
        K[warped] = rigid_body_projection(K[warped], X[warped])
    return 0.5 * (K + np.swapaxes(K, 1, 2)), 0.5 * (M + np.swapaxes(M, 1, 2))
