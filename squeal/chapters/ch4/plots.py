"""Plots of the Chapter 4 modal analysis (thesis Figs 4.3, 4.6, 4.7, 4.10, 4.13).

Contour plots show the transverse (global z) displacement of a mode, scaled to
a largest magnitude of 1, as filled equal-displacement bands with contour
lines; the zero contour (the nodal lines, marked E in the thesis's plots) is
drawn heavier.  The disc is drawn over the annulus in the x-y plane
(Fig 4.7), the pad over its back face unrolled to (arc length along the pad
at 30 degrees, radius) so both ears show (Fig 4.10).  Every function takes its
data first and the axes as the keyword ``ax`` (``axes`` for a grid of panels),
a new figure's if None; a single panel returns its axes, a grid its figure, so
the notebook decides the layout (a colorbar's mappable is ``ax.collections[0]``).
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import matplotlib.ticker as mticker
import matplotlib.tri as mtri
import numpy as np
import pandas as pd

from squeal.chapters.style import book_style, use_book_style  # noqa: F401 (pages call it)
from squeal.io import deck
from squeal.thesis.components import DiscModel, PadModel

__all__ = [
    "disc_triangulation",
    "disc_mode_contour",
    "disc_mode_shapes",
    "pad_triangulation",
    "pad_mode_contour",
    "pad_mode_shapes",
    "angular_study_plot",
    "convergence_plot",
    "frequency_comparison",
]

_CMAP = "RdBu_r"



def _axes(ax, projection=None):
    """``ax``, or the axes of a new figure if None (the convention of every plot function)."""
    return plt.figure().add_subplot(projection=projection) if ax is None else ax


def _figure(axes, shape=(2, 4)):
    """``(figure, axes)`` of the given axes, or of a new ``shape`` grid if None."""
    if axes is None:
        fig, axes = plt.subplots(*shape, figsize=(8.4, 5))
        return fig, axes
    return np.ravel(axes)[0].figure, axes


def _levels(n=11):
    return np.linspace(-1.0, 1.0, n)


def _split_quads(idx):
    """Triangles (I, J, K), (I, K, L) of quads given as node positions, degenerate ones dropped."""
    tri = np.vstack([idx[:, [0, 1, 2]], idx[:, [0, 2, 3]]])
    ok = (tri[:, 0] != tri[:, 1]) & (tri[:, 1] != tri[:, 2]) & (tri[:, 0] != tri[:, 2])
    return tri[ok]


def disc_triangulation(model: DiscModel) -> mtri.Triangulation:
    """Triangulation (x, y in mm) of the disc's shells, two triangles per quad."""
    b = model.mesh.blocks_of("shell4")[0]
    xy = 1e3 * model.mesh.coords[:, :2]
    return mtri.Triangulation(xy[:, 0], xy[:, 1], _split_quads(model.mesh.index_of(b.conn)))


def _unit(w):
    w = np.nan_to_num(np.asarray(w, float))
    m = np.abs(w).max()
    return w / m if m > 0 else w


def _contour(ax, tri, w, title, levels):
    cs = ax.tricontourf(tri, w, levels=levels, cmap=_CMAP, extend="both")
    ax.tricontour(tri, w, levels=levels, colors="k", linewidths=0.3)
    ax.tricontour(tri, w, levels=[0.0], colors="k", linewidths=1.4)
    ax.set_title(title, fontsize=9)
    ax.set_aspect("equal")
    return cs


@book_style()
def disc_mode_contour(model: DiscModel, shape, title="", levels=None, ax=None):
    """Equal-displacement contours of one disc mode (free-set vector) over the annulus."""
    ax = _axes(ax)
    f = model.system.nodal_field(np.asarray(shape, float)[:, None])[:, 2, 0]
    _contour(ax, disc_triangulation(model), _unit(f), title, _levels() if levels is None else levels)
    ax.set_axis_off()
    return ax


@book_style()
def disc_mode_shapes(model: DiscModel, orders=(2, 3, 4, 5, 6, 7, 8), band_hz=(1000.0, 14000.0), axes=None):
    """Fig 4.7: one contour plot per diametral order (the first mode of each doublet)."""
    fig, axes = _figure(axes)
    m = model.modes(*band_hz)
    cl = model.classify_shapes(m.shapes)
    for ax, n in zip(np.ravel(axes), orders):
        sel = np.nonzero((cl.order == n) & (cl.nodal_circles == 0))[0]
        if sel.size == 0:
            ax.set_axis_off()
            continue
        j = sel[np.argmin(m.freq_hz[sel])]
        disc_mode_contour(model, m.shapes[:, j], f"{n}D  {m.freq_hz[j]:.0f} Hz", ax=ax)
    for ax in np.ravel(axes)[len(orders):]:
        ax.set_axis_off()
    return fig


def _pad_back_face(model: PadModel):
    nodes = deck.pad_deck(model.side).nodes
    back = set(nodes.index[nodes["layer"] == "back_face"].tolist())
    b = model.mesh.blocks_of("hex8")[0]
    quads = b.conn[:, :4]
    on = np.array([all(int(n) in back for n in q) for q in quads])
    return quads[on]


def pad_triangulation(model: PadModel) -> mtri.Triangulation:
    """Triangulation of the pad's back face in unrolled coordinates (mm).

    x = r (theta - 30 deg) (arc length from the pad centre line, along the pad),
    y = r.
    """
    r, th, _ = model.mesh.cylindrical()
    x = 1e3 * r * (th - np.radians(30.0))
    return mtri.Triangulation(x, 1e3 * r, _split_quads(model.mesh.index_of(_pad_back_face(model))))


@book_style()
def pad_mode_contour(model: PadModel, shape, title="", levels=None, scale="body", ax=None):
    """Equal-displacement contours of one pad mode (free-set vector) over the back face.

    ``scale='body'`` scales w to a largest magnitude of 1 on the central part
    of the pad (|s| <= 0.8, i.e. 6-54 degrees), so the ears and the pad ends,
    which often move several times more, saturate and the nodal lines of the
    body stay readable; ``'all'`` scales over the whole face.
    """
    ax = _axes(ax)
    if scale not in ("body", "all"):
        raise ValueError(f"scale must be 'body' or 'all', got {scale!r}")
    f = np.nan_to_num(model.system.nodal_field(np.asarray(shape, float)[:, None])[:, 2, 0])
    tri = pad_triangulation(model)
    used = np.unique(tri.triangles)
    ref = used if scale == "all" else used[np.abs(model.pad_coordinates()[0][used]) <= 0.8 + 1e-9]
    m = np.abs(f[ref]).max()
    w = np.zeros_like(f)
    w[used] = f[used] / (m if m > 0 else 1.0)
    _contour(ax, tri, w, title, _levels() if levels is None else levels)
    ax.set_xlabel("along the pad (mm)", fontsize=9)
    ax.set_ylabel("r (mm)", fontsize=9)
    ax.tick_params(labelsize=9)
    return ax


@book_style()
def pad_mode_shapes(model: PadModel, modes=None, band_hz=(1000.0, 14000.0), titles=None, axes=None):
    """Fig 4.10: contour plots of the pad modes in the band (or of ``modes``), with their labels."""
    fig, axes = _figure(axes)
    m = model.modes(*band_hz) if modes is None else modes
    order = np.argsort(m.freq_hz, kind="stable")
    feat = model.shape_features(m.shapes[:, order])
    for k, ax in enumerate(np.ravel(axes)):
        if k >= order.size:
            ax.set_axis_off()
            continue
        j = order[k]
        t = titles[k] if titles is not None else f"{feat.loc[k, 'label']}  {m.freq_hz[j]:.0f} Hz"
        pad_mode_contour(model, m.shapes[:, j], t, ax=ax)
    return fig


@book_style()
def angular_study_plot(study: pd.DataFrame, experiment: pd.Series, thesis: pd.Series | None = None, ax=None):
    """Fig 4.3: frequency of each diametral mode against the angular definition, with the experiment.

    Plotted as the difference from the experiment (%), one line per order.
    """
    ax = _axes(ax)
    cols = list(experiment.index)
    for k, c in enumerate(cols):
        ax.plot(study.index, 100 * (study[c] / experiment[c] - 1), "o-", ms=3, color=f"C{k}", label=c)
        if thesis is not None:
            ax.plot([6], [100 * (thesis[c] / experiment[c] - 1)], "x", color=f"C{k}", ms=6)
    ax.axhline(0, color="k", lw=0.8)
    ax.invert_xaxis()
    ax.set_xlabel("angular definition (deg per segment)")
    ax.set_ylabel("FE − experiment (%)")
    ax.legend(fontsize=9, ncol=4, loc="upper center", bbox_to_anchor=(0.5, -0.2), frameon=False)  # off the data
    return ax


@book_style()
def convergence_plot(study: pd.DataFrame, ax=None):
    """Difference of each diametral frequency from the extrapolated value against the DOF count."""
    ax = _axes(ax)
    ref = study.loc["extrapolated"]
    s = study.drop(index="extrapolated")
    for k, c in enumerate([c for c in s.columns if c.endswith("D")]):
        ax.loglog(s["n_dof"], 100 * (s[c] / ref[c] - 1), "o-", ms=3, color=f"C{k}", label=c)
    n = s["n_dof"].to_numpy(float)
    top = float(100 * (s.iloc[0][[c for c in s.columns if c.endswith("D")]] / ref.dropna() - 1).max())
    ax.loglog(n, 1.3 * top * (n / n[0]) ** -1.0, "k--", lw=0.8, label="slope -1 (h$^2$)")
    ax.xaxis.set_minor_formatter(mticker.NullFormatter())
    ax.set_xlabel("free DOFs")
    ax.set_ylabel("FE / extrapolated − 1 (%)")
    ax.legend(fontsize=9, ncol=3, loc="upper center", bbox_to_anchor=(0.5, -0.2), frameon=False)  # off the data
    return ax


@book_style()
def frequency_comparison(labels, series: dict, styles: dict | None = None, reference=None, ax=None):
    """Figs 4.6 / 4.13: frequencies of several models against the mode (categorical x axis).

    ``series`` maps a legend name to frequencies (Hz, NaN = missing), one per
    label.  With ``reference`` (Hz per label, e.g. the experiment) the plot
    shows 100 (f / reference - 1) in % instead of f in kHz.
    """
    ax = _axes(ax)
    x = np.arange(len(labels))
    styles = styles or {}
    ref = None if reference is None else np.asarray(reference, float)
    for k, (name, f) in enumerate(series.items()):
        st = dict(marker="os^vDx"[k % 6], ls="-", ms=4, lw=0.8)
        st.update(styles.get(name, {}))
        f = np.asarray(f, float)
        ax.plot(x, 1e-3 * f if ref is None else 100 * (f / ref - 1), label=name, **st)
    ax.set_xticks(x, labels, fontsize=9)
    if ref is None:
        ax.set_ylabel("frequency (kHz)")
    else:
        ax.axhline(0, color="k", lw=0.8)
        ax.set_ylabel("difference from the experiment (%)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=9)
    return ax
