"""Facts about the Chapter 7 comparison tables (squeal.chapters.ch7.tables).

Statuses are not pinned here: ``tests/test_verdicts.py`` checks that every row's status
follows from the verdict rules, and nbval pins the printed tables.  This file checks what
the tables are built from: sources, reasons, the thesis values, and the mode-matching rule.
"""

import numpy as np
import pytest

from squeal.chapters.ch7 import tables as st
from squeal.thesis import letters
from squeal.validation.published import published
from squeal.validation.table import STAND_IN
from squeal.validation.tolerances import STATUSES


@pytest.fixture(scope="module")
def tables():
    return st.all_tables()


def test_rows_are_complete(tables):
    pub = published(7)
    for name, t in tables.items():
        for r in t.rows:
            assert r.status in (*STATUSES, STAND_IN)
            assert r.source, (name, r.quantity)
            assert r.reason_text, (name, r.quantity)
            assert np.isfinite(r.thesis)
    # every thesis value in a table comes from data/ch7_published.csv
    values = set(np.round(pub["value"].astype(float), 6))
    for name in ("splane", "table_7_1", "support", "setup"):
        for r in tables[name].rows:
            assert round(r.thesis, 6) in values, (name, r.quantity)


def test_mode_matching_rule():
    """One-to-one, significant, within the 8 % gate; an unmatched letter has no free allowed episode."""
    for ks in (24.0, 2.4, 240.0):
        m = st.mode_matches(ks)
        ep = st.thesis_episodes(ks)
        ref = letters.thesis_references(ks)
        matched = {x: e for x, e in m.items() if e is not None}
        tracks = [int(e["track"]) for e in matched.values()]
        assert len(set(tracks)) == len(tracks)
        for x, e in matched.items():
            f = 0.5 * (e["f_first_hz"] + e["f_last_hz"])
            assert abs(f - ref[x][1]) / ref[x][1] <= st.MATCH_FREQ_GATE
            assert e["max_sigma_ansys"] >= st.SIGNIFICANT_SIGMA_ANSYS
        used = {int(e.name) for e in matched.values()}
        f_ep = 0.5 * (ep["f_first_hz"] + ep["f_last_hz"])
        for x in set(m) - set(matched):
            allowed = ep.index[(np.abs(f_ep - ref[x][1]) / ref[x][1] <= st.MATCH_FREQ_GATE)
                               & (ep["max_sigma_ansys"] >= st.SIGNIFICANT_SIGMA_ANSYS)]
            assert set(allowed) <= used, (ks, x)


def test_unmatched_modes_have_no_counterpart_rows(tables):
    """Every published number of a thesis mode without counterpart is differs, its stand-ins flagged."""
    for ks, name, label in ((24.0, "table_7_1", "mode"), (2.4, "support", "Ks = 2.4: mode"),
                            (240.0, "support", "Ks = 240: mode")):
        for x, e in st.mode_matches(ks).items():
            rows = [r for r in tables[name].rows if r.quantity.startswith(f"{label} {x}: ")]
            near_label = label.replace("mode", "nearest mode to")
            near = [r for r in tables[name].rows if r.quantity.startswith(f"{near_label} {x}: ")]
            if e is None:
                assert rows and all(r.status == "differs" for r in rows), (ks, x)
                assert all(r.stand_in for r in near), (ks, x)
            else:
                assert not near and not any(r.no_counterpart for r in rows), (ks, x)


def test_published_table_is_complete():
    p = published(7)
    assert p.index.is_unique
    assert {"A_kc_lo", "F_re_max", "ks240_G_f_lo", "p425_out_im", "C_implied_order"} <= set(p.index)
    assert p["provenance"].str.len().min() > 5


def test_as_run_episodes_have_no_ambiguous_cut():
    """The Ch 7 page says so: at K_s = 24 MN/m no episode of the as-run model is cut at a near-tie."""
    ep = st.thesis_episodes(24.0)
    assert not (ep["ambiguous_start"] | ep["ambiguous_end"]).any()
    a = st.mode_matches(24.0)["A"]
    assert (a["kc_first"], a["kc_last"]) == (150.0, 250.0)


def test_declared_mode_matching_effect_is_current():
    """data/declared_deviations.csv, ch7-mode-matching: the letters it says have no counterpart."""
    from squeal import declared_deviations
    dd = declared_deviations().set_index("id")
    effect = dd.loc["ch7-mode-matching", "effect"]
    missing = {m for m, e in st.mode_matches(24.0).items() if e is None}
    missing |= {m for m, e in st.mode_matches(240.0).items() if e is None}
    assert missing == {"D", "E", "G"}
    assert effect.startswith("D, E") and "and G" in effect and "A, B, C, F do" in effect
