"""Block shift-invert Lanczos (large components) against ARPACK on the same factorisation."""

import numpy as np
import pytest
import scipy.sparse as sp

import squeal.solve.modal as md
from squeal.solve.cea import complex_modes
from squeal.solve.modal import band
from squeal.thesis.coupled import coupled_model


def _square_laplacian(k):
    """5-point Laplacian on a k x k grid (Dirichlet) with a lumped mass: many double eigenvalues."""
    T = sp.diags([-np.ones(k - 1), 2 * np.ones(k), -np.ones(k - 1)], [-1, 0, 1])
    K = (sp.kron(T, sp.eye(k)) + sp.kron(sp.eye(k), T)).tocsc() * 1e6
    M = sp.eye(k * k, format="csc") * 1e-3
    return K, M


def test_block_lanczos_finds_every_eigenvalue_with_doublets():
    K, M = _square_laplacian(40)
    hi = 0.25 * md.shift_scale(K, M)
    sh, top = md.ShiftInvert(K, M, 0.0), md.ShiftInvert(K, M, hi)
    cnt = top.count
    lam, V = md.block_lanczos(K, M, sh, cnt, 0.0, hi)
    ref = np.sort(np.linalg.eigvalsh(K.toarray() / 1e-3))
    ref = ref[ref < hi]
    assert lam.size == cnt == ref.size
    np.testing.assert_allclose(np.sort(lam), ref, rtol=1e-9)
    assert np.sum(np.isclose(ref[1:], ref[:-1], rtol=1e-10)) > 5      # doublets were there
    np.testing.assert_allclose(V.T @ (M @ V), np.eye(cnt), atol=1e-8)
    R = K @ V - (M @ V) * lam
    assert np.abs(R).max() < 1e-6 * np.abs(K @ V).max()


def test_block_lanczos_gives_up_when_capped():
    K, M = _square_laplacian(30)
    hi = 0.25 * md.shift_scale(K, M)
    sh, top = md.ShiftInvert(K, M, 0.0), md.ShiftInvert(K, M, hi)
    assert md.block_lanczos(K, M, sh, top.count, 0.0, hi, max_vectors=16) is None


@pytest.fixture(scope="module")
def model():
    return coupled_model(kc=250e6, form="full", disc_refine=2, pad_refine=2)


def test_basis_with_block_lanczos_equals_arpack_basis(model, monkeypatch):
    """The whole projection basis: the same modes and the same projected eigenvalues."""
    m = model
    m.clear_cache()
    ref = m.basis()
    monkeypatch.setattr(band, "BLOCK_MIN_DOF", 1000)    # read where band_pairs is
    m.clear_cache()
    new = m.basis()
    m.clear_cache()
    assert (new.n_modes, new.n_static) == (ref.n_modes, ref.n_static)
    np.testing.assert_allclose(new.omega, ref.omega, rtol=1e-9)
    fr, fn = ref.reduce_family(m.family("kc")), new.reduce_family(m.family("kc"))
    sr = complex_modes(*fr(250e6), fmin_hz=1800, fmax_hz=12000, vectors=False)[0]
    sn = complex_modes(*fn(250e6), fmin_hz=1800, fmax_hz=12000, vectors=False)[0]
    assert sr.size == sn.size
    np.testing.assert_allclose(np.sort_complex(sn), np.sort_complex(sr), rtol=0, atol=1e-5)
