"""Verification of the band eigen-solver, Guyan reduction (thesis §4.2) and mode classification."""

import numpy as np
import pytest
import scipy.linalg as sla
import scipy.sparse as sp

import squeal.solve.modal as modal
from squeal.fe.assembly import assemble, cylindrical_frames
from squeal.fe.mesh import annulus_shell_mesh, box_brick_mesh
from squeal.solve.modal import disc_mode_order, guyan, guyan_compare, pad_mode_label, solve_modes
from squeal.solve.tracking import mac_matrix


def _brick_system(constrained=True):
    m = box_brick_mesh(0.1, 0.04, 0.02, 10, 4, 2, E=205e9, nu=0.3, rho=7750.0)
    asm = assemble(m)
    fixed = [(m.node_ids[np.isclose(m.coords[:, 0], 0)], "u")] if constrained else []
    c = asm.constrain(fixed)
    return c.K, c.M


def _dense_reference(K, M, lo, hi):
    lam = sla.eigh(K.toarray(), M.toarray(), eigvals_only=True)
    f = np.sign(lam) * np.sqrt(np.abs(lam)) / (2 * np.pi)
    return f[(f >= lo) & (f <= hi)]


def test_band_matches_dense_reference():
    K, M = _brick_system()
    lo, hi = 2000.0, 40000.0
    modes = solve_modes(K, M, band_hz=(lo, hi))
    ref = _dense_reference(K, M, lo, hi)
    assert len(modes) == ref.size > 10
    np.testing.assert_allclose(modes.freq_hz, ref, rtol=1e-9)
    G = modes.shapes.T @ (M @ modes.shapes)
    np.testing.assert_allclose(G, np.eye(len(modes)), atol=1e-9)
    R = K @ modes.shapes - (M @ modes.shapes) * modes.eigval
    assert np.abs(R).max() < 1e-6 * np.abs(K @ modes.shapes).max()


def test_band_split_into_many_shifts_gives_the_same_modes():
    K, M = _brick_system()
    one = solve_modes(K, M, band_hz=(2000.0, 40000.0))
    many = solve_modes(K, M, band_hz=(2000.0, 40000.0), k_max=5)
    assert many.n_solves > 3
    np.testing.assert_allclose(many.freq_hz, one.freq_hz, rtol=1e-9)
    assert np.all(np.diff(many.freq_hz) >= 0)
    single = np.r_[True, np.diff(one.freq_hz) > 1e-6 * one.freq_hz[1:]] & \
        np.r_[np.diff(one.freq_hz) > 1e-6 * one.freq_hz[:-1], True]
    C = mac_matrix(one.shapes, many.shapes, M)
    assert np.all(np.abs(np.diag(C)[single] - 1) < 1e-8)     # same shapes (non-repeated modes)
    # no duplicates: Gram matrix of the collected modes is the identity
    G = many.shapes.T @ (M @ many.shapes)
    np.testing.assert_allclose(G, np.eye(len(many)), atol=1e-8)


def test_fallback_without_sturm_counts(monkeypatch):
    """The interval-certification path (no inertia available) finds the same band."""
    K, M = _brick_system()
    ref = solve_modes(K, M, band_hz=(2000.0, 40000.0))
    orig = modal.ShiftInvert.__init__

    def no_count(self, *a, **k):
        orig(self, *a, **k)
        self.count = None

    monkeypatch.setattr(modal.ShiftInvert, "__init__", no_count)
    alt = solve_modes(K, M, band_hz=(2000.0, 40000.0))
    np.testing.assert_allclose(alt.freq_hz, ref.freq_hz, rtol=1e-9)


def test_free_structure_band_from_zero_returns_rigid_modes():
    K, M = _brick_system(constrained=False)
    modes = solve_modes(K, M, band_hz=(0.0, 3000.0))
    ref = _dense_reference(K, M, -1.0, 3000.0)
    assert np.sum(np.abs(modes.freq_hz) < 1.0) == 6
    np.testing.assert_allclose(modes.freq_hz[6:], ref[6:], rtol=1e-8)


def test_lowest_modes_and_bad_input():
    K, M = _brick_system()
    m = solve_modes(K, M, n_modes=5)
    ref = sla.eigh(K.toarray(), M.toarray(), eigvals_only=True, subset_by_index=(0, 4))
    np.testing.assert_allclose(m.eigval, ref, rtol=1e-9)
    with pytest.raises(ValueError, match="band_hz"):
        solve_modes(K, M)
    with pytest.raises(ValueError, match="band_hz"):
        solve_modes(K, M, band_hz=(5.0, 1.0))


def _chain(n=12, seed=0):
    """Spring chain with masses on every other DOF (the rest massless)."""
    rng = np.random.default_rng(seed)
    k = rng.uniform(1e5, 3e5, n + 1)
    K = np.zeros((n, n))
    for i in range(n + 1):                 # grounded at both ends
        for a in (i - 1, i):
            for b in (i - 1, i):
                if 0 <= a < n and 0 <= b < n:
                    K[a, b] += k[i] * (1 if a == b else -1)
    m = np.zeros(n)
    m[::2] = rng.uniform(0.5, 2.0, (n + 1) // 2)
    return K, np.diag(m), np.arange(0, n, 2)


def test_guyan_exact_for_static_condensation():
    """Massless slaves: Guyan reduction is exact (all finite eigenvalues preserved)."""
    K, M, masters = _chain()
    red = guyan(K, M, masters)
    lam_red = sla.eigh(red.K, red.M, eigvals_only=True)
    # finite eigenvalues of the full pencil: solve through the massive DOFs directly
    lam_full, _ = modal.dense_pairs(sp.csr_matrix(K), sp.csr_matrix(M), -1.0)
    np.testing.assert_allclose(np.sort(lam_full), lam_red, rtol=1e-10)
    # eq 4.7 and eq 4.11 written out
    s = np.setdiff1d(np.arange(K.shape[0]), masters)
    Kss_inv = np.linalg.inv(K[np.ix_(s, s)])
    Kms, Ksm = K[np.ix_(masters, s)], K[np.ix_(s, masters)]
    Mms, Msm, Mss = M[np.ix_(masters, s)], M[np.ix_(s, masters)], M[np.ix_(s, s)]
    np.testing.assert_allclose(red.K, K[np.ix_(masters, masters)] - Kms @ Kss_inv @ Ksm,
                               rtol=1e-10, atol=1e-6)
    K2, M2, _ = _chain(seed=3)
    M2 = M2 + 0.1 * np.eye(K2.shape[0])    # now slaves have mass: eq 4.11 in full
    red2 = guyan(K2, M2, masters)
    Kss_inv = np.linalg.inv(K2[np.ix_(s, s)])
    Kms, Ksm = K2[np.ix_(masters, s)], K2[np.ix_(s, masters)]
    Mms, Msm, Mss = M2[np.ix_(masters, s)], M2[np.ix_(s, masters)], M2[np.ix_(s, s)]
    eq411 = (M2[np.ix_(masters, masters)] - Kms @ Kss_inv @ Msm - Mms @ Kss_inv @ Ksm
             + Kms @ Kss_inv @ Mss @ Kss_inv @ Ksm)
    np.testing.assert_allclose(red2.M, eq411, rtol=1e-10, atol=1e-12)


def test_guyan_disc_z_masters_reported():
    """Thesis disc masters (UZ of the rubbing-surface nodes, §4.3.1): error is an upper bound."""
    mesh = annulus_shell_mesh(0.068, 0.120, 5, 60, E=120e9, nu=0.3, rho=7520.0,
                              thickness=0.0102)
    r = mesh.cylindrical()[0]
    c = assemble(mesh, cylindrical_frames(mesh)).constrain(
        [(mesh.node_ids[np.isclose(r, 0.068)], "u")])
    masters = c.index(mesh.node_ids[~np.isclose(r, 0.068)], "uz")
    cmp = guyan_compare(c.K, c.M, masters, band_hz=(100.0, 12000.0))
    print("\nGuyan (UZ masters) vs full, disc 5 x 60 (Hz):")
    for ff, fg, e, mm in zip(cmp.f_full, cmp.f_guyan, cmp.rel_error, cmp.mac):
        print(f"  {ff:9.1f} {fg:9.1f} {100 * e:+8.4f} %  MAC {mm:.5f}")
    out = np.isnan(cmp.f_guyan)
    # out-of-plane modes are kept, with the Rayleigh-Ritz upper bound and MAC ~ 1 ...
    assert np.all(cmp.rel_error[~out] > -1e-9)
    assert np.all(cmp.rel_error[~out] < 0.01) and np.all(cmp.mac[~out] > 0.99)
    assert np.nanmax(cmp.rel_error) > 1e-6             # not exact: slaves carry mass
    # ... but the in-plane modes of the full model are lost with UZ masters only
    f = c.nodal_field(solve_modes(c.K, c.M, band_hz=(100.0, 12000.0)).shapes, "nodal")
    ip = np.nansum(f[:, :2] ** 2, axis=(0, 1)) > np.nansum(f[:, 2] ** 2, axis=0)
    np.testing.assert_array_equal(out, ip)
    assert out.sum() >= 1


def test_guyan_singular_slaves_rejected():
    K, M = _brick_system(constrained=False)
    with pytest.raises(ValueError, match="masters"):
        guyan(K, M, [0, 1, 2])


# ---------------------------------------------------------------- classification
def _rings(n_r=4, n_t=60, a=0.068, b=0.12):
    r, t = np.meshgrid(np.linspace(a, b, n_r), 2 * np.pi * np.arange(n_t) / n_t)
    return r.ravel(), t.ravel()


@pytest.mark.parametrize("n", list(range(0, 11)))
def test_disc_order_of_cos_n_theta(n):
    r, th = _rings()
    profile = ((r - 0.06) / 0.06) ** 2
    w = profile * np.cos(n * th + 0.37 * n)
    cls = disc_mode_order(w, th, radius=r)
    assert cls.order[0] == n and cls.dominance[0] > 0.999 and cls.nodal_circles[0] == 0
    w1 = (r - 0.1) * np.cos(n * th)                       # one nodal circle at r = 0.1
    cls1 = disc_mode_order(w1, th, radius=r)
    assert cls1.order[0] == n and cls1.nodal_circles[0] == 1


def test_disc_order_rejects_inplane_and_mixed():
    r, th = _rings()
    w = np.cos(3 * th)
    assert disc_mode_order(w, th, radius=r, inplane=np.stack([5 * w, 0 * w], 1)).order[0] == -1
    mixed = np.cos(3 * th) + np.cos(5 * th) + 0.8 * np.cos(7 * th)
    assert disc_mode_order(mixed, th, radius=r).order[0] == -1
    with pytest.raises(ValueError, match="n_max"):
        disc_mode_order(w, th, radius=r, n_max=40)


def _pad_grid(ns=41, nr=9):
    s, rho = np.meshgrid(np.linspace(-1, 1, ns), np.linspace(-1, 1, nr))
    return s.ravel(), rho.ravel()


def _free_beam(j, s):
    """Free-free Euler-Bernoulli mode j on s in [-1, 1]."""
    from squeal.physics.analytic import beam_roots
    bl = beam_roots("free-free", j)[-1]
    x = (s + 1) / 2 * bl
    sig = (np.cosh(bl) - np.cos(bl)) / (np.sinh(bl) - np.sin(bl))
    return np.cosh(x) + np.cos(x) - sig * (np.sinh(x) + np.sin(x))


def test_pad_labels_on_analytical_fields():
    s, rho = _pad_grid()
    W = np.stack([_free_beam(1, s), _free_beam(2, s), _free_beam(3, s),
                  rho * np.sin(np.pi * s / 2), rho * np.cos(np.pi * s),
                  rho * np.sin(3 * np.pi * s / 2)], 1)
    assert pad_mode_label(W, s, rho) == ["B1", "B2", "B3", "T1", "T2", "T3"]
    ear = np.abs(s) > 0.8
    bent = np.where(ear, (np.abs(s) - 0.8) ** 2, 0.0) + 1e-4 * s
    twisted = np.where(ear, rho * (np.abs(s) - 0.8), 0.0)
    assert pad_mode_label(np.stack([bent, twisted], 1), s, rho, ear=ear) == ["BE", "TE"]
    assert pad_mode_label(W[:, 0], s, rho, inplane=10 * W[:, 0]) == ["IP"]


def test_pad_labels_on_free_brick_plate():
    """First out-of-plane modes of a free pad-like plate (100 x 40 x 10 mm): twist and bending."""
    L, Wd, H = 0.10, 0.04, 0.01
    m = box_brick_mesh(L, Wd, H, 20, 8, 2, E=205e9, nu=0.3, rho=7750.0)
    asm = assemble(m)
    c = asm.constrain([])
    modes = solve_modes(c.K, c.M, band_hz=(100.0, 8000.0))
    f = c.nodal_field(modes.shapes, "global")
    top = np.isclose(m.coords[:, 2], H)
    s = 2 * m.coords[top, 0] / L - 1
    rho = 2 * m.coords[top, 1] / Wd - 1
    labels = pad_mode_label(f[top, 2], s, rho, inplane=f[top, 0:2])
    print("\nfree plate:", list(zip(np.round(modes.freq_hz), labels)))
    assert sorted(labels[:2]) == ["B1", "T1"]


def test_band_with_massless_dofs_matches_exact_condensation():
    """Shell model (drilling rotations carry no mass, M singular): Sturm counts and band
    solve agree with the exact static condensation of the massless DOFs + dense eigh."""
    mesh = annulus_shell_mesh(0.068, 0.120, 2, 24, E=120e9, nu=0.3, rho=7520.0,
                              thickness=0.0102)
    r = mesh.cylindrical()[0]
    c = assemble(mesh).constrain([(mesh.node_ids[np.isclose(r, 0.068)], "u")])
    massive = np.nonzero(np.asarray(abs(c.M).sum(axis=1)).ravel() > 0)[0]
    assert massive.size < c.K.shape[0]
    red = guyan(c.K, c.M, massive)                 # exact: slaves are massless
    lam = sla.eigh(red.K, red.M, eigvals_only=True)
    f_ref = np.sqrt(np.abs(lam)) / (2 * np.pi)
    band = (500.0, 20000.0)
    modes = solve_modes(c.K, c.M, band_hz=band, dense_below=0)
    ref = f_ref[(f_ref >= band[0]) & (f_ref <= band[1])]
    assert len(modes) == ref.size > 20
    np.testing.assert_allclose(modes.freq_hz, ref, rtol=1e-8)
    s = modal.ShiftInvert(c.K.tocsc(), c.M.tocsc(), (2 * np.pi * 5000.0) ** 2)
    assert s.count == np.sum(f_ref < 5000.0)
