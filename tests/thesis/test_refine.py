"""Mesh refinement of the thesis model (disc_refine, pad_refine): what it must keep."""

import numpy as np
import pytest
import scipy.sparse as sp

from squeal.fe.assembly import assemble, cylindrical_frames
from squeal.fe.refine import map_face_quantity, refine_hex8
from squeal.io import deck
from squeal.solve.modal import solve_modes
from squeal.thesis.components import disc_radii_m, disc_thickness_m, pad_mesh, refined_disc_mesh
from squeal.thesis.coupled import coupled_model, interface_forces

SIDES = ("inboard", "outboard")


def _mass(mesh, frames=None):
    return assemble(mesh, frames=frames).mass()


# ----------------------------------------------------------------------------- level 1
def test_refine_one_is_the_thesis_mesh_exactly():
    m = pad_mesh("inboard")
    r = refine_hex8(m, 1, 100000)
    assert np.array_equal(r.mesh.node_ids, m.node_ids)
    assert np.array_equal(r.mesh.coords, m.coords)
    assert np.array_equal(r.mesh.blocks[0].conn, m.blocks[0].conn)
    a, b = coupled_model(), coupled_model(disc_refine=1, pad_refine=1)
    for A, B in ((a.K_struct, b.K_struct), (a.M, b.M), (a.K_normal_unit, b.K_normal_unit),
                 (a.K_friction_unit, b.K_friction_unit)):
        assert (A != B).nnz == 0
    assert a.options.disc_points == "deck"


# ----------------------------------------------------------------------------- totals
@pytest.fixture(scope="module")
def refined():
    return coupled_model(form="full", disc_refine=2, pad_refine=2)


@pytest.mark.parametrize("distribution", ["thesis", "uniform", "trailing"])
def test_total_force_and_contact_stiffness_are_kept(distribution):
    m = coupled_model(form="full", disc_refine=2, pad_refine=2, distribution=distribution)
    for side in SIDES:
        p = m.pairs[m.pairs["side"] == side]
        F0 = interface_forces(side, distribution)
        assert len(p) > 3 * F0.size                      # 53 -> 185 face nodes
        np.testing.assert_allclose(p["force_n"].sum(), F0.sum(), rtol=1e-12)
        np.testing.assert_allclose(p["k_n_per_m"].sum(), F0.sum() / m.options.ftot * m.options.kc,
                                   rtol=1e-12)
        assert (p["force_n"] >= 0).all()


def test_uniform_pressure_stays_uniform():
    m = pad_mesh("inboard")
    r = refine_hex8(m, 2, 100000)
    from squeal.fe.refine import face_quads, tributary_areas
    face = deck.friction_face_nodes("inboard")
    ids, A = tributary_areas(m, face_quads(m, face))
    f_ids, F, scale = map_face_quantity(m, r, face, dict(zip(ids.tolist(), 2.0 * A)))
    _, A2 = tributary_areas(r.mesh, face_quads(r.mesh, r.inherit(face)))
    np.testing.assert_allclose(F, 2.0 * A2, rtol=1e-10)
    assert abs(scale - 1) < 1e-10


@pytest.mark.parametrize("mode", ["total", "per_node"])
def test_total_support_and_abutment_stiffness_are_kept(mode):
    ks = 24e6
    for kw in (dict(), dict(pad_refine=2)):
        m = coupled_model(form="full", support_mode=mode, ks=ks, **kw)
        for side, n_deck in (("inboard", 20), ("outboard", 30)):
            sup = [b for b in m.mesh.blocks if b.name == f"support_{side}"][0]
            want = ks if mode == "total" else ks * n_deck / 20
            np.testing.assert_allclose(sup.props["k"].sum(), want, rtol=1e-12)
            ab = [b for b in m.mesh.blocks if b.name == f"abutment_{side}_ux"][0]
            np.testing.assert_allclose(ab.props["k"].sum(), 4 * m.options.abutment_stiffness,
                                       rtol=1e-12)
            if kw:
                assert sup.n_el > n_deck                     # spread over the refined face


# ----------------------------------------------------------------------------- mass, rigid body
def test_pad_mass_is_kept_and_refined_pad_has_six_rigid_body_modes():
    for side in SIDES:
        m = pad_mesh(side)
        r = refine_hex8(m, 2, 100000 if side == "inboard" else 200000)
        np.testing.assert_allclose(_mass(r.mesh), _mass(m), rtol=1e-12)
        c = assemble(r.mesh).constrain([])
        md = solve_modes(c.K, c.M, n_modes=8, sigma_hz=-10.0)
        f = np.sort(np.abs(md.freq_hz))
        assert np.all(f[:6] < 1.0) and f[6] > 1000.0


@pytest.mark.parametrize("q", [1, 2, 4])
def test_disc_mass_is_the_polygon_annulus_of_the_deck(q):
    mesh, _ = refined_disc_mesh(q)
    n = 60 * q
    r, t = disc_radii_m(), disc_thickness_m()
    exact = 7520.0 * np.sum(t * 0.5 * n * np.sin(2 * np.pi / n) * (r[1:] ** 2 - r[:-1] ** 2))
    np.testing.assert_allclose(_mass(mesh, cylindrical_frames(mesh)), exact, rtol=1e-10)


def test_refined_structure_is_symmetric_and_disc_points_interpolate(refined):
    for A in (refined.K_struct, refined.M, refined.K_normal_unit):
        assert abs(A - A.T).max() <= 1e-9 * abs(A).max()
    # the disc point beneath a pad node: weights reproduce its (x, y) from the disc nodes
    Gy, Gz = refined.interface_operators
    pos = refined.system.index(refined.pairs["pad_node"].to_numpy(), "uz")
    disc_part = Gz.copy().tolil()
    disc_part[np.arange(len(pos)), pos] = 0
    disc_part = sp.csr_matrix(disc_part)
    np.testing.assert_allclose(np.asarray(disc_part.sum(axis=1)).ravel(), 1.0, rtol=1e-12)
    node, _ = refined.dof_labels()
    xy = refined.mesh.coords_of(node)[:, :2]
    pad_xy = refined.mesh.coords_of(refined.pairs["pad_node"].to_numpy())[:, :2]
    np.testing.assert_allclose(disc_part @ xy, pad_xy, atol=1e-9)


def test_reduced_refined_model_masters():
    m = coupled_model(disc_refine=2, form="reduced")
    node, dof = m.dof_labels()
    disc = node >= 20000
    r = np.hypot(*m.mesh.coords_of(node[disc])[:, :2].T)
    assert set(dof[disc]) == {"uz"}
    assert r.min() >= disc_radii_m()[1] - 1e-9
    n_sta = 5 * 2 + 1
    assert disc.sum() == 120 * (n_sta - 2)              # every node from 78.5 mm outwards
    # masters='all' makes the reduced model the full one
    a = coupled_model(disc_refine=2, form="reduced", masters="all")
    f = coupled_model(disc_refine=2, form="full")
    sa, _ = a.complex_modes(2000, 6000)
    sf, _ = f.complex_modes(2000, 6000)
    np.testing.assert_allclose(np.sort(sa.imag), np.sort(sf.imag), rtol=1e-9)


# ----------------------------------------------------------------------------- convergence
def test_disc_diametral_frequencies_converge_with_refinement():
    f = []
    for q in (1, 2, 4):
        mesh, _ = refined_disc_mesh(q)
        asm = assemble(mesh, frames=cylindrical_frames(mesh))
        r = np.hypot(mesh.coords[:, 0], mesh.coords[:, 1])
        c = asm.constrain([(mesh.node_ids, ("ux", "uy", "rz")),
                           (mesh.node_ids[np.isclose(r, r.min())], ("uz",))])
        f.append(np.sort(solve_modes(c.K, c.M, band_hz=(1000.0, 11000.0)).freq_hz)[:12])
    d1, d2 = np.abs(f[1] - f[0]), np.abs(f[2] - f[1])
    assert np.all(d2 < d1)
    assert np.all(d2 / f[2] < 0.01)


# ----------------------------------------------------------------------------- validation
@pytest.mark.parametrize("kw, match, exc", [
    (dict(disc_refine=0), "disc_refine", ValueError), (dict(disc_refine=9), "disc_refine", ValueError),
    (dict(disc_refine=2.0), "disc_refine", TypeError), (dict(pad_refine=True), "pad_refine", TypeError),
    (dict(pad_refine=3), "pad_refine", ValueError), (dict(disc_points="nearest"), "disc_points", ValueError),
    (dict(pad_refine=2, disc_points="deck"), "disc_points='deck'", ValueError),
])
def test_bad_refinement_is_refused(kw, match, exc):
    """A wrong type (a float, a bool) is a TypeError, a wrong value a ValueError (io.checks' dialect)."""
    with pytest.raises(exc, match=match):
        coupled_model(**kw)


@pytest.mark.parametrize("rot", [0.0, 12.0])
def test_deck_pairs_keep_their_disc_points_on_a_refined_rotated_slotted_disc(rot):
    kw = dict(form="full", slots=4, slot_rotation_deg=rot)
    a, b = coupled_model(**kw), coupled_model(disc_refine=2, **kw)
    xa = a.mesh.coords_of(a.pairs["disc_node"].to_numpy())
    xb = b.mesh.coords_of(b.pairs["disc_node"].to_numpy())
    np.testing.assert_allclose(xb, xa, atol=1e-12)
    slotted = lambda m: np.sort(m.mesh.blocks[0].props["thickness"])[0]   # noqa: E731
    assert slotted(a) == slotted(b) < disc_thickness_m()[0]
