"""The verdict logic of the mesh-convergence study on synthetic data (it must be able to fail)."""

import numpy as np
import pandas as pd
import pytest

from squeal.chapters.beyond import convergence as cv
from squeal.chapters.beyond.convergence import mesh_dependence, observed_rate, summarise, verdict


@pytest.mark.parametrize("f, re, order, want", [
    ([8000, 8100, 8120], [50, 47, 46], None, "converged"),          # 0.25 %, 2 %
    ([8000, 8100, 8200], [50, 47, 46], None, "drifting"),           # 1.2 % in f
    ([8000, 8100, 8120], [50, 40, 30], None, "drifting"),           # 33 % in the real part
    ([8000, 8100, np.nan], [50, 47, np.nan], None, "artefact"),     # vanishes at the finest
    ([np.nan, 8100, 8120], [np.nan, 47, 46], None, "converged"),    # missed by the coarse mesh
    ([np.nan, np.nan, 8120], [np.nan, np.nan, 46], None, "drifting"),  # only on the finest
    ([8000, np.nan, 8120], [50, np.nan, 46], None, "artefact"),     # vanishes in between
    ([8000, 8100, 8120], [50, 47, 46], [7, 7, 6], "artefact"),      # changes order
    ([8000, 8100, 8120], [50, 47, 46], [7, 7, 7], "converged"),
    ([8000, 8079, 8000], [10, 11, 10], None, "converged"),          # exactly at the limits
])
def test_verdict(f, re, order, want):
    assert verdict(f, re, order) == want


def test_verdict_limits_are_the_issue_13_ones():
    assert verdict([1000, 1010.2], [10, 10]) == "drifting"          # 1.01 %
    assert verdict([1000, 1009.9], [10, 11.2]) == "drifting"        # 10.7 % of 11.2
    assert verdict([1000, 1009.9], [10, 11.1]) == "converged"


def test_observed_rate_of_a_second_order_sequence():
    h = np.array([1.0, 0.5, 0.25])
    assert observed_rate(100 + 3 * h ** 2) == pytest.approx(2.0)
    assert observed_rate(100 + 3 * h) == pytest.approx(1.0)
    assert np.isnan(observed_rate([1.0, 2.0]))


def _level(rows):
    """Episode rows (letter, f, max sigma/2pi, order[, kc_first, kc_last[, cut]])."""
    out = []
    for r in rows:
        r = tuple(r) + (200.0, 300.0, False)[len(r) - 4:]
        out.append(r)
    return pd.DataFrame(out, columns=["letter", "f_at_max_hz", "max_sigma_ansys", "order", "kc_first_mn",
                                      "kc_last_mn", "cut"])


def test_families_are_named_on_the_first_model_and_followed_by_order_and_frequency():
    chain = [_level([("A", 9100, 40, 7), ("C", 8000, 90, 7)])]
    per = [_level([("", 9070, 40, 7), ("", 5900, 20, 4), ("A", 8100, 30, 7)]),
           # the level's own matching calls another 7D episode "A": the family keeps its mode
           _level([("", 9050, 38, 7), ("", 5880, 42, 4), ("A", 8120, 29, 7)]),
           _level([("", 9045, 37.5, 7), ("C", 8200, 60, 6), ("A", 8130, 28, 7)])]
    t = summarise(per, [(1, 1), (2, 1), (4, 1)], chain).set_index("family")
    assert t.loc["A", "verdict"] == "converged"                      # followed at 9.05 kHz
    assert t.loc["A", "rate_f"] == pytest.approx(2.0)
    assert list(t.loc["A", ["letter_L0", "letter_L1"]]) == ["", ""]
    assert t.loc["C", "f_L0_hz"] == 8100 and t.loc["C", "verdict"] == "converged"
    assert t.loc["5.90 kHz", "verdict"] == "artefact"                # gone at the finest level
    assert t.loc["8.20 kHz", "verdict"] == "drifting"                # 6D, only the finest
    with pytest.raises(ValueError, match="one episode table per level"):
        summarise(per[:2], [(1, 1), (2, 1), (4, 1)])


def test_a_near_tie_in_following_is_marked_not_decided():
    """Two episodes equally near a family: the link is not made and the family is ambiguous."""
    chain = [_level([("C", 8000, 90, 7)])]
    per = [_level([("", 8000 * 1.01, 80, 7), ("", 8000 * 0.99, 70, 7)]),
           _level([("", 8050, 80, 7)])]
    t = summarise(per, [(1, 1), (2, 1)], chain).set_index("family")
    assert t.loc["C", "verdict"] == "not on the full model"
    fam = cv.follow_families(chain + per)
    assert fam[(fam.family == "C") & (fam.level == 1)]["ambiguous"].item()


def test_an_episode_cut_at_an_ambiguous_link_makes_its_family_ambiguous():
    chain = [_level([("C", 8000, 90, 7)])]
    per = [_level([("", 8010, 80, 7, 200.0, 350.0, True)]), _level([("", 8020, 80, 7)])]
    assert summarise(per, [(1, 1), (2, 1)], chain).set_index("family").loc["C", "verdict"] == "ambiguous"


def test_mesh_dependence_follows_the_verdicts_and_the_trend():
    per = [_level([("A", 9070, 40, 7), ("C", 8000, 90, 7)]),
           _level([("A", 9050, 38, 7), ("C", 8100, 60, 7)]),
           _level([("A", 9045, 37.5, 7)])]
    t = summarise(per, [(1, 1), (2, 1), (4, 1)])              # no chain: named on level 0
    holds = pd.DataFrame({"stiffer_lowers": [True, True, True]})
    flips = pd.DataFrame({"stiffer_lowers": [True, True, False]})
    d = mesh_dependence(t, holds).set_index("result")
    assert d.loc["Table 7.1 mode A", "rests_on"] == "physics"
    assert d.loc["Table 7.1 mode C", "rests_on"] == "the coarse mesh"
    assert d.loc["Table 7.1 mode C", "finest mesh"] == "no unstable episode"
    trend = [r for r in d.index if r.startswith("§7.3.2")][0]
    assert d.loc[trend, "rests_on"] == "physics"
    assert mesh_dependence(t, flips).set_index("result").loc[trend, "rests_on"] == "the coarse mesh"
    with pytest.raises(ValueError, match="convergence_table"):
        mesh_dependence(pd.DataFrame({"x": [1]}), holds)
