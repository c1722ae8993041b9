"""The numbers that ``data/declared_deviations.csv`` quotes as measured effects are the current results.

Each checked entry's effect text is parsed for the numbers it quotes, and each is recomputed:
a changed result makes the test fail until the text is regenerated.  (Issue 17: the
rotation entry had quoted peak angles of an older labelling long after the page changed.)
"""

import dataclasses
import re

import numpy as np
import pytest

from squeal import declared_deviations
from squeal.chapters.ch8 import studies as pm
from squeal.chapters.ch8 import tables as pt
from squeal.chapters.readings import disc_splits

NUM = re.compile(r"-?\d+(?:\.\d+)?")


def _effect(entry_id):
    dev = declared_deviations()
    return dev.loc[dev["id"] == entry_id, "effect"].item()


def test_no_entry_says_not_yet_measured():
    assert not declared_deviations()["effect"].str.contains("not yet measured").any()


def test_slot_extent_splits_are_current():
    text = _effect("ch8-slot-extent")
    quoted = [float(x) for x in NUM.findall(text.split("variant 6D separations")[1])]  # after "6D"
    variant = disc_splits(0.0895)
    primary = disc_splits(None)
    ours = [variant[n] for n in (4, 6, 12)]
    # "<a> / <b> / <c> Hz for 4 / 6 / 12 slots (thesis ...; primary <a> / <b> / <c>)"
    assert quoted[3:6] == [4, 6, 12], quoted
    assert np.allclose(quoted[0:3], ours, atol=0.5), (quoted, ours)
    assert np.allclose(quoted[9:12], [primary[n] for n in (4, 6, 12)], atol=0.5), quoted


@pytest.fixture(scope="module")
def rotation():
    res = pm.run_cases(pm.study_cases(["rotation"]))
    rs = pm.rotation_summary(res)
    a = rs[rs["angle_deg"] < 60]
    return {lab: (pm.cyclic_peak_deg(a["angle_deg"], a[lab]) + pt.THESIS_ANGLE_OFFSET_DEG) % 30 for lab in "MN"}


def _circ(a, b):
    return abs(((a - b + 15.0) % 30.0) - 15.0)


def test_rotation_peak_angles_are_current(rotation):
    q = [float(x) for x in NUM.findall(_effect("ch8-rotation-modes").split("are", 1)[1])]
    m, n = rotation["M"], rotation["N"]
    # "... are <M> and <N> deg against the thesis's 0 and 18 deg (<dM> and <dN> deg off);
    #  with M and N swapped, <d> and <d> deg off"
    assert q[0] == round(m, 1) and q[1] == round(n, 1), (q, m, n)
    assert q[2:4] == [0, 18]
    assert q[4:6] == [round(_circ(m, 0), 1), round(_circ(n, 18), 1)]
    assert q[6:8] == [round(_circ(n, 0), 1), round(_circ(m, 18), 1)]


def test_rigid_pad_factor_effect_is_current():
    text = _effect("ch7-rigid-pads")
    m = re.search(r"the same (\d+) significant .* within ([\d.]+) Hz .* within ([\d.]+) 1/s", text)
    n, df, dre = int(m[1]), float(m[2]), float(m[3])
    case = pm.study_cases(["rigid_pads"])[0]
    runs = []
    for factor in (1e3, 1e9):
        opts = dict(case.options, rigid_pads=factor)
        runs.append(pm.run_case(dataclasses.replace(case, options=tuple(sorted(opts.items())))).significant())
    a, b = runs
    assert len(a) == len(b) == n
    assert np.max(np.abs(a["f_first_hz"].to_numpy() - b["f_first_hz"].to_numpy())) <= df
    assert np.max(np.abs(a["max_sigma_ansys"].to_numpy() - b["max_sigma_ansys"].to_numpy())) <= dre
    assert df <= 1.5 and dre <= 1.0   # the bounds quoted are tight, not loose
