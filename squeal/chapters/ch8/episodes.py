"""A case's tracked unstable episodes and what each is made of (disc order, energy shares).
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from squeal.chapters.ch8.cases import TWO_PI
from squeal.solve.modal import solve_modes
from squeal.thesis import coupled_analysis as ca
from squeal.thesis import letters

__all__ = ["free_disc_modes", "describe_episodes", "EPISODE_DESCRIPTION", "track_episodes"]


def _embed(n, dofs, X):
    out = np.zeros((n,) + X.shape[1:], X.dtype)
    out[dofs] = X
    return out


def free_disc_modes(model, fmax_hz=13000.0):
    """Modes of the coupled model's own disc block (inner edge pinned) up to ``fmax_hz``.

    Returns ``(freq_hz, order, Phi)`` with ``Phi`` (n_dof, m) embedded in the
    model's DOFs and M-orthonormal on the disc; ``order`` is the dominant
    circumferential harmonic of each mode (:func:`squeal.thesis.coupled_analysis.disc_harmonics`).
    """
    d = model.component_dofs()["disc"]
    K, M = model.K_struct[d][:, d], model.M[d][:, d]
    md = solve_modes(K, M, band_hz=(1.0, fmax_hz))
    if md.shapes.shape[1] == 0:
        return np.zeros(0), np.zeros(0, int), np.zeros((model.n_dof, 0))
    Phi = _embed(model.n_dof, d, md.shapes)
    order = ca.disc_harmonics(model, Phi).argmax(axis=0)
    o = np.argsort(md.freq_hz, kind="stable")
    return np.asarray(md.freq_hz)[o], order[o], Phi[:, o]


def describe_episodes(model, vectors, free):
    """Shape descriptors of complex modes (columns of ``vectors``, model DOFs)."""
    V = np.asarray(vectors, complex)
    M = model.M
    dofs = model.component_dofs()
    MV = M @ V
    tot = np.real(np.sum(np.conj(V) * MV, axis=0))
    out = {}
    for name, d in dofs.items():
        Vd = V[d]
        out[f"e_{name}"] = np.real(np.sum(np.conj(Vd) * (M[d][:, d] @ Vd), axis=0)) / tot
    h = ca.disc_harmonics(model, V)
    h = h if h.ndim == 2 else h[:, None]
    out["disc_order"] = h.argmax(axis=0)
    out["disc_share"] = h.max(axis=0)
    f, order, Phi = free
    if f.size:
        d = dofs["disc"]
        Vd = _embed(model.n_dof, d, V[d])
        q = Phi.T @ (M @ Vd)
        ed = np.real(np.sum(np.conj(Vd) * (M @ Vd), axis=0))
        share = np.abs(q) ** 2 / np.where(ed > 0, ed, 1.0)
        # a degenerate pair's basis is arbitrary: add the shares of equal-frequency modes
        cl = np.concatenate([[0], np.cumsum(np.diff(f) > 1e-6 * f[1:])])
        S = np.zeros((cl[-1] + 1, V.shape[1]))
        np.add.at(S, cl, share)
        first = np.searchsorted(cl, np.arange(cl[-1] + 1))
        j = S.argmax(axis=0)
        out["disc_mode_hz"] = f[first[j]]
        out["disc_mode_order"] = order[first[j]]
        out["disc_mode_share"] = S[j, np.arange(V.shape[1])]
    else:
        out["disc_mode_hz"] = np.full(V.shape[1], np.nan)
        out["disc_mode_order"] = np.full(V.shape[1], -1)
        out["disc_mode_share"] = np.zeros(V.shape[1])
    return pd.DataFrame(out)


EPISODE_DESCRIPTION = ["disc_order", "disc_share", "e_disc", "e_inboard", "e_outboard", "disc_mode_hz",
         "disc_mode_order", "disc_mode_share"]

_EP_COLS = ["episode", "track", "branch", "p_first", "p_last", "n_points", "f_first_hz", "f_last_hz",
            "f_min_hz", "f_max_hz", "max_sigma", "max_sigma_ansys", "p_at_max", "f_at_max_hz",
            "partner", "significant", "ambiguous_start", "ambiguous_end"] + EPISODE_DESCRIPTION


def track_episodes(points, table):
    """Episodes (one per track) in the columns of :func:`squeal.thesis.coupled_analysis.unstable_episodes`.

    ``branch`` / ``partner``: the general tracker's branch of the point of
    largest sigma and the branch nearest its mirror image ``-sigma + j omega``
    there (within 5 %, else -1) -- used for drawing loci only.
    """
    rows = []
    for tr, g in points.groupby("track"):
        g = g.sort_values("point")
        k = g["sigma"].idxmax()
        pm_ = g.loc[k]
        at = table[(table["point"] == pm_["point"]) & (table["mode"] != pm_["mode"])]
        mirror = -pm_["sigma"] + 1j * TWO_PI * pm_["f_hz"]
        d = np.abs(at["sigma"].to_numpy() + 1j * at["omega"].to_numpy() - mirror)
        partner = (int(at["branch"].iloc[int(np.argmin(d))])
                   if len(d) and d.min() <= 0.05 * abs(mirror) else -1)
        row = dict(track=int(tr), branch=int(pm_["branch"]), p_first=float(g["param"].iloc[0]),
                   p_last=float(g["param"].iloc[-1]), n_points=len(g),
                   f_first_hz=float(g["f_hz"].iloc[0]), f_last_hz=float(g["f_hz"].iloc[-1]),
                   f_min_hz=float(g["f_hz"].min()), f_max_hz=float(g["f_hz"].max()),
                   max_sigma=float(pm_["sigma"]), max_sigma_ansys=float(pm_["sigma_ansys"]),
                   p_at_max=float(pm_["param"]), f_at_max_hz=float(pm_["f_hz"]), partner=partner,
                   significant=bool(letters.significance(pm_["sigma_ansys"]) == "yes"),
                   ambiguous_start=bool(g["ambiguous_start"].iloc[0]),
                   ambiguous_end=bool(g["ambiguous_end"].iloc[-1]))
        row.update({c: pm_[c] for c in EPISODE_DESCRIPTION})
        rows.append(row)
    if not rows:
        return pd.DataFrame(columns=_EP_COLS)
    df = pd.DataFrame(rows).sort_values(["p_first", "f_first_hz"]).reset_index(drop=True)
    df.insert(0, "episode", np.arange(len(df)))
    return df[_EP_COLS]
