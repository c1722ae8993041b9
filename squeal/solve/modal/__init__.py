r"""Real eigenproblems, Guyan reduction and mode classification (thesis Ch 4).

Eigenproblem (:mod:`~squeal.solve.modal.band`)
    ``K phi = omega^2 M phi``, K and M symmetric positive semi-definite:
    :func:`solve_modes` returns every eigenvalue in a frequency band (Sturm
    counts, bisection, one shift-invert Lanczos solve per piece, a final
    Rayleigh-Ritz step: ``phi^T M phi = I``); f = omega / 2 pi in Hz.
    The factorisations and their counts are :class:`ShiftInvert`
    (:mod:`~squeal.solve.modal.shift`); large components are solved by block
    Lanczos (:mod:`~squeal.solve.modal.lanczos`).

Guyan reduction (:mod:`~squeal.solve.modal.guyan`, thesis §4.2.2, eqs 4.5-4.11)
    ``K_hat = K_mm - K_ms K_ss^-1 K_sm`` and ``M_hat = T^T M T``.

Mode classification (:mod:`~squeal.solve.modal.classify`, thesis §4.3.2, §4.4.2, §4.5.1)
    Nodal diameters and circles of disc modes, bending / twisting / ear labels of pad modes.

Every name below is importable from ``squeal.solve.modal`` itself.
"""

from squeal.solve.modal.band import BLOCK_MIN_DOF, band_pairs, solve_modes
from squeal.solve.modal.classify import DiscModes, disc_mode_order, pad_mode_label
from squeal.solve.modal.guyan import GuyanComparison, GuyanReduction, guyan, guyan_compare
from squeal.solve.modal.lanczos import BLOCK_SIZE, BLOCK_TOL, block_lanczos
from squeal.solve.modal.modes import TWO_PI, Modes, frequency_hz
from squeal.solve.modal.shift import ShiftInvert, dense_pairs, shift_scale, start_vector

__all__ = [
    "TWO_PI",
    "Modes",
    "frequency_hz",
    "solve_modes",
    "band_pairs",
    "BLOCK_MIN_DOF",
    "BLOCK_SIZE",
    "BLOCK_TOL",
    "block_lanczos",
    "ShiftInvert",
    "start_vector",
    "shift_scale",
    "dense_pairs",
    "GuyanReduction",
    "guyan",
    "GuyanComparison",
    "guyan_compare",
    "DiscModes",
    "disc_mode_order",
    "pad_mode_label",
]
