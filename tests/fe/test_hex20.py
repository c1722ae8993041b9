"""Verification of the 20-node serendipity brick (C3D20, 3x3x3 Gauss)."""

import numpy as np
import pytest
import scipy.linalg as sl

from squeal.fe.assembly import assemble
from squeal.fe.elements.hex20 import HEX20_NODES, hex20_matrices, hex20_shape, quad8_shape
from squeal.fe.mesh import Mesh, box_brick_mesh
from squeal.physics import analytic as an

E, NU, RHO = 205e9, 0.3, 7750.0


def _box20(nx, ny, nz, L=(1.0, 1.0, 1.0), amp=0.0, seed=0):
    """A structured box of 20-node bricks; ``amp`` moves every interior node (corners, mid-sides)."""
    gx, gy, gz = (np.linspace(0, l, 2 * n + 1) for l, n in zip(L, (nx, ny, nz)))
    X, Y, Z = np.meshgrid(gx, gy, gz, indexing="ij")
    grid = np.stack([X, Y, Z], -1)
    num = -np.ones(X.shape, np.int64)
    conn = []
    pts = []

    def node(i, j, k):
        if num[i, j, k] < 0:
            num[i, j, k] = len(pts)
            pts.append(grid[i, j, k])
        return num[i, j, k]

    for i in range(nx):
        for j in range(ny):
            for k in range(nz):
                base = np.array([2 * i, 2 * j, 2 * k])
                loc = (HEX20_NODES + 1).astype(int)              # 0..2 offsets in each direction
                conn.append([node(*(base + o)) for o in loc])
    pts = np.array(pts)
    inner = np.all((pts > 1e-9) & (pts < np.array(L) - 1e-9), axis=1)
    if amp:
        h = min(l / n for l, n in zip(L, (nx, ny, nz)))
        pts = pts + amp * h * np.random.default_rng(seed).uniform(-1, 1, pts.shape) * inner[:, None]
    m = Mesh(np.arange(1, len(pts) + 1), pts)
    m.add_block("hex20", np.array(conn) + 1, E=E, nu=NU, rho=RHO)
    return m, inner


def test_shape_functions():
    """Kronecker delta at the nodes, partition of unity, derivatives by finite differences."""
    N, _ = hex20_shape(HEX20_NODES)
    np.testing.assert_allclose(N, np.eye(20), atol=1e-14)
    p = np.random.default_rng(1).uniform(-1, 1, (6, 3))
    N, dN = hex20_shape(p)
    for k in range(3):
        dp = np.zeros(3)
        dp[k] = 1e-6
        fd = (hex20_shape(p + dp)[0] - hex20_shape(p - dp)[0]) / 2e-6
        np.testing.assert_allclose(dN[:, k], fd, atol=1e-8)
    Nq, _ = quad8_shape(HEX20_NODES[[0, 1, 2, 3, 8, 9, 10, 11], 0],
                        HEX20_NODES[[0, 1, 2, 3, 8, 9, 10, 11], 1])
    np.testing.assert_allclose(Nq, np.eye(8), atol=1e-14)      # the bottom face is the quad8


@pytest.mark.parametrize("amp", [0.0, 0.15])
def test_patch_test_quadratic_field(amp):
    """Linear fields (any mesh) and pure bending (quadratic, regular mesh) are exact on 8 bricks.

    With nodes moved (mid-sides off the edges' mid-points) the isoparametric
    map is not affine: the linear field is still reproduced exactly
    (isoparametric completeness), the quadratic one only on the regular mesh.
    """
    m, inner = _box20(2, 2, 2, amp=amp, seed=3)
    asm = assemble(m)
    K = asm.K.toarray()
    x = m.coords
    G = np.array([[1.0, 0.4, -0.3], [0.2, -0.5, 0.7], [-0.6, 0.1, 0.8]]) * 1e-3
    fields = {"linear": x @ G.T + 1e-4}
    if amp == 0:
        X, Y, Z = x.T                               # pure bending: sigma_xx = E k z, no body force
        fields["quadratic"] = 1e-3 * np.stack([X * Z, -NU * Y * Z,
                                               -0.5 * (X**2 + NU * (Z**2 - Y**2))], 1)
    free = asm.dofs.node_dofs(m.node_ids[inner], "u").ravel()
    fix = np.setdiff1d(np.arange(asm.dofs.n_dof), free)
    for name, un in fields.items():
        u = np.zeros(asm.dofs.n_dof)
        u[asm.dofs.table[:, :3].ravel()] = un.ravel()
        uf = np.linalg.solve(K[np.ix_(free, free)], -K[np.ix_(free, fix)] @ u[fix])
        assert np.abs(uf - u[free]).max() / np.abs(u).max() < 1e-10, name
    # and the check can fail: a cubic field is not reproduced
    u = np.zeros(asm.dofs.n_dof)
    u[asm.dofs.table[:, :3].ravel()] = (1e-3 * x ** 3).ravel()
    uf = np.linalg.solve(K[np.ix_(free, free)], -K[np.ix_(free, fix)] @ u[fix])
    assert np.abs(uf - u[free]).max() / np.abs(u).max() > 1e-4


def test_rigid_modes_symmetry_mass():
    """Six zero-energy modes of a free distorted mesh, symmetric PSD K, PD M, total mass rho V."""
    m, _ = _box20(2, 1, 1, L=(0.2, 0.1, 0.05), amp=0.1, seed=2)
    asm = assemble(m)
    K, M = asm.K.toarray(), asm.M.toarray()
    assert np.allclose(K, K.T, rtol=0, atol=1e-9 * np.abs(K).max())
    ev = np.linalg.eigvalsh(K)
    assert np.sum(ev < 1e-8 * ev.max()) == 6 and ev.min() > -1e-8 * ev.max()
    assert np.linalg.eigvalsh(M).min() > 0
    t = np.zeros(asm.dofs.n_dof)
    t[asm.dofs.table[:, 0]] = 1.0
    Ke, Me = hex20_matrices(m.coords[m.index_of(m.blocks[0].conn)], E, NU, RHO)
    vol = Me[:, 0::3, 0::3].sum() / RHO
    assert np.isclose(t @ M @ t, RHO * vol) and np.isclose(vol, 0.2 * 0.1 * 0.05, rtol=0.05)
    # the regular box: volume exact
    _, Me = hex20_matrices(HEX20_NODES[None] * 0.5 + 0.5, E, NU, RHO)
    assert np.isclose(Me[0, 0::3, 0::3].sum(), RHO)


def test_bad_elements_refused():
    X = HEX20_NODES[None] * 0.5 + 0.5
    with pytest.raises(ValueError, match="shape"):
        hex20_matrices(X[:, :8], E, NU, RHO)
    bad = X.copy()
    bad[0, [0, 6]] = bad[0, [6, 0]]                            # two corners swapped
    with pytest.raises(ValueError, match="Jacobian"):
        hex20_matrices(bad, E, NU, RHO)


def test_cantilever_bending_converges_without_locking():
    """Slender cantilever (20:1), 10 x 1 x 1 quadratic bricks: f1 within 1.5 % of Euler-Bernoulli."""
    L, b, h = 0.2, 0.01, 0.01
    m, _ = _box20(10, 1, 1, L=(L, b, h))
    asm = assemble(m)
    root = m.node_ids[np.abs(m.coords[:, 0]) < 1e-12]
    con = asm.constrain([(root, ("ux", "uy", "uz"))])
    w = sl.eigh(con.K.toarray(), con.M.toarray(), eigvals_only=True, subset_by_index=[0, 1])
    f = np.sqrt(w) / (2 * np.pi)
    f_eb = an.euler_bernoulli_frequencies(L, E, b * h**3 / 12, RHO, b * h, 1)[0]
    assert abs(f[0] / f_eb - 1) < 0.015, (f, f_eb)      # +1.0 %: the clamped face's restraint
    # the plain trilinear brick on the same 10 x 1 x 1 division locks in shear
    m8 = box_brick_mesh(L, b, h, 10, 1, 1, E=E, nu=NU, rho=RHO)
    m8.blocks[0].options["brick"] = "plain"
    con8 = assemble(m8).constrain([(m8.node_ids[np.abs(m8.coords[:, 0]) < 1e-12], ("ux", "uy", "uz"))])
    f8 = np.sqrt(sl.eigh(con8.K.toarray(), con8.M.toarray(), eigvals_only=True,
                         subset_by_index=[0, 0])) / (2 * np.pi)
    assert f8[0] / f_eb - 1 > 0.5
