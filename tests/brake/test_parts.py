"""Disc from geometry against the analytical annular plate; validation of the parts' inputs."""

import numpy as np
import pytest

from squeal.brake.parts import disc_from_geometry, disc_from_mesh_file
from squeal.fe.assembly import assemble, cylindrical_frames
from squeal.io.export import write_vtu
from squeal.physics.analytic import annular_plate_frequencies
from squeal.solve.modal import solve_modes

GEOM = dict(E_pa=120e9, nu=0.3, rho=7520.0)
A, B, T = 0.068, 0.120, 0.0102


def _freqs(part, fmax=5000.0):
    mesh = part.mesh
    asm = assemble(mesh, frames=cylindrical_frames(mesh), shell_options={"rotary_inertia": False})
    con = asm.constrain([(mesh.node_ids, ("ux", "uy", "rz")),
                         (part.inner_nodes, ("uz", "rx", "ry"))])
    return np.sort(solve_modes(con.K, con.M, band_hz=(500.0, fmax)).freq_hz)


def _exact(n):
    return annular_plate_frequencies(A, B, T, GEOM["E_pa"], GEOM["nu"], GEOM["rho"], n,
                                     inner="clamped", outer="free", n_roots=1)[0]


@pytest.mark.parametrize("n", [2, 3, 4])
def test_disc_from_geometry_converges_to_the_clamped_annular_plate(n):
    exact = _exact(n)
    errs = []
    for n_r, n_t in ((4, 32), (8, 64), (16, 128)):
        f = _freqs(disc_from_geometry(A, B, T, n_radial=n_r, n_segments=n_t, **GEOM))
        errs.append(np.min(np.abs(f - exact)) / exact)
    # Kirchhoff plate (no rotary inertia, as the closed form): O(h^2) convergence to it
    assert errs[-1] < 3e-3
    assert errs[0] > errs[1] > errs[2]
    assert errs[1] / errs[2] > 3.0


def test_disc_from_a_vtu_file_equals_the_disc_from_geometry(tmp_path):
    d = disc_from_geometry(A, B, T, n_radial=4, n_segments=32, **GEOM)
    path = tmp_path / "disc.vtu"
    write_vtu(path, d.mesh)
    d2 = disc_from_mesh_file(path, T, **GEOM)
    np.testing.assert_allclose(_freqs(d2), _freqs(d), rtol=1e-9)


@pytest.mark.parametrize("kw, match", [
    (dict(inner_radius_m=0.12, outer_radius_m=0.07), "inner_radius_m < outer_radius_m"),
    (dict(n_radial=0), "n_radial"), (dict(n_segments=4), "n_segments"),
    (dict(inner_edge="glued"), "inner_edge"), (dict(thickness_m=-1.0), "thickness_m"),
])
def test_bad_disc_geometry_is_refused(kw, match):
    args = dict(inner_radius_m=A, outer_radius_m=B, thickness_m=T, **GEOM)
    args.update(kw)
    with pytest.raises(ValueError, match=match):
        disc_from_geometry(**args)
