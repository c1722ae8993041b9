"""Checks of the Appendix II transcription (squeal.io.deck and the data/ tables).

The counts, numbers and totals below are derived by hand from the deck text
(thesis OCR lines 3495-4554) and the thesis prose; see data/transcription_note.md.
"""

from __future__ import annotations

import math
import os
import sys
from pathlib import Path

import numpy as np
import pytest

from squeal.io import deck
from squeal.io.data import load_table

REPO = Path(__file__).resolve().parents[2]
#: The OCR text of the thesis (not part of the repository): set SQUEAL_THESIS_TEXT to its path.
THESIS = Path(os.environ.get("SQUEAL_THESIS_TEXT", "thesis-text-not-given"))
STATIONS_MM = [68, 78.5, 89.5, 98.5, 107.5, 120]


@pytest.fixture(scope="module")
def disc():
    return deck.disc_deck()


@pytest.fixture(scope="module", params=["inboard", "outboard"])
def pad(request):
    return request.param, deck.pad_deck(request.param)


# --------------------------------------------------------------------------- geometry helpers
_CORNERS = np.array([[-1, -1, -1], [1, -1, -1], [1, 1, -1], [-1, 1, -1],
                     [-1, -1, 1], [1, -1, 1], [1, 1, 1], [-1, 1, 1]], float)


def brick_detj(X):
    """det J of the trilinear map at the 2x2x2 Gauss points; X has shape (n_el, 8, 3)."""
    g = 1 / math.sqrt(3)
    dets = []
    for p in _CORNERS * g:
        s = _CORNERS
        dN = np.stack([s[:, 0] * (1 + s[:, 1] * p[1]) * (1 + s[:, 2] * p[2]),
                       s[:, 1] * (1 + s[:, 0] * p[0]) * (1 + s[:, 2] * p[2]),
                       s[:, 2] * (1 + s[:, 0] * p[0]) * (1 + s[:, 1] * p[1])], axis=1) / 8
        J = np.einsum("ai,eaj->eij", dN, X)
        dets.append(np.linalg.det(J))
    return np.array(dets).T          # (n_el, 8); weights are 1, volume = sum


def outline_area(polys, xy):
    """Area enclosed by the boundary of a conforming cell set (cells: node lists in cyclic order).

    Boundary edges (used by one cell) are chained into closed loops; the area is
    |largest loop| minus the other loops (holes).  A non-conforming set (hanging
    nodes) leaves open chains and raises.
    """
    count = {}
    for poly in polys:
        p = list(dict.fromkeys(poly))
        for a, b in zip(p, p[1:] + p[:1]):
            key = frozenset((a, b))
            count[key] = count.get(key, 0) + 1
    edges = [tuple(k) for k, c in count.items() if c == 1]
    adj = {}
    for a, b in edges:
        adj.setdefault(a, []).append(b)
        adj.setdefault(b, []).append(a)
    assert all(len(v) == 2 for v in adj.values()), "boundary is not a set of simple closed loops"
    seen, areas = set(), []
    for start in adj:
        if start in seen:
            continue
        loop, prev, cur = [start], None, start
        while True:
            seen.add(cur)
            nxt = adj[cur][0] if adj[cur][0] != prev else adj[cur][1]
            if nxt == start:
                break
            loop.append(nxt)
            prev, cur = cur, nxt
        P = np.array([xy[n] for n in loop])
        areas.append(0.5 * abs(np.dot(P[:, 0], np.roll(P[:, 1], -1)) - np.dot(P[:, 1], np.roll(P[:, 0], -1))))
    areas.sort(reverse=True)
    return areas[0] - sum(areas[1:])


# --------------------------------------------------------------------------- disc
def test_disc_counts_and_numbering(disc):
    n, e = disc.nodes, disc.elements
    assert len(n) == 6 * 60 == 360 and len(e) == 300
    assert n.index.is_unique and e.index.is_unique
    k, j = np.divmod(n.index.to_numpy() - 20010, 100)
    assert np.all(j % 2 == 0) and set(k) == set(range(60)) and set(j // 2) == set(range(6))
    np.testing.assert_allclose(n["theta_deg"], 6.0 * k)
    np.testing.assert_allclose(n["r_m"], np.array(STATIONS_MM)[j // 2] * 1e-3)
    np.testing.assert_allclose(n["z_m"], 5.255e-3)
    np.testing.assert_allclose(np.hypot(n["x_m"], n["y_m"]), n["r_m"], atol=1e-11)  # CSV keeps 12 decimals
    assert list(e.index) == list(range(1001, 1301))
    assert (e["ansys_type"] == 63).all()


def test_disc_elements_follow_segments(disc):
    e = disc.elements
    conn = disc.connectivity
    # element 1001 + 5 k + j spans stations j, j+1 of segment k -> k+1 (mod 60)
    idx = e.index.to_numpy() - 1001
    k, j = np.divmod(idx, 5)
    base = 20010 + 100 * k + 2 * j
    nxt = 20010 + 100 * ((k + 1) % 60) + 2 * j
    np.testing.assert_array_equal(conn, np.stack([base, base + 2, nxt + 2, nxt], axis=1))
    # real 13 (8.3 mm) on the inner ring of every segment, 14 (10.2 mm) elsewhere
    np.testing.assert_array_equal(e["real"], np.where(j == 0, 13, 14))
    rc = disc.real_constants.set_index("real")["value"]
    assert rc[13] == pytest.approx(8.3e-3) and rc[14] == pytest.approx(10.2e-3)
    assert set(conn.ravel()) == set(disc.nodes.index)


def test_disc_constraints_masters_rotation(disc):
    c = disc.constraints
    inner = [20010 + 100 * k for k in range(60)]
    assert sorted(set(c["node"])) == inner
    assert c.groupby("node")["dof"].apply(frozenset).eq(frozenset({"UX", "UY", "UZ"})).all()
    m = disc.master_dofs
    assert (m["dof"] == "UZ").all() and len(m) == 300 and m["node"].is_unique
    assert set(m["node"]) == set(disc.nodes.index) - set(inner)
    assert set(disc.nrotat) == set(disc.nodes.index)


# --------------------------------------------------------------------------- pads
def test_pad_counts(pad):
    side, p = pad
    n, e = p.nodes, p.elements
    assert n.index.is_unique and e.index.is_unique
    deck_nodes = n[n["deck"] != "STABILITY"]
    # 107 base nodes x (back face, backplate top, ground) + 76 friction-layer copies of 2011..2842
    assert deck_nodes["layer"].value_counts().to_dict() == {
        "back_face": 107, "backplate_top": 107, "support_ground": 107, "friction_face_layer": 76}
    assert (n["layer"] == "abutment_ground").sum() == 4
    # 84 backplate elements - 8 deleted + 4 re-created; 64 friction elements
    assert len(e) == 144
    assert e.groupby("mat").size().to_dict() == {2: 80, 3: 64}
    assert e["shape"].value_counts().to_dict() == {"hex": 116, "wedge": 28}
    off = 0 if side == "inboard" else 1000
    deleted = {5, 8, 17, 26, 56, 70, 75, 78}
    assert not deleted & set(e.index - off)
    assert {315, 316, 317, 318} <= set(e.index - off)


def test_outboard_is_inboard_shifted_and_mirrored():
    a, b = deck.pad_deck("inboard"), deck.pad_deck("outboard")
    na = a.nodes[a.nodes["deck"] == "SUBPAD1"]
    nb = b.nodes[b.nodes["deck"] == "SUBPAD2"]
    assert set(nb.index) == set(na.index + 10000)
    nb = nb.loc[na.index + 10000]
    np.testing.assert_allclose(nb["r_m"].to_numpy(), na["r_m"].to_numpy())
    np.testing.assert_allclose(nb["theta_deg"].to_numpy(), na["theta_deg"].to_numpy())
    np.testing.assert_allclose(nb["z_m"].to_numpy(), 60e-3 - na["z_m"].to_numpy(), atol=1e-12)
    assert list(b.elements.index) == list(a.elements.index + 1000)
    np.testing.assert_array_equal(b.connectivity, a.connectivity + 10000)
    np.testing.assert_array_equal(b.elements["mat"], a.elements["mat"])


def test_pad_layers_and_thicknesses(pad):
    side, p = pad
    n = p.nodes
    z = {lay: sorted(n.loc[n["layer"] == lay, "z_m"].round(9).unique()) for lay in n["layer"].unique()}
    s = 1 if side == "inboard" else -1
    z0 = 0.0 if side == "inboard" else 60e-3
    assert z["back_face"] == [pytest.approx(z0)]
    assert z["backplate_top"] == [pytest.approx(z0 + s * 4.75e-3)]        # deck 4.75 mm (text: 5 mm)
    assert z["friction_face_layer"] == [pytest.approx(z0 + s * 17.25e-3)]  # + 12.5 mm friction material
    assert z["support_ground"] == [pytest.approx(z0 - s * 1.75e-3)]
    # radial widths quoted in Ch 4.4.1: about 40 mm at the backplate, 36 mm at the friction face
    face = n[(n["layer"] == "friction_face_layer") & n["in_elements"]]
    row = face[np.isclose(face["theta_deg"], 30)]
    assert (row["r_m"].max() - row["r_m"].min()) == pytest.approx(36e-3)
    back = n[(n["layer"] == "back_face") & np.isclose(n["theta_deg"], 30)]
    assert (back["r_m"].max() - back["r_m"].min()) == pytest.approx(40.5e-3)


def test_referenced_nodes_exist(disc):
    inb, outb = deck.pad_deck("inboard"), deck.pad_deck("outboard")
    for p in (inb, outb):
        used = set(p.connectivity.ravel())
        assert used <= set(p.nodes.index)
        s = p.springs
        assert set(s["node_i"]) | set(s["node_j"]) <= set(p.nodes.index)
    # Ch 6.4.5 / Fig 5.4 node of maximum force and the Ch 7.3.4 representative nodes
    for nid in (4428, 4430, 14430):
        assert nid in inb.nodes.index or nid in outb.nodes.index
    assert 21220 in disc.nodes.index
    assert disc.nodes.loc[21220, "theta_deg"] == pytest.approx(72.0)
    # The text names pad nodes 4480 / 14480 ("centre of the outer circumference of the
    # friction face"); they do not exist in the decks. The node that fits the
    # description is 4430 / 14430 (116.5 mm, 30 deg), whose disc partner is 20520, not 21220.
    assert 4480 not in inb.nodes.index and 14480 not in outb.nodes.index
    face = inb.nodes.loc[deck.friction_face_nodes("inboard")]
    centre = face[np.isclose(face["theta_deg"], 30)]
    assert centre["r_m"].idxmax() == 4430
    pairs = deck.interface_pairs("inboard").set_index("pad_node")
    assert pairs.loc[4430, "disc_node"] == 20520


def test_friction_face_is_the_interface(pad):
    side, p = pad
    n = p.nodes
    off = 0 if side == "inboard" else 10000
    face = deck.friction_face_nodes(side)
    assert len(face) == 53 and len(set(face)) == 53
    assert list(face) == sorted(face)
    # independent derivation: nodes of friction-material bricks lying on the friction-face plane
    fric = p.elements[p.elements["mat"] == 3]
    zf = deck.z_layout()[f"{side}_friction_face"]
    on_face = {m for m in set(p.connectivity[p.elements["mat"].to_numpy() == 3].ravel())
               if abs(n.loc[m, "z_m"] - zf) < 1e-9}
    assert on_face == set(face)
    assert len(fric) == 64
    assert face[0] == 4012 + off and face[-1] == 4840 + off


# --------------------------------------------------------------------------- volumes
def _volumes(p):
    X = np.stack([p.xyz(row) for row in p.connectivity])
    return brick_detj(X)


def test_brick_jacobians_and_orientation(pad):
    side, p = pad
    dj = _volumes(p)
    vol = dj.sum(axis=1)
    assert np.all(np.abs(dj) > 0)
    # no element is tangled: det J keeps one sign inside each element
    assert np.all(np.sign(dj) == np.sign(dj[:, :1]))
    np.testing.assert_array_equal(np.sign(vol).astype(int), p.elements["orientation"].to_numpy())
    e = p.elements.assign(v=vol)
    sgn = 1 if side == "inboard" else -1
    # backplate bricks: IJKL counter-clockwise seen from MNOP on the inboard pad; the outboard
    # deck translates the pad to z = 60 mm and builds it towards -z, so every brick flips sign
    assert (np.sign(e.loc[e["mat"] == 2, "v"]) == sgn).all()
    off = 0 if side == "inboard" else 1000
    flipped = {201 + i for i in range(10)} | {301 + i for i in range(8)} | {312, 313, 314}
    neg = set(e.index[np.sign(e["v"]) != sgn] - off)
    assert neg == flipped           # the chamfer wedges are ordered the other way round


def test_outboard_volumes_mirror_inboard():
    a, b = deck.pad_deck("inboard"), deck.pad_deck("outboard")
    va, vb = _volumes(a).sum(axis=1), _volumes(b).sum(axis=1)
    np.testing.assert_allclose(vb, -va, rtol=1e-9)


def test_pad_volume_equals_plan_area_times_thickness(pad):
    side, p = pad
    n = p.nodes
    xy = dict(zip(n.index, zip(n["x_m"], n["y_m"])))
    vol = np.abs(_volumes(p).sum(axis=1))
    conn = p.connectivity
    mat = p.elements["mat"].to_numpy()
    # backplate: prisms extruded by 4.75 mm -> volume = plan area (outline of the back face) x 4.75 mm
    back = outline_area([row[:4] for row in conn[mat == 2]], xy)
    assert vol[mat == 2].sum() == pytest.approx(back * 4.75e-3, rel=1e-9)
    # friction material: tapered block 12.5 mm thick between its base and the friction face
    zf = deck.z_layout()[f"{side}_friction_face"]
    top_cells, bot_cells = [], []
    for row in conn[mat == 3]:
        top = [m for m in row if abs(n.loc[m, "z_m"] - zf) < 1e-9]
        bot = [m for m in row if abs(n.loc[m, "z_m"] - zf) > 1e-9]
        for cells, nodes in ((top_cells, top), (bot_cells, bot)):
            u = list(dict.fromkeys(nodes))
            if len(u) >= 3:   # order around the centroid (cells are convex)
                c = np.mean([xy[m] for m in u], axis=0)
                u.sort(key=lambda m: math.atan2(xy[m][1] - c[1], xy[m][0] - c[0]))
                cells.append(u)
    a_top, a_bot = outline_area(top_cells, xy), outline_area(bot_cells, xy)
    assert 1.0 < a_bot / a_top < 1.2          # chamfered flanks widen the base
    # linear taper: volume = h (A_top + A_bot)/2 up to the small Simpson correction
    assert vol[mat == 3].sum() == pytest.approx(12.5e-3 * (a_top + a_bot) / 2, rel=5e-3)
    # total: backplate 4.75 mm + friction 12.5 mm
    assert vol.sum() == pytest.approx(back * 4.75e-3 + 12.5e-3 * (a_top + a_bot) / 2, rel=5e-3)


# --------------------------------------------------------------------------- forces, pairs
def test_nodal_forces_sum_to_thesis_totals():
    par = deck.stability_parameters()
    ftot = par["FTOT"]
    assert ftot == 1734.9
    fi, fo = deck.nodal_forces("inboard"), deck.nodal_forces("outboard")
    assert len(fi) == len(fo) == 53
    assert fi.sum() == pytest.approx(1727.028, abs=1e-9)
    assert fo.sum() == pytest.approx(1735.10221, abs=1e-9)
    assert fi.sum() == pytest.approx(ftot, rel=5e-3)          # -0.45 %
    assert fo.sum() == pytest.approx(ftot, rel=5e-4)          # +0.01 %
    # Ch 5.4.1: the paw-loaded (outboard) pad has 38 of 53 nodes in contact with friction
    assert (fo > 0).sum() == 38
    assert (fi > 0).sum() == 39
    assert (fi.iloc[40:] == 0).all()          # F(241..253) = 0 (comment, line 4359)


def test_force_mapping_matches_thesis_text():
    fi = deck.nodal_forces("inboard")
    n = deck.pad_deck("inboard").nodes
    # Ch 6.4.5: maximum nodal force 109.5 N at about R = 110 mm, theta = 30 deg
    top = fi.idxmax()
    assert fi.max() == 109.5 and top == 4428
    assert n.loc[top, "theta_deg"] == pytest.approx(30) and abs(n.loc[top, "r_m"] - 0.110) < 2.6e-3
    # Ch 5.4.1: with friction one extra node comes into contact on the 48 deg line, inner radius
    row48 = fi[np.isclose(n.loc[fi.index, "theta_deg"], 48)]
    assert (row48 > 0).sum() == 1 and n.loc[row48.idxmax(), "r_m"] == n.loc[row48.index, "r_m"].min()
    # leading-edge bias: more force on theta < 30 deg than on theta > 30 deg
    th = n.loc[fi.index, "theta_deg"].to_numpy()
    assert fi[th < 30].sum() > 2 * fi[th > 30].sum()


def test_interface_pairing_rule():
    disc = deck.disc_deck()
    for side, off, base in (("inboard", 0, 200), ("outboard", 10000, 300)):
        t = deck.interface_pairs(side)
        assert len(t) == 53
        assert list(t["real"]) == list(range(base + 1, base + 54))
        assert list(t["pad_node"]) == list(deck.friction_face_nodes(side))
        # the printed endpoint examples (lines 4514/4516 and 4527/4529)
        assert (t.loc[1, "disc_node"], t.loc[1, "pad_node"]) == (20014, 4012 + off)
        assert (t.loc[53, "disc_node"], t.loc[53, "pad_node"]) == (21020, 4840 + off)
        assert t["disc_node"].is_unique
        assert set(t["disc_node"]) <= set(disc.nodes.index)
        d = disc.nodes.loc[t["disc_node"]]
        p = deck.pad_deck(side).nodes.loc[t["pad_node"]]
        # rows at 6..54 deg share theta with their disc node; edge nodes sit within 4.5 deg of it
        dth = np.abs(p["theta_deg"].to_numpy() - d["theta_deg"].to_numpy())
        assert (dth[4:-4] == 0).all() and dth.max() <= 4.5
        # the radial order of the pad nodes is kept on the disc
        for th, g in p.assign(dn=t["disc_node"].to_numpy()).groupby(d["theta_deg"].to_numpy()):
            assert list(g.sort_values("r_m")["dn"]) == sorted(g["dn"])
        assert t["offset_xy_m"].max() < 7.1e-3
        assert t["reconstructed"].sum() == 51
    ti, to = deck.interface_pairs("inboard"), deck.interface_pairs("outboard")
    np.testing.assert_array_equal(ti["disc_node"], to["disc_node"])


def test_interface_master_dofs():
    for side in ("inboard", "outboard"):
        t = deck.interface_pairs(side)
        assert t["disc_uz_master"].all() and not t["disc_uy_master"].any()
        missing = set(t.loc[~t["pad_uz_master"], "pad_node"])
        off = 0 if side == "inboard" else 10000
        assert missing == {4824 + off}          # literal M,4024,UZ,4822,100 (line 3900 / 4222)
        f = deck.nodal_forces(side)
        assert f[4824 + off] == 0               # ... where the contact force is zero


# --------------------------------------------------------------------------- materials, springs
def test_materials_as_the_decks_state(disc):
    m = disc.materials
    assert m.loc[1, "E_pa"] == 120e9 and m.loc[1, "rho_kg_m3"] == 7520.0   # text Ch 8.5: 7250
    for side in ("inboard", "outboard"):
        pm = deck.pad_deck(side).materials
        assert (pm.loc[2, "E_pa"], pm.loc[2, "rho_kg_m3"]) == (207e9, 7725.0)   # text Ch 4.4.1: 205 GPa, 7750
        assert (pm.loc[3, "E_pa"], pm.loc[3, "rho_kg_m3"]) == (8e9, 2500.0)     # text: 2250
        assert pm["nu"].isna().all() and (pm["nu_ansys_default"] == 0.3).all()
    assert m["nu"].isna().all()


def test_springs():
    for side, n_support, ks in (("inboard", 20, 24e6), ("outboard", 30, 36e6)):
        p = deck.pad_deck(side)
        s = p.springs
        sup = s[s["role"].str.startswith("support")]
        assert len(sup) == n_support and (sup["dof"] == "UZ").all()
        assert sup["stiffness_n_per_m"].sum() == pytest.approx(ks)
        assert (sup["ground_node"] - sup["pad_node"] == 5000).all()
        # support springs sit on the back face, in a ring / two finger groups symmetric about 30 deg
        th = p.nodes.loc[sup["pad_node"], "theta_deg"].to_numpy()
        assert sorted(np.round(th, 6)) == sorted(np.round(60 - th, 6))
        ab = s[s["role"] == "abutment"]
        assert len(ab) == 8 and ab["reconstructed"].all()
        assert (ab["stiffness_n_per_m"] == 1.2e6).all()
        assert set(ab["dof"]) == {"UX", "UY"}
        lead = ab[p.nodes.loc[ab["pad_node"], "theta_deg"].to_numpy() < 0]
        assert lead["pad_node"].nunique() == 2 and lead.groupby("dof")["stiffness_n_per_m"].sum().eq(2.4e6).all()
        fixed = p.constraints.groupby("node")["dof"].apply(frozenset)
        for g in s["ground_node"]:
            assert fixed[g] == frozenset({"UX", "UY", "UZ"})
        # the pad nodes of the abutment springs carry UX and UY masters
        md = set(map(tuple, p.master_dofs[["node", "dof"]].to_numpy()))
        assert all((n, d) in md for n, d in zip(ab["pad_node"], ab["dof"]))
        assert set(p.nrotat) <= set(p.nodes.index[p.nodes["layer"] == "support_ground"])


def test_pad_master_counts(pad):
    side, p = pad
    m = p.master_dofs
    counts = m["dof"].value_counts().to_dict()
    # UZ: 107 back-face nodes + 52 friction-face nodes; UY: 52 + 19 ear nodes; UX: 19 ear nodes
    assert counts == {"UZ": 159, "UY": 71, "UX": 19}
    assert (~m["in_elements"]).sum() == 2      # orphan nodes 1115 and 1148 (EDELE 5, 8, 75, 78)


def test_stability_parameters():
    par = deck.stability_parameters()
    assert par["KC"] == 350e6 and par["KA"] == 1.2e6 and par["MU"] == 0.4
    assert (par["MODOPT_f_start"], par["MODOPT_f_end"]) == (2000.0, 11000.0)
    rc = load_table("model_real_constants")
    k = rc[rc["meaning"].str.startswith("MATRIX27 interface normal")]
    f = load_table("pad_nodal_forces")
    assert len(k) == 106
    np.testing.assert_allclose(k["value"].to_numpy(), 350e6 * f["force_n"].to_numpy() / 1734.9)


def test_bad_input_raises():
    with pytest.raises(ValueError, match="side"):
        deck.pad_deck("left")
    with pytest.raises(ValueError, match="side"):
        deck.nodal_forces("top")
    with pytest.raises(ValueError, match="side"):
        deck.interface_pairs("")
    with pytest.raises(ValueError, match="99999"):
        deck.disc_deck().xyz([20010, 99999])


def test_tables_have_provenance_and_units():
    for name in ("disc_nodes", "disc_elements", "pad_inboard_nodes", "pad_inboard_elements",
                 "pad_outboard_nodes", "pad_outboard_elements", "model_materials", "model_real_constants",
                 "model_springs", "model_constraints", "model_nrotat", "model_master_dofs",
                 "pad_nodal_forces", "interface_pairs", "stability_deck_parameters"):
        t = load_table(name)
        assert "provenance" in t.columns and t["provenance"].notna().all(), name


@pytest.mark.skipif(not THESIS.is_file(), reason="SQUEAL_THESIS_TEXT (the thesis OCR text) not set")
def test_transcription_is_reproducible(tmp_path):
    sys.path.insert(0, str(REPO / "tools"))
    try:
        import transcribe_decks
    finally:
        sys.path.pop(0)
    transcribe_decks.main(THESIS, tmp_path)
    for f in sorted(tmp_path.glob("*.csv")):
        assert f.read_bytes() == (REPO / "data" / f.name).read_bytes(), f.name
