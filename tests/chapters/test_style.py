"""The book's matplotlib style (squeal/chapters/book.mplstyle) is readable and applied.

At least 100 dpi, at least 9 pt text, constrained layout, a colour-blind-safe
(Okabe-Ito) colour cycle; the chapter plot functions make their figures in it.
"""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib import font_manager  # noqa: E402

from squeal.chapters import style  # noqa: E402
from squeal.chapters.ch7 import plots as p7  # noqa: E402


def _points(size):
    return font_manager.FontProperties(size=size).get_size_in_points()


def test_style_file_is_readable_and_large_enough():
    assert style.STYLE.is_file()
    with style.book_style():
        rc = matplotlib.rcParams
        assert rc["figure.dpi"] >= 100 and rc["savefig.dpi"] >= 100
        for key in ("font.size", "axes.labelsize", "axes.titlesize", "xtick.labelsize", "ytick.labelsize",
                    "legend.fontsize"):
            assert _points(rc[key]) >= 9, key
        assert rc["figure.constrained_layout.use"]
        cycle = [c.upper().lstrip("#") for c in rc["axes.prop_cycle"].by_key()["color"]]
        assert cycle[:7] == [c.lstrip("#") for c in style.OKABE_ITO[:7]]


def test_plot_functions_use_the_style_and_nine_point_text():
    fig = p7.plot_splane(np.array([1.0 + 2j * np.pi * 5000, -1.0 + 2j * np.pi * 7000]), title="t")
    assert fig.dpi >= 100 and fig.get_layout_engine() is not None
    texts = [t for t in fig.findobj(matplotlib.text.Text) if t.get_text()]
    assert texts and min(t.get_fontsize() for t in texts) >= 9
    plt.close(fig)
