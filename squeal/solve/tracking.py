r"""Mode tracking across parameter sweeps (eigenvector correlation, thesis §7.3.1).

Eigenpairs at consecutive sweep points are matched by complex MAC with the
Hungarian algorithm and an extrapolated-eigenvalue tie-break, so each physical
branch keeps one label; :func:`branch_summary` finds unstable branches, their
onset and the coalescing partner (the mirror image -sigma + j omega).

:func:`mac_matrix` is the package's one modal assurance criterion (real modes of
Ch 4, complex modes of Ch 7 and Ch 8).  :func:`link_unstable` is the Chapter 8
mode of the tracker: it links only the unstable eigenvalues between consecutive
grid points (see its docstring for why it is not folded into :func:`track_modes`).
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from squeal.io.deferred import linear_sum_assignment

__all__ = ["mac_matrix", "track_modes", "branch_summary", "TRACK_MAC_MIN", "TRACK_FREQ_GATE",
           "LINK_MARGIN", "GATE_MARGIN", "gated_assignment", "link_unstable", "link_unstable_points"]


def mac_matrix(A, B, M=None):
    r"""Complex modal assurance criterion ``|a_i^H W b_j|^2 / ((a_i^H W a_i)(b_j^H W b_j))``.

    ``W = M`` if given, else the identity.  Values in [0, 1].

    Parameters
    ----------
    A : (n,) or (n, p) array_like
        Mode shapes (columns), real or complex.
    B : (n,) or (n, q) array_like
        Mode shapes to compare with.
    M : (n, n) array or sparse matrix, optional
        Weighting matrix (e.g. the mass matrix); the identity if omitted.

    Returns
    -------
    (p, q) ndarray
        ``MAC[i, j]`` of column ``i`` of ``A`` against column ``j`` of ``B``.

    Raises
    ------
    ValueError
        If the shapes of ``A``, ``B`` and ``M`` do not match (from the matrix products).

    Examples
    --------
    >>> import numpy as np
    >>> mac_matrix(np.eye(2), np.array([[1.0, 1.0], [0.0, 1.0]])).round(2)
    array([[1. , 0.5],
           [0. , 0.5]])
    """
    A = np.atleast_2d(np.asarray(A).T).T
    B = np.atleast_2d(np.asarray(B).T).T
    WB = B if M is None else M @ B
    WA = A if M is None else M @ A
    num = np.abs(np.conj(A).T @ WB) ** 2
    da = np.real(np.sum(np.conj(A) * WA, axis=0))
    db = np.real(np.sum(np.conj(B) * WB, axis=0))
    return num / np.maximum(np.outer(da, db), 1e-300)


def track_modes(modes, *, mac_min=0.3, mac_sure=0.9, max_rel_jump=0.2, tie_weight=0.1,
                M=None):
    """Label eigenpairs across a sweep so that each physical branch keeps one label.

    Consecutive points are matched by the Hungarian algorithm
    (``scipy.optimize.linear_sum_assignment``) on the cost

        (1 - MAC_ij) + tie_weight * |s_j - s_hat_i| / (max_rel_jump |s_hat_i|)

    where ``s_hat_i`` is branch ``i``'s eigenvalue extrapolated linearly from
    its last two points (its last value if it has one).  The MAC term decides
    when shapes differ (a crossing of orthogonal modes); the eigenvalue term
    breaks ties (an exact crossing, or the two members of a coalesced flutter
    pair, whose shapes are conjugate).  A pair is allowed only if
    ``MAC >= mac_min`` and ``|s_j - s_hat_i| <= max_rel_jump |s_hat_i|``, or if
    ``MAC >= mac_sure`` (the same shape, however far the eigenvalue moved); a mode
    left unmatched starts a new branch (entering the band), a branch left
    unmatched ends (leaving the band).  Labels are integers in order of first
    appearance (at the first point: in order of frequency).

    Parameters
    ----------
    modes : sequence of (s, V) or None
        One entry per sweep point; ``V`` may be ``None`` (eigenvalue
        proximity only).  ``None`` entries (failed points) are skipped: the
        branches continue from the last successful point.
    mac_min : float
        Smallest MAC of a pair whose eigenvalue moved by at most ``max_rel_jump``.
    mac_sure : float
        MAC above which a pair is allowed however far its eigenvalue moved.
    max_rel_jump : float
        Largest relative move ``|s_j - s_hat_i| / |s_hat_i|`` of a pair below ``mac_sure``.
    tie_weight : float
        Weight of the eigenvalue term of the cost (breaks MAC ties).
    M : (n, n) array or sparse matrix, optional
        Weighting matrix for the MAC (:func:`mac_matrix`).

    Returns
    -------
    list of int ndarrays
        The branch label of each eigenvalue of each point (``None`` for skipped points).

    Raises
    ------
    ValueError
        If a point's eigenvectors do not match its eigenvalues or the other points' DOFs
        (from the MAC's matrix products).

    Examples
    --------
    >>> import numpy as np
    >>> from squeal.solve.cea import complex_modes
    >>> modes = [complex_modes(np.array([[2.0, p], [-1.0, 2.0]]) * 1e6, np.eye(2)) for p in (0.0, 0.5)]
    >>> [labels.tolist() for labels in track_modes(modes)]
    [[0, 1], [0, 1]]
    """
    labels: list = []
    next_label = 0
    prev = None  # (s, V, labels) of last successful point
    history: dict[int, list] = {}  # label -> recent eigenvalues
    for entry in modes:
        if entry is None:
            labels.append(None)
            continue
        s, V = np.asarray(entry[0]), entry[1]
        if prev is None:
            lab = np.arange(next_label, next_label + s.size)
            next_label += s.size
        else:
            ps, pV, plab = prev
            lab = np.full(s.size, -1)
            if ps.size and s.size:
                shat = np.array([_extrapolate(history[l]) for l in plab])
                dist = np.abs(s[None, :] - shat[:, None]) / np.maximum(np.abs(shat[:, None]),
                                                                        1e-300)
                if V is not None and pV is not None:
                    mac = mac_matrix(pV, V, M)
                else:
                    mac = np.ones((ps.size, s.size))
                allowed = ((mac >= mac_min) & (dist <= max_rel_jump)) | (mac >= mac_sure)
                cost = (1.0 - mac) + tie_weight * np.minimum(dist / max_rel_jump, 2.0)
                a, b = ps.size, s.size
                big = 1e6
                aug = np.full((a + b, b + a), big)
                aug[:a, :b] = np.where(allowed, cost, big)
                aug[np.arange(a), b + np.arange(a)] = 1.0 + 2 * tie_weight  # row unmatched
                aug[a + np.arange(b), np.arange(b)] = 1.0 + 2 * tie_weight  # col unmatched
                aug[a:, b:] = 0.0
                r, c = linear_sum_assignment(aug)
                for i, j in zip(r, c):
                    if i < a and j < b and allowed[i, j]:
                        lab[j] = plab[i]
            new = lab < 0
            lab[new] = np.arange(next_label, next_label + new.sum())
            next_label += int(new.sum())
        for l, v in zip(lab, s):
            history.setdefault(int(l), []).append(v)
            history[int(l)] = history[int(l)][-2:]
        labels.append(lab)
        prev = (s, V, lab)
    return labels


def _extrapolate(h):
    return h[-1] if len(h) < 2 else 2 * h[-1] - h[-2]


def branch_summary(table: pd.DataFrame, *, partner_rel_tol=0.05):
    """One row per tracked branch: instability, onset and coalescing partner.

    Parameters
    ----------
    table : DataFrame
        A :class:`SweepResult` table (columns ``param, point, branch, sigma,
        omega, unstable``).
    partner_rel_tol : float
        A partner must lie within this relative distance of the branch's
        mirror image ``-sigma + j omega`` at the first unstable point.

    Returns
    -------
    DataFrame with columns ``branch, n_points, param_first, param_last,
    f_hz_first, f_hz_last, max_sigma, param_at_max_sigma, f_hz_at_max_sigma,
    unstable, onset_param, partner`` (``partner``: label of the branch it
    coalesced with, -1 if none/stable; ``onset_param``: parameter where
    ``sigma`` crosses the threshold, interpolated linearly).
    """
    rows = []
    for lab, g in table.groupby("branch", sort=True):
        g = g.sort_values("point")
        imax = g["sigma"].idxmax()
        unstable = bool(g["unstable"].any())
        onset, partner = np.nan, -1
        if unstable:
            first = g.index[g["unstable"].to_numpy()][0]
            pos = list(g.index).index(first)
            p1 = g.loc[first]
            if pos > 0:
                p0 = g.iloc[pos - 1]
                t0 = p0["sigma"] - p0.get("sigma_thr", 0.0)
                t1 = p1["sigma"] - p1.get("sigma_thr", 0.0)
                onset = p0["param"] + (p1["param"] - p0["param"]) * (-t0) / (t1 - t0)
            else:
                onset = p1["param"]
            at = table[(table["point"] == p1["point"]) & (table["branch"] != lab)]
            if len(at):
                mirror = -p1["sigma"] + 1j * p1["omega"]
                d = np.abs(at["sigma"].to_numpy() + 1j * at["omega"].to_numpy() - mirror)
                k = int(np.argmin(d))
                if d[k] <= partner_rel_tol * abs(mirror):
                    partner = int(at["branch"].iloc[k])
        rows.append(dict(
            branch=int(lab), n_points=len(g),
            param_first=g["param"].iloc[0], param_last=g["param"].iloc[-1],
            f_hz_first=g["f_hz"].iloc[0], f_hz_last=g["f_hz"].iloc[-1],
            max_sigma=g.loc[imax, "sigma"], param_at_max_sigma=g.loc[imax, "param"],
            f_hz_at_max_sigma=g.loc[imax, "f_hz"], unstable=unstable,
            onset_param=onset, partner=partner))
    return pd.DataFrame(rows)


#: Linking of unstable eigenvalues between consecutive grid points (:func:`link_unstable`).
#: Over all Chapter 8 sweeps the MAC between consecutive unstable points that the general
#: tracker puts on one branch is >= 0.36 (a 50 MN/m step changes a mode's shape a lot near a
#: coalescence) and between points it puts on different branches <= 0.33; the threshold
#: lies in that gap.
TRACK_MAC_MIN = 0.35
TRACK_FREQ_GATE = 0.2
#: Margin of a linking decision, in the units of the linking cost (1 - MAC + 0.5 |df|/f):
#: a link is *ambiguous* when another admissible partner of either of its two ends costs at
#: most this much more (or less).  Round-off moves a cost by far less than 1e-4 (a MAC
#: between eigenvectors of a coalesced pair moves by O(sqrt(eps))), so a decision outside
#: the margin cannot flip with the BLAS kernel, the thread count or the DOF order.
LINK_MARGIN = 0.1
#: Margin on the MAC gate of a link: a link whose MAC lies within this of
#: :data:`TRACK_MAC_MIN` is ambiguous, and a partner within it counts as an alternative.
GATE_MARGIN = 0.03


def _assign(cost, ok, unmatched):
    """Least-cost assignment with every row and column free to stay unmatched at ``unmatched``.

    Returns (total cost, chosen real pairs).
    """
    a, b = cost.shape
    big = 1e6
    aug = np.full((a + b, b + a), big)
    aug[:a, :b] = np.where(ok, cost, big)
    aug[np.arange(a), b + np.arange(a)] = unmatched
    aug[a + np.arange(b), np.arange(b)] = unmatched
    aug[a:, b:] = 0.0
    r, c = linear_sum_assignment(aug)
    pairs = [(int(i), int(j)) for i, j in zip(r, c) if i < a and j < b and ok[i, j]]
    return float(aug[r, c].sum()), pairs


def gated_assignment(cost, allowed, margin=0.0, candidates=None, sure=None, unmatched=0.5):
    """One-to-one assignment on ``cost`` among ``allowed`` pairs, each pair flagged if ambiguous.

    The Hungarian algorithm (``scipy.optimize.linear_sum_assignment``) pairs rows
    with columns at least total cost, using only ``allowed`` entries; a row or a
    column left unmatched costs ``unmatched`` (so a pair is made whenever its
    cost is below ``2 * unmatched``).  A chosen pair ``(i, j)`` is *ambiguous*
    when a second reading of the same numbers is within ``margin``: the best
    assignment without that pair (over ``candidates``, default ``allowed``)
    costs at most ``margin`` more than the best one; or when the pair is not in
    ``sure`` (it passes its gates by less than their margins).

    The rule that makes a decision independent of round-off: a caller never
    acts on *which* of two near-equal readings the solver chose; it takes an
    ambiguous pair's canonical action (do not link, mark the row ambiguous),
    which is the same whichever of them was chosen.

    Parameters
    ----------
    cost : (a, b) array_like of float
    allowed : (a, b) array_like of bool
        Pairs that may be chosen.
    margin : float
        Decision margin, in the units of ``cost``.
    candidates : (a, b) array_like of bool, optional
        Pairs an alternative reading may use (e.g. ``allowed`` with the gates
        widened by their margins).
    sure : (a, b) array_like of bool, optional
        Pairs clear of their gates; a chosen pair outside it is ambiguous.
    unmatched : float
        Cost of leaving a row or a column unmatched.

    Returns
    -------
    list of (int, int, bool)
        ``(row, column, ambiguous)`` of each chosen pair, by row.

    Raises
    ------
    ValueError
        ``cost`` and ``allowed`` not 2-D of one shape; a negative or non-finite margin.

    Examples
    --------
    >>> import numpy as np
    >>> c = np.array([[0.10, 0.15], [0.90, 0.80]])
    >>> gated_assignment(c, np.ones((2, 2), bool), margin=0.2)
    [(0, 0, True), (1, 1, True)]
    >>> gated_assignment(c, np.ones((2, 2), bool), margin=0.1)
    [(0, 0, False), (1, 1, False)]
    """
    cost = np.asarray(cost, float)
    allowed = np.asarray(allowed, bool)
    if cost.ndim != 2 or cost.shape != allowed.shape:
        raise ValueError(f"cost and allowed must be 2-D of one shape, got {cost.shape} and {allowed.shape}")
    if not (np.isfinite(margin) and margin >= 0):
        raise ValueError(f"margin must be finite and >= 0, got {margin!r}")
    cand = allowed if candidates is None else (np.asarray(candidates, bool) | allowed)
    sure = allowed if sure is None else np.asarray(sure, bool)
    if not allowed.any():
        return []
    total, pairs = _assign(cost, allowed, unmatched)
    out = []
    for i, j in sorted(pairs):
        alt = cand.copy()
        alt[i, j] = False
        amb = (_assign(cost, alt, unmatched)[0] <= total + margin) or not sure[i, j]
        out.append((i, j, bool(amb)))
    return out


def link_unstable_points(points, reduced, M=None, mac_min=TRACK_MAC_MIN, f_gate=TRACK_FREQ_GATE,
                         margin=LINK_MARGIN, gate_margin=GATE_MARGIN):
    """Track id of every unstable point, and whether each track starts / ends at an ambiguous link.

    Between grid points ``i - 1`` and ``i`` the unstable sets are paired
    one-to-one (:func:`gated_assignment`) on ``1 - MAC + 0.5 |df|/f``, a link
    allowed if ``MAC >= mac_min`` and ``|df|/f <= f_gate``; MAC of the reduced
    vectors (the basis is M-orthonormal).  A link is made only if it is
    unambiguous (no alternative within ``margin``, MAC not within
    ``gate_margin`` of ``mac_min``): where two readings of the same numbers
    are that close, the track ends and a new one starts, and both ends are
    flagged, so the outcome does not depend on round-off.  Unlinked points
    start a new track.  Tracks are numbered in order of (point, frequency),
    independent of the mode order within a point.

    Parameters
    ----------
    points : DataFrame
        One row per unstable point: ``point`` (grid index), ``f_hz``.
    reduced : dict
        ``{point: vectors}``, the columns in the order of that point's rows.
    M : optional weighting matrix of the MAC.

    Returns
    -------
    (track, ambiguous_start, ambiguous_end) : int ndarray, bool ndarray, bool ndarray
        Per row of ``points``: the track, and whether an ambiguous link was cut
        just before (start) or after (end) this point.
    """
    n = len(points)
    track = np.full(n, -1)
    amb_start = np.zeros(n, bool)
    amb_end = np.zeros(n, bool)
    if not n:
        return track, amb_start, amb_end
    nxt = 0
    pt_col = points["point"].to_numpy()
    f_all = points["f_hz"].to_numpy(float)
    prev_idx, prev_pt = np.zeros(0, int), None
    for pt in sorted(np.unique(pt_col)):
        idx = np.flatnonzero(pt_col == pt)
        order = np.argsort(f_all[idx], kind="stable")
        idx_sorted = idx[order]
        Y = reduced[int(pt)]
        if prev_pt is not None and pt == prev_pt + 1 and prev_idx.size:
            Yp = reduced[int(prev_pt)]
            pos_prev = {k: q for q, k in enumerate(np.flatnonzero(pt_col == prev_pt))}
            pos_cur = {k: q for q, k in enumerate(idx)}
            mac = mac_matrix(Yp, Y, M)[np.ix_([pos_prev[k] for k in prev_idx],
                                              [pos_cur[k] for k in idx_sorted])]
            fp = f_all[prev_idx][:, None]
            fc = f_all[idx_sorted][None, :]
            df = np.abs(fc - fp) / fp
            cost = 1 - mac + 0.5 * df
            allowed = (mac >= mac_min) & (df <= f_gate)
            cand = (mac >= mac_min - gate_margin) & (df <= f_gate)
            sure = (mac >= mac_min + gate_margin) & (df <= f_gate)
            for i, j, amb in gated_assignment(cost, allowed, margin, cand, sure):
                if amb:   # cut, and flag every end an alternative reading would link
                    lim = cost[i, j] + margin
                    amb_end[prev_idx[cand[:, j] & (cost[:, j] <= lim)]] = True
                    amb_start[idx_sorted[cand[i] & (cost[i] <= lim)]] = True
                    amb_end[prev_idx[i]] = True
                    amb_start[idx_sorted[j]] = True
                else:
                    track[idx_sorted[j]] = track[prev_idx[i]]
        for j in idx_sorted:
            if track[j] < 0:
                track[j] = nxt
                nxt += 1
        prev_idx, prev_pt = idx_sorted, pt
    return track, amb_start, amb_end


def link_unstable(points, reduced, M=None, mac_min=TRACK_MAC_MIN, f_gate=TRACK_FREQ_GATE,
                  margin=LINK_MARGIN):
    """Track id of every unstable point (:func:`link_unstable_points` without the flags).

    The Chapter 7 and 8 episodes are runs of one track.  It is kept beside
    :func:`track_modes` rather than merged into it because it links only the
    unstable eigenvalues of each grid point: :func:`track_modes` labels every
    eigenpair, and at a coalescence it may swap the two members of the pair,
    which would split or merge an episode.
    """
    return link_unstable_points(points, reduced, M, mac_min, f_gate, margin)[0]
