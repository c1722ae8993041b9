"""The thesis pad on the rigid disc face (squeal.thesis.pad_contact, thesis Ch 5).

Checks that hold by statics or by the structure of the problem, whatever the
mesh details: force and moment equilibrium of the pad, no tension, linearity in
the line pressure, the direction of the friction shift, and the error paths.
(The comparison with the thesis's numbers belongs to the Ch 5 notebook.)
"""

import numpy as np
import pandas as pd
import pytest

from squeal.io import deck
from squeal.solve.lcp import ContactError
from squeal.thesis import pad_contact as _pad_contact
from squeal.thesis.pad_contact import piston_area, thesis_pad_contact


@pytest.fixture(scope="module")
def inboard():
    return {mu: thesis_pad_contact("inboard", mu=mu) for mu in (0.0, 0.4)}


def test_result_shape_and_equilibrium(inboard):
    r = inboard[0.4]
    F = r.normal_forces
    assert isinstance(F, pd.Series) and F.index.name == "node"
    np.testing.assert_array_equal(F.index, deck.friction_face_nodes("inboard"))
    assert F.size == 53
    P = 10 * 1e5 * piston_area()
    assert r.applied_load == pytest.approx(1734.9, rel=1e-12)  # FTOT of the STABILITY deck
    assert F.sum() == pytest.approx(P, rel=1e-9) and abs(r.equilibrium_error) < 1e-9
    assert F.min() >= -1e-8 * P  # no tension
    assert (F[~r.in_contact] == 0).all() and (F[r.in_contact] > 0).all()
    assert 0 < r.n_contact < 53  # partial contact, as the thesis reports
    assert r.result.n_rigid_modes == 3  # normal translation and two tilts: held by contact only
    assert r.result.complementarity_residual < 1e-9 and r.result.equilibrium_residual < 1e-9


@pytest.mark.parametrize("mu", [0.0, 0.4])
def test_moment_equilibrium_about_the_back_face(inboard, mu):
    """The abutment reactions act in the back-face plane (z = 0) and in-plane, so about
    in-plane axes through that plane only the piston forces (z = 0), the contact forces
    and the friction forces (both at the friction face, z = h) have moments:
    sum_contact (y, -x) N + h sum mu N (-e_theta_y, e_theta_x) = sum_load (y, -x) f_load."""
    r = inboard[mu]
    d = deck.pad_deck("inboard")
    face = r.normal_forces.index.to_numpy()
    xyz = d.xyz(face)
    h = deck.z_layout()["inboard_friction_face"] - deck.z_layout()["inboard_back"]
    N = r.normal_forces.to_numpy()  # the disc pushes the pad in -z
    th = np.radians(r.theta_deg.to_numpy())
    Ft = mu * N[:, None] * np.column_stack([-np.sin(th), np.cos(th)])
    springs = d.springs
    load_nodes = springs.loc[springs["role"] == "support (piston)", "pad_node"].to_numpy()
    xl = d.xyz(load_nodes)
    fl = r.applied_load / load_nodes.size  # +z on the back face
    # moment components (Mx, My) of forces (Fx, Fy, Fz) at (x, y, z): (y Fz - z Fy, z Fx - x Fz)
    Mx = np.sum(xyz[:, 1] * -N - h * Ft[:, 1]) + np.sum(xl[:, 1] * fl)
    My = np.sum(h * Ft[:, 0] - xyz[:, 0] * -N) + np.sum(-xl[:, 0] * fl)
    scale = r.applied_load * 0.1
    assert abs(Mx) < 1e-9 * scale and abs(My) < 1e-9 * scale


def test_friction_shifts_load_to_the_leading_edge(inboard):
    c = {mu: float((r.normal_forces * r.theta_deg).sum() / r.normal_forces.sum())
         for mu, r in inboard.items()}
    assert c[0.4] < c[0.0] - 1.0  # centre of pressure moves by more than 1 degree
    lead = inboard[0.4].theta_deg < 6
    assert inboard[0.4].normal_forces[lead].sum() > inboard[0.0].normal_forces[lead].sum()


def test_linear_in_pressure(inboard):
    r1 = thesis_pad_contact("inboard", mu=0.4, pressure_bar=1.0)
    assert (r1.in_contact == inboard[0.4].in_contact).all()
    np.testing.assert_allclose(10 * r1.normal_forces, inboard[0.4].normal_forces, rtol=1e-9, atol=1e-9)


@pytest.mark.parametrize("abutment", ["leading", "trailing"])
def test_abutments_and_outboard_balance(abutment):
    r = thesis_pad_contact("inboard", mu=0.4, abutment=abutment)
    assert r.normal_forces.sum() == pytest.approx(r.applied_load, rel=1e-9)
    assert r.normal_forces.min() >= 0


def test_outboard_paw_load():
    r = thesis_pad_contact("outboard", mu=0.4, pressure_bar=5.0)
    assert r.normal_forces.index[0] == 14012
    assert r.normal_forces.sum() == pytest.approx(r.applied_load, rel=1e-9)
    assert r.applied_load == pytest.approx(1734.9 / 2, rel=1e-12)
    assert 0 < r.n_contact < 53


def test_public_name_is_reexported():
    assert _pad_contact.thesis_pad_contact is thesis_pad_contact


@pytest.mark.parametrize(
    "kwargs, match",
    [
        (dict(side="middle"), "side"),
        (dict(abutment="none"), "abutment"),
        (dict(pressure_bar=-1.0), "pressure_bar"),
        (dict(pressure_bar=0.0), "pressure_bar"),
        (dict(mu=-0.1), "mu"),
        (dict(mu=1.0), "mu"),
        (dict(friction_modulus_pa=0.0), "friction_modulus_pa"),
    ],
)
def test_bad_input(kwargs, match):
    with pytest.raises(ValueError, match=match):
        thesis_pad_contact(**kwargs)


def test_non_convergence_is_reported():
    with pytest.raises(ContactError, match="did not converge"):
        thesis_pad_contact("inboard", mu=0.4, max_iter=1)
