"""Checked inputs of the own-brake path: what allow_extreme lets through, and the sweep families."""

import numpy as np
import pytest

from squeal.brake.build import brake_model
from squeal.brake.parts import PadPart, disc_from_geometry, pad_from_mesh_file, write_pad_inp
from squeal.fe.mesh import box_brick_mesh
from squeal.solve.sweeps import sweep


@pytest.fixture(scope="module")
def parts():
    disc = disc_from_geometry(0.066, 0.13, 0.011, n_radial=3, n_segments=24, E_pa=110e9,
                              nu=0.28, rho=7200.0)
    box = box_brick_mesh(0.04, 0.05, 0.015, 2, 2, 1, E=10e9, nu=0.3, rho=2500.0,
                         origin=(0.08, -0.025, 0.0055), first_id=1000)
    face = box.node_ids[np.isclose(box.coords[:, 2], 0.0055)]
    return disc, [PadPart(box, "outboard", face, face, face[:2])]


def test_implausible_values_pass_with_allow_extreme(parts, tmp_path):
    disc, pads = parts
    with pytest.raises(ValueError, match="probably MN/m"):
        brake_model(disc, pads, kc=300.0)
    m = brake_model(disc, pads, kc=300.0, ks=24.0, allow_extreme=True)
    assert m.options.kc == 300.0 and m.options.allow_extreme
    m.family("kc")(350.0)                                   # the family keeps the model's flag
    with pytest.raises(ValueError, match="probably MN/m"):
        brake_model(disc, pads).family("kc")(350.0)
    assert disc_from_geometry(0.066, 0.13, 0.011, E_pa=110.0, nu=0.28, rho=7.2,
                              allow_extreme=True).mesh.n_nodes == 360
    box = box_brick_mesh(0.04, 0.05, 0.015, 1, 1, 1, E=10e9, nu=0.3, rho=2500.0)
    path = write_pad_inp(tmp_path / "p.inp", box, {"FRICTION_FACE": box.node_ids[:4]})
    pad = pad_from_mesh_file(path, None, supports=None, abutments=None, material=(10.0, 0.3, 2.5),
                             allow_extreme=True)
    assert pad.side is None and pad.friction_face.size == 4


def test_the_family_check_survives_projection_and_runs_before_any_point(parts):
    disc, pads = parts
    m = brake_model(disc, pads)
    red = m.reduced_family("kc", fmax_hz=8000.0)
    assert red.K0.shape[0] < m.n_dof and red.check is not None
    with pytest.raises(ValueError, match=r"kc = 350 N/m is below the plausible"):
        sweep(red, [1e8, 350.0], fmin_hz=1000.0, fmax_hz=8000.0)   # refused before solving
    with pytest.raises(ValueError, match=r"mu must lie in \[0, 1\)"):
        sweep(m.reduced_family("mu", fmax_hz=8000.0), [0.3, 1.5], fmin_hz=1000.0, fmax_hz=8000.0)
    ok = sweep(red, [1e8, 3e8], fmin_hz=1000.0, fmax_hz=8000.0)
    assert len(ok.table) > 0
