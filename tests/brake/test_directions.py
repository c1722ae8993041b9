"""Directions of the own-brake interface from the geometry: sliding friction, sides, gaps.

A rigid rotation of the whole brake about its axis must leave every eigenvalue unchanged,
reversing the rotation must equal mirroring the brake, and the thesis model with friction
along the sliding direction must be the Readings page's tangential variant (tests/brake/test_build.py).
"""

import numpy as np
import pytest

from squeal.brake.build import brake_model, pad_on_disc
from squeal.brake.parts import PadPart, disc_from_geometry, transformed
from squeal.fe.mesh import box_brick_mesh

T = 0.011
BAND = (1000.0, 8000.0)


def _rot(deg):
    c, s = np.cos(np.radians(deg)), np.sin(np.radians(deg))
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def _pad(side, first_id, nz=2, z_face=None):
    """A 40 x 50 x 15 mm pad block at 80-120 mm, turned by 20 deg, abutment at one end only.

    With the abutment at one end the brake has no mirror plane through the axis, so
    reversing the rotation changes the answer (a symmetric brake would give the same).
    """
    z_face = (T / 2 if side == "outboard" else -T / 2) if z_face is None else z_face
    z0 = z_face if side == "outboard" else z_face - 0.015
    box = box_brick_mesh(0.04, 0.05, 0.015, 4, 5, nz, E=10e9, nu=0.3, rho=2500.0,
                         origin=(0.08, -0.025, z0), first_id=first_id)
    z = box.coords[:, 2]
    face = box.node_ids[np.isclose(z, z_face)]
    back = box.node_ids[np.isclose(z, z0 + 0.015 if side == "outboard" else z0)]
    ends = back[np.isclose(box.coords_of(back)[:, 1], 0.025)]
    return transformed(PadPart(box, side, face, back, ends), _rot(20.0))


@pytest.fixture(scope="module")
def parts():
    disc = disc_from_geometry(0.066, 0.13, T, n_radial=4, n_segments=36, E_pa=110e9, nu=0.28,
                              rho=7200.0, first_id=1)
    return disc, [_pad("inboard", 100000), _pad("outboard", 200000)]


def _eigs(disc, pads, **kw):
    m = brake_model(disc, pads, kc=300e6, mu=0.4, ks=24e6, **kw)
    s, _ = m.complex_modes(*BAND)
    return s[np.lexsort((s.real, np.round(s.imag, 3)))]


def _rel(a, b):
    assert a.size == b.size > 10
    return float(np.max(np.abs(a - b)) / np.max(np.abs(b)))


@pytest.fixture(scope="module")
def reference(parts):
    return _eigs(*parts)


@pytest.mark.parametrize("deg", [-25.0, 65.0, 137.0])
def test_rotating_the_whole_brake_leaves_the_eigenvalues_unchanged(parts, reference, deg):
    disc, pads = parts
    R = _rot(deg)
    s = _eigs(transformed(disc, R), [transformed(p, R) for p in pads])
    assert _rel(s, reference) < 1e-8
    assert np.max(reference.real) > 1.0                 # friction does destabilise: a real test


def test_a_fixed_global_friction_direction_is_not_rotation_invariant(parts):
    disc, pads = parts
    R = _rot(65.0)
    fixed = dict(friction_direction=(0.0, 1.0, 0.0))
    a = _eigs(disc, pads, **fixed)
    b = _eigs(transformed(disc, R), [transformed(p, R) for p in pads], **fixed)
    assert np.max(np.abs(a.real - b.real)) > 1.0         # 1/s: the option the issue measured


def test_reversing_the_rotation_equals_mirroring_the_brake(parts, reference):
    disc, pads = parts
    mirror = np.diag([1.0, -1.0, 1.0])
    reverse = _eigs(disc, pads, rotation_axis=(0.0, 0.0, -1.0))
    mirrored = _eigs(transformed(disc, mirror), [transformed(p, mirror) for p in pads])
    assert _rel(reverse, mirrored) < 1e-8
    assert np.max(np.abs(reverse.real - reference.real)) > 1.0   # the sense matters here


# ------------------------------------------------------------------- the side from geometry
def test_side_follows_from_the_coordinates(parts):
    disc, pads = parts
    unlabelled = [PadPart(p.mesh, None, p.friction_face, p.supports, p.abutments) for p in pads]
    m = brake_model(disc, unlabelled)
    assert m.pairs.groupby("pad")["side"].unique().map(list).tolist() == [["inboard"], ["outboard"]]
    assert m.pairs["gap_mm"].abs().max() < 1e-9


def test_a_side_label_that_disagrees_with_the_geometry_is_refused(parts):
    disc, pads = parts
    wrong = PadPart(pads[1].mesh, "inboard", pads[1].friction_face, pads[1].supports,
                    pads[1].abutments, source="pad_inboard.inp")
    with pytest.raises(ValueError, match=r"pad 1 \(pad_inboard\.inp\): labelled side='inboard' "
                                         r"but it lies on the \+z side.*friction-face node 2\d+"):
        brake_model(disc, [pads[0], wrong])


def test_a_pad_off_the_disc_surface_is_refused_with_the_gap(parts):
    disc, pads = parts
    off = transformed(pads[1], shift_m=(0.0, 0.0, 0.005))
    with pytest.raises(ValueError, match=r"pad 1: friction-face node 2\d+ is \+5\.000 mm from the "
                                         r"disc surface.*gap_tolerance_mm = 0\.1 mm"):
        brake_model(disc, [pads[0], off])
    m = brake_model(disc, [pads[0], transformed(pads[1], shift_m=(0.0, 0.0, 0.00005))])
    assert m.pairs["gap_mm"].max() == pytest.approx(0.05, abs=1e-9)   # within the tolerance
    with pytest.raises(ValueError, match=r"-0\.050 mm from the disc surface.*0\.01 mm"):
        brake_model(disc, [transformed(pads[0], shift_m=(0.0, 0.0, 0.00005))],
                    gap_tolerance_mm=0.01)


def test_a_friction_face_node_with_no_disc_beneath_is_refused(parts):
    disc, pads = parts
    out = transformed(pads[1], shift_m=(0.03, 0.0, 0.0))          # overhangs r = 130 mm
    with pytest.raises(ValueError, match=r"pad 0: friction-face node 2\d+ at r = 1[3-6]\d\.\d\d mm"
                                         r".*no disc point beneath it.*66\.00-130\.00 mm"):
        pad_on_disc(disc, out, name="pad 0")


def test_a_friction_face_that_does_not_face_the_disc_is_refused(parts):
    disc, _ = parts
    # the face set is the middle layer on the surface, the lower layer inside the disc
    box = box_brick_mesh(0.04, 0.05, 0.015, 2, 2, 2, E=10e9, nu=0.3, rho=2500.0,
                         origin=(0.08, -0.025, T / 2 - 0.0075), first_id=100000)
    face = box.node_ids[np.isclose(box.coords[:, 2], T / 2)]
    with pytest.raises(ValueError, match=r"7\.500 mm nearer the disc than the friction face"):
        brake_model(disc, [PadPart(box, None, face, face, face[:2])])


def test_pads_over_the_clamped_first_ring_couple_to_the_free_dofs_only():
    """The README geometry with n_radial=4: the pad's inner edge lies in the first ring.

    The disc points beneath it interpolate from nodes of the clamped inner edge; those
    DOFs are fixed (zero displacement) and contribute nothing (it used to raise
    'some uz DOFs are fixed or dropped').
    """
    disc = disc_from_geometry(0.066, 0.130, 0.011, n_radial=4, n_segments=36, E_pa=110e9,
                              nu=0.28, rho=7200.0)
    pads = [transformed(_pad(s, i), np.eye(3)) for s, i in (("inboard", 100000),
                                                            ("outboard", 200000))]
    pads = [transformed(p, _rot(-20.0), (-0.006, 0.0, 0.0)) for p in pads]   # inner edge r = 74 mm
    m = brake_model(disc, pads, kc=300e6)
    assert m.pairs["pad_node"].size == 2 * 30
    Gt, Gn = m.interface_operators
    inner = np.hypot(*m.mesh.coords_of(m.pairs["pad_node"].to_numpy())[:, :2].T) < 0.082
    assert inner.sum() >= 12                                  # pairs inside the first ring
    # disc weights of those rows sum to less than 1: the clamped corners are left out
    disc_cols = np.isin(np.arange(m.n_dof), m.component_dofs()["disc"])
    wsum = np.abs(Gn[:, disc_cols]).sum(axis=1).A.ravel()
    assert np.all(wsum[inner] < 1 - 1e-6) and np.allclose(wsum[~inner], 1.0)
    s, _ = m.complex_modes(*BAND)
    assert s.size > 5
