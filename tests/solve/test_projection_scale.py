"""Verification of the fast projection basis (issue 13 §5): factorisation reuse, block-wise
static solves, the compressed interface vectors, projected against direct on a refined model.

Timings are in ``benchmarks/bench_scale.py``, never here.
"""

import numpy as np
import pytest
import scipy.sparse as sp

from squeal.brake.model import STATIC_TOL, interface_load_matrix
from squeal.solve.cea import complex_modes, match_modes
from squeal.solve.modal import solve_modes
from squeal.solve.projection import (
    assemble_basis,
    component_basis,
    interface_loads,
    static_vectors,
)
from squeal.thesis.coupled import coupled_model

KC = 250e6
BAND = (2000.0, 11000.0)
CUT = 33000.0


def _projected(basis, model, kc=KC):
    fam = basis.reduce_family(model.family("kc"))
    s, _ = complex_modes(*fam(kc), fmin_hz=0.9 * BAND[0], fmax_hz=1.1 * BAND[1], vectors=False)
    return s


def _diff(s_ref, s):
    """Largest |d sigma| (1/s) and |d f| (Hz) of the reference modes in BAND, matched."""
    sel = (s_ref.imag >= 2 * np.pi * BAND[0]) & (s_ref.imag <= 2 * np.pi * BAND[1])
    i, j = match_modes(s_ref[sel], s)
    assert i.size == sel.sum()
    d = s[j] - s_ref[sel][i]
    return np.abs(d.real).max(), np.abs(d.imag).max() / (2 * np.pi)


def _spd_block(rng, n):
    A = rng.standard_normal((n, n))
    return A @ A.T + n * np.eye(n)


def test_static_vectors_blockwise_equal_dense_solve():
    """Block-wise factorisation (uncoupled blocks found from the graph) = one dense solve."""
    rng = np.random.default_rng(3)
    K = sp.block_diag([_spd_block(rng, 7), _spd_block(rng, 5), _spd_block(rng, 9)], format="csr")
    M = sp.block_diag([np.eye(7), 2 * np.eye(5), np.eye(9)], format="csr")
    L = interface_loads(21, pairs=[[-1, 2, 8, 9], [-1, 3, 15, 16]])
    X, a = static_vectors(K, M, L, 10.0)
    ref = np.linalg.solve(K.toarray() - a * M.toarray(), L)
    assert np.allclose(X, ref, rtol=1e-10, atol=1e-14)


def test_component_basis_equals_separate_solves():
    """One factorisation per component (count, Lanczos, static) = modes and static solved apart."""
    m = coupled_model(form="full")
    active = m.pairs["force_n"].to_numpy() > 0
    L = interface_loads(m.n_dof, pairs=m.interface_dofs[active])
    comps = list(m.component_dofs().values())
    b = component_basis(m.K_struct, m.M, CUT, L, components=comps)
    lam, cols = [], []
    for d in comps:
        md = solve_modes(m.K_struct[d][:, d], m.M[d][:, d], band_hz=(0.0, CUT))
        P = np.zeros((m.n_dof, len(md)))
        P[d] = md.shapes
        lam.append(md.eigval)
        cols.append(P)
    lam = np.concatenate(lam)
    o = np.argsort(lam)
    X, a = static_vectors(m.K_struct, m.M, L, 0.0)
    ref = assemble_basis(m.M, lam[o], np.hstack(cols)[:, o], X, L, a, None, 1e-10, CUT)
    assert (b.n_modes, b.n_static) == (ref.n_modes, ref.n_static)
    assert np.allclose(b.omega, ref.omega, rtol=1e-10)
    s, s_ref = _projected(b, m), _projected(ref, m)
    ds, df = _diff(s_ref, s)
    assert ds < 1e-6 and df < 1e-6


def test_component_basis_validates():
    m = coupled_model(form="reduced")
    L = interface_loads(m.n_dof, pairs=m.interface_dofs)
    with pytest.raises(ValueError, match="interface"):
        component_basis(m.K_struct, m.M, CUT, L, interface="modal")
    with pytest.raises(ValueError, match="static_tol"):
        component_basis(m.K_struct, m.M, CUT, L, static_tol=2.0)
    with pytest.raises(ValueError, match="L must have"):
        component_basis(m.K_struct, m.M, CUT, L[:-1])


@pytest.fixture(scope="module")
def refined():
    """Disc x2 and pads x2 (13 302 DOF, 370 pairs): a moderately refined model."""
    m = coupled_model(kc=KC, form="full", disc_refine=2, pad_refine=2)
    s_dir, _ = m.complex_modes(*BAND, vectors=False)
    return m, s_dir


def test_refined_basis_is_compressed(refined):
    """On the refined interface the default basis uses the compressed modal-force vectors."""
    m, _ = refined
    b = m.basis()
    active = m.pairs["force_n"].to_numpy() > 0
    n_patterns = interface_load_matrix(m, active).shape[1]
    assert b.n_static < 0.5 * n_patterns
    assert b.n_static <= 2 * b.n_modes


def test_compressed_vs_uncompressed_basis_agree(refined):
    """Compressed modal-force vectors (STATIC_TOL) vs one vector per pair pattern."""
    m, _ = refined
    active = m.pairs["force_n"].to_numpy() > 0
    L = interface_load_matrix(m, active)
    full = component_basis(m.K_struct, m.M, CUT, L, components=list(m.component_dofs().values()))
    comp = m.basis()
    ds, df = _diff(_projected(full, m), _projected(comp, m))
    assert STATIC_TOL == 1e-3
    assert ds < 0.5 and df < 1.0, (ds, df)


def test_projected_vs_direct_refined(refined):
    """|d sigma| < 0.5 1/s, |d f| < 1 Hz between the projected and the direct solution."""
    m, s_dir = refined
    ds, df = _diff(s_dir, _projected(m.basis(), m))
    assert ds < 0.5 and df < 1.0, (ds, df)


def test_basis_in_small_column_blocks_equals_one_block(monkeypatch):
    """The memory-bounded column blocks (static solves, residual vectors) and the sparse modal
    loads change no result: the thesis model's full-form basis, with pair-pattern and with
    modal interface vectors, in blocks of 8 columns equals the one-block basis to round-off."""
    import squeal.solve.projection as proj
    m = coupled_model(form="full")
    active = m.pairs["force_n"].to_numpy() > 0
    L = interface_loads(m.n_dof, pairs=m.interface_dofs[active])
    comps = list(m.component_dofs().values())
    kw = dict(components=comps, coupling=[m.K_normal_unit, m.K_friction_unit], static_tol=1e-3)

    def bases():
        return [component_basis(m.K_struct, m.M, CUT, L, interface=i, **kw) for i in ("pairs", "modal")]

    one = bases()
    monkeypatch.setattr(proj, "BLOCK_BYTES", 1)
    monkeypatch.setattr(proj, "SOLVE_BLOCK", 8)
    many = bases()
    for a, b in zip(one, many):
        assert (a.n_modes, a.n_static) == (b.n_modes, b.n_static)
        assert np.allclose(a.Phi, b.Phi, rtol=0, atol=1e-10 * np.abs(a.Phi).max())
