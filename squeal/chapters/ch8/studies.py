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

The studies live in sibling modules (this one gathers them): :mod:`~squeal.chapters.ch8.cases`
(the cases), :mod:`~squeal.chapters.ch8.runs` (running them), :mod:`~squeal.chapters.ch8.episodes`,
:mod:`~squeal.chapters.ch8.onsets` and :mod:`~squeal.chapters.ch8.disc_modes`.
"""

from __future__ import annotations

from squeal.chapters.ch8.cases import (
    ABUTMENT_EAR_MN,
    BASELINE_ABUTMENT_N_PER_M,
    DISC_MATERIALS,
    MU_VALUES,
    ROTATION_DEG,
    ROTATION_KC_N_PER_M,
    SIGNIFICANT_SIGMA_ANSYS,
    Case,
    abutment_per_node,
    study_cases,
)
from squeal.chapters.ch8.disc_modes import (
    antinode_offset_deg,
    cyclic_peak_deg,
    doublets,
    rotation_summary,
    splits_expected,
)
from squeal.chapters.ch8.episodes import free_disc_modes
from squeal.chapters.ch8.onsets import critical_value
from squeal.chapters.ch8.runs import CaseResult, run_case, run_cases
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
