r"""Guyan (static) reduction onto master DOFs and its comparison with the full model (thesis §4.2.2-4.2.3).

With masters m and slaves s, u_s = -K_ss^-1 K_sm u_m, i.e. u = T u_m with
T = [I; -K_ss^-1 K_sm]; K_hat = T^T K T = K_mm - K_ms K_ss^-1 K_sm (eq 4.7)
and M_hat = T^T M T, which expands to eq 4.11.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg as sla
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from squeal.solve.modal.band import solve_modes
from squeal.solve.modal.modes import frequency_hz
from squeal.solve.tracking import mac_matrix

__all__ = ["GuyanReduction", "guyan", "GuyanComparison", "guyan_compare"]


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
    fr = frequency_hz(lam)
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
