"""Verification of damped complex modes and the critical friction coefficient (squeal.solve.damping)."""

import functools
import math

import numpy as np
import pytest

from squeal.chapters.beyond.damping_study import hoffmann_damped_mu_crit
from squeal.physics.lumped import HoffmannModel
from squeal.solve.cea import complex_modes
from squeal.solve.damping import (
    component_damping,
    critical_mu,
    growth_margin,
    modal_damping,
    rayleigh_damping,
)

H = HoffmannModel()
K1 = np.array([[0.0, H.k3], [0.0, 0.0]])           # d K / d mu


def _quartic_roots(h, mu):
    """Roots of det(s^2 M + s C + K(mu)) = 0 for the 2-DOF model (omega >= 0), closed form."""
    k11, k12, k22 = h.k_struct
    K22 = k22 + h.k3
    m, c1, c2 = h.m, h.c1, h.c2
    coeffs = [m * m, m * (c1 + c2), m * (k11 + K22) + c1 * c2, c1 * K22 + c2 * k11,
              k11 * K22 - k12 * (k12 + mu * h.k3)]
    r = np.roots(coeffs)
    r = r[r.imag >= 0]
    return r[np.lexsort((r.real, r.imag))]


@pytest.mark.parametrize("mu", [0.0, 0.2, 0.29, 0.5])
def test_damped_modes_match_characteristic_polynomial(mu):
    h = HoffmannModel(c1=0.03, c2=0.01)
    s, V = complex_modes(h.K(mu), h.M, h.C)
    np.testing.assert_allclose(s, _quartic_roots(h, mu), rtol=1e-10, atol=1e-12)
    R = h.K(mu) @ V + h.C @ V * s + h.M @ V * s**2
    assert np.abs(R).max() < 1e-12


@pytest.mark.parametrize("c1,c2", [(0.02, 0.0), (0.0, 0.02), (0.01, 0.03), (0.02, 0.02)])
def test_critical_mu_matches_routh_hurwitz(c1, c2):
    h = HoffmannModel(c1=c1, c2=c2)
    sharp = functools.partial(growth_margin, rel_tol=1e-12)      # onset at sigma = 0
    res = critical_mu(h.K(0.0), K1, h.M, h.C, mu_range=(0.0, 1.0), tol=1e-9, margin=sharp)
    assert res.status == "onset"
    assert res.mu == pytest.approx(hoffmann_damped_mu_crit(h), abs=1e-7)


def test_undamped_critical_mu_is_the_coalescence():
    res = critical_mu(H.K(0.0), K1, H.M, None, mu_range=(0.0, 1.0), tol=1e-10)
    assert res.mu == pytest.approx(H.mu_crit, abs=1e-8)


def test_destabilisation_paradox_on_two_dof_model():
    """Vanishing damping lowers mu_crit unless it is mass proportional (c1 = c2 here, M = m I)."""
    mu0 = H.mu_crit
    for eps in (1e-2, 1e-4):
        unequal = hoffmann_damped_mu_crit(HoffmannModel(c1=eps, c2=0.0))
        assert unequal < 0.9 * mu0                                  # lower, and stays lower
        equal = hoffmann_damped_mu_crit(HoffmannModel(c1=eps, c2=eps))
        assert equal >= mu0 - 1e-12
    # the eps -> 0 limit q (T - q) = det K, q = (r1 K22 + r2 k11)/(r1 + r2), below T^2/4
    k11, k12, k22 = H.k_struct
    K22, T = k22 + H.k3, k11 + k22 + H.k3
    mu_lim = (k11 * K22 - k12**2 - K22 * (T - K22)) / (k12 * H.k3)
    assert hoffmann_damped_mu_crit(HoffmannModel(c1=1e-7, c2=0.0)) == pytest.approx(mu_lim, rel=1e-5)


def test_no_instability_is_reported():
    res = critical_mu(H.K(0.0), K1, H.M, None, mu_range=(0.0, 0.2))
    assert res.status == "stable" and math.isnan(res.mu)
    res = critical_mu(H.K(0.0), K1, H.M, None, mu_range=(0.4, 0.6))
    assert res.status == "unstable at lower bound" and res.mu == 0.4


def test_rayleigh_and_modal_damping():
    K, M = H.K(0.0), H.M
    C = rayleigh_damping(M, K, 0.1, 0.01)
    np.testing.assert_allclose(C, 0.1 * M + 0.01 * K)
    zeta = 0.02
    Cm = modal_damping(K, M, zeta)
    w2, Phi = np.linalg.eigh(K)                                    # M = I
    np.testing.assert_allclose(Phi.T @ Cm @ Phi, np.diag(2 * zeta * np.sqrt(w2)), atol=1e-14)
    s, _ = complex_modes(K, M, Cm)
    np.testing.assert_allclose(-s.real / np.abs(s), zeta, rtol=1e-10)   # each mode at zeta
    Cc = component_damping(K, M, {"a": [0], "b": [1]}, {"a": 0.01, "b": 0.0})
    assert Cc[1, 1] == 0 and Cc[0, 1] == 0 and Cc[0, 0] == pytest.approx(2 * 0.01 * math.sqrt(K[0, 0]))
    with pytest.raises(ValueError, match="zeta"):
        modal_damping(K, M, -0.1)
    with pytest.raises(ValueError, match="beta"):
        rayleigh_damping(M, K, 0.0, -1.0)
