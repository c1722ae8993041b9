"""The conclusions page: verdicts follow from the chapter results by one rule.

``squeal.chapters.conclusions`` selects, for each claim of the thesis (§9.1 and the
abstract), rows of the chapter comparison tables and turns their statuses into a verdict.
These tests check the rule, that a changed result changes the verdict, that every selector
still finds rows in the real tables, and that every evidence link points at a section
heading that exists on its page.
"""

import re
from pathlib import Path

import pytest
from docutils.nodes import make_id

from squeal.chapters import conclusions as cc
from squeal.chapters.ch8 import verdicts as ch8_verdicts
from squeal.chapters.scorecard import chapter_tables
from squeal.validation.table import compare, row

BOOK = Path(__file__).resolve().parents[2] / "book"


@pytest.mark.parametrize("statuses, expected", [
    (["reproduced", "reproduced"], "holds"),
    (["reproduced", "close"], "holds approximately"),
    (["close", "close"], "holds approximately"),
    (["close", "differs"], "partly"),
    (["differs", "differs"], "does not hold"),
    (["differs", "not reproducible"], "does not hold"),
    (["reproduced", "stand-in"], "holds"),
    (["stand-in", "not reproducible"], "not tested"),
    ([], "not tested"),
])
def test_verdict_rule(statuses, expected):
    assert cc.verdict(statuses) == expected


def test_verdict_rejects_an_unknown_status():
    with pytest.raises(ValueError, match="statuses"):
        cc.verdict(["holds"])


def _tables(ours_b, ours_sigma=1.0, ours_detail=1.0, n_before=6, n_after=3):
    """A fake chapter 8: two trend rows, a detail magnitude, a real part as sigma, two counts."""
    t = compare("fake", [
        row("claim", "trend A holds (1 = holds)", 1, 1),
        row("claim", "trend B holds (1 = holds)", 1, ours_b),
        row("real_part", "mode X: max real part as sigma/2pi", 100.0, 100.0 * ours_detail),
        row("real_part", "mode X: max real part as sigma", 100.0, ours_sigma),
        row("count", "count before", 5, n_before),
        row("count", "count after", 2, n_after),
    ])
    return {8: {"fake": t}}


CLAIM = cc.Conclusion("§9.1 (test)", "a claim", "ch8_parametric", "3 Friction coefficient (§8.3, §9.1 ix)",
                      (cc.Evidence(8, "fake", r"trend"), cc.Evidence(8, "fake", r"real part", "detail")))


def test_a_changed_result_changes_the_verdict():
    holds = cc.conclusions(_tables(ours_b=1), claims=[CLAIM], mesh={})
    partly = cc.conclusions(_tables(ours_b=0), claims=[CLAIM], mesh={})
    assert holds["verdict"].item() == "holds" and holds["core"].item() == 2
    assert partly["verdict"].item() == "partly" and partly["core_differs"].item() == 1
    both_fail = cc.Conclusion(CLAIM.ref, CLAIM.claim, CLAIM.page, CLAIM.heading,
                              (cc.Evidence(8, "fake", r"trend B"),))
    assert cc.conclusions(_tables(ours_b=0), claims=[both_fail], mesh={})["verdict"].item() == "does not hold"


def test_detail_rows_do_not_decide_the_verdict():
    # the detail magnitude is far off: the verdict (of the core trends) is unchanged
    frame = cc.conclusions(_tables(ours_b=1, ours_detail=3.0), claims=[CLAIM], mesh={})
    assert frame["verdict"].item() == "holds"
    assert frame["detail"].item() == 1 and frame["detail_differs"].item() == 1


def test_the_differing_core_rows_are_shown_with_both_values():
    line = cc.verdict_line(CLAIM, _tables(ours_b=0), {})
    assert line.startswith("§9.1 (test): partly")
    assert "trend B holds (1 = holds): thesis 1, ours 0" in line


def test_a_relation_tests_a_trend_not_an_absolute_count():
    rel = cc.Conclusion("§9.1 (rel)", "fewer", "p", "h",
                        (cc.Relation("fewer after", (8, "fake", "^count before"), (8, "fake", "^count after"),
                                     "fewer"),))
    # the counts differ from the thesis's (6 vs 5, 3 vs 2) but both fall: the trend holds
    assert cc.assess(rel, _tables(ours_b=1), {})["verdict"] == "holds"
    assert cc.assess(rel, _tables(ours_b=1, n_after=6), {})["verdict"] == "does not hold"
    wrong = cc.Conclusion("x", "y", "p", "h", (cc.Relation("more", (8, "fake", "^count before"),
                                                            (8, "fake", "^count after"), "same"),))
    with pytest.raises(ValueError, match="does not hold on the thesis"):
        cc.assess(wrong, _tables(ours_b=1), {})


def test_real_parts_as_sigma_are_not_evidence():
    ev = cc.evidence_rows(CLAIM, _tables(ours_b=1, ours_sigma=-5.0))
    assert not ev["quantity"].str.contains("as sigma$").any()


def test_a_selector_that_matches_nothing_is_an_error():
    bad = cc.Conclusion("x", "y", "ch8_parametric", "h", (cc.Evidence(8, "fake", r"no such row"),))
    with pytest.raises(ValueError, match="matches no counted row"):
        cc.evidence_rows(bad, _tables(ours_b=1))
    with pytest.raises(ValueError, match="no table"):
        cc.evidence_rows(cc.Conclusion("x", "y", "p", "h", (cc.Evidence(8, "other", "."),)),
                         _tables(ours_b=1))


@pytest.mark.parametrize("verdicts, mark", [
    ([], ""), (["not on the full model"], ""), (["converged"], "mesh-converged"),
    (["converged", "ambiguous"], "not settled by refinement"), (["drifting"], "not settled by refinement"),
    (["drifting", "artefact"], "coarse mesh only"),
])
def test_mesh_mark_rule(verdicts, mark):
    assert cc.mesh_mark(verdicts) == mark


def test_a_verdict_resting_on_an_artefact_family_is_marked():
    t = {7: {"table_7_1": compare("t", [row("kc_grid", "mode C: first unstable K_c", 150.0, 150.0),
                                        row("kc_grid", "mode D: first unstable K_c", 350.0, 600.0)])}}
    c = cc.Conclusion("§9.1 (m)", "c", "p", "h", (cc.Evidence(7, "table_7_1", "first unstable"),))
    for mesh, mark in (({"C": ("artefact", "-"), "D": ("converged", "-")}, "coarse mesh only"),
                       ({"C": ("converged", "-"), "D": ("artefact", "-")}, "mesh-converged"),
                       ({}, "")):
        a = cc.assess(c, t, mesh)
        # only the supporting core row (C) counts: D differs, its family does not support the verdict
        assert a["verdict"] == "partly" and a["mesh"] == mark, mesh
    assert "[coarse mesh only: C artefact]" in cc.verdict_line(c, t, {"C": ("artefact", "-")})


def _headings(page):
    text = (BOOK / "src" / f"{page}.py").read_text(encoding="utf-8")
    return {m.group(1).strip() for m in re.finditer(r"^# #+ (.+)$", text, re.M)}


@pytest.mark.parametrize("claim", cc.CONCLUSIONS, ids=[c.ref for c in cc.CONCLUSIONS])
def test_every_evidence_link_names_a_section_of_its_page(claim):
    assert claim.heading in _headings(claim.page), (claim.page, claim.heading)
    assert cc.section_anchor(claim.heading) == make_id(claim.heading)


def test_every_claim_of_chapter_9_is_listed():
    """Sixteen numbers, (ii) printed twice: seventeen conclusions, each with at least one claim."""
    refs = [c.ref for c in cc.CONCLUSIONS]
    items = set()
    for numeral in ("i", "ii", "iii", "iv", "v", "vi", "vii", "viii", "ix", "x", "xi", "xii",
                    "xiii", "xiv", "xv", "xvi"):
        hits = [r for r in refs if re.search(rf"\({numeral}\)", r)]
        assert hits, numeral
        items |= {re.sub(r" [a-d]$", "", r.split(";")[0]) for r in hits}
    assert len(items) == 17, sorted(items)
    assert any("abstract" in r for r in refs)


def test_the_page_counts_seventeen_conclusions():
    text = (BOOK / "src" / "conclusions.py").read_text(encoding="utf-8")
    assert "lists sixteen conclusions" not in text and "seventeen conclusions" in text


def test_verdicts_on_the_real_tables():
    """Every selector finds rows in the chapter tables; the verdicts are the rule's."""
    tables = {ch: chapter_tables(ch) for ch in (4, 5, 6, 7, 8)}
    frame = cc.conclusions(tables, mesh={})
    assert len(frame) == len(cc.CONCLUSIONS)
    assert set(frame["verdict"]) <= set(cc.VERDICTS)
    tested = frame[frame["verdict"] != "not tested"]
    assert (tested["core"] > 0).all()
    assert (tested["core"] == tested["core_reproduced"] + tested["core_close"] + tested["core_differs"]).all()
    # one verdict per claim: the Ch 8 page's lines are the Conclusions page's
    for section in ch8_verdicts.CH8_CLAIMS:
        for line in ch8_verdicts.verdict_lines(tables[8], section).splitlines():
            assert line in set(frame["line"]), line
