r"""Which parameters and which contact nodes feed the thesis model's instabilities (issue 13 §2).

Baseline: :func:`squeal.coupled_model` with its defaults -- the settled
readings of the Readings page (pad node 838 at 57 deg, K_s per pad in total,
literal friction frame, reconstructed abutments) in the *reduced* form (the
Guyan superelements the thesis ran, §7.2), mu = 0.4, K_s = 24 MN/m, the
Appendix II (leading-edge biased) contact forces.  Each unstable family of
Table 7.1 that our model reproduces (A, B, C, F; :func:`squeal.thesis.matching.episode_letters`)
is examined at the K_c of its largest growth rate on the thesis's 50 MN/m grid.

For each such mode :func:`squeal.solve.sensitivity.eigenvalue_derivative`
gives, from one left and one right eigenvector,

* d sigma / d mu        (dK = K_c K_mu),
* d sigma / d K_c       (dK = K_n + mu K_mu: every k_i = F_i/F_TOT K_c scales),
* d sigma / d K_s       (the support springs, each K_s / n of its pad),
* d sigma / d E_f       (the pad friction-material modulus, both pads; in the
  reduced model the superelements depend on E_f through their Guyan
  transformation, :func:`pad_modulus_derivatives`),
* d sigma / d k_i       for every interface pair (the element of §3.5.1 at unit k).

Checked against central differences of direct solves
(:func:`finite_difference_check`).  Conventions: sigma in 1/s (the thesis
prints sigma/2pi), K in N/m, E in Pa.
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from squeal.chapters.style import book_style, letter_style
from squeal.fe.elements.brick import hex8_matrices
from squeal.fe.elements.interface import assemble_interface
from squeal.io import deck
from squeal.physics.lumped import HoffmannModel
from squeal.solve.cea import complex_modes
from squeal.solve.modal import guyan
from squeal.solve.sensitivity import (
    central_difference,
    eigenvalue_derivative,
    interface_pair_derivatives,
    left_eigenvectors,
    modes_with_left,
)
from squeal.thesis import matching
from squeal.thesis.coupled import COMPONENTS, coupled_model

__all__ = [
    "BAND_HZ",
    "PARAMETERS",
    "family_points",
    "friction_material_stiffness",
    "pad_modulus_derivatives",
    "pad_modulus_structure",
    "support_derivative",
    "parameter_derivatives",
    "mode_at",
    "parameter_sensitivities",
    "node_sensitivities",
    "finite_difference_check",
    "edge_bias",
    "sensitivity_study",
    "plot_node_maps",
    "hoffmann_check",
    "hoffmann_coalescence",
]

#: Band of the thesis's CEA (STABILITY deck MODOPT), Hz.
BAND_HZ = (2000.0, 11000.0)
#: Parameters whose sensitivity is reported: name -> (label, unit of p).
PARAMETERS = {"mu": ("friction coefficient mu", "-"), "kc": ("total contact stiffness K_c", "N/m"),
              "ks": ("support stiffness K_s", "N/m"),
              "pad_E": ("pad friction-material modulus E_f", "Pa")}
_PADS = ("inboard", "outboard")


# ----------------------------------------------------------------------------- operating points
def family_points(ks_mn: float = 24.0) -> pd.DataFrame:
    """The Table 7.1 families our model reproduces: letter, K_c (N/m) and f (Hz) at max growth."""
    ep = matching.thesis_episodes(ks_mn)
    rows = []
    for letter, j in matching.episode_letters(ep, ks_mn).items():
        if j is None:
            continue
        e = ep.iloc[j]
        rows.append(dict(family=letter, kc=float(e["kc_at_max"]) * 1e6,
                         f_hz=float(e["f_at_max_hz"]), sigma_grid=float(e["max_sigma"])))
    return pd.DataFrame(rows)


def mode_at(model, f_hz, band_hz=BAND_HZ):
    """Direct solve of ``model``; the unstable eigenpair nearest ``f_hz`` and its left vector.

    Returns ``(s, phi, psi)``; raises ``ValueError`` if no unstable mode lies within 8 %.
    """
    s, V = complex_modes(model.K, model.M, None, *band_hz)
    uns = np.flatnonzero(s.real > 1e-6 * np.abs(s))
    if uns.size == 0:
        raise ValueError(f"no unstable mode in {band_hz} Hz at {model!r}")
    i = uns[np.argmin(np.abs(s[uns].imag / (2 * np.pi) - f_hz))]
    if abs(s[i].imag / (2 * np.pi) - f_hz) > 0.08 * f_hz:
        raise ValueError(f"no unstable mode within 8 % of {f_hz:.0f} Hz at {model!r}")
    psi = left_eigenvectors(model.K, model.M, None, s[i:i + 1], V[:, i:i + 1])[:, 0]
    return s[i], V[:, i], psi


# ----------------------------------------------------------------------------- matrix derivatives
def _free_labels(model):
    node, dof = model.system.parent.dofs.labels()
    return node[model.system.free], dof[model.system.free]


def _full_components(model) -> dict:
    node = _free_labels(model)[0]
    comp = np.where(node >= 20000, "disc", np.where(node >= 10000, "outboard", "inboard"))
    return {c: np.flatnonzero(comp == c) for c in COMPONENTS}


def friction_material_stiffness(model) -> sp.csr_matrix:
    """``dK/dE_f`` of the full structure (free DOFs, 1/Pa x N/m): the friction-material bricks at E = 1.

    The brick stiffness is linear in E at fixed Poisson ratio, so this is the
    friction-material part of both pads divided by its modulus.  Nodal frames
    are those of the model's assembly.
    """
    asm = model.system.parent
    mesh = asm.mesh
    n = asm.dofs.n_dof
    rows, cols, vals = [], [], []
    for side in _PADS:
        b = next(b for b in mesh.blocks if b.name == f"pad_{side}")
        fm = deck.pad_deck(side).elements.loc[b.ids, "mat"].to_numpy() == 3
        conn = b.conn[fm]
        pos = mesh.index_of(conn)
        deg = np.array([np.unique(c).size < 8 for c in conn])
        nu = np.broadcast_to(b.props["nu"], fm.shape)[fm]
        rho = np.broadcast_to(b.props["rho"], fm.shape)[fm]
        Ke, _ = hex8_matrices(mesh.coords[pos], 1.0, nu, rho, degenerate=deg)
        F = asm.frames[pos]                                   # (e, 8, 3, 3): u_g = F u_n
        R = np.zeros((conn.shape[0], 24, 24))
        for a in range(8):
            R[:, 3 * a:3 * a + 3, 3 * a:3 * a + 3] = F[:, a]
        Ke = np.einsum("eji,ejk,ekl->eil", R, Ke, R)
        idx = asm.dofs.table[pos][:, :, :3].reshape(conn.shape[0], 24)
        rows.append(np.repeat(idx[:, :, None], 24, 2).ravel())
        cols.append(np.repeat(idx[:, None, :], 24, 1).ravel())
        vals.append(Ke.ravel())
    D = sp.coo_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))),
                      shape=(n, n)).tocsr()
    f = model.system.free
    D = D[f][:, f]
    return (0.5 * (D + D.T)).tocsr()


def _pad_blocks(model):
    """Per pad: (model DOFs, full free-set DOFs, positions of its masters in the latter)."""
    red = model.reduction
    comp_full = _full_components(model)
    out = {}
    for c in _PADS:
        rd = model.component_dofs()[c]
        F = comp_full[c]
        loc = np.flatnonzero(np.isin(F, red.masters[rd]))
        out[c] = (rd, F, loc)
    return out


def pad_modulus_derivatives(model):
    r"""``(dK, dM)``: derivatives of the model's K_struct and M with respect to E_f (per Pa).

    Full model: ``(dK_full/dE_f, 0)``.  Reduced model, per pad
    (:math:`\hat K = T^T K T`, :math:`T = [I; -K_{ss}^{-1} K_{sm}]`):

    .. math:: \hat K' = T^T K' T, \qquad
              \hat M' = T'^T M T + T^T M T', \qquad
              T' = \begin{bmatrix} 0 \\ -K_{ss}^{-1} (K' T)_s \end{bmatrix}

    (the first because :math:`\hat K` is the Schur complement; the disc's
    superelement does not depend on E_f).
    """
    D = friction_material_stiffness(model)
    n = model.n_dof
    if model.reduction is None:
        return D, sp.csr_matrix((n, n))
    Kf, Mf = model.system.K, model.system.M
    dK = np.zeros((n, n))
    dM = np.zeros((n, n))
    for c, (rd, F, loc) in _pad_blocks(model).items():
        g = guyan(Kf[F][:, F], Mf[F][:, F], loc)
        T = g.T
        Dc = D[F][:, F]
        DT = np.asarray(Dc @ T)
        Kss = sp.csc_matrix(Kf[F][:, F][g.slaves][:, g.slaves])
        dT = np.zeros_like(T)
        dT[g.slaves] = -spla.splu(Kss).solve(DT[g.slaves])
        Mc = Mf[F][:, F]
        MT = np.asarray(Mc @ T)
        dMh = dT.T @ MT
        # order of the model's DOFs of this pad = ascending master order (as guyan's)
        dK[np.ix_(rd, rd)] = T.T @ DT
        dM[np.ix_(rd, rd)] = dMh + dMh.T
    return sp.csr_matrix(0.5 * (dK + dK.T)), sp.csr_matrix(0.5 * (dM + dM.T))


def pad_modulus_structure(model, factor, dK_full=None):
    """``(K_struct, M)`` of ``model`` with the pad friction-material modulus times ``factor``.

    The full structure is ``K_s + (factor - 1) E_f dK/dE_f`` exactly (linear
    bricks); the reduced model re-does each pad's Guyan reduction on the same
    masters (the disc superelement is unchanged).  ``dK_full``: a precomputed
    :func:`friction_material_stiffness` (computed if None).
    """
    factor = float(factor)
    if not (np.isfinite(factor) and factor > 0):
        raise ValueError(f"factor (pad friction-material modulus factor) must be > 0, got {factor!r}")
    E0 = float(deck.pad_deck("inboard").materials.loc[3, "E_pa"])
    D = friction_material_stiffness(model) if dK_full is None else dK_full
    Kf = (model.system.K + (factor - 1.0) * E0 * D).tocsr()
    if model.reduction is None:
        return Kf, model.M
    K = model.K_struct.toarray()
    M = model.M.toarray()
    for c, (rd, F, loc) in _pad_blocks(model).items():
        g = guyan(Kf[F][:, F], model.system.M[F][:, F], loc)
        K[np.ix_(rd, rd)] = g.K
        M[np.ix_(rd, rd)] = g.M
    return sp.csr_matrix(K), sp.csr_matrix(M)


def support_derivative(model) -> sp.csr_matrix:
    """``dK/dK_s``: each support spring (UZ, back face) of stiffness k contributes k / K_s.

    The springs act on master DOFs, so they enter the reduced model unchanged.
    """
    n = model.n_dof
    d = np.zeros(n)
    ks = model.options.ks
    if ks <= 0:
        raise ValueError("ks must be > 0 for its derivative")
    for b in model.mesh.blocks:
        if b.name and b.name.startswith("support_"):
            idx = model.index(b.conn[:, 0], "uz")
            np.add.at(d, idx, np.asarray(b.props["k"], float) / ks)
    return sp.diags(d).tocsr()


def parameter_derivatives(model) -> dict:
    """``{name: (dK, dM)}`` for the :data:`PARAMETERS` at the model's kc, mu."""
    o = model.options
    dKE, dME = pad_modulus_derivatives(model)
    return {"mu": (o.kc * model.K_friction_unit, None),
            "kc": (model.K_normal_unit + o.mu * model.K_friction_unit, None),
            "ks": (support_derivative(model), None),
            "pad_E": (dKE, dME)}


def _value(model, name):
    o = model.options
    return {"mu": o.mu, "kc": o.kc, "ks": o.ks,
            "pad_E": float(deck.pad_deck("inboard").materials.loc[3, "E_pa"])}[name]


# ----------------------------------------------------------------------------- sensitivities
def parameter_sensitivities(model, s, phi, psi, derivs=None) -> dict:
    """``{name: ds/dp}`` (complex; ``.real`` = d sigma/dp) for one mode."""
    derivs = parameter_derivatives(model) if derivs is None else derivs
    return {k: complex(eigenvalue_derivative(s, phi, psi, model.M, dK=dK, dM=dM)[0])
            for k, (dK, dM) in derivs.items()}


def node_sensitivities(model, s, phi, psi) -> pd.DataFrame:
    """Growth-rate sensitivity d sigma / dk_i of every interface pair, with the pad node position.

    Columns: ``side, pair, pad_node, theta_deg, r_mm, force_n, k_n_per_m,
    dsigma_dk`` (1/s per N/m; NaN for a pair whose pad DOFs are not in the
    model, e.g. the unloaded node 4824 of the reduced model), ``region``
    (``'leading'`` for theta < 30 deg -- the edge where the disc enters, the
    side the Appendix II forces are biased to, §5/§8.5 -- else ``'trailing'``).
    """
    p = model.pairs
    ds = interface_pair_derivatives(s, phi, psi, model.M, model.interface_dofs, model.options.mu,
                                    p["side"].to_numpy())[0]
    missing = (model.interface_dofs[:, 1:] < 0).any(axis=1)
    xyz = model.mesh.coords_of(p["pad_node"].to_numpy())
    theta = np.degrees(np.arctan2(xyz[:, 1], xyz[:, 0]))
    out = p[["side", "pair", "pad_node", "force_n", "k_n_per_m"]].copy()
    out["theta_deg"] = theta
    out["r_mm"] = 1e3 * np.hypot(xyz[:, 0], xyz[:, 1])
    out["dsigma_dk"] = np.where(missing, np.nan, ds.real)
    out["region"] = np.where(theta < 30.0, "leading", "trailing")
    return out.reset_index(drop=True)


def finite_difference_check(model, s0, name, rel_h=1e-4, pair=None):
    """Central-difference ds/dp of the eigenvalue nearest ``s0`` (direct solves).

    ``name`` in :data:`PARAMETERS` (``'ks'`` rebuilds the model, ``'pad_E'``
    re-reduces the pads, :func:`pad_modulus_structure`) or ``'k'`` with
    ``pair`` (row of ``model.pairs``): step ``rel_h`` times the pair's k_i
    (or K_c / 53 for an unloaded pair).
    """
    f0 = s0.imag / (2 * np.pi)
    band = (0.97 * f0, 1.03 * f0)

    def eig(K, M):
        return complex_modes(K, M, None, *band, vectors=False)[0]

    o = model.options
    if name == "mu":
        h = rel_h * o.mu
        return central_difference(lambda p: eig(model.stiffness(mu=p), model.M), o.mu, h, s0)
    if name == "kc":
        h = rel_h * o.kc
        return central_difference(lambda p: eig(model.stiffness(kc=p), model.M), o.kc, h, s0)
    if name == "ks":
        h = rel_h * o.ks
        return central_difference(lambda p: eig(model.with_(ks=p).K, model.M), o.ks, h, s0)
    if name == "pad_E":
        E0 = _value(model, "pad_E")
        Kint = model.K - model.K_struct

        def at(E):
            Ks, M = pad_modulus_structure(model, E / E0)
            return eig(Ks + Kint, M)
        return central_difference(at, E0, rel_h * E0, s0)
    if name == "k":
        if pair is None:
            raise ValueError("name='k' needs pair (a row index of model.pairs)")
        row = model.pairs.iloc[int(pair)]
        Ki = sp.csr_matrix(_pair_matrix(model, int(pair)))
        k = float(row["k_n_per_m"]) or o.kc / 53.0
        return central_difference(lambda p: eig(model.K + p * Ki, model.M), 0.0, rel_h * k, s0)
    raise ValueError(f"name must be one of {list(PARAMETERS) + ['k']}, got {name!r}")


def _pair_matrix(model, i):
    """``dK/dk_i``: the interface element of pair ``i`` at unit stiffness."""
    side = model.pairs["side"].to_numpy()[i:i + 1]
    return assemble_interface(model.interface_dofs[i:i + 1], 1.0, model.options.mu, side,
                              model.n_dof)


def edge_bias(nodes: pd.DataFrame) -> pd.DataFrame:
    """Per pad and region: sum of d sigma/dk_i (1/s per MN/m) and its share of positive sensitivity."""
    t = nodes.dropna(subset=["dsigma_dk"])
    g = t.groupby(["side", "region"])["dsigma_dk"]
    out = pd.DataFrame({"sum_per_MN": g.sum() * 1e6, "mean_per_MN": g.mean() * 1e6,
                        "n_feeding": g.apply(lambda x: int(np.sum(x > 0))), "n_nodes": g.size()})
    return out.reset_index()


def sensitivity_study(fd_check=True, fd_pairs=3, ks_mn: float = 24.0) -> dict:
    """The §2 study: per family ``params`` (ds/dp, normalised p dsigma/dp, FD check) and ``nodes``.

    Returns
    -------
    dict
        ``params``: DataFrame (family, kc, f_hz, sigma, parameter, dsigma_dp,
        p_dsigma_dp [1/s], fd, rel_err); ``nodes``: {family: node table};
        ``bias``: {family: :func:`edge_bias`}.
    """
    pts = family_points(ks_mn)
    base = coupled_model(ks=ks_mn * 1e6)
    rows, nodes, bias = [], {}, {}
    for _, pt in pts.iterrows():
        model = base.with_(kc=pt["kc"])
        s, phi, psi = mode_at(model, pt["f_hz"])
        sens = parameter_sensitivities(model, s, phi, psi)
        for name, ds in sens.items():
            p = _value(model, name)
            fd = finite_difference_check(model, s, name) if fd_check else np.nan + 0j
            rows.append(dict(family=pt["family"], kc_mn=pt["kc"] / 1e6, f_hz=s.imag / (2 * np.pi),
                             sigma=s.real, parameter=name, dsigma_dp=ds.real,
                             p_dsigma_dp=p * ds.real, fd=fd.real,
                             rel_err=abs(fd - ds) / abs(ds) if fd_check else np.nan))
        nt = node_sensitivities(model, s, phi, psi)
        if fd_check and fd_pairs:
            top = nt["dsigma_dk"].abs().sort_values(ascending=False).index[:fd_pairs]
            ds_all = interface_pair_derivatives(s, phi, psi, model.M, model.interface_dofs,
                                                model.options.mu, model.pairs["side"].to_numpy())[0]
            nt["fd"] = np.nan
            for i in top:
                fd = finite_difference_check(model, s, "k", pair=i)
                nt.loc[i, "fd"] = fd.real
                nt.loc[i, "rel_err"] = abs(fd - ds_all[i]) / abs(ds_all[i])
        nodes[pt["family"]] = nt
        bias[pt["family"]] = edge_bias(nt)
    return {"params": pd.DataFrame(rows), "nodes": nodes, "bias": bias}


@book_style()
def plot_node_maps(nodes: dict, axs=None):
    """Maps of ∂σ/∂k_i over both pad friction faces (θ, r), one row per family (titled in its letter colour).

    8.4 in wide (the book's column at 100 dpi), 9 pt text or larger.
    """
    fams = list(nodes)
    if axs is None:
        _, axs = plt.subplots(len(fams), 2, figsize=(8.4, 2.5 * len(fams)), squeeze=False)
    for r, fam in enumerate(fams):
        t = nodes[fam]
        v = 1e6 * t["dsigma_dk"].to_numpy()
        lim = np.nanmax(np.abs(v)) or 1.0
        for c, side in enumerate(_PADS):
            ax = axs[r][c]
            sel = (t["side"] == side).to_numpy()
            ok = sel & np.isfinite(v)
            sc = ax.scatter(t["theta_deg"][ok], t["r_mm"][ok], c=v[ok], cmap="RdBu_r",
                            vmin=-lim, vmax=lim, s=20 + 180 * t["force_n"][ok] / t["force_n"].max(),
                            edgecolors="k", linewidths=0.4)
            miss = sel & ~np.isfinite(v)
            ax.scatter(t["theta_deg"][miss], t["r_mm"][miss], marker="x", c="grey")
            ax.axvline(30.0, color="grey", lw=0.6, ls="--")
            ax.set_title(f"{fam}: {side} pad", fontsize=10, color=letter_style(fam)[0], fontweight="bold")
            ax.set_xlabel(r"$\theta$ (deg)   $\leftarrow$ leading | trailing $\rightarrow$", fontsize=9)
            ax.set_ylabel("r (mm)", fontsize=9)
            plt.colorbar(sc, ax=ax, label=r"$\partial\sigma/\partial k_i$ (1/s per MN/m)")
    return axs


# ----------------------------------------------------------------------------- 2-DOF verification
_H = HoffmannModel()
_DK_DMU = np.array([[0.0, _H.k3], [0.0, 0.0]])


def hoffmann_check(mus=(0.1, 0.35, 0.6), h=1e-5) -> pd.DataFrame:
    """Adjoint ds/dmu of the 2-DOF model against central differences (rel. agreement)."""
    rows = []
    for mu in mus:
        s, Phi, Psi = modes_with_left(_H.K(mu), _H.M)
        d = eigenvalue_derivative(s, Phi, Psi, _H.M, dK=_DK_DMU)
        for i in range(s.size):
            fd = central_difference(lambda p: complex_modes(_H.K(p), _H.M, vectors=False)[0],
                                    mu, h, s[i])
            rows.append(dict(mu=mu, s=s[i], ds_dmu=d[i], fd=fd, rel_err=abs(fd - d[i]) / abs(d[i])))
    return pd.DataFrame(rows)


def hoffmann_coalescence(eps=(1e-2, 1e-4, 1e-6)) -> pd.DataFrame:
    """Growth-rate derivative d sigma/d mu just past the 2-DOF coalescence and ``dsigma/dmu sqrt(mu - mu_c)``.

    ``attrs['limit']``: the analytical limit ``sqrt(-4 k12 k3) / (8 m omega_c)``.
    """
    k11, k12, k22 = _H.k_struct
    rows = []
    for e in eps:
        s, Phi, Psi = modes_with_left(_H.K(_H.mu_crit + e), _H.M)
        d = eigenvalue_derivative(s, Phi, Psi, _H.M, dK=_DK_DMU)
        i = int(np.argmax(s.real))
        rows.append(dict(mu_minus_mu_c=e, dsigma_dmu=d[i].real, scaled=d[i].real * np.sqrt(e)))
    out = pd.DataFrame(rows)
    out.attrs["limit"] = float(np.sqrt(-4 * k12 * _H.k3) / (8 * _H.m * _H.omega_crit))
    out.attrs["mu_c"] = _H.mu_crit
    return out
