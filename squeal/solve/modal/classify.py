r"""Classification of disc and pad modes (thesis §4.3.2, §4.4.2, §4.5.1).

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
from numpy.polynomial import legendre as L

__all__ = ["DiscModes", "disc_mode_order", "pad_mode_label"]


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
