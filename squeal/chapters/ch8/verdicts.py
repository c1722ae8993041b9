"""The Chapter 8 page's verdict lines and mesh verdicts, from the book's one verdict function.

The verdict of each §9.1 claim that Chapter 8 tests is
:func:`squeal.chapters.conclusions.verdict_line` on the Chapter 8 tables: the same function,
claims and rows as the Conclusions page, so the two pages cannot disagree.  The Table 7.1
families the Chapter 8 studies discuss carry their mesh verdict of the Convergence page
(:func:`family_mesh_verdicts`).
"""

from __future__ import annotations

import pandas as pd

from squeal.chapters import conclusions as cc
from squeal.chapters import verdicts as vb
from squeal.chapters.beyond import convergence as cv
from squeal.chapters.causes import MESH_LEVELS, MESH_WITH_PADS, family_verdicts
from squeal.io import checks

__all__ = ["CH8_CLAIMS", "verdict_lines", "verdict_box", "family_mesh_verdicts", "submit_mesh_verdicts", "mesh_of"]

#: The claims the Chapter 8 page tests, by section (refs of :data:`squeal.chapters.conclusions.CONCLUSIONS`).
CH8_CLAIMS = {"mu": ("§9.1 (ix)",), "abutment": ("§9.1 (xi)",), "distribution": ("§9.1 (x)",),
              "rigid_pads": ("§9.1 (xii)",), "material": ("§9.1 (xiii)",),
              "rotation": ("§9.1 (xiv) a", "§9.1 (xiv) b", "§9.1 (xv)", "§9.1 (xvi)")}


def family_mesh_verdicts(executor=None) -> pd.DataFrame:
    """Each Table 7.1 family's mesh verdict on the Convergence page's ladder (``letter, verdict, rests_on, finest``).

    ``executor`` runs the ladder in a worker (it takes about a minute); the result is a
    fresh DataFrame either way.
    """
    args = (24.0, MESH_LEVELS, MESH_WITH_PADS)
    if executor is None:
        return cv.mesh_verdicts(*args).copy()
    return executor.submit(cv.mesh_verdicts, *args).result()


def submit_mesh_verdicts(executor):
    """Start :func:`family_mesh_verdicts` on ``executor``; a future of the DataFrame."""
    return executor.submit(cv.mesh_verdicts, 24.0, MESH_LEVELS, MESH_WITH_PADS)


def mesh_of(mesh: pd.DataFrame, letters: str) -> str:
    """``'C: ambiguous, F: artefact'`` for the ``letters`` a section discusses.

    A letter the Convergence page does not follow (no unstable counterpart in the Ch 7
    as-run model) reads ``'not followed'``.
    """
    v = family_verdicts(mesh)
    return ", ".join(f"{x}: {v[x][0] if x in v else 'not followed'}" for x in letters)


def verdict_lines(tables: dict, section: str, mesh: pd.DataFrame | None = None) -> str:
    """The verdict lines of one section's claims (``section``: a key of :data:`CH8_CLAIMS`).

    ``tables``: the Chapter 8 tables (:func:`squeal.chapters.ch8.tables.all_tables`); the
    claims whose evidence lies in Chapter 8 only are all in them.
    """
    checks.choice("section", section, sorted(CH8_CLAIMS))
    m = {} if mesh is None else family_verdicts(mesh)
    return "\n".join(cc.verdict_line(cc.claim(ref), {8: tables}, m) for ref in CH8_CLAIMS[section])


def verdict_box(res: dict, mesh: pd.DataFrame) -> vb.VerdictBox:
    """The verdict box that opens the Chapter 8 page (:func:`squeal.chapters.verdicts.verdict_box`).

    ``res``: the case results (:func:`squeal.chapters.ch8.studies.run_cases`); only the
    tables the box reads are built from them. ``mesh``: :func:`family_mesh_verdicts`.
    """
    return vb.verdict_box(8, vb.box_tables(8, res), family_verdicts(mesh))
