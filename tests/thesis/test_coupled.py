"""Tests of the coupled pad-disc model (squeal.thesis.coupled) and its analysis (squeal.thesis.coupled_analysis)."""

import numpy as np
import pandas as pd
import pytest
import scipy.sparse as sp

from squeal.fe.elements.interface import assemble_interface
from squeal.io import deck
from squeal.solve.cea import complex_modes, match_modes
from squeal.thesis import coupled_analysis as ca
from squeal.thesis.coupled import coupled_model, ftot_n, interface_forces

BAND = dict(fmin_hz=2000.0, fmax_hz=11000.0)


@pytest.fixture(scope="module")
def model():
    return coupled_model()


def _rel(A):
    return abs(A).max() if sp.issparse(A) else np.abs(A).max()


# ------------------------------------------------------------------ assembly
def test_unsymmetric_part_is_exactly_the_friction(model):
    K = model.K
    kc, mu = model.options.kc, model.options.mu
    Kf = kc * mu * model.K_friction_unit
    # structure and normal springs are symmetric, the friction part is not
    assert _rel(model.K_struct - model.K_struct.T) == 0.0
    assert _rel(model.K_normal_unit - model.K_normal_unit.T) == 0.0
    assert _rel(Kf - Kf.T) > 1e-3 * _rel(Kf)
    err = _rel((K - K.T) - (Kf - Kf.T))
    assert err <= 1e-14 * _rel(K)
    # friction entries only in pad-y rows (disc-side friction row absent, literal)
    rows = np.unique(sp.coo_matrix(Kf).row)
    assert set(rows) <= set(model.interface_dofs[:, 2])


def test_nodal_stiffness_is_eq_3_3(model):
    p = model.pairs
    assert len(p) == 106 and set(p["side"]) == {"inboard", "outboard"}
    for side, total in (("inboard", 1727.028), ("outboard", 1735.102)):
        g = p[p["side"] == side]
        np.testing.assert_allclose(g["force_n"].sum(), total, atol=1e-3)
        np.testing.assert_allclose(g["k_n_per_m"], g["force_n"] / ftot_n() * 350e6)
    # the normal part at unit Kc carries sum F_i / FTOT on its z-z diagonal terms
    d = model.interface_dofs
    diag = model.K_normal_unit.diagonal()
    has = d[:, 3] >= 0                 # all pairs (full); zero-force slave DOFs are -1 (reduced)
    assert np.all(has | (p["force_n"].to_numpy() == 0))
    np.testing.assert_allclose(diag[d[has, 3]], p["force_n"][has] / ftot_n())


def test_phase_nodes_and_pairing():
    p = deck.interface_pairs("inboard").set_index("pad_node")
    assert p.loc[4430, "disc_node"] == 20520
    po = deck.interface_pairs("outboard").set_index("pad_node")
    assert po.loc[14430, "disc_node"] == 20520
    m = coupled_model()
    for n in ca.PHASE_NODES.values():
        assert m.index([n], "uz").size == 1


def test_support_modes_and_abutments():
    def totals(m):
        out = {}
        for b in m.mesh.blocks:
            if b.kind == "spring_ground":
                out[b.name] = float(b.props["k"].sum())
        return out
    # default support_mode='total' (primary reading, §7.2 "24 MN/m for both", §7.3.2
    # "total stiffness"): each pad's springs sum to ks -- inboard 20 x ks/20, outboard 30 x ks/30
    t = totals(coupled_model(ks=24e6))
    assert t["support_inboard"] == pytest.approx(24e6)
    assert t["support_outboard"] == pytest.approx(24e6)
    sup = {b.name: b.props["k"] for b in coupled_model(ks=24e6).mesh.blocks if b.kind == "spring_ground"}
    assert sup["support_inboard"].size == 20 and sup["support_outboard"].size == 30
    np.testing.assert_allclose(sup["support_outboard"], 24e6 / 30)
    # the labelled variant 'per_node': each deck spring ks/20, so the outboard total is 1.5 ks
    t2 = totals(coupled_model(ks=24e6, support_mode="per_node"))
    assert t2["support_inboard"] == pytest.approx(24e6)
    assert t2["support_outboard"] == pytest.approx(36e6)       # 30 deck springs x ks / 20
    assert t["abutment_inboard_ux"] == pytest.approx(4 * 1.2e6)
    lead = coupled_model(abutments="leading")
    b = [x for x in lead.mesh.blocks if x.name == "abutment_inboard_ux"][0]
    assert sorted(b.conn.ravel()) == [1, 2]
    none = coupled_model(abutments="none")
    assert not any(x.name.startswith("abutment") for x in none.mesh.blocks)


# ------------------------------------------------------------------ distributions
@pytest.mark.parametrize("dist", ["uniform", "trailing"])
def test_distribution_variants_conserve_total(dist):
    for side in ("inboard", "outboard"):
        f0 = interface_forces(side, "thesis")
        f = interface_forces(side, dist)
        assert f.index.equals(f0.index)
        assert f.sum() == pytest.approx(f0.sum(), rel=1e-12)
    m0, m = coupled_model(), coupled_model(distribution=dist)
    for side in ("inboard", "outboard"):
        assert m.pairs[m.pairs.side == side]["k_n_per_m"].sum() == pytest.approx(
            m0.pairs[m0.pairs.side == side]["k_n_per_m"].sum(), rel=1e-12)


def test_trailing_is_the_mirror_about_the_centreline():
    f0 = interface_forces("inboard", "thesis")
    f = interface_forces("inboard", "trailing")
    nodes = deck.pad_deck("inboard").nodes
    # the largest force moves from theta = 30 deg (centre row) to the same row; the
    # leading-edge forces move to the trailing edge and back (involution)
    assert f.loc[4428] == f0.loc[4428]
    assert f.loc[4834] == f0.loc[4012] and f.loc[4012] == f0.loc[4834]
    assert f.loc[4124] == f0.loc[4724]
    th = nodes.loc[f0.index, "theta_deg"]
    c0 = (f0 * th).sum() / f0.sum()
    c1 = (f * th).sum() / f.sum()
    assert c0 < 30 < c1                      # leading-biased becomes trailing-biased


def test_ch5_and_custom_distributions():
    m = coupled_model(distribution="ch5")
    assert m.pairs["k_n_per_m"].groupby(m.pairs["side"]).sum().to_numpy() == pytest.approx(
        [350e6, 350e6], rel=2e-3)
    custom = pd.concat([interface_forces(s, "thesis") for s in ("inboard", "outboard")]) * 2
    mc = coupled_model(distribution=custom, kc=175e6)
    np.testing.assert_allclose(mc.pairs["k_n_per_m"], coupled_model().pairs["k_n_per_m"])


def test_bad_input_raises():
    for kw, word in [(dict(kc=-1.0), "kc"), (dict(ks=-1.0), "ks"), (dict(mu=1.0), "mu"),
                     (dict(mu=-0.1), "mu"), (dict(abutment_stiffness=-5.0), "abutment"),
                     (dict(distribution="leading"), "distribution"), (dict(abutments="top"), "abutments"),
                     (dict(support_mode="sum"), "support_mode"), (dict(slots=7), "slots"),
                     (dict(slot_rotation_deg=5.0), "slot_rotation"), (dict(pad_friction_frame="x"), "pad_friction"),
                     (dict(rigid_pads=0.5), "rigid_pads"), (dict(colour="red"), "unknown option")]:
        with pytest.raises(ValueError, match=word):
            coupled_model(**kw)
    with pytest.raises(ValueError, match="lacks"):
        coupled_model(distribution=interface_forces("inboard"))
    with pytest.raises(ValueError, match="mu"):
        coupled_model().stiffness(mu=1.5)
    with pytest.raises(ValueError, match="relation"):
        ca.line_pressure_bar(1e8, "linear")


# ------------------------------------------------------------------ eigenvalues
def test_mu_zero_gives_no_instability(model):
    # symmetric K: the eigenvalues are real; the solver's noise on sigma is far below the
    # instability threshold 1e-6 |s| of squeal.solve.cea (DEFAULT_REL_TOL)
    s, _ = model.complex_modes(mu=0.0, **BAND)
    assert s.size > 20
    assert np.max(np.abs(s.real) / np.abs(s)) < 1e-9
    sp_, _ = model.complex_modes(mu=0.0, method="projected", **BAND)
    assert np.max(np.abs(sp_.real) / np.abs(sp_)) < 1e-9
    sw = ca.sweep_kc([100e6, 300e6, 600e6], mu=0.0)
    assert not sw.table["unstable"].any()


def test_projected_matches_direct_over_the_sweep(model):
    sw = ca.sweep_kc(ca.THESIS_KC_N_PER_M, model=model, band_hz=(1800.0, 11500.0))
    worst_sigma = worst_f = 0.0
    for pt, kc in enumerate(ca.THESIS_KC_N_PER_M):
        sd, _ = model.complex_modes(kc=kc, vectors=False, **BAND)
        s = sw.result.modes[pt][0]
        i, j = match_modes(sd, s)
        assert i.size == sd.size
        worst_sigma = max(worst_sigma, np.abs(s[j].real - sd[i].real).max())
        worst_f = max(worst_f, np.abs(s[j].imag - sd[i].imag).max() / (2 * np.pi))
    assert worst_sigma < 0.5          # 1/s (thesis real parts are tens of 1/s as sigma/2pi)
    assert worst_f < 0.5              # Hz


def test_projection_converges_with_basis_size(model):
    sd, _ = model.complex_modes(kc=600e6, vectors=False, **BAND)
    errs = []
    for cf in (1.5, 2.0, 3.0):
        fam = model.reduced_family(cutoff_factor=cf)
        s, _ = complex_modes(*fam(600e6), fmin_hz=1800.0, fmax_hz=11500.0, vectors=False)
        i, j = match_modes(sd, s)
        errs.append(np.abs(s[j] - sd[i]).max())
    assert errs[0] > errs[1] > errs[2]
    assert errs[2] < 0.5


def test_basis_is_shared_across_kc_and_mu(model):
    b = model.basis()
    assert model.with_(kc=100e6, mu=0.3).basis() is b
    assert model.with_(ks=240e6).basis() is not b


def test_disc_side_friction_cannot_change_eigenvalues():
    # with the disc's in-plane DOFs kept, the disc-side friction (disc UY rows) only
    # loads the membrane block, which feeds nothing back: block-triangular system
    m = coupled_model(disc_inplane=True, form="full")
    assert np.all(m.interface_dofs[:, 0] >= 0)
    K_with = m.K
    d = m.interface_dofs.copy()
    d[:, 0] = -1
    unit = m.pairs["force_n"].to_numpy() / ftot_n()
    Kf_without = assemble_interface(d, unit, 1.0, m.pairs["side"].to_numpy(), m.n_dof, part="friction")
    K_without = m.K_struct + 350e6 * (m.K_normal_unit + 0.4 * Kf_without)
    assert _rel(K_with - K_without) > 1e5
    s1, _ = complex_modes(K_with, m.M, fmin_hz=2000, fmax_hz=11000, vectors=False)
    s2, _ = complex_modes(K_without, m.M, fmin_hz=2000, fmax_hz=11000, vectors=False)
    assert s1.size == s2.size
    np.testing.assert_allclose(s1, s2, rtol=0, atol=1e-7 * np.abs(s1).max())
    # and the membrane-free literal model has the same eigenvalues minus the membrane modes
    s0, _ = coupled_model(form="full").complex_modes(vectors=False)
    i, j = match_modes(s0, s1)
    np.testing.assert_allclose(s1[j], s0[i], rtol=1e-7)
    assert s1.size - s0.size == 3      # in-plane disc modes at 7.8 kHz and 9.6 kHz (doublet)


def test_slotted_disc_rotation_repairs_the_interface():
    base = coupled_model(slots=6)
    rot60 = coupled_model(slots=6, slot_rotation_deg=60.0)
    rot6 = coupled_model(slots=6, slot_rotation_deg=6.0)
    # re-pairing: each pad node couples to the disc node now under it (same position)
    for m in (rot60, rot6):
        xy_pad = m.mesh.coords_of(m.pairs["pad_node"].to_numpy())[:, :2]
        xy_disc = m.mesh.coords_of(m.pairs["disc_node"].to_numpy())[:, :2]
        xy0 = base.mesh.coords_of(base.pairs["disc_node"].to_numpy())[:, :2]
        np.testing.assert_allclose(xy_disc, xy0, atol=1e-12)
        assert np.allclose(xy_pad, base.mesh.coords_of(base.pairs["pad_node"].to_numpy())[:, :2])
    assert not np.array_equal(rot60.pairs["disc_node"], base.pairs["disc_node"])
    s0, _ = base.complex_modes(kc=300e6, vectors=False)
    s60, _ = rot60.complex_modes(kc=300e6, vectors=False)
    s6, _ = rot6.complex_modes(kc=300e6, vectors=False)
    np.testing.assert_allclose(s60, s0, rtol=1e-9, atol=1e-6)      # 60 deg = the slot pitch
    assert np.abs(s6 - s0).max() > 1.0                               # 6 deg is a new position
    # slots split the 6th diametral doublet of the disc alone (Table 8.3: 5979 / 6262 Hz)
    t = base.mesh.blocks[0].props["thickness"]
    assert np.isclose(t.min(), 10.2e-3 - 5.5e-3) and np.sum(np.isclose(t, t.min())) == 6 * 4


def test_tangential_pad_friction_frame():
    m = coupled_model(pad_friction_frame="tangential")
    F = m.system.parent.frames[m.mesh.index_of([4430])[0]]
    th = np.radians(30.0)
    np.testing.assert_allclose(F[:, 1], [-np.sin(th), np.cos(th), 0.0], atol=1e-12)
    F0 = coupled_model().system.parent.frames[m.mesh.index_of([4430])[0]]
    np.testing.assert_allclose(F0, np.eye(3))


def test_rigid_pads_move_pad_modes_out_of_band():
    m = coupled_model(rigid_pads=True)
    b = m.basis()
    assert b.n_modes < coupled_model().basis().n_modes


# ------------------------------------------------------------------ post-processing
def test_sweep_episodes_and_shapes(model):
    sw = ca.sweep_kc(model=model)
    ep = ca.unstable_episodes(sw)
    assert len(ep) >= 3
    assert (ep["max_sigma"] > 0).all() and (ep["p_first"] <= ep["p_last"]).all()
    assert ((ep["f_first_hz"] >= 2000) & (ep["f_first_hz"] <= 11000)).all()
    assert (ep["partner"] >= 0).all()          # every instability is a coalescence
    e = ep.iloc[int(np.argmax(ep["max_sigma"]))]
    s, v = sw.mode(int(e["branch"]), value=e["p_at_max"])
    assert s.real == pytest.approx(e["max_sigma"])
    h = ca.disc_harmonics(model, v)
    assert h.shape == (30,) and 0.5 < h.sum() <= 1.0 + 1e-9
    pat = ca.disc_nodal_pattern(model, v)
    assert pat["nodes_total"] % 2 == 0 and pat["nodes_total"] == pat["nodes_outside"] + pat["nodes_inside"]
    part = ca.participation(model, v)
    shares = part.drop_duplicates("component")["energy_share"]
    assert shares.sum() == pytest.approx(1.0, abs=1e-9)


def test_disc_harmonics_of_a_pure_mode(model):
    r, th, _ = model.mesh.cylindrical(model.component_nodes()["disc"])
    v = np.zeros(model.n_dof, complex)
    idx = model.index(model.component_nodes()["disc"][r > 0.07], "uz")
    v[idx] = np.cos(6 * th[r > 0.07]) + 1j * np.sin(6 * th[r > 0.07])   # travelling 6D wave
    h = ca.disc_harmonics(model, v)
    assert h[6] == pytest.approx(1.0, abs=1e-12)
    pat = ca.disc_nodal_pattern(model, v)
    assert pat["nodes_total"] == 12 and pat["dominant_order"] == 6
    assert pat["spacing_outside_deg"] == pytest.approx(30.0, abs=1e-6)


def test_principal_real_maximises_the_real_part():
    rng = np.random.default_rng(1)
    v = rng.normal(size=50) + 1j * rng.normal(size=50)
    x = ca.principal_real(v)
    a = np.linspace(0, np.pi, 721)
    best = max(np.linalg.norm(np.real(v * np.exp(-1j * t))) for t in a)
    assert np.linalg.norm(x) >= best - 1e-9


def test_line_pressure_inverts_ch6():
    from squeal.thesis.interface_stiffness import thesis_contact_stiffness
    p = ca.line_pressure_bar(300e6)
    assert float(thesis_contact_stiffness(p)) == pytest.approx(300e6, rel=1e-9)
    assert ca.line_pressure_bar(472.21e6, "eq6.49") == pytest.approx(10.0)
