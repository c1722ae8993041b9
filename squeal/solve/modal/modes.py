"""Real modes: the :class:`Modes` container and the frequency of an eigenvalue ``lambda = omega^2``."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["TWO_PI", "Modes", "frequency_hz"]

#: ``2 pi`` (f = omega / 2 pi in Hz).
TWO_PI = 2.0 * np.pi


@dataclass
class Modes:
    """Real modes.

    Attributes
    ----------
    freq_hz : ndarray (m,)
        f = sign(lambda) sqrt(|lambda|) / 2 pi.
    eigval : ndarray (m,)
        lambda = omega^2 (rad^2/s^2).
    shapes : ndarray (n, m)
        Mass-normalised mode shapes (phi^T M phi = I).
    n_solves : int
        Number of shift-invert solves used.
    """

    freq_hz: np.ndarray
    eigval: np.ndarray
    shapes: np.ndarray
    n_solves: int = 0

    @property
    def omega(self):
        """Circular frequencies (rad/s), signed like freq_hz."""
        return TWO_PI * self.freq_hz

    def __len__(self):
        return self.freq_hz.size



def frequency_hz(lam):
    """Signed frequency ``sign(lambda) sqrt(|lambda|) / 2 pi`` (Hz) of eigenvalues ``lambda = omega^2``.

    Parameters
    ----------
    lam : float or array_like
        Eigenvalues (rad^2/s^2); negative ones (a slightly indefinite pencil) give negative frequencies.

    Returns
    -------
    float or ndarray

    Examples
    --------
    >>> frequency_hz(np.array([(2 * np.pi * 50.0) ** 2, -(2 * np.pi) ** 2])).round(6).tolist()
    [50.0, -1.0]
    """
    return np.sign(lam) * np.sqrt(np.abs(lam)) / TWO_PI
