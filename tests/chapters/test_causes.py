"""The cause of every differing row (squeal.chapters.causes), on small synthetic tables.

Each cause is given only when its evidence holds; the real tables are checked in
``tests/chapters/test_scorecard.py`` (every differing row has a declared cause, no mapping
of a row onto the readings study gives another value than the row's own).
"""

from pathlib import Path

import pytest

from squeal.chapters import causes as cs
from squeal.validation.table import NO_COUNTERPART, compare, row


def _fam(kc_lo, kc_hi, re_max=50.0, f_lo=6100.0, f_hi=6300.0):
    return (kc_lo, kc_hi, re_max, f_lo, f_hi)


def _metrics(d=None, n=6):
    ks24 = {x: None for x in "ABCDEF"} | {"n_significant": n, "re_max": 84.6}
    if d is not None:
        ks24["D"] = d
    return {"error": "", "ks24": ks24, "ks2.4": {"n_significant": 6, "re_max": 90.0},
            "ks240": {"n_significant": 3, "re_max": 110.0}}


def _evidence(variant_d=_fam(350.0, 400.0), mesh=None, full=None):
    return cs.CauseEvidence(
        readings=[("primary", "primary", "primary", _metrics()),
                  ("node_838", "variant", "pad node 838: 60 deg", _metrics(variant_d, n=5))],
        slot_variant={}, full=full or {}, mesh=mesh or {})


def _ch7(ours_count=6.0):
    nc = {"reason": f"{NO_COUNTERPART}: none", "no_counterpart": True}
    return {7: {"table_7_1": compare("t", [
        row("count", "number of significant unstable modes", 5, ours_count),
        row("kc_grid", "mode D: first unstable K_c", 350.0, None, **nc),
        row("kc_grid", "mode F: last unstable K_c", 600.0, 400.0),
        row("real_part", "mode F: max real part as sigma/2pi", 101.0, 100.0),
        row("real_part", "mode F: max real part as sigma", 101.0, 628.0),
    ])}}


def _causes(tables, ev):
    frame = cs.explain(tables, ev)
    return dict(zip(frame["quantity"], frame["cause"])), frame


def test_row_family_names_only_baseline_rows():
    assert cs.row_family(7, "table_7_1", "mode D: first unstable K_c") == "D"
    assert cs.row_family(7, "support", "Ks = 240: mode F: first unstable K_c") == ""
    assert cs.row_family(8, "mu", "mode A: critical mu") == ""
    assert cs.row_family(8, "distribution", "leading (baseline): mode C max real part as sigma/2pi") == "C"
    assert cs.row_family(8, "distribution", "uniform: mode C first unstable K_c") == ""


def test_a_reading_variant_that_brings_the_row_within_tolerance():
    causes, frame = _causes(_ch7(), _evidence())
    assert causes["mode D: first unstable K_c"] == "reading"
    assert causes["number of significant unstable modes"] == "reading"
    assert "node_838" in frame.set_index("quantity").loc["mode D: first unstable K_c", "evidence"]
    # a variant that finds D elsewhere is no evidence
    causes, _ = _causes(_ch7(), _evidence(variant_d=_fam(550.0, 600.0)))
    assert causes["mode D: first unstable K_c"] == "unexplained"


def test_the_real_part_convention_is_a_reading_only_when_its_twin_is_reproduced():
    causes, _ = _causes(_ch7(), _evidence())
    assert causes["mode F: max real part as sigma"] == "reading"
    t = _ch7()
    t[7]["table_7_1"].rows[3] = row("real_part", "mode F: max real part as sigma/2pi", 101.0, 20.0)
    causes, _ = _causes(t, _evidence())
    assert causes["mode F: max real part as sigma"] == "unexplained"


def test_a_mapping_that_does_not_give_the_rows_own_value_is_not_used():
    causes, frame = _causes(_ch7(ours_count=7.0), _evidence())
    assert causes["number of significant unstable modes"] == "unexplained"
    assert (7, "table_7_1", "number of significant unstable modes", 6.0, 7.0) in frame.attrs["mapping_errors"]


@pytest.mark.parametrize("verdict, cause", [("artefact", "mesh"), ("drifting", "mesh"),
                                            ("ambiguous", "mesh"), ("converged", "unexplained"),
                                            ("not on the full model", "unexplained")])
def test_mesh_is_a_cause_only_for_an_unsettled_family(verdict, cause):
    causes, _ = _causes(_ch7(), _evidence(mesh={"F": (verdict, "no unstable episode")}))
    assert causes["mode F: last unstable K_c"] == cause


def test_model_form_needs_the_row_within_tolerance_on_the_full_model():
    full = {7: {"table_7_1": compare("f", [row("kc_grid", "mode F: last unstable K_c", 600.0, 600.0)])}}
    causes, _ = _causes(_ch7(), _evidence(full=full))
    assert causes["mode F: last unstable K_c"] == "model form"
    full = {7: {"table_7_1": compare("f", [row("kc_grid", "mode F: last unstable K_c", 600.0, 450.0)])}}
    causes, _ = _causes(_ch7(), _evidence(full=full))
    assert causes["mode F: last unstable K_c"] == "unexplained"


def test_thesis_inconsistent_needs_ours_within_tolerance_of_the_other_statement():
    def tables(ours):
        return {8: {"distribution": compare("d", [
            row("real_part", "uniform: mode C max real part as sigma/2pi", 175.0, ours),
            row("real_part", "uniform: largest real part (discussion) as sigma/2pi", 145.0, 337.0)])}}
    ev = _evidence()
    causes, frame = _causes(tables(30.0), ev)
    assert causes["uniform: mode C max real part as sigma/2pi"] == "unexplained"
    assert causes["uniform: largest real part (discussion) as sigma/2pi"] == "unexplained"
    t = tables(30.0)
    t[8]["distribution"].rows[0] = row("real_part", "uniform: mode C max real part as sigma/2pi", 1000.0, 140.0)
    causes, frame = _causes(t, ev)
    assert causes["uniform: mode C max real part as sigma/2pi"] == "thesis inconsistent"
    assert "line 2970" in frame["evidence"].iloc[0]


def test_cause_counts_add_up_per_chapter():
    _, frame = _causes(_ch7(), _evidence(mesh={"F": ("artefact", "-")}))
    counts = cs.cause_counts(frame)
    assert list(counts.columns) == list(cs.CAUSES)
    assert counts.loc[7].sum() == len(frame) and counts.loc[4].sum() == 0


def test_the_mesh_ladder_is_the_convergence_pages():
    src = (Path(__file__).resolve().parents[2] / "book" / "src" / "convergence.py").read_text(encoding="utf-8")
    assert "LEVELS = ((1, 1), (2, 1), (4, 1))" in src and "WITH_PADS = True" in src
    assert cs.MESH_LEVELS == ((1, 1), (2, 1), (4, 1)) and cs.MESH_WITH_PADS is True
