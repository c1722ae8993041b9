"""The book's episode matching (:mod:`squeal.thesis.matching`): the gate, the onset rule, the copies."""

import pandas as pd
import pytest

from squeal.thesis import letters, matching


def _episodes(rows, significant=True):
    return pd.DataFrame(rows, columns=["f_first_hz", "f_last_hz", "p_first", "p_last"]).assign(
        significant=significant)


def test_assign_within_the_gate_and_one_to_one():
    ep = _episodes([(7600.0, 7800.0, 100e6, 200e6), (7650.0, 7750.0, 400e6, 500e6)])
    out = matching.assign_episodes(ep, {"C": dict(f=7700.0, p=150e6), "D": dict(f=7700.0, p=450e6)})
    assert out == {"C": 0, "D": 1}


def test_assign_refuses_beyond_the_gate():
    f = 7700.0
    ep = _episodes([(1.09 * f, 1.09 * f, 150e6, 150e6)])
    assert matching.assign_episodes(ep, {"C": dict(f=f, p=150e6)}) == {"C": None}
    assert matching.assign_episodes(ep, {"C": dict(f=f, p=150e6)}, gate=0.1) == {"C": 0}


def test_assign_skips_insignificant_episodes_unless_asked():
    ep = _episodes([(7700.0, 7700.0, 150e6, 150e6)], significant=False)
    assert matching.assign_episodes(ep, {"C": dict(f=7700.0, p=None)}) == {"C": None}
    assert matching.assign_episodes(ep, {"C": dict(f=7700.0, p=None)}, significant_only=False) == {"C": 0}


def test_assign_at_the_onset_uses_the_first_point():
    ep = _episodes([(6000.0, 6600.0, 0.45, 0.7)])     # mid-point 6300 Hz: outside 8 % of 5800
    refs = {"A": dict(f=5800.0, p=0.45, at="first")}
    assert matching.assign_episodes(ep, refs, kc_span=0.6) == {"A": 0}
    assert matching.assign_episodes(ep, {"A": dict(f=5800.0, p=0.45)}, kc_span=0.6) == {"A": None}


def test_assign_refuses_mixed_comparison_points():
    ep = _episodes([(7700.0, 7700.0, 150e6, 150e6)])
    with pytest.raises(ValueError, match="same point"):
        matching.assign_episodes(ep, {"A": dict(f=7700.0, p=None, at="first"), "B": dict(f=8000.0, p=None)})


def test_episode_letters_are_the_labelling_rule():
    ref = letters.thesis_references(24.0)
    kc, f = ref["C"]
    ep = pd.DataFrame({"kc_first": [kc], "kc_last": [kc], "f_first_hz": [f], "f_last_hz": [f],
                       "max_sigma_ansys": [50.0]})
    out = matching.episode_letters(ep, 24.0)
    assert out["C"] == 0 and {m: j for m, j in out.items() if m != "C"} == dict.fromkeys("ABDEF")


def test_cached_episodes_are_copies():
    ep = matching.thesis_episodes(240.0)
    n, f = len(ep), ep["f_first_hz"].to_numpy().copy()
    ep["f_first_hz"] = 0.0
    mm = matching.mode_matches(240.0)
    for e in mm.values():
        if e is not None:
            e.iloc[:] = None
    again = matching.thesis_episodes(240.0)
    assert len(again) == n > 0 and (again["f_first_hz"].to_numpy() == f).all()
    assert any(e is not None and e.notna().any() for e in matching.mode_matches(240.0).values())
    matching.clear_caches()
    assert len(matching.thesis_episodes(240.0)) == n
