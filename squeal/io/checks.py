r"""Input checks shared by every public entry point (the lowest layer: any module may use them).

One set of rules for the whole package, so that a bad argument fails at the
entry point, before any work, with a message that names the parameter, the
expected type and the valid range:

* a string, ``None``, a bool or a complex number where a real number is
  expected raises :class:`TypeError` (ints and numpy scalars are accepted);
* NaN or infinity raises :class:`ValueError`;
* a value outside the hard range (where the model has no meaning: a negative
  stiffness, mu >= 1, a Poisson ratio >= 0.5) raises :class:`ValueError`
  giving the range;
* a value that is possible but physically implausible for a disc brake --
  most often a unit slip (350 for 350 MN/m) -- raises :class:`ValueError`
  saying what was probably meant, unless the caller passes
  ``allow_extreme=True``;
* a model whose estimated memory exceeds what the machine has free is
  refused before anything is allocated (:func:`memory_guard`).

The plausible ranges of the physical quantities are one table,
:data:`QUANTITIES` (each with its reason); :func:`quantity` applies it.

Examples
--------
>>> real("mu", 0.4, 0.0, 1.0, hi_open=True)
0.4
>>> quantity("contact_stiffness", "kc", 350e6)
350000000.0
>>> quantity("contact_stiffness", "kc", 350)
Traceback (most recent call last):
...
ValueError: kc = 350 N/m is below the plausible 1e+06 N/m: probably MN/m given as N/m (350 MN/m is 3.5e+08 N/m); pass allow_extreme=True if you mean it
"""

from __future__ import annotations

import math
import numbers
import os
from typing import NamedTuple

import numpy as np

__all__ = [
    "Quantity",
    "QUANTITIES",
    "real",
    "reals",
    "integer",
    "choice",
    "flag",
    "band",
    "quantity",
    "available_memory_bytes",
    "memory_guard",
    "factor_fill",
    "model_memory_bytes",
    "model_memory_guard",
    "points_guard",
    "MAX_POINTS",
]

_INF = math.inf


class Quantity(NamedTuple):
    """Hard range, plausible range and unit-slip hints of one physical quantity.

    ``lo``/``hi`` (open ends as flagged) is the range where the model has a
    meaning; ``plausible`` the range of real disc brakes, outside which the
    value is refused unless ``allow_extreme=True``; ``zero_ok``: exactly 0 is
    plausible (e.g. no spring); ``hints``: what a value below / above the
    plausible range probably meant; ``why``: the reason for the thresholds.
    """

    unit: str
    lo: float
    hi: float
    lo_open: bool
    hi_open: bool
    plausible: tuple
    zero_ok: bool
    hints: tuple
    why: str


#: The plausibility table (SI units unless the unit says otherwise).
QUANTITIES = {
    "contact_stiffness": Quantity(
        "N/m", 0.0, _INF, False, True, (1e6, 1e11), True,
        ("probably MN/m given as N/m ({v:g} MN/m is {v_mega:.3g} N/m)",
         "above 100 GN/m: probably N/mm or kN/m mixed up with N/m"),
        "thesis K_c 50-600 MN/m (§7.3.1) and about 47 MN/m per bar (eq 6.49): 1 MN/m is a fiftieth "
        "of the smallest value, 1e11 N/m 200 bar of line pressure 10x over"),
    "spring_stiffness": Quantity(
        "N/m", 0.0, _INF, False, True, (1e3, 1e12), True,
        ("probably MN/m given as N/m ({v:g} MN/m is {v_mega:.3g} N/m)",
         "above 1e12 N/m: a rigid link is better modelled by a constraint"),
        "supports 2.4-240 MN/m (§7.3.2), abutments 1.2 kN/m-1.2 GN/m per node (§8.4): "
        "the plausible range covers every thesis value with a factor 1000 to spare"),
    "force": Quantity(
        "N", 0.0, _INF, True, True, (1.0, 1e5), False,
        ("below 1 N: probably kN given as N", "above 100 kN: probably the force is in another unit"),
        "the thesis's pad load 1734.9 N at 10 bar (deck FTOT); 100 kN is about 580 bar"),
    "pressure_bar": Quantity(
        "bar", 0.0, _INF, True, True, (0.0, 200.0), False,
        ("", "probably Pa or kPa given as bar (10 bar = 1e6 Pa = 1000 kPa)"),
        "brake line pressures stay below about 200 bar (the thesis: 1-10 bar, §5.4.1)"),
    "friction": Quantity(
        "", 0.0, 1.0, False, True, (0.0, 1.0), True, ("", ""),
        "mu >= 1 is outside the sliding-friction model (thesis: 0-0.7, §8.3)"),
    "poisson": Quantity(
        "", -1.0, 0.5, True, True, (0.0, 0.5), True,
        ("a negative Poisson ratio is possible but unusual for brake materials", ""),
        "thermodynamic bounds -1 < nu < 0.5; brake materials 0.2-0.35"),
    "modulus": Quantity(
        "Pa", 0.0, _INF, True, True, (1e8, 1e12), False,
        ("probably MPa or GPa given as Pa (120 GPa is 1.2e11 Pa)",
         "above 1000 GPa: no engineering material; a 'rigid' body needs allow_extreme=True"),
        "friction materials about 1-10 GPa (§5.4.4, Table 6.2), irons and steels 100-210 GPa"),
    "density": Quantity(
        "kg/m^3", 0.0, _INF, True, True, (500.0, 25000.0), False,
        ("probably g/cm^3 given as kg/m^3 (7.52 g/cm^3 is 7520 kg/m^3)",
         "above 25 000 kg/m^3: denser than any metal; probably another unit"),
        "friction material 2500, grey iron 7520, steel 7725 kg/m^3 (decks); osmium is 22 600"),
    "thickness": Quantity(
        "m", 0.0, _INF, True, True, (1e-4, 0.1), False,
        ("below 0.1 mm: probably the value is in another unit",
         "probably mm given as m (10.2 mm is 0.0102 m)"),
        "the thesis disc is 8.3 / 10.2 mm thick (deck); a disc thicker than 0.1 m is no brake disc"),
    "radius": Quantity(
        "m", 0.0, _INF, True, True, (0.005, 1.0), False,
        ("below 5 mm: probably the value is in another unit", "probably mm given as m (120 mm is 0.12 m)"),
        "the thesis disc spans 68-120 mm; brake discs are below 1 m in radius"),
    "roughness": Quantity(
        "m", 0.0, _INF, True, True, (1e-8, 1e-3), False,
        ("below 10 nm: probably the value is in another unit",
         "probably um given as m (11.384 um is 1.1384e-5 m)"),
        "rms roughness of pad and disc 11-52 um (Table 6.1, Table 6.4)"),
    "frequency": Quantity(
        "Hz", 0.0, _INF, False, True, (0.0, 1e6), True, ("", "above 1 MHz: probably rad/s or another unit"),
        "squeal lies in the audible range (thesis band 2-11 kHz)"),
}


# ----------------------------------------------------------------------------- scalars
def _type_error(name, value, expected):
    return TypeError(f"{name} must be {expected}, got {type(value).__name__} {value!r}")


def _as_float(name, value, unit=""):
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        if isinstance(value, np.ndarray) and value.ndim == 0 and value.dtype.kind in "iuf":
            value = value.item()
        else:
            raise _type_error(name, value, f"a real number{(' (' + unit + ')') if unit else ''}")
    return float(value)


def _range_text(lo, hi, lo_open, hi_open, unit):
    """``'be > 0 N'``, ``'be <= 1'`` or ``'lie in [0, 1)'`` for a one- or two-sided range."""
    u = f" {unit}" if unit else ""
    if hi == _INF:
        return f"be {'>' if lo_open else '>='} {lo:g}{u}"
    if lo == -_INF:
        return f"be {'<' if hi_open else '<='} {hi:g}{u}"
    return f"lie in {'(' if lo_open else '['}{lo:g}, {hi:g}{')' if hi_open else ']'}{u}"


def _fmt(v):
    return f"{v:g}" if np.ndim(v) == 0 else f"{np.asarray(v).tolist()!r}"


def real(name, value, lo=-_INF, hi=_INF, unit="", *, lo_open=False, hi_open=False, plausible=None,
         hint=None, allow_extreme=False, zero_ok=False) -> float:
    """Check a real scalar and return it as ``float``.

    Parameters
    ----------
    name : str
        The parameter's name as the caller knows it (it starts every message).
    value : object
    lo, hi : float
        Hard range (``lo_open`` / ``hi_open``: the end itself excluded).
    unit : str
        Unit shown in the messages.
    plausible : (float, float), optional
        Plausible range; outside it the value is refused unless
        ``allow_extreme`` (``zero_ok``: exactly 0 is always plausible).
    hint : str or (str, str), optional
        What a value below (first) / above (second) the plausible range
        probably meant; ``{v}`` and ``{v_mega}`` (= v * 1e6) are filled in.

    Raises
    ------
    TypeError
        ``value`` is not a real number (str, None, bool, complex, array).
    ValueError
        NaN / inf, outside ``[lo, hi]``, or implausible without ``allow_extreme``.

    Examples
    --------
    >>> real("pressure_bar", "10", 0.0)
    Traceback (most recent call last):
    ...
    TypeError: pressure_bar must be a real number, got str '10'
    """
    v = _as_float(name, value, unit)
    _check_range(name, np.asarray(v), lo, hi, unit, lo_open, hi_open, plausible, hint, allow_extreme,
                 zero_ok)
    return v


def _check_range(name, a, lo, hi, unit, lo_open, hi_open, plausible, hint, allow_extreme, zero_ok):
    u = f" {unit}" if unit else ""
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{name} must be finite{(' (' + unit + ')') if unit else ''}, got {_fmt(a)}")
    below = a <= lo if lo_open else a < lo
    above = a >= hi if hi_open else a > hi
    if np.any(below | above):
        bad = a[below | above] if a.ndim else a
        raise ValueError(f"{name} must {_range_text(lo, hi, lo_open, hi_open, unit)}, got "
                         f"{_fmt(bad.ravel()[0] if a.ndim else bad)}")
    if plausible is None or allow_extreme:
        return
    plo, phi = plausible
    test = a[a != 0] if zero_ok else a.ravel()
    hints = (hint, hint) if isinstance(hint, str) or hint is None else tuple(hint)
    for side, sel in ((0, test < plo), (1, test > phi)):
        if np.any(sel):
            v = float(test[sel][0])
            where = f"below the plausible {plo:g}{u}" if side == 0 else f"above the plausible {phi:g}{u}"
            h = (hints[side] or "").format(v=v, v_mega=v * 1e6)
            raise ValueError(f"{name} = {v:g}{u} is {where}{': ' + h if h else ''}; "
                             "pass allow_extreme=True if you mean it")


def reals(name, value, lo=-_INF, hi=_INF, unit="", *, lo_open=False, hi_open=False, plausible=None,
          hint=None, allow_extreme=False, zero_ok=False, ndim=None, nonempty=True) -> np.ndarray:
    """Check a real scalar or array (list, tuple, ndarray, Series) and return a float ndarray.

    As :func:`real` element by element; ``ndim`` (optional) is the required
    number of dimensions.  A scalar gives a 0-d array.

    Raises
    ------
    TypeError
        Not numeric (strings, None or other objects inside, bools, complex).
    ValueError
        Empty (``nonempty``), wrong ``ndim``, NaN / inf, out of range, implausible.

    Examples
    --------
    >>> reals("radii_m", [0.068, 0.12], 0.0, lo_open=True).tolist()
    [0.068, 0.12]
    """
    if isinstance(value, (str, bytes)) or value is None:
        raise _type_error(name, value, "a real number or an array of them")
    if isinstance(value, numbers.Number) and not isinstance(value, (bool, np.bool_)):
        a = np.asarray(_as_float(name, value, unit))
    else:
        try:
            a = np.asarray(value)
        except Exception as e:  # ragged lists and other non-arrays
            raise _type_error(name, value, "a real number or an array of them") from e
        if a.dtype.kind not in "iuf":
            raise _type_error(name, value, "a real number or an array of real numbers")
        a = a.astype(float)
    if ndim is not None and a.ndim != ndim:
        raise ValueError(f"{name} must be a {ndim}-D array, got shape {a.shape}")
    if nonempty and a.size == 0:
        raise ValueError(f"{name} must not be empty")
    _check_range(name, a, lo, hi, unit, lo_open, hi_open, plausible, hint, allow_extreme, zero_ok)
    return a


def integer(name, value, lo=None, hi=None, unit="") -> int:
    """Check an integer (int or numpy integer, not bool; a float with integral value is refused).

    Raises
    ------
    TypeError
        Not an integer.
    ValueError
        Outside ``[lo, hi]``.

    Examples
    --------
    >>> integer("n_segments", 60, 8)
    60
    """
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (numbers.Integral, np.integer)):
        raise _type_error(name, value, f"an integer{(' (' + unit + ')') if unit else ''}")
    v = int(value)
    if (lo is not None and v < lo) or (hi is not None and v > hi):
        rng = f"[{'-inf' if lo is None else lo}, {'inf' if hi is None else hi}]"
        raise ValueError(f"{name} must be an integer in {rng}, got {v}")
    return v


def choice(name, value, valid):
    """Check that ``value`` is one of ``valid`` (strings compared exactly) and return it.

    Raises
    ------
    TypeError
        ``valid`` holds strings and ``value`` is not a string.
    ValueError
        Not one of ``valid``.

    Examples
    --------
    >>> choice("side", "inboard", ("inboard", "outboard"))
    'inboard'
    """
    valid = tuple(valid)
    if all(isinstance(x, str) for x in valid) and not isinstance(value, str):
        raise _type_error(name, value, f"one of {list(valid)} (a string)")
    if value not in valid:
        raise ValueError(f"{name} must be one of {list(valid)}, got {value!r}")
    return value


def flag(name, value) -> bool:
    """Check a bool (``True`` / ``False`` or a numpy bool) and return it.

    Examples
    --------
    >>> flag("supports", False)
    False
    """
    if not isinstance(value, (bool, np.bool_)):
        raise _type_error(name, value, "True or False")
    return bool(value)


def band(name, value, lo=0.0, hi=_INF, unit="Hz"):
    """Check a band ``(fmin, fmax)`` with ``lo <= fmin < fmax <= hi``; returns two floats.

    Raises
    ------
    TypeError
        Not a pair of real numbers.
    ValueError
        NaN / inf, outside ``[lo, hi]``, reversed or empty (``fmin >= fmax``).

    Examples
    --------
    >>> band("band_hz", (2000, 11000))
    (2000.0, 11000.0)
    >>> band("band_hz", (11000, 2000))
    Traceback (most recent call last):
    ...
    ValueError: band_hz must be (fmin, fmax) with fmin < fmax (Hz), got (11000, 2000): reversed or empty band
    """
    if isinstance(value, (str, bytes)) or not hasattr(value, "__len__") or len(value) != 2:
        raise _type_error(name, value, f"a pair (fmin, fmax) of real numbers ({unit})")
    a = real(f"{name}[0] (fmin)", value[0], lo, hi, unit)
    b = real(f"{name}[1] (fmax)", value[1], lo, hi, unit)
    if not a < b:
        raise ValueError(f"{name} must be (fmin, fmax) with fmin < fmax ({unit}), got "
                         f"({_fmt(value[0])}, {_fmt(value[1])}): reversed or empty band")
    return a, b


def quantity(kind, name, value, *, allow_extreme=False, optional=False, array=False, **kwargs):
    """:func:`real` (or :func:`reals` with ``array=True``) with the ranges of ``QUANTITIES[kind]``.

    ``optional=True`` lets ``None`` (meaning "the default") through unchanged.
    Extra keywords (``ndim``, ``nonempty``) go to :func:`reals`.

    Examples
    --------
    >>> quantity("pressure_bar", "pressure_bar", 1e9)
    Traceback (most recent call last):
    ...
    ValueError: pressure_bar = 1e+09 bar is above the plausible 200 bar: probably Pa or kPa given as bar (10 bar = 1e6 Pa = 1000 kPa); pass allow_extreme=True if you mean it
    """
    if optional and value is None:
        return None
    q = QUANTITIES[kind]
    fn = reals if array else real
    return fn(name, value, q.lo, q.hi, q.unit, lo_open=q.lo_open, hi_open=q.hi_open,
              plausible=q.plausible, hint=q.hints, allow_extreme=allow_extreme, zero_ok=q.zero_ok, **kwargs)


# ----------------------------------------------------------------------------- memory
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
# 'thin_solid': a solid a few bricks thick (a solid brake disc, squeal.brake.hat; fill per n^(4/3)
# measured 17.8-23.0 on hat discs of 11 910-123 345 DOF, 2-4 bricks through the ring,
# benchmarks/bench_hat.py), about half the fill of the chunky plates of 'solid'; but its
# ~400 modes below 33 kHz are solved in sub-bands of at most k_max = 120 (one shifted
# factorisation each): the measured peak of build + basis of the hat brake is 110-161 bytes
# per entry of one disc factorisation (0.53 / 1.96 / 5.71 GB above the interpreter at
# 13 926 / 30 852 / 66 825 DOF), about six factorisations' worth, so N_FACTORS 6 there
# (estimate 2.4 / 1.7 / 1.6x the measured peaks; a direct complex solve afterwards is not
# covered: 1.04 and 3.0 GB at the first two).
_FILL = {"shell": 14.0, "solid": 48.0, "thin_solid": 24.0}
_BASE = {"shell": 5200.0, "solid": 4000.0, "thin_solid": 20000.0}
_KINDS = tuple(_FILL)
#: Bytes per stored factor entry at the peak: 8-byte value, SuperLU's indices and its work
#: arrays grown during the factorisation (measured peak / entries: 25 per factorisation).
_BYTES_PER_ENTRY = 25
#: Factorisations of the largest component alive at the peak (static shift and band top;
#: six on a solid disc, whose band is solved in several shifted pieces, see above).
_N_FACTORS = 2
_N_FACTORS_KIND = {"thin_solid": 6}


def factor_fill(n_dof, kind="shell") -> float:
    """Estimated stored entries of the sparse factors of an ``n_dof`` stiffness matrix.

    ``kind='shell'`` (a 2-D mesh: fill ~ n log2 n), ``'solid'`` (a 3-D brick mesh: fill ~
    n^(4/3), several times more at the same n) or ``'thin_solid'`` (bricks a few layers thick,
    a solid disc: ~ n^(4/3), half the solid constant), constants measured (``_FILL``).
    """
    kind = choice("kind", kind, _KINDS)
    n = max(float(n_dof), 2.0)
    return _FILL[kind] * (n * math.log2(n) if kind == "shell" else n ** (4.0 / 3.0))


def model_memory_bytes(n_dof, kind="shell", *, largest_component=None, n_factors=None) -> float:
    """Estimated peak resident memory (bytes) of building a model and solving its modes or basis.

    ``n_dof * BASE + n_factors * 25 * fill(largest_component)``: the model's share per DOF and the
    sparse factorisations alive at once (fill-in included, :func:`factor_fill`) of its largest
    component (default: the whole model). Calibrated on measured peaks of shell discs and solid
    plates (``benchmarks/bench_memory.py``).
    """
    kind = choice("kind", kind, _KINDS)
    n_factors = _N_FACTORS_KIND.get(kind, _N_FACTORS) if n_factors is None else n_factors
    n = float(n_dof)
    big = n if largest_component is None else float(largest_component)
    return n * _BASE[kind] + n_factors * _BYTES_PER_ENTRY * factor_fill(big, kind)


def model_memory_guard(name, n_dof, kind="shell", *, what="the model", largest_component=None,
                       fraction=0.8, available=None) -> float:
    """Refuse, before building, a model whose estimated peak memory exceeds what is free.

    The estimate is :func:`model_memory_bytes` (fill-in of the factorisation included); it must
    stay below ``fraction`` of :func:`available_memory_bytes` (or of ``available``).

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
    fac = est - n * _BASE[kind]
    free = available_memory_bytes() if available is None else int(available)
    if est > fraction * free:
        raise MemoryError(f"{name}: {what} ({n} DOFs, {kind} mesh) would need about {est / 1e9:.3g} GB "
                          f"at its peak ({fac / 1e9:.3g} GB of it the sparse factorisations), more than "
                          f"{fraction:g} of the {free / 1e9:.3g} GB of memory free; choose a smaller {name}")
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
