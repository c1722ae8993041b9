"""The hat-disc generator (issue 21): geometry, bolt mounting, pads to match, and the memory estimate."""

import numpy as np
import pytest

from squeal.brake.hat import HAT_DISC, hat_brake_model, hat_disc_dofs, hat_disc_mesh
from squeal.io import checks
from squeal.solve.modal import ShiftInvert


def _volume(points, hexes):
    """Volume of bricks with planar faces: six tetrahedra per brick (exact here)."""
    P = points[hexes]
    tets = [(0, 1, 2, 6), (0, 2, 3, 6), (0, 3, 7, 6), (0, 7, 4, 6), (0, 4, 5, 6), (0, 5, 1, 6)]
    v = 0.0
    for a, b, c, d in tets:
        v += np.einsum("ni,ni->n", P[:, b] - P[:, a],
                       np.cross(P[:, c] - P[:, a], P[:, d] - P[:, a])).sum() / 6
    return v


def test_volume_is_the_revolved_section():
    """Ring + wall + flange revolved on n chords: (n/2) sin(2 pi/n) sum (r2^2 - r1^2) dz."""
    pts, hexes, _ = hat_disc_mesh(0.008, 2, n_segments=40)
    g = HAT_DISC
    a, b, t, w = g["inner_radius_m"], g["outer_radius_m"], g["thickness_m"], g["wall_m"]
    h, f, c = g["hat_height_m"], g["flange_m"], g["flange_radius_m"]
    area = ((b**2 - a**2) * t + (a**2 - (a - w) ** 2) * (h + t) + ((a - w) ** 2 - c**2) * f)
    expected = 20 * np.sin(2 * np.pi / 40) * area
    assert _volume(pts, hexes) == pytest.approx(expected, rel=1e-12)


def test_bolt_mount_and_sizes():
    pts, hexes, sets = hat_disc_mesh(0.004, 3)
    r = np.hypot(pts[:, 0], pts[:, 1])
    m = sets["MOUNT"]
    assert np.allclose(r[m], HAT_DISC["bolt_circle_m"])
    zf = -HAT_DISC["thickness_m"] / 2 - HAT_DISC["hat_height_m"]
    assert np.all(pts[m, 2] <= zf + HAT_DISC["flange_m"] + 1e-12)
    # five patches, each within half a bolt diameter of its axis
    th = np.mod(np.arctan2(pts[m, 1], pts[m, 0]), 2 * np.pi)
    nearest = np.round(th / (2 * np.pi / 5)) % 5
    assert sorted(set(nearest.astype(int))) == [0, 1, 2, 3, 4]
    off = np.abs(np.angle(np.exp(1j * (th - nearest * 2 * np.pi / 5))))
    assert off.max() * HAT_DISC["bolt_circle_m"] <= HAT_DISC["bolt_diameter_m"] / 2 + 1e-12
    assert len(pts) * 3 == hat_disc_dofs(0.004, 3)
    # friction ring faces: top and bottom of the ring at +-t/2
    assert np.allclose(pts[sets["FRICTION_TOP"], 2], HAT_DISC["thickness_m"] / 2)
    assert np.allclose(pts[sets["FRICTION_BOTTOM"], 2], -HAT_DISC["thickness_m"] / 2)


def test_brake_from_files_is_held_at_the_bolts_and_pads_on_the_faces(tmp_path):
    m = hat_brake_model(tmp_path, 0.012, 1)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["disc.inp", "pad_inboard.inp",
                                                           "pad_outboard.inp"]
    assert m.grounded()
    assert np.abs(m.pairs["gap_mm"]).max() < 1e-9
    assert m.pairs["k_n_per_m"].groupby(m.pairs["pad"]).sum().round(-3).tolist() == [3e8, 3e8]
    f = m.natural_frequencies(0.0, 3000.0)
    assert f.size and f.min() > 100.0                  # held: no rigid-body mode


@pytest.mark.parametrize("kw, msg", [
    (dict(bolt_circle_m=0.08), "bolt_circle_m < inner_radius_m - wall_m"),
    (dict(flange_m=0.04), "must exceed the flange thickness"),
    (dict(n_segments=42), "multiple of n_bolts"),
    (dict(colour="red"), "unknown geometry keys"),
])
def test_bad_geometry(kw, msg):
    with pytest.raises(ValueError, match=msg):
        hat_disc_mesh(0.01, 1, **kw)


def test_memory_estimate_covers_the_measured_fill_of_a_hat_disc(tmp_path):
    """The guard's fill estimate is an upper bound of the basis's fill on a hat disc (issue 21, 4).

    The factorisation the basis makes (:class:`ShiftInvert`: METIS nested dissection from
    10 000 DOF).  Measured (benchmarks/bench_hat.py): 3.6 M entries at 11 910 disc DOF,
    9.4 M at 26 100, 25.0 M at 57 465: 13.4-11.3 n^(4/3); the estimate (14 n^(4/3)) must not
    be below, nor more than 3x above.
    """
    m = hat_brake_model(tmp_path, 0.008, 2)
    d = m.component_dofs()["disc"]
    lu = ShiftInvert(m.K_struct[d][:, d].tocsc(), m.M[d][:, d].tocsc(), (2 * np.pi * 33000.0) ** 2).lu
    nnz = lu.L.nnz + lu.U.nnz
    est = checks.factor_fill(len(d), "thin_solid")
    assert nnz <= est <= 3 * nnz, (nnz, est)
