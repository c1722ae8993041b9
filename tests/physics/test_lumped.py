"""Verification of the lumped friction models (squeal.physics.lumped) through the CEA solver."""

import math

import numpy as np
import pytest
from scipy.optimize import brentq

from squeal.physics.lumped import HoffmannModel, plate_pad_model
from squeal.solve.cea import complex_modes, instability_threshold, is_unstable

H = HoffmannModel()


def _max_sigma_excess(mu, model=H):
    s, _ = complex_modes(model.K(mu), model.M, vectors=False)
    return np.max(s.real - instability_threshold(s))


def test_stiffness_structure():
    k11, k12, k22 = H.k_struct
    K = H.K(0.3)
    assert K[0, 0] == pytest.approx(k11) and K[1, 1] == pytest.approx(k22 + H.k3)
    assert K[1, 0] == pytest.approx(k12)
    assert K[0, 1] - K[1, 0] == pytest.approx(0.3 * H.k3)  # only friction is unsymmetric
    np.testing.assert_array_equal(H.K(0.0), H.K(0.0).T)


def test_closed_form_matches_solver():
    for mu in (0.0, 0.1, 0.28, 0.3, 0.6):
        s, _ = complex_modes(H.K(mu), H.M)
        np.testing.assert_allclose(s, H.eigenvalues(mu), rtol=1e-12, atol=1e-12)


def test_stable_below_unstable_above():
    mc = H.mu_crit
    assert mc == pytest.approx(1 / (2 * math.sqrt(3)), rel=1e-14)  # defaults
    for mu in (0.0, 0.5 * mc, 0.99 * mc):
        s, _ = complex_modes(H.K(mu), H.M)
        assert not np.any(is_unstable(s))
        assert np.max(np.abs(s.real)) < 1e-12
    for mu in (1.01 * mc, 1.5 * mc, 3 * mc):
        s, _ = complex_modes(H.K(mu), H.M)
        assert np.sum(is_unstable(s)) == 1


def test_onset_root_find_matches_closed_form():
    """Root of max sigma(mu) - threshold, by brentq on the numerical CEA."""
    mu_num = brentq(_max_sigma_excess, 0.05, 1.0, xtol=1e-12, rtol=1e-14)
    assert abs(mu_num - H.mu_crit) < 1e-6


def test_onset_for_other_parameters():
    h = HoffmannModel(m=2.0, k1=3e5, k2=1e5, alpha1_deg=135.0, alpha2_deg=20.0, k3=2e5)
    assert 0 < h.mu_crit < 10
    mu_num = brentq(lambda mu: _max_sigma_excess(mu, h), 1e-3, 10.0, xtol=1e-12)
    assert abs(mu_num - h.mu_crit) < 1e-6 * max(1.0, h.mu_crit)


def test_frequencies_coalesce():
    mc = H.mu_crit
    gaps = []
    for eps in (1e-2, 1e-4, 1e-6):
        s, _ = complex_modes(H.K(mc * (1 - eps)), H.M)
        gaps.append(s[1].imag - s[0].imag)
    # the gap closes like sqrt(mu_crit - mu)
    np.testing.assert_allclose(np.array(gaps[:-1]) / np.array(gaps[1:]), 10.0, rtol=1e-2)
    s, _ = complex_modes(H.K(mc * (1 + 1e-4)), H.M)
    assert s[0].imag == pytest.approx(s[1].imag, rel=1e-12)
    assert s[0].real == pytest.approx(-s[1].real, rel=1e-10)
    assert s[0].imag == pytest.approx(H.omega_crit, rel=1e-3)


def test_proportional_damping_closed_form():
    """C = c I = (c/m) M: each mode obeys s^2 + (c/m) s + lam = 0."""
    c = 0.05
    h = HoffmannModel(c1=c, c2=c)
    for mu in (0.1, 0.5):
        s, _ = complex_modes(h.K(mu), h.M, h.C)
        lam = np.linalg.eigvals(h.K(mu) / h.m).astype(complex)
        d = np.sqrt(c**2 / (4 * h.m**2) - lam)
        roots = np.concatenate([-c / (2 * h.m) + d, -c / (2 * h.m) - d])
        ref = roots[roots.imag >= 0]
        ref = ref[np.argsort(ref.imag)]  # complex_modes sorts by omega
        np.testing.assert_allclose(s, ref, rtol=1e-10)
        assert np.all(s.real < H.eigenvalues(mu).real.max() + 1e-12)


def test_positive_coupling_gives_divergence_not_flutter():
    h = HoffmannModel(alpha1_deg=30.0, alpha2_deg=60.0)
    assert h.k_struct[1] > 0 and h.mu_crit == math.inf
    md = h.mu_divergence
    assert 0 < md < math.inf
    s, _ = complex_modes(h.K(0.99 * md), h.M)
    assert not np.any(is_unstable(s))
    s, _ = complex_modes(h.K(1.01 * md), h.M)
    unst = s[is_unstable(s)]
    assert unst.size == 1 and unst[0].imag == 0.0  # a real root: static divergence
    assert H.mu_divergence == math.inf


@pytest.mark.parametrize("field", ["m", "k1", "k3", "c1"])
def test_bad_parameters(field):
    with pytest.raises(ValueError, match=field):
        HoffmannModel(**{field: -1.0})


def test_plate_pad_model_structure():
    m = plate_pad_model()
    Ks = m.K_struct
    assert abs(Ks - Ks.T).max() == 0
    assert np.all(np.linalg.eigvalsh(m.M.toarray()) > 0)
    assert len(m.pairs) == 2 * 3 * 4 and set(m.sides) == {1, -1}
    np.testing.assert_allclose(m.weights[m.sides == 1].sum(), 1.0)
    K = m.K(2e8, 0.4)
    skew = (K - K.T).toarray()
    F = m.K_interface(2e8, 0.4, part="friction")
    np.testing.assert_allclose(skew, (F - F.T).toarray(), atol=1e-6)
    # each disc node of the contact patch is coupled to both pads
    disc = m.pairs[:, 1]
    assert np.all(np.bincount(disc)[np.unique(disc)] == 2)
    mr = plate_pad_model(refine=2)
    assert mr.n_dof == 4 * m.n_dof
    with pytest.raises(ValueError, match="refine"):
        plate_pad_model(refine=0)
