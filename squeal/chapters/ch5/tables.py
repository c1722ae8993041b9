"""Chapter 5 replication: the thesis-versus-replication tables of the pad contact analysis.

Each ``*_table`` function recomputes one group of published Chapter 5 numbers
with :func:`squeal.thesis.pad_contact.thesis_pad_contact` and returns a
:class:`squeal.validation.table.ComparisonTable`; the other functions give the
supporting statistics (force summaries, node-by-node comparison with the
Appendix II forces, the specific reaction force of Fig 5.8, model variants).
The notebook ``book/ch5_contact.ipynb`` prints the tables and
``tests/test_contact_tables.py`` asserts their statuses.  Published values are
read from ``data/ch5_published.csv``.

Statistics (thesis §5.4)
------------------------
*Nodes in contact*: nodes carrying a positive normal force (the exact solution
has no grazing nodes: the smallest force in contact is >= 0.1 N and the
smallest open gap >= 2.5 nm in every case of the chapter).
*Standard deviation* (Table 5.1, Fig 5.11): **population** standard deviation
(divisor n = 53) over all friction-face nodes, zeros included.  The thesis
does not define it; of the definitions tried on its own Appendix II forces
(the mu = 0.4, both-abutment run whose maximum, 109.5 N, is the Table 5.1
value) the population one comes closest to the printed 33.902 N (34.028 N;
sample 34.354 N, contact nodes only 32.490 N, see :func:`std_definitions`).
*Centre of force*: the force-weighted centroid of the nodal positions in the
disc plane, reported as (r, theta).  *Leading-edge shift*: the drop of its
angle from mu = 0 to mu = 0.4 (the thesis's mu = 0 distributions are
symmetric about the 30 deg centre line, §5.4.1, so its shift is 30 deg minus
the angle of the Appendix II forces).  By moment equilibrium about in-plane
axes in the back face, ``P (c_N - c_L) = -h F_t`` (c_N, c_L: centres of the
contact and applied forces, h the pad thickness, F_t the friction resultant):
the shift is set by statics, not by the mesh (:func:`implied_moment_arm`).
*Trailing-edge lift*: the gap opened at the trailing-edge nodes (theta > 54 deg).

Tolerances
----------
The kinds of ``data/tolerances.csv`` (:func:`squeal.validation.tolerances`,
where each is justified): ``contact_force``, ``contact_std``,
``contact_shift`` (5 %), ``mirror_asymmetry`` (5 % of the peak force),
``abutment_diff_pp`` (1 point), ``count`` (any count off by one or more
differs: nodes near the edge of the contact patch are threshold quantities,
and a count that differs is reported as differing, with that reason),
``nodewise_rms`` / ``nodewise_correlation`` (what a 5 % rms difference of the
thesis's largest force allows), ``equilibrium``, ``printed_sum`` (the Appendix
II sums: the half-units of their printed digits), ``claim`` (``yes=1`` rows).

The tables live in sibling modules (this one gathers them): :mod:`~squeal.chapters.ch5.forces`
(the interface forces and their summaries), :mod:`~squeal.chapters.ch5.studies` (node by node,
Fig 5.8, variants), :mod:`~squeal.chapters.ch5.rows`, :mod:`~squeal.chapters.ch5.contact_tables`
and :mod:`~squeal.chapters.ch5.variant_tables`.
"""

from __future__ import annotations

from squeal.chapters.ch5.contact_tables import friction_table, nodewise_table, pressure_table
from squeal.chapters.ch5.forces import (
    MODULI_PA,
    PRESSURES_BAR,
    centre_of_force,
    face_coordinates,
    force_std,
    implied_moment_arm,
    mirror_asymmetry,
    std_definitions,
    summary,
    summary_frame,
    thesis_forces,
    trailing_edge_gaps,
)
from squeal.chapters.ch5.forces import clear_caches as _clear_forces
from squeal.chapters.ch5.studies import (
    column_stiffness,
    nodewise,
    nodewise_stats,
    outer_arc_nodes,
    penalty_convergence,
    pressure_sweep,
    specific_reaction_force,
    variants_frame,
)
from squeal.chapters.ch5.variant_tables import abutment_table, modulus_table
from squeal.chapters.ch5.variant_tables import clear_caches as _clear_variant_tables
from squeal.thesis.pad_contact import ch5_force_distribution
from squeal.thesis.pad_contact import pad_contact_cached as solve
from squeal.validation.table import ComparisonTable

__all__ = [
    "clear_caches",
    "MODULI_PA",
    "PRESSURES_BAR",
    "solve",
    "ch5_force_distribution",
    "thesis_forces",
    "face_coordinates",
    "force_std",
    "std_definitions",
    "centre_of_force",
    "mirror_asymmetry",
    "implied_moment_arm",
    "summary",
    "summary_frame",
    "trailing_edge_gaps",
    "nodewise",
    "nodewise_stats",
    "outer_arc_nodes",
    "specific_reaction_force",
    "pressure_sweep",
    "column_stiffness",
    "variants_frame",
    "penalty_convergence",
    "friction_table",
    "nodewise_table",
    "pressure_table",
    "abutment_table",
    "modulus_table",
    "all_tables",
]


def all_tables() -> dict[str, ComparisonTable]:
    """Every Chapter 5 comparison table, by name (for the summary and the tests)."""
    return {
        "friction": friction_table(),
        "nodewise": nodewise_table(),
        "pressure": pressure_table(),
        "abutment": abutment_table(),
        "modulus": modulus_table(),
    }


def clear_caches() -> None:
    """Empty the caches of every module of this chapter's tables."""
    for f in (_clear_forces, _clear_variant_tables):
        f()
