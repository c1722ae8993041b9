"""Export to CalculiX/Abaqus .inp and VTK, and the CalculiX cross-check of shell and brick.

Tolerances of the CalculiX comparison
-------------------------------------
* Thin annulus (t = 2 mm, radii 68-120 mm), S4 versus our shell: CalculiX
  expands S4 into one layer of C3D8I bricks (a shear-deformable, Mindlin-like
  model); ours is Kirchhoff (DKQ).  For t / (b - a) = 0.04 the shear and
  rotary-inertia corrections are O((t k)^2 / 12) < 0.1 % up to order 8, so
  both converge to the same Kirchhoff limit and differ only by their
  discretisation errors, which on the 8 x 96 mesh are <= 1.9 % (ours, measured
  in tests/test_shell.py) and of the same sign: tolerance 1.5 %.
* Thesis thickness (10.2 mm): the Mindlin/3-D effects are large (t k ~ 0.9
  at order 8), CalculiX must lie *below* the thin-shell result for every
  order; reported, bounded by 15 %.
* Brick cantilever, C3D8I versus our Taylor incompatible-mode brick: the same
  element family; on rectangular elements the remaining differences are in the
  treatment of the incompatible modes and the mass; tolerance 0.5 % on the
  20 x 2 x 2 mesh for the two bending doublets, 1.5 % on 10 x 1 x 1, and the
  difference must shrink with refinement.
* Nodal frames (*TRANSFORM): a refined brick block held in cylindrical u_theta
  and u_z only; same element family as above, tolerance 1 %.
* Prisms (C3D6): our collapsed brick equals the textbook linear wedge
  (tests/test_brick.py); CalculiX's C3D6 is measurably softer in bending in
  the plane of its triangles (about 10 % on a coarse all-wedge cantilever,
  3 % refined), so only the export is checked here (15 %).
"""

import numpy as np
import pytest

from squeal.fe.assembly import assemble, cylindrical_frames
from squeal.fe.mesh import Mesh, annulus_shell_mesh, box_brick_mesh, cartesian_to_cylindrical
from squeal.io.export import (
    ccx_available,
    inp_text,
    mode_point_data,
    parse_dat_frequencies,
    run_calculix,
    write_inp,
    write_vtu,
)
from squeal.physics import analytic as an
from squeal.solve.modal import disc_mode_order, solve_modes

A, B, E, NU, RHO = 0.068, 0.120, 120e9, 0.3, 7520.0     # thesis disc (Appendix II)

needs_ccx = pytest.mark.skipif(ccx_available() is None,
                               reason="CalculiX 'ccx' is not on PATH: cross-check skipped")


def _wedge_block():
    """Four bricks and two ANSYS-style prisms (I,J,K,K,M,N,O,O)."""
    m = box_brick_mesh(0.02, 0.01, 0.01, 2, 1, 1, E=205e9, nu=0.3, rho=7750.0)
    ids = {tuple(np.round(x / 0.01).astype(int)): i for i, x in zip(m.node_ids, m.coords)}
    tip = [9001, 9002]
    m.add_nodes(tip, [[0.03, 0.0, 0.0], [0.03, 0.0, 0.01]])
    conn = [[ids[2, 0, 0], tip[0], ids[2, 1, 0], ids[2, 1, 0],
             ids[2, 0, 1], tip[1], ids[2, 1, 1], ids[2, 1, 1]]]
    m.add_block("hex8", conn, name="tip wedges", E=8e9, nu=0.25, rho=2500.0)
    return m


def test_inp_structure_and_meshio_roundtrip(tmp_path):
    import meshio

    m = _wedge_block()
    m.add_block("spring_ground", [9001], k=1e6, dof="uz")
    fixed = [(m.node_ids[np.isclose(m.coords[:, 0], 0)], "u")]
    text = inp_text(m, fixed, n_modes=5, band_hz=(10, 1e5))
    assert text.count("*MATERIAL") == 2
    assert "TYPE=C3D8I" in text and "TYPE=C3D6" in text and "TYPE=SPRING1" in text
    assert "*FREQUENCY\n5, 1.000000e+01, 1.000000e+05" in text
    lines = text.splitlines()
    bc = lines[lines.index("*BOUNDARY") + 1:lines.index("*STEP")]
    assert len(bc) == 3 * len(fixed[0][0])
    assert {ln.split(",")[1].strip() for ln in bc} == {"1", "2", "3"}
    # the wedge is written with its six distinct nodes in ANSYS order I, J, K, M, N, O
    w = lines[lines.index(next(ln for ln in lines if "C3D6" in ln)) + 1]
    assert [int(v) for v in w.split(",")[1:]] == list(m.blocks[1].conn[0][[0, 1, 2, 4, 5, 6]])
    path = write_inp(tmp_path / "job.inp", _wedge_block(), fixed)   # meshio: no springs
    back = meshio.read(path, file_format="abaqus")
    assert back.points.shape == (m.n_nodes, 3)
    np.testing.assert_allclose(back.points, m.coords, rtol=1e-12, atol=1e-15)
    n_cells = sum(len(c.data) for c in back.cells if c.type in ("hexahedron", "wedge"))
    assert n_cells == 3


def test_vtu_roundtrip(tmp_path):
    import meshio

    m = _wedge_block()
    asm = assemble(m)
    c = asm.constrain([(m.node_ids[np.isclose(m.coords[:, 0], 0)], "u")])
    modes = solve_modes(c.K, c.M, n_modes=3)
    pdata = mode_point_data(asm, c.expand(modes.shapes))
    path = write_vtu(str(tmp_path / "m.vtu"), m, pdata)
    back = meshio.read(path)
    assert back.points.shape == (m.n_nodes, 3)
    assert {c.type for c in back.cells} == {"hexahedron", "wedge"}
    np.testing.assert_allclose(back.point_data["mode_1"], pdata["mode_1"])
    np.testing.assert_array_equal(back.point_data["node_id"], m.node_ids)


def test_parse_dat():
    dat = """
     E I G E N V A L U E   O U T P U T

 MODE NO    EIGENVALUE                       FREQUENCY
                                     REAL PART            IMAGINARY PART
                           (RAD/TIME)      (CYCLES/TIME     (RAD/TIME)

      1   0.6529538E+06   0.8080556E+03   0.1286060E+03   0.0000000E+00
      2   0.1164736E+07   0.1079229E+04   0.1717647E+03   0.0000000E+00

     P A R T I C I P A T I O N   F A C T O R S
"""
    lam, f = parse_dat_frequencies(dat)
    np.testing.assert_allclose(lam, [0.6529538e6, 0.1164736e7])
    np.testing.assert_allclose(f, [128.606, 171.7647])
    with pytest.raises(ValueError, match="dat"):
        parse_dat_frequencies("nothing here")


def _disc_orders(freq, w, theta, radius, inplane):
    cls = disc_mode_order(w, theta, radius=radius, inplane=inplane)
    out = {}
    for n in range(2, 9):
        sel = (cls.order == n) & (cls.nodal_circles == 0)
        assert sel.sum() == 2, (n, sel.sum())
        out[n] = freq[sel].mean()
    return out


def _ours_and_ccx(t, inner, n_r, n_t):
    mesh = annulus_shell_mesh(A, B, n_r, n_t, E=E, nu=NU, rho=RHO, thickness=t)
    r, th, _ = mesh.cylindrical()
    fixed = [(mesh.node_ids[np.isclose(r, A)], "u" if inner == "pinned" else "all")]
    c = assemble(mesh, shell_options=dict(rotary_inertia=False)).constrain(fixed)
    f8 = an.annular_plate_frequencies(A, B, t, E, NU, RHO, 8, inner=inner)[0]
    modes = solve_modes(c.K, c.M, band_hz=(1.0, 1.15 * f8))
    f = c.nodal_field(modes.shapes)
    ours = _disc_orders(modes.freq_hz, f[:, 2], th, r, f[:, :2])
    res = run_calculix(inp_text(mesh, fixed, n_modes=len(modes) + 4))
    rr, tt, zz = cartesian_to_cylindrical(res.coords)          # CalculiX's expanded nodes
    d = res.displacements
    top = zz > 0
    ur = d[:, top, 0] * np.cos(tt[top]) + d[:, top, 1] * np.sin(tt[top])
    ut = -d[:, top, 0] * np.sin(tt[top]) + d[:, top, 1] * np.cos(tt[top])
    ccx = _disc_orders(res.freq_hz, d[:, top, 2].T, tt[top], rr[top],
                       np.stack([ur.T, ut.T], 1))
    exact = {n: an.annular_plate_frequencies(A, B, t, E, NU, RHO, n, inner=inner)[0]
             for n in range(2, 9)}
    print(f"\nt = {1e3 * t:.1f} mm, inner edge {inner}, mesh {n_r} x {n_t}")
    print("   n   Kirchhoff      ours       ccx   ours/ccx-1")
    for n in range(2, 9):
        print(f"  {n:2d} {exact[n]:10.1f} {ours[n]:9.1f} {ccx[n]:9.1f}"
              f"   {100 * (ours[n] / ccx[n] - 1):+6.2f} %")
    return ours, ccx


@needs_ccx
@pytest.mark.parametrize("inner", ["pinned", "clamped"])
def test_calculix_thin_annular_plate(inner):
    ours, ccx = _ours_and_ccx(0.002, inner, 8, 96)
    dev = np.array([ours[n] / ccx[n] - 1 for n in range(2, 9)])
    assert np.all(np.abs(dev) < 0.015), dev


@needs_ccx
def test_calculix_thesis_thickness_is_softer():
    ours, ccx = _ours_and_ccx(0.0102, "pinned", 6, 72)
    dev = np.array([ccx[n] / ours[n] - 1 for n in range(2, 9)])
    assert np.all(dev < 0) and np.all(dev > -0.15), dev


@needs_ccx
def test_calculix_brick_cantilever():
    L, h = 0.2, 0.01
    devs = []
    for nx, ny in [(10, 1), (20, 2)]:
        m = box_brick_mesh(L, h, h, nx, ny, ny, E=205e9, nu=0.3, rho=7750.0)
        fixed = [(m.node_ids[np.isclose(m.coords[:, 0], 0)], "u")]
        c = assemble(m).constrain(fixed)
        ours = solve_modes(c.K, c.M, n_modes=4).freq_hz
        ccx = run_calculix(inp_text(m, fixed, n_modes=4)).freq_hz[:4]
        devs.append(np.abs(ours / ccx - 1))
        print(f"\ncantilever {nx}x{ny}x{ny}: ours {np.round(ours, 2)}  ccx {np.round(ccx, 2)}")
    assert np.all(devs[0] < 0.015) and np.all(devs[1] < 0.005)
    assert devs[1].max() < devs[0].max()


@needs_ccx
def test_calculix_nodal_frames_and_wedges():
    """*TRANSFORM export: constraints in cylindrical nodal frames mean the same in ccx."""
    m = box_brick_mesh(0.02, 0.03, 0.01, 4, 6, 2, E=205e9, nu=0.3, rho=7750.0,
                       origin=(0.08, -0.015, 0.0))
    root = m.node_ids[np.isclose(m.coords[:, 0], 0.08)]
    frames = cylindrical_frames(m, root)
    fixed = [(root, ("uy", "uz"))]                 # circumferential and axial held, radial free
    asm = assemble(m, frames)
    c = asm.constrain(fixed)
    ours = solve_modes(c.K, c.M, n_modes=3).freq_hz
    ccx = run_calculix(inp_text(m, fixed, frames=frames, n_modes=3)).freq_hz
    c_glob = assemble(m).constrain(fixed)          # same DOF names in global axes: other BCs
    glob = solve_modes(c_glob.K, c_glob.M, n_modes=3).freq_hz
    print("\nframes: ours", np.round(ours, 1), " ccx", np.round(ccx, 1),
          " global axes", np.round(glob, 1))
    np.testing.assert_allclose(ours, ccx, rtol=0.01)
    assert np.max(np.abs(glob - ours)) > 0.05 * ours.max()
    # prisms as C3D6
    w = _wedge_block()
    fixed = [(w.node_ids[np.isclose(w.coords[:, 0], 0)], "u")]
    cw = assemble(w).constrain(fixed)
    ours = solve_modes(cw.K, cw.M, n_modes=4).freq_hz
    ccx = run_calculix(inp_text(w, fixed, n_modes=4)).freq_hz
    print("wedges: ours", np.round(ours, 1), " ccx", np.round(ccx, 1))
    # export check only: CalculiX's C3D6 and C3D8I are softer on this one-element-thick
    # block than ours (ours equals the textbook linear wedge, tests/test_brick.py)
    np.testing.assert_allclose(ours, ccx, rtol=0.15)


def test_run_calculix_reports_failure():
    if ccx_available() is None:
        with pytest.raises(RuntimeError, match="ccx"):
            run_calculix("*HEADING\n")
    else:
        with pytest.raises(RuntimeError, match="ccx"):
            run_calculix("*HEADING\nbroken\n*STEP\n*FREQUENCY\n3\n*END STEP\n", timeout=60)


def test_export_rejects_unrepresentable_spring():
    m = Mesh([1, 2], [[0, 0, 0], [0.01, 0, 0]])
    m.add_block("spring", [[1, 2]], k=1.0, direction=[0, 1, 0])
    with pytest.raises(ValueError, match="direction"):
        inp_text(m)
