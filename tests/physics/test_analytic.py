"""Verification of the analytical references: Kirchhoff annular plate and Euler-Bernoulli beam."""

import numpy as np
import pytest
import scipy.linalg as sla
from numpy.polynomial import legendre as L

from squeal.physics import analytic as an

A, B, NU = 0.068, 0.120, 0.3          # thesis disc radii (Appendix II SUBDISC)
E, RHO, T = 120e9, 7520.0, 0.0102


@pytest.mark.parametrize("inner", ["pinned", "clamped"])
@pytest.mark.parametrize("n", [0, 1, 2, 4, 6, 8])
def test_rayleigh_quotient_of_the_analytical_mode(inner, n):
    """Energy quotient of the Bessel mode equals k^4: edge operators M_r, V_r are right."""
    k4, rq = an.annular_plate_rayleigh(A, B, NU, n, inner=inner)
    assert rq == pytest.approx(k4, rel=1e-6)


def _ritz_k4(n, inner, deg=16):
    """Independent Rayleigh-Ritz bound on k^4 (D = rho t = 1) with polynomial trial functions."""
    p = 1 if inner == "pinned" else 2
    xg, wg = L.leggauss(120)
    r = A + (B - A) * (xg + 1) / 2
    w = wg * (B - A) / 2
    x = (r - A) / (B - A)
    funcs = []
    for j in range(deg):
        c = np.zeros(j + 1)
        c[j] = 1
        P = L.Legendre(c, domain=[0, 1])
        base = np.polynomial.Polynomial([0, 1]) ** p
        f = P.convert(kind=np.polynomial.Polynomial) * base
        funcs.append(f)
    s = 1 / (B - A)
    R0 = np.array([f(x) for f in funcs])
    R1 = np.array([f.deriv(1)(x) * s for f in funcs])
    R2 = np.array([f.deriv(2)(x) * s**2 for f in funcs])
    krr = R2
    ktt = R1 / r - n**2 * R0 / r**2
    krt = n * (R1 / r - R0 / r**2)
    wr = w * r
    Kr = (np.einsum("ip,jp,p->ij", krr + ktt, krr + ktt, wr)
          - (1 - NU) * (np.einsum("ip,jp,p->ij", krr, ktt, wr)
                        + np.einsum("ip,jp,p->ij", ktt, krr, wr)
                        - 2 * np.einsum("ip,jp,p->ij", krt, krt, wr)))
    Mr = np.einsum("ip,jp,p->ij", R0, R0, wr)
    return sla.eigh(Kr, Mr, eigvals_only=True)[0]


@pytest.mark.parametrize("inner", ["pinned", "clamped"])
@pytest.mark.parametrize("n", [0, 2, 5, 8])
def test_bessel_roots_agree_with_independent_ritz(inner, n):
    kb, _ = an.annular_plate_mode(A, B, NU, n, inner=inner)
    ritz = _ritz_k4(n, inner)
    assert ritz >= kb**4 * (1 - 1e-9)                  # Ritz is an upper bound
    assert ritz == pytest.approx(kb**4, rel=1e-7)


def test_frequency_scaling_and_roots_order():
    f = an.annular_plate_frequencies(A, B, T, E, NU, RHO, 3, inner="clamped", n_roots=3)
    assert np.all(np.diff(f) > 0)
    f2 = an.annular_plate_frequencies(A, B, 2 * T, E, NU, RHO, 3, inner="clamped", n_roots=3)
    np.testing.assert_allclose(f2, 2 * f, rtol=1e-10)  # Kirchhoff plate: f ~ t
    # the thesis disc's pinned inner edge: orders 2..8 increase monotonically
    fp = [an.annular_plate_frequencies(A, B, T, E, NU, RHO, n, inner="pinned")[0]
          for n in range(2, 9)]
    assert np.all(np.diff(fp) > 0)


def test_beam_roots_and_frequency():
    np.testing.assert_allclose(an.beam_roots("clamped-free", 4),
                               [1.8751040687, 4.6940911330, 7.8547574382, 10.9955407349],
                               rtol=1e-9)
    np.testing.assert_allclose(an.beam_roots("free-free", 3),
                               [4.7300407449, 7.8532046241, 10.9956078380], rtol=1e-9)
    L_, E_, I_, rho, A_ = 0.2, 2e11, 1e-8 / 12, 7800.0, 1e-4
    f = an.euler_bernoulli_frequencies(L_, E_, I_, rho, A_, 2)
    assert f[0] == pytest.approx(1.8751040687**2 / (2 * np.pi * L_**2)
                                 * np.sqrt(E_ * I_ / (rho * A_)), rel=1e-9)
    np.testing.assert_allclose(an.euler_bernoulli_frequencies(L_, E_, I_, rho, A_, 3,
                                                              "pinned-pinned"),
                               (np.pi * np.arange(1, 4)) ** 2 / (2 * np.pi * L_**2)
                               * np.sqrt(E_ * I_ / (rho * A_)), rtol=1e-12)


def test_bad_input():
    with pytest.raises(ValueError, match="a, b"):
        an.annular_plate_frequencies(0.1, 0.05, T, E, NU, RHO, 2)
    with pytest.raises(ValueError, match="n"):
        an.annular_plate_frequencies(A, B, T, E, NU, RHO, -1)
    with pytest.raises(ValueError, match="inner"):
        an.annular_plate_frequencies(A, B, T, E, NU, RHO, 2, inner="glued")
    with pytest.raises(ValueError, match="bc"):
        an.beam_roots("sliding")
