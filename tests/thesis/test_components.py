"""Tests of the thesis component-model builders (squeal.thesis.components)."""

import numpy as np
import pytest

from squeal.io import deck
from squeal.thesis.components import disc_model, disc_radii_m, disc_thickness_m, pad_model


@pytest.fixture(scope="module")
def disc():
    return disc_model()


def test_default_disc_is_the_deck(disc):
    d = deck.disc_deck()
    ids = d.nodes.index.to_numpy()
    assert disc.mesh.n_nodes == ids.size == 360
    assert np.allclose(disc.mesh.coords_of(ids), d.xyz(ids))
    b = disc.mesh.blocks[0]
    e = d.elements.loc[b.ids]
    assert b.n_el == 300 and np.array_equal(e[["n1", "n2", "n3", "n4"]].to_numpy(), b.conn)
    rc = d.real_constants.set_index("real")["value"]
    assert np.allclose(b.props["thickness"], rc.loc[e["real"]].to_numpy())
    assert np.allclose(disc_radii_m() * 1e3, [68, 78.5, 89.5, 98.5, 107.5, 120])
    assert np.allclose(disc_thickness_m() * 1e3, [8.3, 10.2, 10.2, 10.2, 10.2])


def test_disc_pinned_inner_edge_dofs(disc):
    # 360 nodes x 6 DOF minus 60 inner nodes x 3 translations
    assert disc.n_dof == 360 * 6 - 60 * 3
    clamped = disc_model(inner_edge="clamped")
    assert clamped.n_dof == 360 * 6 - 60 * 6


def test_disc_doublets_and_orders(disc):
    f = disc.natural_frequencies(1000, 12000)
    o = disc.diametral_orders(1000, 12000)
    assert f.shape == o.shape
    for n in range(2, 9):
        fn = f[o == n]
        assert fn.size >= 2, f"order {n} missing"
        # an axisymmetric disc has exact doublets
        assert abs(fn[1] - fn[0]) < 1e-6 * fn[0]
    # frequencies rise with the order
    first = [f[o == n][0] for n in range(2, 9)]
    assert np.all(np.diff(first) > 0)


def test_disc_mass_is_rho_volume(disc):
    r = disc_radii_m()
    vol = np.sum(np.pi * (r[1:] ** 2 - r[:-1] ** 2) * disc_thickness_m())
    # the 60-gon inscribed annulus has area (60/2pi) sin(2pi/60) of the circle's
    poly = 60 / (2 * np.pi) * np.sin(2 * np.pi / 60)
    assert disc.assembly.mass((0, 0, 1)) == pytest.approx(7520 * vol * poly, rel=1e-9)


@pytest.mark.parametrize("kw, match", [
    ({"inner_edge": "free"}, "inner_edge"),
    ({"n_segments": 4}, "n_segments"),
    ({"E_pa": -1.0}, "E_pa"),
    ({"rho": 0.0}, "rho"),
    ({"nu": 0.5}, "nu"),
    ({"thickness_m": [0.01, 0.01]}, "thickness_m"),
    ({"radii_m": [0.1]}, "radii_m"),
])
def test_disc_bad_input(kw, match):
    with pytest.raises(ValueError, match=match):
        disc_model(**kw)


def test_pad_free_free_has_six_rigid_modes():
    p = pad_model("inboard")
    f = p.natural_frequencies(0, 500)
    assert f.size == 6 and np.all(np.abs(f) < 1.0)


def test_pads_are_mirror_images():
    fi = pad_model("inboard").natural_frequencies(1000, 8000)
    fo = pad_model("outboard").natural_frequencies(1000, 8000)
    assert np.allclose(fi, fo, rtol=1e-8)


def test_pad_bad_side():
    with pytest.raises(ValueError, match="side"):
        pad_model("middle")
