"""Tests of the Greenwood–Williamson contact stiffness (squeal.physics.gw, squeal.thesis.gw_appendix, squeal.chapters.ch6.tables).

Independent references: closed forms of F_0 and F_1, adaptive quadrature of
eq 6.20, the moment recurrence and derivative identities, the large-h
asymptotic series, and the thesis's printed tables (tolerances as documented
in squeal.chapters.ch6.tables).
"""

import math

import numpy as np
import pytest
from scipy import integrate, optimize, special

from squeal.chapters.ch6 import tables as gt
from squeal.io.data import load_table
from squeal.physics import gw
from squeal.thesis import gw_appendix as ap
from squeal.thesis import interface_stiffness as _interface_stiffness


def quad_F(n, h):
    """F_n(h) of eq 6.20 by adaptive quadrature (independent of gw).

    With ``s = h + t^2`` the integrand ``2 t^(2n+1) phi(h + t^2)`` is smooth at
    the lower limit.
    """
    f = lambda t: 2 * t ** (2 * n + 1) * np.exp(-0.5 * (h + t * t) ** 2) / np.sqrt(2 * np.pi)  # noqa: E731
    hi = np.sqrt(max(-h, 0.0) + 40.0)
    return integrate.quad(f, 0.0, hi, epsabs=0, epsrel=1e-13, limit=400)[0]


# ----------------------------------------------------------------------------- F_n(h)
@pytest.mark.parametrize("n", [0, 0.5, 1, 1.5, 2, 3, 4.5, 10])
@pytest.mark.parametrize("h", [-45.0, -31.0, -29.0, -5.0, -1.0, 0.0, 0.3, 1.7, 2.49, 2.5, 3.0, 4.5, 6.0, 7.0, 12.0, 25.0])
def test_gw_integral_matches_quadrature(n, h):
    ref = quad_F(n, h)
    assert gw.gw_integral(n, h) == pytest.approx(ref, rel=1e-12, abs=1e-300)


def test_closed_forms_f0_f1():
    h = np.linspace(-6, 8, 57)
    q = 0.5 * special.erfc(h / np.sqrt(2))
    phi = np.exp(-h * h / 2) / np.sqrt(2 * np.pi)
    np.testing.assert_allclose(gw.gw_integral(0, h), q, rtol=1e-14)
    np.testing.assert_allclose(gw.gw_integral(1, h), phi - h * q, rtol=1e-9)


def test_values_at_zero_and_limit():
    # F_n(0) = 2^((n-1)/2) Gamma((n+1)/2) / sqrt(2 pi)
    for n in (0, 0.5, 1, 1.5, 2, 5):
        ref = 2 ** ((n - 1) / 2) * math.gamma((n + 1) / 2) / math.sqrt(2 * math.pi)
        assert gw.gw_integral(n, 0.0) == pytest.approx(ref, rel=1e-13)
    assert gw.separation_limit() == pytest.approx(gw.gw_integral(1.5, 0.0), rel=1e-14)
    assert gw.separation_limit() == pytest.approx(0.43002, abs=1e-5)
    # ratio at h = 0 is the Appendix I program's constant 0.9559787 (to its 6 digits)
    assert gw.stiffness_ratio(0.0) == pytest.approx(0.9559787, abs=2e-6)


def test_recurrence_and_derivative():
    h = np.linspace(-4, 9, 40)
    for n in (1.0, 1.5, 2.5, 4.0):
        # F_{n+1} = n F_{n-1} - h F_n (integration by parts)
        lhs = gw.gw_integral(n + 1, h)
        rhs = n * gw.gw_integral(n - 1, h) - h * gw.gw_integral(n, h)
        np.testing.assert_allclose(lhs, rhs, rtol=1e-8, atol=1e-300)
        # dF_n/dh = -n F_{n-1}
        d = 1e-5
        fd = (gw.gw_integral(n, h + d) - gw.gw_integral(n, h - d)) / (2 * d)
        np.testing.assert_allclose(fd, -n * gw.gw_integral(n - 1, h), rtol=1e-6)


def test_asymptotics():
    # large h: F_n ~ Gamma(n+1) phi(h) h^-(n+1) (1 - (n+1)(n+2)/(2 h^2) + (n+1)..(n+4)/(8 h^4))
    for n in (0.5, 1.5, 3.0):
        h = 25.0
        phi = math.exp(-h * h / 2) / math.sqrt(2 * math.pi)
        series = 1 - (n + 1) * (n + 2) / (2 * h * h) + (n + 1) * (n + 2) * (n + 3) * (n + 4) / (8 * h**4)
        ref = math.gamma(n + 1) * phi * h ** (-(n + 1)) * series
        assert gw.gw_integral(n, h) == pytest.approx(ref, rel=1e-6)
    # large negative h: F_n -> E[(s-h)^n]; exactly 1 + h^2 for n = 2, -h for n = 1
    assert gw.gw_integral(2, -35.0) == pytest.approx(1 + 35.0**2, rel=1e-14)
    assert gw.gw_integral(1, -20.0) == pytest.approx(20.0, rel=1e-14)
    # ratio F_1/2 / F_3/2 -> (2/3) h (1 + 5/(2 h^2) - 35/(4 h^4)) for large h (quotient of the
    # two series above); finite where the F_n themselves underflow (h = 60)
    for h, tol in ((30.0, 2e-7), (60.0, 5e-9)):
        ref = 2 / 3 * h * (1 + 2.5 / h**2 - 8.75 / h**4)
        assert gw.stiffness_ratio(h) == pytest.approx(ref, rel=tol)
    h = np.array([-3.0, 0.0, 1.0, 2.4, 2.6, 5.0, 9.0])
    np.testing.assert_allclose(gw.stiffness_ratio(h), gw.gw_integral(0.5, h) / gw.gw_integral(1.5, h), rtol=1e-13)


def test_scalar_and_array_io():
    assert isinstance(gw.gw_integral(1.5, 1.0), float)
    assert isinstance(gw.stiffness_ratio(1.0), float)
    assert isinstance(gw.separation(0.01), float)
    out = gw.gw_integral(1.5, np.zeros((2, 3)))
    assert out.shape == (2, 3)
    out = gw.gw_integral(np.array([0.0, 0.5, 1.5]), 1.0)
    np.testing.assert_allclose(out, [gw.gw_integral(n, 1.0) for n in (0.0, 0.5, 1.5)])


# ----------------------------------------------------------------------------- separation, stiffness
def test_separation_inverts_f32():
    r = np.logspace(-12, np.log10(0.4299), 30)
    h = gw.separation(r)
    assert np.all(h > 0)
    np.testing.assert_allclose(gw.gw_integral(1.5, h), r, rtol=1e-11)
    # independent root finder
    h2 = optimize.brentq(lambda x: quad_F(1.5, x) - 1.6311945e-3, 0, 10, xtol=1e-14)
    assert gw.separation(1.6311945e-3) == pytest.approx(h2, abs=1e-9)


def test_stiffness_independent_pipeline():
    """K at 10 bar from Table 6.2's printed beta/eta, quadrature and brentq only."""
    beta_d, beta_p, eta_d = 0.4348e-3, 14.35e-3, 39.34e6
    beta = beta_d * beta_p / (beta_d + beta_p)
    sigma, e, a0, load = 11.384e-6, 8.0e9, 3212e-6, 1734.9
    c = 4 / 3 * e * math.sqrt(beta) * eta_d * a0 * sigma**1.5
    h = optimize.brentq(lambda x: quad_F(1.5, x) - load / c, 0, 10, xtol=1e-14)
    k = 1.5 / sigma * quad_F(0.5, h) / quad_F(1.5, h) * load
    # Table 6.2's beta, eta are rounded to 4 figures: c known to ~2e-4, K to ~1e-5
    assert _interface_stiffness.thesis_contact_stiffness(10.0) == pytest.approx(k, rel=2e-4)
    assert gw.contact_stiffness(load, c, sigma) == pytest.approx(k, rel=1e-10)


def test_stiffness_scaling_laws():
    c, s = 1.0e6, 11.384e-6
    p = np.array([100.0, 1000.0, 5000.0])
    k = gw.contact_stiffness(p, c, s)
    # K(lambda P; lambda c) = lambda K(P; c)   (K depends on P/c and P only through P)
    np.testing.assert_allclose(gw.contact_stiffness(3 * p, 3 * c, s), 3 * k, rtol=1e-12)
    # K proportional to 1/sigma at fixed P/c
    np.testing.assert_allclose(gw.contact_stiffness(p, c, 2 * s), k / 2, rtol=1e-12)
    # dP/dd by finite differences of the separation: K = dP/d(d), d = sigma h
    d = 1e-3
    h1, h2 = gw.separation((p * (1 - d)) / c), gw.separation((p * (1 + d)) / c)
    np.testing.assert_allclose(2 * d * p / (s * (h1 - h2)), k, rtol=1e-5)


def test_k_linearity_in_pressure():
    """Eq 6.49's premise, quantified: K(P) is nearly linear from 3 bar up, but not proportional.

    For Gaussian summits K/P falls slowly with P (it would be constant only for
    an exponential height distribution), by 17 % between 1 and 11 bar.
    """
    p = np.arange(1.0, 12.0)
    k = _interface_stiffness.thesis_contact_stiffness(p)
    assert np.all(np.diff(k) > 0)
    kp = k / p
    assert np.all(np.diff(kp) < 0)  # sub-proportional
    assert 0.8 < kp[-1] / kp[0] < 0.9
    slope, icpt = np.polyfit(p[2:], k[2:], 1)  # 3-11 bar
    assert np.max(np.abs(k[2:] - (slope * p[2:] + icpt)) / k[2:]) < 0.02
    assert 44e6 < slope < 47e6 and icpt > 0  # a line with positive intercept, not through the origin


def test_surface_moments_and_rules():
    s = gw.Surface(11.384e-6, 57.0, 1088.3)
    assert s.m0 == pytest.approx(4 * s.rms**2 * math.atan(s.omega))
    assert s.summit_density == pytest.approx(s.m4 / (6 * math.pi * math.sqrt(3) * s.m2))
    assert s.summit_radius == pytest.approx(1 / (1.5 * math.sqrt(s.m4)))
    # from_material round-trips m2 for both rules
    for squared in (True, False):
        t = gw.Surface.from_material(51.78e-6, 81.0, 20e6, 8e9, squared=squared)
        ratio = 20e6 / 8e9
        assert t.m2 == pytest.approx(2 / math.pi * (ratio**2 if squared else ratio), rel=1e-10)
        y = gw.yield_strength_for_omega(t.omega, t.rms, t.decay, 8e9, squared=squared)
        assert y == pytest.approx(20e6, rel=1e-9)
    # small-Omega branch of the eq 6.32 solver
    w0 = 1e-3
    w = gw.omega_from_m2(4 * (w0**3 / 3 - w0**5 / 5 + w0**7 / 7), 1.0, 1.0)
    assert w == pytest.approx(w0, rel=1e-9)


def test_effective_modulus_and_radius():
    assert gw.effective_modulus(8e9, 0.25, 120e9, 0.25) == pytest.approx(8e9, rel=1e-14)
    assert gw.effective_radius(2.0, 2.0) == pytest.approx(1.0)


def test_omega_reconstruction_and_literal_path():
    """The printed Omega follow from sigma_y/E unsquared with own moduli; eq 6.30 as printed does not give them."""
    rec = _interface_stiffness.thesis_interface("reconstructed")
    assert rec.pad.omega == pytest.approx(24.148, abs=1e-3)
    assert rec.disc.omega == pytest.approx(1088.3, abs=0.1)
    lit = _interface_stiffness.thesis_interface("eq6.30")
    assert lit.pad.omega == pytest.approx(0.5884, abs=1e-3)
    assert lit.disc.omega == pytest.approx(704.54, abs=0.01)
    # inputs that would reproduce the printed Omega with eq 6.30 as printed (E' = 8 GPa)
    need = gt.omega_yield_needed().set_index("surface")
    assert need.loc["pad", "yield_needed_eq630_mpa"] == pytest.approx(400.0, rel=1e-4)
    assert need.loc["disc", "yield_needed_eq630_mpa"] == pytest.approx(428.95, rel=1e-4)
    # K at 10 bar drops by about 4.4 % on the literal path
    k_t, k_l = _interface_stiffness.thesis_interface().stiffness(1734.9), lit.stiffness(1734.9)
    assert k_l / k_t - 1 == pytest.approx(-0.0436, abs=0.002)


def test_nodal_stiffness():
    f = np.array([0.0, 10.0, 30.0, 60.0])
    k = gw.nodal_stiffness(f, 500e6)
    assert k.sum() == pytest.approx(500e6)
    np.testing.assert_allclose(k, f / f.sum() * 500e6)
    assert gw.nodal_stiffness([109.5], 496e6, 1735.0)[0] == pytest.approx(31.30e6, abs=0.05e6)


def test_line_force_and_baseline():
    assert _interface_stiffness.line_force(10.0) == pytest.approx(1734.9)
    assert isinstance(_interface_stiffness.thesis_contact_stiffness(10.0), float)
    k = _interface_stiffness.thesis_contact_stiffness(np.array([1.0, 10.0]))
    assert k.shape == (2,)
    assert k[1] == pytest.approx(_interface_stiffness.thesis_interface().stiffness(1734.9))
    assert 2000 < _interface_stiffness.max_pressure_bar() < 3000


# ----------------------------------------------------------------------------- Appendix I path
def test_appendix_graph_data_scale():
    g = ap.graph_h().set_index("log10_load_ratio")["h"]
    assert g.loc[-3.0] == pytest.approx(91 / 35)
    r = ap.graph_ratio().set_index("h")["ratio"]
    assert r.loc[2.0] == pytest.approx(66 / 17.8 * 0.5)


def test_appendix_program_reproduces_table_6_4_k():
    """Program path at 1735 N with each column's c_disc gives 479.7, 481.4, 480.9 MN/m (one printed unit)."""
    t4 = load_table("ch6_table6_4").set_index("case")
    for case, itf in gt.table_6_4_interfaces().items():
        if "printed inputs" in case:
            continue
        k = ap.appendix_stiffness(1735.0, itf.constant(), itf.disc.rms) * 1e-6
        assert k == pytest.approx(t4.loc[case.split(" (")[0], "k_10bar_mn_per_m"], abs=0.1)


def test_appendix_close_to_exact_within_reading_uncertainty_at_low_load():
    itf = _interface_stiffness.thesis_interface()
    run = ap.appendix_run(itf, 173.5 * np.arange(1, 12))
    dev = np.abs(run.k_graph_n_per_m / run.k_exact_n_per_m - 1)
    assert np.all(dev < 2 * run.reading_uncertainty)  # graph method within twice its reading error
    assert np.all((run.reading_uncertainty > 0.008) & (run.reading_uncertainty < 0.012))


# ----------------------------------------------------------------------------- bad input
@pytest.mark.parametrize(
    "call, match",
    [
        (lambda: gw.gw_integral(-0.5, 1.0), "n must be >= 0"),
        (lambda: gw.gw_integral(np.nan, 1.0), "n must be finite"),
        (lambda: gw.gw_integral(1.5, np.inf), "h must be finite"),
        (lambda: gw.separation(0.0), "load ratio"),
        (lambda: gw.separation(0.5), "positive mean-plane separation"),
        (lambda: gw.separation(1e-320), "load ratio"),
        (lambda: gw.contact_stiffness(0.0, 1e6, 1e-5), "load must be > 0"),
        (lambda: gw.contact_stiffness(-5.0, 1e6, 1e-5), "load must be > 0"),
        (lambda: gw.contact_stiffness(np.nan, 1e6, 1e-5), "load must be finite"),
        (lambda: gw.contact_stiffness(5e5, 1e6, 1e-5), "positive separation"),
        (lambda: gw.contact_stiffness(100.0, 1e6, 0.0), "rms must be > 0"),
        (lambda: gw.contact_stiffness(100.0, -1e6, 1e-5), "c must be > 0"),
        (lambda: gw.Surface(0.0, 57.0, 10.0), "rms must be > 0"),
        (lambda: gw.Surface(1e-5, -57.0, 10.0), "decay must be > 0"),
        (lambda: gw.Surface(1e-5, 57.0, np.inf), "omega must be finite"),
        (lambda: gw.Surface.from_material(1e-5, 0.0, 20e6, 8e9), "decay must be > 0"),
        (lambda: gw.Surface.from_material(1e-5, 57.0, 0.0, 8e9), "yield_strength must be > 0"),
        (lambda: gw.effective_modulus(8e9, 0.6, 1e11, 0.25), "nu1"),
        (lambda: _interface_stiffness.thesis_contact_stiffness(0.0), "pressure_bar must be > 0"),
        (lambda: _interface_stiffness.thesis_contact_stiffness(-1.0), "pressure_bar must be > 0"),
        (lambda: _interface_stiffness.thesis_contact_stiffness(np.nan), "pressure_bar must be finite"),
        (lambda: _interface_stiffness.thesis_contact_stiffness(5000.0), "pressure_bar must be <"),
        (lambda: _interface_stiffness.thesis_interface("guess"), "omega must be one of"),
        (lambda: _interface_stiffness.thesis_interface(pad_colour=1), "unknown override"),
        (lambda: gw.nodal_stiffness([1.0, -2.0], 1e8), "forces must be >= 0"),
        (lambda: gw.nodal_stiffness([0.0, 0.0], 1e8), "total force must be > 0"),
        (lambda: gw.nodal_stiffness([1.0], 0.0), "total_stiffness must be > 0"),
        (lambda: ap.appendix_separation(1e-6), "digitised range"),
        (lambda: ap.appendix_separation(0.5), "separation h must be > 0"),
        (lambda: ap.appendix_ratio(4.0), "digitised range"),
        (lambda: ap.appendix_stiffness(0.0, 1e6, 1e-5), "load must be > 0"),
    ],
)
def test_bad_input_raises(call, match):
    with pytest.raises(ValueError, match=match):
        call()
