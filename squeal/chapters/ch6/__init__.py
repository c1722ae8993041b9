"""Chapter 6 (contact stiffness): its comparison tables, and the models its page shows.

The page's namespace: :mod:`~squeal.chapters.ch6.tables`; ``gw`` (the
Greenwood-Williamson formulas, :mod:`squeal.physics.gw`), ``interface_stiffness``
(the thesis's interface, :mod:`squeal.thesis.interface_stiffness`) and
``appendix`` (the Appendix I program path, :mod:`squeal.thesis.gw_appendix`); ``use_book_style`` (the book's
matplotlib style, :mod:`squeal.chapters.style`).
"""

from squeal.chapters.page import ParametersNote, frame
from squeal.chapters.style import use_book_style
from squeal.physics import gw
from squeal.thesis import gw_appendix as appendix
from squeal.thesis import interface_stiffness

__all__ = ["ParametersNote", "frame", "gw", "interface_stiffness", "appendix", "use_book_style"]
