"""Figures of the parametric studies (thesis Ch 8), in the style of the Chapter 7 root loci.

Functions take :class:`squeal.chapters.ch8.studies.CaseResult` objects (or tables made
from them) and return matplotlib figures; they never save files.  Real parts
are plotted as σ/2π (1/s, the thesis's printed form), frequencies in
Hz, K_c in MN/m.
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import matplotlib.tri as mtri
import numpy as np

from squeal.chapters.style import (  # noqa: F401 (pages call use_book_style)
    LETTER_STYLE,
    OKABE_ITO,
    UNLABELLED_CYCLE,
    UNLETTERED_MARKERS,
    book_style,
    letter_style,
    use_book_style,
)  # noqa: F401 (pages call it)
from squeal.thesis.components import disc_thickness_m

__all__ = [
    "plot_loci",
    "plot_onsets",
    "plot_slot_splits",
    "plot_slotted_modes",
    "plot_rotation",
    "plot_max_real_parts",
]

_GREY = "0.85"


def _scale(res):
    return (1e-6, r"contact stiffness $K_c$ (MN/m)") if res.case.param == "kc" else (1.0, r"friction coefficient $\mu$")


def _draw_locus(res, ax, ax2, boxes=None, names=None, min_sigma_ansys=10.0, onsets=True):
    sc, xlabel = _scale(res)
    ep = res.episodes[res.episodes["max_sigma_ansys"] >= min_sigma_ansys]
    for name, (x0, x1, f0, f1) in (boxes or {}).items():
        dx = 0.015 * (res.values.max() - res.values.min()) * sc
        ax.add_patch(plt.Rectangle((x0 - dx, f0 - 40), x1 - x0 + 2 * dx, f1 - f0 + 80, color=_GREY,
                                   zorder=0, lw=0))
        ax.text(x0, f1 + 60, name, fontsize=9, color="0.35", va="bottom")
    n_plain = 0
    for _, e in ep.iterrows():
        fmid = 0.5 * (e["f_first_hz"] + e["f_last_hz"]) / 1e3
        letter = (names or {}).get(int(e["episode"]))
        # one colour and marker per thesis letter; every other episode (also one the tables label
        # R1, RD2, ...) a colour no letter has
        lettered = str(letter or "").split("/")[0] in LETTER_STYLE
        c, mk = (letter_style(letter) if lettered else
                 (UNLABELLED_CYCLE[n_plain % len(UNLABELLED_CYCLE)], UNLETTERED_MARKERS[n_plain % 3]))
        n_plain += not lettered
        lab = f"{letter} ({fmid:.1f} kHz)" if letter else f"{fmid:.1f} kHz"
        for b, lw in ((int(e["branch"]), 1.0), (int(e["partner"]), 0.6)):
            if b < 0:
                continue
            g = res.branch(b)
            x = g["param"].to_numpy(float) * sc
            ax.plot(x, g["f_hz"], color=c, lw=lw)
            ax2.plot(x, g["sigma_ansys"], color=c, lw=lw)
        q = res.points[res.points["track"] == e["track"]].sort_values("point")
        ax.plot(q["param"].to_numpy(float) * sc, q["f_hz"], color=c, lw=3.0, marker=mk, ms=4, label=lab)
        ax2.plot(q["param"].to_numpy(float) * sc, q["sigma_ansys"], color=c, lw=2.0, marker=mk, ms=4)
        if letter:                                   # the label on both panels, at the largest growth
            k = int(np.argmax(q["sigma_ansys"].to_numpy()))
            x_k = float(q["param"].iloc[k]) * sc
            for a_, y_k in ((ax, q["f_hz"].iloc[k]), (ax2, q["sigma_ansys"].iloc[k])):
                a_.annotate(letter, (x_k, float(y_k)), xytext=(3, 3), textcoords="offset points", fontsize=9,
                            color=c, fontweight="bold")
        if onsets and "p_onset" in e and np.isfinite(e["p_onset"]):
            ax2.plot([e["p_onset"] * sc], [0.0], "v", color=c, ms=6)
    ax.set_ylabel("frequency (Hz)")
    ax2.set_ylabel(r"$\sigma/2\pi$ (1/s)")
    ax2.axhline(0, color="0.6", lw=0.6)
    ax2.set_xlabel(xlabel)
    if len(ep):   # below the real-part panel, off the data
        h, lab = ax.get_legend_handles_labels()
        ax2.legend(h, lab, fontsize=9, loc="upper center", bbox_to_anchor=(0.5, -0.32), ncol=2,
                   handlelength=1.5, frameon=False)


@book_style()
def plot_loci(results, titles=None, boxes=None, names=None, min_sigma_ansys=10.0, ylim=(2000, 11000)):
    """Root loci of several cases side by side (Figs 8.1-8.12, 8.17 in the Fig 7.7 style).

    Top row: each significant unstable episode (thick, dots at the grid
    points) and, thin, the tracked branch it lies on and that branch's
    coalescing partner; bottom row: their sigma/2pi.  ``boxes``: per case ``{name: (x0, x1, f0, f1)}`` grey
    rectangles for the thesis's unstable ranges (x in MN/m or mu); ``names``:
    per case ``{episode: label}`` (e.g. :func:`squeal.chapters.ch8.tables.episode_names`):
    a thesis letter gets its colour and marker of :data:`squeal.chapters.style.LETTER_STYLE`,
    every other episode a colour of :data:`~squeal.chapters.style.UNLABELLED_CYCLE` (no letter's),
    and each label is written on the real-part panel too.
    Exact onsets (mu sweeps) as triangles; the legend of each case sits below its real-part
    panel, off the data.
    """
    results = list(results)
    n = len(results)
    names = [dict(x or {}) for x in names] if names is not None else [{}] * n
    # at most two cases per row, so that a figure fits the book's 8.4 in column at full size
    ncol = min(n, 2)
    nrow = -(-n // ncol)
    fig, axs = plt.subplots(2 * nrow, ncol, figsize=(8.4 if n > 1 else 4.6, 4.4 * nrow), squeeze=False,
                            gridspec_kw=dict(height_ratios=[1.6, 1] * nrow))
    for j in range(nrow * ncol):
        a, a2 = axs[2 * (j // ncol), j % ncol], axs[2 * (j // ncol) + 1, j % ncol]
        if j >= n:
            a.set_visible(False)
            a2.set_visible(False)
            continue
        res = results[j]
        a2.sharex(a)
        _draw_locus(res, a, a2, (boxes or [None] * n)[j], names[j], min_sigma_ansys)
        a.tick_params(labelbottom=False)
        a.set_title((titles or [res.name] * n)[j], fontsize=9)
        a.set_ylim(*ylim)
    return fig


@book_style()
def plot_onsets(res, thesis=None, ax=None, names=None):
    """σ/2π of the significant episodes against mu near their onsets (Figs 8.1-8.3).

    ``thesis``: ``{label: mu}`` onsets drawn as dashed vertical lines (a thesis letter in
    its colour); ``names``: ``{episode: label}`` (:func:`squeal.chapters.ch8.tables.episode_names`),
    a lettered episode in its letter's colour and marker, the others in
    :data:`~squeal.chapters.style.UNLABELLED_CYCLE`.  The legend sits beside the axes.
    """
    fig, ax = (ax.figure, ax) if ax is not None else plt.subplots(figsize=(7.4, 2.9))
    ep = res.significant()
    n_plain = 0
    for _, e in ep.iterrows():
        letter = (names or {}).get(int(e["episode"]))
        if str(letter or "").split("/")[0] in LETTER_STYLE:
            c, mk = letter_style(letter)
        else:
            c, mk = UNLABELLED_CYCLE[n_plain % len(UNLABELLED_CYCLE)], "o"
            n_plain += 1
        g = res.branch(int(e["branch"]))
        head = f"{letter}: " if letter else ""
        ax.plot(g["param"], g["sigma_ansys"], "-", marker=mk, color=c, ms=3.5, lw=1,
                label=f"{head}{0.5 * (e['f_first_hz'] + e['f_last_hz']):.0f} Hz, onset {e['p_onset']:.3f}")
        if np.isfinite(e["p_onset"]):
            ax.axvline(e["p_onset"], color=c, lw=0.8)
    y0, y1 = ax.get_ylim()
    for k, (lab, mu) in enumerate(sorted((thesis or {}).items(), key=lambda x: x[1])):
        tc = letter_style(lab)[0] if lab in LETTER_STYLE else "0.3"
        ax.axvline(mu, color=tc, ls="--", lw=0.8)
        # staggered heights: onsets a few hundredths apart must not print on top of each other
        ax.text(mu, y1 - (0.06 + 0.11 * (k % 3)) * (y1 - y0), f" thesis {lab}", fontsize=9, color=tc,
                va="top", bbox=dict(facecolor="white", edgecolor="none", alpha=0.8, pad=0.5))
    ax.axhline(0, color="0.6", lw=0.6)
    ax.set_xlabel(r"friction coefficient $\mu$")
    ax.set_ylabel(r"$\sigma/2\pi$ (1/s)")
    ax.legend(fontsize=9, loc="upper left", bbox_to_anchor=(1.01, 1.0))   # beside, off the data
    return fig


@book_style()
def plot_slot_splits(ours: dict, thesis: dict, orders=range(2, 9), variant: dict | None = None):
    """Doublet separation f2 - f1 against the number of slots for each order (Fig 8.13).

    ``ours``, ``thesis``, ``variant``: ``{slots: DataFrame(order, split_hz)}``;
    lines = ours, markers = thesis, dotted = the rubbing-path variant.
    """
    fig, ax = plt.subplots(figsize=(7.0, 3.4))
    ns = sorted(ours)
    for i, k in enumerate(orders):
        c = OKABE_ITO[i % len(OKABE_ITO)]
        y = [float(ours[n].set_index("order").loc[k, "split_hz"]) for n in ns]
        yt = [float(thesis[n].set_index("order").loc[k, "split_hz"]) for n in ns]
        ax.plot(ns, y, "-", color=c, lw=1.2, label=f"{k}D")
        ax.plot(ns, yt, "o", color=c, ms=5, mfc="none")
        if variant:
            yv = [float(variant[n].set_index("order").loc[k, "split_hz"]) for n in ns]
            ax.plot(ns, yv, ":", color=c, lw=1.0)
    ax.set_xlabel("number of slots")
    ax.set_ylabel(r"$f_2 - f_1$ (Hz)")
    ax.set_xticks(ns)
    ax.legend(fontsize=9, ncol=1, title="lines: ours\ncircles: thesis" + ("\ndotted: variant" if variant else ""),
              title_fontsize=9, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    return fig


@book_style()
def plot_slotted_modes(disc, freqs_hz, slots=6, titles=None, levels=15):
    """Equal-displacement contours of free slotted-disc modes with the slots shaded (Figs 8.14-8.16)."""
    n = len(freqs_hz)
    fig, axs = plt.subplots(1, n, figsize=(2.9 * n, 2.9), squeeze=False)
    md = disc.modes(0.0, 1.5 * max(freqs_hz))
    blk = disc.mesh.blocks[0]
    pos = disc.mesh.index_of(blk.conn)
    tris = np.vstack([pos[:, [0, 1, 2]], pos[:, [0, 2, 3]]])
    xy = disc.mesh.coords * 1e3
    tri = mtri.Triangulation(xy[:, 0], xy[:, 1], tris)
    nominal = np.tile(disc_thickness_m(), blk.n_el // disc_thickness_m().size)
    thin = blk.props["thickness"] < nominal - 1e-6
    for j, f in enumerate(freqs_hz):
        ax = axs[0, j]
        k = int(np.argmin(np.abs(md.freq_hz - f)))
        w = np.nan_to_num(disc.system.nodal_field(md.shapes[:, k])[:, 2])
        lim = np.abs(w).max()
        ax.tricontourf(tri, w, levels=np.linspace(-lim, lim, levels), cmap="RdBu_r")
        ax.tricontour(tri, w, levels=[0.0], colors="k", linewidths=0.8)
        for q in pos[thin]:
            ax.fill(xy[q, 0], xy[q, 1], facecolor="none", edgecolor="k", lw=0.4, hatch="///")
        ax.set_aspect("equal")
        ax.set_xticks([])
        ax.set_yticks([])
        ax.set_title((titles or [f"{md.freq_hz[k]:.0f} Hz"] * n)[j], fontsize=9)
    return fig


@book_style()
def plot_rotation(rs, thesis_peaks=None, offset_deg=3.0):
    """Max real part of M, N (a) and O, P (b) against the rotation angle (Figs 8.18a/b).

    ``rs``: :func:`squeal.chapters.ch8.studies.rotation_summary`.  The top axis of each
    panel gives the thesis's angle (ours + ``offset_deg``);
    ``thesis_peaks``: ``{label: [angles]}`` (thesis convention) as ticks.
    """
    fig, (a, b) = plt.subplots(1, 2, figsize=(8.4, 3.6))
    x = rs["angle_deg"].to_numpy()
    for lab in ("M", "N"):
        c, mk = letter_style(lab)
        a.plot(x, rs[lab], "-", marker=mk, color=c, ms=4, label=f"{lab} (max over $K_c$)")
        for pk in (thesis_peaks or {}).get(lab, []):
            a.axvline(pk - offset_deg, color=c, ls=":", lw=1)
    for lab in ("O", "P"):
        c, mk = letter_style(lab)
        b.plot(x, rs[lab], "-", marker=mk, color=c, ms=4, label=f"{lab} (max over $K_c$)")
        b.plot(x, rs[f"{lab}_at"], "--", marker=mk, mfc="none", color=c, ms=4, lw=0.8, label=f"{lab} at 550 MN/m")
    for ax, t in ((a, "(a) 6D modes M, N"), (b, "(b) 7D / 8D modes O, P")):
        ax.set_xlabel("rotation of the disc, our angle (deg)")
        ax.set_ylabel(r"max $\sigma/2\pi$ (1/s)")
        ax.set_xticks(range(0, 61, 12))
        ax.set_title(t, fontsize=9)
        ax.legend(fontsize=9, loc="upper center", bbox_to_anchor=(0.5, -0.22), ncol=2, frameon=False)  # off the data
        top = ax.secondary_xaxis("top", functions=(lambda v: v + offset_deg, lambda v: v - offset_deg))
        top.set_xlabel("thesis angle (deg)", fontsize=9)
    return fig


@book_style()
def plot_max_real_parts(rows, thesis=None):
    """Bar chart of the largest real part of each case (sigma/2pi) with the thesis's values.

    ``rows``: ``{label: ours}``; ``thesis``: ``{label: value}`` (missing = none printed).
    """
    labels = list(rows)
    x = np.arange(len(labels))
    fig, ax = plt.subplots(figsize=(min(8.4, max(5.0, 0.8 * len(labels) + 1.5)), 3.4))
    ax.bar(x - 0.18, [rows[k] for k in labels], 0.36, color="#2c3e50", label="ours")
    th = [np.nan if (thesis or {}).get(k) is None else thesis[k] for k in labels]
    ax.bar(x + 0.18, th, 0.36, color="#bdc3c7", label="thesis")
    ax.set_xticks(x)
    ax.set_xticklabels(labels, rotation=20, fontsize=9, ha="right")
    ax.set_ylabel(r"largest $\sigma/2\pi$ (1/s)")
    ax.legend(fontsize=9)
    return fig
