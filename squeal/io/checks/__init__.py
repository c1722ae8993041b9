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

Modules
-------
``scalars``     real numbers and arrays of them, integers, choices, flags, bands
``quantities``  the plausibility table and :func:`quantity`
``matrices``    square and symmetric matrices (dense or sparse)
``memory``      memory and size guards, calibrated on measured peaks

Every name is importable from ``squeal.io.checks`` itself.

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

from squeal.io.checks.matrices import square_matrix, symmetric_matrix
from squeal.io.checks.memory import (
    MAX_POINTS,
    available_memory_bytes,
    factor_fill,
    memory_guard,
    model_memory_bytes,
    model_memory_guard,
    points_guard,
)
from squeal.io.checks.quantities import QUANTITIES, Quantity, quantity
from squeal.io.checks.scalars import band, choice, flag, integer, like_input, positive, real, reals

__all__ = [
    "Quantity",
    "QUANTITIES",
    "real",
    "reals",
    "positive",
    "like_input",
    "integer",
    "choice",
    "flag",
    "band",
    "quantity",
    "square_matrix",
    "symmetric_matrix",
    "available_memory_bytes",
    "memory_guard",
    "factor_fill",
    "model_memory_bytes",
    "model_memory_guard",
    "points_guard",
    "MAX_POINTS",
]
