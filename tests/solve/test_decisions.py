"""Margin-aware decisions of the tracking layer (issue 17): a near-tie is marked, never flipped."""

import numpy as np
import pandas as pd
import pytest

from squeal.solve.tracking import GATE_MARGIN, LINK_MARGIN, TRACK_MAC_MIN, gated_assignment, link_unstable_points


def test_clear_assignment_is_not_ambiguous():
    cost = np.array([[0.05, 0.9], [0.8, 0.1]])
    assert gated_assignment(cost, np.ones((2, 2), bool), margin=0.1) == [(0, 0, False), (1, 1, False)]


def test_near_tie_is_ambiguous_whichever_way_it_falls():
    """Two readings 0.01 apart: both orders of the tie give the same flags."""
    for eps in (+0.005, -0.005):
        cost = np.array([[0.30 + eps], [0.30 - eps]])
        out = gated_assignment(cost, np.ones((2, 1), bool), margin=0.05)
        assert len(out) == 1 and out[0][2] is True


def test_a_pair_beside_its_gate_is_ambiguous():
    cost = np.array([[0.2]])
    out = gated_assignment(cost, np.ones((1, 1), bool), sure=np.zeros((1, 1), bool))
    assert out == [(0, 0, True)]


def test_alternative_from_widened_gate_counts():
    cost = np.array([[0.30, 0.31]])
    allowed = np.array([[True, False]])
    assert gated_assignment(cost, allowed, margin=0.05)[0][2] is False
    assert gated_assignment(cost, allowed, margin=0.05, candidates=np.ones((1, 2), bool))[0][2] is True


def test_bad_margin_and_shapes_are_refused():
    with pytest.raises(ValueError, match="margin"):
        gated_assignment(np.zeros((1, 1)), np.ones((1, 1), bool), margin=-1)
    with pytest.raises(ValueError, match="shape"):
        gated_assignment(np.zeros((1, 2)), np.ones((2, 1), bool))


def _points(fs):
    """Unstable points: {point: [f, ...]} -> DataFrame rows in point order."""
    rows = [dict(point=p, f_hz=f) for p, lst in fs.items() for f in lst]
    return pd.DataFrame(rows)


def test_link_cut_at_an_ambiguous_continuation():
    """One unstable mode at point 0, two equally good candidates at point 1: the track is cut, all ends flagged."""
    pts = _points({0: [1000.0], 1: [1001.0, 1002.0]})
    v = np.array([1.0, 1.0, 0.0])
    w1, w2 = np.array([1.0, 0.9, 0.3]), np.array([0.9, 1.0, 0.3])
    reduced = {0: v[:, None], 1: np.c_[w1, w2]}
    track, a0, a1 = link_unstable_points(pts, reduced)
    assert len(set(track)) == 3                 # nothing linked
    assert a1[0] and a0[1] and a0[2]


def test_clear_link_is_made_and_order_within_a_point_does_not_matter():
    v = np.array([1.0, 0.0, 0.0])
    good, bad = np.array([1.0, 0.05, 0.0]), np.array([0.0, 0.0, 1.0])
    for cols, fs in (((good, bad), [1001.0, 1500.0]), ((bad, good), [1500.0, 1001.0])):
        pts = _points({0: [1000.0], 1: fs})
        track, a0, a1 = link_unstable_points(pts, {0: v[:, None], 1: np.c_[cols]})
        k = 1 + fs.index(1001.0)
        assert track[k] == track[0] and not a0.any() and not a1.any()
        assert track.tolist() == ([0, 0, 1] if k == 1 else [0, 1, 0])


def test_a_mac_at_the_gate_is_ambiguous():
    """A link whose MAC sits within GATE_MARGIN of TRACK_MAC_MIN is cut and flagged."""
    c = np.sqrt(TRACK_MAC_MIN + 0.5 * GATE_MARGIN)     # MAC = c^2 for unit real vectors
    v, w = np.array([1.0, 0.0]), np.array([c, np.sqrt(1 - c * c)])
    pts = _points({0: [1000.0], 1: [1000.0]})
    track, a0, a1 = link_unstable_points(pts, {0: v[:, None], 1: w[:, None]})
    assert track[0] != track[1] and a0[1] and a1[0]
    assert LINK_MARGIN > GATE_MARGIN
