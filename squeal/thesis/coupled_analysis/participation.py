"""Kinetic-energy shares of disc and pads in a complex mode and its projection on the component modes."""

from __future__ import annotations

import numpy as np
import pandas as pd
import scipy.linalg as sla

from squeal.solve.modal import guyan, solve_modes
from squeal.thesis.components import pad_model
from squeal.thesis.coupled import CoupledModel
from squeal.thesis.coupled_analysis.shapes import disc_harmonics

__all__ = ["participation"]


def _disc_modes(model: CoupledModel, dofs, fmax_hz):
    """The model's own disc block (inner edge as the deck): modes, frequencies, diametral labels."""
    md = solve_modes(model.K_struct[dofs][:, dofs], model.M[dofs][:, dofs], band_hz=(0.0, fmax_hz))
    order = disc_harmonics(model, _embed(model, dofs, md.shapes)).argmax(axis=0)
    labels = [f"{n}D" if n >= 2 else ("0 (umbrella)" if n == 0 else "1") for n in order]
    return md.shapes, md.freq_hz, labels


def _pad_rows(model: CoupledModel, dofs, pm) -> np.ndarray:
    """Pad-model free-set index of each model DOF in ``dofs`` (matched by node and DOF name)."""
    nodes_c, dof_c = (a[dofs] for a in model.dof_labels())
    nodes_p, dof_p = pm.system.parent.dofs.labels()
    nodes_p, dof_p = nodes_p[pm.system.free], dof_p[pm.system.free]
    key_p = {(int(n), str(d)): i for i, (n, d) in enumerate(zip(nodes_p, dof_p))}
    return np.array([key_p[(int(n), str(d))] for n, d in zip(nodes_c, dof_c)])


def _pad_free_modes(model: CoupledModel, pm, sel, fmax_hz):
    """Free-free pad modes on the pad model's free DOFs: full (Ch 4) or Guyan on the model's masters.

    The reduced model's pad is the superelement ``K_hat = T^T K T``, ``M_hat =
    T^T M T`` on its masters ``sel``; its free-free modes ``Y`` are
    ``M_hat``-orthonormal and ``T Y`` is their displacement field (eq 4.5).
    """
    if model.reduction is None:
        m = pm.modes(0.0, fmax_hz)
        return m.shapes, m.freq_hz
    red = guyan(pm.system.K, pm.system.M, sel)
    lam, Y = sla.eigh(red.K, red.M)
    f = np.sign(lam) * np.sqrt(np.abs(lam)) / (2 * np.pi)
    keep = f <= fmax_hz
    return red.T @ Y[:, keep], f[keep]


def _pad_modes(model: CoupledModel, name, dofs, fmax_hz):
    """Free-free pad modes on the model's DOFs of pad ``name``, with their §4.4.2 labels."""
    if model.options.pad_friction_frame == "tangential" or model.options.rigid_pads:
        raise ValueError("participation on free-free pad modes needs the literal pad "
                         "(pad_friction_frame='literal', rigid_pads=False)")
    pm = pad_model(name)
    sel = _pad_rows(model, dofs, pm)
    shapes, freq = _pad_free_modes(model, pm, sel, fmax_hz)
    flex = freq >= 1.0
    labels = np.full(freq.size, "rigid", dtype=object)
    if np.any(flex):
        labels[flex] = pm.shape_features(shapes[:, flex])["label"].to_numpy()
    return shapes[sel], freq, list(labels)


def _free_component_modes(model: CoupledModel, name: str, fmax_hz: float):
    """Modes of the disc (inner edge as in the deck) or of a free-free pad, on the model's DOFs.

    Cached with the model's structure (shared by models differing in kc, mu, distribution).
    """
    cache = model.cache
    key = ("free_modes", name, float(fmax_hz))
    if key not in cache:
        dofs = model.component_dofs()[name]
        if name == "disc":
            shapes, freq, labels = _disc_modes(model, dofs, fmax_hz)
        else:
            shapes, freq, labels = _pad_modes(model, name, dofs, fmax_hz)
        freq = np.array(freq, float)
        for a in (dofs, shapes, freq):
            a.flags.writeable = False        # shared by every model on this structure
        cache[key] = (dofs, shapes, freq, tuple(labels))
    return cache[key]


def _embed(model, dofs, X):
    out = np.zeros((model.n_dof,) + X.shape[1:], X.dtype)
    out[dofs] = X
    return out


def participation(model: CoupledModel, v, n_top=3, fmax_hz=20000.0) -> pd.DataFrame:
    r"""Which components and component modes a complex mode is made of.

    For each component c (disc, inboard pad, outboard pad) with mass block
    ``M_c``: the kinetic-energy share ``v_c^H M_c v_c / v^H M v``, and the
    projection ``q = Phi_c^T M_c v_c`` on the component's modes up to
    ``fmax_hz`` (disc with the deck's inner-edge constraint, pads free-free as
    in Ch 4, both M-orthonormal; for the reduced model the modes of its
    superelements, the pads' Guyan-reduced free-free): the ``n_top`` modes with the largest
    ``|q_j|^2`` (share of ``v_c^H M_c v_c``), their frequency and label
    (disc: diametral order; pad: the §4.4.2 labels of
    :meth:`squeal.thesis.components.PadModel.mode_labels`).

    Returns
    -------
    DataFrame with columns ``component, energy_share, rank, mode_freq_hz,
    mode_label, mode_share, captured`` (``captured``: share of the component's
    motion represented by the modes up to ``fmax_hz``).
    """
    v = np.asarray(v, complex)
    M = model.M
    tot = float(np.real(np.conj(v) @ (M @ v)))
    rows = []
    for name in ("disc", "inboard", "outboard"):
        dofs, Phi, freq, labels = _free_component_modes(model, name, fmax_hz)
        vc = v[dofs]
        Mc = M[dofs][:, dofs]
        Mv = Mc @ vc
        ec = float(np.real(np.conj(vc) @ Mv))
        q = Phi.T @ Mv
        share = np.abs(q) ** 2 / max(ec, 1e-300)
        top = np.argsort(share)[::-1][:n_top]
        for rk, j in enumerate(top):
            rows.append(dict(component=name, energy_share=ec / tot, rank=rk + 1,
                             mode_freq_hz=float(freq[j]), mode_label=labels[j],
                             mode_share=float(share[j]), captured=float(share.sum())))
    return pd.DataFrame(rows)
