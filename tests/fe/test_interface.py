"""Verification of the friction interface element (thesis §3.5.1, eqs 3.17/3.18)."""

import numpy as np
import pytest
import scipy.sparse as sp

from squeal.fe.elements.interface import (
    assemble_interface,
    friction_part,
    interface_stiffness,
    normal_part,
    side_sign,
    thesis_force_matrix,
)

K = 3.5e8  # N/m, the deck's KC = 350 MN/m (Appendix II, STABILITY)
MU = 0.4  # thesis baseline friction coefficient (§7.2)


def test_thesis_matrices_term_by_term():
    """K_r as printed: eq 3.17 (outboard) and 3.18 (inboard), DOFs (y1, z1, y2, z2)."""
    mk, k = MU * K, K
    eq317 = np.array(
        [[0, -mk, 0, mk], [0, -k, 0, k], [0, mk, 0, -mk], [0, k, 0, -k]], float
    )
    eq318 = np.array(
        [[0, mk, 0, -mk], [0, -k, 0, k], [0, -mk, 0, mk], [0, k, 0, -k]], float
    )
    np.testing.assert_array_equal(thesis_force_matrix(K, MU, "outboard")[0], eq317)
    np.testing.assert_array_equal(thesis_force_matrix(K, MU, "inboard")[0], eq318)


def test_forces_match_the_written_equations():
    """Force = K_r u reproduces the written normal/friction force laws."""
    rng = np.random.default_rng(0)
    y1, z1, y2, z2 = rng.normal(size=4)
    u = np.array([y1, z1, y2, z2])
    f = thesis_force_matrix(K, MU, "outboard")[0] @ u
    fz1 = -K * (z1 - z2)
    fz2 = K * (z1 - z2)
    np.testing.assert_allclose(f, [MU * fz1, fz1, MU * fz2, fz2], rtol=1e-14)
    f = thesis_force_matrix(K, MU, "inboard")[0] @ u
    # inboard: normal laws identical, friction = -mu x normal force
    np.testing.assert_allclose(f, [-MU * fz1, fz1, -MU * fz2, fz2], rtol=1e-14)


@pytest.mark.parametrize("side", ["outboard", "inboard"])
def test_stiffness_is_minus_Kr_and_splits(side):
    """Stiffness added to K is -K_r = normal (symmetric, PSD) + friction (unsymmetric)."""
    ke = interface_stiffness(K, MU, side)[0]
    np.testing.assert_array_equal(ke, -thesis_force_matrix(K, MU, side)[0])
    kn = normal_part(K)[0]
    kf = friction_part(K, MU, side)[0]
    np.testing.assert_array_equal(ke, kn + kf)
    # normal part: a positive spring between z1 and z2
    np.testing.assert_array_equal(kn, kn.T)
    assert kn[1, 1] == K and kn[3, 3] == K and kn[1, 3] == -K
    assert np.all(np.linalg.eigvalsh(kn) >= -1e-6 * K)
    # friction part: only rows y1, y2 and columns z1, z2; sign per side
    s = side_sign(side)
    assert kf[0, 1] == s * MU * K and kf[0, 3] == -s * MU * K
    assert kf[2, 1] == -s * MU * K and kf[2, 3] == s * MU * K
    assert np.count_nonzero(kf) == 4
    assert not np.allclose(kf, kf.T)


def test_vectorised_over_pairs():
    k = np.array([1e8, 2e8, 3e8])
    mu = np.array([0.1, 0.4, 0.0])
    sides = np.array([1, -1, 1])
    ke = interface_stiffness(k, mu, sides)
    assert ke.shape == (3, 4, 4)
    for i in range(3):
        np.testing.assert_array_equal(
            ke[i], interface_stiffness(k[i], mu[i], int(sides[i]))[0]
        )


def _global_case():
    rng = np.random.default_rng(1)
    n_dof = 60
    dofs = np.array(
        [[0, 1, 20, 21], [2, 3, 22, 23], [0, 1, 40, 41], [4, 5, 24, 25], [4, 5, 44, 45]]
    )
    sides = np.array(["outboard", "outboard", "inboard", "outboard", "inboard"])
    # integer stiffnesses (N/m) so that sums below are exact in floating point
    k = rng.integers(10_000_000, 500_000_000, size=len(dofs)).astype(float)
    return n_dof, dofs, sides, k


def test_assembled_unsymmetric_part_is_exactly_friction():
    n_dof, dofs, sides, k = _global_case()
    a = sp.random(n_dof, n_dof, density=0.1, random_state=2)
    a.data = np.round(a.data * 1e6)  # integer entries: exact arithmetic below
    K_struct = (a + a.T + sp.identity(n_dof) * 1e9).tocsr()  # symmetric structure
    mu = 0.375  # exactly representable, so mu*k is exact
    K_int = assemble_interface(dofs, k, mu, sides, n_dof)
    K_fric = assemble_interface(dofs, k, mu, sides, n_dof, part="friction")
    K_norm = assemble_interface(dofs, k, mu, sides, n_dof, part="normal")
    Kg = (K_struct + K_int).toarray()
    # the unsymmetric part of the global stiffness is exactly the friction part's
    np.testing.assert_array_equal(Kg - Kg.T, (K_fric - K_fric.T).toarray())
    # removing the friction contributions leaves an exactly symmetric matrix
    rest = Kg - K_fric.toarray()
    np.testing.assert_array_equal(rest, rest.T)
    np.testing.assert_array_equal(K_int.toarray(), (K_norm + K_fric).toarray())
    # duplicate disc DOFs (one disc node coupled to both pads) are summed
    assert K_norm[1, 1] == pytest.approx(k[0] + k[2], rel=1e-15)


def test_assembled_term_by_term():
    n_dof, dofs, sides, k = _global_case()
    K_int = assemble_interface(dofs, k, MU, sides, n_dof).toarray()
    ref = np.zeros((n_dof, n_dof))
    for d, kk, s in zip(dofs, k, sides):
        ref[np.ix_(d, d)] -= thesis_force_matrix(kk, MU, s)[0]
    np.testing.assert_allclose(K_int, ref, rtol=1e-15, atol=0)


def test_mu_zero_gives_symmetric_matrix():
    n_dof, dofs, sides, k = _global_case()
    K0 = assemble_interface(dofs, k, 0.0, sides, n_dof).toarray()
    np.testing.assert_array_equal(K0, K0.T)
    assert assemble_interface(dofs, k, 0.0, sides, n_dof, part="friction").nnz == 0


@pytest.mark.parametrize(
    "kwargs, match",
    [
        (dict(k=-1.0), "k"),
        (dict(mu=-0.1), "mu"),
        (dict(mu=np.nan), "mu"),
        (dict(side="left"), "side"),
        (dict(part="all"), "part"),
        (dict(n_dof=3), "dofs"),
    ],
)
def test_bad_input(kwargs, match):
    args = dict(dofs=np.array([[0, 1, 2, 3]]), k=1e8, mu=0.3, side="outboard", n_dof=8)
    args.update(kwargs)
    with pytest.raises(ValueError, match=match):
        assemble_interface(**args)


def test_absent_dof_is_dropped():
    """-1 (e.g. a disc UY that is no master DOF): its row and column vanish."""
    full = assemble_interface(np.array([[0, 1, 2, 3]]), K, MU, "outboard", 4).toarray()
    part = assemble_interface(np.array([[-1, 1, 2, 3]]), K, MU, "outboard", 4).toarray()
    keep = [1, 2, 3]
    np.testing.assert_array_equal(part[np.ix_(keep, keep)], full[np.ix_(keep, keep)])
    assert not part[0].any() and not part[:, 0].any()
    with pytest.raises(ValueError, match="dofs"):
        assemble_interface(np.array([[-2, 1, 2, 3]]), K, MU, "outboard", 4)


def test_repeated_dof_in_pair_rejected():
    with pytest.raises(ValueError, match="dofs"):
        assemble_interface(np.array([[0, 1, 1, 3]]), 1e8, 0.3, "outboard", 8)
