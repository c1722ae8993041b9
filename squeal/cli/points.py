"""Picklable sweep points of the command line (sent to process pools and dask workers).

A K_s sweep changes the structure (the pads' support springs), so each point
builds its own coupled model (:func:`squeal.thesis.coupled.coupled_model`) and
solves it; K_c and mu sweeps instead project one linear family
(:meth:`squeal.thesis.coupled.CoupledModel.reduced_family`) and need no class here.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from squeal.thesis.coupled import coupled_model

__all__ = ["KsPoint"]


@dataclass(frozen=True)
class KsPoint:
    """``ks [N/m] -> (s, V)``: complex modes of the coupled model at one support stiffness.

    Attributes
    ----------
    kc : float
        Total contact stiffness, N/m.
    mu : float
        Friction coefficient.
    band_hz : (float, float)
        Band of the complex modes, Hz.
    method : {'direct', 'projected'}
    options : dict
        Further keywords of :func:`squeal.thesis.coupled.coupled_model` (SI).
    """

    kc: float
    mu: float
    band_hz: tuple
    method: str = "direct"
    options: dict = field(default_factory=dict)

    def __call__(self, ks):
        """Complex modes ``(s, V)`` at support stiffness ``ks`` (N/m)."""
        m = coupled_model(kc=self.kc, ks=ks, mu=self.mu, **self.options)
        return m.complex_modes(self.band_hz[0], self.band_hz[1], self.method)
