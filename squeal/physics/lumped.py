r"""Lumped-parameter friction models for verifying the CEA solver.

``HoffmannModel``
    The two-degree-of-freedom mode-coupling model: a point mass pressed onto
    a moving belt, held by two inclined springs, with a normal contact spring
    and Coulomb friction.  It is the minimal model of Hoffmann, Fischer,
    Allgaier & Gaul, "A minimal model for studying properties of the
    mode-coupling type instability in friction induced oscillations",
    *Mech. Res. Commun.* 29 (2002) 197–205.  The paper could not be consulted
    while this module was written: the equations below are re-derived from
    first principles, and the default parameter values are illustrative, not
    the paper's.
``plate_pad_model``
    A synthetic "disc + two pads" mass–spring lattice coupled by the thesis's
    interface elements (eqs 3.17/3.18): hundreds to thousands of DOFs with
    the same structure as the thesis model (one disc node coupled to an
    outboard and an inboard pad node), for solver tests and benchmarks.

Hoffmann model, derivation
--------------------------
DOFs: ``x`` tangential (the belt moves in +x), ``y`` normal (away from the
belt).  Spring ``k_i`` (``i = 1, 2``) runs from the mass to the ground along
the unit vector ``(cos a_i, sin a_i)`` and contributes ``k_i e_i e_i^T``:

.. math::
   k_{11} = \sum k_i\cos^2 a_i,\quad k_{12} = \sum k_i\sin a_i\cos a_i,\quad
   k_{22} = \sum k_i\sin^2 a_i .

The contact spring ``k_3`` carries the normal force ``N = N_0 - k_3 y``; the
belt drags the mass with ``F_x = mu N``.  The perturbation ``-mu k_3 y`` moved to
the left-hand side gives

.. math::
   M = m I,\qquad
   K(\mu) = \begin{bmatrix} k_{11} & k_{12} + \mu k_3 \\ k_{12} & k_{22} + k_3\end{bmatrix}.

With ``lam = omega^2``, ``det(K - lam M) = 0`` gives
``lam = [T +/- sqrt(D(mu))] / (2m)``, ``T = k11 + k22 + k3`` and

.. math:: D(\mu) = (k_{11} - k_{22} - k_3)^2 + 4 k_{12}(k_{12} + \mu k_3).

The two frequencies coalesce when ``D = 0``:

.. math:: \mu_{crit} = -\frac{(k_{11}-k_{22}-k_3)^2 + 4k_{12}^2}{4 k_{12} k_3},

positive (flutter for this sliding direction) only if ``k12 < 0``; at the
onset ``omega_c^2 = T / (2m)``.  For ``k12 > 0`` there is no flutter, but
``det K(mu) = k11 (k22 + k3) - k12 (k12 + mu k3)`` vanishes at
``mu_div = (k11 (k22 + k3) - k12^2) / (k12 k3)``: a real root crosses into the
right half plane (static divergence).  Beyond it ``s = +/- sigma + j omega`` with
``omega^2 - sigma^2 = T/(2m)`` and ``2 sigma omega = sqrt(-D)/(2m)``.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import scipy.sparse as sp

from squeal.fe.elements.interface import assemble_interface
from squeal.io import checks

__all__ = ["HoffmannModel", "PlatePadModel", "plate_pad_model"]


@dataclasses.dataclass(frozen=True)
class HoffmannModel:
    """Two-DOF friction mode-coupling model (see module docstring).

    Parameters
    ----------
    m : float
        Mass (kg).
    k1, k2 : float
        Inclined spring stiffnesses (N/m).
    alpha1_deg, alpha2_deg : float
        Spring angles from the +x (sliding) axis, degrees.
    k3 : float
        Normal contact stiffness (N/m).
    c1, c2 : float
        Optional viscous dampers on x and y (N s/m).

    The defaults (illustrative) give ``mu_crit = 1/(2 sqrt 3) = 0.2887`` and
    uncoupled frequencies ``omega = 1, sqrt(1.5)`` rad/s.
    """

    m: float = 1.0
    k1: float = 1.0
    k2: float = 0.5
    alpha1_deg: float = 150.0
    alpha2_deg: float = 30.0
    k3: float = 1.0
    c1: float = 0.0
    c2: float = 0.0

    def __post_init__(self):
        for name in ("m", "k1", "k2", "k3"):
            v = getattr(self, name)
            if not (math.isfinite(v) and v > 0):
                raise ValueError(f"{name} must be finite and > 0, got {v}")
        for name in ("c1", "c2"):
            v = getattr(self, name)
            if not (math.isfinite(v) and v >= 0):
                raise ValueError(f"{name} must be finite and >= 0, got {v}")

    @property
    def k_struct(self):
        """``(k11, k12, k22)`` of the two inclined springs."""
        a1, a2 = math.radians(self.alpha1_deg), math.radians(self.alpha2_deg)
        k11 = self.k1 * math.cos(a1) ** 2 + self.k2 * math.cos(a2) ** 2
        k12 = self.k1 * math.sin(a1) * math.cos(a1) + self.k2 * math.sin(a2) * math.cos(a2)
        k22 = self.k1 * math.sin(a1) ** 2 + self.k2 * math.sin(a2) ** 2
        return k11, k12, k22

    def K(self, mu):
        """Unsymmetric stiffness ``K(mu)`` (2x2)."""
        k11, k12, k22 = self.k_struct
        return np.array([[k11, k12 + mu * self.k3], [k12, k22 + self.k3]])

    @property
    def M(self):
        return self.m * np.eye(2)

    @property
    def C(self):
        """Damping matrix, or ``None`` if undamped."""
        if self.c1 == 0 and self.c2 == 0:
            return None
        return np.diag([self.c1, self.c2])

    def discriminant(self, mu):
        """``D(mu)``; the modes are coupled (flutter) where ``D < 0``."""
        k11, k12, k22 = self.k_struct
        return (k11 - k22 - self.k3) ** 2 + 4 * k12 * (k12 + mu * self.k3)

    @property
    def mu_crit(self):
        """Closed-form flutter onset (``inf`` if no flutter for mu > 0); undamped."""
        k11, k12, k22 = self.k_struct
        if k12 >= 0:
            return math.inf
        return -((k11 - k22 - self.k3) ** 2 + 4 * k12**2) / (4 * k12 * self.k3)

    @property
    def mu_divergence(self):
        """Friction coefficient where ``det K(mu) = 0`` (static divergence; ``inf`` if none).

        ``det K = k11 (k22 + k3) - k12 (k12 + mu k3)`` falls with ``mu`` only if ``k12 > 0``.
        """
        k11, k12, k22 = self.k_struct
        if k12 <= 0:
            return math.inf
        return (k11 * (k22 + self.k3) - k12**2) / (k12 * self.k3)

    @property
    def omega_crit(self):
        """Angular frequency (rad/s) at which the two modes coalesce."""
        k11, _, k22 = self.k_struct
        return math.sqrt((k11 + k22 + self.k3) / (2 * self.m))

    def eigenvalues(self, mu):
        """Closed-form ``s = sigma + j omega`` (omega >= 0), sorted by (omega, sigma); undamped."""
        k11, _, k22 = self.k_struct
        T = k11 + k22 + self.k3
        D = complex(self.discriminant(mu))
        lam = np.array([(T - np.sqrt(D)) / (2 * self.m), (T + np.sqrt(D)) / (2 * self.m)])
        s = 1j * np.sqrt(lam.astype(complex))
        s = s.real + 1j * np.abs(s.imag)
        if D.real < 0:  # conjugate lam pair -> +/- sigma at the same omega
            s = np.array([-abs(s[0].real) + 1j * s[0].imag, abs(s[0].real) + 1j * s[0].imag])
        return s[np.lexsort((s.real, s.imag))]


@dataclasses.dataclass
class PlatePadModel:
    """Matrices of :func:`plate_pad_model` (SI units).

    Attributes
    ----------
    K_struct, M : scipy.sparse.csr_matrix
        Structural stiffness (symmetric, uncoupled disc and pads) and mass.
    pairs : (n_pairs, 4) int ndarray
        Global DOFs (disc-y, disc-z, pad-y, pad-z) of every interface pair.
    sides : (n_pairs,) int ndarray
        +1 outboard (eq 3.17), -1 inboard (eq 3.18).
    weights : (n_pairs,) ndarray
        Share of the total contact stiffness of each pair (sums to 1 per pad).
    """

    K_struct: sp.csr_matrix
    M: sp.csr_matrix
    pairs: np.ndarray
    sides: np.ndarray
    weights: np.ndarray

    @property
    def n_dof(self):
        return self.K_struct.shape[0]

    @property
    def interface_dofs(self):
        return np.unique(self.pairs)

    def K_interface(self, kc, mu, part="total"):
        """Interface stiffness for total contact stiffness ``kc`` per pad (N/m)."""
        return assemble_interface(self.pairs, kc * self.weights, mu, self.sides, self.n_dof,
                                  part=part)

    def K(self, kc, mu):
        """Coupled, unsymmetric stiffness ``K_struct + K_interface(kc, mu)``."""
        return (self.K_struct + self.K_interface(kc, mu)).tocsr()


def _springs(n, i, j, k):
    """Sum of 2-node springs k between DOFs i and j (j < 0: to ground)."""
    i = np.atleast_1d(i)
    j = np.broadcast_to(j, i.shape)
    k = np.broadcast_to(np.asarray(k, float), i.shape)
    g = j < 0
    rows = np.concatenate([i, j[~g], i[~g], j[~g]])
    cols = np.concatenate([i, j[~g], j[~g], i[~g]])
    vals = np.concatenate([k, k[~g], -k[~g], -k[~g]])
    return sp.coo_matrix((vals, (rows, cols)), shape=(n, n))


def _inclined(n, ya, za, yb, zb, k, ang):
    """Springs k along (cos ang, sin ang) in the y-z plane between node a and b (yb < 0: ground)."""
    c, s = math.cos(ang), math.sin(ang)
    ya = np.atleast_1d(ya)
    yb, za, zb = (np.broadcast_to(v, ya.shape) for v in (yb, za, zb))
    ground = np.all(yb < 0)
    d = [ya, za] if ground else [ya, za, yb, zb]
    e = [c, s] if ground else [c, s, -c, -s]
    rows, cols, vals = [], [], []
    for p, dp in enumerate(d):
        for q, dq in enumerate(d):
            rows.append(dp)
            cols.append(dq)
            vals.append(np.full(ya.shape, k * e[p] * e[q]))
    return sp.coo_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))),
                         shape=(n, n))


def plate_pad_model(n_r=6, n_t=24, pad_r=3, pad_t=4, *, m_disc=4e-3, m_pad=2e-2,
                    k_t=3e7, k_r=1.5e7, k_z=4e6, k_clamp=1e9, k_pad_t=6e7, k_pad_z=2e7,
                    k_skew=1e7, skew_deg=45.0, k_support=2e7, support_deg=-30.0,
                    k_piston=2.4e7, refine=1, seed=0):
    """Synthetic disc-and-two-pads lattice with the thesis's interface topology.

    The "disc" is an annular lattice of ``n_r x n_t`` nodes (radial x
    circumferential, periodic in the circumferential direction, so its modes
    come in doublets), inner ring clamped.  Each node has a circumferential
    ``y`` and an axial ``z`` DOF; radial neighbours are also joined by a
    spring ``k_skew`` inclined at ``skew_deg`` in the y–z plane, so that the
    disc's in-plane and out-of-plane motions are coupled (in a flat lattice
    they are not, and the disc's y-DOFs would then only receive friction
    forces without feeding back).  Two identical pads (``pad_r x pad_t``
    nodes) face the same disc nodes, one on each side; each pad node is held
    by an inclined support spring in the y–z plane (angle ``support_deg`` for
    the outboard pad, mirrored for the inboard pad) and a normal piston/paw
    spring: this is the structural y–z coupling that lets friction couple modes.
    A small consistent link mass makes ``M`` non-diagonal.  ``seed`` perturbs
    the pad node masses by +/-5 % (reproducibly).

    ``refine = r`` multiplies every node count by ``r`` in each direction and
    scales the per-node quantities as a mesh refinement would (node masses and
    distributed support springs by ``1/r^2``, clamp springs by ``1/r``; link
    springs of a 2-D lattice are size independent): the low spectrum stays
    roughly where it is and high-frequency modes are added, which is what a
    finer FE mesh does.  All stiffnesses in N/m, masses in kg.

    Returns
    -------
    PlatePadModel
    """
    r = checks.integer("refine", refine, 1)
    n_r, n_t, pad_r, pad_t = n_r * r, n_t * r, pad_r * r, pad_t * r
    m_disc, m_pad, k_support, k_clamp = m_disc / r**2, m_pad / r**2, k_support / r**2, k_clamp / r
    if min(n_r, n_t, pad_r, pad_t) < 1 or pad_r > n_r or pad_t > n_t or n_t < 3:
        raise ValueError("need 1 <= pad_r <= n_r, 1 <= pad_t <= n_t and n_t >= 3")
    rng = np.random.default_rng(seed)
    nd = n_r * n_t
    npad = pad_r * pad_t
    n = 2 * (nd + 2 * npad)
    node = np.arange(nd).reshape(n_r, n_t)
    y = lambda a: 2 * a  # noqa: E731
    z = lambda a: 2 * a + 1  # noqa: E731
    parts = []
    # disc: circumferential (periodic) and radial links
    a, b = node.ravel(), np.roll(node, -1, axis=1).ravel()
    parts += [_springs(n, y(a), y(b), k_t), _springs(n, z(a), z(b), k_z)]
    a, b = node[:-1].ravel(), node[1:].ravel()
    parts += [_springs(n, y(a), y(b), k_r), _springs(n, z(a), z(b), k_z)]
    if k_skew:
        parts.append(_inclined(n, y(a), z(a), y(b), z(b), k_skew, math.radians(skew_deg)))
    ring0 = node[0]
    parts += [_springs(n, y(ring0), -1, k_clamp), _springs(n, z(ring0), -1, k_clamp)]
    masses = np.full(n // 2, np.nan)
    masses[:nd] = m_disc
    # pads
    i0 = n_r - pad_r
    j0 = (n_t - pad_t) // 2
    pairs, sides = [], []
    for p, side in enumerate((1, -1)):
        pn = nd + p * npad + np.arange(npad).reshape(pad_r, pad_t)
        for (aa, bb) in ((pn[:, :-1], pn[:, 1:]), (pn[:-1], pn[1:])):
            aa, bb = aa.ravel(), bb.ravel()
            parts += [_springs(n, y(aa), y(bb), k_pad_t), _springs(n, z(aa), z(bb), k_pad_z)]
        pf = pn.ravel()
        parts.append(_inclined(n, y(pf), z(pf), -1, -1, k_support,
                               math.radians(support_deg * side)))
        parts.append(_springs(n, z(pf), -1, k_piston / npad))
        masses[pf] = m_pad * (1 + 0.05 * rng.uniform(-1, 1, npad))
        dn = node[i0:i0 + pad_r, j0:j0 + pad_t].ravel()
        pairs.append(np.stack([y(dn), z(dn), y(pf), z(pf)], axis=1))
        sides.append(np.full(npad, side))
    K = sum(parts[1:], parts[0]).tocsr()
    # mass: lumped nodal masses on y and z, plus consistent link mass on z-links
    M = sp.diags(np.repeat(masses, 2)).tocsr()
    a, b = node.ravel(), np.roll(node, -1, axis=1).ravel()
    ml = 0.1 * m_disc
    M = M + sp.coo_matrix((np.concatenate([np.full(nd, ml / 3), np.full(nd, ml / 3),
                                            np.full(nd, ml / 6), np.full(nd, ml / 6)]),
                           (np.concatenate([z(a), z(b), z(a), z(b)]),
                            np.concatenate([z(a), z(b), z(b), z(a)]))), shape=(n, n))
    pairs = np.concatenate(pairs)
    sides = np.concatenate(sides)
    weights = np.full(len(pairs), 1.0 / npad)
    return PlatePadModel(K, M.tocsr(), pairs, sides, weights)
