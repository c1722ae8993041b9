"""Figures of the coupled stability analysis (thesis Ch 7): s-plane, root loci, mode shapes.

All functions take results of :mod:`squeal.thesis.coupled_analysis` and return the
matplotlib figure (or animation); they never save files.  Axes use the
thesis's presentation: frequency in Hz, real part as σ/2π (1/s, the
ANSYS form) unless stated, K_c in MN/m.  Thesis letters take their colour and marker from
:data:`squeal.chapters.style.LETTER_STYLE`, components from
:data:`~squeal.chapters.style.COMPONENT_COLOURS`; labels use mathtext (σ/2π, K_c).
"""

from __future__ import annotations

import re

import matplotlib.pyplot as plt
import matplotlib.tri as mtri
import numpy as np
from matplotlib import animation

from squeal.chapters.style import (  # noqa: F401 (pages call use_book_style and letter_style)
    COMPONENT_COLOURS,
    LETTER_STYLE,
    OKABE_ITO,
    STABLE,
    UNSTABLE,
    book_style,
    letter_style,
    use_book_style,
)
from squeal.io import deck
from squeal.thesis import coupled_analysis as ca

__all__ = [
    "plot_splane",
    "plot_root_locus",
    "plot_contours",
    "plot_mode_shape",
    "animate_mode",
    "animation_html",
    "plot_phase",
    "plot_pressure_frequency",
    "plot_participation",
]

_TWO_PI = 2 * np.pi
_UNSTABLE = UNSTABLE
_STABLE = STABLE


@book_style()
def plot_splane(s, ax=None, title="", band_hz=ca.BAND_HZ, labels=None):
    """Eigenvalues on the s-plane (Figs 7.5-7.6): real part sigma/2pi against frequency.

    ``labels``: optional ``{text: s}`` annotations (e.g. the thesis letters).
    """
    s = np.asarray(s)
    s = s[(s.imag / _TWO_PI >= band_hz[0]) & (s.imag / _TWO_PI <= band_hz[1])]
    fig, ax = (ax.figure, ax) if ax is not None else plt.subplots(figsize=(5.0, 3.6))
    un = s.real > 1e-6 * np.abs(s)
    ax.axvline(0, color="0.6", lw=0.8)
    ax.scatter(s.real[~un] / _TWO_PI, s.imag[~un] / _TWO_PI, s=14, color=_STABLE, label="stable")
    ax.scatter(s.real[un] / _TWO_PI, s.imag[un] / _TWO_PI, s=30, color=_UNSTABLE, marker="D",
               label="unstable")
    for text, z in (labels or {}).items():
        c, _ = letter_style(text)
        ax.annotate(text, (z.real / _TWO_PI, z.imag / _TWO_PI), xytext=(6, 2),
                    textcoords="offset points", fontsize=9, color=c, fontweight="bold")
    lim = max(10.0, 1.3 * np.abs(s.real).max() / _TWO_PI) if s.size else 10.0   # room for the letters
    ax.set_xlim(-lim, lim)
    ax.set_xlabel(r"real part $\sigma/2\pi$ (1/s)")
    if ax.get_subplotspec() is None or ax.get_subplotspec().is_first_col():   # once per row of panels
        ax.set_ylabel("frequency (Hz)")
    ax.set_title(title, fontsize=10)
    ax.legend(fontsize=9, loc="lower left")
    return fig


@book_style()
def plot_root_locus(sw, episodes=None, names=None, thesis_boxes=None, title="",
                    min_sigma_ansys=0.0):
    """Frequency and real part of each unstable branch and its partner against K_c (Figs 7.7-7.9).

    Top: frequency of the branch (thick where unstable) and of its coalescing
    partner (thin); ``thesis_boxes`` ``{name: (kc_lo, kc_hi, f_lo, f_hi)}``
    (MN/m, Hz) are drawn as grey rectangles, the thesis's unstable ranges.
    Bottom: real part sigma/2pi of both members of the pair.
    """
    ep = ca.unstable_episodes(sw) if episodes is None else episodes
    ep = ep[ep["max_sigma_ansys"] >= min_sigma_ansys]
    fig, (ax, ax2) = plt.subplots(2, 1, figsize=(8.2, 5.6), sharex=True,
                                  gridspec_kw=dict(height_ratios=[1.6, 1]))
    for name, (k0, k1, f0, f1) in (thesis_boxes or {}).items():
        ax.add_patch(plt.Rectangle((k0 - 8, f0 - 40), k1 - k0 + 16, f1 - f0 + 80, color="0.85",
                                   zorder=0, lw=0))
        ax.text(k1 + 12, 0.5 * (f0 + f1), name, fontsize=9, color="0.4", va="center")
    n_plain, seen = 0, set()
    for _, e in ep.iterrows():
        letter = (names or {}).get(int(e["episode"]))
        c, mk = (letter_style(letter, n_plain) if names else
                 (OKABE_ITO[n_plain % len(OKABE_ITO)], "o"))
        n_plain += letter is None
        lab = letter if letter else f"{e['f_at_max_hz'] / 1e3:.2f} kHz" + (" (no letter)" if names else "")
        lab, _ = ("_nolegend_" if lab in seen else lab), seen.add(lab)   # one legend entry per letter
        for b, lw in ((int(e["branch"]), 1.0), (int(e["partner"]), 0.6)):
            if b < 0:
                continue
            g = sw.branch(b)
            kc = g["param"].to_numpy() / 1e6
            ax.plot(kc, g["f_hz"], color=c, lw=lw)
            ax2.plot(kc, g["sigma_ansys"], color=c, lw=lw)
        g = ca.episode_points(sw, e)             # the episode's own unstable points
        ax.plot(g["param"].to_numpy() / 1e6, g["f_hz"], color=c, lw=3.2, label=lab,
                marker=mk, ms=5)
        ax2.plot(g["param"].to_numpy() / 1e6, g["sigma_ansys"], color=c, lw=0, marker=mk, ms=5)
        if letter:                                    # the letter on the real-part panel too
            k = int(np.argmax(g["sigma_ansys"].to_numpy()))
            ax2.annotate(letter, (g["param"].iloc[k] / 1e6, g["sigma_ansys"].iloc[k]), xytext=(3, 3),
                         textcoords="offset points", fontsize=9, color=c)
    ax.set_ylabel("frequency (Hz)")
    ax2.set_ylabel(r"$\sigma/2\pi$ (1/s)")
    ax2.axhline(0, color="0.6", lw=0.6)
    ax2.set_xlabel(r"contact stiffness $K_c$ (MN/m)")
    ax.set_title(title, fontsize=10)
    if len(ep):
        ax.legend(fontsize=9, loc="upper left", bbox_to_anchor=(1.01, 1.0))  # beside, off the data
    return fig


# ----------------------------------------------------------------------------- shapes
def _disc_tri(model):
    blk = [b for b in model.mesh.blocks if b.kind == "shell4"][0]
    pos = model.mesh.index_of(blk.conn)
    tris = np.vstack([pos[:, [0, 1, 2]], pos[:, [0, 2, 3]]])
    return pos, tris


def _pad_back_face(side):
    n = deck.pad_deck(side).nodes
    return n[(n["layer"] == "back_face") & n["in_elements"]].index.to_numpy()


def _field_w(model, x):
    f = model.nodal_field(np.asarray(x), frame="global")
    return np.nan_to_num(f[:, 2])


@book_style()
def plot_contours(model, v, title="", levels=15, arc_deg=ca.CALIPER_ARC_DEG, axs=None):
    """Equal-displacement contours of the real shape (Figs 7.19, 7.21): disc, outboard and inboard pad.

    Transverse (z) displacement at the principal phase, each component on its
    own colour scale; the disc panel marks the caliper arc (bold radial lines)
    and the pads are drawn on their back faces (as seen by holography), x-y
    coordinates of the decks.  ``axs``: three existing axes (disc, outboard, inboard).
    """
    x = ca.principal_real(v)
    w = _field_w(model, x)
    own = axs is None
    if own:
        fig, axs = plt.subplots(1, 3, figsize=(8.4, 3.6), gridspec_kw=dict(width_ratios=[1.25, 1, 1]))
    fig = axs[0].figure
    pos, tris = _disc_tri(model)
    xy = model.mesh.coords
    tri = mtri.Triangulation(xy[:, 0] * 1e3, xy[:, 1] * 1e3, tris)
    lim = np.abs(w[np.unique(pos)]).max()
    axs[0].tricontourf(tri, w, levels=np.linspace(-lim, lim, levels), cmap="RdBu_r")
    axs[0].tricontour(tri, w, levels=[0.0], colors="k", linewidths=0.8)
    for a in (30 - arc_deg / 2, 30 + arc_deg / 2):
        t = np.radians(a)
        axs[0].plot([68 * np.cos(t), 125 * np.cos(t)], [68 * np.sin(t), 125 * np.sin(t)], "k", lw=2.5)
    axs[0].set_title("disc", fontsize=9)
    r, th, _ = model.mesh.cylindrical()
    for ax, side in zip(axs[1:], ("outboard", "inboard")):
        p = model.mesh.index_of(_pad_back_face(side))
        # developed view: arc length from the pad centreline at 100 mm (leading edge left), radius
        u = 100.0 * (np.degrees(th[p]) - 30.0) * np.pi / 180.0
        t = mtri.Triangulation(u, r[p] * 1e3)
        lp = max(np.abs(w[p]).max(), 1e-30)
        ax.tricontourf(t, w[p], levels=np.linspace(-lp, lp, levels), cmap="RdBu_r")
        ax.tricontour(t, w[p], levels=levels, colors="k", linewidths=0.3)
        ax.set_title(f"{side} pad, back face", fontsize=9)
    for ax in axs:
        ax.set_aspect("equal")
        ax.set_xticks([])
        ax.set_yticks([])
    if own:
        fig.suptitle(title, fontsize=10)
    else:
        axs[0].set_ylabel(title, fontsize=9)
    return fig


@book_style()
def plot_mode_shape(model, v, title="", ax=None):
    """Real part of a complex mode, developed around the disc (Figs 7.10-7.15).

    Transverse displacement at the principal phase: the disc at its outer edge
    (r = 120 mm) and at mid-radius (98.5 mm) against angle, and both pads'
    friction-face rows at r = 116.5 mm and 98.5 mm at their angles; the grey
    band is the caliper arc.  One scale for all components (normalised to the
    largest displacement), so the relative motion of disc and pads shows.
    """
    x = ca.principal_real(v)
    w = _field_w(model, x)
    r, th, _ = model.mesh.cylindrical()
    deg = np.degrees(th) % 360
    fig, ax = (ax.figure, ax) if ax is not None else plt.subplots(figsize=(7.0, 3.0))
    lo, hi = 30 - ca.CALIPER_ARC_DEG / 2, 30 + ca.CALIPER_ARC_DEG / 2
    ax.axvspan(max(lo, 0), hi, color="0.92", zorder=0)
    ax.axvspan(360 + min(lo, 0), 360, color="0.92", zorder=0)
    dp = model.mesh.index_of(model.component_nodes()["disc"])
    shown = np.r_[dp[r[dp] > 0.098], model.mesh.index_of(np.concatenate(
        [deck.friction_face_nodes(sd) for sd in ("inboard", "outboard")]))]
    amp = max(np.abs(w[shown]).max(), 1e-300)
    for rad, ls in ((0.120, "-"), (0.0985, "--")):
        ring = dp[np.isclose(r[dp], rad)]
        o = ring[np.argsort(deg[ring])]
        ax.plot(np.r_[deg[o], 360.0], np.r_[w[o], w[o[0]]] / amp, color=COMPONENT_COLOURS["disc"], ls=ls, lw=1.2,
                label=f"disc, r = {rad * 1e3:g} mm")
    for side in ("inboard", "outboard"):
        col = COMPONENT_COLOURS[side]
        p = model.mesh.index_of(deck.friction_face_nodes(side))
        for rad, mk in ((0.1165, "o"), (0.0985, "s")):
            row = p[np.isclose(r[p], rad, atol=1e-4)]
            o = row[np.argsort(deg[row])]
            ax.plot(deg[o], w[o] / amp, mk + "-", color=col, ms=3, lw=0.8,
                    label=f"{side} pad, r = {rad * 1e3:g} mm")
    ax.axhline(0, color="0.6", lw=0.5)
    ax.set_xlim(0, 360)
    ax.set_xlabel("angle (deg)")
    ax.set_ylabel("w / max |w| shown")
    ax.legend(fontsize=9, ncol=3, loc="upper center", bbox_to_anchor=(0.5, -0.22))  # below, off the data
    ax.set_title(title, fontsize=10)
    return fig


@book_style()
def animate_mode(model, s, v, frames=24, title="", dpi=80):
    """One cycle of a complex mode (eq 7.6 without the growth), as a small FuncAnimation.

    Left: disc transverse displacement ``Re(v e^{j omega t})`` on the disc's own colour
    scale (colorbar; the pads usually move more and would wash the disc out on a
    shared scale); right: the same on the disc's outer edge (left axis, disc scale)
    with both pads' friction-face outer rows (right axis, pad scale) against angle.
    Show it with :func:`animation_html` (an offline player).
    """
    v = np.asarray(v, complex)
    F = np.nan_to_num(model.nodal_field(v, frame="global")[:, 2])
    pos, tris = _disc_tri(model)
    xy = model.mesh.coords
    tri = mtri.Triangulation(xy[:, 0], xy[:, 1], tris)
    r, th, _ = model.mesh.cylindrical()
    dn = model.component_nodes()["disc"]
    dp = model.mesh.index_of(dn)
    lim = np.abs(F[dp]).max()
    outer = dp[np.isclose(r[dp], r[dp].max())]
    o = outer[np.argsort(np.degrees(th[outer]) % 360)]
    ang = np.degrees(th[o]) % 360
    pads = {}
    for side in ("inboard", "outboard"):
        nodes = deck.friction_face_nodes(side)
        p = model.mesh.index_of(nodes)
        rr = r[p]
        sel = p[np.isclose(rr, rr.max(), atol=1.5e-3)]
        pads[side] = sel[np.argsort(th[sel])]
    lim_pad = max(np.abs(F[p]).max() for p in pads.values()) or 1.0
    fig, (a0, a1) = plt.subplots(1, 2, figsize=(8.4, 3.4), dpi=dpi,
                                 gridspec_kw=dict(width_ratios=[1, 1.5]))
    a0.set_aspect("equal")
    a0.set_axis_off()
    sm = plt.cm.ScalarMappable(norm=plt.Normalize(-1.0, 1.0), cmap="RdBu_r")
    fig.colorbar(sm, ax=a0, shrink=0.8, label="disc: w / max |w|")
    a1b = a1.twinx()
    line, = a1.plot(ang, np.real(F[o]) / lim, color=COMPONENT_COLOURS["disc"], lw=1.4,
                    label="disc, r = 120 mm (left)")
    pl = {sd: a1b.plot(np.degrees(th[p]) % 360, np.real(F[p]) / lim_pad, mk, ms=4, color=COMPONENT_COLOURS[sd],
                       label=f"{sd} pad (right)")[0]
          for (sd, p), mk in zip(pads.items(), ("o", "s"))}
    a1.set_ylim(-1.05, 1.05)
    a1b.set_ylim(-1.05, 1.05)
    a1.set_xlim(0, 360)
    a1.set_xlabel("angle (deg)")
    a1.set_ylabel("disc edge (disc scale)")
    a1b.set_ylabel("pads (pad scale)")
    hs = [line, *pl.values()]
    a1.legend(hs, [h.get_label() for h in hs], fontsize=9, loc="lower right")
    a1.axvspan(30 - ca.CALIPER_ARC_DEG / 2, 30 + ca.CALIPER_ARC_DEG / 2, color="0.9", zorder=0)
    fig.suptitle(title or f"{s.imag / _TWO_PI:.0f} Hz, $\\sigma/2\\pi$ = {s.real / _TWO_PI:.1f} 1/s")
    holder = {}

    def draw(k):
        ph = np.exp(1j * 2 * np.pi * k / frames)
        wk = np.real(F * ph)
        if "c" in holder:
            holder["c"].remove()
        holder["c"] = a0.tripcolor(tri, wk / lim, cmap="RdBu_r", vmin=-1.0, vmax=1.0, shading="gouraud")
        line.set_ydata(wk[o] / lim)
        for sd, p in pads.items():
            pl[sd].set_ydata(wk[p] / lim_pad)
        return [line, holder["c"], *pl.values()]

    draw(0)
    anim = animation.FuncAnimation(fig, draw, frames=frames, interval=80, blit=False)
    plt.close(fig)
    return anim


#: Player buttons of matplotlib's HTML writer (FontAwesome icons) -> plain text glyphs.
_PLAYER_GLYPHS = {"fa-minus": "\u2212", "fa-fast-backward": "|\u25c0", "fa-step-backward": "\u25c0|",
                  "fa-play fa-flip-horizontal": "\u25c0", "fa-pause": "\u275a\u275a", "fa-play": "\u25b6",
                  "fa-step-forward": "|\u25b6", "fa-fast-forward": "\u25b6|", "fa-plus": "+"}


def animation_html(anim) -> str:
    """``anim.to_jshtml()`` made offline: no stylesheet from a CDN, text glyphs for the icons.

    matplotlib's player links the FontAwesome stylesheet from a CDN for its button
    icons; a book read offline would show empty buttons.  The link is removed and
    each icon replaced by a Unicode glyph (the buttons keep their handlers).
    """
    html = anim.to_jshtml()
    html = re.sub(r'<link rel="stylesheet"\s+href="https?://[^"]*"\s*/?>', "", html)
    for cls, glyph in _PLAYER_GLYPHS.items():
        html = html.replace(f'<i class="fa {cls}"></i>', glyph)
    if re.search(r'(?:href|src)="https?://', html) or "fa fa-" in html:
        raise RuntimeError("animation_html: the matplotlib player still references online assets")
    return html


@book_style()
def plot_phase(ph, thesis=None, ax=None, title=""):
    """Phase folds of the normal displacements and the real part against K_c (Fig 7.16).

    ``ph``: :func:`squeal.thesis.coupled_analysis.phase_study`; ``thesis``: optional
    DataFrame with the same ``fold_*`` columns indexed by K_c (MN/m).
    """
    fig, ax = (ax.figure, ax) if ax is not None else plt.subplots(figsize=(6.4, 3.8))
    kc = ph["param"].to_numpy() / 1e6
    cols = (("fold_inboard_disc_deg", "inboard - disc"), ("fold_outboard_disc_deg", "outboard - disc"),
            ("fold_inboard_outboard_deg", "inboard - outboard"))
    for (c, lab), col in zip(cols, ("C0", "C1", "C2")):
        ax.plot(kc, ph[c], "-o", color=col, ms=4, label=f"ours: {lab}")
        if thesis is not None:
            ax.plot(thesis.index, thesis[c], "x--", color=col, ms=6, lw=0.8, label=f"thesis: {lab}")
    ax.set_xlabel(r"$K_c$ (MN/m)")
    ax.set_ylabel("phase fold (deg)")
    ax.set_ylim(-2, 92)
    ax2 = ax.twinx()
    ax2.plot(kc, ph["sigma_ansys"], "k:", lw=1.5, label=r"ours: $\sigma/2\pi$")
    ax2.set_ylabel(r"real part $\sigma/2\pi$ (1/s), dotted")
    ax.legend(fontsize=9, ncol=3, loc="upper center", bbox_to_anchor=(0.5, -0.16))  # below, off the data
    ax.set_title(title, fontsize=10)
    return fig


@book_style()
def plot_pressure_frequency(curves, experiment=None, ax=None, title="", letters=None):
    """Line pressure against frequency of unstable modes (Fig 7.17).

    ``curves``: ``{name: DataFrame with columns p_bar, f_hz, unstable}``;
    ``experiment``: ``{label: f_hz}`` vertical reference lines; ``letters``: ``{name: thesis
    letter}``, whose colour and marker a curve takes (others: the unlettered greys).
    """
    fig, ax = (ax.figure, ax) if ax is not None else plt.subplots(figsize=(6.0, 3.8))
    n_plain = 0
    for name, df in curves.items():
        letter = (letters or {}).get(name)
        c, mk = letter_style(letter, n_plain)
        n_plain += letter is None
        u = df[df["unstable"]]
        ax.plot(df["f_hz"], df["p_bar"], color=c, lw=0.8, alpha=0.5)
        ax.plot(u["f_hz"], u["p_bar"], "-", marker=mk, color=c, ms=4, lw=2, label=f"{name} (unstable)")
    for j, (lab, f) in enumerate((experiment or {}).items()):
        ax.axvline(f, color="k", ls="--", lw=1)
        ax.text(f, ax.get_ylim()[1] * 0.95, lab + " ", fontsize=9, va="top", ha="right")   # left of its line
    ax.set_xlabel("frequency (Hz)")
    ax.set_ylabel("line pressure (bar)")
    ax.legend(fontsize=9, loc="upper center", bbox_to_anchor=(0.62, 1.0))   # between the branches
    ax.set_title(title, fontsize=10)
    return fig


@book_style()
def plot_participation(shares, ax=None, title=""):
    """Stacked bars of the kinetic-energy share of disc / inboard / outboard per mode.

    ``shares``: DataFrame indexed by mode name with columns disc, inboard, outboard.
    """
    fig, ax = (ax.figure, ax) if ax is not None else plt.subplots(figsize=(5.5, 3.2))
    bottom = np.zeros(len(shares))
    for c in ("disc", "inboard", "outboard"):
        ax.bar(shares.index.astype(str), shares[c], bottom=bottom, color=COMPONENT_COLOURS[c], label=c)
        bottom += shares[c].to_numpy()
    for t in ax.get_xticklabels():                 # each thesis letter in its colour
        t.set_color(letter_style(t.get_text())[0] if t.get_text().split("/")[0] in LETTER_STYLE else "black")
    ax.set_ylabel("kinetic-energy share")
    ax.set_ylim(0, 1)
    ax.legend(fontsize=9, loc="upper left", bbox_to_anchor=(1.01, 1.0))  # beside the axes, clear of the title
    ax.set_title(title, fontsize=10)
    return fig
