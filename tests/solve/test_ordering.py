"""Nested-dissection ordering of large factorisations: exact factors, same counts and modes, less fill."""

import numpy as np
import pytest
import scipy.sparse as sp
import scipy.sparse.linalg as spla

import squeal.solve.modal as md
from squeal.fe.assembly import assemble
from squeal.fe.mesh import box_brick_mesh
from squeal.solve.cea import complex_modes
from squeal.solve.modal import band, ordering


@pytest.fixture(scope="module")
def plate():
    """A steel brick plate 16 x 16 x 4 elements (4 080 DOF), clamped on one face: (K, M, free nodes)."""
    mesh = box_brick_mesh(0.12, 0.12, 0.03, 16, 16, 4, E=210e9, nu=0.3, rho=7800.0)
    a = assemble(mesh)
    x = mesh.coords[:, 0]
    c = a.constrain([(mesh.node_ids[x < 1e-9], "u")])
    return c.K.tocsc(), c.M.tocsc(), int(np.sum(x >= 1e-9))


def test_supervariables_group_rows_of_identical_pattern_only(plate):
    """Rows grouped share their pattern; exact zeros of K (x-y couplings of a regular box) keep
    some DOFs of a node apart, so there are more groups than nodes but fewer than DOFs."""
    K, _, n_nodes = plate
    labels, n = ordering.supervariables(K)
    assert n_nodes < n < K.shape[0]
    P = (abs(K) + abs(K.T) + sp.eye(K.shape[0])).tocsr()  # the pattern of A + A^T + I
    P.sort_indices()
    for g in np.flatnonzero(np.bincount(labels) > 1)[:200]:
        rows = np.flatnonzero(labels == g)
        first = P.indices[P.indptr[rows[0]]:P.indptr[rows[0] + 1]]
        for r in rows[1:]:
            assert np.array_equal(P.indices[P.indptr[r]:P.indptr[r + 1]], first)
    # a pattern made of 3 x 3 node blocks: one group per node
    B = sp.kron(sp.diags([1.0, 2.0, 1.0], [-1, 0, 1], shape=(30, 30)), np.ones((3, 3))).tocsr()
    labels, n = ordering.supervariables(B)
    assert n == 30 and np.all(np.bincount(labels) == 3)


def test_order_is_a_deterministic_permutation(plate):
    K, _, _ = plate
    p = ordering.nested_dissection_order(K)
    assert np.array_equal(np.sort(p), np.arange(K.shape[0]))
    assert np.array_equal(p, ordering.nested_dissection_order(K))


def test_permuted_factorisation_solves_vectors_and_blocks_exactly(plate):
    K, M, _ = plate
    A = (K - 1e7 * M).tocsc()
    lu = ordering.factorise(A, ordering.nested_dissection_order(A))
    rng = np.random.default_rng(3)
    b, B = rng.standard_normal(A.shape[0]), rng.standard_normal((A.shape[0], 5))
    for rhs in (b, B):
        x = lu.solve(rhs)
        assert x.shape == rhs.shape
        assert np.abs(A @ x - rhs).max() < 1e-9 * np.abs(rhs).max()
    # partial pivoting in the same order (the direct complex solver's path), complex shift
    Ac = (K - (1e7 + 2e6j) * M).tocsc()
    luc = ordering.factorise(Ac, ordering.nested_dissection_order(Ac), symmetric=False)
    xc = luc.solve(b.astype(complex))
    assert np.abs(Ac @ xc - b).max() < 1e-9 * np.abs(b).max()


def test_nested_dissection_fills_less_than_minimum_degree_on_a_solid(plate):
    """The reason it is used: a 3-D brick mesh (measured: 0.75 of the entries here, 0.71 on the
    57 465-DOF hat disc)."""
    K, M, _ = plate
    A = (K - 1e7 * M).tocsc()
    mmd = ordering.factorise(A, None)
    nd = ordering.factorise(A, ordering.nested_dissection_order(A))
    assert nd.L.nnz + nd.U.nnz < 0.9 * (mmd.L.nnz + mmd.U.nnz)


def test_sturm_counts_agree_with_and_without_the_ordering(plate):
    K, M, _ = plate
    for sigma in (2 * np.pi * np.array([500.0, 10e3, 30e3])) ** 2:
        a = md.ShiftInvert(K, M, sigma, order=None)
        b = md.ShiftInvert(K, M, sigma, order=ordering.nested_dissection_order(K))
        assert a.count is not None and a.count == b.count
    assert b.count > 10


def test_band_modes_do_not_depend_on_the_ordering_or_the_numbering(plate, monkeypatch):
    """Nested dissection + block Lanczos against SuperLU's ordering + ARPACK, and renumbered."""
    K, M, _ = plate
    band_hz = (0.0, 40000.0)
    monkeypatch.setattr(ordering, "ND_MIN_DOF", 10 ** 9)
    monkeypatch.setattr(band, "BLOCK_MIN_DOF", 10 ** 9)
    ref = md.solve_modes(K, M, band_hz)
    monkeypatch.setattr(ordering, "ND_MIN_DOF", 100)
    monkeypatch.setattr(band, "BLOCK_MIN_DOF", 100)
    new = md.solve_modes(K, M, band_hz)
    assert ref.eigval.size == new.eigval.size > 10
    np.testing.assert_allclose(new.eigval, ref.eigval, rtol=1e-10)
    perm = np.random.default_rng(7).permutation(K.shape[0])
    ren = md.solve_modes(K[perm][:, perm].tocsc(), M[perm][:, perm].tocsc(), band_hz)
    np.testing.assert_allclose(ren.eigval, ref.eigval, rtol=1e-10)


def test_direct_complex_solve_is_the_same_through_the_ordering(plate, monkeypatch):
    """Sparse CEA of a plate with an unsymmetric (follower-like) coupling: both paths agree."""
    K, M, _ = plate
    n = K.shape[0]
    rng = np.random.default_rng(11)
    i = rng.choice(n, 40, replace=False)
    j = rng.choice(n, 40, replace=False)
    F = sp.csc_matrix((np.full(40, 2e8), (i, j)), shape=(n, n))
    Ku = (K + F).tocsc()
    monkeypatch.setattr(ordering, "ND_MIN_DOF", 10 ** 9)
    s_ref, _ = complex_modes(Ku, M, None, 1000.0, 20000.0, vectors=False)
    monkeypatch.setattr(ordering, "ND_MIN_DOF", 100)
    s_new, _ = complex_modes(Ku, M, None, 1000.0, 20000.0, vectors=False)
    assert s_ref.size == s_new.size > 3
    key = lambda s: s[np.lexsort((s.real, s.imag))]           # noqa: E731
    np.testing.assert_allclose(key(s_new), key(s_ref), rtol=1e-9, atol=1e-6)


def test_small_components_keep_superlu_ordering():
    A = sp.eye(50, format="csc")
    assert ordering.fill_reducing_order(A) is None
    assert isinstance(ordering.factorise(A, None), spla.SuperLU)
