"""Verification of the 8-node brick with incompatible modes and its prism form (STIF45, §4.4.1)."""

import numpy as np
import pytest

from squeal.fe.assembly import assemble
from squeal.fe.elements.brick import hex8_matrices, hex8_strain_operator
from squeal.fe.mesh import Mesh, box_brick_mesh
from squeal.physics import analytic as an
from squeal.solve.modal import solve_modes

E, NU, RHO = 205e9, 0.3, 7750.0          # mild-steel backplate, thesis §4.4.1


def _distorted_box(n=3, amp=0.18, seed=1, interior_only=False):
    """n^3 bricks in the unit cube with randomly displaced nodes (faces warped)."""
    m = box_brick_mesh(1.0, 1.0, 1.0, n, n, n, E=E, nu=NU, rho=RHO)
    rng = np.random.default_rng(seed)
    x = m.coords
    inner = np.all((x > 1e-9) & (x < 1 - 1e-9), axis=1)
    move = inner if interior_only else np.ones(len(x), bool)
    m.coords = x + amp / n * rng.uniform(-1, 1, x.shape) * move[:, None]
    return m, inner


def _patch_error(extra):
    m, inner = _distorted_box()
    asm = assemble(m, brick_options=dict(extra_shapes=extra))
    K = asm.K.toarray()
    G = np.array([[1.0, 0.4, -0.3], [0.2, -0.5, 0.7], [-0.6, 0.1, 0.8]]) * 1e-3
    u_nodes = m.coords @ G.T + np.array([1e-4, -2e-4, 3e-4])     # linear field
    u = np.zeros(asm.dofs.n_dof)
    u[asm.dofs.table[:, :3].ravel()] = u_nodes.ravel()
    free = asm.dofs.node_dofs(m.node_ids[inner], "u").ravel()
    fix = np.setdiff1d(np.arange(asm.dofs.n_dof), free)
    uf = np.linalg.solve(K[np.ix_(free, free)], -K[np.ix_(free, fix)] @ u[fix])
    return np.abs(uf - u[free]).max() / np.abs(u).max()


@pytest.mark.parametrize("extra", ["taylor", None])
def test_patch_test_distorted_mesh(extra):
    """Constant strain reproduced on a 27-element patch with warped, distorted elements."""
    assert _patch_error(extra) < 1e-10


def test_unmodified_wilson_modes_fail_the_patch_test():
    """Sanity of the patch test: the original Wilson modes do fail it on this mesh."""
    assert _patch_error("wilson") > 1e-4


def test_free_brick_mesh_rigid_modes_symmetry_mass():
    m, _ = _distorted_box(n=2, amp=0.2, interior_only=True)
    asm = assemble(m)
    K, M = asm.K.toarray(), asm.M.toarray()
    d = 1 / np.sqrt(np.diag(K))
    ev = np.linalg.eigvalsh(d[:, None] * K * d[None, :])
    assert np.all(np.abs(ev[:6]) < 1e-12) and ev[6] > 1e-4, ev[:8]
    assert np.abs(K - K.T).max() < 1e-12 * np.abs(K).max()
    assert np.linalg.eigvalsh(M).min() > 0
    for dvec in np.eye(3):          # interior nodes moved only: volume is exactly 1
        assert asm.mass(dvec) == pytest.approx(RHO * 1.0, rel=1e-12)


def _wedge_fan_mesh(n_sec=6, r_in=0.02, r_out=0.05, h=0.01):
    """Prisms (ANSYS form I,J,K,K,M,N,O,O) around a centre line, hexes outside."""
    ids, xyz = [1, 2], [[0, 0, 0], [0, 0, h]]
    ring = {}
    k = 3
    for j, r in enumerate((r_in, r_out)):
        for i in range(n_sec):
            a = 2 * np.pi * i / n_sec
            for lev, z in enumerate((0.0, h)):
                ring[j, i, lev] = k
                ids.append(k)
                xyz.append([r * np.cos(a), r * np.sin(a), z])
                k += 1
    m = Mesh(ids, xyz)
    prisms = [[ring[0, i, 0], ring[0, (i + 1) % n_sec, 0], 1, 1,
               ring[0, i, 1], ring[0, (i + 1) % n_sec, 1], 2, 2] for i in range(n_sec)]
    nxt = [(i + 1) % n_sec for i in range(n_sec)]
    hexes = [[ring[0, i, 0], ring[1, i, 0], ring[1, j, 0], ring[0, j, 0],
              ring[0, i, 1], ring[1, i, 1], ring[1, j, 1], ring[0, j, 1]]
             for i, j in zip(range(n_sec), nxt)]
    m.add_block("hex8", prisms + hexes, E=E, nu=NU, rho=RHO)
    area = 0.5 * n_sec * np.sin(2 * np.pi / n_sec) * r_out**2
    return m, area * h


def test_wedges_rigid_modes_mass_no_nan():
    m, vol = _wedge_fan_mesh()
    asm = assemble(m)
    K = asm.K.toarray()
    assert np.all(np.isfinite(K)) and np.all(np.isfinite(asm.M.toarray()))
    d = 1 / np.sqrt(np.diag(K))
    ev = np.linalg.eigvalsh(d[:, None] * K * d[None, :])
    assert np.all(np.abs(ev[:6]) < 1e-12) and ev[6] > 1e-5, ev[:8]
    for dvec in np.eye(3):
        assert asm.mass(dvec) == pytest.approx(RHO * vol, rel=1e-12)


def test_prism_uses_no_extra_shapes_and_is_the_linear_wedge():
    """ANSYS SOLID45: extra shapes only with 8 unique nodes; prism = linear wedge field."""
    X = np.array([[0, 0, 0], [0.03, 0.002, 0], [0.01, 0.025, 0.001], [0.01, 0.025, 0.001],
                  [0.001, 0.0, 0.012], [0.031, 0.004, 0.011], [0.012, 0.026, 0.013],
                  [0.012, 0.026, 0.013]])[None]
    Kt, Mt = hex8_matrices(X, E, NU, RHO, extra_shapes="taylor")
    Kp, Mp = hex8_matrices(X, E, NU, RHO, extra_shapes=None)
    np.testing.assert_array_equal(Kt, Kp)
    # a linear displacement field gives its exact constant strain at every Gauss point
    G = np.array([[1.0, 0.3, 0.0], [-0.2, 0.5, 0.4], [0.1, 0.0, -0.7]])
    u = (X[0] @ G.T).ravel()
    B, det = hex8_strain_operator(X, np.random.default_rng(0).uniform(-0.9, 0.9, (5, 3)))
    eps = B[0] @ u
    exact = [G[0, 0], G[1, 1], G[2, 2], G[0, 1] + G[1, 0], G[1, 2] + G[2, 1], G[2, 0] + G[0, 2]]
    np.testing.assert_allclose(eps, np.broadcast_to(exact, eps.shape), atol=1e-12)
    assert np.all(det > 0)


def test_mirrored_node_order_accepted_and_bad_shapes_rejected():
    """Faces I-L / M-P swapped (ANSYS accepts both orders): identical matrices."""
    rng = np.random.default_rng(4)
    X = box_brick_mesh(1, 1, 1, 1, 1, 1, E=E, nu=NU, rho=RHO).coords[[0, 1, 3, 2, 4, 5, 7, 6]]
    X = X + 0.1 * rng.uniform(-1, 1, X.shape)
    swap = [4, 5, 6, 7, 0, 1, 2, 3]
    K1, M1 = hex8_matrices(X[None], E, NU, RHO)
    K2, M2 = hex8_matrices(X[swap][None], E, NU, RHO)
    P = np.zeros((24, 24))
    for a, b in enumerate(swap):
        P[3 * a:3 * a + 3, 3 * b:3 * b + 3] = np.eye(3)
    np.testing.assert_allclose(K2[0], P @ K1[0] @ P.T, rtol=1e-10, atol=1e-6)
    np.testing.assert_allclose(M2[0], P @ M1[0] @ P.T, rtol=1e-12)
    bow = X.copy()
    bow[[6, 7]] = bow[[7, 6]]                    # self-intersecting top face
    with pytest.raises(ValueError, match="Jacobian"):
        hex8_matrices(bow[None], E, NU, RHO)
    with pytest.raises(ValueError, match="extra_shapes"):
        hex8_matrices(X[None], E, NU, RHO, extra_shapes="bogus")


def _cantilever_f1(nx, ny, extra, L=0.2, h=0.01):
    m = box_brick_mesh(L, h, h, nx, ny, ny, E=E, nu=NU, rho=RHO)
    c = assemble(m, brick_options=dict(extra_shapes=extra)).constrain(
        [(m.node_ids[np.isclose(m.coords[:, 0], 0)], "u")])
    modes = solve_modes(c.K, c.M, n_modes=4)
    assert abs(modes.freq_hz[1] / modes.freq_hz[0] - 1) < 1e-6   # square section: doublet
    return modes.freq_hz[0]


def test_cantilever_converges_to_euler_bernoulli_and_beats_plain_brick():
    """Brick cantilever, L/h = 20: first bending frequency versus Euler-Bernoulli."""
    L, h = 0.2, 0.01
    f_eb = an.euler_bernoulli_frequencies(L, E, h**4 / 12, RHO, h * h, 1)[0]
    rows = []
    for nx, ny in [(10, 1), (20, 2), (40, 4)]:
        fi = _cantilever_f1(nx, ny, "taylor")
        fp = _cantilever_f1(nx, ny, None)
        rows.append((nx, ny, fi / f_eb - 1, fp / f_eb - 1))
    print(f"\nEuler-Bernoulli f1 = {f_eb:.2f} Hz; relative error (%)")
    for nx, ny, ei, ep in rows:
        print(f"  {nx:2d} x {ny} x {ny}: incompatible {100 * ei:+7.2f}"
              f"   plain trilinear {100 * ep:+7.2f}")
    e_inc = np.array([r[2] for r in rows])
    e_pl = np.array([r[3] for r in rows])
    assert abs(e_inc[0]) < 0.02 and e_pl[0] > 0.5          # coarse mesh: 1 element through h
    assert np.all(np.abs(e_inc) < np.abs(e_pl))
    assert abs(e_inc[-1]) < 0.01                           # 3-D/shear effects ~0.3 % at L/h=20
    assert np.all(np.diff(e_pl) < 0)                       # plain brick converges from above


def _linear_wedge(X, E_, nu_, rho_):
    """Textbook 6-node linear wedge (triangle x line), 3-point triangle x 2-point Gauss."""
    from squeal.fe.elements.brick import isotropic_3d
    tri = np.array([[1 / 6, 1 / 6], [2 / 3, 1 / 6], [1 / 6, 2 / 3]])
    g = np.array([-1, 1]) / np.sqrt(3)
    C = isotropic_3d(E_, nu_)
    K = np.zeros((18, 18))
    M = np.zeros((18, 18))
    for xi, eta in tri:
        for z in g:
            L_ = np.array([1 - xi - eta, xi, eta])
            dL = np.array([[-1, 1, 0], [-1, 0, 1]], float)
            N = np.concatenate([L_ * (1 - z) / 2, L_ * (1 + z) / 2])
            dN = np.vstack([np.concatenate([dL[0] * (1 - z) / 2, dL[0] * (1 + z) / 2]),
                            np.concatenate([dL[1] * (1 - z) / 2, dL[1] * (1 + z) / 2]),
                            np.concatenate([-L_ / 2, L_ / 2])])
            J = dN @ X
            d = np.linalg.solve(J, dN)
            B = np.zeros((6, 18))
            B[0, 0::3], B[1, 1::3], B[2, 2::3] = d
            B[3, 0::3], B[3, 1::3] = d[1], d[0]
            B[4, 1::3], B[4, 2::3] = d[2], d[1]
            B[5, 0::3], B[5, 2::3] = d[2], d[0]
            w = np.linalg.det(J) * (1 / 6)       # triangle weights 1/6, Gauss weights 1
            K += w * B.T @ C @ B
            M += w * rho_ * np.kron(np.outer(N, N), np.eye(3))
    return K, M


def test_collapsed_brick_equals_textbook_linear_wedge():
    """Prism form I,J,K,K,M,N,O,O assembled = independent linear wedge (right prism)."""
    tri = np.array([[0.0, 0.0, 0.0], [0.031, 0.004, 0.0], [0.009, 0.022, 0.0]])
    X6 = np.vstack([tri, tri + [0.002, -0.001, 0.012]])
    K6, M6 = _linear_wedge(X6, E, NU, RHO)
    m = Mesh(np.arange(1, 7), X6)
    m.add_block("hex8", [[1, 2, 3, 3, 4, 5, 6, 6]], E=E, nu=NU, rho=RHO)
    asm = assemble(m)
    np.testing.assert_allclose(asm.K.toarray(), K6, rtol=1e-10, atol=1e-10 * np.abs(K6).max())
    np.testing.assert_allclose(asm.M.toarray(), M6, rtol=1e-10, atol=1e-12 * np.abs(M6).max())


@pytest.mark.parametrize("side", ["inboard", "outboard"])
def test_thesis_pad_decks_assemble_in_deck_node_order(side):
    """Optional: the transcribed STIF45 pads (Appendix II) in raw deck node order.

    Mirrored elements and the I,J,K,K,M,N,O,O wedges must give finite,
    symmetric matrices with exactly six rigid-body modes, identical to the
    face-swapped order.
    """
    deck = pytest.importorskip("squeal.io.deck")
    try:
        d = deck.pad_deck(side)
    except (FileNotFoundError, OSError) as exc:      # transcription not present
        pytest.skip(f"pad deck data not available: {exc}")
    conn = d.connectivity
    used = np.unique(conn)
    mesh = Mesh(used, d.xyz(used))
    mat = d.elements["mat"].to_numpy()
    mesh.add_block("hex8", conn, E=np.where(mat == 2, 207e9, 8e9), nu=0.3,
                   rho=np.where(mat == 2, 7725.0, 2500.0))
    asm = assemble(mesh)
    K = asm.K.toarray()
    assert np.all(np.isfinite(K)) and np.abs(K - K.T).max() < 1e-9 * np.abs(K).max()
    d_ = 1 / np.sqrt(np.diag(K))
    ev = np.linalg.eigvalsh(d_[:, None] * K * d_[None, :])
    assert np.all(np.abs(ev[:6]) < 1e-10) and ev[6] > 1e-6, ev[:8]
    wedges = np.array([np.unique(c).size < 8 for c in conn])
    assert wedges.sum() > 0
