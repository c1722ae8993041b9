"""Chapter 7 replication: the thesis-versus-replication tables of the coupled CEA.

Each function recomputes one group of published Chapter 7 numbers
(``data/ch7_published.csv``) with :mod:`squeal.thesis.coupled` and
:mod:`squeal.thesis.coupled_analysis` and returns a
:class:`squeal.validation.table.ComparisonTable`.  The notebook
``book/ch7_stability.ipynb`` prints them; ``tests/test_verdicts.py`` checks
that every status follows from the rules of :mod:`squeal.validation.table`.

Which of our unstable modes is thesis mode A, B, ...?
    The letters are the thesis's labels of unstable modes.  Our unstable
    *episodes* (one unstable mode followed by mode shape over the thesis's
    50 MN/m grid, :func:`squeal.thesis.coupled_analysis.unstable_episodes`) are
    assigned to them one-to-one (Hungarian algorithm) on the cost
    ``|f_o - f_t| / f_t + 0.5 |kc_o - kc_t| / 550 MN/m`` (mid-points of the
    unstable frequency and K_c ranges), allowed only if the frequencies differ
    by less than ``MATCH_FREQ_GATE`` (8 %) and only for significant episodes
    (max sigma/2pi >= ``SIGNIFICANT_SIGMA_ANSYS`` = 10 1/s; the thesis's
    letters name modes with real parts of 13 and more).  A thesis mode with no allowed
    episode has no counterpart: its existence row says so, every published
    number of it is ``differs`` (no counterpart), and where a nearest mode
    means something (frequencies, real parts, diametral order) our
    nearest-frequency eigenvalue at the thesis's K_c is shown beside it as a
    stand-in row, not counted.

Tolerances: the kinds of ``data/tolerances.csv`` (:func:`squeal.validation.tolerances`,
where each is justified): ``kc_grid`` (one 50 MN/m step of the thesis's grid;
ours on the same grid), ``freq_coupled`` (3 %), ``real_part`` (25 %, at least
5 1/s), ``count`` and ``diametral_order`` (any other count or order differs),
``node_spacing``, ``phase``, ``claim``, and for the set-up ``printed_half_digit``
and ``freq_component``.

Real parts: the thesis prints ANSYS output, most likely ``sigma / 2 pi``; each
maximum real part is compared both as ``sigma / 2 pi`` and as ``sigma``.

The tables live in sibling modules, one per section (this module gathers them
and the set-up rows): :mod:`~squeal.chapters.ch7.rows` (the row makers),
:mod:`~squeal.chapters.ch7.splane` (§7.3.1), :mod:`~squeal.chapters.ch7.ranges`
(Table 7.1, §7.3.2), :mod:`~squeal.chapters.ch7.support` (§9.1 (v)),
:mod:`~squeal.chapters.ch7.shapes` (§7.3.3, §7.4), :mod:`~squeal.chapters.ch7.phases`
(Table 7.2); the episodes and their letters come from :mod:`squeal.thesis.matching`.
"""

from __future__ import annotations

import numpy as np

from squeal.chapters.caching import disk_cached
from squeal.chapters.ch7.phases import PHASE_GRID_MN, PHASE_KC_MN, phase_table, thesis_phase_folds
from squeal.chapters.ch7.ranges import (
    family_table,
    largest_growth,
    support_table,
    support_trend,
    table_7_1,
    thesis_boxes,
)
from squeal.chapters.ch7.rows import MATCH_FREQ_GATE, SIGNIFICANT_SIGMA_ANSYS, published7, published_row, six_figures
from squeal.chapters.ch7.shapes import shapes_table, unstable_mode, unstable_point
from squeal.chapters.ch7.splane import splane_table
from squeal.chapters.ch7.support import (
    SUPPORT_MODELS,
    clear_caches,
    mesh_verdict_table,
    support_by_model,
    support_sentence,
)
from squeal.thesis import coupled_analysis as ca
from squeal.thesis.components import disc_model
from squeal.thesis.forms import FORMS, check_form, form_from_alias
from squeal.thesis.matching import letters_on, match_flags, mode_matches, thesis_episodes, thesis_sweep
from squeal.validation.table import ComparisonTable, compare, row

__all__ = [
    "MATCH_FREQ_GATE",
    "SIGNIFICANT_SIGMA_ANSYS",
    "thesis_sweep",
    "thesis_episodes",
    "match_flags",
    "letters_on",
    "largest_growth",
    "support_trend",
    "support_sentence",
    "mesh_verdict_table",
    "support_by_model",
    "SUPPORT_MODELS",
    "FORMS",
    "thesis_boxes",
    "clear_caches",
    "mode_matches",
    "splane_table",
    "table_7_1",
    "support_table",
    "shapes_table",
    "phase_table",
    "unstable_point",
    "unstable_mode",
    "family_table",
    "thesis_phase_folds",
    "PHASE_KC_MN",
    "PHASE_GRID_MN",
    "setup_table",
    "all_tables",
]


# ----------------------------------------------------------------------------- setup
#: One unit of the last printed digit of the §7.2 line pressures (0.1 and 1.2 MPa): 0.1 MPa, in bar.
_PRINTED_PRESSURE_UNIT_BAR = 1.0


def setup_table() -> ComparisonTable:
    """§7.2: the K_c range as line pressure (Ch 6 relation) and the free-disc frequencies of §7.3.1."""
    rows = []
    for key, kc in (("p_at_kc_first", 50e6), ("p_at_kc_last", 600e6)):
        v, src = published7(key)
        for how, q, why in (("gw", "exact GW, Ch 6", "inverse of squeal.thesis_contact_stiffness"),
                            ("eq6.49", "eq 6.49 line", "K_c / 47.221 MN/m per bar")):
            rows.append(row("printed_half_digit", f"line pressure at {kc / 1e6:g} MN/m ({q})", v,
                            six_figures(ca.line_pressure_bar(kc, how), 4), source=src, unit="bar",
                            scale=_PRINTED_PRESSURE_UNIT_BAR,
                            reason={"*": f"{why}; tolerance half a unit of the printed 0.1 / 1.2 MPa"}))
    d = disc_model()
    f = d.natural_frequencies(0, 14000)
    o = d.diametral_orders(0, 14000)
    for n in (6, 7, 8):
        rows.append(published_row("freq_component", f"disc {n}th diametral frequency (inner edge pinned)", f"disc_{n}d_hz",
                       float(np.mean(f[o == n])),
                       {"*": "our disc model of Ch 4 (deck SUBDISC, full shell DOFs)"}, "Hz"))
    return compare("Sec 7.2-7.3.1: set-up numbers", rows)


@disk_cached()
def all_tables(form: str = None, *, components: str = None) -> dict[str, ComparisonTable]:
    """Every Chapter 7 comparison table, by name, on the ``form`` of the coupled model.

    Parameters
    ----------
    form : {'reduced', 'full'}
        ``'reduced'`` (the as-run model, primary, the default) titles the tables
        as they are; ``'full'`` adds "(full model)" to each title
        (:data:`squeal.thesis.forms.FORMS`).
    components : str, optional
        Deprecated name of ``form`` (FutureWarning).

    Returns
    -------
    dict of str to ComparisonTable
        setup, splane, table_7_1, support, shapes, phase.

    Raises
    ------
    ValueError
        ``form`` not one of :data:`FORMS`.
    """
    form = check_form(form_from_alias(form, components))
    out = {"setup": setup_table(), "splane": splane_table(form), "table_7_1": table_7_1(form),
           "support": support_table(form), "shapes": shapes_table(form), "phase": phase_table(form)}
    if form == "full":
        for t in out.values():
            t.title += " (full model)"
    return out
