r"""The live stability explorer (ipywidgets): move mu or K_c and watch the modes couple.

:func:`explore` returns an :class:`Explorer` (display it as a notebook cell's last
expression)::

    from squeal.chapters.explore import explore
    explore()

Controls: sliders for mu, K_c (MN/m), K_s (MN/m), the friction-material modulus
factor; choices of the contact distribution, the model form ('reduced' as run, or
'full'), the friction direction ('literal': the deck's global Y; 'tangential'), the
root-locus parameter (K_c or mu) and a mode.  Figures (PNG images; each is drawn
whole once, and on a change of K_c, mu or the mode only its moving artists -- points,
letters, cursor, contours, bars -- are drawn over the stored background, :class:`_Blitter`):

* the s-plane: ``sigma/2pi`` against frequency in the thesis's 2-11 kHz band,
  unstable modes marked, the selected mode ringed, thesis letters where the book's
  one labelling rule gives them (:mod:`squeal.chapters.explore.lettering`) and the
  current point is a grid point of the locus;
* the root locus ``sigma/2pi`` against K_c (at the current mu) or mu (at the current
  K_c): every eigenvalue in grey, each unstable episode in its own colour with its
  letter, the current value as a vertical line.  Letters: over K_c those of Ch 7 (the
  thesis's model as run at K_s = 2.4, 24 or 240 MN/m, mu = 0.4, on its 50 MN/m grid),
  over mu those of Ch 8, §8.3 (A-C: the thesis's model as run at K_c = 300 MN/m, mu on
  a 0.05 grid), each decided on its chapter's own sweep;
* the selected mode: equal-displacement contours of disc, outboard and inboard pad
  (:func:`squeal.chapters.ch7.plots.plot_contours`) and the kinetic-energy shares.

A change of K_c or mu is one projected eigen-solve (:class:`~squeal.chapters.explore.live.LiveModel`);
a change of the other parameter than the locus's recomputes the locus (cached per
value); a structural change (K_s, modulus factor, distribution, form, friction direction)
rebuilds the model and its basis (cached per structure) while the status line says so.
"""

from __future__ import annotations

import io
import time
from collections import OrderedDict
from contextlib import contextmanager

import ipywidgets as W
import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from PIL import Image

from squeal.chapters.ch7 import plots as ch7_plots
from squeal.chapters.explore import lettering
from squeal.chapters.explore.live import LiveModel, Structure
from squeal.chapters.style import OKABE_ITO, STABLE, UNSTABLE, book_style, letter_style
from squeal.solve.cea import instability_threshold
from squeal.thesis import coupled_analysis as ca
from squeal.thesis.coupled import DISTRIBUTIONS
from squeal.thesis.forms import form_from_alias

__all__ = ["Explorer", "explore", "DEFAULTS", "PHASES"]

#: Starting values of the controls (the Ch 7 baseline at K_c = 300 MN/m).
DEFAULTS = dict(mu=0.4, kc_mn=300.0, ks_mn=24.0, pad_modulus=1.0, distribution="thesis",
                form="reduced", friction="literal", locus="kc")
_TWO_PI = 2 * np.pi
#: Phases of an update, timed in :attr:`Explorer.timings` (``<phase>_s``, wall seconds):
#: ``model`` (the structure's model and basis, when rebuilt), ``solve`` (the point's
#: eigen-solve and mode list), ``locus`` (the root locus, when recomputed), ``s-plane`` and
#: ``mode`` (drawing both figures into PNGs, the mode's shape included), ``widgets``
#: (setting the widgets' values: their state serialised and sent to the browser).
PHASES = ("model", "solve", "locus", "s-plane", "mode", "widgets")
_CACHE = 8          # structures and loci kept
_DPI = 80


class _Blitter:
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


class Explorer(W.VBox):
    """The explorer widget (module docstring); build it with :func:`explore`.

    Attributes
    ----------
    controls : dict
        The input widgets by name: ``mu``, ``kc``, ``ks``, ``pad_modulus``,
        ``distribution``, ``form``, ``friction``, ``locus``, ``mode``.
    status : ipywidgets.HTML
        What is computed now (the busy indicator) and the last update's time.
    live : LiveModel
        The current structure, projected.
    s : ndarray
        Eigenvalues of the current point in the solved band (1.5-12 kHz).
    shown : ndarray
        The eigenvalues drawn on the s-plane (2-11 kHz), as plotted.
    sweep : CoupledSweep
        The current root locus.
    letters : dict
        ``{episode of the locus: thesis letter}`` (empty where the rule gives none).
    timings : list of dict
        Wall and CPU time of every update (``what``, ``wall_s``, ``cpu_s``), the wall time
        until its first figure was shown (``first_s``: the new point over the previous
        locus when the locus must be recomputed, else ``wall_s``) and the wall time of each
        of its :data:`PHASES` (``solve_s``, ``s-plane_s``, ...).
    """

    def __init__(self, **values):
        v = {**DEFAULTS, **values}
        st = dict(continuous_update=False, style={"description_width": "9em"},
                  layout=W.Layout(width="340px"))
        c = self.controls = {
            "mu": W.FloatSlider(value=v["mu"], min=0.0, max=0.7, step=0.01, readout_format=".2f",
                                description="friction μ", **st),
            "kc": W.FloatSlider(value=v["kc_mn"], min=50.0, max=600.0, step=10.0,
                                readout_format=".0f", description="K_c (MN/m)", **st),
            "ks": W.FloatLogSlider(value=v["ks_mn"], base=10, min=np.log10(2.4), max=np.log10(240.0),
                                   step=0.05, readout_format=".3g", description="K_s (MN/m)", **st),
            "pad_modulus": W.FloatSlider(value=v["pad_modulus"], min=0.5, max=1.5, step=0.1,
                                         readout_format=".1f", description="pad modulus ×", **st),
            "distribution": W.Dropdown(options=list(DISTRIBUTIONS), value=v["distribution"],
                                       description="distribution", style=st["style"]),
            "form": W.ToggleButtons(options=[("as run (reduced)", "reduced"),
                                                   ("full FE", "full")],
                                          value=v["form"], description="model form",
                                          style=st["style"]),
            "friction": W.ToggleButtons(options=[("global Y (deck)", "literal"),
                                                 ("tangential", "tangential")],
                                        value=v["friction"], description="friction along",
                                        style=st["style"]),
            "locus": W.ToggleButtons(options=[("K_c", "kc"), ("μ", "mu")], value=v["locus"],
                                     description="root locus over", style=st["style"]),
            "mode": W.Dropdown(options=[("-", -1)], value=-1, description="mode",
                               style=st["style"], layout=W.Layout(width="420px")),
        }
        self.status = W.HTML(value="")
        self.figure = W.Image(format="png", layout=W.Layout(max_width="100%"))
        self.mode_figure = W.Image(format="png", layout=W.Layout(max_width="100%"))
        self.mode_text = W.HTML(value="")
        self.timings = []
        self._quiet = False
        self._lives = OrderedDict()
        self._loci = OrderedDict()
        self._fig = Figure(figsize=(10.5, 3.9), dpi=_DPI, layout="none")
        self._mode_fig = Figure(figsize=(10.5, 3.2), dpi=_DPI, layout="none")
        self._blit = _Blitter(self._fig)
        self._mode_blit = _Blitter(self._mode_fig)
        self._ax = None
        self._mode_axes = None
        self._mode_moving = []
        left = W.VBox([c["mu"], c["kc"], c["ks"], c["pad_modulus"], c["distribution"]])
        right = W.VBox([c["form"], c["friction"], c["locus"], c["mode"]])
        super().__init__([W.HBox([left, right]), self.status, self.figure, self.mode_text,
                          self.mode_figure])
        self.add_class("sq-explorer")
        self.figure.add_class("sq-explorer-figure")
        self.status.add_class("sq-explorer-status")
        self._update("start")
        for name in ("mu", "kc", "ks", "pad_modulus", "distribution", "form", "friction",
                     "locus", "mode"):
            c[name].observe(self._on_change(name), names="value")

    # ------------------------------------------------------------------ state
    @property
    def kc(self) -> float:
        """Current K_c, N/m."""
        return float(self.controls["kc"].value) * 1e6

    @property
    def mu(self) -> float:
        """Current friction coefficient."""
        return float(self.controls["mu"].value)

    def structure(self) -> Structure:
        """The current :class:`Structure` of the controls."""
        c = self.controls
        return Structure(ks=float(np.round(c["ks"].value, 6)) * 1e6,
                         pad_modulus=float(np.round(c["pad_modulus"].value, 6)),
                         distribution=c["distribution"].value, form=c["form"].value,
                         pad_friction_frame=c["friction"].value)

    def _busy(self, text):
        self.status.value = f"<b>⏳ {text}</b>"
        for w in self.controls.values():
            w.disabled = True

    def _idle(self):
        for w in self.controls.values():
            w.disabled = False

    def _live(self) -> LiveModel:
        key = self.structure()
        if key not in self._lives:
            self._busy(f"rebuilding the model and its projection basis (K_s = {key.ks / 1e6:.3g} MN/m, "
                       f"pad modulus × {key.pad_modulus:g}, {key.distribution}, {key.form}, "
                       f"{key.pad_friction_frame}) ...")
            try:
                self._lives[key] = LiveModel(key)
            finally:
                self._idle()
            while len(self._lives) > _CACHE:
                self._lives.popitem(last=False)
        self._lives.move_to_end(key)
        return self._lives[key]

    def _locus_key(self, live):
        param = self.controls["locus"].value
        other = round(self.mu, 6) if param == "kc" else round(self.kc, 0)
        return (live.structure, param, other)

    def _point_first(self, live, t0) -> float:
        """Show the new point at once, over the previous locus, before the locus is recomputed.

        Moving the parameter the locus is *not* drawn over (mu for a K_c locus, K_c for a
        mu locus) needs a new locus (12-15 eigen-solves with vectors, about 1 s); the
        point itself is one projected solve.  The s-plane is drawn first with the new
        point, the status line says the locus is being recomputed, and the complete
        figure follows.  Returns the seconds until the first figure was shown.
        """
        with self._phase("solve"):
            self._refresh_modes()
        with self._phase("s-plane"):
            png = self._draw(live)
        over = "K_c" if self.sweep.param == "kc" else "μ"
        other = f"μ = {self.mu:.2f}" if self.sweep.param == "kc" else f"K_c = {self.kc / 1e6:.0f} MN/m"
        self.status.value = (f"<b>⏳ the point is current; recomputing the root locus over {over} "
                             f"at {other} ...</b>")
        self._show(self.figure, png)
        return time.perf_counter() - t0

    def _locus(self, live):
        key = self._locus_key(live)
        param = key[1]
        if key not in self._loci:
            sw = live.locus(param, self.kc, self.mu)
            self._loci[key] = (sw, self._letters(live, sw))
            while len(self._loci) > _CACHE:
                self._loci.popitem(last=False)
        return self._loci[key]

    def _letters(self, live, sw) -> dict:
        """Thesis letters of the locus's episodes: the one labelling rule, where it applies.

        Over K_c, the Ch 7 letters (the thesis's model as run at K_s = 2.4, 24 or
        240 MN/m); over mu, the §8.3 letters A-C of Ch 8 (the thesis's model as run at
        K_c = 300 MN/m), each decided on its chapter's sweep and carried to this one only
        through eigenvalues the two share (:mod:`squeal.chapters.explore.lettering`), so
        elsewhere there are none.  The Ch 8 case is computed the first time it is needed
        (the status line says so).
        """
        st = live.structure
        if st.pad_modulus != 1.0 or st.form != "reduced":
            return {}
        if sw.param == "kc":
            return lettering.kc_letters_on(sw, round(st.ks / 1e6, 6))
        if st != Structure() or not np.isclose(self.kc, lettering.mu_case().kc, rtol=1e-9, atol=0.0):
            return {}
        if lettering.mu_case_result.cache_info().currsize == 0:
            self._busy("deciding the §8.3 letters A-C on the Ch 8 friction study at K_c = 300 MN/m "
                       "(once) ...")
            try:
                lettering.mu_case_result()
            finally:
                self._idle()
        return lettering.mu_letters_on(sw, self.kc)

    # ------------------------------------------------------------------ updates
    def _on_change(self, name):
        def handler(change):
            if not self._quiet:
                self._update(name)
        return handler

    @contextmanager
    def _phase(self, name):
        """Add the wall time of the block to phase ``name`` of the current update."""
        t = time.perf_counter()
        try:
            yield
        finally:
            self._phases[name] = self._phases.get(name, 0.0) + time.perf_counter() - t

    def _show(self, widget, value):
        """Set a widget's value (its state serialised and sent to the browser), timed as ``widgets``."""
        with self._phase("widgets"):
            widget.value = value

    def _update(self, what):
        t0, c0 = time.perf_counter(), time.process_time()
        self._phases = {}
        try:
            before = getattr(self, "live", None)
            with self._phase("model"):
                live = self.live = self._live()
            first = None
            if what != "mode":
                with self._phase("solve"):
                    self.s = live.eigenvalues(self.kc, self.mu)
                if (before is live and self._locus_key(live) not in self._loci
                        and getattr(self, "sweep", None) is not None
                        and self.sweep.param == self.controls["locus"].value):
                    first = self._point_first(live, t0)
                with self._phase("locus"):
                    self.sweep, self.letters = self._locus(live)
                with self._phase("solve"):
                    self._refresh_modes()
            with self._phase("s-plane"):
                png = self._draw(live)
            self._show(self.figure, png)
            with self._phase("mode"):
                png, text = self._draw_mode(live)
            self._show(self.mode_figure, png)
            self._show(self.mode_text, text)
        except Exception as e:  # shown, not raised: a widget callback's traceback is lost
            self.status.value = f"<b>error:</b> {type(e).__name__}: {e}"
            raise
        wall, cpu = time.perf_counter() - t0, time.process_time() - c0
        self.timings.append(dict(what=what, wall_s=wall, cpu_s=cpu,
                                 first_s=wall if first is None else first,
                                 **{f"{k}_s": self._phases.get(k, 0.0) for k in PHASES}))
        n_un = int(np.sum(self._unstable(self.shown)))
        over = "K_c" if self.sweep.param == "kc" else "μ"
        self.status.value = (f"K_c = {self.kc / 1e6:.0f} MN/m, μ = {self.mu:.2f}: "
                             f"{n_un} unstable of {self.shown.size} modes in 2-11 kHz, root locus "
                             f"over {over} (projected on {live.basis.size} basis vectors; updated in "
                             f"{wall:.2f} s)")

    def plotted_eigenvalues(self) -> np.ndarray:
        """The eigenvalues drawn on the s-plane, read back from its artists (``sigma + j omega``)."""
        ax = self._fig.axes[0]
        pts = [c.get_offsets() for c in ax.collections if c.get_gid() in ("stable", "unstable")]
        xy = np.concatenate([np.asarray(p, float).reshape(-1, 2) for p in pts])
        z = _TWO_PI * (xy[:, 0] + 1j * xy[:, 1])
        return z[np.lexsort((z.real, z.imag))]

    def locus_labels(self) -> list:
        """The root-locus panel's episode labels as drawn (its legend: ``'A: 5919 Hz'``, ``'9797 Hz'``)."""
        leg = self._fig.axes[1].get_legend()
        return [] if leg is None else [t.get_text() for t in leg.get_texts() if t.get_text() != "all modes"]

    @staticmethod
    def _unstable(s):
        return s.real > instability_threshold(s)

    def _point_letters(self) -> dict:
        """``{index into self.s: letter}`` where the current point is a grid point of the locus."""
        sw, lt = self.sweep, self.letters
        if not lt:
            return {}
        cur = self.kc if sw.param == "kc" else self.mu
        hit = np.flatnonzero(np.isclose(sw.values, cur, rtol=1e-12, atol=0.0))
        if not hit.size:
            return {}
        if getattr(self, "_tracks_of", (None,))[0] is not sw:
            ep = ca.unstable_episodes(sw)
            self._tracks_of = (sw, ca.unstable_points(sw),
                               {int(e["track"]): lt[int(e["episode"])] for _, e in ep.iterrows()
                                if int(e["episode"]) in lt})
        _, u, track_letter = self._tracks_of
        out = {}
        for _, r in u[u["point"] == int(hit[0])].iterrows():
            if int(r["track"]) in track_letter:
                z = complex(r["sigma"], r["omega"])
                i = int(np.argmin(np.abs(self.s - z)))
                if abs(self.s[i] - z) <= 1e-6 * abs(z):
                    out[i] = track_letter[int(r["track"])]
        return out

    def _refresh_modes(self):
        """Mode choices: unstable first (largest sigma first), then by frequency; keep the nearest."""
        s = self.s
        f = s.imag / _TWO_PI
        band = np.flatnonzero((f >= ca.BAND_HZ[0]) & (f <= ca.BAND_HZ[1]))
        self.shown = s[band]
        un = self._unstable(s[band])
        order = list(band[un][np.argsort(-s[band][un].real)]) + list(band[~un])
        lt = self._point_letters()
        opts = []
        for i in order:
            tag = f" ({lt[i]})" if i in lt else ""
            kind = "unstable" if self._unstable(s[i:i + 1])[0] else "stable"
            opts.append((f"{f[i]:.0f} Hz, σ/2π = {s[i].real / _TWO_PI:+.1f} 1/s, {kind}{tag}", int(i)))
        old = getattr(self, "_mode_f", None)
        pick = order[0] if order else -1
        if old is not None and order:
            pick = order[int(np.argmin(np.abs(f[order] - old)))]
        mode = self.controls["mode"]
        self._quiet = True          # the choices follow the point: no redraw of their own
        try:
            mode.options = opts or [("-", -1)]
            mode.value = int(pick)
        finally:
            self._quiet = False

    @book_style()
    def _axes(self):
        """The s-plane and locus axes, made once (fixed layout: no layout engine per redraw)."""
        fig = self._fig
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
    def _draw_locus(self):
        """The root-locus panel and the s-plane's limits (only when the locus changes)."""
        ax, ax2 = self._ax
        for a in list(ax2.lines) + list(ax2.collections) + list(ax2.texts):
            if a is not self._art["cursor"] and a is not self._zero:
                a.remove()
        if ax2.get_legend() is not None:
            ax2.get_legend().remove()
        sw = self.sweep
        t = sw.table
        t = t[(t["f_hz"] >= ca.BAND_HZ[0]) & (t["f_hz"] <= ca.BAND_HZ[1])]
        scale = 1e-6 if sw.param == "kc" else 1.0
        ax2.scatter(t["param"] * scale, t["sigma_ansys"], s=5, color="0.75", label="all modes")
        ep = ca.unstable_episodes(sw)
        n_plain = 0
        for j, (_, e) in enumerate(ep.iterrows()):
            g = ca.episode_points(sw, e)
            name = self.letters.get(int(e["episode"]))
            if self.letters:                 # the book's colour per thesis letter, greys for the rest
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
        other = f"μ = {self.mu:.2f}" if sw.param == "kc" else f"K_c = {self.kc / 1e6:.0f} MN/m"
        ax2.set_title(f"root locus at {other} (unstable episodes, 2-11 kHz)", fontsize=10)
        if len(ep):
            ax2.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0))
        lim = max(10.0, 1.15 * float(np.abs(t["sigma_ansys"]).max()) if len(t) else 10.0)
        ax.set_xlim(-lim, lim)
        self._blit.invalidate()

    @book_style()
    def _draw(self, live) -> bytes:
        """The s-plane's points, letters, selection and title and the locus's cursor, blitted (PNG)."""
        if self._ax is None:
            self._ax = self._axes()
        ax = self._ax[0]
        if getattr(self, "_drawn_locus", None) is not self.sweep:
            self._draw_locus()
            self._drawn_locus = self.sweep
        art = self._art
        s = self.shown
        un = self._unstable(s)
        art["stable"].set_offsets(np.column_stack([s.real[~un], s.imag[~un]]) / _TWO_PI)
        art["unstable"].set_offsets(np.column_stack([s.real[un], s.imag[un]]) / _TWO_PI)
        for txt in art["texts"]:
            txt.remove()
        art["texts"] = [ax.annotate(text, (self.s[i].real / _TWO_PI, self.s[i].imag / _TWO_PI),
                                    xytext=(6, 2), textcoords="offset points", fontsize=10,
                                    weight="bold") for i, text in self._point_letters().items()]
        k = self.controls["mode"].value
        sel = np.array([[self.s[k].real, self.s[k].imag]]) / _TWO_PI if k >= 0 else np.empty((0, 2))
        art["selected"].set_offsets(sel)
        ax.set_title(f"s-plane at K_c = {self.kc / 1e6:.0f} MN/m, μ = {self.mu:.2f}", fontsize=10)
        cur = self.kc * 1e-6 if self.sweep.param == "kc" else self.mu
        art["cursor"].set_xdata([cur, cur])
        moving = [art["stable"], art["unstable"], art["selected"], art["cursor"], ax.title,
                  *art["texts"]]
        return self._blit.png(moving)

    @book_style()
    def _new_mode_axes(self, live):
        """The mode figure's axes for ``live``'s mesh: contours (limits fixed by a first draw), shares."""
        fig = self._mode_fig
        fig.clear()
        axs = fig.subplots(1, 4, gridspec_kw=dict(width_ratios=[1.25, 1, 1, 0.8], left=0.02,
                                                  right=0.98, bottom=0.1, top=0.88, wspace=0.15))
        names = list(live.model.component_dofs())
        bars = axs[3].bar(names, np.zeros(len(names)), color=["0.55", OKABE_ITO[0], OKABE_ITO[1]])
        axs[3].set_ylim(0, 1)
        axs[3].set_title("kinetic-energy share", fontsize=9)
        axs[3].tick_params(axis="x", labelsize=8)
        self._mode_axes = (live.model, axs, bars)
        self._mode_moving = []
        self._mode_blit.invalidate()

    @book_style()
    def _draw_mode(self, live):
        """The selected mode's contours and energy shares over the mode figure's axes: ``(png, text)``."""
        k = self.controls["mode"].value
        if self._mode_axes is None or self._mode_axes[0] is not live.model:
            self._new_mode_axes(live)
        _, axs, bars = self._mode_axes
        for a in self._mode_moving:
            a.remove()
        self._mode_moving = []
        if k < 0:
            for b in bars:
                b.set_height(0.0)
            return self._mode_blit.png(list(bars)), "no mode in 2-11 kHz"
        z = self.s[k]
        self._mode_f = z.imag / _TWO_PI
        v = live.mode_vector(self.kc, self.mu, z)
        before = [set(ax.get_children()) for ax in axs[:3]]
        ch7_plots.plot_contours(live.model, v, axs=axs[:3])
        for ax, old in zip(axs[:3], before):
            self._mode_moving += [a for a in ax.get_children() if a not in old]
            ax.set(xlim=ax.get_xlim(), ylim=ax.get_ylim())   # frozen: the stored background's
        sh = live.energy_shares(v)
        for b, x in zip(bars, sh.values()):
            b.set_height(x)
        order = ca.disc_harmonics(live.model, v).argmax()
        text = (f"<b>mode {self._mode_f:.0f} Hz</b>, σ/2π = {z.real / _TWO_PI:+.2f} 1/s; "
                                f"disc dominant order {order}; energy: "
                                + ", ".join(f"{c} {x:.0%}" for c, x in sh.items()))
        return self._mode_blit.png(self._mode_moving + list(bars)), text


def explore(**values) -> Explorer:
    """The live stability explorer, ready to display (a notebook cell's last expression).

    Parameters
    ----------
    **values
        Starting values of the controls (default :data:`DEFAULTS`): ``mu``,
        ``kc_mn``, ``ks_mn``, ``pad_modulus``, ``distribution``, ``form``
        (``'reduced'`` / ``'full'``), ``friction`` (``'literal'`` / ``'tangential'``),
        ``locus`` (``'kc'`` / ``'mu'``).

    Returns
    -------
    Explorer

    Examples
    --------
    >>> ex = explore(kc_mn=150.0)
    >>> ex.controls["kc"].value = 200.0      # as a reader moving the slider
    >>> round(ex.kc / 1e6)
    200
    """
    if "components" in values:          # the deprecated name of ``form``
        values["form"] = form_from_alias(values.get("form"), values.pop("components"), given=True)
    bad = sorted(set(values) - set(DEFAULTS))
    if bad:
        raise ValueError(f"unknown control(s) {bad}; valid: {sorted(DEFAULTS)}")
    return Explorer(**values)
