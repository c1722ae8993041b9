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
from squeal.validation.table import compare, row

BOOK = Path(__file__).resolve().parents[2] / "book"


@pytest.mark.parametrize("statuses, expected", [
    (["reproduced", "reproduced"], "holds"),
    (["reproduced", "close"], "holds"),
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


def _tables(ours_b, ours_sigma=1.0):
    """A fake chapter 8 with one table: two claim rows and a real part shown both ways."""
    t = compare("fake", [
        row("claim", "trend A holds (1 = holds)", 1, 1),
        row("claim", "trend B holds (1 = holds)", 1, ours_b),
        row("real_part", "mode X: max real part as sigma", 100.0, ours_sigma),
    ])
    return {8: {"fake": t}}


CLAIM = cc.Conclusion("§9.1 (test)", "a claim", "ch8_parametric", "3 Friction coefficient (§8.3, §9.1 ix)",
                      (cc.Evidence(8, "fake", r"trend|real part"),))


def test_a_changed_result_changes_the_verdict():
    holds = cc.conclusions(_tables(ours_b=1), claims=[CLAIM])
    partly = cc.conclusions(_tables(ours_b=0), claims=[CLAIM])
    assert holds["verdict"].item() == "holds" and holds["rows"].item() == 2
    assert partly["verdict"].item() == "partly" and partly["differs"].item() == 1
    both_fail = cc.Conclusion(CLAIM.ref, CLAIM.claim, CLAIM.page, CLAIM.heading,
                              (cc.Evidence(8, "fake", r"trend B"),))
    assert cc.conclusions(_tables(ours_b=0), claims=[both_fail])["verdict"].item() == "does not hold"


def test_real_parts_as_sigma_are_not_evidence():
    ev = cc.evidence_rows(CLAIM, _tables(ours_b=1, ours_sigma=-5.0))
    assert not ev["quantity"].str.contains("as sigma").any()


def test_a_selector_that_matches_nothing_is_an_error():
    bad = cc.Conclusion("x", "y", "ch8_parametric", "h", (cc.Evidence(8, "fake", r"no such row"),))
    with pytest.raises(ValueError, match="matches no counted row"):
        cc.evidence_rows(bad, _tables(ours_b=1))
    with pytest.raises(ValueError, match="no table"):
        cc.evidence_rows(cc.Conclusion("x", "y", "p", "h", (cc.Evidence(8, "other", "."),)),
                         _tables(ours_b=1))


def _headings(page):
    text = (BOOK / "src" / f"{page}.py").read_text(encoding="utf-8")
    return {m.group(1).strip() for m in re.finditer(r"^# #+ (.+)$", text, re.M)}


@pytest.mark.parametrize("claim", cc.CONCLUSIONS, ids=[c.ref for c in cc.CONCLUSIONS])
def test_every_evidence_link_names_a_section_of_its_page(claim):
    assert claim.heading in _headings(claim.page), (claim.page, claim.heading)
    assert cc.section_anchor(claim.heading) == make_id(claim.heading)


def test_every_claim_of_chapter_9_is_listed():
    refs = " ".join(c.ref for c in cc.CONCLUSIONS)
    for numeral in ("i", "ii", "iii", "iv", "v", "vi", "vii", "viii", "ix", "x", "xi", "xii",
                    "xiii", "xiv", "xv", "xvi"):
        assert f"({numeral})" in refs or f"({numeral} " in refs or f"({numeral}," in refs, numeral


def test_verdicts_on_the_real_tables():
    """Every selector finds rows in the chapter tables; the verdicts are the rule's."""
    frame = cc.conclusions()
    assert len(frame) == len(cc.CONCLUSIONS)
    assert set(frame["verdict"]) <= set(cc.VERDICTS)
    tested = frame[frame["verdict"] != "not tested"]
    assert (tested["rows"] > 0).all()
    assert (tested["rows"] == tested["reproduced"] + tested["close"] + tested["differs"]).all()
