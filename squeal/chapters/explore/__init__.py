"""The live stability explorer (JupyterLab) and the Explore page's interactive root loci.

* :func:`explore` (:mod:`squeal.chapters.explore.widget`): ipywidgets sliders for mu,
  K_c, K_s, the friction-material modulus factor and choices of distribution, model
  form and friction direction, redrawing the s-plane, a root locus and a mode's shape;
  its controls (:mod:`~squeal.chapters.explore.controls`), its two figures
  (:mod:`~squeal.chapters.explore.figures`) and their blitted PNG drawing
  (:mod:`~squeal.chapters.explore.blit`) are modules of their own;
* :mod:`squeal.chapters.explore.live`: the projected model behind it (one basis per
  structure, one small dense eigen-solve per point);
* :mod:`squeal.chapters.explore.lettering`: the thesis letters on the loci (Ch 7's over
  K_c, Ch 8's §8.3 A-C over mu), by the book's one labelling rule;
* :mod:`squeal.chapters.explore.loci`: the pre-computed Ch 7 (K_c) and Ch 8 (mu) root loci
  as plotly figures for the static book (hover, zoom, per-family toggles; plotly.js
  served from the book's ``_static``).

Not imported by ``import squeal`` (ipywidgets, matplotlib and plotly load on use)::

    from squeal.chapters.explore import explore
    explore()
"""

from squeal.chapters.explore.live import LiveModel, Structure
from squeal.chapters.explore.loci import ch7_locus_figure, ch8_locus_figure, figure_html, locus_summary
from squeal.chapters.explore.widget import DEFAULTS, Explorer, explore

__all__ = ["explore", "Explorer", "DEFAULTS", "LiveModel", "Structure", "ch7_locus_figure",
           "ch8_locus_figure", "figure_html", "locus_summary"]
