r"""Sweeps and post-processing of the coupled pad–disc CEA (thesis Ch 7).

* :func:`sweep_kc` / :func:`sweep_mu` -- complex modes over K_c (or mu) on the
  projection basis of :meth:`squeal.thesis.coupled.CoupledModel.basis` (one small
  dense eigenproblem per point) or by the direct sparse solver, tracked into
  branches (:func:`squeal.solve.sweeps.sweep`).
* :func:`unstable_episodes` -- each contiguous run of unstable points of a
  branch in the band: K_c range, frequency range, maximum real part and the
  coalescing partner (Table 7.1, Figs 7.7-7.9).
* :func:`disc_harmonics`, :func:`disc_nodal_pattern` -- circumferential Fourier
  content of the disc's transverse motion and the §7.4.1 node counts outside
  the 93-degree caliper arc.
* :func:`phase_study` -- phases of the normal displacements at the
  representative nodes (Table 7.2, Fig 7.16, eq 7.7).
* :func:`participation` -- kinetic-energy shares of disc and pads and the
  projection on the component modes (disc on its inner-edge constraint, pads
  free-free as in Ch 4; for the reduced model the modes of its superelements).
* :func:`line_pressure_bar` -- K_c to line pressure (Ch 6 relation) for Fig 7.17.

Every function works on both forms of :class:`squeal.thesis.coupled.CoupledModel`
(``form='full'`` or ``'reduced'``): vectors are in the model's DOFs and
are mapped to the nodes by ``model.nodal_field`` (the Guyan expansion
u = T u_m for the reduced model), DOFs are matched by ``model.dof_labels()``.

Conventions: s = sigma + j omega (1/s, rad/s); the thesis prints
"sigma/2pi + j f" (ANSYS form), see :func:`squeal.solve.cea.to_ansys`.
Complex eigenvectors have an arbitrary phase; where a real shape is needed
(eq 7.6 at omega t = 0) it is taken at the *principal phase* that maximises
the norm of the real part (:func:`principal_real`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd
import scipy.linalg as sla
from scipy.optimize import brentq

from squeal.io import checks
from squeal.io.data import load_table
from squeal.solve.modal import guyan, solve_modes
from squeal.solve.sweeps import SweepResult, sweep
from squeal.solve.tracking import link_unstable_points
from squeal.thesis.components import pad_model
from squeal.thesis.coupled import CoupledModel, coupled_model
from squeal.thesis.interface_stiffness import thesis_contact_stiffness

__all__ = [
    "THESIS_KC_N_PER_M",
    "FINE_KC_N_PER_M",
    "THESIS_KS_N_PER_M",
    "BAND_HZ",
    "TRACK_BAND_HZ",
    "CALIPER_ARC_DEG",
    "PHASE_NODES",
    "CoupledSweep",
    "sweep_kc",
    "sweep_mu",
    "EPISODE_COLUMNS",
    "unstable_points",
    "unstable_episodes",
    "episode_points",
    "episode_eig",
    "principal_real",
    "disc_harmonics",
    "disc_nodal_pattern",
    "phase_study",
    "participation",
    "line_pressure_bar",
    "pressure_frequency",
]

#: K_c values of §7.3.1: 50 to 600 MN/m in steps of 50 MN/m, N/m.
THESIS_KC_N_PER_M = np.arange(1, 13) * 50e6
#: A fine K_c grid (10 MN/m) for smooth loci, N/m.
FINE_KC_N_PER_M = np.arange(50e6, 600e6 + 1.0, 10e6)
#: Support stiffnesses of §7.3.2, N/m.
THESIS_KS_N_PER_M = (2.4e6, 24e6, 240e6)
#: MODOPT band of the STABILITY deck (line 4549), Hz.
BAND_HZ = (2000.0, 11000.0)
#: Wider band solved so that branches are tracked through the band edges, Hz.
TRACK_BAND_HZ = (1500.0, 12000.0)
#: Caliper arc over the disc (§7.4), degrees, centred on the pad centreline (30 deg).
CALIPER_ARC_DEG = 93.0
_PAD_CENTRE_DEG = 30.0
#: Representative nodes of §7.3.4 as used here (the printed 4480/21220/14480 do not
#: exist or lie outside the pad; see data/declared_deviations.csv, ch7-phase-nodes).
PHASE_NODES = {"inboard": 4430, "disc": 20520, "outboard": 14430}


# ----------------------------------------------------------------------------- sweeps
@dataclass
class CoupledSweep:
    """A tracked sweep of the coupled model.

    Attributes
    ----------
    model : CoupledModel
        The model at the sweep's other parameters.
    param : {'kc', 'mu'}
    values : ndarray
    result : SweepResult
        ``result.table`` has one row per (point, mode) with ``param`` in SI
        units (N/m for kc), ``branch``, ``sigma``, ``f_hz``, ``sigma_ansys``...
    basis : ModalBasis or None
        Projection basis (eigenvectors of ``result.modes`` are in its
        coordinates); ``None`` for a direct sweep.
    """

    model: CoupledModel
    param: str
    values: np.ndarray
    result: SweepResult
    basis: object = None

    @property
    def table(self) -> pd.DataFrame:
        return self.result.table

    def vectors(self, point: int) -> np.ndarray:
        """Eigenvectors (n_dof, m) of one point in the model's DOFs (see ``model.expand``)."""
        s, V = self.result.modes[point]
        if V is None:
            raise ValueError("sweep was run without eigenvectors")
        return V if self.basis is None else self.basis.expand(V)

    def mode(self, branch: int, value=None, point=None):
        """``(s, v)`` of a tracked branch at a parameter value (nearest grid point) or point."""
        t = self.table
        if point is None:
            if value is None:
                raise ValueError("give value or point")
            point = int(np.argmin(np.abs(self.values - value)))
        row = t[(t["point"] == point) & (t["branch"] == branch)]
        if row.empty:
            raise ValueError(f"branch {branch} has no mode at point {point}")
        k = int(row["mode"].iloc[0])
        s = complex(row["sigma"].iloc[0], row["omega"].iloc[0])
        return s, self.vectors(point)[:, k]

    def branch(self, branch: int) -> pd.DataFrame:
        """The rows of one branch, by point."""
        t = self.table
        return t[t["branch"] == branch].sort_values("point")


def _checked(param, values, model, options, method, progress, cutoff_factor, band):
    """The sweep's arguments checked before any model is built: (values, band)."""
    if model is not None and not isinstance(model, CoupledModel):
        raise TypeError(f"model must be a CoupledModel (squeal.coupled_model), got {type(model).__name__}")
    allow = model.options.allow_extreme if model is not None else options.get("allow_extreme", False)
    values = checks.quantity("contact_stiffness" if param == "kc" else "friction", f"{param}_values", values,
                             array=True, ndim=1, allow_extreme=checks.flag("allow_extreme", allow))
    checks.choice("method", method, ("projected", "direct"))
    checks.real("cutoff_factor", cutoff_factor, 1.0)
    checks.flag("progress", progress)
    return values, checks.band("band_hz", band)


def _run(model, param, values, method, executor, progress, cutoff_factor, band):
    if method == "projected":
        basis = model.basis(max(band[1], BAND_HZ[1]), cutoff_factor)
        fam = basis.reduce_family(model.family(param))
        res = sweep(fam, values, fmin_hz=band[0], fmax_hz=band[1], executor=executor,
                    progress=progress, keep_vectors=True)
        return CoupledSweep(model, param, values, res, basis)
    if method == "direct":
        res = sweep(model.family(param), values, fmin_hz=band[0], fmax_hz=band[1],
                    executor=executor, progress=progress, keep_vectors=True)
        return CoupledSweep(model, param, values, res, None)
    raise ValueError(f"method must be 'projected' or 'direct', got {method!r}")


def sweep_kc(kc_values=THESIS_KC_N_PER_M, *, model=None, method="projected", executor=None,
             progress=False, cutoff_factor=3.0, band_hz=TRACK_BAND_HZ, **options) -> CoupledSweep:
    """Complex modes of the coupled model over K_c (N/m), tracked (§7.3.1, Figs 7.7-7.9).

    Parameters
    ----------
    kc_values : array_like
        Total contact stiffness values, N/m (default 50-600 MN/m in 50 MN/m steps).
    model : CoupledModel, optional
        Default ``coupled_model(**options)`` (its own kc is ignored).
    method : {'projected', 'direct'}
    executor : concurrent.futures.Executor, optional
    progress : bool
    cutoff_factor : float
        Component modes up to ``cutoff_factor * 11 kHz`` in the basis.
    band_hz : (float, float)
        Band solved and tracked (default 1.5-12 kHz around the thesis's 2-11 kHz).
    **options
        Passed to :func:`squeal.thesis.coupled.coupled_model` (``ks``, ``mu``, ...).

    Raises
    ------
    TypeError
        Values not numeric, ``model`` not a CoupledModel, a non-bool ``progress``.
    ValueError
        Empty, non-1-D, non-finite or negative values, values between 0 and
        1 MN/m (probably MN/m given as N/m) unless the model has
        ``allow_extreme=True``, a reversed or empty ``band_hz``, an unknown method.
    """
    kc_values, band_hz = _checked("kc", kc_values, model, options, method, progress, cutoff_factor, band_hz)
    model = coupled_model(**options) if model is None else model
    return _run(model, "kc", kc_values, method, executor, progress, cutoff_factor, band_hz)


def sweep_mu(mu_values, *, model=None, method="projected", executor=None, progress=False,
             cutoff_factor=3.0, band_hz=TRACK_BAND_HZ, **options) -> CoupledSweep:
    """As :func:`sweep_kc` over the friction coefficient at the model's K_c (§8.3)."""
    mu_values, band_hz = _checked("mu", mu_values, model, options, method, progress, cutoff_factor, band_hz)
    model = coupled_model(**options) if model is None else model
    return _run(model, "mu", mu_values, method, executor, progress, cutoff_factor, band_hz)


#: Columns of :func:`unstable_episodes`.
EPISODE_COLUMNS = ["episode", "track", "branch", "p_first", "p_last", "n_points", "f_first_hz",
                   "f_last_hz", "f_min_hz", "f_max_hz", "max_sigma", "max_sigma_ansys", "p_at_max",
                   "f_at_max_hz", "point_at_max", "mode_at_max", "partner", "ambiguous_start",
                   "ambiguous_end"]


def unstable_points(sw: CoupledSweep, band_hz=BAND_HZ) -> pd.DataFrame:
    """The unstable eigenvalues in the band, linked into tracks between consecutive grid points.

    One row per unstable (point, mode) with ``sigma`` above the threshold of
    :func:`squeal.solve.cea.instability_threshold` and ``band_hz[0] <= f <=
    band_hz[1]``: the sweep table's columns plus ``track``, ``ambiguous_start``
    and ``ambiguous_end`` of :func:`squeal.solve.tracking.link_unstable_points`
    (MAC of the basis coordinates, which are M-orthonormal, or M-weighted for a
    direct sweep).  Rows ordered by point, then frequency.
    """
    t = sw.table
    inband = (t["f_hz"] >= band_hz[0]) & (t["f_hz"] <= band_hz[1])
    u = t[t["unstable"] & inband].sort_values(["point", "f_hz"], kind="stable").reset_index(drop=True)
    reduced = {int(pt): sw.result.modes[int(pt)][1][:, g["mode"].to_numpy()]
               for pt, g in u.groupby("point")} if len(u) else {}
    if len(u) and any(v is None for v in (sw.result.modes[p][1] for p in reduced)):
        raise ValueError("the sweep was run without eigenvectors (keep_vectors=True)")
    M = None if sw.basis is not None else sw.model.M
    track, a0, a1 = link_unstable_points(u, reduced, M)
    u["track"], u["ambiguous_start"], u["ambiguous_end"] = track, a0, a1
    return u


def unstable_episodes(sw: CoupledSweep, band_hz=BAND_HZ) -> pd.DataFrame:
    """Unstable episodes: the runs of one track of unstable points inside the band (Table 7.1).

    The unstable eigenvalues of consecutive grid points are linked by mode shape
    (:func:`unstable_points`); an episode is one track.  Only unstable
    eigenvalues are linked, so the label swaps a general tracker makes between
    the two members of a coalesced pair cannot split or merge an episode, and a
    link within the decision margin of another reading is never made: the
    episode ends there and the next starts, both marked ``ambiguous_end`` /
    ``ambiguous_start`` (the outcome is the same whichever reading round-off
    favours).

    Returns
    -------
    DataFrame
        One row per episode, sorted by the first unstable parameter value and
        frequency: :data:`EPISODE_COLUMNS` -- ``track``; ``branch``: the general
        tracker's branch (:func:`squeal.solve.tracking.track_modes`) of the
        point of largest sigma, used to draw loci; ``p_first, p_last,
        n_points``; frequencies; ``max_sigma, max_sigma_ansys (= sigma/2pi),
        p_at_max, f_at_max_hz, point_at_max, mode_at_max``; ``partner`` (branch
        nearest the mirror image ``-sigma + j omega`` at the point of largest
        sigma; -1 if none within 5 %); ``ambiguous_start / _end``.  ``p_*`` in
        the sweep's units (N/m for K_c).
    """
    t = sw.table
    u = unstable_points(sw, band_hz)
    rows = []
    for tr, r in u.groupby("track"):
        r = r.sort_values("point")
        imax = r["sigma"].idxmax()
        pm = r.loc[imax]
        at = t[(t["point"] == pm["point"]) & (t["mode"] != pm["mode"])]
        mirror = -pm["sigma"] + 1j * pm["omega"]
        d = np.abs(at["sigma"].to_numpy() + 1j * at["omega"].to_numpy() - mirror)
        partner = int(at["branch"].iloc[int(np.argmin(d))]) if len(d) and d.min() <= 0.05 * abs(mirror) else -1
        rows.append(dict(track=int(tr), branch=int(pm["branch"]), p_first=r["param"].iloc[0],
                         p_last=r["param"].iloc[-1], n_points=len(r), f_first_hz=r["f_hz"].iloc[0],
                         f_last_hz=r["f_hz"].iloc[-1], f_min_hz=r["f_hz"].min(),
                         f_max_hz=r["f_hz"].max(), max_sigma=pm["sigma"],
                         max_sigma_ansys=pm["sigma_ansys"], p_at_max=pm["param"],
                         f_at_max_hz=pm["f_hz"], point_at_max=int(pm["point"]),
                         mode_at_max=int(pm["mode"]), partner=partner,
                         ambiguous_start=bool(r["ambiguous_start"].iloc[0]),
                         ambiguous_end=bool(r["ambiguous_end"].iloc[-1])))
    if not rows:
        return pd.DataFrame(columns=EPISODE_COLUMNS)
    df = pd.DataFrame(rows).sort_values(["p_first", "f_first_hz"], kind="stable").reset_index(drop=True)
    df.insert(0, "episode", np.arange(len(df)))
    return df[EPISODE_COLUMNS]


def episode_points(sw: CoupledSweep, episode, band_hz=BAND_HZ) -> pd.DataFrame:
    """The unstable points of one episode (a row of :func:`unstable_episodes`), by point."""
    u = unstable_points(sw, band_hz)
    return u[u["track"] == int(episode["track"])].sort_values("point")


def episode_eig(sw: CoupledSweep, episode, value, band_hz=BAND_HZ):
    """``(s, point, mode)`` of an episode's mode at the grid point nearest ``value``, or None.

    Inside the episode's K_c (or mu) range: its own unstable eigenvalue.
    Before its first point (after its last): the general tracker's branch of
    that first (last) point followed to ``value`` (stable or not; None where
    that branch has no eigenvalue, e.g. outside the solved band).
    """
    pt = int(np.argmin(np.abs(np.asarray(sw.values, float) - value)))
    g = episode_points(sw, episode, band_hz)
    t = sw.table
    own = g[g["point"] == pt]
    if len(own):
        r = own.iloc[0]
    else:
        end = g.iloc[0] if pt < int(g["point"].iloc[0]) else g.iloc[-1]
        at = t[(t["point"] == pt) & (t["branch"] == int(end["branch"]))]
        if at.empty:
            return None
        r = at.iloc[0]
    return complex(r["sigma"], r["omega"]), pt, int(r["mode"])


# ----------------------------------------------------------------------------- shapes
def principal_real(v) -> np.ndarray:
    r"""Real shape of a complex mode at the phase that maximises ``||Re(e^{-j a} v)||``.

    ``Re(e^{-ja} v)`` is the displaced shape of eq 7.6 at one instant; the
    maximising ``a`` solves ``tan 2a = 2 Re(v)·Im(v) / (|Re v|^2 - |Im v|^2)``.
    """
    v = np.asarray(v, complex)
    x, y = v.real, v.imag
    a = 0.5 * np.arctan2(2 * np.sum(x * y, axis=0), np.sum(x * x, axis=0) - np.sum(y * y, axis=0))
    return np.real(v * np.exp(-1j * a))


def _disc_w(model: CoupledModel, v):
    """Transverse (global z) displacement of the disc nodes, and their r, theta (rad)."""
    nodes = model.component_nodes()["disc"]
    f = model.nodal_field(np.asarray(v), frame="global")
    pos = model.mesh.index_of(nodes)
    w = np.nan_to_num(f[pos, 2])
    r, th, _ = model.mesh.cylindrical(nodes)
    return w, r, th


def disc_harmonics(model: CoupledModel, v, n_max=29) -> np.ndarray:
    r"""Share of the disc's transverse mean-square motion in each circumferential order n.

    On each ring of nodes ``w(theta) = sum_n (a_n cos n theta + b_n sin n theta)``
    (complex ``a_n, b_n``: a complex mode can travel); the share of order n
    is ``sum_rings (|a_n|^2 + |b_n|^2)/2`` (``|a_0|^2`` for n = 0) over the
    total, weighted by the number of nodes.  Rings of 60 nodes resolve
    n <= 29.

    Returns
    -------
    ndarray (n_max + 1,) or (n_max + 1, m) for several modes (columns sum to <= 1).
    """
    w, r, th = _disc_w(model, v)
    W = w if w.ndim == 2 else w[:, None]
    power = np.zeros((n_max + 1, W.shape[1]))
    total = np.zeros(W.shape[1])
    for rr in np.unique(np.round(r, 6)):
        idx = np.flatnonzero(np.isclose(r, rr))
        A = np.column_stack([np.ones(idx.size)] + [f(n * th[idx]) for n in range(1, n_max + 1)
                                                    for f in (np.cos, np.sin)])
        c = np.linalg.lstsq(A, W[idx], rcond=None)[0]
        power[0] += idx.size * np.abs(c[0]) ** 2
        power[1:] += idx.size * 0.5 * (np.abs(c[1::2]) ** 2 + np.abs(c[2::2]) ** 2)
        total += np.sum(np.abs(W[idx]) ** 2, axis=0)
    share = power / np.where(total > 0, total, 1.0)
    return share[:, 0] if w.ndim == 1 else share


def _crossings(theta_deg, x):
    """Angles (deg) where x changes sign along increasing theta, linear interpolation."""
    s = np.sign(x)
    i = np.flatnonzero(s[:-1] * s[1:] < 0)
    t = theta_deg[i] + (theta_deg[i + 1] - theta_deg[i]) * x[i] / (x[i] - x[i + 1])
    return t


def disc_nodal_pattern(model: CoupledModel, v, arc_deg=CALIPER_ARC_DEG,
                       centre_deg=_PAD_CENTRE_DEG) -> dict:
    """Nodes and antinodes of the disc's real shape on its outer edge (§7.4.1, §7.4.2).

    The shape is :func:`principal_real` of ``v``; its transverse displacement on
    the outer ring (r = 120 mm, 60 nodes) is scanned along theta.  Nodes are
    sign changes, antinodes the extrema between consecutive nodes.  Counted
    separately outside and inside the caliper arc ``centre +/- arc/2``.

    Returns
    -------
    dict
        ``nodes_outside, antinodes_outside, nodes_inside, antinodes_inside,
        nodes_total, spacing_outside_deg`` (mean angle between successive nodes
        outside the arc), ``implied_order`` (360 / (2 x spacing), the §7.4.1
        argument), ``dominant_order`` (largest :func:`disc_harmonics` share)
        and ``dominant_share``.
    """
    w, r, th = _disc_w(model, principal_real(v))
    outer = np.isclose(r, r.max())
    thd = np.degrees(th[outer]) % 360.0
    o = np.argsort(thd)
    # start the scan at the end of the caliper arc so that the outside run is contiguous
    start = (centre_deg + arc_deg / 2) % 360.0
    t = (thd[o] - start) % 360.0
    o2 = np.argsort(t)
    t, x = t[o2], w[outer][o][o2]
    t = np.r_[t, 360.0]
    x = np.r_[x, x[0]]
    nodes = _crossings(t, x)
    outside_len = 360.0 - arc_deg
    inside = nodes > outside_len
    # antinodes: extremum of |x| between consecutive nodes (cyclic)
    anti = []
    if nodes.size >= 2:
        bounds = np.r_[nodes, nodes[0] + 360.0]
        tt = np.r_[t, t[1:] + 360.0]
        xx = np.r_[x, x[1:]]
        for a, b in zip(bounds[:-1], bounds[1:]):
            sel = (tt > a) & (tt < b)
            if np.any(sel):
                anti.append(tt[sel][np.argmax(np.abs(xx[sel]))] % 360.0)
    anti = np.array(anti)
    out_nodes = nodes[~inside]
    spacing = float(np.mean(np.diff(out_nodes))) if out_nodes.size >= 2 else np.nan
    h = disc_harmonics(model, v)
    return dict(nodes_outside=int(out_nodes.size), antinodes_outside=int(np.sum(anti <= outside_len)),
                nodes_inside=int(inside.sum()), antinodes_inside=int(np.sum(anti > outside_len)),
                nodes_total=int(nodes.size), spacing_outside_deg=spacing,
                implied_order=360.0 / (2 * spacing) if spacing == spacing else np.nan,
                dominant_order=int(np.argmax(h)), dominant_share=float(np.max(h)))


# ----------------------------------------------------------------------------- phase
def phase_study(sw: CoupledSweep, branch: int, values=None, nodes=PHASE_NODES) -> pd.DataFrame:
    r"""Normal-displacement phases at the representative nodes along a branch (Table 7.2).

    For each parameter value the branch's eigenvector component UZ at the
    inboard-pad, disc and outboard-pad nodes is taken as computed (unit
    modal mass, arbitrary global phase); phases ``phi = atan2(Im, Re)`` (eq 7.7 with the quadrant), and
    the differences (wrapped to (-180, 180]) pad - disc and inboard - outboard,
    which do not depend on the global phase.  ``fold`` columns give the
    distance from a standing (0 or 180 deg) relation, ``min(|d|, 180 - |d|)``,
    zero for a real (uncoupled, stable) mode.
    """
    values = sw.values if values is None else np.atleast_1d(values)
    rows = []
    m = sw.model
    idx = {k: m.index([n], "uz")[0] for k, n in nodes.items()}
    for val in values:
        pt = int(np.argmin(np.abs(sw.values - val)))
        s, v = sw.mode(branch, point=pt)
        c = {k: v[i] for k, i in idx.items()}
        ph = {k: np.degrees(np.angle(z)) for k, z in c.items()}
        row = dict(param=sw.values[pt], sigma=s.real, sigma_ansys=s.real / (2 * np.pi),
                   f_hz=s.imag / (2 * np.pi))
        for k in nodes:
            row[f"{k}_re"], row[f"{k}_im"], row[f"{k}_phase_deg"] = c[k].real, c[k].imag, ph[k] % 360
        for a, b in (("inboard", "disc"), ("outboard", "disc"), ("inboard", "outboard")):
            d = (ph[a] - ph[b] + 180.0) % 360.0 - 180.0
            row[f"d_{a}_{b}_deg"] = d
            row[f"fold_{a}_{b}_deg"] = min(abs(d), 180.0 - abs(d))
        rows.append(row)
    return pd.DataFrame(rows)


# ----------------------------------------------------------------------------- participation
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


# ----------------------------------------------------------------------------- pressure
def line_pressure_bar(kc, relation="gw"):
    """Line pressure (bar) at which the Ch 6 contact stiffness equals ``kc`` (N/m).

    ``relation='gw'``: the inverse of :func:`squeal.thesis.interface_stiffness.thesis_contact_stiffness`
    (exact Greenwood–Williamson functions, not proportional to P), by
    Brent's method; ``'eq6.49'``: the thesis's linear fit K = 47.221 MN/m per
    bar (eq 6.49, as read in ``data/ch6_published.csv``), which the thesis used
    to convert K_c to line pressure for Fig 7.17.
    """
    kc_arr = np.atleast_1d(np.asarray(kc, float))
    if not np.all(np.isfinite(kc_arr)) or np.any(kc_arr <= 0):
        raise ValueError(f"kc must be finite and > 0 (N/m), got {kc!r}")
    if relation == "eq6.49":
        slope = float(load_table("ch6_published").set_index("id").loc["eq649_slope", "value"]) * 1e6
        out = kc_arr / slope
    elif relation == "gw":
        hi = 2000.0
        kmax = float(thesis_contact_stiffness(hi, allow_extreme=True))
        if np.any(kc_arr >= kmax):
            raise ValueError(f"kc must be below {kmax:.4g} N/m (K at {hi:g} bar)")
        out = np.array([brentq(lambda p, k=k: float(thesis_contact_stiffness(p, allow_extreme=True)) - k, 1e-6, hi,
                               xtol=1e-10) for k in kc_arr])
    else:
        raise ValueError(f"relation must be 'gw' or 'eq6.49', got {relation!r}")
    return float(out[0]) if np.ndim(kc) == 0 else out


def pressure_frequency(sw: CoupledSweep, branch: int, relation="gw") -> pd.DataFrame:
    """Line pressure (bar), frequency and stability of one branch along a K_c sweep (Fig 7.17)."""
    g = sw.branch(branch)
    kc = g["param"].to_numpy(float)
    ok = kc > 0
    return pd.DataFrame({"kc_mn_per_m": kc[ok] / 1e6, "p_bar": line_pressure_bar(kc[ok], relation),
                         "f_hz": g["f_hz"].to_numpy()[ok], "sigma_ansys": g["sigma_ansys"].to_numpy()[ok],
                         "unstable": g["unstable"].to_numpy()[ok]})
