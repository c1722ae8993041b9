r"""Real eigenproblems, Guyan reduction and mode classification (thesis Ch 4).

Eigenproblem
    K phi = omega^2 M phi, K and M symmetric, K positive semi-definite, M
    positive semi-definite (the shell's drilling rotations carry no mass).
    :func:`solve_modes` returns every eigenvalue in a frequency band using
    sparse shift-invert Lanczos (``scipy.sparse.linalg.eigsh``).  The number
    of eigenvalues below a shift sigma is the number of negative pivots of the
    symmetric factorisation of K - sigma M (Sturm count, Sylvester's law of
    inertia); the band is bisected until each piece holds at most ``k_max``
    eigenvalues, each piece is solved with one shift at its centre and the
    result is checked against the count.  Where no inertia is available
    (off-diagonal pivoting) a certification scheme is used instead: a solve
    with shift sigma returning k eigenvalues certifies (sigma - r, sigma + r),
    r the distance to the farthest of them, and the uncovered rest is solved
    again.  The collected vectors get a final Rayleigh-Ritz step, so the modes
    are exactly M-orthonormal (phi^T M phi = I).  f = omega / 2 pi in Hz.

Guyan reduction (thesis §4.2.2, eqs 4.5-4.11)
    With masters m and slaves s, u_s = -K_ss^-1 K_sm u_m, i.e. u = T u_m with
    T = [I; -K_ss^-1 K_sm]; K_hat = T^T K T = K_mm - K_ms K_ss^-1 K_sm (eq 4.7)
    and M_hat = T^T M T, which expands to eq 4.11.

Disc mode classification (thesis §4.3.2, §4.5.1)
    :func:`disc_mode_order`: the transverse displacement of each ring of nodes
    is fitted with circumferential harmonics cos(n theta), sin(n theta) by
    least squares.  The order is the harmonic n* carrying the largest share of
    the mean-square transverse displacement.  Rule: the mode gets order n* if
    (i) that share is at least ``dominance`` (default 0.5) and (ii) the
    transverse part is at least ``transverse_min`` (default 0.5) of the
    displacement norm (when in-plane motion is supplied); otherwise -1
    (in-plane radial/circumferential modes, mixed modes).  n* = 0 means an
    axisymmetric out-of-plane mode (nodal circles only); n* >= 2 are the
    diametral modes "nD" of the thesis (2n nodal lines).  The number of nodal
    circles is the number of sign changes of the n*-harmonic amplitude from
    ring to ring.

Pad mode labels (thesis §4.4.2)
    :func:`pad_mode_label`, a stated rule on normalised pad coordinates
    s (along the pad, circumferential, -1..1) and rho (across, radial, -1..1):

    1. if a node mask of the ears is given and the ears carry at least
       ``ear_min`` (0.6) of sum w^2, the mode is an ear mode: 'BE' (bent ears)
       if the part of w even in rho dominates, else 'TE' (twisted ears);
    2. otherwise w on the pad body is fitted with Legendre products
       P_i(s) P_j(rho), i <= 8, j <= 2.  If the even-in-rho part dominates the
       mode is bending 'B<k>' with k = (number of sign changes of the centre-
       line profile along s) - 1 (B1 has two nodal lines across the pad);
       otherwise twisting 'T<k>' with k = number of sign changes of the twist
       profile phi(s) (the coefficient of P_1(rho)).  T1 has one nodal line
       across the pad plus the longitudinal one.
    3. with in-plane motion supplied and the transverse share below
       ``transverse_min`` the label is 'IP'.

    The thesis's suffixes (T2a/T2b) are frequency order within one label.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg as sla
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from numpy.polynomial import legendre as L

from squeal.solve.threads import dense_blas_limit
from squeal.solve.tracking import mac_matrix

__all__ = [
    "Modes",
    "solve_modes",
    "GuyanReduction",
    "guyan",
    "GuyanComparison",
    "guyan_compare",
    "DiscModes",
    "disc_mode_order",
    "pad_mode_label",
]

TWO_PI = 2.0 * np.pi


def _check_square(name, A, n=None):
    if A is None:
        return None
    shape = np.shape(A)
    if len(shape) != 2 or shape[0] != shape[1]:
        raise ValueError(f"{name} must be a square matrix, got shape {shape}")
    if n is not None and shape[0] != n:
        raise ValueError(f"{name} must have shape ({n}, {n}) like K, got {shape}")
    return shape[0]


def _dense(A):
    if A is None:
        return None
    return A.toarray() if sp.issparse(A) else np.asarray(A)


@dataclass
class Modes:
    """Real modes.

    Attributes
    ----------
    freq_hz : ndarray (m,)
        f = sign(lambda) sqrt(|lambda|) / 2 pi.
    eigval : ndarray (m,)
        lambda = omega^2 (rad^2/s^2).
    shapes : ndarray (n, m)
        Mass-normalised mode shapes (phi^T M phi = I).
    n_solves : int
        Number of shift-invert solves used.
    """

    freq_hz: np.ndarray
    eigval: np.ndarray
    shapes: np.ndarray
    n_solves: int = 0

    @property
    def omega(self):
        """Circular frequencies (rad/s), signed like freq_hz."""
        return TWO_PI * self.freq_hz

    def __len__(self):
        return self.freq_hz.size


def _freq(lam):
    return np.sign(lam) * np.sqrt(np.abs(lam)) / TWO_PI


def _ritz(K, M, V):
    """Rayleigh-Ritz on the span of V: M-orthonormal Ritz vectors, sorted."""
    Kr = V.T @ (K @ V)
    Mr = V.T @ (M @ V)
    Kr, Mr = 0.5 * (Kr + Kr.T), 0.5 * (Mr + Mr.T)
    with dense_blas_limit(Kr.shape[0]):
        lam, Y = sla.eigh(Kr, Mr)
    Phi = V @ Y
    # deterministic sign: largest-magnitude component positive
    j = np.argmax(np.abs(Phi), axis=0)
    s = np.sign(Phi[j, np.arange(Phi.shape[1])])
    s[s == 0] = 1.0
    return lam, Phi * s


def _dense_pairs(K, M, sigma):
    """All finite eigenpairs of a small pencil via the dense shift-invert operator."""
    Kd = K.toarray() if sp.issparse(K) else np.asarray(K, float)
    Md = M.toarray() if sp.issparse(M) else np.asarray(M, float)
    C = sla.solve(Kd - sigma * Md, Md, assume_a="sym")
    mu, V = sla.eig(C)
    scale = np.abs(mu).max(initial=0.0)
    keep = np.abs(mu) > 1e-12 * scale
    lam = sigma + 1.0 / mu[keep].real
    V = V[:, keep].real
    V /= np.linalg.norm(V, axis=0)
    return lam, V


class _Shift:
    """LDL^T-like factorisation of K - sigma M (SuperLU, symmetric mode).

    With diagonal pivots only (perm_r == perm_c) the signs of diag(U) give the
    inertia, i.e. the Sturm count: the number of eigenvalues below sigma.
    """

    def __init__(self, K, M, sigma):
        self.sigma = sigma
        A = (K - sigma * M).tocsc()
        self.count = None
        try:
            lu = spla.splu(A, permc_spec="MMD_AT_PLUS_A", diag_pivot_thresh=0.0,
                           options=dict(SymmetricMode=True))
            x = np.cos(np.arange(A.shape[0]) * 0.7 + 0.3)
            y = lu.solve(A @ x)
            ok = np.all(np.isfinite(y)) and np.abs(y - x).max() < 1e-6 * np.abs(x).max()
        except RuntimeError:
            ok = False
        if ok:
            if np.array_equal(lu.perm_r, lu.perm_c):
                self.count = int(np.sum(lu.U.diagonal() < 0))
        else:
            lu = spla.splu(A, permc_spec="MMD_AT_PLUS_A", diag_pivot_thresh=1.0)
        self.lu = lu
        self.op = spla.LinearOperator(A.shape, matvec=lu.solve, dtype=float)


def start_vector(n: int) -> np.ndarray:
    """Fixed ARPACK start vector (seeded), so repeated runs give identical modes."""
    return np.random.default_rng(20_100).standard_normal(n)


def _eigsh(K, M, shift, k, tol):
    return spla.eigsh(K, k=k, M=M, sigma=shift.sigma, which="LM", OPinv=shift.op, tol=tol,
                      v0=start_vector(K.shape[0]))


#: Components with at least this many DOFs are solved by block shift-invert Lanczos
#: (:func:`_block_lanczos`); smaller ones (the thesis model's) by ARPACK as before.
BLOCK_MIN_DOF = 20_000
#: Block size of :func:`_block_lanczos`: a triangular solve with several right-hand sides costs
#: far less per vector than single solves (16 columns: 0.45 of a single solve per vector on the
#: refined disc's SuperLU factors, measured), and a block start resolves the doublets of an
#: axisymmetric disc whatever the start. 8, 16 and 24 were measured on the 58 560-DOF disc: 8
#: needs the fewest vectors in all.
BLOCK_SIZE = 8
#: A Ritz pair counts as converged when ``||OP x - theta x||_M <= BLOCK_TOL max|theta|`` (a
#: backward error of the operator): eigenvalues within 1e-11 (relative) of ARPACK's at full
#: precision on the refined disc.
BLOCK_TOL = 1e-10


def _m_orthonormal(W, M):
    """``W R^-1`` with ``(W R^-1)^T M (W R^-1) = I`` (Cholesky QR, twice); None if rank-deficient."""
    for _ in range(2):
        G = W.T @ (M @ W)
        G = 0.5 * (G + G.T)
        try:
            R = sla.cholesky(G, lower=False)
        except sla.LinAlgError:
            return None
        d = np.abs(np.diag(R))
        if d.min() <= 1e-10 * d.max():
            return None
        W = sla.solve_triangular(R, W.T, trans="T", lower=False).T
    return W


def _block_lanczos(K, M, shift, cnt, lo, hi, *, block=None, tol=None, max_vectors=None):
    """The ``cnt`` eigenpairs in ``[lo, hi)`` of (K, M) by block shift-invert Lanczos.

    The operator ``OP = (K - sigma M)^-1 M`` (self-adjoint in the M inner product) is applied
    to ``block`` vectors at a time through the factorisation of ``shift`` (:class:`_Shift`):
    one multi-right-hand-side triangular solve per step instead of one solve per vector, and
    a block start that resolves the double eigenvalues of an axisymmetric disc.  The basis is
    kept M-orthonormal by full (twice-repeated, blocked) Gram-Schmidt, so no ghost copies
    appear; the Rayleigh-Ritz values of ``OP`` on it, ``lambda = sigma + 1/theta``, are
    accepted when their residual ``||B_{j+1} y_j||`` (the Lanczos relation) is below
    ``tol max|theta|``.  The count ``cnt`` comes from Sturm counts at the band edges, so the
    solve stops as soon as exactly ``cnt`` converged values lie in the band.  Returns
    ``(lam, V)`` (V M-orthonormal), or None when ``max_vectors`` (default
    ``max(4 cnt, cnt + 12 block)``) are not enough: the caller falls back to ARPACK.
    """
    n = K.shape[0]
    b = int(block or BLOCK_SIZE)
    tol = BLOCK_TOL if tol is None else tol
    cap = int(min(max_vectors or max(4 * cnt, cnt + 12 * b), n // 2))
    sigma = shift.sigma
    rng = np.random.default_rng(20_100)
    Q = _m_orthonormal(shift.lu.solve(np.asarray(M @ rng.standard_normal((n, b)))), M)
    if Q is None:
        return None
    Vall = np.empty((n, cap + b))
    Vall[:, :b] = Q
    m, cols = b, []                  # cols[j] = Q_all^T M OP Q_j (the projected operator)
    while True:
        W = shift.lu.solve(np.asarray(M @ Vall[:, m - b:m]))
        V = Vall[:, :m]
        C = V.T @ (M @ W)
        W -= V @ C
        C2 = V.T @ (M @ W)           # second Gram-Schmidt pass
        W -= V @ C2
        C += C2
        cols.append(C)
        H = np.zeros((m, m))
        for j, Cj in enumerate(cols):
            H[:Cj.shape[0], j * b:(j + 1) * b] = Cj
        H = np.triu(H) + np.triu(H, 1).T     # symmetric: the upper part holds B_{j+1}^T
        Qn = _m_orthonormal(W, M)
        Bn = None if Qn is None else Qn.T @ (M @ W)
        with dense_blas_limit(m):
            theta, Y = sla.eigh(H)
        ok = np.abs(theta) > 0
        lam = np.full(theta.shape, np.inf)
        lam[ok] = sigma + 1.0 / theta[ok]
        res = np.zeros(m) if Bn is None else np.linalg.norm(Bn @ Y[-b:], axis=0)
        conv = ok & (res <= tol * np.abs(theta).max())
        inside = conv & (lam >= lo) & (lam < hi)
        if inside.sum() == cnt:
            return lam[inside], V @ Y[:, inside]
        if inside.sum() > cnt or Qn is None or m + b > cap:
            return None
        Vall[:, m:m + b] = Qn
        m += b


def solve_modes(K, M, band_hz=None, n_modes=None, *, sigma_hz=None, k_max=120,
                dense_below=200, tol=0.0):
    """Eigenpairs of K phi = omega^2 M phi in a frequency band or the n lowest.

    Parameters
    ----------
    K, M : sparse or dense (n, n)
        Symmetric stiffness (PSD) and mass (PSD) of the *constrained* system.
    band_hz : (f_lo, f_hi), optional
        Return every mode with f_lo <= f <= f_hi (Hz).  f_lo <= 0 includes
        rigid-body modes.
    n_modes : int, optional
        Instead of a band: the ``n_modes`` modes nearest ``sigma_hz``
        (default: the lowest).
    sigma_hz : float, optional
        Shift for ``n_modes`` (Hz).
    k_max : int
        Largest number of eigenpairs requested per shift.
    dense_below : int
        Systems with fewer DOFs are solved densely.
    tol : float
        ARPACK tolerance (0 = machine precision).

    Returns
    -------
    Modes

    Notes
    -----
    For a band, the number of eigenvalues in it is first counted exactly with
    Sturm counts (inertia of K - sigma M at the band edges); the band is bisected
    until each part holds at most ``k_max`` eigenvalues, and each part is solved
    with one shift at its centre (its eigenvalues are the nearest to it) and
    checked against its count.  If the factorisation needed off-diagonal pivots
    (no inertia available), the certification scheme of the module docstring is
    used instead.
    """
    n = K.shape[0]
    if K.shape != M.shape or K.shape[0] != K.shape[1]:
        raise ValueError("K, M: must be square and of equal shape")
    if (band_hz is None) == (n_modes is None):
        raise ValueError("band_hz / n_modes: give exactly one of them")
    dense = n < dense_below
    Ks = K if sp.issparse(K) else sp.csr_matrix(np.asarray(K, float))
    Ms = M if sp.issparse(M) else sp.csr_matrix(np.asarray(M, float))
    Ks, Ms = Ks.tocsc(), Ms.tocsc()
    if n_modes is not None:
        if not 1 <= n_modes < n:
            raise ValueError(f"n_modes: must lie in [1, {n - 1}]")
        sig = (TWO_PI * sigma_hz) ** 2 if sigma_hz else -1e-3 * _scale(Ks, Ms)
        if dense:
            lam, V = _dense_pairs(Ks, Ms, sig)
            order = np.argsort(np.abs(lam - sig))[:n_modes]
            lam, V = lam[order], V[:, order]
        else:
            lam, V = _eigsh(Ks, Ms, _Shift(Ks, Ms, sig), n_modes, tol)
        lam, Phi = _ritz(Ks, Ms, V)
        return Modes(_freq(lam), lam, Phi, 1)

    f_lo, f_hi = map(float, band_hz)
    if not f_hi > f_lo:
        raise ValueError("band_hz: need f_lo < f_hi")
    lam_hi = (TWO_PI * f_hi) ** 2
    lam_lo = (TWO_PI * f_lo) ** 2 if f_lo > 0 else -1e-6 * lam_hi
    empty = Modes(np.zeros(0), np.zeros(0), np.zeros((n, 0)), 1)
    if dense:
        lam, V = _dense_pairs(Ks, Ms, 0.5 * (lam_lo + lam_hi) * (1 + 1e-7))
        sel = (lam >= lam_lo) & (lam <= lam_hi)
        if not np.any(sel):
            return empty
        lam, Phi = _ritz(Ks, Ms, V[:, sel])
        return Modes(_freq(lam), lam, Phi, 1)

    lam, V, solves = band_pairs(Ks, Ms, lam_lo, lam_hi, k_max=k_max, tol=tol)
    if lam.size == 0:
        empty.n_solves = solves
        return empty
    lam, Phi = _ritz(Ks, Ms, V)
    return Modes(_freq(lam), lam, Phi, solves)


def band_pairs(Ks, Ms, lam_lo, lam_hi, *, k_max=120, tol=0.0, edges=None):
    """Raw eigenpairs ``lam_lo <= lam < lam_hi`` of sparse (K, M) (the band algorithm).

    The algorithm of :func:`solve_modes` (Sturm counts at the band edges,
    bisection to at most ``k_max`` per piece, one shift-invert Lanczos solve per
    piece), without the final Rayleigh-Ritz step.  ``edges`` maps shifts to
    factorisations (:class:`_Shift`) already made -- e.g. the static shift of a
    projection basis -- and is filled with those made here, so a caller can reuse
    them.  A piece with no eigenvalue below its lower edge is solved with the
    lower edge's own factorisation as the shift (its ``cnt`` nearest eigenvalues
    are exactly those in the piece), so the lowest piece costs no extra
    factorisation.  Returns ``(lam, V, n_solves)``, unsorted.
    """
    n = Ks.shape[0]
    edges = {} if edges is None else edges
    for e in (lam_lo, lam_hi):
        if e not in edges:
            edges[e] = _Shift(Ks, Ms, e)
    found_l, found_v = [], []
    solves = 0
    queue = [(lam_lo, lam_hi)]
    fallback = []
    while queue:
        a, b = queue.pop()
        ca, cb = edges[a].count, edges[b].count
        if ca is None or cb is None:
            fallback.append((a, b))
            continue
        cnt = cb - ca
        if cnt == 0:
            continue
        if cnt > min(k_max, n - 2):
            mid = 0.5 * (a + b)
            edges[mid] = _Shift(Ks, Ms, mid)
            queue += [(a, mid), (mid, b)]
            continue
        shift = edges[a] if ca == 0 else _Shift(Ks, Ms, 0.5 * (a + b) + 1e-7 * (b - a))
        found = _block_lanczos(Ks, Ms, shift, cnt, a, b) if n >= BLOCK_MIN_DOF else None
        lam, V = found if found is not None else _eigsh(Ks, Ms, shift, min(cnt + 2, n - 1), tol)
        solves += 1
        inside = (lam >= a) & (lam < b)
        if inside.sum() != cnt:
            fallback.append((a, b))
            continue
        found_l.append(lam[inside])
        found_v.append(V[:, inside])
    k = 16
    while fallback:            # interval certification without Sturm counts
        a, b = fallback.pop()
        shift = _Shift(Ks, Ms, 0.5 * (a + b) + 1e-7 * (b - a))
        kk = int(min(max(k, 6), k_max, n - 1))
        lam, V = _eigsh(Ks, Ms, shift, kk, tol)
        solves += 1
        dist = np.abs(lam - shift.sigma)
        r = dist.max() * (1 - 1e-9)
        complete = kk >= n - 1
        inside = (lam >= a) & (lam < b) & ((dist < r) | complete)
        found_l.append(lam[inside])
        found_v.append(V[:, inside])
        if complete or r >= 0.5 * (b - a) + 1e-7 * (b - a):
            continue
        density = kk / (2 * r)
        for lo, hi in ((a, shift.sigma - r), (shift.sigma + r, b)):
            if hi > lo:
                fallback.append((lo, hi))
                k = int(np.ceil(1.3 * density * (hi - lo))) + 6
    if not found_l:
        return np.zeros(0), np.zeros((n, 0)), solves
    return np.concatenate(found_l), np.hstack(found_v), solves


def _scale(K, M):
    """A positive scale of K / M (diagonal ratio), for default shifts."""
    kd = np.abs(K.diagonal())
    md = np.abs(M.diagonal())
    ok = md > 0
    return float(np.median(kd[ok] / md[ok])) if np.any(ok) else 1.0


@dataclass
class GuyanReduction:
    """Guyan (static) condensation onto master DOFs (thesis eqs 4.5-4.11).

    Attributes
    ----------
    K, M : ndarray (m, m)
        Reduced matrices K_hat (eq 4.7) and M_hat (eq 4.11).
    T : ndarray (n, m)
        Expansion u = T u_m (rows of the masters are the identity).
    masters, slaves : ndarray of int
    """

    K: np.ndarray
    M: np.ndarray
    T: np.ndarray
    masters: np.ndarray
    slaves: np.ndarray

    def expand(self, um):
        """Full-model vector(s) from master values (eq 4.5 with F_s = 0)."""
        return self.T @ um


def guyan(K, M, masters, *, pivot_tol=1e-11):
    """Guyan reduction of (K, M) onto ``masters`` (indices into K).

    K_ss is factorised after Jacobi scaling (unit diagonal); a relative pivot
    below ``pivot_tol`` means the slaves can move as a rigid body (K_ss
    singular) and raises ``ValueError``: add masters that restrain them.
    """
    K = sp.csc_matrix(K)
    M = sp.csc_matrix(M)
    n = K.shape[0]
    m = np.unique(np.asarray(masters, np.int64).ravel())
    if m.size == 0 or m.min() < 0 or m.max() >= n:
        raise ValueError(f"masters: need indices in [0, {n})")
    s = np.setdiff1d(np.arange(n), m)
    Kss = K[s][:, s].tocsc()
    Ksm = K[s][:, m].toarray()
    dg = Kss.diagonal()
    if np.any(dg <= 0):
        raise ValueError("masters: a slave DOF has no stiffness (K_ss singular)")
    d = 1.0 / np.sqrt(dg)
    S = sp.diags(d) @ Kss @ sp.diags(d)
    try:
        lu = spla.splu(S.tocsc(), permc_spec="MMD_AT_PLUS_A", diag_pivot_thresh=0.0,
                       options=dict(SymmetricMode=True))
    except RuntimeError as exc:
        raise ValueError(f"masters: K_ss is singular ({exc}); the slaves can move "
                         "as a rigid body") from None
    piv = np.abs(lu.U.diagonal())
    if not np.all(np.isfinite(piv)) or piv.min() < pivot_tol * piv.max():
        raise ValueError("masters: K_ss is (numerically) singular; the slaves can move "
                         "as a rigid body - add masters restraining them")
    X = d[:, None] * lu.solve(d[:, None] * Ksm)
    T = np.zeros((n, m.size))
    T[m, np.arange(m.size)] = 1.0
    T[s] = -X
    Kh = T.T @ (K @ T)
    Mh = T.T @ (M @ T)
    return GuyanReduction(0.5 * (Kh + Kh.T), 0.5 * (Mh + Mh.T), T, m, s)


@dataclass
class GuyanComparison:
    """Full versus Guyan-reduced frequencies.

    Attributes
    ----------
    f_full : ndarray (q,)
        Full-model frequencies (Hz).
    f_guyan : ndarray (q,)
        Frequency of the reduced mode (or doublet) matched to each full mode,
        NaN if none matches (MAC < ``min_mac``): the reduced model does not
        contain that mode (e.g. in-plane disc modes with UZ masters only).
    rel_error : ndarray (q,)
        (f_guyan - f_full) / f_full; Guyan is a Rayleigh-Ritz bound, >= 0.
    mac : ndarray (q,)
        Mass-weighted MAC of the full mode with the matched reduced mode,
        summed over a (near-)degenerate cluster (the squared cosine of the
        angle between the mode and the doublet's plane).
    """

    f_full: np.ndarray
    f_guyan: np.ndarray
    rel_error: np.ndarray
    mac: np.ndarray


def guyan_compare(K, M, masters, band_hz=None, n_modes=None, *, min_mac=0.5,
                  cluster_rtol=1e-5):
    """Compare full and Guyan-reduced modes (thesis §4.2.3).

    Each full-model mode in ``band_hz`` (or of the ``n_modes`` lowest) is matched
    to the reduced mode, or cluster of near-equal reduced modes, with the
    largest MAC after expansion u = T u_m.
    """
    full = solve_modes(K, M, band_hz=band_hz, n_modes=n_modes)
    q = len(full)
    if q == 0:
        raise ValueError("band_hz: no full-model modes in the band")
    red = guyan(K, M, masters)
    lam, Y = sla.eigh(red.K, red.M)
    keep = min(lam.size, 2 * q + 10)
    lam, Y = lam[:keep], Y[:, :keep]
    Phi_r = red.T @ Y
    Ms = sp.csr_matrix(M)
    C = mac_matrix(full.shapes, Phi_r, Ms)                   # (q, keep)
    fr = _freq(lam)
    # clusters of (near-)degenerate reduced modes
    cl = np.concatenate([[0], np.cumsum(np.diff(lam) > cluster_rtol * np.abs(lam[1:]))])
    fg = np.full(q, np.nan)
    best = np.zeros(q)
    for i in range(q):
        sums = np.bincount(cl, weights=C[i])
        k = int(np.argmax(sums))
        best[i] = sums[k]
        if sums[k] >= min_mac:
            fg[i] = fr[cl == k].mean()
    return GuyanComparison(full.freq_hz, fg, (fg - full.freq_hz) / full.freq_hz, best)


@dataclass
class DiscModes:
    """Circumferential classification of disc modes (see module docstring).

    Attributes
    ----------
    order : ndarray of int (m,)
        Nodal-diameter order n* (0 = axisymmetric out-of-plane), -1 if not
        classified as an out-of-plane harmonic mode.
    dominance : ndarray (m,)
        Share of the mean-square transverse displacement in harmonic n*.
    transverse : ndarray (m,)
        Share of the transverse displacement in the total (1 if no in-plane
        data given).
    nodal_circles : ndarray of int (m,)
        Sign changes of the n*-harmonic amplitude across the rings.
    spectrum : ndarray (m, n_max + 1)
        Share of each harmonic.
    """

    order: np.ndarray
    dominance: np.ndarray
    transverse: np.ndarray
    nodal_circles: np.ndarray
    spectrum: np.ndarray


def _rings(radius, theta, rtol=1e-3):
    """Group nodes into rings: sorted radii split where the gap exceeds rtol * max r."""
    if radius is None:
        return [np.arange(theta.size)]
    r = np.asarray(radius, float)
    order = np.argsort(r)
    gaps = np.diff(r[order]) > rtol * np.abs(r).max()
    labels = np.concatenate([[0], np.cumsum(gaps)])
    return [order[labels == k] for k in range(labels[-1] + 1)]


def disc_mode_order(w, theta, *, radius=None, inplane=None, n_max=None, dominance=0.5,
                    transverse_min=0.5):
    """Nodal-diameter order of disc modes from the circumferential Fourier content.

    Parameters
    ----------
    w : ndarray (n_nodes,) or (n_nodes, m)
        Transverse (out-of-plane) displacement of the disc nodes.
    theta : ndarray (n_nodes,)
        Node angles (rad).
    radius : ndarray (n_nodes,), optional
        Node radii, to group nodes into rings (one ring if omitted).
    inplane : ndarray (n_nodes, m) or (n_nodes, 2, m), optional
        In-plane displacement (magnitude, or the two components).
    n_max : int, optional
        Highest harmonic fitted (default: (smallest ring size - 1) // 2).
    dominance, transverse_min : float
        Thresholds of the rule (module docstring).

    Returns
    -------
    DiscModes
    """
    w = np.asarray(w, float)
    single = w.ndim == 1
    W = w[:, None] if single else w
    th = np.asarray(theta, float).ravel()
    if th.size != W.shape[0]:
        raise ValueError("theta: need one angle per node of w")
    rings = _rings(radius, th)
    n_cap = min(r.size for r in rings) // 2 - (1 if min(r.size for r in rings) % 2 == 0 else 0)
    n_max = n_cap if n_max is None else int(n_max)
    if n_max < 0 or n_max > n_cap:
        raise ValueError(f"n_max: must lie in [0, {n_cap}] for rings of "
                         f"{min(r.size for r in rings)} nodes")
    m = W.shape[1]
    power = np.zeros((m, n_max + 1))
    total = np.zeros(m)
    coef = []  # per ring (m, n_max+1, 2)
    for idx in rings:
        t = th[idx]
        cols = [np.ones_like(t)]
        for k in range(1, n_max + 1):
            cols += [np.cos(k * t), np.sin(k * t)]
        A = np.stack(cols, axis=1)
        c, *_ = np.linalg.lstsq(A, W[idx], rcond=None)          # (2 n_max + 1, m)
        ab = np.zeros((m, n_max + 1, 2))
        ab[:, 0, 0] = c[0]
        ab[:, 1:, 0] = c[1::2].T
        ab[:, 1:, 1] = c[2::2].T
        wr = idx.size / th.size
        power[:, 0] += wr * ab[:, 0, 0] ** 2
        power[:, 1:] += wr * 0.5 * (ab[:, 1:, 0] ** 2 + ab[:, 1:, 1] ** 2)
        total += wr * np.mean(W[idx] ** 2, axis=0)
        coef.append(ab)
    total = np.where(total > 0, total, 1.0)
    spec = power / total[:, None]
    nstar = np.argmax(spec, axis=1)
    dom = spec[np.arange(m), nstar]
    if inplane is None:
        trans = np.ones(m)
    else:
        wsum = (W ** 2).sum(axis=0)
        trans = wsum / np.maximum(wsum + _inplane_sq(inplane, W.shape[0], m), 1e-300)
    order = np.where((dom >= dominance) & (trans >= transverse_min), nstar, -1)
    circles = np.zeros(m, int)
    if radius is not None and len(rings) > 1:
        rr = np.array([np.mean(np.asarray(radius, float)[i]) for i in rings])
        srt = np.argsort(rr)
        C = np.stack(coef, axis=0)[srt]                            # (rings, m, n+1, 2)
        for j in range(m):
            ab = C[:, j, nstar[j], :]
            big = np.argmax(np.hypot(ab[:, 0], ab[:, 1]))
            ref = ab[big] / max(np.hypot(*ab[big]), 1e-300)
            amp = ab @ ref
            amp = amp[np.abs(amp) > 1e-3 * np.abs(amp).max(initial=0)]
            circles[j] = int(np.sum(np.diff(np.sign(amp)) != 0))
    out = DiscModes(order, dom, trans, circles, spec)
    if single:
        return DiscModes(order[:1], dom[:1], trans[:1], circles[:1], spec[:1])
    return out


def _sign_changes(f, floor=0.05):
    f = np.asarray(f, float)
    keep = np.abs(f) > floor * np.abs(f).max(initial=0)
    sg = np.sign(f[keep])
    return int(np.sum(sg[1:] != sg[:-1]))


def _inplane_sq(inplane, n_nodes, m):
    """Sum over nodes of the squared in-plane displacement, per mode (m,).

    Accepts magnitudes (n,) / (n, m) or components (n, 2) for one mode / (n, 2, m).
    """
    ip = np.asarray(inplane, float)
    if ip.ndim == 1:
        ip = ip[:, None]
    elif ip.ndim == 2 and ip.shape != (n_nodes, m) and ip.shape == (n_nodes, 2) and m == 1:
        ip = ip[:, :, None]
    if ip.ndim == 3 and ip.shape[0] == n_nodes and ip.shape[2] == m:
        return (ip ** 2).sum(axis=(0, 1))
    if ip.shape != (n_nodes, m):
        raise ValueError(f"inplane: shape must be ({n_nodes}, {m}) or ({n_nodes}, 2, {m})")
    return (ip ** 2).sum(axis=0)


def _even_odd_fit(w, s, rho, deg):
    """Fit w ~ sum_ij c_ij P_i(s) P_j(rho), j <= 2; return C (deg+1, 3), even and odd norms."""

    deg = int(min(deg, max(w.size // 3 - 1, 0)))
    Ps = L.legvander(s, deg)
    Pr = L.legvander(rho, 2)
    A = Ps[:, :, None] * Pr[:, None, :]
    c, *_ = np.linalg.lstsq(A.reshape(w.size, -1), w, rcond=None)
    C = c.reshape(deg + 1, 3)
    even = np.einsum("nij,ij->n", A[:, :, [0, 2]], C[:, [0, 2]])
    odd = A[:, :, 1] @ C[:, 1]
    return C, float(even @ even), float(odd @ odd)


def pad_mode_label(w, s, rho, *, ear=None, inplane=None, ear_min=0.6, transverse_min=0.5,
                   deg_s=8):
    """Bending / twisting / ear labels of pad modes (thesis §4.4.2; rule in module docstring).

    Parameters
    ----------
    w : ndarray (n_nodes,) or (n_nodes, m)
        Out-of-plane displacement of the pad nodes.
    s, rho : ndarray (n_nodes,)
        Normalised coordinates along (circumferential) and across (radial)
        the pad, each in [-1, 1].
    ear : ndarray of bool (n_nodes,), optional
        Nodes on the ears.
    inplane : ndarray (n_nodes, m) or (n_nodes, 2, m), optional
        In-plane displacement (magnitude or components).
    ear_min, transverse_min : float
        Thresholds of the rule.
    deg_s : int
        Legendre degree along the pad.

    Returns
    -------
    list of str
        'B<k>', 'T<k>', 'BE', 'TE' or 'IP' per mode.
    """

    W = np.asarray(w, float)
    W = W[:, None] if W.ndim == 1 else W
    n, m = W.shape
    s = np.asarray(s, float).ravel()
    rho = np.asarray(rho, float).ravel()
    if s.size != n or rho.size != n:
        raise ValueError("s, rho: need one value per node of w")
    if np.abs(s).max() > 1 + 1e-9 or np.abs(rho).max() > 1 + 1e-9:
        raise ValueError("s, rho: must be normalised to [-1, 1]")
    ear = np.zeros(n, bool) if ear is None else np.asarray(ear, bool).ravel()
    if ear.size != n:
        raise ValueError("ear: need one flag per node of w")
    body = ~ear
    ip2 = None if inplane is None else _inplane_sq(inplane, n, m)
    grid = np.linspace(-1, 1, 401)
    labels = []
    for j in range(m):
        wj = W[:, j]
        tot = float(wj @ wj)
        if ip2 is not None and tot / max(tot + ip2[j], 1e-300) < transverse_min:
            labels.append("IP")
            continue
        if np.any(ear) and float(wj[ear] @ wj[ear]) >= ear_min * tot:
            _, e, o = _even_odd_fit(wj[ear], s[ear], rho[ear], 2)
            labels.append("BE" if e >= o else "TE")
            continue
        C, e, o = _even_odd_fit(wj[body], s[body], rho[body], deg_s)
        Pg = L.legvander(grid, C.shape[0] - 1)
        if e >= o:
            centre = Pg @ (C[:, 0] - 0.5 * C[:, 2])              # P_2(0) = -1/2
            labels.append(f"B{max(_sign_changes(centre) - 1, 0)}")
        else:
            labels.append(f"T{_sign_changes(Pg @ C[:, 1])}")
    return labels
