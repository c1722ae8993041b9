"""Running the Chapter 8 cases: one sweep per case, its episodes and onsets (:class:`CaseResult`).
"""

from __future__ import annotations

import sys
import time
from dataclasses import dataclass

import numpy as np
import pandas as pd

from squeal.chapters.caching import disk_cached
from squeal.chapters.ch8.cases import Case
from squeal.chapters.ch8.episodes import EPISODE_DESCRIPTION, describe_episodes, free_disc_modes, track_episodes
from squeal.chapters.ch8.onsets import episode_onset
from squeal.solve.tracking import link_unstable_points
from squeal.thesis import coupled_analysis as ca

__all__ = ["CaseResult", "run_case", "run_cases"]


@dataclass
class CaseResult:
    """Tables of one swept case (no matrices: cheap to pickle).

    Attributes
    ----------
    case : Case
    table : DataFrame
        The tracked sweep (:attr:`squeal.solve.sweeps.SweepResult.table`, no vectors).
    episodes : DataFrame
        One row per unstable *track* (unstable points linked between
        consecutive grid points by mode shape, :func:`squeal.solve.tracking.link_unstable`), in the
        columns of :func:`squeal.thesis.coupled_analysis.unstable_episodes`, plus,
        for the point of largest sigma, the descriptors of :attr:`points` (``disc_order``,
        ``disc_share``, ``e_disc``, ``e_inboard``, ``e_outboard``,
        ``disc_mode_hz``, ``disc_mode_order``, ``disc_mode_share``), a
        ``significant`` flag and, with ``case.onsets``, ``p_onset`` and
        ``f_onset_hz`` (NaN where the onset is not bracketed on the grid).
    points : DataFrame
        Every unstable eigenvalue in the 2-11 kHz band: ``param, point, mode,
        branch, f_hz, sigma, sigma_ansys, track`` and the shape descriptors:
        dominant circumferential order of the disc's transverse motion and its
        share (:func:`squeal.thesis.coupled_analysis.disc_harmonics`), kinetic-energy
        shares of disc and pads, and the free disc mode (inner edge pinned,
        the coupled model's own disc) with the largest share of the disc's
        motion: its frequency, diametral order and share (the two members of
        a degenerate pair count together, their basis being arbitrary).
    disc_modes : DataFrame
        The free disc modes used (``freq_hz``, ``order``) up to 13 kHz.
    seconds : float
        Wall time of the case (model, basis, sweep, descriptors) in the run that computed
        it: a result loaded from the disk cache of tables (:func:`run_case` is
        :func:`~squeal.chapters.caching.disk_cached`) keeps that time.
    """

    case: Case
    table: pd.DataFrame
    episodes: pd.DataFrame
    points: pd.DataFrame
    disc_modes: pd.DataFrame
    seconds: float = 0.0

    @property
    def name(self) -> str:
        return self.case.name

    @property
    def values(self) -> np.ndarray:
        return np.asarray(self.case.values)

    def branch(self, branch: int) -> pd.DataFrame:
        """Rows of one tracked branch, by point (for :func:`squeal.chapters.ch7.plots.plot_root_locus`)."""
        t = self.table
        return t[t["branch"] == branch].sort_values("point")

    def significant(self) -> pd.DataFrame:
        """Episodes with max sigma/2pi >= :data:`SIGNIFICANT_SIGMA_ANSYS`."""
        return self.episodes[self.episodes["significant"]]

    def max_sigma_ansys(self) -> float:
        """Largest sigma/2pi of any unstable point in the band (0 if none)."""
        return float(self.points["sigma_ansys"].max()) if len(self.points) else 0.0


@disk_cached()
def run_case(case: Case) -> CaseResult:
    """Build, sweep and describe one case (see :class:`CaseResult`).

    A module-level function of a picklable argument, so it runs in any
    executor's worker.  The result depends on the case alone (and the package, its data
    and the environment), so it is shared between processes through the disk cache of
    tables when that is enabled (:func:`squeal.chapters.caching.disk_cached`).  The sweep is the projected, tracked sweep of
    :mod:`squeal.thesis.coupled_analysis` over the 1.5-12 kHz tracking band.
    """
    t0 = time.perf_counter()
    model = case.model()
    if case.param == "kc":
        sw = ca.sweep_kc(np.asarray(case.values), model=model)
    else:
        sw = ca.sweep_mu(np.asarray(case.values), model=model)
    t = sw.table
    band = (t["f_hz"] >= ca.BAND_HZ[0]) & (t["f_hz"] <= ca.BAND_HZ[1])
    u = t[t["unstable"] & band]
    free = free_disc_modes(model)
    rows, reduced = [], {}
    for pt, g in u.groupby("point"):
        Vr = sw.result.modes[int(pt)][1][:, g["mode"].to_numpy()]
        reduced[int(pt)] = Vr
        V = Vr if sw.basis is None else sw.basis.expand(Vr)
        d = describe_episodes(model, V, free)
        d.index = g.index
        rows.append(pd.concat([g[["param", "point", "mode", "branch", "f_hz", "sigma",
                                  "sigma_ansys"]], d], axis=1))
    cols = ["param", "point", "mode", "branch", "f_hz", "sigma", "sigma_ansys"] + EPISODE_DESCRIPTION
    points = (pd.concat(rows).sort_values(["point", "mode"]).reset_index(drop=True)
              if rows else pd.DataFrame(columns=cols))
    points["track"], points["ambiguous_start"], points["ambiguous_end"] = link_unstable_points(
        points, reduced, None if sw.basis is not None else model.M)
    ep = track_episodes(points, t)
    if case.onsets:
        ep["p_onset"], ep["f_onset_hz"] = np.nan, np.nan
        for i, e in ep.iterrows():
            p, f = episode_onset(model, sw, e)
            ep.at[i, "p_onset"], ep.at[i, "f_onset_hz"] = p, f
    table = t.drop(columns=[c for c in ("zeta",) if c in t]).copy()
    table["param"] = table["param"].astype(float)
    dm = pd.DataFrame({"freq_hz": free[0], "order": free[1]})
    return CaseResult(case, table, ep, points, dm, time.perf_counter() - t0)


def run_cases(cases, executor=None, progress=False) -> dict:
    """Run cases serially or over an executor; ``{case.name: CaseResult}`` in case order.

    Parameters
    ----------
    cases : iterable of Case
    executor : concurrent.futures.Executor, optional
        Anything with ``submit(fn, arg)`` returning a future: a process or
        thread pool, or ``dask.distributed.Client.get_executor()``.  ``None``
        runs in this process.
    progress : bool
        Print ``cases: i/n name (t s)`` to stderr as cases finish.

    Raises
    ------
    ValueError
        For duplicate case names.
    RuntimeError
        If a case fails (its name and the worker's exception are given).
    """
    cases = list(cases)
    names = [c.name for c in cases]
    if len(set(names)) != len(names):
        raise ValueError("case names must be unique")
    t0 = time.perf_counter()
    n = len(cases)

    def report(i, c):
        if progress:
            print(f"cases: {i}/{n} {c.name} ({time.perf_counter() - t0:.1f} s)", file=sys.stderr,
                  flush=True)

    out = {}
    if executor is None:
        for i, c in enumerate(cases):
            out[c.name] = run_case(c)
            report(i + 1, c)
        return out
    futures = [(c, executor.submit(run_case, c)) for c in cases]
    for i, (c, f) in enumerate(futures):
        try:
            out[c.name] = f.result()
        except Exception as e:
            raise RuntimeError(f"case {c.name!r} failed: {type(e).__name__}: {e}") from e
        report(i + 1, c)
    return out
