"""The verdict logic of the mesh-convergence study on synthetic data (it must be able to fail)."""

import numpy as np
import pandas as pd
import pytest

from squeal.chapters.beyond.convergence import observed_rate, summarise, verdict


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
    return pd.DataFrame(rows, columns=["letter", "f_at_max_hz", "max_sigma_ansys", "order"])


def test_summarise_tracks_families_by_order_and_frequency():
    per = [_level([("A", 9070, 40, 7), ("", 5900, 20, 4), ("C", 8000, 90, 7)]),
           # the matching rule moves letter A to another 7D episode on the finer mesh
           _level([("", 9050, 38, 7), ("", 5880, 42, 4), ("A", 8100, 30, 7)]),
           _level([("", 9045, 37.5, 7), ("C", 8200, 60, 6), ("A", 8120, 29, 7)])]
    t = summarise(per, [(1, 1), (2, 1), (4, 1)]).set_index("family")
    assert t.loc["A", "verdict"] == "converged"                      # tracked at 9.05 kHz
    assert t.loc["A", "rate_f"] == pytest.approx(2.0)
    assert list(t.loc["A", ["letter_L0", "letter_L1"]]) == ["A", ""]
    assert t.loc["C", "verdict"] == "converged"                      # 8.0 -> 8.1 -> 8.12 kHz
    assert t.loc["5.90 kHz", "verdict"] == "artefact"                # gone at the finest level
    assert t.loc["C (from level 2)", "verdict"] == "drifting"        # 6D, only the finest
    with pytest.raises(ValueError, match="one episode table per level"):
        summarise(per[:2], [(1, 1), (2, 1), (4, 1)])
