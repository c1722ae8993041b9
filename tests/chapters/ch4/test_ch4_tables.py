"""Tests of the Chapter 4 replication (squeal.chapters.ch4.tables) and of the pad mode-label rule.

Statuses are not pinned here (``tests/test_verdicts.py`` checks that each follows from the
verdict rules; nbval pins the printed tables).
"""

import numpy as np
import pandas as pd
import pytest

from squeal.chapters.ch4 import tables as mt
from squeal.physics.analytic import annular_plate_frequencies
from squeal.thesis.components import disc_radii_m, pad_model, pad_model_backplate
from squeal.validation.published import published


@pytest.fixture(scope="module")
def tables():
    return {**mt.all_tables(), **mt.supporting_tables()}


def test_tables(tables):
    assert set(tables) == {"disc_fe", "disc_reduced", "angular", "convergence", "disc_experiment", "pad_fe",
                           "pad_fe_full", "pad_reduction", "pad_experiment", "sizes"}
    assert not set(mt.all_tables()) & set(mt.supporting_tables())


def test_pad_modes_of_another_type_are_stand_ins(tables):
    """A thesis pad mode paired with one of ours of another label has no counterpart (differs) and a stand-in."""
    pp = mt.pad_pairing()
    rows = {r.quantity: r for r in tables["pad_fe"].rows}
    for _, p in pp.iterrows():
        lab, ours = p["thesis_label"], p["guyan_label"]
        if ours is not None and mt.base_label(lab) == ours:
            assert rows[f"{lab} (ours {ours})"].counted
        else:
            assert rows[f"{lab} (no counterpart)"].status == "differs"
            if ours is not None:
                assert rows[f"{lab} (stand-in: ours {ours})"].stand_in


def test_published_rows_have_provenance():
    p = published(4)
    assert p.index.is_unique
    assert p["provenance"].str.len().min() > 5
    assert set(p["group"]) == {"disc_fe", "disc_exp", "disc_claim", "table41", "pad_fe", "pad_exp",
                               "pad_claim", "pad_input", "derived"}
    # the implied numbers of §4.6 / §4.3.1 follow from the quoted ones
    v = p["value"]
    assert v["derived_t2a_exp_ref"] == v["pad_t2a_full_hz"] + v["pad_t2a_full_diff_hz"]
    assert 100 * v["pad_t2a_full_diff_hz"] / v["derived_t2a_exp_ref"] == pytest.approx(6.27, abs=0.005)
    assert 100 * v["pad_t2a_reduced_diff_hz"] / v["derived_t2a_exp_ref"] == pytest.approx(5.91, abs=0.005)
    assert v["derived_full_8d"] == v["disc_exp_8d"] + v["full_8d_hz"]


# ----------------------------------------------------------------------------- pad label rule
# Labels of the primary pad (node 838 at 57 deg, data/pad_node_readings.csv), 1-14 kHz.
FULL_LABELS = ["B1", "B2", "T1", "B3", "IP", "TE", "IP", "TE", "B4", "T2"]
GUYAN_LABELS = ["B1", "B2", "T1", "B3", "IP", "TE", "TE", "IP", "B4", "T2"]


def test_pad_labels_of_the_thesis_pad():
    assert mt.pad_modes("full")["label"].tolist() == FULL_LABELS
    assert mt.pad_modes("guyan")["label"].tolist() == GUYAN_LABELS
    # the outboard pad is the mirror image: same labels
    assert pad_model("outboard").mode_labels() == FULL_LABELS


def test_pad_label_features_are_consistent():
    f = mt.pad_modes("full")
    bend = f["label"].str.match(r"B\d")
    assert np.all(f.loc[bend, "even"] >= 0.5)
    assert np.all(f.loc[f["label"].str.match(r"T\d"), "even"] < 0.5)
    assert np.all(f.loc[f["label"] == "IP", "transverse"] < 0.5)
    assert np.all(f.loc[f["label"].isin(["TE", "BE"]), "face_ear_ratio"] < 0.2)
    # B<k> has k + 1 nodal lines across the pad
    k = f.loc[bend, "label"].str[1:].astype(int)
    assert np.array_equal(k + 1, f.loc[bend, "pad_lines"])


def _field(p, w, ux=None):
    """Free-set vector with transverse displacement w (and in-plane ux) per node."""
    x = np.zeros(p.n_dof)
    ids = p.mesh.node_ids
    x[p.system.index(ids, "uz")] = w
    if ux is not None:
        x[p.system.index(ids, "ux")] = ux
    return x


@pytest.fixture(scope="module")
def pad():
    return pad_model()


def test_label_rule_on_constructed_shapes(pad):
    s, rho, ear = pad.pad_coordinates()
    r, th, _ = pad.mesh.cylindrical()
    sc = np.clip(s, -1.0, 1.0)                    # ears follow the face ends (no ear growth)
    shapes = {
        "B1": s ** 2 - 0.3,                       # two nodal lines, ears up with the ends
        "B2": np.sin(0.9 * np.pi * s),            # three nodal lines (s = 0 and in the ears)
        "B3": np.cos(1.5 * np.pi * s),            # nodal lines at s = +-1/3 and +-1 (ears)
        "T1": s * rho,                            # one transverse + the longitudinal nodal line
        "T2": (sc ** 2 - 0.3) * rho,              # two transverse + the longitudinal
    }
    X = np.column_stack([_field(pad, w) for w in shapes.values()])
    assert pad.shape_features(X)["label"].tolist() == list(shapes)
    # in-plane motion dominates -> IP
    ip = _field(pad, 0.1 * (s ** 2 - 0.3), ux=np.ones_like(s))
    assert pad.shape_features(ip)["label"].tolist() == ["IP"]
    # ears only: twisted (w varies across the ear) and bent (w grows along the pad)
    rr = r - r[ear].mean()
    twisted = np.where(ear, rr / rr[ear].std(), 0.0)
    bent = np.where(ear, np.abs(s) - 1.0, 0.0)
    out = pad.shape_features(np.column_stack([_field(pad, twisted), _field(pad, bent)]))
    assert out["label"].tolist() == ["TE", "BE"]


def test_label_rule_thresholds_are_live(pad):
    # raising the ear-ratio threshold turns more modes into ear modes (the rule reads it)
    m = pad.modes(1000, 14000)
    base = pad.shape_features(m.shapes)["label"]
    loose = pad.shape_features(m.shapes, rule={"ear_ratio": 0.3})["label"]
    assert (loose.isin(["TE", "BE"])).sum() > (base.isin(["TE", "BE"])).sum()


def test_pair_modes_rule():
    th = ["B1", "B2", "T1", "B3", "T2", "T2b", "TE", "B4", "T3"]
    ours = ["B1", "B2", "T1", "B3", "IP", "TE", "TE", "B4", "IP", "T2"]
    pairs = mt.pair_modes(th, ours)
    assert pairs == [(0, 0), (1, 1), (2, 2), (3, 3), (4, 4), (5, 5), (6, 6), (7, 7), (8, 8)]
    # a unique label pairs across the order; leftovers pair in order
    assert mt.pair_modes(["A", "B", "C"], ["X", "C", "A", "Y"]) == [(0, 2), (1, 0), (2, 1)]


def test_guyan_is_an_upper_bound_for_the_pad(pad):
    full = pad.natural_frequencies(1000, 14000)
    red = np.sort(pad.guyan_modes(pad.master_dofs(), 1000, 16000).freq_hz)[:full.size]
    assert np.all(red >= full * (1 - 1e-9))


# ----------------------------------------------------------------------------- pad variants
def test_backplate_variant(pad):
    same = pad_model_backplate(0.00475)
    np.testing.assert_allclose(same.natural_frequencies(1000, 14000), pad.natural_frequencies(1000, 14000),
                               rtol=1e-9)
    thick = pad_model_backplate(0.005)
    # only the backplate grows: mass rises by rho_steel x (backplate volume) x 0.25 / 4.75
    dm = thick.assembly.mass((0, 0, 1)) - pad.assembly.mass((0, 0, 1))
    z = pad.mesh.coords[:, 2]
    assert dm > 0
    assert np.isclose(thick.mesh.coords[:, 2].max() - z.max(), 0.00025)
    with pytest.raises(ValueError, match="backplate_m"):
        pad_model_backplate(0.5)
    with pytest.raises(ValueError, match="side"):
        pad_model_backplate(0.005, side="middle")


def test_pad_variants_frame():
    v = mt.pad_variants()
    deck = v.iloc[0]
    assert deck["B1"] == pytest.approx(mt.pad_modes("full").iloc[0]["freq_hz"])
    # a lighter friction material raises every paired frequency
    assert np.all(v.loc["text friction density 2250 kg/m3", ["B1", "B2", "T1", "B3", "B4"]]
                  > deck[["B1", "B2", "T1", "B3", "B4"]])
    # softening the 4 'peg' elements lowers every mode
    peg = v.loc["peg elements 315-318 as friction material"]
    assert np.all(peg[["B1", "B2", "T1", "B3", "T2b", "TE", "B4"]] < deck[["B1", "B2", "T1", "B3", "T2b", "TE", "B4"]])


def test_master_variants():
    mv = mt.pad_master_variants()
    assert mv.loc["deck", "n_dof"] == 247
    assert mv.loc["UZ only", "mode 1"] == ""             # K_ss singular: no reduced model
    assert mv.loc["full", "mode 5"].startswith("IP")


# ----------------------------------------------------------------------------- disc studies
def test_angular_study_converges_from_above():
    a = mt.angular_study()
    assert list(a.index) == list(mt.ANGLES_DEG)
    cols = [f"{n}D" for n in mt.ORDERS]
    assert np.all(np.diff(a[cols].to_numpy(), axis=0) < 0)   # finer angle -> lower frequency
    assert list(a["n_segments"]) == [18, 24, 30, 36, 45, 60]


def test_convergence_is_second_order_and_extrapolated():
    c = mt.convergence_study()
    cols = [f"{n}D" for n in mt.ORDERS]
    f = c.loc[list(mt.REFINEMENTS), cols].to_numpy()
    ext = c.loc["extrapolated", cols].to_numpy(float)
    e = f - ext
    rate = np.log2(e[-2] / e[-1]) / np.log2(mt.REFINEMENTS[-1] / mt.REFINEMENTS[-2])
    assert np.all((rate > 1.7) & (rate < 2.6))
    assert np.all(e > 0)


def test_refined_radii_keep_the_thickness_step():
    r = mt.refined_radii(3)
    assert r.size == 16 and np.any(np.isclose(r, disc_radii_m()[1]))
    with pytest.raises(ValueError, match="q"):
        mt.refined_radii(0)


def test_kirchhoff_plate_is_matched_by_the_fine_mesh():
    k = mt.kirchhoff_reference()
    assert np.all(k["err_fine_pct"].abs() < 0.5)
    assert np.all(k["err_6deg_pct"] > k["err_fine_pct"])
    assert np.all(k["rotary_inertia_pct"] < 0)
    # the analytical solution itself: clamped inner edge is stiffer than pinned
    a, b = disc_radii_m()[0], disc_radii_m()[-1]
    fp = annular_plate_frequencies(a, b, 0.0102, 120e9, 0.3, 7520, 2, inner="pinned")[0]
    fc = annular_plate_frequencies(a, b, 0.0102, 120e9, 0.3, 7520, 2, inner="clamped")[0]
    assert fc > fp == pytest.approx(k.loc["2D", "kirchhoff_hz"])


def test_disc_variants_scale_as_physics_says():
    v = mt.disc_variants()
    cols = [f"{n}D" for n in mt.ORDERS]
    deck = v.iloc[0][cols].to_numpy(float)
    dens = v.loc["rho 7250 kg/m3 (text §8.7)", cols].to_numpy(float)
    np.testing.assert_allclose(dens / deck, np.sqrt(7520 / 7250), rtol=1e-7)
    assert np.all(v.loc["clamped inner edge", cols].to_numpy(float) > deck)
    assert np.all(v.loc["no rotary inertia in the shell mass", cols].to_numpy(float) > deck)


def test_disc_guyan_upper_bound_and_masters():
    g = mt.disc_guyan()
    assert g.attrs["n_masters"] == 300
    assert np.all(g["guyan_hz"] >= g["full_hz"] * (1 - 1e-9))
    assert np.all(g["shift_pct"] < 0.05)


def test_problem_sizes():
    s = mt.problem_sizes()
    assert s.loc["disc, simplified (shells)", "total_dof"] == 2160
    assert s.loc["disc, simplified (shells)", "free_dof"] == 1980
    assert s.loc["pad (bricks)", "free_dof"] == 789


def test_bad_kind():
    with pytest.raises(ValueError, match="kind"):
        mt.pad_modes("reduced")


def test_frames_are_deterministic():
    a = mt.disc_frequency_frame().round(3)
    b = mt.disc_frequency_frame().round(3)
    pd.testing.assert_frame_equal(a, b)
