"""The own-brake path: parts from geometry and files, and the thesis model as one instance of it."""

import numpy as np
import pandas as pd
import pytest

from squeal.brake.build import brake_model
from squeal.brake.parts import disc_from_geometry, pad_from_mesh_file, write_pad_inp
from squeal.fe.mesh import Mesh
from squeal.io import deck
from squeal.thesis.components import disc_radii_m, disc_thickness_m, pad_mesh
from squeal.thesis.coupled import ABUTMENT_NODES, coupled_model, interface_forces

BAND = (2000.0, 11000.0)


def _on_disc_surface(mesh, side):
    """The deck's pad mesh moved along z so that its friction face lies on the disc surface.

    The decks place both pads above the disc (inboard face at z = 17.25 mm, outboard at
    42.75 mm, disc mid-plane 5.255 mm) and couple them to the mid-plane nodes; the own-brake
    path checks the geometry, so the pads are moved to the faces they rub (thickness 10.2 mm
    beneath them, r >= 78.5 mm).
    """
    face = mesh.coords_of(deck.friction_face_nodes(side))
    assert np.hypot(face[:, 0], face[:, 1]).min() > 0.0785
    z_mid = float(deck.disc_deck().nodes["z_m"].iloc[0])
    target = z_mid + (0.0051 if side == "outboard" else -0.0051)
    moved = Mesh(mesh.node_ids, mesh.coords + [0.0, 0.0, target - face[0, 2]])
    for b in mesh.blocks:
        moved.add_block(b.kind, b.conn, ids=b.ids, name=b.name, **b.props)
    return moved


def _thesis_pad_file(tmp_path, side, placed=True):
    """The thesis pad written as Abaqus .inp with its node sets and the two material sets."""
    mesh = _on_disc_surface(pad_mesh(side), side) if placed else pad_mesh(side)
    d = deck.pad_deck(side)
    sup = d.springs[d.springs["role"].str.startswith("support")]["pad_node"].to_numpy()
    off = 10000 if side == "outboard" else 0
    ab = [n + off for pair in ABUTMENT_NODES["ear_end"] for n in pair]
    mat = d.elements["mat"].to_numpy()
    eids = mesh.blocks[0].ids
    path = tmp_path / f"pad_{side}.inp"
    write_pad_inp(path, mesh, {"FRICTION_FACE": deck.friction_face_nodes(side), "SUPPORTS": sup,
                               "ABUTMENTS": ab},
                  {"BACKPLATE": eids[mat == 2], "FRICTION": eids[mat == 3]})
    return mesh, path


def _materials(side):
    m = deck.pad_deck(side).materials
    return {"BACKPLATE": (m.loc[2, "E_pa"], 0.3, m.loc[2, "rho_kg_m3"]),
            "FRICTION": (m.loc[3, "E_pa"], 0.3, m.loc[3, "rho_kg_m3"])}


@pytest.fixture(scope="module")
def thesis_as_own(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("pads")
    z = float(deck.disc_deck().nodes["z_m"].iloc[0])
    disc = disc_from_geometry(0.068, 0.120, disc_thickness_m(), radii_m=disc_radii_m(),
                              n_segments=60, inner_edge="pinned", E_pa=120e9, nu=0.3, rho=7520.0,
                              z_m=z, first_id=20000)
    pads, forces = [], {}
    for i, side in enumerate(("inboard", "outboard")):
        mesh, path = _thesis_pad_file(tmp, side)
        pad = pad_from_mesh_file(path, side, materials=_materials(side), first_id=1 + 100000 * (i + 1))
        new_id = dict(zip(mesh.node_ids.tolist(), pad.mesh.node_ids.tolist()))
        F = interface_forces(side, "thesis")
        forces[i] = pd.Series(F.to_numpy(), index=[new_id[n] for n in F.index])
        pads.append(pad)
    # the deck's reading: friction-face nodes not rotated, friction along global Y
    return brake_model(disc, pads, kc=250e6, mu=0.4, ks=24e6, abutment_stiffness=1.2e6,
                       distribution=forces, ftot=1734.9, friction_direction=(0.0, 1.0, 0.0))


def test_pad_read_from_inp_reproduces_the_thesis_pad_modes(tmp_path):
    from squeal.fe.assembly import assemble
    from squeal.solve.modal import solve_modes
    mesh, path = _thesis_pad_file(tmp_path, "inboard")
    pad = pad_from_mesh_file(path, "inboard", materials=_materials("inboard"))
    f = []
    for m in (mesh, pad.mesh):
        c = assemble(m).constrain([])
        f.append(np.sort(solve_modes(c.K, c.M, band_hz=(1000.0, 14000.0)).freq_hz))
    assert f[0].size == f[1].size >= 5
    np.testing.assert_allclose(f[1], f[0], rtol=1e-8)
    assert pad.friction_face.size == 53 and pad.supports.size == 20 and pad.abutments.size == 4


def test_own_brake_with_the_thesis_geometry_is_the_thesis_model(thesis_as_own):
    th = coupled_model(kc=250e6, form="full", disc_points="beneath")
    assert thesis_as_own.n_dof == th.n_dof
    s_own, _ = thesis_as_own.complex_modes(*BAND)
    s_th, _ = th.complex_modes(*BAND)
    s_own, s_th = np.sort_complex(s_own), np.sort_complex(s_th)
    assert s_own.size == s_th.size > 20
    np.testing.assert_allclose(s_own.imag, s_th.imag, rtol=1e-8)
    np.testing.assert_allclose(s_own.real, s_th.real, atol=1e-3 + 1e-6 * np.abs(s_th.real).max())
    assert np.isclose(thesis_as_own.pairs["k_n_per_m"].sum(), th.pairs["k_n_per_m"].sum())


def test_thesis_model_with_sliding_friction_is_the_tangential_reading(thesis_as_own):
    own = thesis_as_own.with_(friction_direction="sliding")
    th = coupled_model(kc=250e6, form="full", disc_points="beneath",
                       pad_friction_frame="tangential")
    s_own, _ = own.complex_modes(2000.0, 11000.0)
    s_th, _ = th.complex_modes(2000.0, 11000.0)
    s_own, s_th = np.sort_complex(s_own), np.sort_complex(s_th)
    assert s_own.size == s_th.size > 20
    np.testing.assert_allclose(s_own.imag, s_th.imag, rtol=1e-8)
    np.testing.assert_allclose(s_own.real, s_th.real, atol=1e-3 + 1e-6 * np.abs(s_th.real).max())
    lit, _ = thesis_as_own.complex_modes(2000.0, 11000.0)
    assert np.max(np.abs(np.sort_complex(lit).real - s_own.real)) > 0.1   # the readings differ


def test_own_brake_kc_sweep_runs_through_squeal_sweep(thesis_as_own):
    from squeal.solve.sweeps import sweep
    fam = thesis_as_own.reduced_family("kc")
    res = sweep(fam, [150e6, 250e6], fmin_hz=BAND[0], fmax_hz=BAND[1])
    assert len(res.table) > 0


def test_missing_node_set_names_set_and_file(tmp_path):
    mesh, path = _thesis_pad_file(tmp_path, "inboard")
    with pytest.raises(ValueError, match=r"no node set 'EARS'.*|.*pad_inboard\.inp.*EARS"):
        pad_from_mesh_file(path, "inboard", abutments="EARS", materials=_materials("inboard"))
    with pytest.raises(ValueError, match="does not exist"):
        pad_from_mesh_file(tmp_path / "nope.inp", "inboard", material=(1e9, 0.3, 1000.0))


@pytest.mark.parametrize("side", ["inboard", "outboard"])
def test_contact_distribution_is_the_chapter_5_analysis_of_that_pad(side):
    from squeal.brake.build import pad_contact_forces
    from squeal.brake.parts import PadPart
    from squeal.thesis.pad_contact import E_BACKPLATE, NU_CH5, ear_nodes, load_nodes, piston_area, thesis_pad_contact
    mesh = pad_mesh(side, E_backplate_pa=E_BACKPLATE, E_friction_pa=8e9, nu=NU_CH5)
    pad = PadPart(mesh, side, deck.friction_face_nodes(side), load_nodes(side),
                  ear_nodes(side, "both"))
    P = 10.0 * 1e5 * piston_area()
    ours = pad_contact_forces(pad, mu=0.4, load_n=P)
    ref = thesis_pad_contact(side, mu=0.4, pressure_bar=10.0).normal_forces
    np.testing.assert_allclose(ours.to_numpy(), ref.reindex(ours.index).to_numpy(), rtol=1e-6,
                               atol=1e-6 * P)
    assert (ours > 0).sum() == (ref > 0).sum() > 30


def test_contact_distribution_in_the_model_keeps_kc_and_the_load(thesis_as_own):
    m = brake_model(thesis_as_own.disc, thesis_as_own.pads, kc=300e6, distribution="contact",
                    contact_load_n=1500.0)
    g = m.pairs.groupby("pad")
    np.testing.assert_allclose(g["k_n_per_m"].sum(), 300e6, rtol=1e-12)
    np.testing.assert_allclose(g["force_n"].sum(), 1500.0, rtol=1e-6)
    assert (m.pairs["force_n"] == 0).any()                # some face nodes lift off
