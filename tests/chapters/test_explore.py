"""The live stability explorer, driven programmatically (as a reader moving its controls).

The eigenvalues drawn on its s-plane (read back from the figure's artists) must be those of
``coupled_model(...).complex_modes(..., method='projected')`` at the controls' values (the
same basis: equal to round-off) and within the package's stated projection tolerance of the
direct solve (0.1 1/s in sigma, :meth:`squeal.brake.model.BrakeModel.basis`).
"""

import numpy as np
import pytest

import squeal
from squeal.chapters.explore import explore
from squeal.thesis import coupled_analysis as ca

BAND = ca.BAND_HZ


def _sorted(s):
    return s[np.lexsort((s.real, s.imag))]


@pytest.fixture(scope="module")
def ex():
    return explore(kc_mn=300.0, mu=0.4)


def _reference(kc, mu, method):
    """The model's eigenvalues in the explorer's solved band (its basis: 3 x 12 kHz), shown band."""
    s, _ = squeal.coupled_model(kc=kc, mu=mu).complex_modes(*ca.TRACK_BAND_HZ, method=method,
                                                             vectors=False)
    f = s.imag / (2 * np.pi)
    return _sorted(s[(f >= BAND[0]) & (f <= BAND[1])])


@pytest.mark.parametrize("kc_mn, mu", [(150.0, 0.4), (420.0, 0.4), (420.0, 0.55)])
def test_plotted_eigenvalues_are_the_models(ex, kc_mn, mu):
    ex.controls["kc"].value = kc_mn
    ex.controls["mu"].value = mu
    shown = ex.plotted_eigenvalues()
    proj = _reference(kc_mn * 1e6, mu, "projected")
    assert shown.size == proj.size
    np.testing.assert_allclose(shown, proj, rtol=1e-9, atol=1e-6)
    direct = _reference(kc_mn * 1e6, mu, "direct")
    assert direct.size == shown.size
    assert np.max(np.abs(shown.real - direct.real)) < 0.1
    assert np.max(np.abs(shown.imag - direct.imag) / direct.imag) < 1e-4


def test_letters_follow_the_one_labelling_rule(ex):
    """At K_c = 150 MN/m on the thesis model the s-plane names A and B (Ch 7), nowhere else."""
    ex.controls["mu"].value = 0.4
    ex.controls["kc"].value = 150.0
    labels = {text for text, _ in ex.controls["mode"].options if "(" in text}
    assert any(t.endswith("(A)") for t in labels) and any(t.endswith("(B)") for t in labels)
    ex.controls["mu"].value = 0.45                  # not the thesis's mu: no letters
    assert ex.letters == {}


def test_mode_selection_redraws_and_reports_shares(ex):
    before = ex.mode_figure.value
    opts = ex.controls["mode"].options
    ex.controls["mode"].value = opts[-1][1]
    assert ex.mode_figure.value != before
    assert "energy" in ex.mode_text.value


def test_structural_change_rebuilds(ex):
    n = len(ex.timings)
    ex.controls["ks"].value = 240.0
    assert ex.live.structure.ks == pytest.approx(240e6)
    assert len(ex.timings) == n + 1 and "error" not in ex.status.value
    ex.controls["ks"].value = 24.0


def test_unknown_control_is_refused():
    with pytest.raises(ValueError, match="unknown control"):
        explore(kc=300.0)
