r"""Pre-computed root loci as interactive plotly figures, for the static HTML book.

The book cannot run a kernel, so its Explore page shows the loci the live explorer
would draw, computed when the book is built:

* :func:`ch7_locus_figure`: Ch 7, K_c from 50 to 600 MN/m on the 10 MN/m grid at
  mu = 0.4 (:func:`squeal.thesis.coupled_analysis.sweep_kc`), families named by the
  book's one labelling rule (:func:`squeal.chapters.ch7.tables.letters_on`);
* :func:`ch8_locus_figure`: Ch 8 (§8.3), mu from 0 to 0.7 at K_c = 300 MN/m on the
  Ch 8 grid (:data:`squeal.chapters.ch8.studies.MU_VALUES`,
  :func:`squeal.thesis.coupled_analysis.sweep_mu`), families named by the §8.3 letters
  the Ch 8 tables give (:func:`squeal.chapters.explore.lettering.mu_letters_on`).

Each figure has two panels sharing the parameter axis -- frequency and real part
``sigma/2pi`` -- with every eigenvalue of the 2-11 kHz band in grey and each unstable
episode (its unstable points and, thin, the tracked branch it lies on) in its own
colour, one legend entry per family (click to hide or show it, double-click to show
it alone).  Hovering a point gives the mode, f, sigma/2pi, the parameter and the family.

:func:`figure_html` writes a figure as an HTML fragment whose plotly.js is the book's
own copy (``_static/plotly.min.js``, copied there by the book's extension
``book/_ext/plotly_assets.py``); :class:`BookFigure` carries both that fragment (the
book's builder takes ``text/html``) and plotly's own MIME type (JupyterLab renders
it with the ``jupyterlab-plotly`` extension that ships with plotly), so the page
works offline in both.
"""

from __future__ import annotations

import json

import numpy as np
import plotly.graph_objects as go
from plotly.subplots import make_subplots

from squeal.chapters.ch7 import tables as ch7_tables
from squeal.chapters.ch8 import studies as ch8_studies
from squeal.chapters.explore import lettering
from squeal.chapters.style import OKABE_ITO, letter_style
from squeal.thesis import coupled_analysis as ca

__all__ = ["PLOTLY_JS", "BookFigure", "ch7_sweep", "ch8_sweep", "family_names", "locus_figure",
           "ch7_locus_figure", "ch8_locus_figure", "figure_html", "locus_summary"]

#: Where the page finds plotly.js: the book's ``_static`` (relative to a top-level page).
PLOTLY_JS = "_static/plotly.min.js"
_CONFIG = {"displaylogo": False, "responsive": True,
           "modeBarButtonsToRemove": ["select2d", "lasso2d"]}
_UNITS = {"kc": ("K_c", "MN/m", 1e-6), "mu": ("μ", "", 1.0)}


def ch7_sweep(ks_mn: float = 24.0) -> ca.CoupledSweep:
    """The Ch 7 K_c sweep on the 10 MN/m grid at mu = 0.4 and ``ks_mn`` (as the Ch 7 page)."""
    return ca.sweep_kc(ca.FINE_KC_N_PER_M, ks=ks_mn * 1e6, mu=0.4)


def ch8_sweep(kc_mn: float = 300.0) -> ca.CoupledSweep:
    """The §8.3 mu sweep at ``kc_mn`` on the Ch 8 grid (0-0.7, step 0.025)."""
    return ca.sweep_mu(np.asarray(ch8_studies.MU_VALUES, float), kc=kc_mn * 1e6)


def family_names(sw: ca.CoupledSweep, letters: dict | None = None) -> dict:
    """``{episode: name}``: the thesis letter where given, else ``#k``, with the frequency of its maximum.

    Examples
    --------
    >>> sw = ca.sweep_kc([150e6, 200e6])
    >>> sorted(family_names(sw).values())[:1]
    ['#0 (4752 Hz)']
    """
    ep = ca.unstable_episodes(sw)
    letters = letters or {}
    out = {}
    for _, e in ep.iterrows():
        k = int(e["episode"])
        head = letters.get(k, f"#{k}")
        out[k] = f"{head} ({e['f_at_max_hz']:.0f} Hz)"
    return out


def _hover(param):
    sym, unit, _ = _UNITS[param]
    p = f"{sym} = %{{customdata[2]:.0f}} {unit}" if param == "kc" else f"{sym} = %{{customdata[2]:.3f}}"
    return ("<b>%{customdata[0]}</b><br>mode %{customdata[1]}<br>f = %{customdata[3]:.1f} Hz<br>"
            "σ/2π = %{customdata[4]:.2f} 1/s<br>" + p + "<extra></extra>")


def _custom(rows, family, scale):
    return np.column_stack([np.full(len(rows), family, dtype=object), rows["mode"].to_numpy(),
                            rows["param"].to_numpy(float) * scale, rows["f_hz"].to_numpy(float),
                            rows["sigma_ansys"].to_numpy(float)])


def locus_figure(sw: ca.CoupledSweep, letters: dict | None = None, title: str = "") -> go.Figure:
    """Frequency and sigma/2pi of every mode against the swept parameter, per family (module docstring).

    ``letters``: ``{episode: thesis letter}`` (e.g. :func:`squeal.chapters.ch7.tables.letters_on`).
    """
    sym, unit, scale = _UNITS[sw.param]
    t = sw.table
    t = t[(t["f_hz"] >= ca.BAND_HZ[0]) & (t["f_hz"] <= ca.BAND_HZ[1])]
    fig = make_subplots(rows=2, cols=1, shared_xaxes=True, vertical_spacing=0.06,
                        row_heights=[0.58, 0.42])
    hov = _hover(sw.param)
    cd = _custom(t, "all modes", scale)
    for row, col in ((1, "f_hz"), (2, "sigma_ansys")):
        fig.add_trace(go.Scattergl(x=t["param"] * scale, y=t[col], mode="markers", name="all modes",
                                   legendgroup="all", showlegend=row == 1, customdata=cd,
                                   hovertemplate=hov, marker=dict(size=4, color="#bbbbbb")),
                      row=row, col=1)
    names = family_names(sw, letters)
    ep = ca.unstable_episodes(sw)
    n_plain = 0
    for j, (_, e) in enumerate(ep.iterrows()):
        k = int(e["episode"])
        letter = (letters or {}).get(k)
        if letters:                       # the book's one colour per thesis letter, greys for the rest
            color = letter_style(letter, n_plain)[0]
            n_plain += letter is None
        else:
            color = OKABE_ITO[j % len(OKABE_ITO)]
        branch = sw.branch(int(e["branch"]))
        branch = branch[(branch["f_hz"] >= ca.BAND_HZ[0]) & (branch["f_hz"] <= ca.BAND_HZ[1])]
        pts = ca.episode_points(sw, e)
        for row, col in ((1, "f_hz"), (2, "sigma_ansys")):
            fig.add_trace(go.Scatter(x=branch["param"] * scale, y=branch[col], mode="lines",
                                     line=dict(color=color, width=1), legendgroup=f"e{k}",
                                     showlegend=False, name=names[k],
                                     customdata=_custom(branch, names[k], scale), hovertemplate=hov),
                          row=row, col=1)
            fig.add_trace(go.Scatter(x=pts["param"] * scale, y=pts[col], mode="lines+markers",
                                     line=dict(color=color, width=3), marker=dict(size=6),
                                     legendgroup=f"e{k}", showlegend=row == 1, name=names[k],
                                     customdata=_custom(pts, names[k], scale), hovertemplate=hov),
                          row=row, col=1)
    fig.add_hline(y=0.0, line=dict(color="#999999", width=1), row=2, col=1)
    xlab = f"{sym} ({unit})" if unit else sym
    fig.update_xaxes(title_text=xlab, row=2, col=1)
    fig.update_yaxes(title_text="frequency (Hz)", row=1, col=1)
    fig.update_yaxes(title_text="σ/2π (1/s)", row=2, col=1)
    fig.update_layout(title=dict(text=title, font=dict(size=14)), height=620,
                      margin=dict(l=60, r=20, t=50, b=50), template="plotly_white",
                      legend=dict(title="family (click to toggle)", itemsizing="constant"),
                      hovermode="closest")
    return fig


def ch7_locus_figure(ks_mn: float = 24.0):
    """``(figure, sweep, letters)`` of the Ch 7 K_c root locus at ``ks_mn`` (module docstring)."""
    sw = ch7_sweep(ks_mn)
    lt = ch7_tables.letters_on(sw, ks_mn)
    title = (f"Ch 7: root locus over K_c, K_s = {ks_mn:g} MN/m, μ = 0.4 "
             "(as-run model; thesis letters by the book's labelling rule)")
    return locus_figure(sw, lt, title), sw, lt


def ch8_locus_figure(kc_mn: float = 300.0):
    """``(figure, sweep, letters)`` of the §8.3 mu root locus at ``kc_mn``.

    The letters are the Ch 8 tables' §8.3 A-C (:func:`squeal.chapters.explore.lettering.mu_letters_on`:
    at 300 MN/m, the K_c of §8.3; at another K_c the families are numbered).
    """
    sw = ch8_sweep(kc_mn)
    lt = lettering.mu_letters_on(sw)
    title = (f"Ch 8 (§8.3): root locus over μ, K_c = {kc_mn:g} MN/m (as-run model"
             + ("; thesis letters by the book's labelling rule)" if lt else ")"))
    return locus_figure(sw, lt, title), sw, lt


def figure_html(fig: go.Figure, first: bool = True, div_id: str | None = None) -> str:
    """The figure as an HTML fragment; ``first``: it also loads the book's plotly.js (:data:`PLOTLY_JS`)."""
    return fig.to_html(full_html=False, include_plotlyjs=PLOTLY_JS if first else False,
                       config=_CONFIG, div_id=div_id)


class BookFigure:
    """A plotly figure for a notebook: ``text/html`` (:func:`figure_html`) and plotly's MIME type.

    The book's builder (myst-nb) renders the HTML fragment (plotly.js from the book's
    ``_static``); JupyterLab renders ``application/vnd.plotly.v1+json`` with the
    plotly extension installed with plotly (no network in either).
    """

    def __init__(self, fig: go.Figure, first: bool = True, div_id: str | None = None):
        self.fig, self.first, self.div_id = fig, first, div_id

    def _repr_mimebundle_(self, include=None, exclude=None):
        spec = json.loads(self.fig.to_json())
        spec["config"] = _CONFIG
        title = self.fig.layout.title.text or "plotly figure"
        return {"application/vnd.plotly.v1+json": spec,
                "text/html": figure_html(self.fig, self.first, self.div_id),
                "text/plain": f"<interactive figure: {title}>"}


def locus_summary(sw: ca.CoupledSweep, letters: dict | None = None) -> str:
    """One deterministic line per unstable episode of a locus (the Explore page's checked text).

    Family, unstable parameter range, frequency and largest sigma/2pi at its maximum;
    frequencies to 10 Hz and real parts to 0.5 1/s, so that the text does not change
    with round-off.
    """
    sym, unit, scale = _UNITS[sw.param]
    names = family_names(sw, letters)
    ep = ca.unstable_episodes(sw)
    fmt = "{:.0f}" if sw.param == "kc" else "{:.3f}"
    lines = []
    for _, e in ep.iterrows():
        k = int(e["episode"])
        name = (letters or {}).get(k, f"#{k}")
        rng = f"{fmt.format(e['p_first'] * scale)}-{fmt.format(e['p_last'] * scale)}"
        f10 = 10 * round(e["f_at_max_hz"] / 10)
        s05 = 0.5 * round(2 * e["max_sigma_ansys"])
        u = f" {unit}" if unit else ""
        lines.append(f"{name:>3}: {sym} {rng}{u}, f = {f10:.0f} Hz, max sigma/2pi = {s05:.1f} 1/s")
    fams = ", ".join((letters or {}).get(k, f"#{k}") for k in names)
    head = f"{len(ep)} unstable episodes in 2-11 kHz over {sym} (families: {fams})"
    return "\n".join([head] + lines)
