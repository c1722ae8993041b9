"""Thesis-model sensitivities (squeal.chapters.beyond.sensitivity_study) against central differences."""

import numpy as np
import pytest

from squeal.chapters.beyond import sensitivity_study as ss
from squeal.solve.sensitivity import interface_pair_derivatives
from squeal.thesis.coupled import coupled_model


@pytest.fixture(scope="module")
def mode_c():
    model = coupled_model(kc=200e6)                 # family C at its largest growth (Table 7.1)
    s, phi, psi = ss.mode_at(model, 8000.0)
    return model, s, phi, psi


@pytest.mark.parametrize("name", ["mu", "kc", "ks", "pad_E"])
def test_parameter_sensitivity_matches_central_difference(mode_c, name):
    model, s, phi, psi = mode_c
    ds = ss.parameter_sensitivities(model, s, phi, psi)[name]
    fd = ss.finite_difference_check(model, s, name)
    assert abs(fd - ds) <= 1e-4 * abs(ds)


def test_node_sensitivities_sum_to_kc_and_match_a_difference(mode_c):
    model, s, phi, psi = mode_c
    ds_k = interface_pair_derivatives(s, phi, psi, model.M, model.interface_dofs, model.options.mu,
                                      model.pairs["side"].to_numpy())[0]
    w = model.pairs["force_n"].to_numpy() / model.options.ftot
    ds_kc = ss.parameter_sensitivities(model, s, phi, psi)["kc"]
    assert abs(np.sum(w * ds_k) - ds_kc) <= 1e-9 * abs(ds_kc)
    i = int(np.nanargmax(np.abs(ds_k.real)))
    fd = ss.finite_difference_check(model, s, "k", pair=i)
    assert abs(fd - ds_k[i]) <= 1e-4 * abs(ds_k[i])
    nodes = ss.node_sensitivities(model, s, phi, psi)
    assert nodes["dsigma_dk"].isna().sum() == 2      # nodes 4824, 14824: no master (reduced model)
    assert set(nodes["region"]) == {"leading", "trailing"}
