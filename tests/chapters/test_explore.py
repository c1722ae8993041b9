"""The live stability explorer, driven programmatically (as a reader moving its controls).

The eigenvalues drawn on its s-plane (read back from the figure's artists) must be those of
``coupled_model(...).complex_modes(..., method='projected')`` at the controls' values (the
same basis: equal to round-off) and within the package's stated projection tolerance of the
direct solve (0.1 1/s in sigma, :meth:`squeal.brake.model.BrakeModel.basis`).
"""

import io

import numpy as np
import pytest
from PIL import Image

import squeal
from squeal.chapters.ch8 import tables as ch8_tables
from squeal.chapters.explore import explore, lettering
from squeal.thesis import coupled_analysis as ca

BAND = ca.BAND_HZ


def _sorted(s):
    return s[np.lexsort((s.real, s.imag))]


@pytest.fixture(scope="module")
def ex():
    return explore(kc_mn=300.0, mu=0.4)


def _reference(kc, mu, method):
    """The model's eigenvalues in the explorer's solved band (its basis: 3 x 12 kHz), shown band."""
    s, _ = squeal.coupled_model(kc=kc, mu=mu).complex_modes(*ca.TRACK_BAND_HZ, method=method,
                                                             vectors=False)
    f = s.imag / (2 * np.pi)
    return _sorted(s[(f >= BAND[0]) & (f <= BAND[1])])


@pytest.mark.parametrize("kc_mn, mu", [(150.0, 0.4), (420.0, 0.4), (420.0, 0.55)])
def test_plotted_eigenvalues_are_the_models(ex, kc_mn, mu):
    ex.controls["kc"].value = kc_mn
    ex.controls["mu"].value = mu
    shown = ex.plotted_eigenvalues()
    proj = _reference(kc_mn * 1e6, mu, "projected")
    assert shown.size == proj.size
    np.testing.assert_allclose(shown, proj, rtol=1e-9, atol=1e-6)
    direct = _reference(kc_mn * 1e6, mu, "direct")
    assert direct.size == shown.size
    assert np.max(np.abs(shown.real - direct.real)) < 0.1
    assert np.max(np.abs(shown.imag - direct.imag) / direct.imag) < 1e-4


def test_letters_follow_the_one_labelling_rule(ex):
    """At K_c = 150 MN/m on the thesis model the s-plane names A and B (Ch 7), nowhere else."""
    ex.controls["mu"].value = 0.4
    ex.controls["kc"].value = 150.0
    labels = {text for text, _ in ex.controls["mode"].options if "(" in text}
    assert any(t.endswith("(A)") for t in labels) and any(t.endswith("(B)") for t in labels)
    ex.controls["mu"].value = 0.45                  # not the thesis's mu: no letters
    assert ex.letters == {}


def test_mu_locus_carries_the_ch8_letters(ex):
    """Over mu at K_c = 300 MN/m the locus names the episodes the Ch 8 tables match to §8.3's A-C."""
    ex.controls["kc"].value = 300.0
    ex.controls["mu"].value = 0.45
    ex.controls["locus"].value = "mu"
    try:
        matched = {m: e for m, e in lettering.mu_matches().items() if e is not None}
        assert matched                                  # §8.3 has counterparts in our model
        # the same matching as the Ch 8 page's mu table
        ch8 = ch8_tables.matches({lettering.MU_CASE: lettering.mu_case_result()}, lettering.MU_CASE,
                                 ch8_tables.mu_references(), kc_span=0.6, use_onset=True)
        assert {m for m, e in ch8.items() if e is not None} == set(matched)
        assert ex.sweep.param == "mu" and sorted(ex.letters.values()) == sorted(matched)
        # each lettered episode of the live locus holds an unstable eigenvalue of its Ch 8 episode
        pts = lettering.mu_case_result().points
        ep = ca.unstable_episodes(ex.sweep)
        for k, m in ex.letters.items():
            mine = ca.episode_points(ex.sweep, ep[ep["episode"] == k].iloc[0])
            theirs = pts[pts["track"] == matched[m]["track"]]
            common = [(f, theirs.loc[np.isclose(theirs["param"], p), "f_hz"].to_numpy())
                      for p, f in zip(mine["param"], mine["f_hz"])]
            assert any(np.any(np.abs(g - f) <= 1e-6 * f) for f, g in common if g.size), m
        # drawn: the locus legend and the s-plane's mode list (mu = 0.45 is a locus grid point)
        drawn = {lab.split(":")[0] for lab in ex.locus_labels() if ":" in lab}
        assert drawn == set(matched)
        named = {t.rsplit("(", 1)[1].rstrip(")") for t, _ in ex.controls["mode"].options if t.endswith(")")}
        on_point = {m for k, m in ex.letters.items()
                    if np.any(np.isclose(ca.episode_points(ex.sweep, ep[ep["episode"] == k].iloc[0])["param"],
                                         0.45))}
        assert on_point and named == on_point
        ex.controls["kc"].value = 310.0                 # not the K_c of §8.3: no letters
        assert ex.sweep.param == "mu" and ex.letters == {}
    finally:
        ex.controls["locus"].value = "kc"
        ex.controls["kc"].value = 300.0


def _pixels(png):
    return np.asarray(Image.open(io.BytesIO(png)).convert("RGB"))


def test_blitted_figures_equal_a_fresh_drawing(ex):
    """After many changes the figures (moving artists over a stored background) are a fresh explorer's."""
    for kc_mn, mu in ((200.0, 0.4), (560.0, 0.3), (420.0, 0.55)):
        ex.controls["kc"].value = kc_mn
        ex.controls["mu"].value = mu
    fresh = explore(kc_mn=420.0, mu=0.55)
    fresh.controls["mode"].value = ex.controls["mode"].value   # the moved one kept its mode's frequency
    np.testing.assert_array_equal(_pixels(ex.figure.value), _pixels(fresh.figure.value))
    np.testing.assert_array_equal(_pixels(ex.mode_figure.value), _pixels(fresh.mode_figure.value))
    ex.controls["kc"].value = 430.0                     # and a move changes them
    assert not np.array_equal(_pixels(ex.figure.value), _pixels(fresh.figure.value))


def test_a_new_locus_follows_the_point_shown_first(ex):
    """Moving mu under a K_c locus: the new point is drawn at once, the recomputed locus after."""
    ex.controls["kc"].value = 300.0
    seen = []

    def record(change):
        seen.append((ex.plotted_eigenvalues(), ex.status.value, ex.sweep))

    ex.figure.observe(record, names="value")
    try:
        ex.controls["mu"].value = 0.37                  # a mu no locus was computed at
    finally:
        ex.figure.unobserve(record, names="value")
    assert len(seen) == 2
    (pts0, status0, sweep0), (pts1, _, sweep1) = seen
    assert "recomputing the root locus" in status0
    assert sweep1 is ex.sweep and sweep0 is not sweep1        # the old locus, then the new
    np.testing.assert_array_equal(pts0, pts1)                # the point was already current
    np.testing.assert_allclose(pts1, _reference(300e6, 0.37, "projected"), rtol=1e-9, atol=1e-6)
    t = ex.timings[-1]
    assert t["first_s"] < t["wall_s"] and "recomputing" not in ex.status.value
    n = len(seen)
    ex.controls["kc"].value = 320.0                     # moving along the locus: one drawing
    assert len(ex.timings) and ex.timings[-1]["first_s"] == ex.timings[-1]["wall_s"]
    assert len(seen) == n


def test_mode_selection_redraws_and_reports_shares(ex):
    before = ex.mode_figure.value
    opts = ex.controls["mode"].options
    ex.controls["mode"].value = opts[-1][1]
    assert ex.mode_figure.value != before
    assert "energy" in ex.mode_text.value


def test_structural_change_rebuilds(ex):
    n = len(ex.timings)
    ex.controls["ks"].value = 240.0
    assert ex.live.structure.ks == pytest.approx(240e6)
    assert len(ex.timings) == n + 1 and "error" not in ex.status.value
    ex.controls["ks"].value = 24.0


def test_unknown_control_is_refused():
    with pytest.raises(ValueError, match="unknown control"):
        explore(kc=300.0)
