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
letters, cursor, contours, bars -- are drawn over the stored background,
:mod:`squeal.chapters.explore.figures`):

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

import time
from collections import OrderedDict
from contextlib import contextmanager

import ipywidgets as W
import numpy as np

from squeal.chapters.explore import lettering
from squeal.chapters.explore.controls import DEFAULTS, make_controls, start_values
from squeal.chapters.explore.figures import ModeFigure, SPlaneFigure, is_unstable
from squeal.chapters.explore.live import LiveModel, Structure
from squeal.thesis import coupled_analysis as ca

__all__ = ["Explorer", "explore", "DEFAULTS", "PHASES"]

_TWO_PI = 2 * np.pi
#: Phases of an update, timed in :attr:`Explorer.timings` (``<phase>_s``, wall seconds):
#: ``model`` (the structure's model and basis, when rebuilt), ``solve`` (the point's
#: eigen-solve and mode list), ``locus`` (the root locus, when recomputed), ``s-plane`` and
#: ``mode`` (drawing both figures into PNGs, the mode's shape included), ``widgets``
#: (setting the widgets' values: their state serialised and sent to the browser).
PHASES = ("model", "solve", "locus", "s-plane", "mode", "widgets")
_CACHE = 8          # structures and loci kept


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
        c = self.controls = make_controls(v)
        self.status = W.HTML(value="")
        self.figure = W.Image(format="png", layout=W.Layout(max_width="100%"))
        self.mode_figure = W.Image(format="png", layout=W.Layout(max_width="100%"))
        self.mode_text = W.HTML(value="")
        self.timings = []
        self._quiet = False
        self._lives = OrderedDict()
        self._loci = OrderedDict()
        self._splane = SPlaneFigure()
        self._mode_plot = ModeFigure()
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
        n_un = int(np.sum(is_unstable(self.shown)))
        over = "K_c" if self.sweep.param == "kc" else "μ"
        self.status.value = (f"K_c = {self.kc / 1e6:.0f} MN/m, μ = {self.mu:.2f}: "
                             f"{n_un} unstable of {self.shown.size} modes in 2-11 kHz, root locus "
                             f"over {over} (projected on {live.basis.size} basis vectors; updated in "
                             f"{wall:.2f} s)")

    def plotted_eigenvalues(self) -> np.ndarray:
        """The eigenvalues drawn on the s-plane, read back from its artists (``sigma + j omega``)."""
        return self._splane.plotted_eigenvalues()

    def locus_labels(self) -> list:
        """The root-locus panel's episode labels as drawn (its legend: ``'A: 5919 Hz'``, ``'9797 Hz'``)."""
        return self._splane.locus_labels()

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
        un = is_unstable(s[band])
        order = list(band[un][np.argsort(-s[band][un].real)]) + list(band[~un])
        lt = self._point_letters()
        opts = []
        for i in order:
            tag = f" ({lt[i]})" if i in lt else ""
            kind = "unstable" if is_unstable(s[i:i + 1])[0] else "stable"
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

    def _draw(self, live) -> bytes:
        """The s-plane and root-locus figure of the current point (PNG)."""
        return self._splane.png(self.sweep, self.letters, self.shown, self.s, self._point_letters(),
                                self.controls["mode"].value, self.kc, self.mu)

    def _draw_mode(self, live):
        """The selected mode's figure and its line: ``(png, text)``."""
        k = self.controls["mode"].value
        z = None if k < 0 else self.s[k]
        if z is not None:
            self._mode_f = z.imag / _TWO_PI
        return self._mode_plot.png(live, z, self.kc, self.mu)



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
    return Explorer(**start_values(values))
