r"""Checks of scalar and array arguments: real numbers, integers, choices, flags, bands.

The dialect of :mod:`squeal.io.checks`: a wrong *type* (a string, ``None``, a
bool or a complex number where a real number is expected) raises
:class:`TypeError`; a wrong *value* (NaN / inf, outside the hard range, an
implausible magnitude without ``allow_extreme=True``) raises :class:`ValueError`.
Every message starts with the parameter's name and states the valid range.
"""

from __future__ import annotations

import math
import numbers

import numpy as np

__all__ = ["real", "reals", "positive", "integer", "choice", "flag", "band", "like_input"]

_INF = math.inf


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


def positive(name, value, unit="", **kwargs) -> np.ndarray:
    """Check a real scalar or array whose every entry is finite and > 0; return a float ndarray.

    Shorthand for ``reals(name, value, 0.0, unit=unit, lo_open=True, **kwargs)``
    (a scalar gives a 0-d array; :func:`like_input` turns a result back into a float).

    Parameters
    ----------
    name : str
        The parameter's name (it starts every message).
    value : float or array_like
        The value to check.
    unit : str
        Unit shown in the messages.
    **kwargs
        Further options of :func:`reals` (``plausible``, ``hint``, ``ndim``, ...).

    Returns
    -------
    ndarray
        ``value`` as floats (0-d for a scalar).

    Raises
    ------
    TypeError
        Not numeric (a string, None, a bool, complex).
    ValueError
        Empty, NaN / inf, or an entry <= 0.

    Examples
    --------
    >>> positive("rms", 1.1e-5, "m")
    array(1.1e-05)
    >>> positive("rms", [1e-6, 0.0], "m")
    Traceback (most recent call last):
    ...
    ValueError: rms must be > 0 m, got 0
    """
    return reals(name, value, 0.0, unit=unit, lo_open=True, **kwargs)


def like_input(result, value):
    """``result`` as a Python float when the checked input ``value`` was a scalar, else as it is.

    The counterpart of :func:`reals` / :func:`positive`, which turn a scalar into a
    0-d array: a function of a scalar returns a float, a function of an array an array.

    Parameters
    ----------
    result : float or ndarray
        The computed result (a 0-d or size-1 array for a scalar input).
    value : object
        The caller's original input (before checking).

    Returns
    -------
    float or ndarray

    Examples
    --------
    >>> like_input(np.asarray(2.5), 1.0)
    2.5
    >>> like_input(np.array([2.5]), [1.0])
    array([2.5])
    """
    return float(result) if np.ndim(value) == 0 else result
