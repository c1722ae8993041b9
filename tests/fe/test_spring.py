"""Verification of the springs (COMBIN14 analogue; pad supports, thesis Appendix II SUBPAD1)."""

import numpy as np
import pytest

from squeal.fe.assembly import assemble, cylindrical_frames
from squeal.fe.elements.spring import ground_spring_matrices, spring_matrices
from squeal.fe.mesh import Mesh, box_brick_mesh
from squeal.solve.modal import solve_modes

K_SUP = 1.2e6          # nodal support stiffness of the deck, R,4,1.2E6 (N/m)


def test_two_node_spring_energy_and_invariance():
    rng = np.random.default_rng(0)
    d = rng.normal(size=(5, 3))
    d /= np.linalg.norm(d, axis=1)[:, None]
    k = rng.uniform(1e5, 1e7, 5)
    Ke = spring_matrices(k, d)
    assert Ke.shape == (5, 6, 6)
    for e in range(5):
        u = rng.normal(size=6)
        stretch = d[e] @ (u[3:] - u[:3])
        assert u @ Ke[e] @ u == pytest.approx(k[e] * stretch**2, rel=1e-12)
        t = rng.normal(size=3)                                   # rigid translation
        assert np.abs(Ke[e] @ np.concatenate([t, t])).max() < 1e-6
        assert np.linalg.matrix_rank(Ke[e]) == 1
    Kg = ground_spring_matrices(k, d)
    u = rng.normal(size=3)
    assert u @ Kg[0] @ u == pytest.approx(k[0] * (d[0] @ u) ** 2, rel=1e-12)


def _stiff_block_on_springs(kind):
    """A nearly rigid block on four vertical supports; returns the bounce frequency."""
    m = box_brick_mesh(0.04, 0.04, 0.02, 1, 1, 1, E=2e15, nu=0.3, rho=7750.0)
    bottom = m.node_ids[np.isclose(m.coords[:, 2], 0)]
    if kind == "ground":
        m.add_block("spring_ground", bottom, k=K_SUP, direction=[0, 0, 1])
        fixed = []
    elif kind == "ground_dof":
        m.add_block("spring_ground", bottom, k=K_SUP, dof="uz")
        fixed = []
    else:                                   # deck style: ground nodes 1.75 mm below, fixed
        gid = bottom + 1000
        m.add_nodes(gid, m.coords_of(bottom) - [0, 0, 1.75e-3])
        m.add_block("spring", np.stack([gid, bottom], 1), k=K_SUP)
        fixed = [(gid, "u")]
    c = assemble(m).constrain(fixed)
    modes = solve_modes(c.K, c.M, band_hz=(1.0, 5000.0))
    return modes, 0.04 * 0.04 * 0.02 * 7750.0


@pytest.mark.parametrize("kind", ["ground", "ground_dof", "line"])
def test_rigid_block_bounce_frequency(kind):
    """Vertical rigid-body mode of a stiff block on springs: f = sqrt(4 k / m) / 2 pi."""
    modes, mass = _stiff_block_on_springs(kind)
    f_exact = np.sqrt(4 * K_SUP / mass) / (2 * np.pi)
    # the bounce mode is the one with no rocking: the highest of the support modes here
    assert np.any(np.abs(modes.freq_hz / f_exact - 1) < 1e-6), (modes.freq_hz, f_exact)


def test_dof_spring_acts_in_nodal_frame():
    """A 'ux' spring on an NROTAT (cylindrical) node equals a radial direction spring."""
    def model(variant):
        m = box_brick_mesh(0.02, 0.02, 0.02, 1, 1, 1, E=2e11, nu=0.3, rho=7800.0,
                           origin=(0.1, 0.05, 0.0))
        ids = m.node_ids[:4]
        frames = None
        if variant == "dof":
            m.add_block("spring_ground", ids, k=K_SUP, dof="ux")
            frames = cylindrical_frames(m)
        else:
            xyz = m.coords_of(ids)
            er = np.c_[xyz[:, :2], np.zeros(4)]
            m.add_block("spring_ground", ids, k=K_SUP, direction=er)
        asm = assemble(m, frames)
        return asm

    a1, a2 = model("dof"), model("dir")
    f1 = solve_modes(a1.K, a1.M, n_modes=8).freq_hz
    f2 = solve_modes(a2.K, a2.M, n_modes=8).freq_hz
    np.testing.assert_allclose(f1, f2, rtol=1e-8, atol=1e-2)
    assert np.sum(f1 > 1.0) >= 3                                   # springs are active


def test_bad_spring_input():
    m = Mesh([1, 2], [[0, 0, 0], [0, 0, 0]])
    with pytest.raises(ValueError, match="direction"):
        m.add_block("spring_ground", [1], k=1.0)
    with pytest.raises(ValueError, match="k"):
        m.add_block("spring", [[1, 2]], k=-1.0, dof="uz")
    with pytest.raises(ValueError, match="dof"):
        m.add_block("spring", [[1, 2]], k=1.0, dof="uw")
    m.add_block("spring", [[1, 2]], k=1.0)
    with pytest.raises(ValueError, match="direction"):
        assemble(m)                        # coincident nodes need an explicit direction
