"""Memory and size guards: refuse, before anything is allocated, work the machine cannot hold.

The estimates are calibrated on measured peaks (``benchmarks/bench_memory.py``;
the measured values are quoted next to the constants below).
"""

from __future__ import annotations

import math
import os

from squeal.io.checks.scalars import choice

__all__ = ["available_memory_bytes", "memory_guard", "factor_fill", "model_memory_bytes",
           "model_memory_guard", "points_guard", "MAX_POINTS"]


def available_memory_bytes() -> int:
    """Memory the machine can still give, bytes: ``MemAvailable`` (Linux), else free pages.

    Read at each call (``/proc/meminfo`` or :func:`os.sysconf`), capped by a
    cgroup v2 ``memory.max`` when one is set.
    """
    avail = None
    try:
        with open("/proc/meminfo", encoding="ascii") as f:
            for line in f:
                if line.startswith("MemAvailable:"):
                    avail = int(line.split()[1]) * 1024
                    break
    except OSError:
        pass
    if avail is None:
        try:
            avail = os.sysconf("SC_AVPHYS_PAGES") * os.sysconf("SC_PAGE_SIZE")
        except (ValueError, OSError, AttributeError):
            return 2**63 - 1
    try:
        with open("/sys/fs/cgroup/memory.max", encoding="ascii") as f:
            lim = f.read().strip()
        with open("/sys/fs/cgroup/memory.current", encoding="ascii") as f:
            cur = int(f.read().strip())
        if lim != "max":
            avail = min(avail, int(lim) - cur)
    except (OSError, ValueError):
        pass
    return int(avail)


def memory_guard(name, n_dof, bytes_per_dof, *, what="the model", fraction=0.8, available=None) -> int:
    """Refuse, before allocating, work whose estimated memory exceeds what is free.

    The estimate is ``n_dof * bytes_per_dof`` (the caller states the per-DOF
    cost, measured); it must stay below ``fraction`` of
    :func:`available_memory_bytes` (or of ``available``).  Returns the estimate.

    Raises
    ------
    MemoryError
        With the estimate, the memory free and the parameter to change.

    Examples
    --------
    >>> memory_guard("n_segments", 10_000, 10_000, available=1e9)
    100000000
    >>> memory_guard("n_segments", 3_300_000, 10_000, available=1e9)
    Traceback (most recent call last):
    ...
    MemoryError: n_segments: the model would need about 33 GB (3300000 DOFs x 10 kB), more than 0.8 of the 1 GB of memory free; choose a smaller n_segments
    """
    n = int(n_dof)
    est = n * int(bytes_per_dof)
    free = available_memory_bytes() if available is None else int(available)
    if est > fraction * free:
        raise MemoryError(f"{name}: {what} would need about {est / 1e9:.3g} GB ({n} DOFs x "
                          f"{bytes_per_dof / 1e3:.3g} kB), more than {fraction:g} of the "
                          f"{free / 1e9:.3g} GB of memory free; choose a smaller {name}")
    return est


# Calibration of the peak-memory estimate (benchmarks/bench_memory.py, a fresh process per size,
# peak ru_maxrss above the interpreter's; see model_memory_bytes). FILL: stored entries of the
# SuperLU factors (L + U, symmetric mode, minimum degree on A + A^T) per n log2 n on a shell
# mesh or per n^(4/3) on a solid one; measured: shell discs 4.9 (the deck's radii, n_segments
# 250-1000: a strip, fill nearly linear) to 13.6 (the disc refined x8 both ways, 58 560 DOF);
# solid plates (box_brick_mesh, 16 x 16 x 4 to 32 x 32 x 8 elements, 4 080-28 512 DOF) 29-48
# (growing faster than n^(4/3) there: minimum degree is not nested dissection).
# The upper values are used (an estimate that errs high by at most 2.8x on strip discs). BASE:
# the rest of the peak per DOF (matrices, element work arrays, mode and Lanczos vectors).
# 'thin_solid': a solid a few bricks thick (a solid brake disc, squeal.brake.hat), factorised in
# METIS's nested-dissection order from 10 000 DOF (squeal.solve.modal.ordering): fill per n^(4/3)
# measured 13.4 / 12.1 / 11.3 / 11.2 on hat discs of 11 910 / 26 100 / 57 465 / 275 370 DOF (2
# bricks through the ring; 17.8-23.0 with minimum degree), so 14. One large factorisation is
# alive at a time (the band top's is made first and dropped once its Sturm count is read; the
# count's copy of U is transient), and the ~400 dense basis columns (modes, modal-force columns,
# their static solves, residual vectors) dominate: measured peak of build + basis + sweep above
# the interpreter (benchmarks/bench_hat.py, idle machine, 10^9 bytes) 0.48 / 0.85 / 1.95 / 8.32 GB
# at 13 926 / 30 852 / 66 825 / 308 778 DOF; 0.15 GB + 24 kB per DOF + 10 bytes per estimated
# factor entry gives 0.52 / 1.00 / 2.06 / 10.1 GB (1.06-1.21x the measured). A direct complex
# solve afterwards is not covered: 0.96 / 2.16 / 12.4 GB at the last three.
_FILL = {"shell": 14.0, "solid": 48.0, "thin_solid": 14.0}
_BASE = {"shell": 5200.0, "solid": 4000.0, "thin_solid": 24000.0}
_KINDS = tuple(_FILL)
#: Bytes per estimated factor entry at the peak.  Shells and chunky solids (bench_memory.py):
#: 2 factorisations alive at 25 bytes per entry (8-byte value, SuperLU's indices and its work
#: arrays grown during the factorisation); 'thin_solid': 10 (above).
_FACTOR_BYTES = {"shell": 50.0, "solid": 50.0, "thin_solid": 10.0}
#: Fixed part of the peak (bytes): 'thin_solid' 0.15 GB (above); 0 for the others.
_FIXED = {"shell": 0.0, "solid": 0.0, "thin_solid": 1.5e8}


def factor_fill(n_dof, kind="shell") -> float:
    """Estimated stored entries of the sparse factors of an ``n_dof`` stiffness matrix.

    ``kind='shell'`` (a 2-D mesh: fill ~ n log2 n), ``'solid'`` (a 3-D brick mesh: fill ~
    n^(4/3), several times more at the same n) or ``'thin_solid'`` (bricks a few layers thick,
    a solid disc: ~ n^(4/3), half the solid constant), constants measured (``_FILL``).
    """
    kind = choice("kind", kind, _KINDS)
    n = max(float(n_dof), 2.0)
    return _FILL[kind] * (n * math.log2(n) if kind == "shell" else n ** (4.0 / 3.0))


def model_memory_bytes(n_dof, kind="shell", *, largest_component=None) -> float:
    """Estimated peak resident memory (bytes) of building a model and solving its modes or basis.

    ``FIXED + n_dof * BASE + FACTOR_BYTES * fill(largest_component)``: the model's share per DOF
    and the sparse factorisations alive at once (fill-in included, :func:`factor_fill`) of its
    largest component (default: the whole model), constants per ``kind`` calibrated on measured
    peaks of shell discs and solid plates (``benchmarks/bench_memory.py``) and of hat-disc brakes
    (``'thin_solid'``, ``benchmarks/bench_hat.py``).
    """
    kind = choice("kind", kind, _KINDS)
    n = float(n_dof)
    big = n if largest_component is None else float(largest_component)
    return _FIXED[kind] + n * _BASE[kind] + _FACTOR_BYTES[kind] * factor_fill(big, kind)


def model_memory_guard(name, n_dof, kind="shell", *, what="the model", largest_component=None,
                       fraction=0.8, available=None, advice=None) -> float:
    """Refuse, before building, a model whose estimated peak memory exceeds what is free.

    The estimate is :func:`model_memory_bytes` (fill-in of the factorisation included); it must
    stay below ``fraction`` of :func:`available_memory_bytes` (or of ``available``).
    ``advice`` ends the message (default ``"choose a smaller <name>"``; a mesh size, where
    larger means fewer DOFs, says so).

    Raises
    ------
    MemoryError
        Naming ``name``, with the estimate (and its factorisation part) and the memory free.

    Examples
    --------
    >>> model_memory_guard("n_segments", 10_000, "shell", available=8e9) < 1e9
    True
    >>> model_memory_guard("n", 250_000, "solid", available=1e9)
    Traceback (most recent call last):
    ...
    MemoryError: n: the model (250000 DOFs, solid mesh) would need about 38.8 GB at its peak (37.8 GB of it the sparse factorisations), more than 0.8 of the 1 GB of memory free; choose a smaller n
    """
    n = int(n_dof)
    est = model_memory_bytes(n, kind, largest_component=largest_component)
    fac = est - n * _BASE[kind] - _FIXED[kind]
    free = available_memory_bytes() if available is None else int(available)
    if est > fraction * free:
        raise MemoryError(f"{name}: {what} ({n} DOFs, {kind} mesh) would need about {est / 1e9:.3g} GB "
                          f"at its peak ({fac / 1e9:.3g} GB of it the sparse factorisations), more than "
                          f"{fraction:g} of the {free / 1e9:.3g} GB of memory free; "
                          f"{advice or f'choose a smaller {name}'}")
    return est


#: Most points a sweep or table accepts (a parameter grid, a stiffness table): past it the run
#: is a typo (a step of 1 for 10) rather than a study.
MAX_POINTS = 100_000


def points_guard(name, n_points, *, bytes_per_point=0, max_points=MAX_POINTS, available=None) -> int:
    """Refuse a sweep or table of more than ``max_points`` points, or of more memory than is free.

    Raises
    ------
    ValueError
        Naming ``name``, with the number of points and the limit.
    MemoryError
        When ``n_points * bytes_per_point`` exceeds 0.8 of the memory free.

    Examples
    --------
    >>> points_guard("pressure", 100)
    100
    >>> points_guard("pressure", 99_999_901)
    Traceback (most recent call last):
    ...
    ValueError: pressure: 99999901 points, more than the 100000 a sweep or table accepts; use a coarser step or a shorter range
    """
    n = int(n_points)
    if n > max_points:
        raise ValueError(f"{name}: {n} points, more than the {max_points} a sweep or table accepts; "
                         "use a coarser step or a shorter range")
    if bytes_per_point:
        memory_guard(name, n, bytes_per_point, what=f"a table of {n} points", available=available)
    return n
