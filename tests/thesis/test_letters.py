"""The one labelling rule of the book (squeal.thesis.letters)."""

import numpy as np
import pandas as pd
import pytest

from squeal.thesis import letters


def test_references_are_the_thesis_values():
    ref = letters.thesis_references(24.0)
    assert list(ref) == list("ABCDEF")
    kc, f = ref["C"]
    assert 0 < kc < 600 and 2000 < f < 11000
    with pytest.raises(ValueError, match="ks_mn"):
        letters.thesis_references(30.0)


def test_significance_has_an_ambiguous_band():
    assert letters.significance([9.4, 9.6, 10.4, 10.6]).tolist() == ["no", "ambiguous", "ambiguous", "yes"]


def _episodes(rows):
    return pd.DataFrame(rows, columns=["kc_first", "kc_last", "f_first_hz", "f_last_hz", "max_sigma_ansys"])


def test_each_letter_takes_its_nearest_significant_episode():
    ref = letters.thesis_references(24.0)
    rows = [(k - 25, k + 25, f, f, 50.0) for k, f in ref.values()]
    out = letters.label_episodes(_episodes(rows), 24.0)
    assert {m: x.row for m, x in out.items()} == {m: i for i, m in enumerate(ref)}
    assert not any(x.ambiguous for x in out.values())


def test_insignificant_and_far_episodes_get_no_letter():
    ref = letters.thesis_references(24.0)
    k, f = ref["C"]
    out = letters.label_episodes(_episodes([(k, k, f, f, 5.0), (k, k, 1.2 * f, 1.2 * f, 80.0)]), 24.0)
    assert out["C"].row is None


def test_two_equally_good_episodes_make_an_ambiguous_match():
    ref = letters.thesis_references(24.0)
    k, f = ref["C"]
    out = letters.label_episodes(_episodes([(k, k, f * 1.001, f * 1.001, 50.0),
                                            (k, k, f * 0.999, f * 0.999, 50.0)]), 24.0)
    assert out["C"].row is not None and out["C"].ambiguous


def test_match_at_the_gate_is_ambiguous():
    out = letters.match_references([1000.0 * (1 + letters.MATCH_FREQ_GATE - 1e-4)], [0.0],
                                   {"X": (None, 1000.0)})
    assert out["X"].row == 0 and out["X"].ambiguous
    out = letters.match_references([1030.0], [0.0], {"X": (None, 1000.0)})
    assert out["X"].row == 0 and not out["X"].ambiguous
    assert np.isclose(letters.MATCH_FREQ_GATE, 0.08)
