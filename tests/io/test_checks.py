"""squeal.io.checks: types, finiteness, hard and plausible ranges, bands, memory guard."""

import math

import numpy as np
import pandas as pd
import pytest

from squeal.io import checks


@pytest.mark.parametrize("v", [1, 2.5, np.float32(2.5), np.int64(3), np.float64(1e6), np.array(4.0)])
def test_real_accepts_numbers_and_numpy_scalars(v):
    assert checks.real("x", v) == float(v)
    assert isinstance(checks.real("x", v), float)


@pytest.mark.parametrize("v", ["1", None, True, np.bool_(False), 1 + 2j, [1.0], np.array([1.0]), object()])
def test_real_refuses_other_types_naming_the_parameter(v):
    with pytest.raises(TypeError, match=r"^pressure_bar must be a real number \(bar\), got "):
        checks.real("pressure_bar", v, unit="bar")


@pytest.mark.parametrize("v", [math.nan, math.inf, -math.inf])
def test_real_refuses_nan_and_inf(v):
    with pytest.raises(ValueError, match=r"^x must be finite \(m\)"):
        checks.real("x", v, unit="m")


def test_hard_range_messages():
    with pytest.raises(ValueError, match=r"^k must be >= 0 N/m, got -1$"):
        checks.real("k", -1, 0.0, unit="N/m")
    with pytest.raises(ValueError, match=r"^E must be > 0 Pa, got 0$"):
        checks.real("E", 0, 0.0, unit="Pa", lo_open=True)
    with pytest.raises(ValueError, match=r"^mu must lie in \[0, 1\), got 1$"):
        checks.real("mu", 1.0, 0.0, 1.0, hi_open=True)
    with pytest.raises(ValueError, match=r"^t must be <= 2, got 3$"):
        checks.real("t", 3, hi=2)
    assert checks.real("mu", 0.0, 0.0, 1.0, hi_open=True) == 0.0


def test_plausible_range_hint_and_override():
    kw = dict(plausible=(1e6, 1e11), hint=("probably MN/m ({v:g} MN/m is {v_mega:.3g} N/m)", "too stiff"),
              unit="N/m", zero_ok=True)
    with pytest.raises(ValueError, match=r"kc = 350 N/m is below the plausible 1e\+06 N/m: probably MN/m "
                                         r"\(350 MN/m is 3.5e\+08 N/m\); pass allow_extreme=True"):
        checks.real("kc", 350, 0.0, **kw)
    with pytest.raises(ValueError, match=r"above the plausible 1e\+11 N/m: too stiff"):
        checks.real("kc", 1e12, 0.0, **kw)
    assert checks.real("kc", 350, 0.0, allow_extreme=True, **kw) == 350.0
    assert checks.real("kc", 0, 0.0, **kw) == 0.0          # zero_ok: 0 is not a unit slip
    with pytest.raises(ValueError, match="must be >= 0"):   # the hard range is never overridden
        checks.real("kc", -1, 0.0, allow_extreme=True, **kw)


def test_reals_arrays():
    a = checks.reals("v", [1, 2, 3])
    assert a.dtype == float and a.tolist() == [1.0, 2.0, 3.0]
    assert checks.reals("v", pd.Series([1.0, 2.0])).shape == (2,)
    assert checks.reals("v", 2.0).ndim == 0
    for bad in (["1", "2"], [1.0, None], "12", None, [True, False], [1 + 1j]):
        with pytest.raises(TypeError, match="^v must be a real number"):
            checks.reals("v", bad)
    with pytest.raises(ValueError, match="v must be finite"):
        checks.reals("v", [1.0, np.nan])
    with pytest.raises(ValueError, match="v must be >= 0, got -2"):
        checks.reals("v", [1.0, -2.0], 0.0)
    with pytest.raises(ValueError, match="v must not be empty"):
        checks.reals("v", [])
    with pytest.raises(ValueError, match=r"v must be a 1-D array, got shape \(1, 2\)"):
        checks.reals("v", [[1.0, 2.0]], ndim=1)
    with pytest.raises(ValueError, match="v = 50 N/m is below the plausible"):
        checks.quantity("contact_stiffness", "v", [0.0, 50.0, 100e6], array=True)


def test_integer_choice_flag():
    assert checks.integer("n", np.int32(9), 8) == 9
    for bad in (9.0, "9", True, None):
        with pytest.raises(TypeError, match="^n must be an integer"):
            checks.integer("n", bad, 8)
    with pytest.raises(ValueError, match=r"^n must be an integer in \[8, inf\], got 7$"):
        checks.integer("n", 7, 8)
    assert checks.choice("side", "inboard", ("inboard", "outboard")) == "inboard"
    with pytest.raises(ValueError, match=r"^side must be one of \['inboard', 'outboard'\], got 'middle'$"):
        checks.choice("side", "middle", ("inboard", "outboard"))
    with pytest.raises(TypeError, match=r"\(a string\)"):
        checks.choice("side", ["inboard"], ("inboard", "outboard"))
    assert checks.choice("chapter", 4, (4, 5)) == 4
    assert checks.flag("f", np.bool_(True)) is True
    with pytest.raises(TypeError, match="^f must be True or False, got int 1$"):
        checks.flag("f", 1)


def test_band():
    assert checks.band("b", [0, 10]) == (0.0, 10.0)
    for bad, err in [((10, 2), "reversed or empty"), ((5, 5), "reversed or empty"),
                     ((-1, 5), r"b\[0\] \(fmin\) must be >= 0 Hz"), ((0, math.inf), r"b\[1\] \(fmax\) must be finite")]:
        with pytest.raises(ValueError, match=err):
            checks.band("b", bad)
    for bad in (5.0, "ab", (1, 2, 3), None):
        with pytest.raises(TypeError, match=r"^b must be a pair \(fmin, fmax\)"):
            checks.band("b", bad)
    with pytest.raises(TypeError, match=r"b\[1\] \(fmax\) must be a real number"):
        checks.band("b", (1, "2"))


def test_memory_guard_and_available_memory():
    free = checks.available_memory_bytes()
    assert 0 < free < 2**62
    assert checks.memory_guard("n", 10, 10, available=1000) == 100
    with pytest.raises(MemoryError, match=r"^n: the model would need about 1e-06 GB \(100 DOFs x 0.01 kB\), "
                                          r"more than 0.8 of the 1e-06 GB of memory free; choose a smaller n$"):
        checks.memory_guard("n", 100, 10, available=1000)
    with pytest.raises(MemoryError):
        checks.memory_guard("n", free, 8)              # one machine's worth of doubles per DOF...


def test_quantities_table_contains_the_thesis_values():
    """Every thesis baseline value is plausible (the thresholds refuse slips, not the thesis)."""
    thesis = {"contact_stiffness": [50e6, 350e6, 600e6, 0.0], "spring_stiffness": [2.4e6, 24e6, 240e6, 1.2e3, 1.2e9],
              "force": [1734.9], "pressure_bar": [1.0, 10.0], "friction": [0.0, 0.4, 0.7], "poisson": [0.3],
              "modulus": [1.5e9, 8e9, 120e9, 207e9], "density": [2250.0, 2500.0, 7520.0, 7725.0],
              "thickness": [8.3e-3, 10.2e-3, 4.75e-3], "radius": [0.068, 0.12], "roughness": [11.384e-6, 25e-6, 51.74e-6],
              "frequency": [2000.0, 11000.0]}
    assert set(thesis) == set(checks.QUANTITIES)
    for kind, values in thesis.items():
        for v in values:
            assert checks.quantity(kind, kind, v) == v
        q = checks.QUANTITIES[kind]
        assert q.why and q.plausible[0] <= q.plausible[1]
