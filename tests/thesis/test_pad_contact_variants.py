"""Labelled variants of the Chapter 5 pad contact model (squeal.thesis.pad_contact_variants)."""

import numpy as np
import pytest

from squeal.chapters.ch5 import tables as T
from squeal.thesis.pad_contact import thesis_pad_contact
from squeal.thesis.pad_contact_variants import pad_contact_variant


@pytest.mark.parametrize("side, mu, abutment", [("inboard", 0.4, "both"), ("outboard", 0.0, "leading")])
def test_defaults_are_the_faithful_model(side, mu, abutment):
    a = thesis_pad_contact(side, mu=mu, abutment=abutment)
    b = pad_contact_variant(side, mu, abutment=abutment)
    np.testing.assert_allclose(b.normal_forces, a.normal_forces, rtol=0, atol=1e-9)
    assert (b.in_contact == a.in_contact).all()


def test_gap_elements_converge_to_the_exact_solution():
    t = T.penalty_convergence(factors=(10, 100, 1000))
    e = t["max_diff_rel"].to_numpy()
    assert e[-1] < 1e-3
    np.testing.assert_allclose(e[:-1] / e[1:], 10, rtol=0.3)  # error ~ 1/k


def test_uniform_initial_gap_changes_no_force():
    """Only contact holds the pad normal to the disc: a uniform gap just translates it."""
    k = 100 * T.column_stiffness()
    a = pad_contact_variant("inboard", 0.4, penalty=k)
    b = pad_contact_variant("inboard", 0.4, penalty=k, gap=10e-6)
    np.testing.assert_allclose(b.normal_forces, a.normal_forces, rtol=0, atol=1e-6)
    dz = (b.displacements["uz"] - a.displacements["uz"]).to_numpy()
    np.testing.assert_allclose(dz, dz[0], atol=1e-12)  # a rigid translation
    assert abs(dz[0]) == pytest.approx(10e-6, rel=1e-6)


def test_poisson_and_ear_variants_change_the_forces():
    base = T.solve("inboard", 0.4).normal_forces
    nu = pad_contact_variant("inboard", 0.4, nu=0.3)
    thr = pad_contact_variant("inboard", 0.4, abutment_levels="through")
    for r in (nu, thr):
        assert r.normal_forces.sum() == pytest.approx(1734.9, rel=1e-9)
        assert np.abs(r.normal_forces - base).max() > 1.0


@pytest.mark.parametrize(
    "kwargs, match",
    [
        (dict(nu=0.5), "nu"),
        (dict(extra_shapes="bogus"), "extra_shapes"),
        (dict(penalty=0.0), "penalty"),
        (dict(penalty=1e9, gap=-1e-6), "gap"),
        (dict(gap=1e-6), "gap"),
        (dict(abutment_levels="top"), "abutment_levels"),
        (dict(side="middle"), "side"),
        (dict(mu=1.2), "mu"),
    ],
)
def test_bad_input(kwargs, match):
    with pytest.raises(ValueError, match=match):
        pad_contact_variant(**kwargs)


@pytest.mark.parametrize("kw, exc, match", [
    (dict(nu=0.5), ValueError, r"nu \(Poisson's ratio\) must lie in \[0, 0.5\)"),
    (dict(nu="0.3"), TypeError, "nu"),
    (dict(extra_shapes="wilson"), ValueError, "extra_shapes must be one of"),
    (dict(penalty=0.0), ValueError, "penalty"),
    (dict(penalty="stiff"), TypeError, "penalty"),
    (dict(penalty=1e9, gap=-1e-6), ValueError, "gap"),
    (dict(abutment_levels="all"), ValueError, "abutment_levels must be one of"),
])
def test_bad_variant_options_follow_the_io_checks_rules(kw, exc, match):
    with pytest.raises(exc, match=match):
        pad_contact_variant("inboard", **kw)
