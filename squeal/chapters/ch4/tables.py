r"""Chapter 4 replication: modal analysis of the disc and the pad, and the comparison tables.

Each ``*_table`` function recomputes one group of published Chapter 4 numbers
(``data/ch4_published.csv``) and returns a
:class:`squeal.validation.table.ComparisonTable`; the other functions give the
studies behind them (angular definition, converged mesh, Kirchhoff reference,
model variants, Guyan reduction, problem sizes, timings, the CalculiX
cross-check).  The notebook ``book/ch4_modal.ipynb`` prints them and
``tests/test_modal_tables.py`` asserts their statuses.

Models (:mod:`squeal.thesis.components`)
    the simplified disc of SUBDISC (60 x 6 degree segments, 5 rings of 4-node
    shells, inner periphery pinned) and the inboard pad of SUBPAD1 (144
    bricks), free-free, deck materials (E = 120 GPa, rho = 7520 kg/m^3 disc;
    207 GPa / 7725 kg/m^3 backplate; 8 GPa / 2500 kg/m^3 friction material;
    nu = 0.3).

Diametral frequency of order n
    the lowest mode (of an exact doublet) that
    :func:`squeal.solve.modal.disc_mode_order` classifies as n nodal diameters with
    no nodal circle (:func:`diametral_frequencies`).

Pad labels and pairing
    labels by the rule of :class:`squeal.thesis.components.PadModel`.  Our modes are paired
    with a list of thesis modes by :func:`pair_modes`: (i) a label that occurs
    exactly once in both lists pairs those two modes (the thesis suffix b of
    T2b is dropped: it only means the second T2); (ii) the modes left over pair
    in frequency order.  The experiment of Table 4.3 is paired with the thesis
    FE modes by the thesis's own labels (its Fig 4.13), and so with ours.

Reduction (thesis §4.2, §4.6)
    the thesis solved the disc and the pads with ANSYS's reduced Householder
    method onto the decks' master DOFs; our counterpart is the Guyan reduction
    onto the same masters (:meth:`squeal.thesis.components.ComponentModel.guyan_modes`),
    solved densely.  "Full" means the sparse eigen-solution of the whole model
    (the thesis's full subspace method).

Tolerances
    the kinds of ``data/tolerances.csv`` (:func:`squeal.validation.tolerances`,
    where each is justified): ``freq_component`` (3 %, the disc on the
    thesis's mesh), ``freq_pad`` (5 %), ``error_vs_exp_pp`` /
    ``error_vs_exp_pp_pad`` (3 / 5 points on (FE - exp) / exp) and their Hz
    forms ``error_vs_exp_hz`` / ``error_vs_exp_hz_pad`` (scaled by the
    experimental frequency), ``reduction_shift_pp``, ``count``, ``exact``,
    ``claim`` (``yes=1`` rows).

Counterparts and stand-ins
    a thesis pad mode whose partner by the pairing rule has another label
    (another type of mode by our label rule, e.g. the thesis's twisting T2
    against our in-plane IP) has no counterpart: its rows are ``differs``
    ("no counterpart"), and the comparison with the partner is shown as a
    stand-in row, not counted.

The tables live in sibling modules (this one gathers them): :mod:`~squeal.chapters.ch4.rows`
(row makers, published values), :mod:`~squeal.chapters.ch4.models` (the cached models),
:mod:`~squeal.chapters.ch4.disc`, :mod:`~squeal.chapters.ch4.disc_mesh` (Fig 4.3, convergence,
experiment), :mod:`~squeal.chapters.ch4.pad`, :mod:`~squeal.chapters.ch4.pad_variants`,
:mod:`~squeal.chapters.ch4.pad_tables` and :mod:`~squeal.chapters.ch4.sizes`.
"""

from __future__ import annotations

from squeal.chapters.ch4.disc import clear_caches as _clear_disc
from squeal.chapters.ch4.disc import (
    diametral_frequencies,
    disc_fe_table,
    disc_frequency_frame,
    disc_guyan,
    disc_reduced_table,
    disc_variants,
)
from squeal.chapters.ch4.disc_mesh import (
    angular_study,
    angular_table,
    convergence_study,
    convergence_table,
    disc_experiment_table,
    kirchhoff_reference,
)
from squeal.chapters.ch4.disc_mesh import clear_caches as _clear_disc_mesh
from squeal.chapters.ch4.models import clear_caches as _clear_models
from squeal.chapters.ch4.models import refined_radii, thesis_disc, thesis_pad
from squeal.chapters.ch4.pad import clear_caches as _clear_pad
from squeal.chapters.ch4.pad import pad_modes, pad_pairing, pair_modes
from squeal.chapters.ch4.pad_tables import pad_experiment_table, pad_fe_table, pad_reduction_table
from squeal.chapters.ch4.pad_variants import clear_caches as _clear_pad_variants
from squeal.chapters.ch4.pad_variants import pad_master_variants, pad_variants
from squeal.chapters.ch4.rows import ANGLES_DEG, ORDERS, REFINEMENTS, base_label, experimental_frequencies
from squeal.chapters.ch4.sizes import calculix_crosscheck, problem_sizes, sizes_table, solve_timings
from squeal.validation.table import ComparisonTable

__all__ = [
    "clear_caches",
    "base_label",
    "experimental_frequencies",
    "ANGLES_DEG",
    "REFINEMENTS",
    "ORDERS",
    "thesis_disc",
    "thesis_pad",
    "diametral_frequencies",
    "disc_frequency_frame",
    "disc_fe_table",
    "disc_reduced_table",
    "disc_experiment_table",
    "angular_study",
    "angular_table",
    "refined_radii",
    "convergence_study",
    "convergence_table",
    "kirchhoff_reference",
    "disc_variants",
    "disc_guyan",
    "pad_modes",
    "pair_modes",
    "pad_pairing",
    "pad_fe_table",
    "pad_reduction_table",
    "pad_experiment_table",
    "pad_variants",
    "pad_master_variants",
    "problem_sizes",
    "sizes_table",
    "solve_timings",
    "calculix_crosscheck",
    "all_tables",
    "supporting_tables",
]


def all_tables() -> dict[str, ComparisonTable]:
    """The Chapter 4 comparison tables, by name: each published number once (for the scorecard).

    The pad's §4.4.2 values are compared with our Guyan reduction (like with
    like: the thesis's values are reduced); :func:`supporting_tables` holds the
    same numbers against our full pad and reduced disc.
    """
    return {
        "disc_fe": disc_fe_table(),
        "angular": angular_table(),
        "convergence": convergence_table(),
        "disc_experiment": disc_experiment_table(),
        "pad_fe": pad_fe_table("guyan"),
        "pad_reduction": pad_reduction_table(),
        "pad_experiment": pad_experiment_table(),
        "sizes": sizes_table(),
    }


def supporting_tables() -> dict[str, ComparisonTable]:
    """Second views of numbers already in :func:`all_tables` (reduced disc, full pad)."""
    return {"disc_reduced": disc_reduced_table(), "pad_fe_full": pad_fe_table("full")}


def clear_caches() -> None:
    """Empty the caches of every module of this chapter's tables."""
    for f in (_clear_disc, _clear_disc_mesh, _clear_models, _clear_pad, _clear_pad_variants):
        f()
