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


# ----------------------------------------------------------------------------- one colour per letter
import re  # noqa: E402

import pandas as pd  # noqa: E402
import pytest  # noqa: E402

from squeal.chapters.beyond import damping_study as ds  # noqa: E402
from squeal.chapters.ch8 import plots as p8  # noqa: E402
from squeal.chapters.ch8 import studies as pm  # noqa: E402
from squeal.chapters.ch8 import tables as pt  # noqa: E402
from squeal.thesis import coupled_analysis as ca  # noqa: E402
from squeal.thesis import matching  # noqa: E402

_LABEL = re.compile(r"^([A-GM-P])\b")


@pytest.fixture(scope="module")
def ch7_locus():
    """Fig 7.7 on the thesis's 50 MN/m grid (the Ch 7 letters)."""
    sw = matching.thesis_sweep(24.0)
    fig = p7.plot_root_locus(sw, ca.unstable_episodes(sw), names=matching.letters_on(sw, 24.0),
                             min_sigma_ansys=10.0)
    yield fig
    plt.close(fig)


@pytest.fixture(scope="module")
def ch8_locus():
    """The Ch 8 baseline on 300-500 MN/m, lettered by the Ch 8 tables' matching (F near 10.2 kHz)."""
    res = pm.run_cases([pm.Case.make("baseline", values=tuple(v * 1e6 for v in (300, 350, 400, 450, 500)))])
    names = pt.episode_names(res, "baseline")
    assert "F" in names.values()
    fig = p8.plot_loci([res["baseline"], res["baseline"]], names=[names, names], min_sigma_ansys=0.0)
    yield fig
    plt.close(fig)


def _lettered_artists(fig):
    """``[(letter, colour, marker or None)]`` of every line labelled and every text written with a thesis letter."""
    out = []
    for ax in fig.axes:
        for ln in ax.get_lines():
            m = _LABEL.match(ln.get_label())
            if m:
                out.append((m.group(1), matplotlib.colors.to_hex(ln.get_color()), ln.get_marker()))
        for t in ax.texts:
            if t.get_text() in style.LETTER_STYLE and t.get_color() != "0.4":   # thesis boxes are grey
                out.append((t.get_text(), matplotlib.colors.to_hex(t.get_color()), None))
    return out


def test_letter_f_has_one_colour_and_marker_on_the_ch7_and_ch8_loci(ch7_locus, ch8_locus):
    colour, marker = style.LETTER_STYLE["F"]
    seen = {}
    for fig, where in ((ch7_locus, "ch7"), (ch8_locus, "ch8")):
        f = [(c, mk) for letter, c, mk in _lettered_artists(fig) if letter == "F"]
        assert f, f"no F on the {where} locus"
        seen[where] = f
        assert {c for c, _ in f} == {colour.lower()}, (where, f)
        assert {mk for _, mk in f if mk is not None} == {marker}, (where, f)
    # F labels the real-part panel too (on both loci): texts on the lower axes
    for fig in (ch7_locus, ch8_locus):
        lower = [ax for ax in fig.axes if ax.get_ylabel().startswith(r"$\sigma")]
        assert any(t.get_text() == "F" for ax in lower for t in ax.texts)


def test_every_lettered_artist_takes_its_letter_style(ch7_locus, ch8_locus):
    arts = _lettered_artists(ch7_locus) + _lettered_artists(ch8_locus)
    assert {a for a, _, _ in arts} >= {"A", "C", "F"}
    for letter, colour, marker in arts:
        assert colour == style.LETTER_STYLE[letter][0].lower(), (letter, colour)
        if marker is not None:
            assert marker == style.LETTER_STYLE[letter][1], (letter, marker)


def test_no_unlettered_episode_takes_a_letter_colour_on_the_ch8_loci(ch8_locus):
    letters = {c.lower() for c, _ in style.LETTER_STYLE.values()}
    plain = [ln for ax in ch8_locus.axes for ln in ax.get_lines()
             if ln.get_label() and not ln.get_label().startswith("_") and not _LABEL.match(ln.get_label())]
    assert plain
    for ln in plain:
        assert matplotlib.colors.to_hex(ln.get_color()) not in letters, ln.get_label()


def test_loci_legends_sit_off_the_data(ch7_locus, ch8_locus):
    for fig in (ch7_locus, ch8_locus):
        fig.canvas.draw()
        r = fig.canvas.get_renderer()
        legends = [lg for ax in fig.axes for lg in [ax.get_legend()] if lg is not None]
        assert legends
        for lg in legends:
            box = lg.get_window_extent(r)
            for ax in fig.axes:
                if ax.get_visible():
                    assert not box.overlaps(ax.get_window_extent(r)), "a legend covers an axes' data area"


def test_pressure_and_onset_figures_use_the_letter_colours():
    df = pd.DataFrame({"p_bar": [1.0, 2.0, 3.0], "f_hz": [7800.0, 7900.0, 8000.0], "unstable": [True, True, False]})
    fig = p7.plot_pressure_frequency({"mode C": df, "mode F": df, "other": df}, letters={"mode C": "C", "mode F": "F"})
    cols = {ln.get_label(): matplotlib.colors.to_hex(ln.get_color()) for ln in fig.axes[0].get_lines()}
    assert cols["mode C (unstable)"] == style.LETTER_STYLE["C"][0].lower()
    assert cols["mode F (unstable)"] == style.LETTER_STYLE["F"][0].lower()
    assert cols["other (unstable)"] not in {c.lower() for c, _ in style.LETTER_STYLE.values()}
    plt.close(fig)


def test_letter_style_of_labels_that_are_not_letters():
    assert style.letter_style("A/C") == style.LETTER_STYLE["A"]
    greys = [style.letter_style(None, i) for i in range(3)] + [style.letter_style("R1", 0)]
    assert all(c in style.UNLETTERED for c, _ in greys)
    assert not set(style.UNLABELLED_CYCLE) & {c for c, _ in style.LETTER_STYLE.values()}
    assert len({c for c, _ in style.LETTER_STYLE.values()}) == len(style.LETTER_STYLE)   # no letter shares one


def test_damping_panels_fit_the_column_with_nine_point_text():
    rows = [dict(mode=j, f_lo_hz=5000.0 + 1e3 * j, f_hi_hz=5200.0 + 1e3 * j, case=case, zeta=z,
                 mu_crit=np.nan if z == 0.02 and j == 0 else 0.3 + z)
            for j in range(3) for case in ds.CASES for z in (0.0, 0.01, 0.02)]
    fig = ds.plot_damping(pd.DataFrame(rows), ds.hoffmann_paradox(eps=(1e-2, 1e-3)))
    assert fig.get_size_inches()[0] <= 8.4 + 1e-9           # shown at native size in the ~840 px column
    texts = [t for t in fig.findobj(matplotlib.text.Text) if t.get_text()]
    assert min(t.get_fontsize() for t in texts) >= 9
    with pytest.raises(ValueError, match="ncol"):
        ds.plot_damping(pd.DataFrame(rows), ncol=5)
    plt.close("all")
