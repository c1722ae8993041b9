"""Plots of the pad contact analysis (thesis Ch 5, Figs 5.5-5.11).

Every function takes its data first and the matplotlib axes as the keyword
``ax`` (a new figure's if None) and returns the axes, so the notebook decides
the layout (a colorbar's mappable is ``ax.collections[0]``).  Forces are in N, positions
on the friction face in (theta in deg, r in mm) as in the thesis's figures.
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from squeal.chapters.ch5.tables import face_coordinates, specific_reaction_force, trailing_edge_gaps
from squeal.chapters.style import book_style, use_book_style  # noqa: F401 (pages call it)
from squeal.io import deck
from squeal.thesis import pad_contact as ct
from squeal.thesis.pad_contact import ThesisPadContact

__all__ = [
    "model_plan",
    "force_bars",
    "force_tiles",
    "force_map",
    "scatter_vs_thesis",
    "displaced_shape",
    "gap_profile",
    "specific_force_curves",
]

_EDGES = ((0, 1), (1, 2), (2, 3), (3, 0), (4, 5), (5, 6), (6, 7), (7, 4), (0, 4), (1, 5), (2, 6), (3, 7))



def _axes(ax, projection=None):
    """``ax``, or the axes of a new figure if None (the convention of every plot function)."""
    return plt.figure().add_subplot(projection=projection) if ax is None else ax

def _series(forces) -> pd.Series:
    return forces.normal_forces if isinstance(forces, ThesisPadContact) else forces


def _side(forces: pd.Series) -> str:
    return "inboard" if int(forces.index[0]) < 10000 else "outboard"


@book_style()
def model_plan(side: str = "inboard", ax=None):
    """Plan view (theta, r) of the pad model: back-face nodes, friction-face nodes, load and ear nodes.

    The reconstruction of thesis Fig 5.3: the load nodes are the nodes of the
    decks' support springs (piston ring / paw fingers), the ears the back-face
    nodes held radially and circumferentially (declared deviations
    ``ch5-load-area``, ``ch5-abutment-nodes``).
    """
    ax = _axes(ax)
    d = deck.pad_deck(side)
    n = d.nodes
    back = n[(n["layer"] == "back_face") & n["in_elements"]]
    face = n.loc[deck.friction_face_nodes(side)]
    load = n.loc[ct.load_nodes(side)]
    ax.scatter(back["theta_deg"], 1e3 * back["r_m"], s=6, color="0.7", label="back-face nodes")
    ax.scatter(face["theta_deg"], 1e3 * face["r_m"], s=22, facecolors="none", edgecolors="k", lw=0.7,
               label="friction-face nodes (53)")
    ax.scatter(load["theta_deg"], 1e3 * load["r_m"], s=30, marker="v", color="C3",
               label=f"load nodes ({len(load)})")
    for ab, col in (("leading", "C0"), ("trailing", "C2")):
        e = n.loc[ct.ear_nodes(side, ab)]
        ax.scatter(e["theta_deg"], 1e3 * e["r_m"], s=26, marker="s", color=col, label=f"{ab} ear ({len(e)})")
    ax.set(xlabel="theta (deg)", ylabel="r (mm)")
    return ax


@book_style()
def force_bars(forces, *, zmax: float | None = None, title: str | None = None, cmap: str = "viridis",
               width_deg: float = 2.2, depth_mm: float = 3.0, ax=None):
    """3-D bar chart of nodal forces over (theta, r), like thesis Figs 5.5, 5.6, 5.9, 5.10.

    Parameters
    ----------
    ax : mpl_toolkits.mplot3d.Axes3D
    forces : ThesisPadContact or pandas.Series (N, by ANSYS face node)
    zmax : float, optional
        Upper force limit (N), to share a scale between panels.
    """
    ax = _axes(ax, projection="3d")
    f = _series(forces)
    c = face_coordinates(_side(f)).loc[f.index]
    th, r, F = c["theta_deg"].to_numpy(), 1e3 * c["r_m"].to_numpy(), f.to_numpy(float)
    zmax = zmax or float(F.max()) * 1.05
    colors = plt.get_cmap(cmap)(np.clip(F / zmax, 0, 1))
    on = F > 0
    ax.bar3d(th[on] - width_deg / 2, r[on] - depth_mm / 2, 0 * F[on], width_deg, depth_mm, F[on],
             color=colors[on], shade=True, linewidth=0)
    ax.scatter(th[~on], r[~on], 0 * F[~on], marker="x", color="0.4", s=12, depthshade=False)
    ax.set(xlabel="theta (deg)", ylabel="r (mm)", zlabel="force (N)", zlim=(0, zmax), xlim=(-2, 62),
           ylim=(78, 120))
    ax.view_init(elev=28, azim=-62)
    for axis in (ax.xaxis, ax.yaxis, ax.zaxis):  # plain panes: lighter figures
        axis.pane.fill = False
        axis.pane.set_edgecolor("0.8")
    if title:
        ax.set_title(title, fontsize=9)
    return ax


def _face_points(forces, vmax):
    """``(theta in deg, r in mm, force, colour-scale top, in contact)`` of a pad face's nodal forces."""
    f = _series(forces)
    c = face_coordinates(_side(f)).loc[f.index]
    F = f.to_numpy(float)
    return c["theta_deg"].to_numpy(), 1e3 * c["r_m"].to_numpy(), F, vmax or float(F.max()), F > 0


@book_style()
def force_tiles(forces, *, vmax: float | None = None, cmap: str = "viridis", title: str | None = None,
                size: float = 95.0, ax=None):
    """2-D heat map of nodal forces over the friction face (θ, r): one square tile per node.

    The flat counterpart of the thesis's 3-D bar charts (Figs 5.5, 5.6, 5.9, 5.10): each
    friction-face node is a tile coloured by its force on a scale from 0 to ``vmax`` (N;
    share it between panels), nodes out of contact are crosses.  The disc moves towards
    larger θ (the leading edge is at small θ).

    Parameters
    ----------
    forces : ThesisPadContact or pandas.Series
        Nodal normal forces (N, by ANSYS face node).
    vmax : float, optional
        Top of the colour scale (N); default the largest force.
    size : float
        Tile size (marker area, points²), > 0.
    ax : matplotlib.axes.Axes, optional

    Returns
    -------
    matplotlib.axes.Axes
        The axes; the colour bar's mappable is ``ax.collections[0]``.
    """
    if not size > 0:
        raise ValueError(f"force_tiles: size must be > 0 (points²); got {size!r}")
    ax = _axes(ax)
    th, r, F, vmax, on = _face_points(forces, vmax)
    ax.scatter(th[on], r[on], c=F[on], marker="s", s=size, cmap=cmap, vmin=0, vmax=vmax, edgecolors="0.3",
               linewidths=0.3)
    ax.scatter(th[~on], r[~on], marker="x", color="0.35", s=22)
    ax.axvline(30, color="0.7", lw=0.6, ls=":")
    ax.set(xlabel=r"$\theta$ (deg)", ylabel="r (mm)", xlim=(-2, 62), ylim=(76, 121))
    if title:
        ax.set_title(title, fontsize=10)
    return ax


@book_style()
def force_map(forces, *, vmax: float | None = None, cmap: str = "viridis", title: str | None = None,
              annotate: bool = True, ax=None):
    """Nodal forces as coloured discs on the friction face (theta, r); crosses out of contact.

    Returns the axes (the colour bar's mappable is ``ax.collections[0]``).
    """
    ax = _axes(ax)
    th, r, F, vmax, on = _face_points(forces, vmax)
    ax.scatter(th[on], r[on], c=F[on], s=40 + 260 * F[on] / vmax, cmap=cmap, vmin=0, vmax=vmax,
                    edgecolors="k", linewidths=0.4)
    ax.scatter(th[~on], r[~on], marker="x", color="0.4", s=18)
    if annotate:
        for t_, r_, F_ in zip(th[on], r[on], F[on]):
            ax.annotate(f"{F_:.0f}", (t_, r_), textcoords="offset points", xytext=(0, 7), ha="center", fontsize=9)
    ax.axvline(30, color="0.7", lw=0.6, ls=":")
    ax.set(xlabel="theta (deg)", ylabel="r (mm)", xlim=(-2, 62), ylim=(77, 121))
    if title:
        ax.set_title(title, fontsize=9)
    return ax


@book_style()
def scatter_vs_thesis(ours, thesis: pd.Series, *, label: str = "", color=None, ax=None):
    """Our nodal forces against the thesis's (Appendix II), node by node, with the 1:1 line."""
    ax = _axes(ax)
    o = _series(ours)
    t = thesis.loc[o.index]
    ax.scatter(t, o, s=16, color=color, label=label, edgecolors="k", linewidths=0.3)
    m = 1.05 * float(max(o.max(), t.max()))
    ax.plot([0, m], [0, m], color="0.5", lw=0.8)
    ax.set(xlabel="thesis force, Appendix II (N)", ylabel="our force (N)", xlim=(-3, m), ylim=(-3, m),
           aspect="equal")
    return ax


@book_style()
def displaced_shape(result: ThesisPadContact, *, scale: float | None = None, r_min_mm: float | None = None, ax=None):
    """Side view of the pad, undeformed and displaced (magnified), like thesis Fig 5.7.

    The element edges are projected on (arc length at the mean face radius,
    distance from the disc face); the disc face is the line at 0.  Displacement
    magnification ``scale`` defaults to 0.4 x thickness / max |u|.  The disc
    moves from left (leading edge) to right (trailing edge).
    """
    ax = _axes(ax)
    d = deck.pad_deck(result.side)
    conn = d.connectivity
    u = result.displacements
    nodes = np.unique(conn)
    X = d.xyz(nodes)
    r = np.hypot(X[:, 0], X[:, 1])
    th = np.arctan2(X[:, 1], X[:, 0])
    z = deck.z_layout()
    face = z[f"{result.side}_friction_face"]
    towards = np.sign(face - z[f"{result.side}_back"])
    U = u.loc[nodes].to_numpy()
    ut = -np.sin(th) * U[:, 0] + np.cos(th) * U[:, 1]
    rm = 1e3 * float(result.r_m.mean())
    h = towards * (face - X[:, 2])  # height above the disc face, m
    dh = -towards * U[:, 2]
    scale = scale or 0.4 * abs(face - z[f"{result.side}_back"]) / float(np.abs(U).max())
    s0 = rm * th
    s1 = s0 + 1e3 * scale * ut
    h0, h1 = 1e3 * h, 1e3 * (h + scale * dh)
    pos = {n: i for i, n in enumerate(nodes)}
    keep = np.ones(len(conn), bool)
    if r_min_mm is not None:
        keep = np.array([r[[pos[n] for n in e]].min() * 1e3 >= r_min_mm for e in conn])
    for e in conn[keep]:
        idx = [pos[n] for n in e]
        for a, b in _EDGES:
            i, j = idx[a], idx[b]
            if i == j:
                continue
            ax.plot([s0[i], s0[j]], [h0[i], h0[j]], color="0.75", lw=0.5)
            ax.plot([s1[i], s1[j]], [h1[i], h1[j]], color="C0", lw=0.6)
    ax.axhline(0, color="k", lw=1.2)
    ax.annotate("", xy=(0.62, 0.06), xytext=(0.38, 0.06), xycoords="axes fraction",
                arrowprops=dict(arrowstyle="->", color="C3"))
    ax.text(0.5, 0.09, "disc motion", color="C3", ha="center", transform=ax.transAxes, fontsize=9)
    ax.set(xlabel=f"arc length at r = {rm:.0f} mm (mm)", ylabel="height above disc face (mm)")
    ax.set_title(f"displacements x {scale:.0f}", fontsize=9)
    return ax


@book_style()
def gap_profile(result: ThesisPadContact, *, label: str = "", ax=None):
    """Gap (um) between the friction-face nodes and the disc against theta, coloured by radius."""
    ax = _axes(ax)
    g = trailing_edge_gaps(result)
    c = face_coordinates(result.side).loc[g.index]
    ax.scatter(c["theta_deg"], 1e6 * g, c=1e3 * c["r_m"], cmap="plasma", s=18, label=label)
    ax.set(xlabel="theta (deg)", ylabel="gap to disc (um)")
    return ax


@book_style()
def specific_force_curves(results, *, cmap: str = "viridis", ax=None):
    """Specific reaction force along the outer arc for several line pressures (thesis Fig 5.8).

    ``results`` maps line pressure (bar) to a result or force Series.
    """
    ax = _axes(ax)
    ps = sorted(results)
    col = plt.get_cmap(cmap)(np.linspace(0.1, 0.9, len(ps)))
    for p, c in zip(ps, col):
        q = specific_reaction_force(results[p])
        ax.plot(q["theta_mid_deg"], 1e-3 * q["specific_n_per_m"], "o-", ms=3, color=c, label=f"{p:g} bar")
    ax.set(xlabel="theta of segment mid-point (deg)", ylabel="specific reaction force (N/mm)")
    return ax
