"""Verification of the complex eigenvalue solver (squeal.solve.cea)."""

import functools
from concurrent.futures import ProcessPoolExecutor, ThreadPoolExecutor

import numpy as np
import pandas as pd
import pytest

from squeal.physics.lumped import plate_pad_model
from squeal.solve.cea import (
    DEFAULT_REL_TOL,
    complex_modes,
    convergence_study,
    from_ansys,
    instability_threshold,
    is_unstable,
    match_modes,
    residuals,
    to_ansys,
    to_sigma_f,
)
from squeal.solve.projection import LinearFamily, build_basis, interface_loads, project
from squeal.solve.sweeps import sweep
from squeal.solve.tracking import mac_matrix

FMIN, FMAX = 2000.0, 11000.0  # Hz, the thesis's CEA band (Appendix II STABILITY)


def _all_roots(K, M, C=None):
    """Reference: numpy.linalg.eig of the first-order companion matrix, omega >= 0."""
    n = K.shape[0]
    Mi = np.linalg.inv(M)
    C = np.zeros((n, n)) if C is None else C
    A = np.block([[np.zeros((n, n)), np.eye(n)], [-Mi @ K, -Mi @ C]])
    s = np.linalg.eigvals(A)
    s = s[s.imag >= -1e-9 * np.abs(s)]
    return s[np.lexsort((s.real, s.imag))]


@pytest.fixture(scope="module")
def model():
    return plate_pad_model()  # 336 DOFs, 24 interface pairs


# ------------------------------------------------------------------ small systems
def test_2x2_against_numpy():
    K = np.array([[2.0, 1.5], [-1.0, 1.0]])  # unsymmetric: a flutter pair
    M = np.diag([1.0, 2.0])
    s, V = complex_modes(K, M)
    lam = np.linalg.eigvals(np.linalg.solve(M, K))
    ref = 1j * np.sqrt(lam.astype(complex))
    ref = ref.real + 1j * np.abs(ref.imag)
    assert s.size == 2
    np.testing.assert_allclose(np.sort_complex(s), np.sort_complex(ref), rtol=1e-12)
    # both roots of a coalesced pair appear (sigma and -sigma, same omega)
    assert s[0].real < 0 < s[1].real
    np.testing.assert_allclose(s[0].imag, s[1].imag, rtol=1e-12)
    np.testing.assert_allclose(s[0].real, -s[1].real, rtol=1e-12)
    for i in range(2):
        r = (K + s[i] ** 2 * M) @ V[:, i]
        assert np.linalg.norm(r) < 1e-12 * np.linalg.norm(K)


def test_2x2_real_divergence_roots_kept():
    K = np.array([[-1.0, 0.0], [0.0, 4.0]])  # negative stiffness: s = +/-1
    s, _ = complex_modes(K, np.eye(2))
    np.testing.assert_allclose(s, [-1.0, 1.0, 2.0j], atol=1e-12)


@pytest.mark.parametrize("damped", [False, True])
def test_small_random_systems_against_numpy(damped):
    rng = np.random.default_rng(3)
    n = 7
    A = rng.normal(size=(n, n))
    M = A @ A.T + n * np.eye(n)
    B = rng.normal(size=(n, n))
    K = B @ B.T + n * np.eye(n) + 0.8 * rng.normal(size=(n, n))  # unsymmetric
    C = 0.05 * (B @ B.T) if damped else None
    s, V = complex_modes(K, M, C)
    ref = _all_roots(K, M, C)
    assert s.size == ref.size == n  # all roots oscillatory here: one per DOF with omega > 0
    i, j = match_modes(ref, s)
    np.testing.assert_allclose(s[j], ref[i], rtol=1e-9, atol=1e-12)
    # sorted by omega, omega >= 0
    assert np.all(np.diff(s.imag) >= 0) and np.all(s.imag >= 0)
    # normalisation: unit modal mass, largest entry real positive
    np.testing.assert_allclose(np.real(np.sum(V.conj() * (M @ V), axis=0)), 1.0, rtol=1e-10)
    big = V[np.argmax(np.abs(V), axis=0), np.arange(V.shape[1])]
    np.testing.assert_allclose(big.imag, 0.0, atol=1e-12)
    assert np.all(big.real > 0)
    assert residuals(K, M, C, s, V).max() < 1e-13


def test_singular_mass_falls_back_to_qz():
    K = np.array([[2.0, -1.0, 0.0], [-1.0, 2.0, -1.0], [0.0, -1.0, 2.0]])
    M = np.diag([1.0, 1.0, 0.0])  # massless DOF: static condensation
    s, V = complex_modes(K, M)
    Kc = K[:2, :2] - np.outer(K[:2, 2], K[2, :2]) / K[2, 2]
    ref = np.sort(np.sqrt(np.linalg.eigvalsh(Kc)))
    np.testing.assert_allclose(s.imag, ref, rtol=1e-12)


# ------------------------------------------------------------------ band, sorting
def test_band_filter_and_sorting(model):
    K = model.K(2e8, 0.4)
    s_all, _ = complex_modes(K, model.M, vectors=False)
    s, V = complex_modes(K, model.M, fmin_hz=FMIN, fmax_hz=FMAX)
    f = s.imag / (2 * np.pi)
    assert f.min() >= FMIN and f.max() <= FMAX
    f_all = s_all.imag / (2 * np.pi)
    assert s.size == np.sum((f_all >= FMIN) & (f_all <= FMAX)) > 30
    assert np.all(np.diff(s.imag) >= 0)
    same = np.isclose(s.imag[1:], s.imag[:-1], rtol=1e-12)
    assert np.all(s.real[1:][same] >= s.real[:-1][same])  # ties sorted by sigma
    assert V.shape == (model.n_dof, s.size)


def test_sparse_matches_dense(model):
    K = model.K(4e8, 0.4)
    sd, Vd = complex_modes(K, model.M, fmin_hz=FMIN, fmax_hz=FMAX)
    ss, Vs, info = complex_modes(K, model.M, fmin_hz=FMIN, fmax_hz=FMAX, dense_max=10,
                                 nev=20, return_info=True)
    assert info["solver"] == "sparse" and info["n_shifts"] > 1  # several shifts merged
    assert ss.size == sd.size
    np.testing.assert_allclose(ss, sd, rtol=1e-9, atol=1e-6)
    assert np.any(sd.real > 1.0)  # the case has genuine instabilities
    # eigenvectors agree (MAC ~ 1) for well-separated eigenvalues
    gap = np.minimum(np.abs(np.diff(sd, prepend=-1e9)), np.abs(np.diff(sd, append=1e9)))
    sep = gap > 1e-3 * np.abs(sd)
    mac = np.diag(mac_matrix(Vd, Vs))
    assert mac[sep].min() > 1 - 1e-8
    assert residuals(K, model.M, None, ss, Vs).max() < 1e-12


def test_sparse_damped_matches_dense(model):
    K = model.K(4e8, 0.4)
    C = 1e-6 * model.K_struct + 20.0 * model.M  # Rayleigh damping
    sd, _ = complex_modes(K, model.M, C, fmin_hz=FMIN, fmax_hz=FMAX, vectors=False)
    ss, Vs = complex_modes(K, model.M, C, fmin_hz=FMIN, fmax_hz=FMAX, dense_max=10)
    assert ss.size == sd.size
    np.testing.assert_allclose(ss, sd, rtol=1e-9, atol=1e-6)
    # damping moves the roots left: compare with the undamped roots, matched
    s0, _ = complex_modes(K, model.M, fmin_hz=FMIN, fmax_hz=FMAX, vectors=False)
    i, j = match_modes(s0, sd)
    assert np.median(sd[j].real - s0[i].real) < -10.0  # 1/s, alpha/2 = 10 alone
    assert residuals(K, model.M, C, ss, Vs).max() < 1e-10  # state-space ARPACK


def test_repeated_eigenvalues_kept_by_sparse(model):
    """Uncoupled: the periodic 'disc' has doublets; shift merging keeps both members."""
    K = model.K_struct
    sd, _ = complex_modes(K, model.M, fmin_hz=FMIN, fmax_hz=FMAX, vectors=False)
    ss, _ = complex_modes(K, model.M, fmin_hz=FMIN, fmax_hz=FMAX, dense_max=10, nev=15)
    n_double = np.sum(np.isclose(sd.imag[1:], sd.imag[:-1], rtol=1e-9))
    assert n_double >= 5
    assert ss.size == sd.size
    np.testing.assert_allclose(ss, sd, rtol=1e-9, atol=1e-6)


# ------------------------------------------------------------------ mu = 0 / threshold
@pytest.mark.parametrize("coupled", [True, False])
@pytest.mark.parametrize("solver", ["dense", "sparse", "projected"])
def test_mu_zero_real_parts_vanish(model, solver, coupled):
    """mu = 0 (coupled), and the uncoupled structure with its exact doublets."""
    K = model.K(3e8, 0.0) if coupled else model.K_struct
    kw = {}
    if solver == "sparse":
        kw = dict(dense_max=10)
    elif solver == "projected":
        b = build_basis(model.K_struct, model.M, FMAX, pairs=model.pairs)
        kw = dict(method="projected", basis=b)
    s, V = complex_modes(K, model.M, fmin_hz=FMIN, fmax_hz=FMAX, **kw)
    assert s.size > 30
    noise = np.max(np.abs(s.real) / np.abs(s))
    assert noise < 1e-10  # solver precision, far below the threshold
    assert noise < 1e-4 * DEFAULT_REL_TOL
    assert not np.any(is_unstable(s))


def test_threshold_definition():
    s = np.array([1e-3 + 1e4j, 1e-1 + 1e4j, -5.0 + 1e4j])
    thr = instability_threshold(s)
    np.testing.assert_allclose(thr, DEFAULT_REL_TOL * np.abs(s))
    np.testing.assert_array_equal(is_unstable(s), [False, True, False])
    # a large backward error raises the threshold (sqrt law near coalescence)
    assert instability_threshold(s, backward_error=1e-8)[0] == pytest.approx(
        10 * 1e-4 * abs(s[0]))


def test_unit_helpers():
    s = np.array([2 * np.pi * (7.5 + 8917j)])
    re, im = to_ansys(s)
    np.testing.assert_allclose([re[0], im[0]], [7.5, 8917.0])
    sig, f = to_sigma_f(s)
    np.testing.assert_allclose([sig[0], f[0]], [2 * np.pi * 7.5, 8917.0])
    np.testing.assert_allclose(from_ansys(7.5, 8917.0), s[0])


# ------------------------------------------------------------------ projection
@pytest.fixture(scope="module")
def basis(model):
    K_ref = model.K_struct + model.K_interface(2e8, 0.0, part="normal")
    return build_basis(K_ref, model.M, FMAX, pairs=model.pairs, cutoff_factor=2.0)


def test_basis_properties(model, basis):
    np.testing.assert_allclose(basis.Mr, np.eye(basis.size), atol=1e-10)
    assert basis.n_static > 0 and basis.n_modes > 0
    assert basis.omega.max() <= 2 * np.pi * 2.0 * FMAX
    L = interface_loads(model.n_dof, pairs=model.pairs)
    assert L.shape == (model.n_dof, 2 * len(model.pairs))
    np.testing.assert_allclose(L.sum(axis=0), 0.0)  # self-equilibrated patterns


@pytest.mark.parametrize("kc", [5e7, 2e8, 6e8])
def test_projected_matches_direct(model, basis, kc):
    """One basis, several Kc: frequencies and real parts agree with the direct solve."""
    K = model.K(kc, 0.4)
    sd, Vd = complex_modes(K, model.M, fmin_hz=FMIN, fmax_hz=FMAX)
    sp_, Vp = complex_modes(K, model.M, fmin_hz=0.9 * FMIN, fmax_hz=1.1 * FMAX,
                            method="projected", basis=basis)
    i, j = match_modes(sd, sp_)
    assert i.size == sd.size
    ds = sp_[j] - sd[i]
    assert np.max(np.abs(ds.imag) / sd.imag[i]) < 1e-6  # frequencies
    assert np.max(np.abs(ds.real)) < 1e-2  # real parts, 1/s
    assert np.any(sd.real > 1.0) or kc < 1e8  # real instabilities are compared
    assert np.array_equal(is_unstable(sd[i]), is_unstable(sp_[j]))
    mac = np.diag(mac_matrix(Vd[:, i], Vp[:, j]))
    assert np.median(mac) > 0.999


def test_modal_force_enrichment(model):
    """Enrichment from the modal interface forces K_c phi_j also converges."""
    Kn = model.K_interface(1.0, 0.0, part="normal")
    Kf = model.K_interface(1.0, 1.0, part="friction")
    b = build_basis(model.K_struct, model.M, FMAX, coupling=[Kn, Kf], cutoff_factor=2.0)
    b0 = build_basis(model.K_struct, model.M, FMAX, cutoff_factor=2.0)
    assert b.n_static > 0 and b0.n_static == 0
    K = model.K(4e8, 0.4)
    sd, _ = complex_modes(K, model.M, fmin_hz=FMIN, fmax_hz=FMAX, vectors=False)
    errs = []
    for bb in (b0, b):
        s, _ = complex_modes(K, model.M, fmin_hz=0.9 * FMIN, fmax_hz=1.1 * FMAX,
                             method="projected", basis=bb, vectors=False)
        i, j = match_modes(sd, s)
        errs.append(s[j] - sd[i])
    assert np.abs(errs[1]).max() < 1e-2  # 1/s
    assert np.abs(errs[1].real).max() < 1e-3  # real parts, 1/s
    assert np.abs(errs[0].real).max() > 10.0  # modes alone misplace real parts by >10 1/s
    assert np.abs(errs[0]).max() > 100 * np.abs(errs[1]).max()


def test_projected_via_reduced_family_equals_projected(model, basis):
    fam = LinearFamily(model.K_struct, model.K_interface(1.0, 0.4), model.M)
    Kr, Mr = basis.reduce_family(fam)(3e8)
    s1, Y = complex_modes(Kr, Mr, fmin_hz=FMIN, fmax_hz=FMAX)
    s2, V2 = complex_modes(model.K(3e8, 0.4), model.M, fmin_hz=FMIN, fmax_hz=FMAX,
                           method="projected", basis=basis)
    np.testing.assert_allclose(s1, s2, rtol=1e-10, atol=1e-8)
    Kr2, Mr2, Cr2 = project(basis, model.K(3e8, 0.4), model.M)
    np.testing.assert_allclose(Kr2, Kr, rtol=1e-8, atol=1e-8 * np.abs(Kr).max())
    assert Cr2 is None


def test_convergence_with_basis_size(model):
    K = model.K(4e8, 0.4)
    df = convergence_study(K, model.M, None, FMIN, FMAX, model.K_struct, pairs=model.pairs,
                           cutoff_factors=(1.2, 1.5, 2.0), n_static=(0, None))
    assert len(df) == 6 and np.all(df["n_found"] == df["n_ref"])
    no_static = df[df["n_static_req"] == 0].sort_values("cutoff_factor")
    enriched = df[df["n_static_req"] == -1].sort_values("cutoff_factor")
    # more modes -> smaller error; enrichment -> much smaller error at equal cutoff
    assert np.all(np.diff(no_static["max_abs_ds"]) < 0)
    assert np.all(enriched["max_abs_ds"].to_numpy() < 0.1 * no_static["max_abs_ds"].to_numpy())
    assert enriched["max_rel_ds"].iloc[-1] < 1e-7


def test_basis_input_checks(model):
    with pytest.raises(ValueError, match="symmetric"):
        build_basis(model.K(2e8, 0.4), model.M, FMAX)
    with pytest.raises(ValueError, match="fmax_hz"):
        build_basis(model.K_struct, model.M, -1.0)
    with pytest.raises(ValueError, match="basis"):
        complex_modes(model.K_struct, model.M, method="projected")


@pytest.mark.parametrize(
    "kwargs, match",
    [
        (dict(fmin_hz=-1.0), "fmin_hz"),
        (dict(fmin_hz=10.0, fmax_hz=5.0), "fmax_hz"),
        (dict(method="qr"), "method"),
    ],
)
def test_bad_arguments(kwargs, match):
    with pytest.raises(ValueError, match=match):
        complex_modes(np.eye(2), np.eye(2), **kwargs)


def test_shape_checks():
    with pytest.raises(ValueError, match="M"):
        complex_modes(np.eye(3), np.eye(2))
    with pytest.raises(ValueError, match="K"):
        complex_modes(np.ones((2, 3)), np.eye(2))


# ------------------------------------------------------------------ sweeps
def _build_or_fail(value, family):
    if value == 3e8:
        raise RuntimeError("deliberate failure at Kc = 3e8")
    return family(value)


@pytest.fixture(scope="module")
def small_family():
    m = plate_pad_model(n_r=4, n_t=12, pad_r=2, pad_t=3)
    return LinearFamily(m.K_struct, m.K_interface(1.0, 0.4), m.M)


def test_sweep_serial_threads_processes_agree(small_family):
    values = [1e8, 2e8, 4e8, 8e8]
    kw = dict(fmin_hz=1000.0, fmax_hz=20000.0)
    r0 = sweep(small_family, values, **kw)
    assert r0.errors.empty and len(r0.table) > 0
    assert list(r0.table["param"].unique()) == values
    with ThreadPoolExecutor(2) as ex:
        r1 = sweep(small_family, values, executor=ex, **kw)
    with ProcessPoolExecutor(2) as ex:
        r2 = sweep(small_family, values, executor=ex, **kw)
    for r in (r1, r2):
        pd.testing.assert_frame_equal(r.table, r0.table, rtol=1e-12)
        pd.testing.assert_frame_equal(r.branches, r0.branches, rtol=1e-12)


def test_sweep_reports_failing_point(small_family, capsys):
    values = [1e8, 3e8, 5e8]
    build = functools.partial(_build_or_fail, family=small_family)
    with pytest.warns(RuntimeWarning, match="1 of 3 points failed"):
        r = sweep(build, values, fmin_hz=1000.0, fmax_hz=20000.0, progress=True)
    assert list(r.errors["param"]) == [3e8]
    assert "deliberate failure" in r.errors["error"].iloc[0]
    assert r.modes[1] is None and r.modes[0] is not None
    assert set(r.table["param"]) == {1e8, 5e8}
    assert "sweep: 3/3 points" in capsys.readouterr().err
    with ProcessPoolExecutor(2) as ex, pytest.warns(RuntimeWarning):
        r2 = sweep(build, values, fmin_hz=1000.0, fmax_hz=20000.0, executor=ex)
    assert list(r2.errors["param"]) == [3e8]
    pd.testing.assert_frame_equal(r2.table, r.table)


def test_sweep_modes_kind_and_vectors(small_family):
    def solve(v):
        K, M = small_family(v)
        return complex_modes(K, M, fmin_hz=1000.0, fmax_hz=20000.0)

    r = sweep(solve, [1e8, 2e8], kind="modes", keep_vectors=True)
    assert r.modes[0][1] is not None
    cols = {"param", "point", "mode", "branch", "sigma", "omega", "f_hz", "sigma_ansys",
            "zeta", "sigma_thr", "unstable"}
    assert cols <= set(r.table.columns)
    np.testing.assert_allclose(r.table["sigma_ansys"], r.table["sigma"] / (2 * np.pi))
    with pytest.raises(ValueError, match="kind"):
        sweep(solve, [1.0], kind="eigen")


def test_projected_sweep_matches_direct_sweep(model, basis):
    fam = LinearFamily(model.K_struct, model.K_interface(1.0, 0.4), model.M)
    values = [1e8, 2e8, 4e8]
    rd = sweep(fam, values, fmin_hz=FMIN, fmax_hz=FMAX)
    rp = sweep(basis.reduce_family(fam), values, fmin_hz=FMIN, fmax_hz=FMAX)
    assert len(rd.table) == len(rp.table)
    np.testing.assert_allclose(rp.table["omega"], rd.table["omega"], rtol=1e-6)
    np.testing.assert_allclose(rp.table["sigma"], rd.table["sigma"], atol=1e-2)
    np.testing.assert_array_equal(rp.table["unstable"], rd.table["unstable"])
