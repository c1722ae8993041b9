"""The Chapter 8 study cases: the baseline's settings and one :class:`Case` per parametric study (§8.2-8.8).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from squeal.thesis import coupled_analysis as ca
from squeal.thesis import letters
from squeal.thesis.coupled import CoupledOptions, coupled_model
from squeal.thesis.forms import form_from_alias

__all__ = ["BASELINE_ABUTMENT_N_PER_M", "ABUTMENT_EAR_MN", "MU_VALUES", "ROTATION_DEG",
           "ROTATION_KC_N_PER_M", "DISC_MATERIALS", "SIGNIFICANT_SIGMA_ANSYS", "TWO_PI",
           "abutment_per_node", "Case", "study_cases"]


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

TWO_PI = 2 * np.pi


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
