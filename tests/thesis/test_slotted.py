"""Tests of squeal.thesis.slotted: slot checks, the slotted disc mesh (plain, refined, rotated)."""

import numpy as np
import pytest

from squeal.thesis.components import disc_mesh, disc_thickness_m
from squeal.thesis.slotted import check_slots, slot_sectors, slotted_disc_mesh, slotted_disc_model


def _thinned(mesh, q=1):
    t = np.tile(np.repeat(disc_thickness_m(), q), 60 * q)
    return mesh.blocks[0].props["thickness"] < t - 1e-9


def test_no_slots_is_the_deck_disc():
    m, ref = slotted_disc_mesh(0)
    d = disc_mesh()
    assert ref is None
    np.testing.assert_array_equal(m.coords, d.coords)
    np.testing.assert_array_equal(m.blocks[0].props["thickness"], d.blocks[0].props["thickness"])


@pytest.mark.parametrize("slots", [1, 4, 6, 12, 60])
def test_slots_thin_the_four_rubbing_rings_of_each_slot_sector(slots):
    m, _ = slotted_disc_mesh(slots, 5.5e-3)
    thin = _thinned(m).reshape(60, 5)
    assert set(np.flatnonzero(thin.any(1))) == set(slot_sectors(slots))
    assert not thin[:, 0].any() and thin.sum() == 4 * slots
    t = m.blocks[0].props["thickness"].reshape(60, 5)
    np.testing.assert_allclose(t[thin.reshape(60, 5)], disc_thickness_m()[1] - 5.5e-3)


def test_refined_disc_slots_the_same_sectors():
    m, ref = slotted_disc_mesh(6, disc_refine=2)
    assert ref is not None
    assert _thinned(m, 2).sum() == 6 * 4 * 2 * 2        # each deck element split 2 x 2


def test_slot_r_min_keeps_rings_outside_the_radius():
    a, _ = slotted_disc_mesh(6, slot_r_min_m=0.0785)
    b, _ = slotted_disc_mesh(6)
    np.testing.assert_array_equal(a.blocks[0].props["thickness"], b.blocks[0].props["thickness"])
    c, _ = slotted_disc_mesh(6, slot_r_min_m=0.0895)
    assert _thinned(c).sum() == 6 * 3


def test_rotation_turns_the_mesh_about_the_axis():
    m0, _ = slotted_disc_mesh(6)
    m1, _ = slotted_disc_mesh(6, slot_rotation_deg=12.0)
    r0, th0, _ = m0.cylindrical()
    r1, th1, _ = m1.cylindrical()
    np.testing.assert_allclose(r1, r0, atol=1e-15)
    np.testing.assert_allclose(np.mod(th1 - th0, 2 * np.pi), np.radians(12.0), atol=1e-12)


@pytest.mark.parametrize("args, exc, match", [
    ((7, 5.5e-3), ValueError, "slots must be 0 or a divisor of 60"),
    ((6.0, 5.5e-3), TypeError, "slots must be an integer"),
    ((-6, 5.5e-3), ValueError, "slots"),
    ((6, 0.0102), ValueError, "slot_depth_m must lie in"),
    ((6, "5.5"), TypeError, "slot_depth_m"),
    ((6, 5.5e-3, 5.0), ValueError, "multiple of 6"),
    ((6, 5.5e-3, 0.0, 0.2), ValueError, "slot_r_min_m"),
])
def test_check_slots_rejects_bad_input(args, exc, match):
    with pytest.raises(exc, match=match):
        check_slots(*args)


def test_slotted_disc_model_checks_material_like_the_coupled_model():
    with pytest.raises(ValueError, match="E_pa"):
        slotted_disc_model(6, E_pa=120.0)
    with pytest.raises(TypeError, match="rho"):
        slotted_disc_model(6, rho="7520")
