"""The physics layer's caches (quadrature rules of the GW integrals): results do not depend on them."""

import numpy as np

from squeal.physics import gw


def test_mutating_a_result_does_not_change_the_next_one():
    h = np.array([0.5, 2.5, 4.0, 8.0])          # both sides of the Gauss-Laguerre switch
    first = gw.stiffness_ratio(h)
    ref = first.copy()
    first[:] = 0.0
    np.testing.assert_array_equal(gw.stiffness_ratio(h), ref)
    f = gw.gw_integral(1.5, h)
    fref = f.copy()
    f *= 2.0
    np.testing.assert_array_equal(gw.gw_integral(1.5, h), fref)


def test_clear_caches_gives_the_same_numbers():
    h = np.linspace(0.0, 12.0, 25)
    before = gw.gw_integral(0.5, h), gw.stiffness_ratio(h), gw.separation_limit()
    gw.clear_caches()
    after = gw.gw_integral(0.5, h), gw.stiffness_ratio(h), gw.separation_limit()
    np.testing.assert_array_equal(after[0], before[0])
    np.testing.assert_array_equal(after[1], before[1])
    assert after[2] == before[2]
