"""Mirror symmetry of the pad outline and the readings of its defects (node 838 and others).

The pad decks (SUBPAD1 node lines 3604-3699, SUBPAD2 3953-4032) print an outline
that is mirror-symmetric about the centre-line theta = 30 deg: a trailing-side
back-face node is the image (theta -> 60 deg - theta, same r) of a leading-side
node.  Node 838 is printed at 60 deg (3659 / 4008) where its partner 16 (3 deg)
puts it at 57 deg; the primary data read 57 deg (copying slip), the literal
60 deg and the mirror-consistent positions of 842, 1042, 1048 are the
variants of ``data/pad_node_readings.csv``.
"""

from __future__ import annotations

import math
import os
from pathlib import Path

import numpy as np
import pytest

from squeal.io import deck
from squeal.thesis import components as models

#: The OCR text of the thesis (not part of the repository): set SQUEAL_THESIS_TEXT to its path.
THESIS = Path(os.environ.get("SQUEAL_THESIS_TEXT", "thesis-text-not-given"))
SIDES = {"inboard": 0, "outboard": 10000}
# trailing node -> (leading partner, dtheta deg, dr m) of the printed defects
PRIMARY = {842: (19, -1.0, 0.0), 1042: (2, 0.0, 0.5e-3), 1048: (5, -1.33, 0.0)}
LITERAL = {**PRIMARY, 838: (16, 3.0, 0.0)}


def _unpaired(nodes):
    """Back-face nodes without a mirror partner (plain double loop, independent of squeal.io.deck)."""
    back = nodes[nodes["layer"] == "back_face"]
    pts = list(zip(back.index, back["r_m"], back["theta_deg"]))
    out = set()
    for n, r, t in pts:
        if not any(abs(r2 - r) < 1e-6 and abs(t2 - (60.0 - t)) < 1e-6 for _, r2, t2 in pts):
            out.add(n)
    return out


def _expected(table, off):
    return {n + off: (p + off, dt, dr) for n, (p, dt, dr) in table.items()}


def _check_defects(side, reading, table):
    off = SIDES[side]
    d = deck.unpaired_back_face_nodes(side, reading)
    want = _expected(table, off)
    assert set(d.index) == set(want)
    for n, (p, dt, dr) in want.items():
        assert d.loc[n, "partner"] == p
        assert d.loc[n, "dtheta_deg"] == pytest.approx(dt, abs=1e-9)
        assert d.loc[n, "dr_m"] == pytest.approx(dr, abs=1e-12)
    nodes = deck.pad_deck(side, reading).nodes
    assert _unpaired(nodes) == set(want) | {p for p, _, _ in want.values()}


@pytest.mark.parametrize("side", SIDES)
def test_primary_defects_are_842_1042_1048(side):
    _check_defects(side, "primary", PRIMARY)


@pytest.mark.parametrize("side", SIDES)
def test_literal_adds_838_off_3_deg(side):
    _check_defects(side, "literal", LITERAL)


@pytest.mark.parametrize("side", SIDES)
def test_mirror_reading_is_symmetric(side):
    assert deck.unpaired_back_face_nodes(side, "mirror").empty
    assert _unpaired(deck.pad_deck(side, "mirror").nodes) == set()


def test_the_check_discriminates():
    # the primary expectation must fail on the literal data (and on a perturbed copy)
    with pytest.raises(AssertionError):
        _check_defects("inboard", "literal", PRIMARY)
    nodes = deck.pad_deck("inboard").nodes.copy()
    nodes.loc[840, "theta_deg"] += 0.5
    assert {840, 18} <= _unpaired(nodes)


@pytest.mark.parametrize("side", SIDES)
@pytest.mark.parametrize("reading, theta", [("primary", 57.0), ("literal", 60.0), ("mirror", 57.0)])
def test_838_copies_share_position(side, reading, theta):
    off = SIDES[side]
    n = deck.pad_deck(side, reading).nodes
    base = deck.base_node_numbers(n, side)
    copies = n[base == 838]
    assert set(copies.index) == {838 + off, 2838 + off, 4838 + off, 5838 + off}
    assert bool(copies.loc[4838 + off, "in_elements"])          # on the friction face
    np.testing.assert_allclose(copies["r_m"], 0.1075, atol=1e-12)
    np.testing.assert_allclose(copies["theta_deg"], theta, atol=1e-12)
    t = math.radians(theta)
    np.testing.assert_allclose(copies["x_m"], 0.1075 * math.cos(t), atol=1e-12)
    np.testing.assert_allclose(copies["y_m"], 0.1075 * math.sin(t), atol=1e-12)


@pytest.mark.parametrize("side", SIDES)
def test_stored_interface_pair_of_4838(side):
    off = SIDES[side]
    p = deck.interface_pairs(side).set_index("pad_node").loc[4838 + off]
    assert p["disc_node"] == 21018 and p["pad_theta_deg"] == 57.0
    assert p["offset_xy_m"] == pytest.approx(2 * 0.1075 * math.sin(math.radians(1.5)), rel=1e-9)


@pytest.mark.parametrize("side", SIDES)
def test_readings_move_only_their_nodes(side):
    off = SIDES[side]
    prim = deck.pad_deck(side).nodes
    assert deck.reading_moves(side, "primary").empty
    for reading, bases in (("literal", {838}), ("mirror", {842, 1042, 1048})):
        mv = deck.reading_moves(side, reading)
        assert set(mv["base_node"]) == bases
        n = deck.pad_deck(side, reading).nodes
        same = ~n.index.isin(mv.index)
        cols = ["r_m", "theta_deg", "z_m", "x_m", "y_m"]
        assert (n.loc[same, cols] == prim.loc[same, cols]).all().all()
        np.testing.assert_array_equal(n.loc[mv.index, "z_m"], prim.loc[mv.index, "z_m"])
        th = np.radians(n["theta_deg"])
        np.testing.assert_allclose(n["x_m"], n["r_m"] * np.cos(th), atol=1e-12)
        np.testing.assert_allclose(n["y_m"], n["r_m"] * np.sin(th), atol=1e-12)
    mv = deck.reading_moves(side, "mirror")
    assert 1042 + 7000 + off in mv.index          # the abutment ground node follows node 1042
    assert models.pad_reading_moves(side, "mirror").equals(mv)


def test_readings_table_is_consistent():
    t = deck.pad_node_readings()
    assert set(t["reading"]) == {"literal", "mirror"}
    assert t["provenance"].notna().all() and t["why"].notna().all()
    n = deck.pad_deck("inboard").nodes
    for _, row in t.iterrows():
        b, p = row["base_node"], row["partner_node"]
        assert n.loc[b, "r_m"] == row["primary_r_m"] and n.loc[b, "theta_deg"] == row["primary_theta_deg"]
        if row["reading"] == "mirror":
            assert row["r_m"] == pytest.approx(n.loc[p, "r_m"], abs=1e-12)
            assert row["theta_deg"] == pytest.approx(60.0 - n.loc[p, "theta_deg"], abs=1e-9)


@pytest.mark.skipif(not THESIS.is_file(), reason="SQUEAL_THESIS_TEXT (the thesis OCR text) not set")
def test_literal_row_is_the_printed_line():
    lines = THESIS.read_text(encoding="utf-8").split("\n")
    assert lines[3659 - 1].strip() == "N,838,107.5E-3,60"
    assert lines[4008 - 1].strip() == "N,10838,107.5E-3,60.ZZ"
    assert lines[3622 - 1].strip() == "N,16,107.5E-3,3"
    assert lines[3657 - 1].strip() == "N,848,103.5E-3,60"
    row = deck.pad_node_readings().set_index(["reading", "base_node"]).loc[("literal", 838)]
    assert (row["r_m"], row["theta_deg"]) == (0.1075, 60.0)


_CORNERS = np.array([[-1, -1, -1], [1, -1, -1], [1, 1, -1], [-1, 1, -1],
                     [-1, -1, 1], [1, -1, 1], [1, 1, 1], [-1, 1, 1]], float)


def _detj(X):
    """det J of trilinear bricks X (n_el, 8, 3) at the 2x2x2 Gauss points, (n_el, 8)."""
    g = 1 / math.sqrt(3)
    s = _CORNERS
    out = []
    for p in _CORNERS * g:
        dN = np.stack([s[:, 0] * (1 + s[:, 1] * p[1]) * (1 + s[:, 2] * p[2]),
                       s[:, 1] * (1 + s[:, 0] * p[0]) * (1 + s[:, 2] * p[2]),
                       s[:, 2] * (1 + s[:, 0] * p[0]) * (1 + s[:, 1] * p[1])], axis=1) / 8
        out.append(np.linalg.det(np.einsum("ai,eaj->eij", dN, X)))
    return np.array(out).T


@pytest.mark.parametrize("side", SIDES)
@pytest.mark.parametrize("reading", deck.PAD_NODE_READINGS)
def test_readings_keep_elements_untangled(side, reading):
    d = deck.pad_deck(side, reading)
    conn = d.connectivity
    dj = _detj(d.xyz(conn.ravel()).reshape(conn.shape + (3,)))
    assert np.all(np.sign(dj) == d.elements["orientation"].to_numpy()[:, None])


def test_models_take_the_reading():
    p = models.pad_mesh("inboard", node_reading="literal")
    i = int(np.flatnonzero(p.node_ids == 4838)[0])
    assert math.degrees(math.atan2(p.coords[i, 1], p.coords[i, 0])) == pytest.approx(60.0, abs=1e-9)
    q = models.pad_mesh("inboard")
    assert math.degrees(math.atan2(q.coords[i, 1], q.coords[i, 0])) == pytest.approx(57.0, abs=1e-9)
    b = models.pad_model_backplate(0.005, "outboard", node_reading="mirror")
    assert b.node_reading == "mirror"
    j = int(np.flatnonzero(b.mesh.node_ids == 11042)[0])
    assert np.hypot(*b.mesh.coords[j, :2]) == pytest.approx(0.112, abs=1e-12)


BAD = r"node_reading must be one of \['primary', 'literal', 'mirror'\]"


def test_bad_reading_raises():
    for call in (lambda: deck.pad_deck("inboard", "printed"),
                 lambda: deck.reading_moves("inboard", ""),
                 lambda: models.pad_mesh("inboard", node_reading="Primary"),
                 lambda: models.pad_model("outboard", node_reading="mirrored")):
        with pytest.raises(ValueError, match=BAD):
            call()
    with pytest.raises(TypeError, match=BAD):        # not a string at all: a TypeError
        models.pad_model_backplate(0.005, node_reading=None)
