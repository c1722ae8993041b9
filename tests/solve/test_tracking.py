"""Mode tracking across sweeps: crossings, coalescence (flutter), band entry/exit."""

import numpy as np
import pytest

from squeal.physics.lumped import HoffmannModel
from squeal.solve.cea import complex_modes
from squeal.solve.projection import LinearFamily
from squeal.solve.sweeps import sweep
from squeal.solve.tracking import branch_summary, mac_matrix, track_modes


def _sorted_point(omegas, vectors):
    """Eigenpairs of one sweep point, sorted by omega as complex_modes returns them."""
    s = 1j * np.asarray(omegas, float)
    V = np.asarray(vectors, complex)
    order = np.argsort(s.imag, kind="stable")
    return s[order], V[:, order]


def _branch_of_shape(labels, modes, shape):
    """Label carrying the given shape at each point (MAC > 0.99)."""
    out = []
    for lab, (s, V) in zip(labels, modes):
        mac = mac_matrix(shape[:, None], V)[0]
        out.append(lab[np.argmax(mac)] if mac.max() > 0.99 else None)
    return out


def test_mac_properties():
    rng = np.random.default_rng(0)
    A = rng.normal(size=(6, 3)) + 1j * rng.normal(size=(6, 3))
    mac = mac_matrix(A, A * np.exp(0.7j) * 3.0)
    np.testing.assert_allclose(np.diag(mac), 1.0)
    assert np.all((mac >= 0) & (mac <= 1 + 1e-12))
    e = np.eye(4)
    np.testing.assert_allclose(mac_matrix(e, e), np.eye(4))


@pytest.mark.parametrize("hit_crossing", [False, True])
def test_crossing_of_orthogonal_branches(hit_crossing):
    """Two branches cross without veering; a third stays apart. Labels follow shapes."""
    p = np.linspace(0.0, 1.0, 11 if hit_crossing else 12)  # 11 points hit p = 0.5 exactly
    e = np.eye(5)
    modes = []
    for x in p:
        w = [1.0 + x, 2.0 - x, 3.0]
        vecs = np.stack([e[0] + 0.1 * e[3], e[1] + 0.1 * e[4], e[2]], axis=1)
        if np.isclose(w[0], w[1]):  # exact degeneracy: any basis of the pair is valid
            a, b = vecs[:, 0].copy(), vecs[:, 1].copy()
            vecs[:, 0], vecs[:, 1] = (a + b) / np.sqrt(2), (a - b) / np.sqrt(2)
        modes.append(_sorted_point(w, vecs))
    labels = track_modes(modes)
    la = _branch_of_shape(labels, modes, e[0] + 0.1 * e[3])
    lb = _branch_of_shape(labels, modes, e[1] + 0.1 * e[4])
    # away from the degenerate point each shape keeps one label, and they differ
    la = [v for v in la if v is not None]
    lb = [v for v in lb if v is not None]
    assert len(set(la)) == 1 and len(set(lb)) == 1 and la[0] != lb[0]
    assert len(la) >= len(p) - 1
    # no branch is born or lost: three labels in all
    assert sorted(set(np.concatenate(labels))) == [0, 1, 2]
    # the positions in the frequency-sorted list swap, the labels do not
    assert labels[0][0] == labels[-1][1]


def test_crossing_through_sweep_of_a_real_system():
    """diag stiffness with crossing frequencies, solved by complex_modes in a sweep."""
    K0 = np.diag([1.0, 4.0, 9.0])
    K1 = np.diag([3.0, -2.0, 0.0])
    fam = LinearFamily(K0, K1, np.eye(3))
    r = sweep(fam, np.linspace(0.0, 1.0, 9))
    t = r.table
    assert sorted(t["branch"].unique()) == [0, 1, 2]
    # branch 0 starts as the lowest mode (omega = 1) and must end at omega = 2
    b0 = t[t["branch"] == 0].sort_values("point")
    np.testing.assert_allclose(b0["omega"].iloc[-1], 2.0, rtol=1e-12)
    b1 = t[t["branch"] == 1].sort_values("point")
    np.testing.assert_allclose(b1["omega"].iloc[-1], np.sqrt(2.0), rtol=1e-12)
    assert not t["unstable"].any() and r.unstable_branches().empty


def test_coalescence_flutter_partner_identified():
    h = HoffmannModel()
    mus = np.linspace(0.0, 0.6, 25)
    fam = LinearFamily(h.K(0.0), h.K(1.0) - h.K(0.0), h.M)
    r = sweep(fam, mus)
    t = r.table
    assert sorted(t["branch"].unique()) == [0, 1]  # no spurious branches at the merge
    assert all(len(g) == len(mus) for _, g in t.groupby("branch"))
    ub = r.unstable_branches()
    assert len(ub) == 1
    row = ub.iloc[0]
    other = 1 - int(row["branch"])
    assert int(row["partner"]) == other
    # onset between the sweep points that bracket the closed form
    step = mus[1] - mus[0]
    assert abs(row["onset_param"] - h.mu_crit) < step
    # below the onset the two branches are distinct; above they share omega
    b = {k: g.set_index("point") for k, g in t.groupby("branch")}
    below = mus < h.mu_crit
    gap = np.abs(b[0]["omega"].to_numpy() - b[1]["omega"].to_numpy())
    assert np.all(gap[below] > 1e-6) and np.all(gap[~below] < 1e-9)
    # the unstable branch stays unstable (labels do not flip after the merge)
    u = b[int(row["branch"])]["sigma"].to_numpy()
    assert np.all(u[~below] > 0)
    # the stable partner is its mirror image
    np.testing.assert_allclose(b[other]["sigma"].to_numpy()[~below], -u[~below], rtol=1e-9)


def test_branches_entering_and_leaving_the_band():
    """Frequencies rise with p through a fixed band: new labels enter, old ones end."""
    n = 8
    K0 = np.diag((np.arange(1, n + 1) * 1000.0 * 2 * np.pi) ** 2)
    fam = LinearFamily(K0, K0, np.eye(n))  # omega = omega0 sqrt(1 + p)
    values = np.linspace(0.0, 1.5, 16)
    r = sweep(fam, values, fmin_hz=2500.0, fmax_hz=6500.0)
    t = r.table
    for lab, g in t.groupby("branch"):
        pts = g["point"].to_numpy()
        assert np.all(np.diff(pts) == 1)  # each branch is one contiguous run
        f0 = g["f_hz"].to_numpy() / np.sqrt(1 + g["param"].to_numpy())
        np.testing.assert_allclose(f0, f0[0], rtol=1e-10)  # one physical mode per label
    assert t["branch"].nunique() == len(np.unique(np.round(
        t["f_hz"] / np.sqrt(1 + t["param"].astype(float)))))


def test_tracking_skips_failed_points():
    e = np.eye(2)
    m1 = _sorted_point([1.0, 2.0], e)
    m2 = _sorted_point([1.05, 1.95], e)
    labels = track_modes([m1, None, m2])
    assert labels[1] is None
    np.testing.assert_array_equal(labels[0], labels[2])


def test_branch_summary_columns():
    h = HoffmannModel()
    fam = LinearFamily(h.K(0.0), h.K(1.0) - h.K(0.0), h.M)
    r = sweep(fam, [0.1, 0.2, 0.4, 0.5])
    bs = branch_summary(r.table)
    for c in ("branch", "unstable", "onset_param", "partner", "max_sigma",
              "f_hz_at_max_sigma"):
        assert c in bs.columns
    assert bs["unstable"].sum() == 1
    s, _ = complex_modes(h.K(0.5), h.M)
    assert bs["max_sigma"].max() == pytest.approx(s.real.max(), rel=1e-12)
