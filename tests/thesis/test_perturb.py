"""Round-off robustness (issue 17): the checked decisions survive noise and reordering.

The episode tables, thesis letters, orders and convergence families that the book
prints are rebuilt from sweeps whose reduced K and M carry symmetric relative noise
of 1e-10 (fixed seeds) and whose basis coordinates are permuted; the printed text
must be identical.  The BLAS-state variant (kernel, threads) is
``tests/book/test_blas_states.py``.
"""

import numpy as np
import pytest

from squeal.chapters.beyond import convergence as cv
from squeal.thesis import coupled_analysis as ca
from squeal.thesis import letters
from squeal.thesis.coupled import coupled_model
from squeal.thesis.perturb import perturbed_sweep

VARIANTS = [dict(rel=1e-10, seed=1, permute=False), dict(rel=1e-10, seed=2, permute=True),
            dict(rel=0.0, seed=3, permute=True)]
pytestmark = pytest.mark.usefixtures("no_table_cache")   # every table recomputed here
PRINTED = ["p_first", "p_last", "n_points", "f_at_max_hz", "max_sigma_ansys", "ambiguous_start",
           "ambiguous_end"]


def _episode_text(sw, ks_mn):
    ep = ca.unstable_episodes(sw)
    lab = {x.row: (m, x.ambiguous) for m, x in letters.label_episodes(ep, ks_mn).items()
           if x.row is not None}
    ep = ep.assign(letter=[lab.get(j, ("", False)) for j in range(len(ep))],
                   significant=letters.significance(ep["max_sigma_ansys"]))
    return ep[PRINTED + ["letter", "significant"]].round({"f_at_max_hz": 0, "max_sigma_ansys": 1}).to_string()


def _level_text(m, sw, level, ks_mn):
    d = cv.families_of(m, sw, level, ks_mn)
    return d.drop(columns=["seconds"]).round({"f_at_max_hz": 0, "f_mid_hz": 0,
                                              "max_sigma_ansys": 1}).to_string()


@pytest.mark.parametrize("level", [(1, 1), (2, 1)])
def test_convergence_level_survives_noise_and_reordering(level):
    """Level L1 (disc x2) is the knife edge of the old tracker (two readings 0.03 apart in MAC)."""
    m = cv.level_model(level, 24.0)
    base = ca.sweep_kc(model=m)
    want_ep, want_lv = _episode_text(base, 24.0), _level_text(m, base, level, 24.0)
    for v in VARIANTS:
        sw = perturbed_sweep(m, **v)
        assert _episode_text(sw, 24.0) == want_ep, v
        assert _level_text(m, sw, level, 24.0) == want_lv, v


@pytest.mark.parametrize("ks_mn", [2.4, 24.0, 240.0])
def test_ch7_episodes_survive_noise_and_reordering(ks_mn):
    m = coupled_model(ks=ks_mn * 1e6)
    want = _episode_text(ca.sweep_kc(model=m), ks_mn)
    for v in VARIANTS:
        assert _episode_text(perturbed_sweep(m, **v), ks_mn) == want, v


def test_the_perturbation_is_real():
    """A noise of 1e-4 moves the eigenvalues visibly (the check above is not vacuous)."""
    m = coupled_model()
    a = ca.sweep_kc(model=m).table["sigma"].to_numpy()
    b = perturbed_sweep(m, rel=1e-4, seed=0).table["sigma"].to_numpy()
    assert a.shape == b.shape and np.max(np.abs(a - b)) > 1e-3
    with pytest.raises(ValueError, match="rel"):
        perturbed_sweep(m, rel=0.5)


def test_the_l1_knife_edge_is_marked_ambiguous():
    """The continuation at K_c 350 -> 400 MN/m on L1 is cut and both sides are marked."""
    m = cv.level_model((2, 1), 24.0)
    ep = ca.unstable_episodes(ca.sweep_kc(model=m))
    cut_end = ep[ep["ambiguous_end"] & np.isclose(ep["p_last"], 350e6)]
    cut_start = ep[ep["ambiguous_start"] & np.isclose(ep["p_first"], 400e6)]
    assert len(cut_end) >= 1 and len(cut_start) == 1


@pytest.mark.parametrize("ks_mn", [2.4, 24.0, 240.0])
def test_no_eigenvalue_sits_near_the_instability_threshold(ks_mn):
    """Stable or unstable is decided far from the threshold: no sigma within a factor 100 of it.

    (The threshold is 1e-6 |s|; a split coalescence under round-off moves sigma by about
    1e-8 |s|, a genuine instability of the thesis is at least 1.3e-4 |s|.)
    """
    t = ca.sweep_kc(model=coupled_model(ks=ks_mn * 1e6)).table
    r = t["sigma"] / t["sigma_thr"]
    assert not ((r > 0.01) & (r < 100)).any()
    ep = ca.unstable_episodes(ca.sweep_kc(model=coupled_model(ks=ks_mn * 1e6)))
    assert (letters.significance(ep["max_sigma_ansys"]) != "ambiguous").all()


def test_ch8_mu_sweep_episodes_survive_noise_and_reordering():
    """The §8.3 sweep (mu 0-0.7 at K_c = 300 MN/m): the Ch 8 episodes use the same linking rule."""
    mu = np.round(np.arange(0.0, 0.7001, 0.025), 3)
    m = coupled_model(kc=300e6)
    want = ca.unstable_episodes(ca.sweep_mu(mu, model=m))[PRINTED].round(
        {"f_at_max_hz": 0, "max_sigma_ansys": 1}).to_string()
    for v in VARIANTS:
        got = ca.unstable_episodes(perturbed_sweep(m, mu, param="mu", **v))[PRINTED].round(
            {"f_at_max_hz": 0, "max_sigma_ansys": 1}).to_string()
        assert got == want, v
