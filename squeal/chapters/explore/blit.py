"""A matplotlib figure drawn to PNG whose still part is drawn once and whose moving artists are drawn over it."""

from __future__ import annotations

import io

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from PIL import Image

__all__ = ["Blitter"]


class Blitter:
    """A figure on an Agg canvas whose still part is drawn once and whose moving artists are drawn over it.

    :meth:`png` draws the whole figure (the moving artists left out: animated) only
    when there is no background yet (first call, or after :meth:`invalidate`, e.g.
    when the root locus or the axes change); otherwise it restores the stored
    background and draws only the moving artists on it (blitting), then encodes
    the canvas as a PNG.  A change of K_c or mu thus redraws a few hundred markers,
    not the axes, ticks, labels and legends.
    """

    def __init__(self, fig):
        self.fig = fig
        self.canvas = FigureCanvasAgg(fig)
        self._bg = None

    def invalidate(self):
        """Draw the whole figure again at the next :meth:`png`."""
        self._bg = None

    def png(self, moving) -> bytes:
        """The figure as PNG bytes with the artists ``moving`` drawn over the stored background."""
        canvas = self.canvas
        for a in moving:
            a.set_animated(True)
        if self._bg is None:
            canvas.draw()
            self._bg = canvas.copy_from_bbox(self.fig.bbox)
        else:
            canvas.restore_region(self._bg)
        for a in moving:
            self.fig.draw_artist(a)
        rgb = np.asarray(canvas.buffer_rgba())[..., :3]
        buf = io.BytesIO()
        Image.fromarray(np.ascontiguousarray(rgb)).save(buf, format="PNG", compress_level=1)
        return buf.getvalue()
