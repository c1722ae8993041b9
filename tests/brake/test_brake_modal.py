"""Real modes of own parts and of the coupled brake at mu = 0: labels, consistency, VTU export."""

import meshio
import numpy as np
import pytest

from squeal.brake.build import brake_model
from squeal.brake.modal import part_modes
from squeal.brake.parts import PadPart, disc_from_geometry
from squeal.fe.mesh import box_brick_mesh
from squeal.physics.analytic import annular_plate_frequencies

GEOM = dict(E_pa=120e9, nu=0.3, rho=7520.0)


@pytest.fixture(scope="module")
def brake():
    disc = disc_from_geometry(0.066, 0.13, 0.011, n_radial=4, n_segments=48, E_pa=110e9, nu=0.28,
                              rho=7200.0)
    pads = []
    for i, side in enumerate(("inboard", "outboard")):
        z0 = 0.0055 if side == "outboard" else -0.0205
        box = box_brick_mesh(0.04, 0.05, 0.015, 4, 5, 2, E=10e9, nu=0.3, rho=2500.0,
                             origin=(0.08, -0.025, z0), first_id=100000 * (i + 1))
        face = box.node_ids[np.isclose(box.coords[:, 2], 0.0055 if side == "outboard" else -0.0055)]
        back = box.node_ids[np.isclose(box.coords[:, 2], z0 + (0.015 if side == "outboard" else 0))]
        pads.append(PadPart(box, side, face, back, back[np.isclose(np.abs(box.coords_of(back)[:, 1]),
                                                                     0.025)]))
    return brake_model(disc, pads, kc=300e6, mu=0.4)


def test_disc_part_modes_are_labelled_as_chapter_4():
    d = disc_from_geometry(0.068, 0.12, 0.0102, n_radial=8, n_segments=64, **GEOM)
    m = part_modes(d, 100.0, 9000.0)
    t = m.table
    assert (t["plane"] == "out-of-plane").all()            # the shell's in-plane DOFs are held
    for n in (2, 3, 4):
        rows = t[(t["nodal_diameters"] == n) & (t["nodal_circles"] == 0)]
        assert len(rows) == 2                               # a doublet
        exact = annular_plate_frequencies(0.068, 0.12, 0.0102, GEOM["E_pa"], GEOM["nu"],
                                          GEOM["rho"], n, inner="clamped", outer="free",
                                          n_roots=1)[0]
        # rotary inertia included here (the closed form neglects it): within 2 %
        assert abs(rows["f_hz"].mean() / exact - 1) < 0.02
        assert abs(rows["f_hz"].iloc[1] / rows["f_hz"].iloc[0] - 1) < 1e-6
    assert t.loc[t["nodal_diameters"] == 0, "nodal_circles"].tolist() == [0]   # the umbrella mode


def test_free_pad_has_six_rigid_body_modes(brake):
    m = part_modes(brake.pads[0], 0.0, 20000.0)
    assert (np.abs(m.freq_hz) < 1.0).sum() == 6 and (m.freq_hz > 1000.0).sum() >= 1
    sprung = part_modes(brake.pads[0], 0.0, 20000.0, springs=(24e6, 1.2e6))
    assert (np.abs(sprung.freq_hz) < 1.0).sum() == 0        # the springs hold it
    assert "nodal_diameters" not in m.table


def test_coupled_modes_at_mu_0_are_the_complex_modes_at_mu_0(brake):
    m = brake.modes(1000.0, 8000.0)
    s, _ = brake.with_(mu=0.0).complex_modes(1000.0, 8000.0)
    f_cea = np.sort(np.abs(s.imag[s.imag > 0]) / (2 * np.pi))
    assert f_cea.size == m.freq_hz.size > 5
    np.testing.assert_allclose(m.freq_hz, f_cea, rtol=1e-8)
    np.testing.assert_allclose(brake.natural_frequencies(1000.0, 8000.0), m.freq_hz)
    share = m.table["disc_mass_share"]
    assert share.between(0, 1).all() and (share > 0.5).any() and (share < 0.5).any()


def test_mode_shapes_export_to_vtu(brake, tmp_path):
    m = brake.modes(1000.0, 5000.0)
    path = m.write_vtu(tmp_path / "modes.vtu", modes=[0, 1])
    back = meshio.read(path)
    keys = sorted(k for k in back.point_data if k.startswith("mode_"))
    assert len(keys) == 2 and keys[0].startswith("mode_1_")
    ref = np.nan_to_num(m.nodal_field()[:, :, 0])
    np.testing.assert_allclose(back.point_data[keys[0]], ref, atol=1e-12 * np.abs(ref).max())
    assert back.points.shape[0] == brake.mesh.n_nodes
