"""Verification of the 4-node Mindlin (MITC4) shell: patch tests, rigid modes, mass, plate theory."""

import numpy as np
import pytest
import scipy.linalg as sl
import scipy.sparse.linalg as sla

from squeal.fe.assembly import assemble
from squeal.fe.elements.mindlin import mindlin_shear_operator, mindlin_shell_matrices
from squeal.fe.elements.shell import shell_matrices
from squeal.fe.mesh import Mesh

E, NU, RHO = 200e9, 0.3, 7800.0

# MacNeal-Harder patch: 0.24 x 0.12 rectangle, four interior nodes, five distorted quads
PATCH_XY = np.array([[0, 0], [0.24, 0], [0.24, 0.12], [0, 0.12],
                     [0.04, 0.02], [0.18, 0.03], [0.16, 0.08], [0.08, 0.08]])
PATCH_EL = np.array([[1, 2, 6, 5], [2, 3, 7, 6], [3, 4, 8, 7], [4, 1, 5, 8], [5, 6, 7, 8]])
INTERIOR = np.array([5, 6, 7, 8])


def _rotation(seed):
    q, _ = np.linalg.qr(np.random.default_rng(seed).normal(size=(3, 3)))
    return q * np.sign(np.linalg.det(q))


def _patch(local, R=np.eye(3), t=0.01):
    """Prescribe per-node local (u, v, w, rx, ry, rz) on the boundary, solve the interior."""
    xyz = np.hstack([PATCH_XY, np.zeros((8, 1))]) @ R.T
    m = Mesh(np.arange(1, 9), xyz)
    m.add_block("shell4", PATCH_EL, E=E, nu=NU, rho=RHO, thickness=t, plate="mindlin")
    asm = assemble(m)
    g = np.hstack([local[:, :3] @ R.T, local[:, 3:] @ R.T])
    node, dof = asm.dofs.labels()
    u = g[m.index_of(node), ["ux uy uz rx ry rz".split().index(d) for d in dof]]
    K = asm.K.toarray()
    free = asm.dofs.node_dofs(INTERIOR, "all").ravel()
    fix = np.setdiff1d(np.arange(asm.dofs.n_dof), free)
    Kff = K[np.ix_(free, free)]
    d = 1 / np.sqrt(np.diag(Kff))
    uf = d * np.linalg.solve(d[:, None] * Kff * d[None, :], -d * (K[np.ix_(free, fix)] @ u[fix]))
    return np.abs(uf - u[free]).max() / np.abs(u).max()


@pytest.mark.parametrize("seed", [None, 4])
@pytest.mark.parametrize("t", [0.01, 1e-4])
def test_bending_patch_test(seed, t):
    """Constant curvature (quadratic w, beta = -grad w) is reproduced on the distorted patch."""
    kx, ky, kxy = 2e-3, -1e-3, 1.5e-3
    x, y = PATCH_XY.T
    loc = np.zeros((8, 6))
    loc[:, 2] = 0.5 * (kx * x**2 + kxy * x * y + ky * y**2) + 1e-4 * x - 2e-4
    loc[:, 3] = ky * y + 0.5 * kxy * x                       # rx = w_y
    loc[:, 4] = -(kx * x + 0.5 * kxy * y + 1e-4)             # ry = -w_x
    R = np.eye(3) if seed is None else _rotation(seed)
    assert _patch(loc, R, t) < 1e-9


def test_membrane_patch_test_and_constant_shear_strain():
    """Constant membrane strain on the patch (3-D); the MITC4 strain of w linear, beta constant."""
    x, y = PATCH_XY.T
    loc = np.zeros((8, 6))
    loc[:, 0] = 1e-3 * x + 3e-4 * y
    loc[:, 1] = -4e-4 * y + 3e-4 * x
    assert _patch(loc, _rotation(2)) < 1e-9
    # constant transverse shear (no homogeneous equilibrium state: it needs a moment gradient)
    # is represented exactly at any point of every element
    loc[:, 2] = 2e-3 * x - 1e-3 * y + 1e-4
    loc[:, 3], loc[:, 4] = 5e-4, 7e-4                        # gamma = grad w + beta != 0
    Bs, _ = mindlin_shear_operator(PATCH_XY[PATCH_EL - 1], np.array([[0.3, -0.6], [-0.9, 0.8]]))
    g = np.einsum("npij,nj->npi", Bs, loc[PATCH_EL - 1][:, :, 2:5].reshape(5, 12))
    np.testing.assert_allclose(g, np.broadcast_to([2e-3 + 7e-4, -1e-3 - 5e-4], g.shape), atol=1e-15)


def test_patch_test_can_fail():
    """A cubic w is not reproduced (the check is not vacuous)."""
    x, _ = PATCH_XY.T
    loc = np.zeros((8, 6))
    loc[:, 2], loc[:, 4] = x**3, -3 * x**2
    assert _patch(loc) > 1e-4


def test_rigid_modes_symmetry_mass():
    """Six zero-energy modes (flat distorted and warped element), symmetric K, M; mass rho t A."""
    rng = np.random.default_rng(0)
    X = np.array([[[0, 0, 0], [1.1, 0.1, 0], [0.9, 1.2, 0], [-0.1, 0.8, 0]]], float)
    Xw = X.copy()
    Xw[0, :, 2] = [0.02, -0.02, 0.02, -0.02]
    R = _rotation(7)
    for Y in (X, Xw, X @ R.T):
        K, M = mindlin_shell_matrices(Y, E, NU, RHO, 0.05)
        ev = np.linalg.eigvalsh(K[0])
        assert np.sum(np.abs(ev) < 1e-9 * ev.max()) == 6
        assert ev.min() > -1e-9 * ev.max()
        assert np.allclose(K, np.swapaxes(K, 1, 2)) and np.allclose(M, np.swapaxes(M, 1, 2))
        u = np.tile(rng.normal(size=3), 4)                   # a rigid translation
        full = np.zeros(24)
        for a in range(4):
            full[6 * a:6 * a + 3] = u[:3]
        area = 0.5 * np.linalg.norm(np.cross(Y[0, 2] - Y[0, 0], Y[0, 3] - Y[0, 1]))
        assert np.isclose(full @ M[0] @ full, RHO * 0.05 * area * u[:3] @ u[:3], rtol=1e-12)
    # membrane and mass equal the thin shell's: only the plate part differs
    Kk, Mk = shell_matrices(X, E, NU, RHO, 0.05)
    Km, Mm = mindlin_shell_matrices(X, E, NU, RHO, 0.05)
    mem = np.array([6 * a + c for a in range(4) for c in (0, 1, 5)])
    np.testing.assert_allclose(Km[0][np.ix_(mem, mem)], Kk[0][np.ix_(mem, mem)], rtol=1e-12)
    np.testing.assert_allclose(Mm, Mk, rtol=1e-14)
    with pytest.raises(ValueError, match="shear_factor"):
        mindlin_shell_matrices(X, E, NU, RHO, 0.05, shear_factor=0.0)


def _ss_plate(n, h, a=1.0, k=3):
    """Lowest k frequencies (Hz) of a hard simply supported square Mindlin plate, n x n quads."""
    x = np.linspace(0, a, n + 1)
    X, Y = np.meshgrid(x, x, indexing="ij")
    pts = np.column_stack([X.ravel(), Y.ravel(), np.zeros(X.size)])
    ids = 1 + np.arange(len(pts))
    m = Mesh(ids, pts)
    node = (np.arange((n + 1) ** 2) + 1).reshape(n + 1, n + 1)
    conn = np.stack([node[:-1, :-1], node[1:, :-1], node[1:, 1:], node[:-1, 1:]], -1).reshape(-1, 4)
    m.add_block("shell4", conn, E=E, nu=NU, rho=RHO, thickness=h, plate="mindlin")
    tol = 1e-9 * a
    ex = ids[(np.abs(pts[:, 0]) < tol) | (np.abs(pts[:, 0] - a) < tol)]
    ey = ids[(np.abs(pts[:, 1]) < tol) | (np.abs(pts[:, 1] - a) < tol)]
    con = assemble(m).constrain([(ids, ("ux", "uy", "rz")), (ex, ("uz", "rx")), (ey, ("uz", "ry"))])
    w = sla.eigsh(con.K.tocsc(), k, con.M.tocsc(), sigma=0, which="LM")[0]
    return np.sqrt(np.sort(w)) / (2 * np.pi)


def mindlin_ss_frequency(h, a=1.0, m=1, n=1, kappa=5 / 6):
    """Lowest (flexural) root of Mindlin's 3x3 frequency equation, SS square plate, mode (m, n).

    w = W sin(alpha x) sin(beta y), psi_x = X cos sin, psi_y = Y sin cos (Mindlin 1951, with
    rotary inertia and shear factor kappa).
    """
    al, be = m * np.pi / a, n * np.pi / a
    k2 = al**2 + be**2
    D, S = E * h**3 / (12 * (1 - NU**2)), kappa * E / (2 * (1 + NU)) * h
    K = np.array([[S * k2, S * al, S * be],
                  [S * al, D / 2 * ((1 - NU) * k2 + (1 + NU) * al**2) + S, D / 2 * (1 + NU) * al * be],
                  [S * be, D / 2 * (1 + NU) * al * be, D / 2 * ((1 - NU) * k2 + (1 + NU) * be**2) + S]])
    return np.sqrt(sl.eigh(K, np.diag([RHO * h, RHO * h**3 / 12, RHO * h**3 / 12]),
                           eigvals_only=True)[0]) / (2 * np.pi)


def kirchhoff_ss_frequency(h, a=1.0):
    """f_11 = (pi / a^2) sqrt(D / rho h) of the thin SS square plate (Hz)."""
    return np.pi / a**2 * np.sqrt(E * h**3 / (12 * (1 - NU**2)) / (RHO * h))


@pytest.mark.parametrize("h", [0.1, 0.2])
def test_thick_plate_converges_to_mindlin_theory(h):
    """Thick SS plate: error against Mindlin's closed form falls ~4x per halving, < 0.5 % at 16 x 16."""
    ref = mindlin_ss_frequency(h)
    e8, e16 = (abs(_ss_plate(n, h)[0] / ref - 1) for n in (8, 16))
    assert e16 < 5e-3 and 3.0 < e8 / e16 < 5.0, (e8, e16)
    assert abs(ref / kirchhoff_ss_frequency(h) - 1) > 0.03          # thin theory is off here
    f = _ss_plate(16, h)
    assert abs(f[1] / mindlin_ss_frequency(h, m=1, n=2) - 1) < 0.02   # (1, 2) pair
    assert abs(f[2] / f[1] - 1) < 1e-6


def test_no_shear_locking_as_thickness_vanishes():
    """h/a from 1e-2 to 1e-5: the same error against thin-plate theory (no locking), O(mesh^2)."""
    errs = np.array([[_ss_plate(n, h, k=1)[0] / kirchhoff_ss_frequency(h) - 1 for h in
                      (1e-2, 1e-3, 1e-4, 1e-5)] for n in (8, 16)])
    assert np.all(np.abs(errs[1]) < 5e-3), errs
    assert np.ptp(errs[:, 1:], axis=1).max() < 1e-4, errs            # independent of h
    assert np.all(3.5 < errs[0] / errs[1]) and np.all(errs[0] / errs[1] < 4.5)
