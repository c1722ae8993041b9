"""Verification of DOF numbering, global assembly, NROTAT frames and constraints."""

import numpy as np
import pytest
import scipy.sparse as sp

from squeal.fe.assembly import DOF_NAMES, assemble, constrain, cylindrical_frames
from squeal.fe.elements.brick import hex8_matrices
from squeal.fe.elements.shell import shell_matrices
from squeal.fe.mesh import Mesh, annulus_shell_mesh, box_brick_mesh
from squeal.solve.modal import solve_modes

E, NU, RHO = 120e9, 0.3, 7520.0


def _mixed_mesh():
    """A shell plate on top of a brick block (shared nodes) with a spring to a ground node."""
    m = box_brick_mesh(0.04, 0.03, 0.01, 2, 2, 1, E=205e9, nu=0.3, rho=7750.0, first_id=101)
    top = m.node_ids[np.isclose(m.coords[:, 2], 0.01)]
    xyz = m.coords_of(top)
    order = np.lexsort((xyz[:, 0], xyz[:, 1]))
    g = top[order].reshape(3, 3)
    conn = [[g[j, i], g[j, i + 1], g[j + 1, i + 1], g[j + 1, i]]
            for j in range(2) for i in range(2)]
    m.add_block("shell4", conn, E=E, nu=NU, rho=RHO, thickness=0.002)
    m.add_nodes([9001], [[0.02, 0.015, -0.01]])
    bottom_mid = m.node_ids[np.argmin(np.linalg.norm(m.coords - [0.02, 0.015, 0], axis=1))]
    m.add_block("spring", [[9001, bottom_mid]], k=1e6)
    return m, top


def test_dof_numbering_mixed_model():
    m, top = _mixed_mesh()
    asm = assemble(m)
    dm = asm.dofs
    n_shell = top.size
    n_brick_only = m.n_nodes - n_shell
    assert dm.n_dof == 6 * n_shell + 3 * n_brick_only          # ground node: 3 translations
    assert np.all(dm.active[m.index_of(top)])
    other = np.setdiff1d(m.node_ids, top)
    assert np.all(dm.active[m.index_of(other)] == [True] * 3 + [False] * 3)
    # node-major numbering in mesh order, DOFs in the order ux..rz
    ids, names = dm.labels()
    assert ids.size == dm.n_dof and set(names) <= set(DOF_NAMES)
    first = m.node_ids[0]
    assert list(dm(np.array([first] * 3), "ux")) == [0, 0, 0]
    assert dm(first, "uz") == 2
    with pytest.raises(ValueError, match="rx"):
        dm(other[0], "rx")
    with pytest.raises(ValueError, match="unknown node"):
        dm(123456, "ux")
    with pytest.raises(ValueError, match="dof"):
        dm(first, "uq")


def test_assembly_equals_explicit_loop():
    m, _ = _mixed_mesh()
    asm = assemble(m)
    K = np.zeros((asm.dofs.n_dof,) * 2)
    Mref = np.zeros_like(K)
    tab = asm.dofs.table
    for b in m.blocks:
        for e in range(b.n_el):
            pos = m.index_of(b.conn[e])
            X = m.coords[pos][None]
            if b.kind == "shell4":
                ke, me = shell_matrices(X, b.props["E"][e], b.props["nu"][e], b.props["rho"][e],
                                        b.props["thickness"][e])
                idx = tab[pos].ravel()
            elif b.kind == "hex8":
                ke, me = hex8_matrices(X, b.props["E"][e], b.props["nu"][e], b.props["rho"][e])
                idx = tab[pos][:, :3].ravel()
            else:
                d = X[0, 1] - X[0, 0]
                d /= np.linalg.norm(d)
                dd = b.props["k"][e] * np.outer(d, d)
                ke = np.block([[dd, -dd], [-dd, dd]])[None]
                me = np.zeros_like(ke)
                idx = tab[pos][:, :3].ravel()
            for a, ia in enumerate(idx):
                for c, ic in enumerate(idx):
                    K[ia, ic] += ke[0, a, c]
                    Mref[ia, ic] += me[0, a, c]
    np.testing.assert_allclose(asm.K.toarray(), K, atol=1e-9 * np.abs(K).max())
    np.testing.assert_allclose(asm.M.toarray(), Mref, atol=1e-12 * np.abs(Mref).max())


def test_mixed_free_model_has_six_rigid_modes():
    m, _ = _mixed_mesh()
    asm = assemble(m)
    c = asm.constrain([])
    # the ground node hangs on one z spring: its ux, uy rows are empty and get dropped
    assert sorted(asm.dofs.labels()[1][c.dropped]) == ["ux", "uy"]
    assert set(asm.dofs.labels()[0][c.dropped]) == {9001}
    K = c.K.toarray()
    d = 1 / np.sqrt(np.diag(K))
    ev = np.linalg.eigvalsh(d[:, None] * K * d[None, :])
    assert np.all(np.abs(ev[:6]) < 1e-11) and ev[6] > 1e-4, ev[:10]


def _disc(n_r=3, n_t=24):
    return annulus_shell_mesh(0.068, 0.12, n_r, n_t, E=E, nu=NU, rho=RHO, thickness=0.0102)


def test_nrotat_invariance():
    """Cylindrical nodal frames (NROTAT, CSYS 1) leave the frequencies unchanged."""
    mesh = _disc()
    r = mesh.cylindrical()[0]
    inner = mesh.node_ids[np.isclose(r, 0.068)]
    a0 = assemble(mesh)
    a1 = assemble(mesh, cylindrical_frames(mesh))
    # T^T K T has the same spectrum as K (orthogonal T)
    e0 = np.linalg.eigvalsh(a0.K.toarray())
    e1 = np.linalg.eigvalsh(a1.K.toarray())
    np.testing.assert_allclose(e1, e0, atol=1e-9 * e0.max())
    m0 = solve_modes(*_km(a0.constrain([(inner, "u")])), band_hz=(10, 9000))
    c1 = a1.constrain([(inner, "u")])
    m1 = solve_modes(c1.K, c1.M, band_hz=(10, 9000))
    np.testing.assert_allclose(m1.freq_hz, m0.freq_hz, rtol=1e-9)
    # mode shapes agree once rotated back to global axes
    c0 = a0.constrain([(inner, "u")])
    g0 = c0.nodal_field(m0.shapes, "global")[:, :3].reshape(-1, len(m0))
    g1 = c1.nodal_field(m1.shapes, "global")[:, :3].reshape(-1, len(m1))
    single = np.nonzero(np.abs(np.diff(m0.freq_hz)) > 1e-6 * m0.freq_hz[1:])[0]
    for i in [j for j in range(len(m0)) if (j in single) and (j - 1 in single or j == 0)]:
        cos = abs(g0[:, i] @ g1[:, i]) / np.linalg.norm(g0[:, i]) / np.linalg.norm(g1[:, i])
        assert cos > 1 - 1e-8


def _km(c):
    return c.K, c.M


def test_frames_change_what_a_constraint_means():
    """Fixing nodal 'uy' is circumferential with NROTAT and global y without: different results."""
    mesh = _disc()
    r = mesh.cylindrical()[0]
    inner = mesh.node_ids[np.isclose(r, 0.068)]
    fixed = [(inner, ("uy", "uz"))]
    c0 = assemble(mesh).constrain(fixed)
    c1 = assemble(mesh, cylindrical_frames(mesh)).constrain(fixed)
    f0 = solve_modes(c0.K, c0.M, n_modes=12).freq_hz
    f1 = solve_modes(c1.K, c1.M, n_modes=12).freq_hz
    assert np.max(np.abs(f1 / np.where(f0 == 0, 1, f0) - 1)) > 1e-3
    # holding u_theta and u_z of the rim leaves no rigid motion (radial growth strains
    # the disc); holding global u_y and u_z leaves the x translation free
    assert f1[0] > 10.0 and abs(f0[0]) < 1.0


def test_constraints_partition_and_expand():
    mesh = _disc(2, 12)
    asm = assemble(mesh, cylindrical_frames(mesh))
    r = mesh.cylindrical()[0]
    inner = mesh.node_ids[np.isclose(r, 0.068)]
    c = constrain(asm, [(inner, "u"), (inner[:2], "rz")])
    assert c.fixed.size == 3 * inner.size + 2
    keep = np.setdiff1d(np.arange(asm.dofs.n_dof), c.fixed)
    np.testing.assert_array_equal(c.free, keep)
    assert (c.K - asm.K[keep][:, keep]).nnz == 0
    x = np.arange(c.free.size, dtype=float) + 1
    full = c.expand(x)
    assert np.all(full[c.fixed] == 0) and np.all(full[c.free] == x)
    with pytest.raises(ValueError, match="fixed"):
        c.index(inner[:1], "ux")
    assert c.index(inner[:1], "ux", strict=False)[0] == -1
    j = c.index(mesh.node_ids[-1:], "uz")
    assert c.free[j[0]] == asm.dofs(mesh.node_ids[-1], "uz")
    # same constraint given as global indices
    c2 = constrain(asm, np.asarray(c.fixed))
    np.testing.assert_array_equal(c2.free, c.free)
    with pytest.raises(ValueError, match="dof"):
        constrain(asm, [(inner, "ua")])


def test_empty_dofs_dropped():
    m = Mesh([1, 2], [[0, 0, 0], [0.01, 0, 0]])
    m.add_block("spring", [[1, 2]], k=1e6, dof="uz")       # only uz of each node is used
    m.add_block("spring_ground", [1], k=1e6, dof="uz")
    asm = assemble(m)
    assert asm.dofs.n_dof == 2
    c = asm.constrain([])
    assert c.K.shape == (2, 2) and c.dropped.size == 0
    m2 = box_brick_mesh(1, 1, 1, 1, 1, 1, E=1e9, nu=0.3, rho=1000.0)
    m2.add_nodes([99], [[5, 5, 5]])
    m2.add_block("spring", [[99, 1]], k=1.0, dof="ux")    # node 99 gets only ux
    c = assemble(m2).constrain([])
    assert c.dropped.size == 0 and c.K.shape[0] == 25


def test_bad_frames_rejected():
    mesh = _disc(2, 12)
    with pytest.raises(ValueError, match="orthonormal"):
        assemble(mesh, {int(mesh.node_ids[0]): 2 * np.eye(3)})
    m = Mesh([1], [[0, 0, 0]])
    with pytest.raises(ValueError, match="axis"):
        cylindrical_frames(m)


def test_sparse_output_types():
    asm = assemble(_disc(2, 12))
    assert sp.isspmatrix_csr(asm.K) and sp.isspmatrix_csr(asm.M)
