"""Chapter 5 comparison tables (squeal.chapters.ch5.tables) and the statistics behind them.

Statuses are not pinned here (``tests/test_verdicts.py`` checks that each follows from the
verdict rules; nbval pins the printed tables).  The statistics are checked on cases with
known answers (statics, hand-computable distributions).
"""

import numpy as np
import pandas as pd
import pytest

from squeal.chapters.ch5 import tables as T
from squeal.io import deck
from squeal.thesis import pad_contact as _pad_contact
from squeal.validation.published import published


@pytest.fixture(scope="module")
def tables():
    return T.all_tables()


def test_tables_and_kinds(tables):
    assert set(tables) == {"friction", "nodewise", "pressure", "abutment", "modulus"}
    kinds = {r.kind for t in tables.values() for r in t.rows}
    # every contact-node count is compared as a count: off by one or more differs
    counts = [r for t in tables.values() for r in t.rows if r.unit == "nodes"]
    assert counts and all(r.kind == "count" for r in counts)
    assert {"contact_force", "contact_std", "claim", "count"} <= kinds


def test_tables_print_deterministically(tables):
    text = str(tables["abutment"])
    assert text == str(T.abutment_table())  # cached solves, same rounding
    assert "Table 5.1 std, both" in text and "33.902" in text


def test_published_numbers_are_the_thesis_values():
    p = published(5)["value"]
    assert p["t51_max_both"] == 109.5 and p["t51_std_both"] == 33.902
    assert p["max_inboard_mu0"] == 114.9 and p["n_outboard_mu0"] == 50 and p["n_outboard_mu04"] == 38
    # the counts read off the Appendix II forces are what the data say
    assert p["n_inboard_mu04"] == int((deck.nodal_forces("inboard") > 0).sum())
    assert p["n_outboard_mu04"] == int((deck.nodal_forces("outboard") > 0).sum())
    assert p["max_outboard_mu04"] == deck.nodal_forces("outboard").max()
    assert p["sum_inboard_deck"] == pytest.approx(deck.nodal_forces("inboard").sum(), abs=0.005)


def test_force_distribution_for_ch7():
    f = _pad_contact.ch5_force_distribution("inboard")
    assert f.name == "force_n" and f.index.name == "node"
    np.testing.assert_array_equal(f.index, deck.nodal_forces("inboard").index)
    assert f.sum() == pytest.approx(1734.9, rel=1e-9) and f.min() >= 0
    f[:] = -1.0  # a copy: the cached solution is untouched
    assert _pad_contact.ch5_force_distribution("inboard").min() >= 0
    g = _pad_contact.ch5_force_distribution("outboard", mu=0.0, pressure_bar=5.0)
    np.testing.assert_array_equal(g.index, deck.nodal_forces("outboard").index)
    assert g.sum() == pytest.approx(1734.9 / 2, rel=1e-9)


def test_std_is_population_std():
    s = pd.Series([0.0, 2.0, 4.0], index=pd.Index([4012, 4014, 4016], name="node"))
    assert T.force_std(s) == pytest.approx(np.sqrt(8 / 3))
    d = T.std_definitions().set_index("definition")["std_n"]
    assert d.iloc[0] == pytest.approx(34.02836, abs=1e-4)  # population, used
    assert d.iloc[1] == pytest.approx(34.35400, abs=1e-4)  # sample
    # the population definition is the closest to Table 5.1's 33.902 N
    assert np.argmin(np.abs(d.to_numpy() - 33.902)) == 0


def test_mirror_asymmetry():
    f = pd.Series(0.0, index=deck.nodal_forces("inboard").index)
    f[4428] = 10.0  # on the centre line: its own mirror
    assert T.mirror_asymmetry(f) == (0.0, 4012)
    f[4124] = 4.0  # (89.5 mm, 12 deg); mirror 4724 (48 deg) carries nothing
    a, node = T.mirror_asymmetry(f)
    assert a == pytest.approx(0.4) and node in (4124, 4724)
    f[4724] = 4.0
    assert T.mirror_asymmetry(f)[0] == 0.0
    f[4016] = 7.0  # corner node (107.5 mm, 3 deg): its mirror is 4838 at 57 deg (deck node 838 read as 57 deg)
    a, node = T.mirror_asymmetry(f)
    assert a == pytest.approx(0.7) and node in (4016, 4838)


def test_centre_of_force_of_a_single_node():
    f = pd.Series(0.0, index=deck.nodal_forces("inboard").index)
    f[4428] = 5.0
    r, th = T.centre_of_force(f)
    assert r == pytest.approx(0.1075) and th == pytest.approx(30.0)


@pytest.mark.parametrize("side", ["inboard", "outboard"])
def test_shift_is_set_by_statics(side):
    """Our exact solution satisfies P (c_N - c_L) = -h F_t with h the pad thickness."""
    m = T.implied_moment_arm(T.solve(side, 0.4), 0.4)
    assert m["h_m"] == pytest.approx(0.01725, rel=1e-9)
    assert m["perpendicular_m"] < 1e-9
    assert m["inferred_load_centre_r_m"] == pytest.approx(m["load_centre_r_m"], rel=1e-9)


def test_thesis_forces_imply_a_longer_moment_arm():
    for side in deck.SIDES:
        m = T.implied_moment_arm(T.thesis_forces(side), 0.4, side)
        assert 0.018 < m["h_m"] < 0.021  # more than the 17.25 mm pad: see the friction table


def test_specific_reaction_force_of_uniform_forces():
    f = pd.Series(10.0, index=deck.nodal_forces("inboard").index)
    q = T.specific_reaction_force(f)
    arc = T.outer_arc_nodes("inboard")
    assert len(q) == len(arc) - 1
    np.testing.assert_allclose(q["specific_n_per_m"] * q["distance_m"], 10.0)
    assert np.all(np.diff(q["theta_mid_deg"]) > 0) and np.all(np.diff(q["s_mid_m"]) > 0)
    c = T.face_coordinates("inboard").loc[arc]
    assert (c["r_m"] >= 0.116 - 1e-12).all() and np.all(np.diff(c["theta_deg"]) > 0)
    assert {4018, 4430, 4840} <= set(arc)


def test_summary_of_the_thesis_forces():
    s = T.summary(T.thesis_forces("inboard"), "inboard")
    assert s["n_contact"] == 39 and s["max_n"] == 109.5
    assert s["sum_n"] == pytest.approx(1727.028)
    assert s["trailing_in_contact"] == 0 and s["trailing_n"] == 0
    assert s["leading_n"] == pytest.approx(11.96 + 10.46 + 3.855)  # nodes 4014, 4016, 4018 (theta < 6)


def test_trailing_lift_is_the_gap_of_the_trailing_nodes():
    r = T.solve("inboard", 0.4)
    g = T.trailing_edge_gaps(r)
    assert (g[r.in_contact] < 1e-15).all() and (g[~r.in_contact] > 1e-9).all()
    s = T.summary(r)
    trailing = T.face_coordinates("inboard")["theta_deg"] > 54
    assert trailing.sum() == 4
    assert s["trailing_lift_m"] == pytest.approx(g[trailing].min())


def test_column_stiffness():
    # E A0 / (n t): 8 GPa x 3212 mm^2 / (53 x 12.5 mm)
    assert T.column_stiffness() == pytest.approx(8e9 * 3212e-6 / (53 * 12.5e-3), rel=1e-9)


def test_plots_run():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from squeal.chapters.ch5 import plots as pc

    r = T.solve("inboard", 0.4)
    fig = plt.figure()
    pc.force_bars(r, zmax=120, ax=fig.add_subplot(2, 3, 1, projection="3d"))
    pc.force_map(T.thesis_forces("inboard"), ax=fig.add_subplot(2, 3, 2))
    pc.scatter_vs_thesis(r, T.thesis_forces("inboard"), ax=fig.add_subplot(2, 3, 3))
    pc.displaced_shape(r, scale=400, r_min_mm=104, ax=fig.add_subplot(2, 3, 4))
    pc.gap_profile(r, ax=fig.add_subplot(2, 3, 5))
    ax = pc.specific_force_curves({1.0: T.solve("inboard", 0.4, 1.0), 10.0: r}, ax=fig.add_subplot(2, 3, 6))
    assert len(ax.lines) == 2
    plt.close(fig)
    own = pc.model_plan("inboard")            # no ax: the function makes its own figure
    assert own.figure is not fig
    plt.close(own.figure)


def test_force_tiles_draw_one_tile_per_loaded_node_and_a_cross_per_free_one():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from squeal.chapters.ch5 import plots as pc

    r = T.solve("inboard", 0.4)
    f = r.normal_forces
    ax = pc.force_tiles(r, vmax=125.0)
    tiles, crosses = ax.collections[0], ax.collections[1]
    assert len(tiles.get_offsets()) == int((f > 0).sum()) and len(crosses.get_offsets()) == int((f <= 0).sum())
    assert tiles.get_clim() == (0.0, 125.0)
    np.testing.assert_allclose(np.sort(tiles.get_array()), np.sort(f[f > 0].to_numpy()))
    with pytest.raises(ValueError, match="size"):
        pc.force_tiles(r, size=0.0)
    plt.close("all")
