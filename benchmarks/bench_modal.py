"""Benchmark of the Chapter 4 modal solves (thesis Table 4.1: 74.56 s CPU for the simplified disc).

Call :func:`bench_modal` (e.g. from ``benchmarks/run.py``) or run this file.
Each entry is the median wall time of repeated runs on fresh models (no
cache), with the problem size:

* the thesis disc (SUBDISC, 1980 free DOFs): assembly, and the sparse
  shift-invert solve of every mode in 1-14 kHz;
* its Guyan reduction onto the 300 UZ masters (the thesis's reduced
  Householder analogue), reduction + dense eigen-solve;
* the q = 4 refined disc (240 x 20 shells), the converged-mesh study's finest;
* the inboard pad (SUBPAD1, 789 DOFs): assembly, full solve, Guyan onto the
  247 deck masters.

BLAS threads: set ``OPENBLAS_NUM_THREADS=1`` before starting Python on a
shared machine (the Makefile does).
"""

from __future__ import annotations

import pandas as pd
from timing import median_time  # noqa: E402  (benchmarks/timing.py)

from squeal.chapters.ch4.tables import REFINEMENTS, refined_radii
from squeal.thesis.components import disc_model, pad_model

__all__ = ["bench_modal"]

_BAND = (1000.0, 14000.0)



def bench_modal(repeats: int = 5, fine_repeats: int = 1) -> pd.DataFrame:
    """Median times (s) of the disc and pad modal solves and their Guyan reductions.

    Parameters
    ----------
    repeats : int
        Runs per entry (median reported).
    fine_repeats : int
        Runs of the refined disc (a few seconds each).

    Returns
    -------
    pandas.DataFrame
        Index: solve; columns ``dof`` (size of the eigenproblem), ``n_modes``
        (modes found in the band), ``seconds`` (median), ``thesis_cpu_s``
        (Table 4.1 where it applies).
    """
    rows = []

    t, d = median_time(disc_model, repeats)
    rows.append(dict(solve="disc: build + assemble", dof=d.n_dof, n_modes=0, seconds=t))
    t, m = median_time(lambda: disc_model().modes(*_BAND), repeats)
    rows.append(dict(solve="disc: full solve 1-14 kHz (incl. build)", dof=d.n_dof, n_modes=len(m),
                     seconds=t, thesis_cpu_s=74.56))

    def disc_guyan():
        dd = disc_model()
        return dd.guyan_modes(dd.master_dofs(), *_BAND)
    t, g = median_time(disc_guyan, repeats)
    rows.append(dict(solve="disc: Guyan onto 300 UZ masters + dense solve (incl. build)",
                     dof=int(disc_model().master_index(disc_model().master_dofs()).size), n_modes=len(g), seconds=t, thesis_cpu_s=74.56))

    q = REFINEMENTS[-1]

    def fine():
        return disc_model(radii_m=refined_radii(q), n_segments=60 * q)
    t, fd = median_time(lambda: fine().modes(1000.0, 11500.0), fine_repeats)
    rows.append(dict(solve=f"disc q={q} ({60 * q} x {5 * q} shells): solve 1-11.5 kHz (incl. build)",
                     dof=fine().n_dof, n_modes=len(fd), seconds=t))

    t, p = median_time(pad_model, repeats)
    rows.append(dict(solve="pad: build + assemble", dof=p.n_dof, n_modes=0, seconds=t))
    t, pm = median_time(lambda: pad_model().modes(*_BAND), repeats)
    rows.append(dict(solve="pad: full solve 1-14 kHz (incl. build)", dof=p.n_dof, n_modes=len(pm),
                     seconds=t))

    def pad_guyan():
        pp = pad_model()
        return pp.guyan_modes(pp.master_dofs(), *_BAND)
    t, pg = median_time(pad_guyan, repeats)
    rows.append(dict(solve="pad: Guyan onto 247 deck masters + dense solve (incl. build)",
                     dof=int(p.master_index(p.master_dofs()).size), n_modes=len(pg), seconds=t))
    return pd.DataFrame(rows).set_index("solve")


if __name__ == "__main__":
    pd.set_option("display.width", 160)
    print(bench_modal().to_string(float_format=lambda x: f"{x:.4g}"))
