"""Thick discs (issue 20, part 3): Mindlin shells and 20-node solid discs, against CalculiX."""

import meshio
import numpy as np
import pytest

from squeal.brake.build import brake_model
from squeal.brake.example import sector_pad_mesh, write_example_brake
from squeal.brake.modal import part_modes
from squeal.brake.modelfile import read_model_file
from squeal.brake.parts import PadPart, disc_from_geometry, transformed
from squeal.brake.solid import (
    disc_from_solid_mesh_file,
    labelled_field_modes,
    quadratic_bricks,
    solid_disc_mesh,
    write_solid_disc_inp,
)
from squeal.fe.assembly import assemble, cylindrical_frames
from squeal.fe.mesh import Mesh
from squeal.io.export import ccx_available, inp_text, run_calculix

MAT = dict(E_pa=110e9, nu=0.28, rho=7200.0)
A, B, H = 0.070, 0.140, 0.012                 # the example disc: 70-140 mm x 12 mm
needs_ccx = pytest.mark.skipif(ccx_available() is None, reason="ccx (CalculiX) not installed")


def _out(table, circles=0):
    t = table[(table["plane"] == "out-of-plane") & (table["nodal_circles"] == circles)]
    return t.groupby("nodal_diameters")["f_hz"].min()


@pytest.fixture(scope="module")
def quad_path(tmp_path_factory):
    """The 12 mm disc as 3 x 48 x 2 twenty-node bricks, clamped at the bore (0.3-0.8 % above
    the converged solid for 3-7 diameters: benchmarks/bench_thick_disc.py)."""
    p = tmp_path_factory.mktemp("hex20") / "disc20.inp"
    return write_solid_disc_inp(p, *solid_disc_mesh(A, B, H, 3, 48, 2, quadratic=True))


@pytest.fixture(scope="module")
def small_quad_path(tmp_path_factory):
    p = tmp_path_factory.mktemp("hex20s") / "small20.inp"
    return write_solid_disc_inp(p, *solid_disc_mesh(0.066, 0.13, 0.02, 2, 24, 1, quadratic=True))


def test_kirchhoff_default_unchanged():
    """The default disc is the thin shell, without a plate option: matrices bit-identical."""
    kw = dict(n_radial=3, n_segments=24, **MAT)
    d0 = disc_from_geometry(A, B, H, **kw)
    d1 = disc_from_geometry(A, B, H, shell="kirchhoff", **kw)
    assert d0.mesh.blocks[0].options == {} and d0.shell == "kirchhoff"
    k0, k1 = (assemble(d.mesh, frames=cylindrical_frames(d.mesh)).constrain(d.fixed_dofs())
              for d in (d0, d1))
    assert (k0.K != k1.K).nnz == 0 and (k0.M != k1.M).nnz == 0
    dm = disc_from_geometry(A, B, H, shell="mindlin", **kw)
    assert dm.shell == "mindlin" and dm.fixed_dofs()[0][1] == ("ux", "uy", "uz", "rx", "ry", "rz")
    with pytest.raises(ValueError, match="shell"):
        disc_from_geometry(A, B, H, shell="reissner", **kw)


def test_mindlin_disc_removes_the_shear_excess(quad_path):
    """12 mm disc: the thin shell is > 4.5 % above the 20-node solid at 6-7 diameters, the
    Mindlin shell on the same shell mesh (6 rings x 120 segments) within 1.5 % for 3-7 and
    within a fifth of the thin shell's excess at 6-7.  (This coarse solid is itself 0.3-1.2 %
    high; against the converged one the Mindlin shell is within 0.3 % for 3-7 diameters:
    benchmarks/bench_thick_disc.py.)"""
    ref = _out(part_modes(disc_from_solid_mesh_file(quad_path, **MAT), 1.0, 8000.0).table)
    dev = {}
    for shell in ("kirchhoff", "mindlin"):
        d = disc_from_geometry(A, B, H, n_radial=6, n_segments=120, shell=shell, **MAT)
        dev[shell] = _out(part_modes(d, 1.0, 8000.0).table) / ref - 1
    nd, high = [3, 4, 5, 6, 7], [6, 7]
    assert dev["kirchhoff"][high].min() > 0.045, dev["kirchhoff"]
    assert np.abs(dev["mindlin"][nd]).max() < 0.015, dev["mindlin"]
    assert np.all(np.abs(dev["mindlin"][high]) < 0.2 * dev["kirchhoff"][high])   # most removed


def test_mindlin_disc_labels_include_in_plane_modes():
    d = disc_from_geometry(A, B, H, n_radial=4, n_segments=48, shell="mindlin", **MAT)
    t = part_modes(d, 1.0, 12000.0).table
    assert _out(t).index[:8].tolist() == list(range(8))
    inplane = t[t["plane"] == "in-plane"]
    assert len(inplane) >= 1 and inplane["nodal_diameters"].iloc[0] == 0        # torsion first
    k = part_modes(disc_from_geometry(A, B, H, n_radial=4, n_segments=48, **MAT), 1.0, 12000.0)
    assert (k.table["plane"] == "out-of-plane").all()                            # thin: none


@needs_ccx
def test_hex20_disc_equals_calculix_c3d20_on_the_same_mesh(small_quad_path):
    """Ours 20-node bricks (27-point Gauss, consistent mass) = CalculiX C3D20: measured 1.5e-7."""
    disc = disc_from_solid_mesh_file(small_quad_path, **MAT)
    assert disc.mesh.blocks[0].kind == "hex20"
    ours = part_modes(disc, 1.0, 8000.0)
    n = ours.freq_hz.size
    assert n >= 12
    text = inp_text(disc.mesh, disc.fixed_dofs(), n_modes=n)
    assert "TYPE=C3D20," in text
    r = run_calculix(text)
    dev = np.abs(ours.freq_hz - np.sort(r.freq_hz)[:n]) / ours.freq_hz
    assert dev.max() < 1e-5, dev
    lab = labelled_field_modes(r.freq_hz, r.node_ids, r.coords, r.displacements, disc)
    cols = ["nodal_diameters", "nodal_circles", "plane"]
    assert lab[cols].iloc[:n].values.tolist() == ours.table[cols].values.tolist()


@needs_ccx
def test_mindlin_disc_near_calculix_s4_on_the_same_mesh():
    """Ours Mindlin (MITC4) and CalculiX S4 on the same 8 x 72 shells: within 1.2 % for 0-5
    diameters (measured -0.9 ... +0.9 %), but not one formulation: CalculiX expands S4 into a
    layer of C3D8I bricks (3-D elasticity, no shear factor), ours is 0.9 % lower at 0 and 0.9 %
    higher at 5 diameters (against the converged solid: S4 +0.2...+0.4 %, ours -0.5...+1.3 %)."""
    d = disc_from_geometry(A, B, H, n_radial=8, n_segments=72, shell="mindlin", **MAT)
    r = run_calculix(inp_text(d.mesh, d.fixed_dofs(), n_modes=12, shell_type="S4"))
    ccx = _out(labelled_field_modes(r.freq_hz, r.node_ids, r.coords, r.displacements, d))
    ours = _out(part_modes(d, 1.0, 4500.0).table)
    dev = (ours / ccx - 1)[list(range(6))]
    assert np.abs(dev).max() < 0.012, dev
    assert dev[0] < -0.005 and dev[5] > 0.005                      # different formulations


@needs_ccx
def test_ours_and_calculix_c3d8i_converge_to_the_same_limit(tmp_path):
    """Different formulations, same limit (12 mm disc, first out-of-plane modes, 0-3 diameters).

    CalculiX C3D8I on 2 x 24 x 1 and 4 x 48 x 2 bricks (h and h/2), extrapolated to h -> 0
    (Richardson, error O(h^2): f = (4 f_h/2 - f_h) / 3), lies within 1 % of ours 20-node
    bricks on 4 x 32 x 2 (measured 0.1-0.9 %), although at h/2 C3D8I is still 1-3 % high; ours on 2 x 12 x 1 is
    farther from that limit than ours on 4 x 32 x 2 (the ladders, to 12 x 144 x 6:
    benchmarks/bench_thick_disc.py).
    """
    out = {}
    for name, (nr, ns, nz, quad) in {"h20c": (2, 12, 1, True), "h20f": (4, 32, 2, True),
                                     "c8c": (2, 24, 1, False), "c8f": (4, 48, 2, False)}.items():
        p = write_solid_disc_inp(tmp_path / f"{name}.inp",
                                 *solid_disc_mesh(A, B, H, nr, ns, nz, quadratic=quad))
        disc = disc_from_solid_mesh_file(p, **MAT)
        if quad:
            out[name] = _out(part_modes(disc, 1.0, 3000.0).table)
        else:
            r = run_calculix(inp_text(disc.mesh, disc.fixed_dofs(), n_modes=10))
            out[name] = _out(labelled_field_modes(r.freq_hz, r.node_ids, r.coords,
                                                  r.displacements, disc))
    nd = list(range(4))
    h20c, h20f, c8c, c8f = (out[k][nd].to_numpy() for k in ("h20c", "h20f", "c8c", "c8f"))
    c8_limit = (4 * c8f - c8c) / 3
    assert np.abs(h20f / c8_limit - 1).max() < 0.01, (h20f, c8_limit)
    assert np.all(c8f > h20f) and (c8f / h20f - 1).max() > 0.02, (c8f, h20f)   # h/2 still differs
    assert np.all(np.abs(h20f - c8_limit) < np.abs(h20c - c8_limit))


def test_quadratic_mesh_and_reader_checks(tmp_path, small_quad_path):
    p, h, s = solid_disc_mesh(0.066, 0.13, 0.011, 2, 12, 1)
    q, h20 = quadratic_bricks(p, h)
    r = np.hypot(q[:, 0], q[:, 1])
    mid = q[h20[:, 8:]]
    # circumferential mid-sides on the circle of their ends, others on the straight edge
    ends = q[h20[:, [0, 1, 2, 3, 4, 5, 6, 7, 0, 1, 2, 3]]]
    assert np.allclose(np.hypot(mid[..., 0], mid[..., 1]).min(), r.min())
    assert mid.shape == (h.shape[0], 12, 3) and np.isfinite(ends).all()
    with pytest.raises(ValueError, match="does not fit"):
        disc_from_solid_mesh_file(small_quad_path, formulation="taylor", **MAT)
    mixed = tmp_path / "mixed.inp"
    m = meshio.Mesh(q, [("hexahedron", h[:2]), ("hexahedron20", h20[2:])],
                    point_sets={"MOUNT": s["MOUNT"]})
    meshio.write(mixed, m, file_format="abaqus")
    with pytest.raises(ValueError, match="mixes"):
        disc_from_solid_mesh_file(mixed, **MAT)
    d = disc_from_solid_mesh_file(small_quad_path, **MAT)
    assert d.surfaces[1].shape[1] == 8
    assert np.all(np.isin(d.inner_nodes, d.mesh.node_ids))
    # the mounting set includes the bore's mid-side nodes
    rb = np.hypot(*d.mesh.coords_of(d.inner_nodes)[:, :2].T)
    assert np.allclose(rb, 0.066) and d.inner_nodes.size == 24 * 2 * 2 + 24 * 1


def test_hex20_modes_to_vtu(tmp_path, small_quad_path):
    m = part_modes(disc_from_solid_mesh_file(small_quad_path, **MAT), 1000.0, 4000.0)
    back = meshio.read(m.write_vtu(tmp_path / "m.vtu", modes=[0]))
    assert [c.type for c in back.cells] == ["hexahedron20"]
    u = back.point_data[[k for k in back.point_data if k.startswith("mode_1_")][0]]
    assert u.shape == (back.points.shape[0], 3) and np.abs(u).max() > 0


def _sector_pad(side, first_id):
    pts, hexes, ns, cs = sector_pad_mesh(side, n_r=3, n_theta=4, n_friction=1)
    ids = first_id + np.arange(len(pts))
    mesh = Mesh(ids, pts)
    E = np.where(np.isin(np.arange(len(hexes)), cs["FRICTION"]), 8e9, 210e9)
    mesh.add_block("hex8", ids[hexes], name=f"pad_{side}", E=E, nu=0.3, rho=2500.0)
    return PadPart(mesh, None, ids[ns["FRICTION_FACE"]], ids[ns["SUPPORTS"]], ids[ns["ABUTMENTS"]])


@pytest.mark.parametrize("kind", ["hex20", "mindlin"])
def test_thick_discs_in_the_coupled_brake(kind, tmp_path):
    """Coupled brake on a 20-node solid or a Mindlin disc: pairs on the surface, friction in
    the disc's plane, a rigid rotation about the axis changes no eigenvalue."""
    pads = [_sector_pad("inboard", 100000), _sector_pad("outboard", 200000)]
    if kind == "hex20":
        p = write_solid_disc_inp(tmp_path / "d.inp",
                                 *solid_disc_mesh(0.066, 0.13, 0.011, 3, 24, 1, quadratic=True))
        disc = disc_from_solid_mesh_file(p, **MAT)
    else:
        disc = disc_from_geometry(0.066, 0.13, 0.011, n_radial=3, n_segments=36, shell="mindlin",
                                  **MAT)
    m = brake_model(disc, pads, kc=300e6, mu=0.4)
    assert np.abs(m.pairs["gap_mm"]).max() < 1e-9
    disc_dofs = m.component_dofs()["disc"]
    _, dof = m.dof_labels()
    assert abs(m.K_friction_unit[disc_dofs[dof[disc_dofs] == "uy"]]).sum() > 0
    if kind == "hex20":                      # the 8-node faces' mid-side nodes take contact load
        node, _ = m.dof_labels()
        loaded = np.unique(node[disc_dofs[np.abs(m.K_normal_unit.diagonal()[disc_dofs]) > 0]])
        mids = np.unique(disc.mesh.blocks[0].conn[:, 8:])
        assert np.isin(loaded, mids).sum() > 0.3 * loaded.size
    s0, _ = m.complex_modes(1000.0, 6000.0)
    a = np.radians(29.0)
    R = np.array([[np.cos(a), -np.sin(a), 0], [np.sin(a), np.cos(a), 0], [0, 0, 1]])
    s1, _ = brake_model(transformed(disc, R), [transformed(p, R) for p in pads], kc=300e6,
                        mu=0.4).complex_modes(1000.0, 6000.0)
    s0, s1 = np.sort_complex(s0), np.sort_complex(s1)
    assert s0.size == s1.size > 5
    assert np.abs(s0 - s1).max() < 1e-6 * np.abs(s0).max()


def test_model_file_takes_the_shell_theory(tmp_path):
    """``shell = "mindlin"`` in the model file's [disc] gives the Mindlin disc; a bad value is refused."""
    toml = write_example_brake(tmp_path)
    text = open(toml).read()
    assert "inner_radius_mm" in text                      # the example's disc is from geometry
    with open(toml, "w") as f:
        f.write(text.replace("[disc]\n", '[disc]\nshell = "mindlin"\n', 1))
    assert read_model_file(toml).disc.shell == "mindlin"
    with open(toml, "w") as f:
        f.write(text.replace("[disc]\n", '[disc]\nshell = "thick"\n', 1))
    with pytest.raises(ValueError, match="shell"):
        read_model_file(toml)


def test_friction_on_a_mindlin_disc_acts_at_its_surface():
    """A rotation theta_r about the radial axis moves the +z surface by -theta_r t/2 along e_theta
    and the -z surface by +theta_r t/2: the tangential operator sees that, the thin disc not."""
    pads = [_sector_pad("inboard", 100000), _sector_pad("outboard", 200000)]
    kw = dict(n_radial=3, n_segments=36, inner_edge="free", **MAT)     # no rotation held
    m = brake_model(disc_from_geometry(0.066, 0.13, 0.011, shell="mindlin", **kw), pads,
                    kc=300e6, mu=0.4)
    node, dof = m.dof_labels()
    disc_dofs = m.component_dofs()["disc"]
    u = np.zeros(m.n_dof)
    alpha = 1e-3
    u[disc_dofs[dof[disc_dofs] == "rx"]] = alpha              # nodal rx: about the radial axis
    Gt, Gn = m.interface_operators
    side = np.where(m.pairs["side"] == "outboard", 1.0, -1.0)
    xyz = m.mesh.coords_of(m.pairs["pad_node"].to_numpy())
    bn = m.disc.beneath(xyz[:, :2])
    Xn = m.mesh.coords_of(bn.nodes[0])                              # (pairs, 4, 3)
    e_r = Xn / np.linalg.norm(Xn[..., :2], axis=-1)[..., None] * [1, 1, 0]
    theta = alpha * np.einsum("pa,pai->pi", bn.weights[0], e_r)      # interpolated rotation
    c = np.zeros_like(xyz)
    c[:, 2] = side * 0.0055
    t = np.column_stack([-xyz[:, 1], xyz[:, 0], 0 * xyz[:, 0]]) / np.hypot(xyz[:, 0], xyz[:, 1])[:, None]
    expect = np.einsum("pi,pi->p", np.cross(theta, c), t)
    np.testing.assert_allclose(expect, -side * alpha * 0.0055, rtol=0.01)   # ~ -theta_r t/2 e_theta
    np.testing.assert_allclose(Gt @ u, expect, rtol=1e-9, atol=1e-15)
    assert np.abs(Gn @ u).max() < 1e-15
    thin = brake_model(disc_from_geometry(0.066, 0.13, 0.011, **kw), pads, kc=300e6, mu=0.4)
    node_t, dof_t = thin.dof_labels()
    ut = np.zeros(thin.n_dof)
    ut[thin.component_dofs()["disc"][dof_t[thin.component_dofs()["disc"]] == "rx"]] = alpha
    assert np.abs(thin.interface_operators[0] @ ut).max() == 0.0
