"""Verification of the eigenvalue sensitivities (squeal.solve.sensitivity) on the 2-DOF model."""

import math

import numpy as np
import pytest

from squeal.fe.elements.interface import assemble_interface
from squeal.physics.lumped import HoffmannModel, plate_pad_model
from squeal.solve.cea import complex_modes
from squeal.solve.sensitivity import (
    central_difference,
    eigenvalue_derivative,
    interface_pair_derivatives,
    left_eigenvectors,
    modes_with_left,
)

H = HoffmannModel()
DK_DMU = np.array([[0.0, H.k3], [0.0, 0.0]])      # d K(mu) / d mu (friction term)


def _closed_form_dsdmu(mu):
    """d s / d mu of the closed form: s = j sqrt(lam), lam = (T +/- sqrt(D)) / 2m."""
    k11, k12, k22 = H.k_struct
    T = k11 + k22 + H.k3
    D = complex(H.discriminant(mu))
    out = []
    for sign in (-1, 1):
        lam = (T + sign * np.sqrt(D)) / (2 * H.m)
        dlam = sign * 4 * k12 * H.k3 / (4 * H.m * np.sqrt(D))
        s = 1j * np.sqrt(lam)
        ds = 1j * dlam / (2 * np.sqrt(lam))
        if s.imag < 0:                   # the omega >= 0 root is -s: same derivative sign flip
            s, ds = -s, -ds
        out.append((s, ds))
    return out


def _nearest(s_all, s0):
    return int(np.argmin(np.abs(s_all - s0)))


@pytest.mark.parametrize("mu", [0.1, 0.25, 0.35, 0.6])
def test_adjoint_matches_closed_form(mu):
    s, Phi, Psi = modes_with_left(H.K(mu), H.M)
    ds = eigenvalue_derivative(s, Phi, Psi, H.M, dK=DK_DMU)
    for s_ref, ds_ref in _closed_form_dsdmu(mu):
        i = _nearest(s, s_ref)
        assert abs(s[i] - s_ref) < 1e-12 * abs(s_ref)
        assert abs(ds[i] - ds_ref) <= 1e-9 * abs(ds_ref)


@pytest.mark.parametrize("mu", [0.1, 0.35, 0.6])
def test_adjoint_matches_central_differences(mu):
    s, Phi, Psi = modes_with_left(H.K(mu), H.M)
    ds = eigenvalue_derivative(s, Phi, Psi, H.M, dK=DK_DMU)
    for i in range(s.size):
        fd = central_difference(lambda p: complex_modes(H.K(p), H.M, vectors=False)[0],
                                mu, 1e-5, s[i])
        assert abs(fd - ds[i]) <= 1e-4 * abs(ds[i])


def test_mass_derivative_term():
    """d s / d m with dM = I: s scales as 1/sqrt(m), so ds/dm = -s / (2m)."""
    mu = 0.2
    s, Phi, Psi = modes_with_left(H.K(mu), H.M)
    ds = eigenvalue_derivative(s, Phi, Psi, H.M, dM=np.eye(2))
    np.testing.assert_allclose(ds, -s / (2 * H.m), rtol=1e-12)


def test_damped_derivative_matches_differences():
    Hd = HoffmannModel(c1=0.02, c2=0.05)
    dC = np.diag([1.0, 0.0])                    # d C / d c1
    s, Phi, Psi = modes_with_left(Hd.K(0.4), Hd.M, Hd.C)
    ds = eigenvalue_derivative(s, Phi, Psi, Hd.M, C=Hd.C, dC=dC)
    for i in range(s.size):
        fd = central_difference(
            lambda c: complex_modes(Hd.K(0.4), Hd.M, np.diag([c, 0.05]), vectors=False)[0],
            0.02, 1e-6, s[i])
        assert abs(fd - ds[i]) <= 1e-4 * abs(ds[i])


def test_left_vectors_by_inverse_iteration_match_dense():
    mu = 0.5
    s, Phi, Psi = modes_with_left(H.K(mu), H.M)
    Psi2 = left_eigenvectors(H.K(mu), H.M, None, s, Phi)
    for i in range(s.size):                      # same direction (up to a complex factor)
        c = np.vdot(Psi[:, i], Psi2[:, i]) / (np.linalg.norm(Psi[:, i]) * np.linalg.norm(Psi2[:, i]))
        assert abs(abs(c) - 1.0) < 1e-10


def test_coalescence_derivative_diverges_as_inverse_sqrt():
    """Just past the exceptional point sigma ~ c sqrt(mu - mu_c): dsigma/dmu sqrt(mu - mu_c) -> c / 2."""
    mc, wc = H.mu_crit, H.omega_crit
    k11, k12, k22 = H.k_struct
    limit = math.sqrt(-4 * k12 * H.k3) / (8 * H.m * wc)
    prods = []
    for eps in (1e-3, 1e-5, 1e-7):
        s, Phi, Psi = modes_with_left(H.K(mc + eps), H.M)
        ds = eigenvalue_derivative(s, Phi, Psi, H.M, dK=DK_DMU)
        i = int(np.argmax(s.real))
        prods.append(ds[i].real * math.sqrt(eps))
        assert ds[i].real > 0.5 * limit / math.sqrt(eps)      # grows without bound
    assert abs(prods[-1] - limit) < 1e-3 * limit
    assert abs(prods[0] - limit) > abs(prods[-1] - limit)   # converges to the limit


def test_interface_pairs_sum_to_kc_derivative():
    """Sum_i w_i ds/dk_i = ds/dKc (k_i = w_i Kc) and one pair matches its own difference."""
    pp = plate_pad_model(n_r=4, n_t=12, pad_r=2, pad_t=3)
    kc, mu = 3e6, 0.5
    K = pp.K(kc, mu)
    s, V = complex_modes(K, pp.M, None, 0.0, None)
    Psi = left_eigenvectors(K, pp.M, None, s, V)
    dsk = interface_pair_derivatives(s, V, Psi, pp.M, pp.pairs, mu, pp.sides)
    dKc = pp.K_interface(1.0, mu)
    ds_kc = eigenvalue_derivative(s, V, Psi, pp.M, dK=dKc)
    np.testing.assert_allclose(dsk @ pp.weights, ds_kc, rtol=1e-9, atol=1e-12 * np.abs(ds_kc).max())
    i = int(np.argmax(np.abs(ds_kc)))
    j = int(np.argmax(np.abs(dsk[i])))
    Kj = assemble_interface(pp.pairs[j:j + 1], 1.0, mu, pp.sides[j:j + 1], pp.n_dof)
    h = 1e-4 * kc * pp.weights[j]
    fd = central_difference(lambda p: complex_modes(K + (p - 0.0) * Kj, pp.M, None, 0.0, None,
                                                    vectors=False)[0], 0.0, h, s[i])
    assert abs(fd - dsk[i, j]) <= 1e-4 * abs(dsk[i, j])


def test_errors_name_the_parameter():
    s, Phi, Psi = modes_with_left(H.K(0.2), H.M)
    with pytest.raises(ValueError, match="dK"):
        eigenvalue_derivative(s, Phi, Psi, H.M)
    with pytest.raises(ValueError, match="h"):
        central_difference(lambda p: s, 0.2, 0.0, s[0])
