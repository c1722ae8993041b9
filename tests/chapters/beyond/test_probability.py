"""Probability study (squeal.chapters.beyond.probability): projected samples against direct solves."""

import numpy as np
import pytest

from squeal.chapters.beyond import probability as pr
from squeal.chapters.beyond.sensitivity_study import pad_modulus_structure, support_derivative
from squeal.fe.elements.interface import assemble_interface
from squeal.solve.cea import complex_modes
from squeal.thesis.coupled import coupled_model


def test_wilson_interval_and_forces():
    lo, hi = pr.wilson_interval(0, 100)
    assert lo == pytest.approx(0.0, abs=1e-15) and hi == pytest.approx(0.0370, abs=1e-4)  # 3.84 / 103.84
    lo, hi = pr.wilson_interval(50, 100)
    assert lo == pytest.approx(0.4038, abs=1e-4) and hi == pytest.approx(0.5962, abs=1e-4)
    m = coupled_model()
    f, side = m.pairs["force_n"].to_numpy(), m.pairs["side"].to_numpy()
    g = pr.perturbed_forces(f, side, seed=3)
    for s in ("inboard", "outboard"):
        assert g[side == s].sum() == pytest.approx(f[side == s].sum(), rel=1e-12)
    assert np.all(g[f == 0] == 0) and not np.allclose(g, f)


def test_projected_sample_matches_direct_solve():
    pm = pr.ProbabilityModel()
    m = coupled_model()
    r = pr.sample_inputs(4, seed=1).iloc[3]
    Ks, M = pad_modulus_structure(m, r["pad_E"])
    f = pr.perturbed_forces(pm.forces, pm.sides, int(r["seed"]))
    K = (Ks + (r["ks"] - m.options.ks) * support_derivative(m)
         + assemble_interface(m.interface_dofs, f / m.options.ftot * r["kc"], r["mu"],
                              m.pairs["side"].to_numpy(), m.n_dof))
    sd, _ = complex_modes(K, M, None, 2000.0, 11000.0, vectors=False)
    sp_, _ = pm((r["mu"], r["kc"], r["ks"], int(r["level"]), int(r["seed"])))
    assert sd.size == sp_.size
    assert np.any(sd.real > 1e-6 * np.abs(sd))
    for x in sd:
        y = sp_[np.argmin(np.abs(sp_ - x))]
        assert abs(y.real - x.real) < 0.5 and abs(y.imag - x.imag) < 1e-4 * x.imag
