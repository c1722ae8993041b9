"""Sweeps of the coupled model over K_c or mu, tracked into branches, and their unstable episodes (Table 7.1)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from squeal.io import checks
from squeal.solve.sweeps import SweepResult, sweep
from squeal.solve.tracking import link_unstable_points
from squeal.thesis.coupled import CoupledModel, coupled_model

__all__ = [
    "THESIS_KC_N_PER_M",
    "FINE_KC_N_PER_M",
    "THESIS_KS_N_PER_M",
    "BAND_HZ",
    "TRACK_BAND_HZ",
    "CoupledSweep",
    "sweep_kc",
    "sweep_mu",
    "EPISODE_COLUMNS",
    "unstable_points",
    "unstable_episodes",
    "episode_points",
    "episode_eig",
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
        """One row per (point, mode): ``param``, ``branch``, ``sigma``, ``f_hz``, ... (``result.table``)."""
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
