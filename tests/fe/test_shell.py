"""Verification of the 4-node flat shell (membrane + DKQ bending), thesis §4.3.1 (STIF63)."""

import numpy as np
import pytest

from squeal.fe.assembly import assemble, cylindrical_frames
from squeal.fe.elements.shell import dkq_curvature_operator, membrane_strain_operator, shell_frames, shell_matrices
from squeal.fe.mesh import Mesh, annulus_shell_mesh
from squeal.physics import analytic as an
from squeal.solve.modal import disc_mode_order, solve_modes

E, NU, RHO, T = 120e9, 0.3, 7520.0, 0.0102       # thesis disc (Appendix II SUBDISC, REAL 14)
A_IN, B_OUT = 0.068, 0.120                        # disc radii (Appendix II SUBDISC)

# MacNeal-Harder patch: 0.24 x 0.12 rectangle, four interior nodes, five distorted quads
PATCH_XY = np.array([[0, 0], [0.24, 0], [0.24, 0.12], [0, 0.12],
                     [0.04, 0.02], [0.18, 0.03], [0.16, 0.08], [0.08, 0.08]])
PATCH_EL = np.array([[1, 2, 6, 5], [2, 3, 7, 6], [3, 4, 8, 7], [4, 1, 5, 8], [5, 6, 7, 8]])
INTERIOR = np.array([5, 6, 7, 8])


def _rotation(seed):
    q, _ = np.linalg.qr(np.random.default_rng(seed).normal(size=(3, 3)))
    return q * np.sign(np.linalg.det(q))


def _patch_mesh(R=np.eye(3), shift=np.zeros(3)):
    xyz = np.hstack([PATCH_XY, np.zeros((8, 1))]) @ R.T + shift
    m = Mesh(np.arange(1, 9), xyz)
    m.add_block("shell4", PATCH_EL, E=E, nu=NU, rho=RHO, thickness=0.001)
    return m


def _solve_patch(mesh, exact, incompatible=True):
    """Prescribe the exact field on the boundary nodes, solve for the interior ones."""
    asm = assemble(mesh, shell_options=dict(incompatible=incompatible))
    K = asm.K.toarray()
    u = exact(asm)
    free = np.concatenate([asm.dofs.node_dofs(INTERIOR, "all").ravel()])
    fix = np.setdiff1d(np.arange(asm.dofs.n_dof), free)
    Kff = K[np.ix_(free, free)]
    d = 1 / np.sqrt(np.diag(Kff))                 # Jacobi scaling (mixed N/m and N m units)
    uf = d * np.linalg.solve(d[:, None] * Kff * d[None, :], -d * (K[np.ix_(free, fix)] @ u[fix]))
    return u, free, uf


def _global_dofs(asm, R, local):
    """Global DOF vector from per-node local (u, v, w, rx, ry, rz) values (n, 6)."""
    g = np.hstack([local[:, :3] @ R.T, local[:, 3:] @ R.T])
    return g[asm.mesh.index_of(asm.dofs.labels()[0]), [
        "ux uy uz rx ry rz".split().index(d) for d in asm.dofs.labels()[1]]]


@pytest.mark.parametrize("incompatible", [True, False])
@pytest.mark.parametrize("seed", [None, 3])
def test_membrane_patch_test(incompatible, seed):
    """Constant membrane strain is reproduced exactly on the distorted patch (also in 3-D)."""
    R = np.eye(3) if seed is None else _rotation(seed)
    mesh = _patch_mesh(R, np.array([0.3, -0.2, 0.1]) if seed else np.zeros(3))
    ex, ey, gxy = 1e-3, -4e-4, 6e-4
    x, y = PATCH_XY.T
    loc = np.zeros((8, 6))
    loc[:, 0] = ex * x + 0.5 * gxy * y + 2e-4 * y      # plus a rigid rotation 2e-4 ...
    loc[:, 1] = ey * y + 0.5 * gxy * x - 2e-4 * x
    loc[:, 5] = -2e-4                                  # ... carried by the drilling DOF
    u, free, uf = _solve_patch(mesh, lambda a: _global_dofs(a, R, loc), incompatible)
    err = np.abs(uf - u[free]).max() / np.abs(u).max()
    assert err < 1e-9, err
    # strains at the Gauss points of every element equal the imposed constant state
    xy = PATCH_XY[PATCH_EL - 1]                         # element nodes in the patch frame
    B, _ = membrane_strain_operator(xy, np.array([[0.3, -0.5], [-0.7, 0.2]]))
    ue = loc[PATCH_EL - 1][:, :, :2].reshape(5, 8)
    eps = np.einsum("npij,nj->npi", B, ue)
    np.testing.assert_allclose(eps, np.broadcast_to([ex, ey, gxy], eps.shape), atol=1e-15)


@pytest.mark.parametrize("seed", [None, 5])
def test_bending_patch_test(seed):
    """Constant curvature (quadratic w) is reproduced exactly on the distorted patch."""
    R = np.eye(3) if seed is None else _rotation(seed)
    mesh = _patch_mesh(R)
    kx, ky, kxy = 2e-3, -1e-3, 1.5e-3                   # w = (kx x^2 + kxy x y + ky y^2) / 2
    x, y = PATCH_XY.T
    loc = np.zeros((8, 6))
    loc[:, 2] = 0.5 * (kx * x**2 + kxy * x * y + ky * y**2) + 1e-4 * x - 2e-4
    wx = kx * x + 0.5 * kxy * y + 1e-4
    wy = ky * y + 0.5 * kxy * x
    loc[:, 3], loc[:, 4] = wy, -wx                      # rx = w_y, ry = -w_x
    u, free, uf = _solve_patch(mesh, lambda a: _global_dofs(a, R, loc))
    err = np.abs(uf - u[free]).max() / np.abs(u).max()
    assert err < 1e-9, err
    xy = PATCH_XY[PATCH_EL - 1]
    B, _ = dkq_curvature_operator(xy, np.array([[0.1, 0.4], [-0.8, -0.3], [0.9, 0.9]]))
    qe = loc[PATCH_EL - 1][:, :, 2:5].reshape(5, 12)
    kap = np.einsum("npij,nj->npi", B, qe)
    np.testing.assert_allclose(kap, np.broadcast_to([kx, ky, kxy], kap.shape), atol=1e-14)


def test_bending_patch_detects_wrong_field():
    """The patch check can fail: a cubic w is not reproduced by the interior solution."""
    mesh = _patch_mesh()
    x, y = PATCH_XY.T
    loc = np.zeros((8, 6))
    loc[:, 2] = x**3
    loc[:, 4] = -3 * x**2
    u, free, uf = _solve_patch(mesh, lambda a: _global_dofs(a, np.eye(3), loc))
    assert np.abs(uf - u[free]).max() / np.abs(u).max() > 1e-4


def _folded_mesh():
    """A free, non-coplanar shell mesh: two plates at 70 degrees plus a tilted strip."""
    ids, xyz = [], []
    nx, ny = 5, 4
    k = 1
    grid = {}
    for j in range(ny + 1):
        for i in range(2 * nx + 1):
            s = i / nx - 1.0                       # -1..1, fold at s = 0
            p = np.array([0.1 * s, 0.06 * j / ny, 0.0])
            if s > 0:
                p = np.array([0.1 * s * np.cos(np.radians(70)), 0.06 * j / ny,
                              0.1 * s * np.sin(np.radians(70))])
            p += 0.003 * np.sin(7 * i + 3 * j) * np.array([1, 1, 0]) * (0 < i < 2 * nx) \
                * (0 < j < ny) * (i != nx)
            grid[i, j] = k
            ids.append(k)
            xyz.append(p)
            k += 1
    m = Mesh(ids, xyz)
    conn = [[grid[i, j], grid[i + 1, j], grid[i + 1, j + 1], grid[i, j + 1]]
            for j in range(ny) for i in range(2 * nx)]
    m.add_block("shell4", conn, E=E, nu=NU, rho=RHO, thickness=0.002)
    return m


def test_free_shell_has_six_rigid_body_modes():
    for mesh in (_folded_mesh(), annulus_shell_mesh(A_IN, B_OUT, 2, 12, E=E, nu=NU, rho=RHO,
                                                    thickness=T)):
        asm = assemble(mesh)
        K = asm.K.toarray()
        d = 1 / np.sqrt(np.diag(K))                   # Jacobi scaling: mixed N/m and N m units
        ev = np.linalg.eigvalsh(d[:, None] * K * d[None, :])
        assert np.all(np.abs(ev[:6]) < 1e-12) and ev[6] > 1e-7, ev[:8]
        # and the six are the rigid motions: K r = 0 for translations and rotations
        xyz = mesh.coords
        for d in range(3):
            r = np.zeros(asm.dofs.n_dof)
            r[asm.dofs.table[:, d]] = 1.0
            assert np.abs(K @ r).max() < 1e-8 * np.abs(K).max()
        w = np.array([0.3, -0.5, 0.8])
        r = np.zeros(asm.dofs.n_dof)
        r[asm.dofs.table[:, :3].ravel()] = np.cross(w, xyz).ravel()
        r[asm.dofs.table[:, 3:].ravel()] = np.tile(w, mesh.n_nodes)
        assert np.abs(K @ r).max() < 1e-8 * np.abs(K).max() * np.abs(r).max()


def test_matrices_symmetric_semidefinite_and_mass():
    mesh = _folded_mesh()
    asm = assemble(mesh)
    K, M = asm.K.toarray(), asm.M.toarray()
    assert np.abs(K - K.T).max() < 1e-12 * np.abs(K).max()
    assert np.abs(M - M.T).max() < 1e-12 * np.abs(M).max()
    assert np.linalg.eigvalsh(K).min() > -1e-10 * np.abs(K).max()
    assert np.linalg.eigvalsh(M).min() > -1e-12 * np.abs(M).max()
    # total mass = rho t A in every direction (area from the element frames)
    X = mesh.coords_of(mesh.blocks[0].conn)
    _, xy, _ = shell_frames(X)
    x, y = xy[..., 0], xy[..., 1]
    area = 0.5 * np.abs(np.sum(x * np.roll(y, -1, 1) - np.roll(x, -1, 1) * y, axis=1)).sum()
    for d in np.eye(3):
        assert asm.mass(d) == pytest.approx(RHO * 0.002 * area, rel=1e-12)


def test_total_mass_two_thickness_disc():
    """Rings of 8.3 and 10.2 mm (thesis REAL 13 / 14): mass = sum rho t A of the polygon rings."""
    radii = np.array([68, 78.5, 89.5, 98.5, 107.5, 120]) * 1e-3       # Appendix II SUBDISC
    t = np.array([8.3, 10.2, 10.2, 10.2, 10.2]) * 1e-3
    n_th = 60
    mesh = annulus_shell_mesh(0, 0, 0, n_th, radii=radii, E=E, nu=NU, rho=RHO, thickness=t)
    asm = assemble(mesh, cylindrical_frames(mesh))
    ring_area = 0.5 * n_th * np.sin(2 * np.pi / n_th) * np.diff(radii**2)
    expected = RHO * np.sum(t * ring_area)
    for d in np.eye(3):
        assert asm.mass(d) == pytest.approx(expected, rel=1e-12)


def test_inverted_element_rejected():
    X = np.array([[[0, 0, 0], [1, 0, 0], [0.2, 0.2, 0], [0, 1, 0]]], float)   # non-convex
    with pytest.raises(ValueError, match="Jacobian"):
        shell_matrices(X, E, NU, RHO, 0.01)
    with pytest.raises(ValueError, match="X"):
        shell_matrices(np.zeros((2, 3, 3)), E, NU, RHO, 0.01)


def test_rotary_inertia_matches_first_order_perturbation():
    """omega^2 with rotary inertia = omega^2 (1 - phi^T dM phi) to second order."""
    mesh = annulus_shell_mesh(A_IN, B_OUT, 4, 48, E=E, nu=NU, rho=RHO, thickness=T)
    r = mesh.cylindrical()[0]
    fixed = [(mesh.node_ids[np.isclose(r, A_IN)], "u")]
    c0 = assemble(mesh, shell_options=dict(rotary_inertia=False)).constrain(fixed)
    c1 = assemble(mesh, shell_options=dict(rotary_inertia=True)).constrain(fixed)
    m0 = solve_modes(c0.K, c0.M, band_hz=(100, 9000))
    m1 = solve_modes(c1.K, c1.M, n_modes=len(m0))
    dM = (c1.M - c0.M)
    pert = np.einsum("ij,ij->j", m0.shapes, dM @ m0.shapes)
    pred = m0.eigval * (1 - pert)
    assert np.all(m1.eigval <= m0.eigval * (1 + 1e-10))          # in-plane modes: equal
    np.testing.assert_allclose(m1.eigval, pred, rtol=5 * pert.max() ** 2 + 1e-9)


def _disc_frequencies(n_r, n_theta, inner, t=T):
    mesh = annulus_shell_mesh(A_IN, B_OUT, n_r, n_theta, E=E, nu=NU, rho=RHO, thickness=t)
    asm = assemble(mesh, cylindrical_frames(mesh), shell_options=dict(rotary_inertia=False))
    r, th, _ = mesh.cylindrical()
    c = asm.constrain([(mesh.node_ids[np.isclose(r, A_IN)], "u" if inner == "pinned" else "all")])
    f8 = an.annular_plate_frequencies(A_IN, B_OUT, t, E, NU, RHO, 8, inner=inner)[0]
    modes = solve_modes(c.K, c.M, band_hz=(50, 1.3 * f8))
    f = c.nodal_field(modes.shapes, "nodal")
    cls = disc_mode_order(f[:, 2], th, radius=r, inplane=np.nan_to_num(f[:, :2]))
    out = {}
    for n in range(2, 9):
        sel = (cls.order == n) & (cls.nodal_circles == 0)
        assert sel.sum() == 2, (n, sel.sum())         # a doublet per order
        pair = modes.freq_hz[sel]
        assert abs(pair[1] / pair[0] - 1) < 1e-6      # axisymmetric mesh: exact doublet
        out[n] = pair.mean()
    return out


@pytest.mark.parametrize("inner", ["pinned", "clamped"])
def test_annular_plate_convergence(inner):
    """Convergence to the Kirchhoff annular plate (thesis disc radii, 10.2 mm), orders 2-8."""
    ref = {n: an.annular_plate_frequencies(A_IN, B_OUT, T, E, NU, RHO, n, inner=inner)[0]
           for n in range(2, 9)}
    meshes = [(2, 24), (4, 48), (8, 96)]
    errs = np.array([[abs(f[n] / ref[n] - 1) for n in range(2, 9)]
                     for f in (_disc_frequencies(nr, nt, inner) for nr, nt in meshes)])
    print(f"\n{inner}: relative error (%) by mesh (rows) and order 2..8 (columns)")
    for (nr, nt), e in zip(meshes, errs):
        print(f"  {nr:2d} x {nt:3d}: " + " ".join(f"{100 * v:6.2f}" for v in e))
    rate = np.log2(errs[1] / errs[2])
    print("  observed rate (4x48 -> 8x96): " + " ".join(f"{v:5.2f}" for v in rate))
    assert np.all(errs[2] < 0.02)                      # finest mesh within 2 % for n <= 8
    assert np.all(errs[2] < errs[1]) and np.all(errs[1] < errs[0])
    well = errs[1] > 5e-3                              # rate where the error is well resolved
    assert np.all(rate[well] > 1.7), rate              # O(h^2) frequency convergence


def test_thesis_disc_deck_orders():
    """Optional: the transcribed SUBDISC deck (Appendix II) solved with NROTAT and pinned rim.

    Prints the diametral frequencies next to the thesis's Fig 4.7 values (no
    tolerance: the comparison belongs to the Chapter 4 notebook); checks that
    orders 2..8 each appear as an exact doublet.
    """
    deck = pytest.importorskip("squeal.io.deck")
    try:
        d = deck.disc_deck()
    except (FileNotFoundError, OSError) as exc:
        pytest.skip(f"disc deck data not available: {exc}")
    conn = d.connectivity
    used = np.unique(conn)
    mesh = Mesh(used, d.xyz(used))
    t = np.where(d.elements["real"].to_numpy() == 13, 8.3e-3, 10.2e-3)   # REAL 13 / 14
    mesh.add_block("shell4", conn, E=E, nu=NU, rho=RHO, thickness=t)
    asm = assemble(mesh, cylindrical_frames(mesh))
    r, th, _ = mesh.cylindrical()
    c = asm.constrain([(mesh.node_ids[np.isclose(r, r.min())], "u")])
    modes = solve_modes(c.K, c.M, band_hz=(1000.0, 14000.0))
    f = c.nodal_field(modes.shapes, "nodal")
    cls = disc_mode_order(f[:, 2], th, radius=r, inplane=np.nan_to_num(f[:, :2]))
    thesis = {2: 1145, 3: 1961, 4: 3137, 5: 4659, 6: 6518, 7: 8708, 8: 11225}  # Fig 4.7a-g
    print("\nthesis disc deck, STIF63 analogue: order, ours (Hz), thesis Fig 4.7 (Hz)")
    for n in range(2, 9):
        sel = (cls.order == n) & (cls.nodal_circles == 0)
        assert sel.sum() == 2
        pair = modes.freq_hz[sel]
        assert abs(pair[1] / pair[0] - 1) < 1e-6
        print(f"  {n}: {pair.mean():8.1f}  {thesis[n]:6d}")
