"""Solid discs (issue 20, part 3): the brick disc against CalculiX on the same mesh, labels, coupling."""

import numpy as np
import pytest

from squeal.brake.build import brake_model
from squeal.brake.example import sector_pad_mesh
from squeal.brake.modal import part_modes
from squeal.brake.parts import PadPart, transformed
from squeal.brake.solid import disc_from_solid_mesh_file, solid_disc_mesh, write_solid_disc_inp
from squeal.fe.mesh import Mesh
from squeal.io.export import ccx_available, inp_text, run_calculix

MAT = dict(E_pa=110e9, nu=0.28, rho=7200.0)


@pytest.fixture(scope="module")
def thick_path(tmp_path_factory):
    """A thick (20 mm) flat disc, 66-130 mm, 4 x 48 x 3 bricks, clamped at the bore."""
    p = tmp_path_factory.mktemp("solid") / "thick.inp"
    return write_solid_disc_inp(p, *solid_disc_mesh(0.066, 0.13, 0.02, 4, 48, 3))


@pytest.mark.skipif(ccx_available() is None, reason="ccx (CalculiX) not installed")
def test_plain_bricks_equal_calculix_c3d8_on_the_same_mesh(thick_path):
    """formulation='plain' is CalculiX C3D8 (2x2x2 Gauss, consistent mass): measured 1.4e-7 relative."""
    disc = disc_from_solid_mesh_file(thick_path, formulation="plain", **MAT)
    ours = part_modes(disc, 1.0, 8000.0)
    n = ours.freq_hz.size
    assert n >= 12
    text = inp_text(disc.mesh, disc.fixed_dofs(), n_modes=n)
    assert "TYPE=C3D8," in text
    ccx = np.sort(run_calculix(text).freq_hz)[:n]
    dev = np.abs(ours.freq_hz - ccx) / ccx
    assert dev.max() < 1e-5, dev                       # the bar: 1 %


def test_solid_disc_labels(thick_path):
    m = part_modes(disc_from_solid_mesh_file(thick_path, **MAT), 1.0, 12000.0).table
    out = m[m["plane"] == "out-of-plane"]
    assert out["nodal_diameters"].iloc[:9].tolist() == [0, 1, 1, 2, 2, 3, 3, 4, 4]
    inplane = m[m["plane"] == "in-plane"]
    assert inplane["nodal_diameters"].tolist()[:3] == [0, 1, 1]       # torsion, then 1 diameter
    assert (m["nodal_circles"] == 0).all()


def _sector_pad(side, first_id):
    pts, hexes, ns, cs = sector_pad_mesh(side, n_r=3, n_theta=4, n_friction=1)
    ids = first_id + np.arange(len(pts))
    mesh = Mesh(ids, pts)
    E = np.where(np.isin(np.arange(len(hexes)), cs["FRICTION"]), 8e9, 210e9)
    mesh.add_block("hex8", ids[hexes], name=f"pad_{side}", E=E, nu=0.3, rho=2500.0)
    return PadPart(mesh, None, ids[ns["FRICTION_FACE"]], ids[ns["SUPPORTS"]], ids[ns["ABUTMENTS"]])


@pytest.fixture(scope="module")
def solid_brake(tmp_path_factory):
    p = tmp_path_factory.mktemp("solidbrake") / "hat.inp"
    write_solid_disc_inp(p, *solid_disc_mesh(0.066, 0.13, 0.011, 3, 24, 1, hat_height_m=0.03,
                                             hat_wall_m=0.006, hat_radius_m=0.04))
    disc = disc_from_solid_mesh_file(p, **MAT)
    return disc, [_sector_pad("inboard", 100000), _sector_pad("outboard", 200000)]


def test_solid_disc_in_the_coupled_model(solid_brake):
    disc, pads = solid_brake
    m = brake_model(disc, pads, kc=300e6, mu=0.4)
    assert sorted(set(m.pairs["side"])) == ["inboard", "outboard"]
    assert np.abs(m.pairs["gap_mm"]).max() < 1e-9
    # friction reaches the disc's in-plane DOFs (tangential, UY in the cylindrical axes)
    disc_dofs = m.component_dofs()["disc"]
    node, dof = m.dof_labels()
    uy = disc_dofs[dof[disc_dofs] == "uy"]
    assert abs(m.K_friction_unit[uy]).sum() > 0
    # the disc points beneath the outboard pad lie on the +z friction face
    z = m.mesh.coords_of(m.pairs.loc[m.pairs["side"] == "outboard", "disc_node"].to_numpy())[:, 2]
    assert np.allclose(z, 0.0055)
    s, _ = m.complex_modes(1000.0, 6000.0)
    assert s.size > 5


def test_solid_brake_rotation_invariant(solid_brake):
    """A rigid rotation of the whole brake about its axis changes no eigenvalue."""
    disc, pads = solid_brake
    a = np.radians(37.0)
    R = np.array([[np.cos(a), -np.sin(a), 0], [np.sin(a), np.cos(a), 0], [0, 0, 1]])
    s0, _ = brake_model(disc, pads, kc=300e6, mu=0.4).complex_modes(1000.0, 6000.0)
    s1, _ = brake_model(transformed(disc, R), [transformed(p, R) for p in pads], kc=300e6,
                        mu=0.4).complex_modes(1000.0, 6000.0)
    s0, s1 = np.sort_complex(s0), np.sort_complex(s1)
    assert s0.size == s1.size
    assert np.abs(s0 - s1).max() < 1e-6 * np.abs(s0).max()
