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

from squeal.thesis.coupled_analysis.participation import participation
from squeal.thesis.coupled_analysis.pressure import line_pressure_bar, pressure_frequency
from squeal.thesis.coupled_analysis.shapes import (
    CALIPER_ARC_DEG,
    PHASE_NODES,
    disc_harmonics,
    disc_nodal_pattern,
    phase_study,
    principal_real,
)
from squeal.thesis.coupled_analysis.sweeps import (
    BAND_HZ,
    EPISODE_COLUMNS,
    FINE_KC_N_PER_M,
    THESIS_KC_N_PER_M,
    THESIS_KS_N_PER_M,
    TRACK_BAND_HZ,
    CoupledSweep,
    episode_eig,
    episode_points,
    sweep_kc,
    sweep_mu,
    unstable_episodes,
    unstable_points,
)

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
