"""Chapter 8 replication: the thesis-versus-replication tables of the parametric studies.

Each function recomputes one group of published Chapter 8 numbers
(``data/ch8_published.csv``) from the study results of
:func:`squeal.chapters.ch8.studies.run_cases` (or, for the free discs, directly) and
returns a :class:`squeal.validation.table.ComparisonTable`.  The notebook
``book/ch8_parametric.ipynb`` prints them; ``tests/test_verdicts.py`` checks
that every status follows from the rules of :mod:`squeal.validation.table`.

Which of our unstable modes is the thesis's mode X?
    Within each study our unstable *episodes* (one unstable mode followed by mode
    shape over the grid, :func:`squeal.thesis.coupled_analysis.unstable_episodes`) with
    max sigma/2pi >= 10 1/s are assigned one-to-one to the thesis's modes by
    :func:`squeal.thesis.matching.assign_episodes`: cost ``|df|/f + 0.5 |dp| / span`` with an
    8 % frequency gate, as in Chapter 7.  The thesis's reference frequency of a
    lettered mode C-F of §8.4-8.5 is the mid-point of its Table 7.1 range (the
    Chapter 8 figures are lost; the letters refer to the Chapter 7 modes), the
    reference K_c the mid-point of the range Chapter 8 states (none where it
    states none).  In the friction study (§8.3, where the thesis reuses the
    letters A-C) the reference is the stated coalescence frequency and onset mu
    (span 0.6), with our exact onsets.  In the rotation study M, N, O, P are identified by the disc
    mode they are made of (:func:`squeal.chapters.ch8.studies.rotation_summary`).

A thesis mode without a counterpart among ours gets ``differs`` (no
counterpart) rows for its numbers, and so does a stated trend of such a mode.

Tolerances: the kinds of ``data/tolerances.csv`` (:func:`squeal.validation.tolerances`,
where each is justified, shared with Chapter 7): ``kc_grid`` (one step of the
thesis's 50 MN/m grid), ``critical_mu`` (0.05), ``freq_coupled`` (3 %),
``freq_component`` (free and slotted discs, 3 %), ``real_part`` (25 %, at least
5 1/s), ``freq_split`` (25 %: frequency splits are second-order quantities),
``angle`` (6 deg, peak angles compared modulo 30 deg), ``count`` and
``diametral_order`` (any other count or order differs), ``exact`` (set-up),
``claim`` (trend rows, "1 = holds").

Real parts: the thesis prints ANSYS output, most likely sigma/2pi; every
maximum real part is compared as sigma/2pi and, in a second row, as sigma.

Rotation angles: our slots are whole 6-degree element sectors from theta = 0,
so at our 0 deg a slot axis is 27 deg ahead of the pad centreline (33 deg
behind) rather than the thesis's 30 deg (declared deviation ``ch7-slots``):
our angle ``a`` is the thesis's ``a + 3`` deg, and peak angles are shifted by
that before comparing.

The tables live in sibling modules (this one gathers them): :mod:`~squeal.chapters.ch8.rows`
(row makers, study results, matching), :mod:`~squeal.chapters.ch8.references` (the thesis's
references and figure boxes), :mod:`~squeal.chapters.ch8.friction` (§8.2-8.3),
:mod:`~squeal.chapters.ch8.pads` (§8.4-8.6), :mod:`~squeal.chapters.ch8.discs` (§8.7) and
:mod:`~squeal.chapters.ch8.slots` (§8.8, rotation).
"""

from __future__ import annotations

from squeal.chapters.ch8.discs import clear_caches as _clear_discs
from squeal.chapters.ch8.discs import free_disc_table, material_table
from squeal.chapters.ch8.friction import mu_table, setup_table
from squeal.chapters.ch8.pads import abutment_table, distribution_table, rigid_pads_table
from squeal.chapters.ch8.references import (
    abutment_boxes,
    ch7_mid_frequency,
    episode_names,
    mu_references,
    study_references,
    thesis_max_real_parts,
)
from squeal.chapters.ch8.rows import RUBBING_R_MIN_M, SLOT_COUNTS, THESIS_ANGLE_OFFSET_DEG, matches, results
from squeal.chapters.ch8.rows import clear_caches as _clear_rows
from squeal.chapters.ch8.slots import clear_caches as _clear_slots
from squeal.chapters.ch8.slots import rotation_table, slots_table, slots_variant_table, slotted_doublets
from squeal.thesis.coupled import CoupledOptions
from squeal.validation.table import ComparisonTable

__all__ = [
    "clear_caches",
    "THESIS_ANGLE_OFFSET_DEG",
    "SLOT_COUNTS",
    "RUBBING_R_MIN_M",
    "results",
    "matches",
    "ch7_mid_frequency",
    "abutment_boxes",
    "thesis_max_real_parts",
    "slotted_doublets",
    "mu_references",
    "study_references",
    "episode_names",
    "setup_table",
    "mu_table",
    "abutment_table",
    "distribution_table",
    "rigid_pads_table",
    "free_disc_table",
    "material_table",
    "slots_table",
    "slots_variant_table",
    "rotation_table",
    "all_tables",
    "results_form",
]


def all_tables(res=None) -> dict[str, ComparisonTable]:
    """Every Chapter 8 comparison table, by name (``res`` from :func:`squeal.chapters.ch8.studies.run_cases`)."""
    res = results(res)
    out = {"setup": setup_table(res), "mu": mu_table(res), "abutment": abutment_table(res),
           "distribution": distribution_table(res), "rigid_pads": rigid_pads_table(res),
           "free_disc": free_disc_table(), "material": material_table(res), "slots": slots_table(),
           "slots_variant": slots_variant_table(), "rotation": rotation_table(res)}
    if results_form(res) == "full":
        for name in ("setup", "mu", "abutment", "distribution", "rigid_pads", "material", "rotation"):
            out[name].title += " (full model)"
    return out


def results_form(res) -> str:
    """Coupled-model form (``'reduced'`` or ``'full'``) the case results were computed on."""
    forms = {dict(r.case.options).get("form", CoupledOptions().form)
             for r in res.values()}
    if len(forms) != 1:
        raise ValueError(f"case results mix model forms {sorted(forms)}")
    return forms.pop()


def clear_caches() -> None:
    """Empty the caches of every module of this chapter's tables."""
    for f in (_clear_discs, _clear_rows, _clear_slots):
        f()
