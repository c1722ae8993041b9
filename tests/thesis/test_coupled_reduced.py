"""Verification of the substructured ("as run") coupled model, ``form='reduced'`` (§7.2).

The reduced model couples Guyan superelements of the disc and the two pads
(thesis §4.2.2, eqs 4.5-4.11) on the decks' master DOFs.  Checks:

(a) mu = 0 gives no instability; (b) uncoupled (K_c = 0) its modes are those of
the Ch 4 Guyan-reduced components; (c) with every DOF a master it is the full
model; (d) Guyan only stiffens (Rayleigh-Ritz bound) and by how much; (e) the
projected and the direct solutions agree over the Ch 7 sweep; (f) bad options
raise clear errors.  Plus the bookkeeping: T^T K T, springs and interface on
masters, added masters, expansion and the post-processing on reduced vectors.
"""

import numpy as np
import pytest
import scipy.linalg as sla
import scipy.sparse as sp

from squeal.chapters.ch8 import studies as pm
from squeal.solve.cea import match_modes
from squeal.solve.modal import solve_modes
from squeal.thesis import coupled_analysis as ca
from squeal.thesis.components import disc_model, pad_model
from squeal.thesis.coupled import coupled_model

BAND = dict(fmin_hz=2000.0, fmax_hz=11000.0)
TWO_PI = 2 * np.pi


@pytest.fixture(scope="module")
def red():
    return coupled_model(form="reduced")


@pytest.fixture(scope="module")
def full():
    return coupled_model(form="full")


def _amax(A):
    return abs(A).max() if sp.issparse(A) else np.abs(A).max()


# ------------------------------------------------------------------ structure
def test_masters_per_component(red):
    n = {k: v.size for k, v in red.component_dofs().items()}
    # disc UZ at the 300 nodes r >= 78.5 mm; each pad 19 UX + 71 UY + 157 UZ (1115, 1148 have no element)
    assert n == {"disc": 300, "inboard": 247, "outboard": 247} and red.n_dof == 794
    node, dof = red.dof_labels()
    assert set(dof[node >= 20000]) == {"uz"}
    assert red.added_masters.empty                  # 'thesis' forces: node 4824 carries 0 N
    assert red.reduction is not None and coupled_model(form="full").reduction is None


def test_superelements_are_the_guyan_projection(red, full):
    T = red.reduction.T
    assert T.shape == (full.n_dof, red.n_dof)
    Kp = T.T @ full.K_struct @ T
    Mp = T.T @ full.M @ T
    assert _amax(Kp - red.K_struct) <= 1e-12 * _amax(red.K_struct)
    assert _amax(Mp - red.M) <= 1e-12 * _amax(red.M)
    # T is the identity on the masters (eq 4.5)
    np.testing.assert_array_equal(T[red.reduction.masters].toarray(), np.eye(red.n_dof))
    # the interface acts on masters only: the reduced interface is the full one restricted to them
    for part in ("K_normal_unit", "K_friction_unit"):
        P = T.T @ getattr(full, part) @ T
        assert _amax(P - getattr(red, part)) == 0.0


def test_springs_sit_on_masters():
    # support springs (inside SUBPAD1/2) and abutments act on master DOFs, so reducing with or
    # without them gives the same T and M, and K_hat differs by the springs on the diagonal
    a = coupled_model(form="reduced")
    b = coupled_model(form="reduced", ks=0.0, abutment_stiffness=0.0)
    assert _amax(a.reduction.T - b.reduction.T) <= 1e-12
    assert _amax(a.M - b.M) == 0.0
    D = (a.K_struct - b.K_struct).tocoo()
    assert _amax(D - sp.diags(D.diagonal())) <= 1e-12 * _amax(a.K_struct)
    d = D.diagonal()
    # inboard 20 x 1.2 MN/m, outboard 30 x 0.8 MN/m (support_mode='total'), abutments 8 x 2 x 1.2 MN/m per pad
    assert d.sum() == pytest.approx(2 * 24e6 + 2 * 8 * 1.2e6, rel=1e-9)


def test_reduction_is_cached(red):
    assert coupled_model(form="reduced", kc=100e6, mu=0.2).reduction is red.reduction
    assert coupled_model(form="reduced", ks=240e6).reduction is not red.reduction


def test_loaded_slave_dofs_become_masters(red):
    # 'uniform' loads node 4824 (14824), whose UY/UZ the deck does not make masters
    u = coupled_model(form="reduced", distribution="uniform")
    added = u.added_masters
    assert sorted(zip(added["node"], added["dof"])) == [(4824, "uy"), (4824, "uz"),
                                                        (14824, "uy"), (14824, "uz")]
    assert u.n_dof == red.n_dof + 4
    assert np.all(u.interface_dofs[:, 1:] >= 0)
    # with the thesis forces its pair has no contact force, and its slave DOFs are -1
    p = red.pairs
    slave = red.interface_dofs[:, 3] < 0
    assert set(p.loc[slave, "pad_node"]) == {4824, 14824}
    assert np.all(p.loc[slave, "force_n"] == 0)


# ------------------------------------------------------------------ (a) mu = 0
def test_a_mu_zero_gives_no_instability(red):
    s, _ = red.complex_modes(mu=0.0, **BAND)
    assert s.size > 20
    assert np.max(np.abs(s.real) / np.abs(s)) < 1e-9
    sp_, _ = red.complex_modes(mu=0.0, method="projected", **BAND)
    assert np.max(np.abs(sp_.real) / np.abs(sp_)) < 1e-9
    sw = ca.sweep_kc([100e6, 300e6, 600e6], mu=0.0, form="reduced")
    assert not sw.table["unstable"].any()


# ------------------------------------------------------------------ (b) uncoupled
def test_b_uncoupled_modes_are_the_component_guyan_modes():
    # like with like: the Ch 4 pad model with supports has the deck's 1.2 MN/m per spring
    # (20 inboard, 30 outboard) = support_mode='per_node' at ks = 24 MN/m, and no abutments
    for side, n in (("inboard", 20), ("outboard", 30)):
        k = [b.props["k"] for b in pad_model(side, supports=True).mesh.blocks
             if b.kind == "spring_ground"][0]
        assert k.size == n and np.allclose(k, 24e6 / 20)
    m = coupled_model(kc=0.0, ks=24e6, support_mode="per_node", abutments="none",
                      form="reduced")
    s, _ = m.complex_modes(1000.0, 14000.0, mu=0.0)
    f = np.sort(s.imag / TWO_PI)
    disc = disc_model()
    parts = [disc.guyan_modes(disc.master_dofs(), 1000.0, 14000.0).freq_hz]
    for side in ("inboard", "outboard"):
        p = pad_model(side, supports=True)
        parts.append(p.guyan_modes(p.master_dofs(), 1000.0, 14000.0).freq_hz)
    ref = np.sort(np.concatenate(parts))
    assert f.size == ref.size == 44
    np.testing.assert_allclose(f, ref, rtol=1e-8)


# ------------------------------------------------------------------ (c) all masters
def test_c_all_masters_is_the_full_model(full):
    m = coupled_model(form="reduced", masters="all")
    assert m.n_dof == full.n_dof and m.added_masters.empty
    s, _ = m.complex_modes(vectors=False, **BAND)
    sf, _ = full.complex_modes(vectors=False, **BAND)
    i, j = match_modes(sf, s)
    assert s.size == sf.size == i.size
    assert np.max(np.abs(s[j] - sf[i]) / np.abs(sf[i])) < 1e-8
    assert np.sum(sf.real > 1e-6 * np.abs(sf)) >= 1          # the baseline has instabilities


# ------------------------------------------------------------------ (d) Guyan stiffens
@pytest.mark.parametrize("kc", [0.0, 350e6])
def test_d_reduced_frequencies_bound_the_full_ones(red, full, kc):
    # mu = 0: the reduced system is the Rayleigh-Ritz projection of the full one on span(T)
    # (the interface acts on masters), so the i-th reduced frequency is >= the i-th full one
    n = 40
    ff = np.sort(solve_modes(full.stiffness(kc, 0.0), full.M, n_modes=n).freq_hz)
    lam = sla.eigh(red.stiffness(kc, 0.0).toarray(), red.M.toarray(), eigvals_only=True)[:n]
    fr = np.sqrt(lam) / TWO_PI
    rel = (fr - ff) / ff
    assert rel.min() > -1e-9
    if kc == 0.0:
        # recorded: the lowest 30 modes (577 Hz - 6.5 kHz) stiffen by at most 0.495 % (mode 4,
        # 629.3 -> 632.4 Hz, a pad on its springs)
        assert rel[:30].max() < 5.5e-3


# ------------------------------------------------------------------ (e) projected vs direct
def test_e_projected_matches_direct_over_the_sweep(red):
    sw = ca.sweep_kc(ca.THESIS_KC_N_PER_M, model=red, band_hz=(1800.0, 11500.0))
    worst_sigma = worst_f = 0.0
    for pt, kc in enumerate(ca.THESIS_KC_N_PER_M):
        sd, _ = red.complex_modes(kc=kc, vectors=False, **BAND)
        s = sw.result.modes[pt][0]
        i, j = match_modes(sd, s)
        assert i.size == sd.size
        worst_sigma = max(worst_sigma, np.abs(s[j].real - sd[i].real).max())
        worst_f = max(worst_f, np.abs(s[j].imag - sd[i].imag).max() / TWO_PI)
    assert worst_sigma < 0.5          # 1/s
    assert worst_f < 0.5              # Hz


# ------------------------------------------------------------------ (f) errors
def test_f_bad_options_raise():
    for kw, word in [(dict(form="partial"), "form"),
                     (dict(form="reduced", masters="some"), "masters"),
                     (dict(form="full", masters="all"), "masters"),
                     (dict(form="reduced", disc_inplane=True), "disc_inplane")]:
        with pytest.raises(ValueError, match=word):
            coupled_model(**kw)
    with pytest.raises(TypeError, match="form"):           # not a string: a TypeError
        coupled_model(form=None)


def test_f_slave_dofs_and_bad_vectors_raise(red):
    with pytest.raises(ValueError, match="not a master"):
        red.index([20520], "rx")                    # disc rotations are slaves
    with pytest.raises(ValueError, match="not a master"):
        red.index([2222], "uz")                     # backplate top: slave
    with pytest.raises(ValueError, match="rows"):
        red.expand(np.zeros(red.n_dof + 1))


# ------------------------------------------------------------------ post-processing
def test_expansion_and_post_processing_on_reduced_vectors(red, full):
    sw = ca.sweep_kc([300e6], model=red)
    t = sw.table
    row = t[t["unstable"]].sort_values("sigma").iloc[-1]
    s, v = sw.mode(int(row["branch"]), point=0)
    u = red.expand(v)
    # kinetic energy is kept by the expansion: u^H M u = v^H M_hat v = 1
    assert np.real(np.conj(u) @ (full.M @ u)) == pytest.approx(1.0, rel=1e-9)
    f = red.nodal_field(v)
    assert f.shape == (red.mesh.n_nodes, 6) and np.isfinite(f[:, 2]).any()
    part = ca.participation(red, v)
    assert part.drop_duplicates("component")["energy_share"].sum() == pytest.approx(1.0, abs=1e-9)
    assert (part["captured"] > 0.9).all()
    pat = ca.disc_nodal_pattern(red, v)
    assert pat["nodes_total"] % 2 == 0
    ph = ca.phase_study(sw, int(row["branch"]))
    assert len(ph) == 1 and np.isfinite(ph["d_inboard_disc_deg"]).all()


def test_parametric_case_runs_on_the_reduced_model():
    res = pm.run_case(pm.Case.make("red_slots", form="reduced", slots=6,
                                   values=(100e6, 300e6, 500e6)))
    assert len(res.table) > 0
    f, order, Phi = pm.free_disc_modes(coupled_model(form="reduced", slots=6))
    assert Phi.shape[0] == 794 and np.all(np.diff(f) >= 0) and (order == 6).sum() >= 2
