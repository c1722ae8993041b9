"""Verification of the frictional unilateral contact solver (squeal.solve.lcp, thesis Ch 5).

Every problem here has an answer derived by hand (beam theory, statics) or by
an independent method (brute-force enumeration of contact sets, the penalty
gap-element solver), so the solver can fail each check.
"""

import itertools

import numpy as np
import pytest
import scipy.sparse as sp

from squeal.solve.lcp import ContactError, ContactResult, solve_contact, solve_contact_penalty, solve_lcp

# ---------------------------------------------------------------------------
# small structural models written here, independent of the package
# ---------------------------------------------------------------------------


def beam_stiffness(EI, l):
    """Euler-Bernoulli beam element, DOFs (v1, th1, v2, th2)."""
    return EI / l**3 * np.array(
        [[12, 6 * l, -12, 6 * l], [6 * l, 4 * l**2, -6 * l, 2 * l**2],
         [-12, -6 * l, 12, -6 * l], [6 * l, 2 * l**2, -6 * l, 4 * l**2]]
    )


def frame_stiffness(EA, EI, x1, x2):
    """2-D frame element (axial bar + Euler-Bernoulli beam), global DOFs (u, v, th) x 2."""
    d = np.asarray(x2, float) - np.asarray(x1, float)
    l = np.hypot(*d)
    c, s = d / l
    k = np.zeros((6, 6))
    k[np.ix_([0, 3], [0, 3])] = EA / l * np.array([[1, -1], [-1, 1]])
    k[np.ix_([1, 2, 4, 5], [1, 2, 4, 5])] = beam_stiffness(EI, l)
    T = np.zeros((6, 6))
    rot = np.array([[c, s, 0], [-s, c, 0], [0, 0, 1]])
    T[:3, :3] = T[3:, 3:] = rot
    return T.T @ k @ T


def assemble_frame(nodes, elems, EA, EI):
    n = 3 * len(nodes)
    K = np.zeros((n, n))
    for e, (i, j) in enumerate(elems):
        ea = EA[e] if np.ndim(EA) else EA
        ei = EI[e] if np.ndim(EI) else EI
        dofs = [3 * i, 3 * i + 1, 3 * i + 2, 3 * j, 3 * j + 1, 3 * j + 2]
        K[np.ix_(dofs, dofs)] += frame_stiffness(ea, ei, nodes[i], nodes[j])
    return K


def eliminate(K, f, fixed):
    """Remove fixed DOFs; return reduced K (sparse), f, and map old DOF -> new DOF."""
    n = K.shape[0]
    keep = np.setdiff1d(np.arange(n), fixed)
    new = -np.ones(n, int)
    new[keep] = np.arange(keep.size)
    return sp.csr_matrix(K[np.ix_(keep, keep)]), f[keep], new, keep


# --- two-span continuous beam resting on three unilateral point supports ---
EI_B, L_B = 2.0e4, 1.2  # N m^2, m (span length)


def two_span_beam(n_per_span=2):
    ne = 2 * n_per_span
    le = 2 * L_B / ne
    n = 2 * (ne + 1)
    K = np.zeros((n, n))
    for e in range(ne):
        d = [2 * e, 2 * e + 1, 2 * e + 2, 2 * e + 3]
        K[np.ix_(d, d)] += beam_stiffness(EI_B, le)
    supports = np.array([0, n_per_span, 2 * n_per_span])  # nodes at x = 0, L, 2L
    return sp.csr_matrix(K), le, 2 * supports  # v DOFs of the supports


def udl(ne, le, w):
    """Consistent nodal loads of a downward UDL w (N/m) on a beam of ne elements."""
    f = np.zeros(2 * (ne + 1))
    fe = -w * np.array([le / 2, le**2 / 12, le / 2, -(le**2) / 12])
    for e in range(ne):
        f[2 * e : 2 * e + 4] += fe
    return f


# --- rigid-ish block on two contact points, dragged by the surface ---
def dragged_block(a=0.05, h=0.02, P=1000.0, extra_out_of_plane=False):
    """Frame block: legs 0-2 and 1-3 of height h at x = -a, +a, top beam 2-4-3;
    load P down at the top centre (node 4), abutment: u of node 4 fixed."""
    nodes = [(-a, 0.0), (a, 0.0), (-a, h), (a, h), (0.0, h)]
    elems = [(0, 2), (1, 3), (2, 4), (4, 3)]
    K = assemble_frame(nodes, elems, EA=2e8, EI=5e3)
    f = np.zeros(K.shape[0])
    f[3 * 4 + 1] = -P
    if extra_out_of_plane:  # an out-of-plane tangential DOF w at each contact node, on a spring
        kw = 3e7
        K = np.pad(K, ((0, 2), (0, 2)))
        K[15, 15] = K[16, 16] = kw
        f = np.pad(f, (0, 2))
    Kr, fr, new, keep = eliminate(K, f, [3 * 4])
    return Kr, fr, new, keep, K, f


# --- pad-like frame: stiff backplate beam on soft legs ("friction material") ---
def pad_frame(N=7, span=0.12, h=0.012, P=2000.0, load_node=2):
    x = np.linspace(0.0, span, N)
    nodes = [(xi, 0.0) for xi in x] + [(xi, h) for xi in x]  # 0..N-1 bottom, N..2N-1 top
    elems = [(j, N + j) for j in range(N)] + [(N + j, N + j + 1) for j in range(N - 1)]
    EA = [3e5] * N + [2e9] * (N - 1)
    EI = [2.0] * N + [4e2] * (N - 1)
    K = assemble_frame(nodes, elems, EA, EI)
    f = np.zeros(K.shape[0])
    f[3 * (N + load_node) + 1] = -P
    fixed = [3 * N]  # abutment: u of the top leading-edge node
    Kr, fr, new, keep = eliminate(K, f, fixed)
    normal = new[3 * np.arange(N) + 1]
    tangent = new[3 * np.arange(N)]
    return Kr, fr, normal, tangent


# ---------------------------------------------------------------------------
# frictionless problems with hand solutions
# ---------------------------------------------------------------------------


def test_spring_column_on_plane():
    """Three nodes in series (springs k) free in the vertical, resting on the plane:
    the whole load P reaches the bottom node; u = (0, -P/k, -2P/k)."""
    k, P = 2.5e6, 300.0
    K = sp.csr_matrix(k * np.array([[1.0, -1, 0], [-1, 2, -1], [0, -1, 1]]))
    res = solve_contact(K, [0, 0, -P], normal_dofs=[0], applied_normal_load=P)
    assert isinstance(res, ContactResult)
    assert res.n_rigid_modes == 1
    np.testing.assert_allclose(res.normal_forces, [P], rtol=1e-12)
    np.testing.assert_allclose(res.displacements, [0, -P / k, -2 * P / k], rtol=1e-10, atol=1e-18)
    assert res.in_contact.tolist() == [True]
    assert abs(res.normal_load_error) < 1e-12


def test_two_span_beam_udl_all_in_contact():
    """Continuous beam, two equal spans L, UDL w: reactions 3wL/8, 10wL/8, 3wL/8.
    (Hermite beam elements with consistent loads are exact at the nodes.)"""
    w = 5.0e3
    K, le, sup = two_span_beam()
    f = udl(4, le, w)
    res = solve_contact(K, f, sup, applied_normal_load=2 * w * L_B)
    np.testing.assert_allclose(res.normal_forces, np.array([3, 10, 3]) * w * L_B / 8, rtol=1e-10)
    assert res.in_contact.all() and res.n_rigid_modes == 2
    np.testing.assert_allclose(res.gaps, 0, atol=1e-15)
    assert res.iterations == 1  # "all in contact" is the starting guess and is right


def test_two_span_beam_point_load_lifts_far_support():
    """Point load P at mid-span of span AB.  With bilateral supports the reaction at C
    would be -3P/32 (tension); unilaterally C lifts off, the beam is simply supported
    on A, B (P/2 each) and the overhang BC rotates up by theta_B = P L^2 / (16 EI),
    so the gap at C opens to P L^3 / (16 EI)."""
    P = 4.0e3
    K, le, sup = two_span_beam()
    f = np.zeros(K.shape[0])
    f[2 * 1] = -P  # node 1 at x = L/2
    # the bilateral solution really has tension at C (so the test exercises lift-off)
    free = np.setdiff1d(np.arange(K.shape[0]), sup)
    Kd = K.toarray()
    u = np.zeros(K.shape[0])
    u[free] = np.linalg.solve(Kd[np.ix_(free, free)], f[free])
    reactions = (Kd @ u - f)[sup]
    np.testing.assert_allclose(reactions, np.array([13 / 32, 11 / 16, -3 / 32]) * P, rtol=1e-10)

    res = solve_contact(K, f, sup, applied_normal_load=P)
    assert res.in_contact.tolist() == [True, True, False]
    np.testing.assert_allclose(res.normal_forces, [P / 2, P / 2, 0], rtol=1e-10, atol=1e-9)
    assert res.gaps[2] == pytest.approx(P * L_B**3 / (16 * EI_B), rel=1e-10)
    assert res.iterations >= 2
    assert res.complementarity_residual < 1e-9


@pytest.mark.parametrize("frac, expect_B", [(0.4, 0.6 * 5 / 4), (1.5, 0.0)])
def test_initial_gap_at_middle_support(frac, expect_B):
    """UDL w on the two-span beam with an initial gap d at B.  As a simply supported
    span 2L the mid-point sags delta0 = 5 w L^4 / (24 EI) with flexibility
    L^3 / (6 EI); so R_B = (delta0 - d) 6 EI / L^3 if d < delta0, else B stays open
    with gap d - delta0."""
    w = 5.0e3
    K, le, sup = two_span_beam()
    f = udl(4, le, w)
    delta0 = 5 * w * L_B**4 / (24 * EI_B)
    d = frac * delta0
    res = solve_contact(K, f, sup, gap=[0.0, d, 0.0])
    RB = expect_B * w * L_B
    RA = (2 * w * L_B - RB) / 2
    np.testing.assert_allclose(res.normal_forces, [RA, RB, RA], rtol=1e-10, atol=1e-8)
    if frac > 1:
        assert res.gaps[1] == pytest.approx(d - delta0, rel=1e-9)
        assert not res.in_contact[1]
    else:
        assert res.in_contact.all()


def test_plane_on_positive_side_mirrors():
    """normal_sign=+1: the same column hanging from a ceiling with the load upward."""
    k, P = 1e6, 50.0
    K = sp.csr_matrix(k * np.array([[1.0, -1], [-1, 1]]))
    res = solve_contact(K, [0, P], normal_dofs=[0], normal_sign=1)
    assert res.normal_forces[0] == pytest.approx(P, rel=1e-12)
    assert res.displacements[1] == pytest.approx(P / k, rel=1e-10)


# ---------------------------------------------------------------------------
# friction
# ---------------------------------------------------------------------------


@pytest.mark.parametrize("mu", [0.0, 0.2, 0.4])
def test_friction_moment_shifts_load_to_leading_contact(mu):
    """Block of height h on contacts at x = -a, +a, dragged in +x by the surface and held
    by an abutment at the top (height h).  Friction mu P at the plane and the abutment
    force -mu P at height h form a couple mu P h, so (statically determinate):
    lam(-a) = P/2 (1 + mu h / a)  [leading], lam(+a) = P/2 (1 - mu h / a)  [trailing]."""
    a, h, P = 0.05, 0.02, 1000.0
    K, f, new, keep, Kfull, ffull = dragged_block(a, h, P)
    normal, tangent = new[[1, 4]], new[[0, 3]]
    res = solve_contact(K, f, normal, tangent, mu=mu, applied_normal_load=P)
    expect = P / 2 * np.array([1 + mu * h / a, 1 - mu * h / a])
    np.testing.assert_allclose(res.normal_forces, expect, rtol=1e-9)
    np.testing.assert_allclose(res.tangential_forces, mu * expect, rtol=1e-9, atol=1e-9)
    # abutment reaction = -mu P (recovered from the full, unreduced equilibrium)
    u = np.zeros(Kfull.shape[0])
    u[keep] = res.displacements
    contact = np.zeros_like(u)
    contact[[1, 4]] = res.normal_forces
    contact[[0, 3]] = mu * res.normal_forces
    reaction = Kfull @ u - ffull - contact
    assert reaction[12] == pytest.approx(-mu * P, rel=1e-8, abs=1e-8)
    np.testing.assert_allclose(np.delete(reaction, 12), 0, atol=1e-7)


def test_reversed_sliding_direction_swaps_the_shift():
    a, h, P, mu = 0.05, 0.02, 1000.0, 0.3
    K, f, new, *_ = dragged_block(a, h, P)
    res = solve_contact(K, f, new[[1, 4]], new[[0, 3]], mu=mu, tangent_direction=-1)
    np.testing.assert_allclose(res.normal_forces, P / 2 * np.array([1 - mu * h / a, 1 + mu * h / a]), rtol=1e-9)
    np.testing.assert_allclose(res.tangential_forces, -mu * res.normal_forces, rtol=1e-12)


def test_vector_tangent_direction():
    """Tangent DOFs (u, w) with sliding direction (0.6, 0.8): in-plane the block feels
    0.6 mu lam, so lam(-a) = P/2 (1 + 0.6 mu h / a); the w springs carry 0.8 mu lam."""
    a, h, P, mu = 0.05, 0.02, 1000.0, 0.4
    K, f, new, *_ = dragged_block(a, h, P, extra_out_of_plane=True)
    tangent = np.column_stack([new[[0, 3]], new[[15, 16]]])
    direction = np.array([[0.6, 0.8], [0.6, 0.8]])
    res = solve_contact(K, f, new[[1, 4]], tangent, mu=mu, tangent_direction=direction)
    lam = P / 2 * np.array([1 + 0.6 * mu * h / a, 1 - 0.6 * mu * h / a])
    np.testing.assert_allclose(res.normal_forces, lam, rtol=1e-9)
    assert res.tangential_forces.shape == (2, 2)
    np.testing.assert_allclose(res.displacements[new[[15, 16]]], 0.8 * mu * lam / 3e7, rtol=1e-9)


def test_friction_that_tips_the_block_cannot_be_carried():
    """mu h / a = 1.5 > 1: the trailing contact would need tension; with one contact the
    friction couple cannot be balanced, so there is no equilibrium."""
    a, h, P = 0.02, 0.06, 1000.0
    K, f, new, *_ = dragged_block(a, h, P)
    with pytest.raises(ContactError, match="cannot be carried"):
        solve_contact(K, f, new[[1, 4]], new[[0, 3]], mu=0.5)


# ---------------------------------------------------------------------------
# pad-like frame: lift-off + friction, general properties
# ---------------------------------------------------------------------------


@pytest.fixture(scope="module")
def pad():
    K, f, normal, tangent = pad_frame()
    res = solve_contact(K, f, normal, tangent, mu=0.3, applied_normal_load=2000.0)
    return K, f, normal, tangent, res


def test_pad_frame_physics(pad):
    K, f, normal, tangent, res = pad
    lam, g = res.normal_forces, res.gaps
    assert 0 < res.n_contact < 7  # off-centre load: the far (trailing) end lifts off
    assert not res.in_contact[-1] and res.in_contact[0]
    tol_f, tol_g = 1e-8 * 2000.0, 1e-12
    assert lam.min() >= -tol_f  # no tension
    assert g.min() >= -tol_g  # no penetration
    assert np.max(np.abs(lam * g)) < tol_f * tol_g * 1e6  # complementarity
    np.testing.assert_allclose(g[res.in_contact], 0, atol=tol_g)
    np.testing.assert_allclose(lam[~res.in_contact], 0, atol=tol_f)
    assert res.total_normal_force == pytest.approx(2000.0, rel=1e-10)
    assert res.equilibrium_residual < 1e-10 and res.complementarity_residual < 1e-9
    assert res.n_rigid_modes == 2
    # friction shifts load towards the leading edge (x = 0)
    res0 = solve_contact(K, f, normal, tangent, mu=0.0)
    xs = np.arange(7)
    assert (lam @ xs) / lam.sum() < (res0.normal_forces @ xs) / res0.normal_forces.sum()


def test_linearity_in_load_magnitude(pad):
    """With zero initial gaps the contact problem is positively homogeneous: if (u, lam)
    solves it for f, then (c u, c lam) solves it for c f (c > 0), because the gaps
    c g and forces c lam keep their signs and complementarity.  For a fixed contact set
    the equations are linear, so the contact set and the scaled solution are identical."""
    K, f, normal, tangent, res = pad
    for c in (0.1, 3.7, 50.0):
        rc = solve_contact(K, c * f, normal, tangent, mu=0.3)
        assert np.array_equal(rc.in_contact, res.in_contact)
        np.testing.assert_allclose(rc.normal_forces / c, res.normal_forces, rtol=1e-10, atol=1e-9)
        np.testing.assert_allclose(rc.displacements / c, res.displacements, rtol=1e-9, atol=1e-15)


def test_lemke_agrees_with_active_set(pad):
    K, f, normal, tangent, res = pad
    rl = solve_contact(K, f, normal, tangent, mu=0.3, method="lemke")
    assert "lemke" in rl.method
    assert np.array_equal(rl.in_contact, res.in_contact)
    np.testing.assert_allclose(rl.normal_forces, res.normal_forces, rtol=1e-9, atol=1e-8)


def test_non_convergence_is_reported(pad):
    K, f, normal, tangent, res = pad
    assert res.iterations >= 2
    with pytest.raises(ContactError, match="did not converge in max_iter=1"):
        solve_contact(K, f, normal, tangent, mu=0.3, max_iter=1)


def test_penalty_gap_elements_converge_to_exact(pad):
    """ABAQUS-style gap elements: error in the contact forces falls like 1/k."""
    K, f, normal, tangent, res = pad
    k_leg = 3e5 / 0.012  # axial stiffness of one leg, N/m
    errs = []
    for c in (1e2, 1e3, 1e4, 1e5):
        rp = solve_contact_penalty(K, f, normal, tangent, mu=0.3, penalty=c * k_leg)
        errs.append(np.abs(rp.normal_forces - res.normal_forces).max() / 2000.0)
        assert rp.gaps.min() < 0  # penalty contact needs penetration
    errs = np.array(errs)
    assert np.all(errs[1:] < errs[:-1])
    np.testing.assert_allclose(errs[1:-1] / errs[2:], 10.0, rtol=0.3)
    assert errs[-1] < 1e-4
    # with a small initial gap d both methods solve the same (gapped) problem
    d = 1e-7
    rx = solve_contact(K, f, normal, tangent, mu=0.3, gap=d)
    rp = solve_contact_penalty(K, f, normal, tangent, mu=0.3, gap=d, penalty=1e5 * k_leg)
    np.testing.assert_allclose(rp.normal_forces, rx.normal_forces, atol=1e-4 * 2000.0)


def test_check_equilibrium(pad):
    *_, res = pad
    assert abs(res.check_equilibrium(2000.0)) < 1e-10
    with pytest.raises(ContactError, match="equilibrium violated"):
        res.check_equilibrium(2100.0, rtol=1e-3)


# ---------------------------------------------------------------------------
# the LCP kernel against brute force
# ---------------------------------------------------------------------------


def brute_force_lcp(M, q):
    n = q.size
    for k in range(n + 1):
        for A in itertools.combinations(range(n), k):
            A = list(A)
            z = np.zeros(n)
            if A:
                z[A] = np.linalg.solve(M[np.ix_(A, A)], -q[A])
            w = M @ z + q
            if z.min() >= -1e-12 and w.min() >= -1e-12:
                return z
    raise AssertionError("no solution")


@pytest.mark.parametrize("seed", range(6))
@pytest.mark.parametrize("method", ["active-set", "lemke"])
def test_solve_lcp_matches_enumeration(seed, method):
    rng = np.random.default_rng(seed)
    n = 7
    G = rng.normal(size=(n, n))
    S = rng.normal(size=(n, n))
    M = G @ G.T + 0.2 * np.eye(n) + 0.8 * (S - S.T)  # positive definite, non-symmetric
    q = rng.normal(size=n)
    z, w = solve_lcp(M, q, method=method)
    np.testing.assert_allclose(z, brute_force_lcp(M, q), atol=1e-9)
    np.testing.assert_allclose(w, M @ z + q, atol=1e-9)


# ---------------------------------------------------------------------------
# failures and bad input
# ---------------------------------------------------------------------------


def test_load_pulling_away_from_restrained_body():
    k = 1e6
    K = sp.csr_matrix(k * np.array([[1.0, -1], [-1, 2]]))  # node 1 also grounded
    with pytest.raises(ContactError, match="no candidate node comes into contact"):
        solve_contact(K, [0, 10.0], [0])


def test_load_pulling_away_from_free_body():
    k = 1e6
    K = sp.csr_matrix(k * np.array([[1.0, -1], [-1, 1]]))
    with pytest.raises(ContactError, match="cannot be carried"):
        solve_contact(K, [0, 10.0], [0])
    with pytest.raises(ContactError):
        solve_contact_penalty(K, [0, 10.0], [0], penalty=1e9)


def test_unrestrained_body_is_reported():
    """The block without its abutment: free to slide in x."""
    a, h, P = 0.05, 0.02, 1000.0
    nodes = [(-a, 0.0), (a, 0.0), (-a, h), (a, h), (0.0, h)]
    K = sp.csr_matrix(assemble_frame(nodes, [(0, 2), (1, 3), (2, 4), (4, 3)], 2e8, 5e3))
    f = np.zeros(15)
    f[13] = -P
    with pytest.raises(ContactError, match="unrestrained"):
        solve_contact(K, f, [1, 4], [0, 3], mu=0.2)  # x-translation seen only tangentially
    with pytest.raises(ContactError, match="unrestrained"):
        solve_contact(K, f, [1, 4])  # x-translation invisible to the interface


@pytest.fixture
def column():
    k = 1e6
    return sp.csr_matrix(k * np.array([[1.0, -1, 0], [-1, 2, -1], [0, -1, 1]])), np.array([0, 0, -1.0])


@pytest.mark.parametrize(
    "kwargs, match",
    [
        (dict(mu=-0.1, tangent_dofs=[1]), "mu"),
        (dict(mu=1.0, tangent_dofs=[1]), "mu"),
        (dict(mu=float("nan"), tangent_dofs=[1]), "mu"),
        (dict(mu=0.3), "tangent_dofs"),
        (dict(normal_dofs=[0, 0]), "duplicate"),
        (dict(tangent_dofs=[0]), "tangent_dofs"),
        (dict(tangent_dofs=[1, 2]), "tangent_dofs"),
        (dict(normal_dofs=[5]), "normal_dofs"),
        (dict(normal_dofs=[0.0]), "normal_dofs"),
        (dict(gap=[0.0, 0.0]), "gap"),
        (dict(gap=float("inf")), "gap"),
        (dict(normal_sign=2), "normal_sign"),
        (dict(tangent_dofs=[1], tangent_direction=0.5), "tangent_direction"),
        (dict(tol=0.0), "tol"),
        (dict(max_iter=0), "max_iter"),
        (dict(method="newton"), "method"),
        (dict(applied_normal_load=float("nan")), "applied_normal_load"),
    ],
)
def test_bad_input(column, kwargs, match):
    K, f = column
    args = dict(normal_dofs=[0])
    args.update(kwargs)
    with pytest.raises(ValueError, match=match):
        solve_contact(K, f, **args)


def test_bad_matrix_and_load(column):
    K, f = column
    with pytest.raises(ValueError, match="f"):
        solve_contact(K, np.array([0, np.nan, -1.0]), [0])
    with pytest.raises(ValueError, match="f"):
        solve_contact(K, f[:2], [0])
    with pytest.raises(ValueError, match="symmetric"):
        solve_contact(K + sp.csr_matrix(([1.0], ([0], [1])), shape=(3, 3)), f, [0])
    with pytest.raises(ValueError, match="semi-definite"):
        solve_contact(-K, f, [0])
    with pytest.raises(ValueError, match="penalty"):
        solve_contact_penalty(K, f, [0], penalty=-1.0)


def test_active_set_cycle_falls_back_to_lemke():
    """A non-symmetric P-matrix LCP on which the primal-dual active-set iteration cycles
    (found by random search); solve_lcp must still return the unique solution."""
    from squeal.solve.lcp import active_set

    rng = np.random.default_rng(1732)
    n = 3
    G, S = rng.normal(size=(n, n)), rng.normal(size=(n, n))
    M = G @ G.T + 0.05 * np.eye(n) + 3 * (S - S.T)
    q = rng.normal(size=n)
    a = np.abs(np.diag(M)).mean()
    none = np.zeros((n, 0))
    status = active_set(M / a, q, none, np.zeros(0), none.T, np.ones(n, bool), 100, 1e-10, 1e-10)[0]
    assert status == "cycle"
    z, w = solve_lcp(M, q)
    np.testing.assert_allclose(z, brute_force_lcp(M, q), atol=1e-9)


# ---------------------------------------------------------------------------
# 3-D: brick block (squeal.fe.assembly / hex8) dragged on the plane
# ---------------------------------------------------------------------------


@pytest.mark.parametrize("mu", [0.0, 0.3, 0.6])
def test_brick_block_centre_of_pressure_shift(mu):
    """Elastic brick block (Lx x Ly x H) under uniform pressure on its top face, held by an
    abutment (ux, uy fixed) along its top leading edge, dragged in +x.  Moments about the
    y axis: sum x_i lam_i = sum x_i p_i - mu P H, so the centre of pressure moves from
    Lx/2 towards the leading edge by exactly mu H, whatever the elasticity."""
    from squeal.fe.assembly import assemble
    from squeal.fe.mesh import Mesh

    nx, ny, nz, Lx, Ly, H = 6, 4, 2, 0.06, 0.04, 0.015
    xs, ys, zs = np.linspace(0, Lx, nx + 1), np.linspace(0, Ly, ny + 1), np.linspace(0, H, nz + 1)
    X, Y, Z = np.meshgrid(xs, ys, zs, indexing="ij")
    ids = np.arange(X.size).reshape(X.shape) + 1
    mesh = Mesh(ids.ravel(), np.column_stack([X.ravel(), Y.ravel(), Z.ravel()]))
    i, j, k = (a.ravel() for a in np.meshgrid(range(nx), range(ny), range(nz), indexing="ij"))
    conn = np.column_stack([ids[i, j, k], ids[i + 1, j, k], ids[i + 1, j + 1, k], ids[i, j + 1, k],
                            ids[i, j, k + 1], ids[i + 1, j, k + 1], ids[i + 1, j + 1, k + 1],
                            ids[i, j + 1, k + 1]])
    mesh.add_block("hex8", conn, E=8e9, nu=0.25, rho=2500.0)
    top, bot = ids[:, :, -1], ids[:, :, 0]
    con = assemble(mesh).constrain([(top[0, :], ("ux", "uy"))])
    wx = np.full(nx + 1, Lx / nx)
    wy = np.full(ny + 1, Ly / ny)
    wx[[0, -1]] /= 2
    wy[[0, -1]] /= 2
    F = 1e6 * np.outer(wx, wy)  # 10 bar as consistent nodal forces
    P = F.sum()
    f = np.zeros(con.K.shape[0])
    f[con.index(top.ravel(), "uz")] = -F.ravel()
    res = solve_contact(con.K, f, con.index(bot.ravel(), "uz"), con.index(bot.ravel(), "ux"),
                        mu=mu, applied_normal_load=P)
    assert res.n_rigid_modes == 3  # uz, and two tilts, restrained by contact only
    x = mesh.coords_of(bot.ravel())[:, 0]
    assert (res.normal_forces @ x) / P == pytest.approx(Lx / 2 - mu * H, rel=1e-9)
    assert res.normal_forces.min() >= -1e-9 * P and res.gaps.min() >= -1e-15
    assert res.complementarity_residual < 1e-9
