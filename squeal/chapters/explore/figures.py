"""The explorer's two figures, drawn to PNG: the s-plane with the root locus, and the selected mode.

Each is drawn whole once and then, on a change of K_c, mu or the mode, only its
moving artists (points, letters, cursor, contours, bars) over the stored background
(:class:`squeal.chapters.explore.blit.Blitter`).

* :class:`SPlaneFigure`: ``sigma/2pi`` against frequency in the thesis's 2-11 kHz
  band (unstable modes marked, the selected mode ringed, thesis letters where the
  book's one labelling rule gives them) beside the root locus ``sigma/2pi`` against
  K_c or mu (every eigenvalue in grey, each unstable episode in its own colour with
  its letter, the current value as a vertical line);
* :class:`ModeFigure`: equal-displacement contours of disc, outboard and inboard pad
  (:func:`squeal.chapters.ch7.plots.plot_contours`) and the kinetic-energy shares.
"""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from squeal.chapters.ch7 import plots as ch7_plots
from squeal.chapters.explore.blit import Blitter
from squeal.chapters.style import OKABE_ITO, STABLE, UNSTABLE, book_style, letter_style
from squeal.solve.cea import instability_threshold
from squeal.thesis import coupled_analysis as ca

__all__ = ["SPlaneFigure", "ModeFigure", "is_unstable", "DPI"]

#: Resolution of both figures (dots per inch).
DPI = 80
_TWO_PI = 2 * np.pi


def is_unstable(s) -> np.ndarray:
    """Which eigenvalues ``s`` are unstable: real part above :func:`squeal.solve.cea.instability_threshold`.

    Examples
    --------
    >>> is_unstable(np.array([-1.0 + 6e4j, 50.0 + 6e4j])).tolist()
    [False, True]
    """
    return s.real > instability_threshold(s)


class SPlaneFigure:
    """The s-plane (left) and the root locus (right) of the explorer, as one PNG.

    Attributes
    ----------
    fig : matplotlib.figure.Figure
        The figure (fixed layout: no layout engine per redraw).
    """

    def __init__(self):
        self.fig = Figure(figsize=(10.5, 3.9), dpi=DPI, layout="none")
        self._blit = Blitter(self.fig)
        self._ax = None
        self._drawn_locus = None

    @book_style()
    def _axes(self):
        """The s-plane and locus axes, made once (fixed layout: no layout engine per redraw)."""
        fig = self.fig
        ax = fig.add_axes([0.065, 0.13, 0.27, 0.77])
        ax2 = fig.add_axes([0.41, 0.13, 0.43, 0.77])
        ax.axvline(0, color="0.6", lw=0.8)
        self._art = dict(
            stable=ax.scatter([], [], s=14, color=STABLE, label="stable", gid="stable"),
            unstable=ax.scatter([], [], s=30, color=UNSTABLE, marker="D", label="unstable",
                                gid="unstable"),
            selected=ax.scatter([], [], s=140, facecolors="none", edgecolors="k", lw=1.2,
                                label="selected"),
            cursor=ax2.axvline(0.0, color="k", lw=1.0, ls="--"), texts=[])
        ax.set_ylim(*ca.BAND_HZ)
        ax.set_xlabel(r"real part $\sigma/2\pi$ (1/s)")
        ax.set_ylabel("frequency (Hz)")
        ax.legend(fontsize=8, loc="lower left")
        self._zero = ax2.axhline(0, color="0.6", lw=0.6)
        ax2.set_ylabel(r"$\sigma/2\pi$ (1/s)")
        return ax, ax2

    @book_style()
    def _draw_locus(self, sw, letters, kc, mu):
        """The root-locus panel and the s-plane's limits (only when the locus changes)."""
        ax, ax2 = self._ax
        for a in list(ax2.lines) + list(ax2.collections) + list(ax2.texts):
            if a is not self._art["cursor"] and a is not self._zero:
                a.remove()
        if ax2.get_legend() is not None:
            ax2.get_legend().remove()
        t = sw.table
        t = t[(t["f_hz"] >= ca.BAND_HZ[0]) & (t["f_hz"] <= ca.BAND_HZ[1])]
        scale = 1e-6 if sw.param == "kc" else 1.0
        ax2.scatter(t["param"] * scale, t["sigma_ansys"], s=5, color="0.75", label="all modes")
        ep = ca.unstable_episodes(sw)
        n_plain = 0
        for j, (_, e) in enumerate(ep.iterrows()):
            g = ca.episode_points(sw, e)
            name = letters.get(int(e["episode"]))
            if letters:                      # the book's colour per thesis letter, greys for the rest
                color = letter_style(name, n_plain)[0]
                n_plain += name is None
            else:
                color = OKABE_ITO[j % len(OKABE_ITO)]
            lab = (f"{name}: " if name else "") + f"{e['f_at_max_hz']:.0f} Hz"
            ax2.plot(g["param"] * scale, g["sigma_ansys"], "o-", ms=4, lw=1.6, color=color, label=lab)
            if name:                         # the letter at the episode's largest real part
                k = int(np.argmax(g["sigma_ansys"].to_numpy()))
                ax2.annotate(name, (g["param"].iloc[k] * scale, g["sigma_ansys"].iloc[k]),
                             xytext=(-4, 4), textcoords="offset points", ha="right", fontsize=9,
                             color=color, weight="bold")
        lo, hi = float(sw.values.min()) * scale, float(sw.values.max()) * scale
        pad = 0.03 * (hi - lo)
        ax2.set_xlim(lo - pad, hi + pad)
        top = max(10.0, 1.1 * float(t["sigma_ansys"].max()) if len(t) else 10.0)
        ax2.set_ylim(-top, top)
        ax2.set_xlabel(r"contact stiffness $K_c$ (MN/m)" if sw.param == "kc" else r"friction $\mu$")
        other = f"μ = {mu:.2f}" if sw.param == "kc" else f"K_c = {kc / 1e6:.0f} MN/m"
        ax2.set_title(f"root locus at {other} (unstable episodes, 2-11 kHz)", fontsize=10)
        if len(ep):
            ax2.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0))
        lim = max(10.0, 1.15 * float(np.abs(t["sigma_ansys"]).max()) if len(t) else 10.0)
        ax.set_xlim(-lim, lim)
        self._blit.invalidate()

    @book_style()
    def png(self, sweep, letters, shown, s, point_letters, selected, kc, mu) -> bytes:
        """The s-plane's points, letters, selection and title and the locus's cursor, blitted (PNG).

        Parameters
        ----------
        sweep : CoupledSweep
            The root locus (redrawn when it is another object than last time).
        letters : dict
            ``{episode of the locus: thesis letter}``.
        shown : ndarray
            The eigenvalues drawn (2-11 kHz).
        s : ndarray
            The point's eigenvalues (``point_letters`` and ``selected`` index it).
        point_letters : dict
            ``{index into s: letter}`` written beside the points.
        selected : int
            Index into ``s`` of the ringed mode (-1: none).
        kc, mu : float
            The current point (N/m, -).

        Returns
        -------
        bytes
            The PNG.
        """
        if self._ax is None:
            self._ax = self._axes()
        ax = self._ax[0]
        if self._drawn_locus is not sweep:
            self._draw_locus(sweep, letters, kc, mu)
            self._drawn_locus = sweep
        art = self._art
        un = is_unstable(shown)
        art["stable"].set_offsets(np.column_stack([shown.real[~un], shown.imag[~un]]) / _TWO_PI)
        art["unstable"].set_offsets(np.column_stack([shown.real[un], shown.imag[un]]) / _TWO_PI)
        for txt in art["texts"]:
            txt.remove()
        art["texts"] = [ax.annotate(text, (s[i].real / _TWO_PI, s[i].imag / _TWO_PI),
                                    xytext=(6, 2), textcoords="offset points", fontsize=10,
                                    weight="bold") for i, text in point_letters.items()]
        k = selected
        sel = np.array([[s[k].real, s[k].imag]]) / _TWO_PI if k >= 0 else np.empty((0, 2))
        art["selected"].set_offsets(sel)
        ax.set_title(f"s-plane at K_c = {kc / 1e6:.0f} MN/m, μ = {mu:.2f}", fontsize=10)
        cur = kc * 1e-6 if sweep.param == "kc" else mu
        art["cursor"].set_xdata([cur, cur])
        moving = [art["stable"], art["unstable"], art["selected"], art["cursor"], ax.title,
                  *art["texts"]]
        return self._blit.png(moving)

    def plotted_eigenvalues(self) -> np.ndarray:
        """The eigenvalues drawn on the s-plane, read back from its artists (``sigma + j omega``)."""
        ax = self.fig.axes[0]
        pts = [c.get_offsets() for c in ax.collections if c.get_gid() in ("stable", "unstable")]
        xy = np.concatenate([np.asarray(p, float).reshape(-1, 2) for p in pts])
        z = _TWO_PI * (xy[:, 0] + 1j * xy[:, 1])
        return z[np.lexsort((z.real, z.imag))]

    def locus_labels(self) -> list:
        """The root-locus panel's episode labels as drawn (its legend: ``'A: 5919 Hz'``, ``'9797 Hz'``)."""
        leg = self.fig.axes[1].get_legend()
        return [] if leg is None else [t.get_text() for t in leg.get_texts() if t.get_text() != "all modes"]


class ModeFigure:
    """The selected mode of the explorer: contours of disc and pads and the kinetic-energy shares, as one PNG.

    Attributes
    ----------
    fig : matplotlib.figure.Figure
        The figure (fixed layout).
    """

    def __init__(self):
        self.fig = Figure(figsize=(10.5, 3.2), dpi=DPI, layout="none")
        self._blit = Blitter(self.fig)
        self._axes = None
        self._moving = []

    @book_style()
    def _new_axes(self, live):
        """The mode figure's axes for ``live``'s mesh: contours (limits fixed by a first draw), shares."""
        fig = self.fig
        fig.clear()
        axs = fig.subplots(1, 4, gridspec_kw=dict(width_ratios=[1.25, 1, 1, 0.8], left=0.02,
                                                  right=0.98, bottom=0.1, top=0.88, wspace=0.15))
        names = list(live.model.component_dofs())
        bars = axs[3].bar(names, np.zeros(len(names)), color=["0.55", OKABE_ITO[0], OKABE_ITO[1]])
        axs[3].set_ylim(0, 1)
        axs[3].set_title("kinetic-energy share", fontsize=9)
        axs[3].tick_params(axis="x", labelsize=8)
        self._axes = (live.model, axs, bars)
        self._moving = []
        self._blit.invalidate()

    @book_style()
    def png(self, live, z, kc, mu):
        """The mode ``z`` of ``live`` at (``kc``, ``mu``) drawn over the figure's axes: ``(png, text)``.

        Parameters
        ----------
        live : LiveModel
            The projected model (:class:`squeal.chapters.explore.live.LiveModel`).
        z : complex or None
            The eigenvalue of the mode (None: no mode in the band).
        kc, mu : float
            The current point (N/m, -).

        Returns
        -------
        png : bytes
        text : str
            The mode's line (frequency, sigma/2pi, dominant disc order, energy shares), HTML.
        """
        if self._axes is None or self._axes[0] is not live.model:
            self._new_axes(live)
        _, axs, bars = self._axes
        for a in self._moving:
            a.remove()
        self._moving = []
        if z is None:
            for b in bars:
                b.set_height(0.0)
            return self._blit.png(list(bars)), "no mode in 2-11 kHz"
        f = z.imag / _TWO_PI
        v = live.mode_vector(kc, mu, z)
        before = [set(ax.get_children()) for ax in axs[:3]]
        ch7_plots.plot_contours(live.model, v, axs=axs[:3])
        for ax, old in zip(axs[:3], before):
            self._moving += [a for a in ax.get_children() if a not in old]
            ax.set(xlim=ax.get_xlim(), ylim=ax.get_ylim())   # frozen: the stored background's
        sh = live.energy_shares(v)
        for b, x in zip(bars, sh.values()):
            b.set_height(x)
        order = ca.disc_harmonics(live.model, v).argmax()
        text = (f"<b>mode {f:.0f} Hz</b>, σ/2π = {z.real / _TWO_PI:+.2f} 1/s; "
                f"disc dominant order {order}; energy: "
                + ", ".join(f"{c} {x:.0%}" for c, x in sh.items()))
        return self._blit.png(self._moving + list(bars)), text
