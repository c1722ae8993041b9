"""Facts about the Chapter 8 comparison tables (squeal.chapters.ch8.tables).

Statuses are not pinned here: ``tests/test_verdicts.py`` runs all 23 study cases once (two
worker processes, the notebook's path) and checks that every row's status follows from the
verdict rules; nbval pins the printed tables.  This file checks the published data.
"""

from squeal.chapters.ch8 import studies as pm
from squeal.validation.published import published


def test_published_table():
    p = published(8)
    assert p.index.is_unique
    assert p["provenance"].str.len().min() > 0
    assert p["unit"].notna().all()
    t84 = p[p["group"] == "table8_4"]
    assert len(t84) == 6 * 7 * 2
    # the thesis's own Table 8.4 follows the splitting rule 2k = 0 mod n
    for n in (4, 5, 6, 10, 12):
        for k in range(2, 9):
            split = p.loc[f"t84_s{n}_o{k}_f2", "value"] > p.loc[f"t84_s{n}_o{k}_f1", "value"]
            assert split == pm.splits_expected(n, k), (n, k)
