"""The readings study: one reading at a time, primary = the builder's defaults, failures reported."""

import pytest

from squeal.chapters import readings as rd
from squeal.thesis.coupled import CoupledOptions


def test_reading_keys_unique_and_lookup():
    keys = [r.key for r in rd.READINGS]
    assert len(keys) == len(set(keys))
    assert rd.reading("node_838").primary == "primary"
    with pytest.raises(ValueError, match="unknown reading"):
        rd.reading("no_such_reading")


def test_primary_readings_are_the_builder_defaults():
    """The book's primary model is what coupled_model() builds without options."""
    o = CoupledOptions()
    for name, value in rd.variant_options(None).items():
        assert getattr(o, name) == value, name


@pytest.mark.parametrize("r", [r for r in rd.READINGS if r.option != "slot_r_min_m"],
                         ids=lambda r: r.key)
def test_variant_changes_only_its_reading(r):
    prim = dict(rd.variant_options(None), **r.context)
    var = rd.variant_options(r.key)
    changed = {k for k in var if var[k] != prim.get(k)}
    assert changed == {r.option}
    CoupledOptions(**var).validate()          # every variant is a valid model


def test_decided_after_effect_is_labelled():
    assert "after seeing its effect" in rd.reading("slot_extent").decided
    assert all(r.decided == "on thesis evidence" or "after seeing" in r.decided for r in rd.READINGS)


def test_failing_variant_is_reported_not_dropped():
    m = rd.reading_metrics({"form": "nonsense"})
    assert "form" in m["error"]
    row = rd.reading_row("bad", "variant", m, {4: 1.0})
    assert row["error"] and row["reading"] == "bad"


def test_thesis_row_from_published_tables():
    t = rd.thesis_row()
    assert t["families_ks24"] == "ABCDEF" and t["families_ks240"] == "GF"
    assert t["mu_crit_min_kc300"] == pytest.approx(0.35)
    assert t["split_6d_6slots_hz"] == pytest.approx(283.0)
    assert t["C_kc_mn"] == "150-350"
