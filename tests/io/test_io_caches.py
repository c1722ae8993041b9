"""The data layer's caches: a returned table or manifest is the caller's to change; clear_caches() forgets."""

import squeal.io.data as data


def test_mutating_a_loaded_table_does_not_change_the_next_one():
    first = data.load_table("disc_nodes")
    columns = list(first.columns)
    first.iloc[:, 0] = -1
    first["added"] = 1.0
    again = data.load_table("disc_nodes")
    assert list(again.columns) == columns and len(again) == 360
    assert (again.iloc[:, 0] != -1).all()


def test_mutating_the_manifest_does_not_change_the_integrity_check():
    m = data.manifest()
    sha = m["disc_nodes.csv"]["sha256"]
    m["disc_nodes.csv"]["sha256"] = "0" * 64
    del m["tolerances.csv"]
    again = data.manifest()
    assert again["disc_nodes.csv"]["sha256"] == sha and "tolerances.csv" in again
    assert data.load_table("disc_nodes").shape[0] == 360       # still passes the check


def test_clear_caches_forgets_the_tables_read():
    data.load_table("tolerances")
    assert data.cache_info().currsize >= 1
    data.clear_caches()
    assert data.cache_info().currsize == 0
    assert data.load_table("tolerances").equals(data.read_csv("tolerances"))
    assert data.cache_info().currsize == 1
