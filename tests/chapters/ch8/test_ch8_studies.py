"""Tests of squeal.chapters.ch8.studies: slotted-disc doublets, the rotation re-pairing, exact onsets, the executor path."""

from concurrent.futures import ProcessPoolExecutor, ThreadPoolExecutor

import numpy as np
import pandas as pd
import pytest

from squeal.chapters.ch8 import studies as pm
from squeal.solve.cea import complex_modes
from squeal.thesis import coupled as cp
from squeal.thesis.components import disc_thickness_m
from squeal.thesis.coupled import coupled_model
from squeal.thesis.matching import assign_episodes
from squeal.thesis.slotted import slotted_disc_mesh

ORDERS = range(2, 9)


# ----------------------------------------------------------------------------- slotted disc
def test_plain_disc_has_exact_doublets():
    d = pm.doublets(pm.slotted_disc_model(0))
    assert d["order"].tolist() == list(ORDERS)
    assert np.all(d["rel_split"] < 1e-9)          # cyclic mesh: degenerate to round-off


@pytest.mark.parametrize("slots", [4, 5, 6, 10, 12])
def test_slots_split_exactly_the_orders_with_2k_multiple_of_n(slots):
    d = pm.doublets(pm.slotted_disc_model(slots)).set_index("order")
    for k in ORDERS:
        rel = d.loc[k, "rel_split"]
        if pm.splits_expected(slots, k):
            assert rel > 2e-3, (slots, k, rel)    # a real split (the smallest, 4 slots 4D: 1.2 %)
        else:
            assert rel < 1e-8, (slots, k, rel)    # symmetry keeps the pair degenerate


def test_splits_expected_rule():
    assert [k for k in ORDERS if pm.splits_expected(4, k)] == [2, 4, 6, 8]
    assert [k for k in ORDERS if pm.splits_expected(5, k)] == [5]
    assert [k for k in ORDERS if pm.splits_expected(6, k)] == [3, 6]
    assert [k for k in ORDERS if pm.splits_expected(12, k)] == [6]
    assert not any(pm.splits_expected(0, k) for k in ORDERS)


def test_six_slot_doublet_members_put_antinodes_and_nodes_on_the_slots():
    disc = pm.slotted_disc_model(6)
    d = pm.doublets(disc).set_index("order")
    lower = pm.antinode_offset_deg(disc, d.loc[6, "f1_hz"], 6)
    upper = pm.antinode_offset_deg(disc, d.loc[6, "f2_hz"], 6)
    assert lower < 0.5 and upper > 14.5          # 15 deg = a node over the slot
    assert d.loc[6, "f1_hz"] < pm.doublets(pm.slotted_disc_model(0)).set_index("order").loc[6, "f1_hz"]


def test_slotted_disc_is_the_coupled_models_disc():
    for n in (4, 6, 12):
        a = pm.slotted_disc_model(n).mesh.blocks[0].props["thickness"]
        b = pm.slotted_disc_model(n, slot_r_min_m=0.0785).mesh.blocks[0].props["thickness"]
        c = coupled_model(slots=n).mesh.blocks[0].props["thickness"]
        np.testing.assert_array_equal(a, b)
        np.testing.assert_array_equal(a, c)
        assert np.sum(a < np.tile(disc_thickness_m(), 60) - 1e-9) == n * 4   # four rubbing rings per slot
    v = pm.slotted_disc_model(6, slot_r_min_m=0.0895).mesh.blocks[0].props["thickness"]
    assert np.sum(v < np.tile(disc_thickness_m(), 60) - 1e-9) == 6 * 3


def test_slotted_disc_rejects_bad_input():
    with pytest.raises(ValueError, match="slots"):
        pm.slotted_disc_model(7)
    with pytest.raises(ValueError, match="slot_r_min_m"):
        pm.slotted_disc_model(6, slot_r_min_m=0.2)
    with pytest.raises(ValueError, match="slot_depth_m"):
        pm.slotted_disc_model(6, slot_depth_m=0.02, slot_r_min_m=0.09)


# ----------------------------------------------------------------------------- rotation re-pairing
def _eigs(model, kc=300e6):
    s, _ = model.complex_modes(2000, 11000, method="projected", kc=kc, vectors=False)
    return np.sort_complex(s)


def test_rotation_by_60_deg_reproduces_0_deg_for_six_slots():
    a = coupled_model(slots=6)
    b = coupled_model(slots=6, slot_rotation_deg=60.0)
    assert not np.array_equal(a.pairs["disc_node"], b.pairs["disc_node"])    # re-paired ...
    np.testing.assert_allclose(_eigs(a), _eigs(b), rtol=1e-9, atol=1e-6)     # ... same system
    c = coupled_model(slots=6, slot_rotation_deg=18.0)
    assert np.abs(_eigs(a) - _eigs(c)).max() > 1.0                           # an angle that matters


def test_rotating_a_plain_disc_changes_nothing():
    np.testing.assert_allclose(_eigs(coupled_model()), _eigs(coupled_model(slot_rotation_deg=18.0)),
                               rtol=1e-9, atol=1e-6)


def _pair_offsets(m):
    xy = m.mesh.coords[:, :2]
    return (xy[m.mesh.index_of(m.pairs["disc_node"].to_numpy())]
            - xy[m.mesh.index_of(m.pairs["pad_node"].to_numpy())])


def test_rotation_pairs_each_pad_node_with_the_disc_node_now_under_it():
    """After rotating the disc mesh each pad node's partner sits where the unrotated partner sat."""
    ref = _pair_offsets(coupled_model(slots=6))
    for rot in (6.0, 30.0, 54.0):
        m = coupled_model(slots=6, slot_rotation_deg=rot)
        np.testing.assert_allclose(_pair_offsets(m), ref, atol=1e-12, err_msg=str(rot))
        k = int(rot // 6)   # the partner is the disc node k rows (6 deg each) behind
        d0 = coupled_model(slots=6).pairs["disc_node"].to_numpy()
        row0, rest = divmod(d0 - 20010, 100)
        np.testing.assert_array_equal(m.pairs["disc_node"], 20010 + 100 * ((row0 - k) % 60) + rest)


def test_rotation_equals_an_independently_built_shifted_slot_pattern():
    """Rotating the disc by +6 deg = slots one sector further on, pads and pairing unchanged."""
    rotated = _eigs(coupled_model(slots=6, slot_rotation_deg=6.0))
    o = cp.CoupledOptions(slots=6)
    m, refinement = slotted_disc_mesh(0)                       # the plain disc, slotted here
    blk = m.blocks[0]
    n_ring = disc_thickness_m().size
    seg, ring = np.arange(blk.n_el) // n_ring, np.arange(blk.n_el) % n_ring
    blk.props["thickness"][(seg % 10 == 1) & (ring >= 1)] -= o.slot_depth_m
    built = _eigs(cp.CoupledModel(o, structure=cp.build_structure(o, disc=(m, refinement))))
    np.testing.assert_allclose(built, rotated, rtol=1e-9, atol=1e-6)


# ----------------------------------------------------------------------------- onsets
def _first_onset_bracket(m, grid=np.round(np.arange(0.0, 0.7001, 0.05), 3)):
    """(mu below, mu at, frequency) of the first unstable point of a coarse mu sweep."""
    fam = m.reduced_family("mu", fmax_hz=12000.0)
    for lo, hi in zip(grid[:-1], grid[1:]):
        s, _ = complex_modes(*fam(hi), None, 2000, 11000, vectors=False)
        u = s[s.real > 1e-6 * np.abs(s)]
        if u.size:
            return lo, hi, float(u[np.argmax(u.real)].imag / (2 * np.pi))
    raise AssertionError("no instability up to mu = 0.7")


def test_critical_value_is_the_coalescence_point():
    m = coupled_model(kc=300e6)
    lo, hi, f0 = _first_onset_bracket(m)
    win = (0.985 * f0, 1.015 * f0)
    p, f = pm.critical_value(m, "mu", lo, hi, win, xtol=1e-5)
    assert lo < p < hi and win[0] < f < win[1]
    fam = m.reduced_family("mu", fmax_hz=12000.0)

    def smax(mu):
        s, _ = complex_modes(*fam(mu), None, *win, vectors=False)
        return s.real.max()
    assert smax(p - 1e-4) < 1e-6 * 2 * np.pi * f     # still on the imaginary axis
    assert smax(p + 1e-4) > 1.0                      # sqrt growth: well above the threshold
    assert np.isnan(pm.critical_value(m, "mu", 0.0, lo, win)[0])   # no sign change below


def test_critical_value_rejects_bad_input():
    m = coupled_model()
    with pytest.raises(ValueError, match="param"):
        pm.critical_value(m, "ks", 0, 1, (1, 2))
    with pytest.raises(ValueError, match="lo < hi"):
        pm.critical_value(m, "mu", 0.3, 0.2, (1, 2))
    with pytest.raises(ValueError, match="f_window_hz"):
        pm.critical_value(m, "mu", 0.2, 0.3, (5, 2))


# ----------------------------------------------------------------------------- cases and executors
def _small_cases():
    kc = (250e6, 300e6, 350e6)
    return [pm.Case.make("a", values=kc),
            pm.Case.make("b", values=kc, distribution="uniform"),
            pm.Case.make("m", param="mu", values=(0.3, 0.35, 0.4, 0.45), kc=300e6, onsets=True)]


def _same(r1, r2):
    assert list(r1) == list(r2)
    for k in r1:
        a, b = r1[k], r2[k]
        assert a.case == b.case
        np.testing.assert_allclose(np.sort(a.table["sigma"]), np.sort(b.table["sigma"]), atol=1e-5)
        np.testing.assert_allclose(np.sort(a.table["f_hz"]), np.sort(b.table["f_hz"]), rtol=1e-9)
        cols = ["p_first", "p_last", "n_points", "max_sigma"]
        np.testing.assert_allclose(a.episodes[cols].to_numpy(float), b.episodes[cols].to_numpy(float),
                                   rtol=1e-6, atol=1e-5)
        assert len(a.points) == len(b.points)


@pytest.fixture(scope="module")
def serial():
    return pm.run_cases(_small_cases())


def test_run_case_result(serial):
    r = serial["m"]
    assert r.case.param == "mu" and len(r.values) == 4
    assert {"p_onset", "f_onset_hz", "track", "significant", "disc_mode_order"} <= set(r.episodes)
    # every episode starting inside the grid has its exact onset bracketed by the grid
    inner = r.episodes[r.episodes["p_first"] > r.values[0]]
    assert len(inner) >= 1
    for _, e in inner.iterrows():
        k = int(np.flatnonzero(np.isclose(r.values, e["p_first"]))[0])
        assert r.values[k - 1] < e["p_onset"] <= e["p_first"]
    assert set(r.points["track"]) == set(r.episodes["track"])
    assert r.max_sigma_ansys() == pytest.approx(r.points["sigma_ansys"].max())
    b = serial["a"]
    np.testing.assert_allclose(b.points["e_disc"] + b.points["e_inboard"] + b.points["e_outboard"], 1.0,
                               rtol=1e-9)


def test_process_pool_gives_the_serial_result(serial):
    with ProcessPoolExecutor(max_workers=2) as ex:
        _same(serial, pm.run_cases(_small_cases(), executor=ex))


def test_thread_pool_gives_the_serial_result(serial, capsys):
    with ThreadPoolExecutor(max_workers=2) as ex:
        out = pm.run_cases(_small_cases(), executor=ex, progress=True)
    _same(serial, out)
    assert "cases: 3/3" in capsys.readouterr().err


def test_dask_distributed_gives_the_serial_result(serial):
    distributed = pytest.importorskip("dask.distributed")
    with distributed.Client(processes=False, n_workers=2, threads_per_worker=1,
                            dashboard_address=None) as client:
        _same(serial, pm.run_cases(_small_cases(), executor=client.get_executor()))


def test_run_cases_reports_failures_and_duplicates():
    with pytest.raises(ValueError, match="unique"):
        pm.run_cases([pm.Case.make("x"), pm.Case.make("x")])

    class Broken:
        def submit(self, fn, arg):
            from concurrent.futures import Future
            f = Future()
            f.set_exception(RuntimeError("worker died"))
            return f
    with pytest.raises(RuntimeError, match="case 'x' failed"):
        pm.run_cases([pm.Case.make("x")], executor=Broken())


def test_case_make_validates():
    with pytest.raises(ValueError, match="unknown"):
        pm.Case.make("x", wheels=4)
    with pytest.raises(ValueError, match="param"):
        pm.Case.make("x", param="ks")
    with pytest.raises(ValueError, match="slot_rotation_deg"):
        pm.Case.make("x", slots=6, slot_rotation_deg=5.0)
    with pytest.raises(ValueError, match="unknown studies"):
        pm.study_cases(["gravity"])
    names = [c.name for c in pm.study_cases()]
    assert len(names) == len(set(names)) == 23
    assert [c.name for c in pm.study_cases(["rotation"])][-1] == "rot_60"


def test_abutment_per_node():
    assert pm.abutment_per_node(2.4) == pytest.approx(1.2e6)
    assert pm.abutment_per_node(0.0024) == pytest.approx(1.2e3)
    with pytest.raises(ValueError):
        pm.abutment_per_node(-1)


# ----------------------------------------------------------------------------- helpers
def test_cyclic_peak_deg():
    a = np.arange(0, 60, 6.0)
    assert pm.cyclic_peak_deg(a, 1 + np.cos(2 * np.pi * (a - 18) / 30)) == pytest.approx(18.0)
    assert pm.cyclic_peak_deg(a, np.cos(2 * np.pi * (a + 3) / 30)) == pytest.approx(27.0)
    assert np.isnan(pm.cyclic_peak_deg(a, np.ones_like(a)))
    with pytest.raises(ValueError):
        pm.cyclic_peak_deg([0, 6], [1, 2])


def test_assign_is_one_to_one_and_gated():
    ep = pd.DataFrame(dict(f_first_hz=[6000, 8100, 10300.0], f_last_hz=[6200, 8500, 10400.0],
                           p_first=[300e6, 200e6, 400e6], p_last=[350e6, 600e6, 450e6],
                           significant=[True, True, False]), index=[5, 6, 7])
    m = assign_episodes(ep, {"D": dict(f=6241, p=375e6), "C": dict(f=8027, p=250e6),
                       "F": dict(f=10272, p=None), "X": dict(f=3000, p=None)})
    assert m == {"D": 5, "C": 6, "F": None, "X": None}        # F: only an insignificant episode
    assert assign_episodes(ep, {"F": dict(f=10272, p=None)}, significant_only=False) == {"F": 7}


def test_rotation_summary_labels_by_doublet():
    res = pm.run_cases([pm.Case.make("rot_0", values=(275e6, 300e6, 325e6), slots=6)])
    rs = pm.rotation_summary(res)
    assert rs["angle_deg"].tolist() == [0.0]
    # at 0 deg the upper 6D member is unstable (significant), the lower one stable
    assert rs.loc[0, "N"] >= pm.SIGNIFICANT_SIGMA_ANSYS and rs.loc[0, "M"] == 0.0
    assert rs.loc[0, "N_kc"] in (275.0, 300.0, 325.0)
