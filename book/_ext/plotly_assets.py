"""Sphinx extension of the book: serve plotly.js from the book itself (no CDN).

The Explore page's interactive root loci (:mod:`squeal.chapters.explore.loci`) load
``_static/plotly.min.js``.  This copies the file that ships with the installed plotly
package into the build's ``_static`` once per build (about 4.8 MB, loaded only by the
pages that use it), so the book works offline and no page inlines it.
"""

from __future__ import annotations

import shutil
from importlib.resources import files
from pathlib import Path


def _copy_plotly(app, exception):
    if exception is not None or app.builder.format != "html":
        return
    src = files("plotly") / "package_data" / "plotly.min.js"
    dest = Path(app.outdir) / "_static" / "plotly.min.js"
    dest.parent.mkdir(parents=True, exist_ok=True)
    with src.open("rb") as fin, open(dest, "wb") as fout:
        shutil.copyfileobj(fin, fout)


def setup(app):
    app.connect("build-finished", _copy_plotly)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
