"""Pairing of two eigenvalue solutions and the convergence of the projection (projected versus direct)."""

from __future__ import annotations

import warnings

import numpy as np
import pandas as pd
import scipy.sparse as sp

from squeal.io import checks
from squeal.io.deferred import linear_sum_assignment
from squeal.solve.cea.solver import complex_modes
from squeal.solve.modal import TWO_PI
from squeal.solve.projection import assemble_basis, interface_loads, modal_loads, normal_modes, static_vectors
from squeal.solve.tracking import mac_matrix

__all__ = ["match_modes", "convergence_study"]

#: What the reference stiffness of a projection basis is (in the message when it is not symmetric).
_SYM_WHAT = " (the reference stiffness without the friction part)"


def match_modes(s_ref, s, V_ref=None, V=None, mac_weight=0.0):
    """Pair eigenvalues of two solutions (Hungarian on ``|s_i - s_j|/|s_i|``).

    Optionally adds ``mac_weight * (1 - MAC)``.  Returns index arrays
    ``(i_ref, j)`` of matched pairs (as many as the shorter solution has).

    Parameters
    ----------
    s_ref : (p,) array_like
        Reference eigenvalues (e.g. a direct solve).
    s : (q,) array_like
        Eigenvalues to pair with them (e.g. a projected solve).
    V_ref, V : (n, p), (n, q) ndarray, optional
        Eigenvectors, used only with ``mac_weight > 0``.
    mac_weight : float
        Weight of the shape term ``1 - MAC`` in the cost.

    Returns
    -------
    i_ref, j : int ndarrays
        ``s_ref[i_ref[k]]`` is paired with ``s[j[k]]``; empty if either solution is empty.

    Raises
    ------
    ValueError
        If the eigenvectors' shapes do not match (from the MAC's matrix products).

    Examples
    --------
    >>> import numpy as np
    >>> i, j = match_modes(np.array([1.0 + 10j, 2.0 + 20j]), np.array([2.1 + 20j, 1.1 + 10j]))
    >>> j.tolist()
    [1, 0]
    """
    s_ref = np.asarray(s_ref)
    s = np.asarray(s)
    if s_ref.size == 0 or s.size == 0:
        return np.zeros(0, int), np.zeros(0, int)
    cost = np.abs(s_ref[:, None] - s[None, :]) / np.maximum(np.abs(s_ref[:, None]), 1e-300)
    if mac_weight and V_ref is not None and V is not None:
        cost = cost + mac_weight * (1.0 - mac_matrix(V_ref, V))
    return linear_sum_assignment(cost)


def convergence_study(K, M, C, fmin_hz, fmax_hz, K_sym, interface_dofs=None, *,
                      pairs=None, coupling=None, enrich_factor=1.0,
                      cutoff_factors=(1.2, 1.5, 2.0, 3.0), n_static=(0, None),
                      static_shift_hz=0.0, reference=None, dense_max=800):
    """Projected-versus-direct eigenvalue error as the basis grows.

    For each ``cutoff_factor`` x ``n_static`` combination a basis is built as
    in :func:`build_basis` (the reference modes and static solves are computed
    once) and the projected eigenvalues in the band are matched to the direct
    ones (``reference=(s, V)``, or computed by :func:`complex_modes`).

    Returns
    -------
    pandas.DataFrame
        One row per basis: ``cutoff_factor, n_static_req (-1 = all), n_modes,
        n_static, size, n_ref, n_found, max_abs_ds, max_rel_ds, max_dsigma,
        max_df_hz`` (largest errors over the reference modes in the band;
        ``ds`` and ``dsigma`` in 1/s).
    """
    if reference is None:
        reference = complex_modes(K, M, C, fmin_hz, fmax_hz, vectors=False)
    s_ref = np.asarray(reference[0])
    n = checks.square_matrix("K", K)
    checks.symmetric_matrix("K_sym", K_sym, what=_SYM_WHAT)
    top = max(cutoff_factors) * fmax_hz
    lam_all, Phi_all = normal_modes(K_sym, M, top, None, dense_max)
    L = np.hstack([interface_loads(n, interface_dofs, pairs),
                   modal_loads(coupling, lam_all, Phi_all, enrich_factor * fmax_hz, n)])
    X, a = static_vectors(K_sym, M, L, static_shift_hz) if L.shape[1] else (None, 0.0)
    Mfull = M if sp.issparse(M) else np.asarray(M)
    rows = []
    wide = (max(0.0, fmin_hz * 0.9), fmax_hz * 1.1)
    for cf in cutoff_factors:
        keep = lam_all <= (TWO_PI * cf * fmax_hz) ** 2
        if enrich_factor > cf and coupling:
            warnings.warn("enrich_factor > cutoff_factor: modal loads use modes outside "
                          "the basis", RuntimeWarning, stacklevel=2)
        for ns in n_static:
            b = assemble_basis(Mfull, lam_all[keep], Phi_all[:, keep], X, L, a, ns,
                                1e-10, cf * fmax_hz)
            s, _ = complex_modes(K, M, C, wide[0], wide[1], method="projected", basis=b,
                                 vectors=False)
            i, j = match_modes(s_ref, s)
            ds = np.full(s_ref.size, np.inf + 0j)
            ds[i] = s[j] - s_ref[i]
            rows.append(dict(
                cutoff_factor=cf, n_static_req=-1 if ns is None else ns,
                n_modes=b.n_modes, n_static=b.n_static, size=b.size, n_ref=s_ref.size,
                n_found=int(np.sum(np.isfinite(ds))),
                max_abs_ds=float(np.max(np.abs(ds))) if ds.size else 0.0,
                max_rel_ds=float(np.max(np.abs(ds) / np.abs(s_ref))) if ds.size else 0.0,
                max_dsigma=float(np.max(np.abs(ds.real))) if ds.size else 0.0,
                max_df_hz=float(np.max(np.abs(ds.imag)) / TWO_PI) if ds.size else 0.0,
            ))
    return pd.DataFrame(rows)
