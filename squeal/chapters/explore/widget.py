r"""The live stability explorer (ipywidgets): move mu or K_c and watch the modes couple.

:func:`explore` returns an :class:`Explorer` (display it as a notebook cell's last
expression)::

    from squeal.chapters.explore import explore
    explore()

Controls: sliders for mu, K_c (MN/m), K_s (MN/m), the friction-material modulus
factor; choices of the contact distribution, the model form ('reduced' as run, or
'full'), the friction direction ('literal': the deck's global Y; 'tangential'), the
root-locus parameter (K_c or mu) and a mode.  Figures (PNG images, redrawn on each
change):

* the s-plane: ``sigma/2pi`` against frequency in the thesis's 2-11 kHz band,
  unstable modes marked, the selected mode ringed, thesis letters where the book's
  one labelling rule gives them (:func:`squeal.chapters.ch7.tables.letters_on`: on the
  thesis's model at K_s = 2.4, 24 or 240 MN/m, mu = 0.4, on its 50 MN/m K_c grid);
* the root locus ``sigma/2pi`` against K_c (at the current mu) or mu (at the current
  K_c): every eigenvalue in grey, each unstable episode in its own colour with its
  letter, the current value as a vertical line;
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

import ipywidgets as W
import numpy as np
from matplotlib.figure import Figure

from squeal.chapters.ch7 import plots as ch7_plots
from squeal.chapters.ch7 import tables as ch7_tables
from squeal.chapters.explore.live import LiveModel, Structure
from squeal.chapters.style import OKABE_ITO, STABLE, UNSTABLE, book_style
from squeal.solve.cea import instability_threshold
from squeal.thesis import coupled_analysis as ca
from squeal.thesis import letters as thesis_letters
from squeal.thesis.coupled import DISTRIBUTIONS
from squeal.thesis.forms import form_from_alias

__all__ = ["Explorer", "explore", "DEFAULTS"]

#: Starting values of the controls (the Ch 7 baseline at K_c = 300 MN/m).
DEFAULTS = dict(mu=0.4, kc_mn=300.0, ks_mn=24.0, pad_modulus=1.0, distribution="thesis",
                form="reduced", friction="literal", locus="kc")
_TWO_PI = 2 * np.pi
_CACHE = 8          # structures and loci kept
_DPI = 80


def _png(fig) -> bytes:
    fig.set_layout_engine("none")
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=_DPI, pil_kwargs={"compress_level": 1})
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
        Wall and CPU time of every update (``what``, ``wall_s``, ``cpu_s``).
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
        self._fig = Figure(figsize=(10.5, 3.9), layout="none")
        self._mode_fig = Figure(figsize=(10.5, 3.2), layout="none")
        self._ax = None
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

    def _locus(self, live):
        param = self.controls["locus"].value
        other = round(self.mu, 6) if param == "kc" else round(self.kc, 0)
        key = (live.structure, param, other)
        if key not in self._loci:
            sw = live.locus(param, self.kc, self.mu)
            self._loci[key] = (sw, self._letters(live, sw))
            while len(self._loci) > _CACHE:
                self._loci.popitem(last=False)
        return self._loci[key]

    @staticmethod
    def _letters(live, sw) -> dict:
        """Thesis letters of the locus's episodes: the one labelling rule, where it applies.

        The thesis's letters belong to K_c sweeps of the thesis's model (as run) at
        K_s = 2.4, 24 or 240 MN/m; :func:`~squeal.chapters.ch7.tables.letters_on` carries
        them to a sweep only through eigenvalues it shares with the lettered sweep, so
        elsewhere it gives none.
        """
        st = live.structure
        ks_mn = round(st.ks / 1e6, 6)
        if (sw.param != "kc" or ks_mn not in thesis_letters.MODES_AT or st.pad_modulus != 1.0
                or st.form != "reduced"):
            return {}
        return ch7_tables.letters_on(sw, ks_mn)

    # ------------------------------------------------------------------ updates
    def _on_change(self, name):
        def handler(change):
            if not self._quiet:
                self._update(name)
        return handler

    def _update(self, what):
        t0, c0 = time.perf_counter(), time.process_time()
        try:
            live = self.live = self._live()
            if what != "mode":
                self.s = live.eigenvalues(self.kc, self.mu)
                self.sweep, self.letters = self._locus(live)
                self._refresh_modes()
            self._draw(live)
            self._draw_mode(live)
        except Exception as e:  # shown, not raised: a widget callback's traceback is lost
            self.status.value = f"<b>error:</b> {type(e).__name__}: {e}"
            raise
        wall, cpu = time.perf_counter() - t0, time.process_time() - c0
        self.timings.append(dict(what=what, wall_s=wall, cpu_s=cpu))
        n_un = int(np.sum(self._unstable(self.shown)))
        self.status.value = (f"K_c = {self.kc / 1e6:.0f} MN/m, μ = {self.mu:.2f}: "
                             f"{n_un} unstable of {self.shown.size} modes in 2-11 kHz "
                             f"(projected on {live.basis.size} basis vectors; updated in "
                             f"{wall:.2f} s)")

    def plotted_eigenvalues(self) -> np.ndarray:
        """The eigenvalues drawn on the s-plane, read back from its artists (``sigma + j omega``)."""
        ax = self._fig.axes[0]
        pts = [c.get_offsets() for c in ax.collections if c.get_gid() in ("stable", "unstable")]
        xy = np.concatenate([np.asarray(p, float).reshape(-1, 2) for p in pts])
        z = _TWO_PI * (xy[:, 0] + 1j * xy[:, 1])
        return z[np.lexsort((z.real, z.imag))]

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
        ax2.axhline(0, color="0.6", lw=0.6)
        ax2.set_ylabel(r"$\sigma/2\pi$ (1/s)")
        return ax, ax2

    @book_style()
    def _draw_locus(self):
        """The root-locus panel (only when the locus changes)."""
        ax2 = self._ax[1]
        for a in list(ax2.lines) + list(ax2.collections):
            if a is not self._art["cursor"] and a is not ax2.lines[0]:
                a.remove()
        if ax2.get_legend() is not None:
            ax2.get_legend().remove()
        sw = self.sweep
        t = sw.table
        t = t[(t["f_hz"] >= ca.BAND_HZ[0]) & (t["f_hz"] <= ca.BAND_HZ[1])]
        scale = 1e-6 if sw.param == "kc" else 1.0
        ax2.scatter(t["param"] * scale, t["sigma_ansys"], s=5, color="0.75", label="all modes")
        ep = ca.unstable_episodes(sw)
        for j, (_, e) in enumerate(ep.iterrows()):
            g = ca.episode_points(sw, e)
            name = self.letters.get(int(e["episode"]))
            lab = (f"{name}: " if name else "") + f"{e['f_at_max_hz']:.0f} Hz"
            ax2.plot(g["param"] * scale, g["sigma_ansys"], "o-", ms=4, lw=1.6,
                     color=OKABE_ITO[j % len(OKABE_ITO)], label=lab)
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
        self._lim = max(10.0, 1.15 * float(np.abs(t["sigma_ansys"]).max()) if len(t) else 10.0)

    @book_style()
    def _draw(self, live):
        if getattr(self, "_ax", None) is None:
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
        ax.set_xlim(-self._lim, self._lim)
        ax.set_title(f"s-plane at K_c = {self.kc / 1e6:.0f} MN/m, μ = {self.mu:.2f}", fontsize=10)
        cur = self.kc * 1e-6 if self.sweep.param == "kc" else self.mu
        art["cursor"].set_xdata([cur, cur])
        self.figure.value = _png(self._fig)

    @book_style()
    def _draw_mode(self, live):
        k = self.controls["mode"].value
        fig = self._mode_fig
        fig.clear()
        if k < 0:
            self.mode_text.value = "no mode in 2-11 kHz"
            self.mode_figure.value = _png(fig)
            return
        z = self.s[k]
        self._mode_f = z.imag / _TWO_PI
        v = live.mode_vector(self.kc, self.mu, z)
        axs = fig.subplots(1, 4, gridspec_kw=dict(width_ratios=[1.25, 1, 1, 0.8], left=0.02,
                                                  right=0.98, bottom=0.1, top=0.88, wspace=0.15))
        ch7_plots.plot_contours(live.model, v, axs=axs[:3])
        sh = live.energy_shares(v)
        axs[3].bar(list(sh), list(sh.values()), color=["0.55", OKABE_ITO[0], OKABE_ITO[1]])
        axs[3].set_ylim(0, 1)
        axs[3].set_title("kinetic-energy share", fontsize=9)
        axs[3].tick_params(axis="x", labelsize=8)
        order = ca.disc_harmonics(live.model, v).argmax()
        self.mode_text.value = (f"<b>mode {self._mode_f:.0f} Hz</b>, σ/2π = {z.real / _TWO_PI:+.2f} 1/s; "
                                f"disc dominant order {order}; energy: "
                                + ", ".join(f"{c} {x:.0%}" for c, x in sh.items()))
        self.mode_figure.value = _png(fig)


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
