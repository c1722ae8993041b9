r"""Analytical reference solutions for the element tests and the book.

Kirchhoff annular plate (thesis §4.3: the simplified disc is the annulus
r = 68 ... 120 mm constrained at its inner edge, Appendix II SUBDISC)
    Transverse free vibration w = R(r) cos(n theta) e^{i omega t} of a thin
    plate, D nabla^4 w = rho t omega^2 w, D = E t^3 / (12 (1 - nu^2)).  With
    k^4 = rho t omega^2 / D,

    .. math::  R(r) = A J_n(kr) + B Y_n(kr) + C I_n(kr) + D K_n(kr).

    Edge conditions (Leissa 1969, *Vibration of Plates*, ch. 2):
    clamped R = R' = 0; simply supported ("pinned") R = 0, M_r = 0; free
    M_r = 0, V_r = 0, where, up to the factor -D cos(n theta),

    .. math::  M_r &\propto R'' + \nu (R'/r - n^2 R / r^2), \\
               V_r &\propto R''' + R''/r - R'/r^2 - n^2 (R'/r^2 - 2R/r^3)
                     - (1-\nu) n^2 (R'/r^2 - R/r^3).

    The natural frequencies are the roots of the 4x4 determinant, found by a
    sign-change scan in lambda = k b followed by Brent's method.

Euler-Bernoulli beam
    f_j = (beta_j L)^2 / (2 pi L^2) sqrt(E I / (rho A)), beta_j L the roots of
    cos x cosh x = -1 (clamped-free), = 1 (free-free, elastic modes) or
    sin x = 0 (pinned-pinned).
"""

from __future__ import annotations

import numpy as np

from squeal.io.deferred import brentq, special

__all__ = [
    "plate_rigidity",
    "annular_plate_frequencies",
    "annular_plate_mode",
    "annular_plate_rayleigh",
    "beam_roots",
    "euler_bernoulli_frequencies",
]

_EDGES = ("clamped", "pinned", "free")


def plate_rigidity(E, t, nu):
    """Flexural rigidity D = E t^3 / (12 (1 - nu^2)) (N m)."""
    return E * t**3 / (12.0 * (1.0 - nu**2))


def _bessel_derivs(n, x):
    """Z and its first three x-derivatives for Z = J_n, Y_n, I_n, K_n: (N, 4 funcs, 4 orders).

    First derivatives from the recurrences J' = J_{n-1} - n J / x (same for Y),
    I' = I_{n-1} - n I / x, K' = -K_{n-1} - n K / x; the second and third from
    the Bessel equations x^2 Z'' + x Z' + (x^2 - n^2) Z = 0 (J, Y) and
    x^2 Z'' + x Z' - (x^2 + n^2) Z = 0 (I, K) and their derivative.
    """
    out = np.empty(x.shape + (4, 4))
    sf = special()
    for i, (f, sgn_prev, mod) in enumerate(((sf.jv, 1, False), (sf.yv, 1, False),
                                            (sf.iv, 1, True), (sf.kv, -1, True))):
        z = f(n, x)
        z1 = sgn_prev * f(n - 1, x) - n * z / x
        c = (1 + n**2 / x**2) if mod else -(1 - n**2 / x**2)
        z2 = -z1 / x + c * z
        z3 = -z2 / x + z1 / x**2 + c * z1 + (-2 * n**2 / x**3) * z
        out[:, i] = np.stack([z, z1, z2, z3], axis=-1)
    return out


def _radial_derivs(n, k, r):
    """r-derivatives 0..3 of J_n, Y_n, I_n, K_n (k r); k array (N,) -> (N, 4 funcs, 4 orders)."""
    k = np.atleast_1d(np.asarray(k, float))
    return _bessel_derivs(n, k * r) * (k[:, None, None] ** np.arange(4))


def _edge_rows(edge, n, k, r, nu):
    d = _radial_derivs(n, k, r)
    R, R1, R2, R3 = d[..., 0], d[..., 1], d[..., 2], d[..., 3]
    Mr = R2 + nu * (R1 / r - n**2 * R / r**2)
    Vr = (R3 + R2 / r - R1 / r**2 - n**2 * (R1 / r**2 - 2 * R / r**3)
          - (1 - nu) * n**2 * (R1 / r**2 - R / r**3))
    return {"clamped": (R, R1), "pinned": (R, Mr), "free": (Mr, Vr)}[edge]


def _matrix(lam, n, a, b, nu, inner, outer):
    """Scaled characteristic matrices (N, 4, 4) for dimensionless lam = k b (array)."""
    lam = np.atleast_1d(np.asarray(lam, float))
    k = lam / b
    A = np.stack(list(_edge_rows(inner, n, k, a, nu)) + list(_edge_rows(outer, n, k, b, nu)),
                 axis=1)
    # positive column scaling keeps the sign of det and tames I_n, K_n growth
    scale = np.ones(lam.shape + (4,))
    scale[:, 2] = special().iv(n, k * b)
    scale[:, 3] = special().kv(n, k * a)
    A = A / scale[:, None, :]
    return A / np.abs(A).max(axis=2, keepdims=True)


def _check(a, b, n, inner, outer):
    if not 0 < a < b:
        raise ValueError("a, b: need 0 < a < b (inner and outer radius, m)")
    if int(n) != n or n < 0:
        raise ValueError("n: nodal-diameter order must be an integer >= 0")
    if inner not in _EDGES or outer not in _EDGES:
        raise ValueError(f"inner, outer: edge conditions must be in {_EDGES}")


def _roots(n, a, b, nu, inner, outer, n_roots):
    def f(lam):
        return np.linalg.det(_matrix(lam, n, a, b, nu, inner, outer))

    lo, step, hi = 1e-3, 0.01, 20.0 + 4.0 * n
    while True:
        x = np.arange(lo, hi, step)
        vals = f(x)
        idx = np.nonzero(np.sign(vals[1:]) * np.sign(vals[:-1]) < 0)[0]
        if idx.size >= n_roots:
            break
        hi *= 2
        if hi > 800:
            raise RuntimeError("annular plate: roots not found")
    g = lambda v: float(f(v)[0])  # noqa: E731
    return np.array([brentq(g, x[i], x[i + 1], xtol=1e-14, rtol=1e-14)
                     for i in idx[:n_roots]])


def annular_plate_frequencies(a, b, t, E, nu, rho, n, *, inner="clamped", outer="free",
                              n_roots=1):
    """Natural frequencies (Hz) of a Kirchhoff annular plate for one harmonic order n.

    Parameters
    ----------
    a, b : float
        Inner and outer radius (m).
    t, E, nu, rho : float
        Thickness (m), Young's modulus (Pa), Poisson's ratio, density (kg/m^3).
    n : int
        Number of nodal diameters.
    inner, outer : {'clamped', 'pinned', 'free'}
        Edge conditions ('pinned' = simply supported: w = 0, M_r = 0).
    n_roots : int
        Number of frequencies (0, 1, 2 ... nodal circles).

    Returns
    -------
    ndarray (n_roots,)
    """
    _check(a, b, n, inner, outer)
    lam = _roots(n, a, b, nu, inner, outer, n_roots)
    k = lam / b
    D = plate_rigidity(E, t, nu)
    return k**2 * np.sqrt(D / (rho * t)) / (2 * np.pi)


def annular_plate_mode(a, b, nu, n, freq_index=0, *, inner="clamped", outer="free", t=1.0,
                       E=1.0, rho=1.0):
    """Radial mode function of the annular plate.

    Returns
    -------
    k : float
        Wavenumber (1/m) for the given (t, E, rho).
    R : callable
        R(r, m=0): m-th radial derivative of the mode function (normalised
        to max |R| = 1 on a grid).
    """
    _check(a, b, n, inner, outer)
    lam = _roots(n, a, b, nu, inner, outer, freq_index + 1)[freq_index]
    A = _matrix(lam, n, a, b, nu, inner, outer)[0]
    _, _, vt = np.linalg.svd(A)
    sf = special()
    c = vt[-1] / np.array([1.0, 1.0, sf.iv(n, lam), sf.kv(n, lam * a / b)])
    kb = lam / b

    def R(r, m=0):
        r = np.asarray(r, float)
        x = kb * r
        fs = (sf.jvp, sf.yvp, sf.ivp, sf.kvp) if m else (sf.jv, sf.yv, sf.iv, sf.kv)
        vals = [fn(n, x, m) if m else fn(n, x) for fn in fs]
        return kb**m * sum(ci * v for ci, v in zip(c, vals))

    grid = np.linspace(a, b, 401)
    s = np.abs(R(grid)).max()
    c = c / s
    return kb, R


def annular_plate_rayleigh(a, b, nu, n, freq_index=0, *, inner="clamped", outer="free",
                           n_quad=4000):
    """Rayleigh quotient check of the analytical mode: returns (k^4, U / T*).

    U / T* is the strain energy over the kinetic-energy factor computed by
    quadrature of the polar curvatures; for an exact mode that satisfies the
    edge conditions it equals k^4 (D = rho t = 1).
    """
    kb, R = annular_plate_mode(a, b, nu, n, freq_index, inner=inner, outer=outer)
    r = np.linspace(a, b, n_quad)
    R0, R1, R2 = R(r), R(r, 1), R(r, 2)
    krr = R2
    ktt = R1 / r - n**2 * R0 / r**2
    krt = n * (R1 / r - R0 / r**2)
    dens = (krr + ktt) ** 2 - 2 * (1 - nu) * (krr * ktt - krt**2)
    U = np.trapezoid(dens * r, r)
    T = np.trapezoid(R0**2 * r, r)
    return kb**4, U / T


def beam_roots(bc="clamped-free", n_modes=4):
    """Roots beta_j L of the Euler-Bernoulli frequency equation."""
    eqs = {
        "clamped-free": lambda x: np.cos(x) * np.cosh(x) + 1.0,
        "free-free": lambda x: np.cos(x) * np.cosh(x) - 1.0,
        "clamped-clamped": lambda x: np.cos(x) * np.cosh(x) - 1.0,
        "pinned-pinned": np.sin,
    }
    if bc not in eqs:
        raise ValueError(f"bc: must be one of {sorted(eqs)}")
    if bc == "pinned-pinned":
        return np.pi * np.arange(1, n_modes + 1)
    f = lambda x: eqs[bc](x) / np.cosh(x)  # noqa: E731  (well scaled)
    out = []
    for j in range(1, n_modes + 1):
        if bc == "clamped-free":
            lo, hi = (j - 0.5) * np.pi - 0.6, (j - 0.5) * np.pi + 0.6
        else:
            lo, hi = (j + 0.5) * np.pi - 0.6, (j + 0.5) * np.pi + 0.6
        out.append(brentq(f, max(lo, 0.1), hi, xtol=1e-14))
    return np.array(out)


def euler_bernoulli_frequencies(L, E, I, rho, A, n_modes=4, bc="clamped-free"):
    """Bending natural frequencies (Hz) of a uniform Euler-Bernoulli beam.

    Parameters
    ----------
    L : float
        Length (m).
    E, I, rho, A : float
        Young's modulus (Pa), second moment of area (m^4), density (kg/m^3),
        cross-section area (m^2).
    bc : {'clamped-free', 'free-free', 'clamped-clamped', 'pinned-pinned'}
    """
    if min(L, E, I, rho, A) <= 0:
        raise ValueError("L, E, I, rho, A: must be > 0")
    bl = beam_roots(bc, n_modes)
    return bl**2 / (2 * np.pi * L**2) * np.sqrt(E * I / (rho * A))
