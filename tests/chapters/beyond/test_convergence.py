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


def test_summarise_tracks_letters_and_unlabelled_families():
    per = [_level([("A", 9070, 40, 7), ("", 5900, 20, 4)]),
           _level([("A", 9050, 38, 7), ("", 5880, 42, 4)]),
           _level([("A", 9045, 37.5, 7), ("C", 8200, 60, 6)])]
    t = summarise(per, [(1, 1), (2, 1), (4, 1)]).set_index("family")
    assert t.loc["A", "verdict"] == "converged"
    assert t.loc["A", "rate_f"] == pytest.approx(2.0)
    assert t.loc["5.90 kHz", "verdict"] == "artefact"                # gone at the finest level
    assert t.loc["C", "verdict"] == "artefact"                       # only at the finest level
    with pytest.raises(ValueError, match="one episode table per level"):
        summarise(per[:2], [(1, 1), (2, 1), (4, 1)])
