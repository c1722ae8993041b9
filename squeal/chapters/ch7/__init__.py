"""Chapter 7 (coupled stability): its comparison tables and plots, and the analysis its page shows.

The page's namespace: :mod:`~squeal.chapters.ch7.tables`, :mod:`~squeal.chapters.ch7.plots`
and ``analysis`` (K_c / mu sweeps, unstable episodes, mode shapes, phase and
participation of the coupled model, :mod:`squeal.thesis.coupled_analysis`).
"""

from squeal.chapters.page import ParametersNote, frame
from squeal.thesis import coupled_analysis as analysis

__all__ = ["ParametersNote", "frame", "analysis"]
