"""The plausibility table of the physical quantities (:data:`QUANTITIES`) and :func:`quantity`.

Each quantity has a hard range (where the model has a meaning), a plausible
range (real disc brakes; outside it a value is refused as a probable unit slip
unless ``allow_extreme=True``) and the reason for the thresholds.
"""

from __future__ import annotations

import math
from typing import NamedTuple

from squeal.io.checks.scalars import real, reals

__all__ = ["Quantity", "QUANTITIES", "quantity"]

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
