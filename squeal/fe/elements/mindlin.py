r"""Four-node flat shell with transverse shear (Mindlin-Reissner plate, MITC4 shear), 6 DOF per node.

The thin (Kirchhoff) shell of :mod:`squeal.fe.elements.shell` has no
transverse shear deformation; for a thick disc (thickness / radial width
0.1-0.2) that makes the higher nodal-diameter modes several per cent too
stiff.  This element keeps the membrane, drilling and mass parts of that
shell and replaces the plate part by the Mindlin-Reissner plate with the
MITC4 assumed transverse shear strains of Bathe & Dvorkin (1985), which
removes shear locking:

section rotations
    :math:`u = z\,\beta_x,\ v = z\,\beta_y` with :math:`\beta_x = r_y`,
    :math:`\beta_y = -r_x` (rotations about the local axes, so that a Kirchhoff
    motion :math:`\beta = -\nabla w` is :math:`w_{,x} = -r_y,\ w_{,y} = r_x`, as
    in the thin shell); :math:`w, \beta` bilinear.
bending
    :math:`\kappa = (\beta_{x,x},\ \beta_{y,y},\ \beta_{x,y} + \beta_{y,x})`,
    energy :math:`\tfrac12\int \kappa^T D_b \kappa\,dA`,
    :math:`D_b = \frac{E t^3}{12(1-\nu^2)}[\dots]`, 2x2 Gauss.
transverse shear (MITC4)
    the covariant shear strains :math:`\tilde\gamma_\xi = w_{,\xi} + \beta\cdot x_{,\xi}`
    and :math:`\tilde\gamma_\eta = w_{,\eta} + \beta\cdot x_{,\eta}` are sampled
    at the edge mid-points (tying points A = (0, -1), C = (0, 1) for
    :math:`\tilde\gamma_\xi`; D = (-1, 0), B = (1, 0) for :math:`\tilde\gamma_\eta`)
    and interpolated linearly across the element,

    .. math::  \tilde\gamma_\xi = \tfrac12(1-\eta)\tilde\gamma_\xi^A + \tfrac12(1+\eta)\tilde\gamma_\xi^C,
               \qquad
               \tilde\gamma_\eta = \tfrac12(1-\xi)\tilde\gamma_\eta^D + \tfrac12(1+\xi)\tilde\gamma_\eta^B,

    then :math:`\gamma = (\gamma_{xz}, \gamma_{yz}) = J^{-1}\tilde\gamma` and the
    shear energy is :math:`\tfrac12\int \gamma^T \kappa_s G t\,\gamma\,dA`
    (shear correction :math:`\kappa_s = 5/6`), 2x2 Gauss.  Along each edge the
    sampled strain is the exact edge average, so a constant-curvature
    (Kirchhoff) field has zero shear: the bending patch test is passed and
    the element does not lock as t -> 0.
membrane, drilling, mass
    as :func:`squeal.fe.elements.shell.shell_matrices`: bilinear membrane with
    condensed incompatible modes, drilling penalty :math:`\alpha G t A`,
    consistent mass :math:`\rho t\int N N^T dA` and rotary inertia
    :math:`\rho t^3/12\int N N^T dA` (on by default: Mindlin plate theory
    includes it).

Nodal DOFs (global frame, per node): ux, uy, uz, rx, ry, rz.
"""

from __future__ import annotations

import numpy as np

from squeal.fe.elements.quadrature import bilinear, btdb, gauss_2x2
from squeal.fe.elements.shell import (
    drilling_stiffness,
    membrane_stiffness,
    rigid_body_projection,
    shell_frames,
    shell_mass,
)

__all__ = ["mindlin_bending_stiffness", "mindlin_shear_operator", "mindlin_shell_matrices",
           "SHEAR_FACTOR"]

#: Transverse shear correction factor (Mindlin's pi^2 / 12 is within 1.3 %; 5/6 as Reissner).
SHEAR_FACTOR = 5.0 / 6.0

#: Tying points of MITC4: A, C sample gamma_xi; D, B sample gamma_eta.
_TYING = np.array([[0.0, -1.0], [0.0, 1.0], [-1.0, 0.0], [1.0, 0.0]])


def _jac(xy, pts):
    """J (n, p, 2, 2) with J_ab = dx_b / dxi_a, det (n, p), inverse, parent dN (p, 2, 4)."""
    N, dN = bilinear(pts)
    J = np.einsum("pak,nkb->npab", dN, xy)
    det = J[..., 0, 0] * J[..., 1, 1] - J[..., 0, 1] * J[..., 1, 0]
    if np.any(det <= 0):
        bad = np.unique(np.nonzero(det <= 0)[0])
        raise ValueError("mindlin4: non-positive Jacobian (inverted or non-convex quad) in "
                         f"elements at positions {bad[:10].tolist()}")
    return J, det, np.linalg.inv(J), N, dN


def _bending_operator(xy, pts):
    """B_b (n, p, 3, 12) for DOFs (w, rx, ry) x 4: kappa = (bx,x, by,y, bx,y + by,x)."""
    _, det, inv, _, dN = _jac(xy, pts)
    d = np.einsum("npab,pbk->npak", inv, dN)                     # (n, p, 2, 4)
    n, p = det.shape
    B = np.zeros((n, p, 3, 4, 3))
    B[..., 0, :, 2] = d[..., 0, :]                              # bx = ry
    B[..., 1, :, 1] = -d[..., 1, :]                             # by = -rx
    B[..., 2, :, 2] = d[..., 1, :]
    B[..., 2, :, 1] = -d[..., 0, :]
    return B.reshape(n, p, 3, 12), det


def mindlin_shear_operator(xy, pts):
    r"""MITC4 transverse shear operator B_s (n, p, 2, 12), DOFs (w, rx, ry) x 4, local frame.

    :math:`(\gamma_{xz}, \gamma_{yz}) = B_s\,q` at the parent points ``pts`` (module
    docstring); also returns det J (n, p).

    Examples
    --------
    >>> xy = np.array([[[-1., -1.], [1., -1.], [1., 1.], [-1., 1.]]])
    >>> q = np.tile([0.0, 0.0, 1.0], 4)        # beta_x = 1, w = 0: gamma_xz = 1
    >>> (mindlin_shear_operator(xy, np.zeros((1, 2)))[0][0, 0] @ q).round(12).tolist()
    [1.0, 0.0]
    """
    n = xy.shape[0]
    Jt, _, _, Nt, dNt = _jac(xy, _TYING)                         # (n, 4, 2, 2), (4, 4), (4, 2, 4)
    # covariant strain at each tying point t, in direction a(t): row over (node, [w, rx, ry])
    cov = np.zeros((n, 4, 4, 3))
    for t, a in enumerate((0, 0, 1, 1)):
        g = Jt[:, t, a, :]                                       # x_{,a} (n, 2)
        cov[:, t, :, 0] = dNt[t, a, :]
        cov[:, t, :, 2] = Nt[t][None, :] * g[:, 0:1]             # beta_x g_x, beta_x = ry
        cov[:, t, :, 1] = -Nt[t][None, :] * g[:, 1:2]            # beta_y g_y, beta_y = -rx
    cov = cov.reshape(n, 4, 12)
    pts = np.atleast_2d(pts)
    xi, eta = pts[:, 0], pts[:, 1]
    gx = 0.5 * (1 - eta)[None, :, None] * cov[:, None, 0] + 0.5 * (1 + eta)[None, :, None] * cov[:, None, 1]
    ge = 0.5 * (1 - xi)[None, :, None] * cov[:, None, 2] + 0.5 * (1 + xi)[None, :, None] * cov[:, None, 3]
    _, det, inv, _, _ = _jac(xy, pts)
    G = np.stack([gx, ge], axis=2)                               # (n, p, 2, 12) covariant
    return np.einsum("npab,npbj->npaj", inv, G), det


def mindlin_bending_stiffness(xy, E, nu, t, shear_factor=SHEAR_FACTOR):
    """Mindlin plate stiffness (n, 12, 12), DOFs (w, rx, ry) x 4: bending + MITC4 shear.

    Examples
    --------
    >>> xy = np.array([[[-1., -1.], [1., -1.], [1., 1.], [-1., 1.]]])
    >>> K = mindlin_bending_stiffness(xy, 200e9, 0.3, 0.01)
    >>> int(np.sum(np.linalg.eigvalsh(K[0]) < 1e-9 * K[0].max()))   # w, rx, ry rigid motions
    3
    """
    pts, w = gauss_2x2()
    E, nu, t = (np.asarray(v, float) for v in (E, nu, t))
    f = E / (1 - nu**2)
    C = np.zeros(np.broadcast(E, nu).shape + (3, 3))
    C[..., 0, 0] = C[..., 1, 1] = f
    C[..., 0, 1] = C[..., 1, 0] = f * nu
    C[..., 2, 2] = f * (1 - nu) / 2
    n = xy.shape[0]
    Db = np.broadcast_to(C * (t**3 / 12.0)[..., None, None], (n, 3, 3))
    Bb, det = _bending_operator(xy, pts)
    Gs = np.broadcast_to((shear_factor * E / (2 * (1 + nu)) * t)[..., None, None] * np.eye(2),
                         (n, 2, 2))
    Bs, _ = mindlin_shear_operator(xy, pts)
    return btdb(det * w, Bb, np.ascontiguousarray(Db)) + btdb(det * w, Bs, np.ascontiguousarray(Gs))


def _to_global(Kl, R):
    """T^T K T with T = blockdiag(R) over the 8 three-component blocks."""
    n = Kl.shape[0]
    K5 = Kl.reshape(n, 8, 3, 8, 3)
    return np.einsum("nki,nakbl,nlj->naibj", R, K5, R, optimize=True).reshape(n, 24, 24)


def mindlin_shell_matrices(X, E, nu, rho, t, *, incompatible=True, drilling=1e-3,
                           rotary_inertia=True, shear_factor=SHEAR_FACTOR):
    """Stiffness and mass of flat 4-node Mindlin (MITC4) shells in global coordinates.

    Parameters
    ----------
    X : ndarray, shape (n, 4, 3)
        Node coordinates (m), in order around the element.
    E, nu, rho, t : array_like, shape (n,) or scalar
        Young's modulus (Pa), Poisson's ratio, density (kg/m^3), thickness (m).
    incompatible : bool
        Membrane incompatible modes (as the thin shell).
    drilling : float
        alpha of the drilling penalty (>= 0).
    rotary_inertia : bool
        rho t^3 / 12 rotary inertia of the two section rotations.
    shear_factor : float
        Transverse shear correction factor, 0 < k <= 1 (default 5/6).

    Returns
    -------
    K, M : ndarray, shape (n, 24, 24)
        DOF order per node (ux, uy, uz, rx, ry, rz), global axes.

    Examples
    --------
    >>> X = np.array([[[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]], float)
    >>> K, M = mindlin_shell_matrices(X, 200e9, 0.3, 7800.0, 0.05)
    >>> int(np.sum(np.linalg.eigvalsh(K[0]) < 1e-8 * K[0].max()))   # rigid-body modes
    6
    """
    X = np.asarray(X, float)
    if X.ndim != 3 or X.shape[1:] != (4, 3):
        raise ValueError(f"X: shape must be (n, 4, 3), got {X.shape}")
    if drilling < 0:
        raise ValueError("drilling: must be >= 0")
    if not 0 < shear_factor <= 1:
        raise ValueError(f"shear_factor: must lie in (0, 1], got {shear_factor!r}")
    n = X.shape[0]
    E, nu, rho, t = (np.broadcast_to(np.asarray(v, float), (n,)) for v in (E, nu, rho, t))
    R, xy, warp = shell_frames(X)
    Kl = np.zeros((n, 4, 6, 4, 6))
    Kl[:, :, :2, :, :2] += membrane_stiffness(xy, E, nu, t, incompatible).reshape(n, 4, 2, 4, 2)
    Kl[:, :, 2:5, :, 2:5] += mindlin_bending_stiffness(xy, E, nu, t, shear_factor).reshape(
        n, 4, 3, 4, 3)
    if drilling > 0:
        Kd = drilling_stiffness(xy, E, nu, t, drilling).reshape(n, 4, 3, 4, 3)
        sel = [0, 1, 5]
        for a, ia in enumerate(sel):
            for b, ib in enumerate(sel):
                Kl[:, :, ia, :, ib] += Kd[:, :, a, :, b]
    K = _to_global(Kl.reshape(n, 24, 24), R)
    M = _to_global(shell_mass(xy, rho, t, rotary_inertia), R)
    warped = warp > 1e-10
    if np.any(warped):
        K[warped] = rigid_body_projection(K[warped], X[warped])
    return 0.5 * (K + np.swapaxes(K, 1, 2)), 0.5 * (M + np.swapaxes(M, 1, 2))
