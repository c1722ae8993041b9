r"""Parametric studies of the coupled pad–disc system (thesis Ch 8).

Chapter 8 varies one parameter at a time from the Chapter 7 baseline (both
abutments, mu = 0.4, the Appendix II leading-edge-biased forces, K_s = 24 MN/m,
abutment springs 1.2 MN/m per node, i.e. 2.4 MN/m per pad end; §8.2) and
repeats the K_c sweep of §7.3.1 (or, in §8.3, a sweep over mu at fixed K_c)
for each variant.  This module runs those studies on top of
:mod:`squeal.thesis.coupled` / :mod:`squeal.thesis.coupled_analysis` and condenses them.

Cases and the executor
    A :class:`Case` is one sweep: the options of
    :func:`squeal.thesis.coupled.coupled_model`, the swept parameter (``'kc'`` or
    ``'mu'``) and its values.  :func:`run_case` builds the model, sweeps it on
    the model's projection basis (:func:`squeal.thesis.coupled_analysis.sweep_kc`),
    links its unstable eigenvalues into episodes by mode shape (only the
    unstable ones, so that label swaps of a general tracker between the two
    members of a coalesced pair cannot split an episode; such swaps depend on
    round-off and would make results differ between runs) and describes every
    unstable point (disc
    diametral content, energy shares, the free disc mode it is made of); the
    :class:`CaseResult` it returns holds tables only (no matrices), so it is
    cheap to send between processes.  :func:`run_cases` maps a list of cases
    over any ``concurrent.futures.Executor`` (``ProcessPoolExecutor``,
    ``ThreadPoolExecutor``, ``dask.distributed.Client.get_executor()``) -- the
    interface of :func:`squeal.solve.sweeps.sweep` -- with results in case order,
    identical to a serial run.

Exact onsets (§8.3)
    :func:`critical_value` brackets an onset between the last stable and the
    first unstable grid point of an episode and solves
    ``g(p) = max sigma(p) - sigma_thr(p) = 0`` (Brent) over the eigenvalues in a
    frequency window around the coalescing pair, on the same reduced family
    as the sweep.  In an undamped system sigma is exactly zero before a
    coalescence and grows like ``sqrt(p - p_c)`` after it, so the root is the
    coalescence point to within ``xtol``.

Slotted disc (§8.8)
    :func:`slotted_disc_model` is the free disc (inner edge pinned, as the
    deck) with ``n`` equispaced 6-degree slots of reduced shell thickness, as
    the coupled model builds it (``squeal.thesis.coupled``); :func:`doublets` lists
    the lower / upper frequency of each diametral pair.  For a disc with
    ``n``-fold symmetry (group C_nv) a diametral pair of order ``k`` stays
    degenerate unless ``2k`` is a multiple of ``n``: the two members
    ``cos k theta`` and ``sin k theta`` are then distinct one-dimensional
    representations (one has its antinodes on the slots, the other its nodes),
    otherwise they form a two-dimensional one and must share a frequency
    (:func:`splits_expected`).

Units: SI inside (N/m, Pa, kg/m^3); results carry ``kc`` in N/m in ``param``
columns, real parts both as ``sigma`` (1/s) and ``sigma_ansys`` = sigma/2pi
(the thesis's printed form).
"""

from __future__ import annotations

import sys
import time
from dataclasses import dataclass

import numpy as np
import pandas as pd
from scipy.optimize import brentq

from squeal.solve.cea import complex_modes, instability_threshold
from squeal.solve.modal import solve_modes
from squeal.solve.tracking import link_unstable_points
from squeal.thesis import coupled_analysis as ca
from squeal.thesis import letters
from squeal.thesis.components import DiscModel
from squeal.thesis.coupled import CoupledOptions, coupled_model
from squeal.thesis.forms import form_from_alias
from squeal.thesis.slotted import slotted_disc_model

__all__ = [
    "BASELINE_ABUTMENT_N_PER_M",
    "ABUTMENT_EAR_MN",
    "MU_VALUES",
    "ROTATION_DEG",
    "ROTATION_KC_N_PER_M",
    "DISC_MATERIALS",
    "SIGNIFICANT_SIGMA_ANSYS",
    "Case",
    "CaseResult",
    "run_case",
    "run_cases",
    "study_cases",
    "critical_value",
    "abutment_per_node",
    "slotted_disc_model",
    "doublets",
    "splits_expected",
    "antinode_offset_deg",
    "free_disc_modes",
    "rotation_summary",
    "cyclic_peak_deg",
]

#: Abutment spring stiffness of the baseline, per node and direction (two nodes per ear), N/m (§8.2).
BASELINE_ABUTMENT_N_PER_M = 1.2e6
#: Abutment stiffness per pad end (two nodes) of §8.4, MN/m: low, baseline, high.
ABUTMENT_EAR_MN = (0.0024, 2.4, 2400.0)
#: Friction coefficients of the §8.3 study on a finer grid (thesis: 0.1..0.7 step 0.1).
MU_VALUES = tuple(np.round(np.arange(0.0, 0.7001, 0.025), 3))
#: Relative rotations of the six-slot disc, deg (§8.8: 6-degree steps over the 60-degree period).
ROTATION_DEG = tuple(range(0, 61, 6))
#: K_c grid of the rotation study, N/m (the thesis's 50-600 MN/m, here in 25 MN/m steps
#: because modes M and N are unstable over only 75-100 MN/m).
ROTATION_KC_N_PER_M = tuple(np.arange(50e6, 600e6 + 1.0, 25e6))
#: Disc materials of §8.7 (E in Pa, rho in kg/m^3; None = the deck's 120 GPa / 7520 kg/m^3).
#: The two stiff discs are deliberate extremes (above 1000 GPa: ``allow_extreme``).
DISC_MATERIALS = {
    "baseline": dict(disc_E_pa=None, disc_rho=None),
    "almmc": dict(disc_E_pa=None, disc_rho=2250.0),
    "e8000": dict(disc_E_pa=8000e9, disc_rho=None, allow_extreme=True),
    "rigid_disc": dict(disc_E_pa=120e12, disc_rho=None, allow_extreme=True),
}
#: Episodes with max sigma/2pi below this are not counted as unstable modes (as Ch 7).
SIGNIFICANT_SIGMA_ANSYS = letters.SIGNIFICANT_SIGMA_ANSYS
_TWO_PI = 2 * np.pi


def abutment_per_node(ear_mn: float) -> float:
    """Spring stiffness per node and direction (N/m) for a per-end stiffness in MN/m (two nodes per end)."""
    ear = float(ear_mn)
    if not (np.isfinite(ear) and ear >= 0):
        raise ValueError(f"ear_mn (abutment stiffness per pad end, MN/m) must be >= 0, got {ear_mn!r}")
    return ear * 1e6 / 2.0


# ----------------------------------------------------------------------------- cases
@dataclass(frozen=True)
class Case:
    """One sweep of a Chapter 8 study.

    Parameters
    ----------
    name : str
        Unique key (e.g. ``'uniform'``, ``'rot_18'``).
    options : tuple of (str, value)
        Keyword options of :func:`squeal.thesis.coupled.coupled_model` (hashable form;
        use :meth:`make`).
    param : {'kc', 'mu'}
    values : tuple of float
        Swept values (N/m for kc).
    kc : float
        K_c of a ``'mu'`` sweep (N/m).
    onsets : bool
        Locate each episode's onset exactly (:func:`critical_value`).
    """

    name: str
    options: tuple = ()
    param: str = "kc"
    values: tuple = tuple(ca.THESIS_KC_N_PER_M)
    kc: float = 300e6
    onsets: bool = False

    @classmethod
    def make(cls, name, param="kc", values=None, kc=300e6, onsets=False, **options):
        """Build a case from keyword options (validated by building the options object)."""
        if param not in ("kc", "mu"):
            raise ValueError(f"param must be 'kc' or 'mu', got {param!r}")
        bad = sorted(set(options) - set(CoupledOptions.__dataclass_fields__))
        if bad:
            raise ValueError(f"unknown coupled_model option(s) {bad}")
        CoupledOptions(**options).validate()
        if values is None:
            values = ca.THESIS_KC_N_PER_M if param == "kc" else MU_VALUES
        vals = tuple(float(v) for v in np.asarray(values, float).ravel())
        if not vals:
            raise ValueError("values must not be empty")
        return cls(name, tuple(sorted(options.items())), param, vals, float(kc), bool(onsets))

    def model(self):
        """The coupled model of this case (its kc is the case's ``kc`` for a mu sweep)."""
        return coupled_model(kc=self.kc, **dict(self.options))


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
        Wall time of the case (model, basis, sweep, descriptors).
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


def _describe(model, vectors, free):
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


_DESC = ["disc_order", "disc_share", "e_disc", "e_inboard", "e_outboard", "disc_mode_hz",
         "disc_mode_order", "disc_mode_share"]


_EP_COLS = ["episode", "track", "branch", "p_first", "p_last", "n_points", "f_first_hz", "f_last_hz",
            "f_min_hz", "f_max_hz", "max_sigma", "max_sigma_ansys", "p_at_max", "f_at_max_hz",
            "partner", "significant", "ambiguous_start", "ambiguous_end"] + _DESC


def _track_episodes(points, table):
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
        mirror = -pm_["sigma"] + 1j * _TWO_PI * pm_["f_hz"]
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
        row.update({c: pm_[c] for c in _DESC})
        rows.append(row)
    if not rows:
        return pd.DataFrame(columns=_EP_COLS)
    df = pd.DataFrame(rows).sort_values(["p_first", "f_first_hz"]).reset_index(drop=True)
    df.insert(0, "episode", np.arange(len(df)))
    return df[_EP_COLS]


def run_case(case: Case) -> CaseResult:
    """Build, sweep and describe one case (see :class:`CaseResult`).

    A module-level function of a picklable argument, so it runs in any
    executor's worker.  The sweep is the projected, tracked sweep of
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
        d = _describe(model, V, free)
        d.index = g.index
        rows.append(pd.concat([g[["param", "point", "mode", "branch", "f_hz", "sigma",
                                  "sigma_ansys"]], d], axis=1))
    cols = ["param", "point", "mode", "branch", "f_hz", "sigma", "sigma_ansys"] + _DESC
    points = (pd.concat(rows).sort_values(["point", "mode"]).reset_index(drop=True)
              if rows else pd.DataFrame(columns=cols))
    points["track"], points["ambiguous_start"], points["ambiguous_end"] = link_unstable_points(
        points, reduced, None if sw.basis is not None else model.M)
    ep = _track_episodes(points, t)
    if case.onsets:
        ep["p_onset"], ep["f_onset_hz"] = np.nan, np.nan
        for i, e in ep.iterrows():
            p, f = _episode_onset(model, sw, e)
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


def study_cases(which=None, **common) -> list:
    """The cases of the Chapter 8 studies (and the Ch 7 baseline), by study name.

    ``which``: iterable of study names among ``'baseline', 'mu', 'abutment',
    'distribution', 'rigid_pads', 'material', 'rotation'`` (default all).
    ``**common``: options of :func:`squeal.thesis.coupled.coupled_model` added to
    every case, e.g. ``form='full'`` to run every study on the full
    model (the physics check beside the as-run reduced model); ``components=``
    is the deprecated name of ``form=`` (FutureWarning).
    """
    if "components" in common:
        common["form"] = form_from_alias(common.get("form"), common.pop("components"), given=True)
    studies = _studies(common)
    which = list(studies) if which is None else list(which)
    bad = sorted(set(which) - set(studies))
    if bad:
        raise ValueError(f"unknown studies {bad}; valid: {sorted(studies)}")
    return [c for w in which for c in studies[w]]


def _studies(common: dict) -> dict:
    """Study name -> its cases, each with the ``common`` options added."""
    def make(name, **kw):
        return Case.make(name, **dict(common, **kw))

    return {
        "baseline": [make("baseline")],
        "mu": [make("mu_kc300", param="mu", kc=300e6, onsets=True),
               make("mu_kc250", param="mu", kc=250e6, onsets=True)],
        "abutment": [make("abutment_low", abutment_stiffness=abutment_per_node(ABUTMENT_EAR_MN[0])),
                     make("abutment_high", abutment_stiffness=abutment_per_node(ABUTMENT_EAR_MN[2]))],
        "distribution": [make(d, distribution=d) for d in ("uniform", "trailing", "ch5")],
        "rigid_pads": [make("rigid_pads", rigid_pads=True)],
        "material": [make(k, **{a: b for a, b in v.items() if b is not None})
                     for k, v in DISC_MATERIALS.items() if k != "baseline"],
        "rotation": [make(f"rot_{a}", values=ROTATION_KC_N_PER_M, slots=6,
                          slot_rotation_deg=float(a)) for a in ROTATION_DEG],
    }


# ----------------------------------------------------------------------------- onsets
def critical_value(model, param, lo, hi, f_window_hz, *, xtol=None, fmax_hz=12000.0):
    """Exact onset of instability of ``param`` in ``[lo, hi]`` within a frequency window.

    Solves ``g(p) = max_{f in window} (sigma - sigma_thr) = 0`` by Brent's
    method on the model's reduced family (the sweeps' basis), ``sigma_thr``
    the instability threshold of :func:`squeal.solve.cea.instability_threshold`.

    Parameters
    ----------
    model : CoupledModel
        Its ``kc`` (for a mu sweep) or ``mu`` (for a kc sweep) is held fixed.
    param : {'kc', 'mu'}
    lo, hi : float
        Bracket: ``g(lo) < 0 < g(hi)`` (last stable / first unstable value).
    f_window_hz : (float, float)
        Frequencies searched (Hz).
    xtol : float, optional
        Tolerance on p (default 5e-4 for mu, 0.1 MN/m for kc).

    Returns
    -------
    (p_c, f_c_hz) : the onset and the frequency of the mode just past it;
    ``(nan, nan)`` if the bracket does not change sign.
    """
    if param not in ("kc", "mu"):
        raise ValueError(f"param must be 'kc' or 'mu', got {param!r}")
    if not (np.isfinite(lo) and np.isfinite(hi) and lo < hi):
        raise ValueError(f"need finite lo < hi, got {lo!r}, {hi!r}")
    f0, f1 = map(float, f_window_hz)
    if not (0 <= f0 < f1):
        raise ValueError(f"f_window_hz must be (f_lo, f_hi) with 0 <= f_lo < f_hi, got {f_window_hz!r}")
    xtol = (5e-4 if param == "mu" else 1e5) if xtol is None else float(xtol)
    fam = model.reduced_family(param, fmax_hz=fmax_hz)

    def modes(p):
        K, M = fam(p)
        s, _ = complex_modes(K, M, None, f0, f1, vectors=False)
        return s

    def g(p):
        s = modes(p)
        return float(np.max(s.real - instability_threshold(s))) if s.size else -1.0

    glo, ghi = g(lo), g(hi)
    if not (glo < 0 < ghi):
        return np.nan, np.nan
    p = brentq(g, lo, hi, xtol=xtol)
    s = modes(min(hi, p + xtol))
    k = int(np.argmax(s.real))
    return float(p), float(s[k].imag / _TWO_PI)


def _episode_onset(model, sw, e):
    """Onset of one episode between the grid point before it and its first point.

    Window: the episode's first frequency and the two eigenvalues nearest it
    at the previous (stable) grid point -- the pair about to coalesce.
    """
    vals = np.asarray(sw.values, float)
    i1 = int(np.flatnonzero(np.isclose(vals, float(e["p_first"])))[0])
    if i1 == 0:
        return np.nan, np.nan
    t = sw.table
    prev = t[t["point"] == i1 - 1]["f_hz"].to_numpy()
    f0 = float(e["f_first_hz"])
    near = prev[np.argsort(np.abs(prev - f0))[:2]]
    fs = np.r_[f0, near]
    return critical_value(model, sw.param, vals[i1 - 1], vals[i1], (fs.min() * 0.995, fs.max() * 1.005))


# ----------------------------------------------------------------------------- slotted disc
def doublets(disc: DiscModel, orders=range(2, 9), fmax_hz=14000.0, reduced=False) -> pd.DataFrame:
    """Lower and upper frequency of the first diametral pair of each order.

    The two lowest-frequency modes classified as order k
    (:meth:`squeal.thesis.components.DiscModel.classify`) form the pair (no nodal
    circle); ``split_hz = f2 - f1``, ``rel_split = split / mean``.
    ``reduced=True`` uses the modes of the Guyan reduction onto the SUBDISC
    masters (UZ, :meth:`squeal.thesis.components.ComponentModel.guyan_modes`), the disc
    substructure of the thesis's coupled run; otherwise the full shell model.
    """
    if reduced:
        md = disc.guyan_modes(disc.master_dofs(), 0.0, fmax_hz)
        f, o = np.asarray(md.freq_hz), disc.classify_shapes(md.shapes).order
    else:
        f = np.asarray(disc.modes(0.0, fmax_hz).freq_hz)
        o = disc.classify(0.0, fmax_hz).order
    rows = []
    for k in orders:
        ff = np.sort(f[o == k])
        if ff.size < 2:
            rows.append(dict(order=k, f1_hz=np.nan, f2_hz=np.nan, split_hz=np.nan, rel_split=np.nan))
            continue
        f1, f2 = ff[:2]
        rows.append(dict(order=k, f1_hz=f1, f2_hz=f2, split_hz=f2 - f1, rel_split=2 * (f2 - f1) / (f1 + f2)))
    return pd.DataFrame(rows)


def splits_expected(slots: int, order: int) -> bool:
    """True if an order-``order`` diametral pair splits with ``slots`` equispaced slots (2k = 0 mod n)."""
    return slots > 0 and (2 * order) % slots == 0


def antinode_offset_deg(disc: DiscModel, freq_hz: float, order: int, slot_axis_deg: float = 3.0,
                        slots: int = 6) -> float:
    """Angle between the nearest antinode of a disc mode and a slot axis, deg (0 .. 90/order).

    The transverse displacement on the outer ring is fitted with
    ``a cos k theta + b sin k theta``; antinodes lie at ``atan2(b, a)/k +
    m 180/k``.  0 means antinodes over the slots, ``90/k`` nodes over them.
    """
    md = disc.modes(0.0, max(2 * freq_hz, 100.0))
    j = int(np.argmin(np.abs(md.freq_hz - freq_hz)))
    fld = disc.system.nodal_field(md.shapes[:, j])
    r, th, _ = disc.mesh.cylindrical()
    outer = np.isclose(r, r.max())
    w = fld[outer, 2]
    t = th[outer]
    A = np.column_stack([np.cos(order * t), np.sin(order * t)])
    a, b = np.linalg.lstsq(A, w, rcond=None)[0]
    phase = np.degrees(np.arctan2(b, a)) / order
    period = 180.0 / order
    d = (phase - slot_axis_deg) % period
    return float(min(d, period - d))


# ----------------------------------------------------------------------------- rotation
def cyclic_peak_deg(angles_deg, values, period_deg=30.0) -> float:
    r"""Angle (mod ``period_deg``) at which the first harmonic of period ``period_deg`` peaks.

    ``c = sum_i v_i exp(-2 pi j theta_i / P)``; for ``v = cos(2 pi (theta -
    phi) / P)`` it is ``(N/2) exp(-2 pi j phi / P)``, so the peak is at
    ``-arg(c) P / 2 pi`` (mod P).  The samples must cover whole periods evenly (e.g. 0..54 deg in
    6-degree steps for P = 30).  NaN if the harmonic vanishes.
    """
    a = np.asarray(angles_deg, float)
    v = np.asarray(values, float)
    if a.shape != v.shape or a.size < 3:
        raise ValueError("angles_deg and values need the same shape, at least 3 samples")
    c = np.sum(v * np.exp(-2j * np.pi * a / period_deg))
    if abs(c) < 1e-12 * max(1.0, np.abs(v).sum()):
        return float("nan")
    return float((-np.angle(c) * period_deg / (2 * np.pi)) % period_deg)


def rotation_summary(results: dict, kc_op=550e6, window=0.08, min_share=0.3) -> pd.DataFrame:
    """Modes M, N, O, P of the rotated six-slot disc (Figs 8.18a/b), one row per angle.

    Each unstable point is assigned by the free disc mode that carries the
    largest share (at least ``min_share``) of the disc's motion
    (:class:`CaseResult` ``points``): the *lower* 6D doublet member -> M, the
    *upper* -> N (the thesis's definition of M and N, §8.8), a 7D mode -> O,
    an 8D mode -> P.  6D points are kept only within ``window`` (8 %) of the
    free doublet frequencies.  Columns: ``angle_deg``; ``M``, ``N`` (largest
    sigma/2pi over the K_c sweep, 0 if stable throughout) with ``M_kc``,
    ``M_kc_lo``, ``M_kc_hi`` (MN/m, K_c of the max and the unstable range) and
    the same for N; ``O``, ``P`` (largest over K_c) and ``O_at``, ``P_at`` at
    ``kc_op`` (550 MN/m, the thesis's comparison point).

    ``results``: ``{name: CaseResult}`` of cases ``rot_<angle>``.
    """
    rows = []
    for name, res in results.items():
        if not name.startswith("rot_"):
            continue
        ang = float(dict(res.case.options).get("slot_rotation_deg", 0.0))
        dm = res.disc_modes
        six = dm[dm["order"] == 6].sort_values("freq_hz")["freq_hz"].to_numpy()[:2]
        p = res.points
        p = p[p["disc_mode_share"] >= min_share]
        row = dict(angle_deg=ang)
        for lab, sel in (("M", np.isclose(p["disc_mode_hz"], six[0]) if six.size else False),
                         ("N", np.isclose(p["disc_mode_hz"], six[1]) if six.size > 1 else False),
                         ("O", p["disc_mode_order"] == 7), ("P", p["disc_mode_order"] == 8)):
            q = p[sel] if not isinstance(sel, bool) else p.iloc[0:0]
            if lab in "MN" and len(q):
                q = q[(q["f_hz"] >= (1 - window) * six[0]) & (q["f_hz"] <= (1 + window) * six[-1])]
            row[lab] = float(q["sigma_ansys"].max()) if len(q) else 0.0
            row[f"{lab}_kc"] = float(q.loc[q["sigma_ansys"].idxmax(), "param"]) / 1e6 if len(q) else np.nan
            row[f"{lab}_kc_lo"] = float(q["param"].min()) / 1e6 if len(q) else np.nan
            row[f"{lab}_kc_hi"] = float(q["param"].max()) / 1e6 if len(q) else np.nan
            at = q[np.isclose(q["param"].astype(float), kc_op)]
            row[f"{lab}_at"] = float(at["sigma_ansys"].max()) if len(at) else 0.0
        rows.append(row)
    return pd.DataFrame(rows).sort_values("angle_deg").reset_index(drop=True)
