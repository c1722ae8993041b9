"""Cached results of squeal.thesis are copies or read-only, and each module can clear its caches."""

import numpy as np
import pytest

from squeal.thesis import components, coupled, gw_appendix, interface_stiffness, pad_contact
from squeal.thesis.coupled import coupled_model


def test_changing_a_cached_contact_solution_does_not_change_the_next():
    first = pad_contact.pad_contact_cached("inboard")
    n, total = first.n_contact, first.normal_forces.sum()
    first.normal_forces.drop(first.normal_forces.index[:10], inplace=True)
    first.in_contact[:] = False
    first.displacements.drop(columns="uz", inplace=True)
    again = pad_contact.pad_contact_cached("inboard")
    assert again.n_contact == n and again.normal_forces.size == 53
    assert again.normal_forces.sum() == total and "uz" in again.displacements
    f = pad_contact.ch5_force_distribution("inboard")
    f.drop(f.index[:5], inplace=True)
    assert pad_contact.ch5_force_distribution("inboard").size == 53


def test_cached_modes_are_read_only():
    d = components.disc_model()
    md = d.modes(0.0, 3000.0)
    with pytest.raises(ValueError, match="read-only"):
        md.freq_hz[0] = 0.0
    with pytest.raises(ValueError, match="read-only"):
        md.shapes[:, 0] *= 2.0
    np.testing.assert_array_equal(d.modes(0.0, 3000.0).freq_hz, md.freq_hz)


def test_changing_a_models_tables_does_not_change_the_next_model():
    m = coupled_model()
    pairs, added = m.pairs.copy(), m.added_masters
    m.pairs.drop(m.pairs.index[:50], inplace=True)
    m.added_masters.drop(m.added_masters.index, inplace=True)
    m.component_dofs()["disc"][:] = -1
    with pytest.raises(ValueError, match="read-only"):
        m.interface_dofs[0, 0] = 7
    n = coupled_model()
    assert n.pairs.equals(pairs) and n.added_masters.equals(added)
    assert np.all(n.component_dofs()["disc"] >= 0)


def test_digitised_graphs_are_copies():
    g = gw_appendix.graph_h()
    g.drop(g.index[:3], inplace=True)
    assert len(gw_appendix.graph_h()) == len(g) + 3


@pytest.mark.parametrize("module", [components, coupled, gw_appendix, interface_stiffness, pad_contact])
def test_each_module_clears_its_caches(module):
    module.clear_caches()
    if module is coupled:
        a = coupled_model()
        coupled.clear_caches()
        b = coupled_model()
        assert a.K_struct is not b.K_struct and (a.K_struct != b.K_struct).nnz == 0
    if module is pad_contact:
        a = pad_contact.pad_system("inboard", 8e9, "both")
        pad_contact.clear_caches()
        assert pad_contact.pad_system("inboard", 8e9, "both") is not a
