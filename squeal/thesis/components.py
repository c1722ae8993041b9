r"""Builders for the thesis's component models (disc and pads), every parameter overridable.

The defaults are the Appendix II decks as transcribed into ``data/`` (see
``data/transcription_note.md``):

Disc (SUBDISC, thesis §4.3.1, Appendix II lines 3495-3579)
    Flat annulus of 4-node shells (ANSYS STIF63 analogue) between the radial
    stations 68, 78.5, 89.5, 98.5, 107.5 and 120 mm, 60 segments of 6 degrees;
    the inner ring of elements is 8.3 mm thick (real set 13), the other four
    10.2 mm (real set 14); grey cast iron E = 120 GPa, rho = 7520 kg/m^3 (deck;
    the text of §8.7 gives 7250), nu = 0.3 (ANSYS default, the deck gives none).
    All nodes are rotated into the cylindrical nodal system (``NROTAT,ALL``)
    and the inner periphery is pinned: UX, UY, UZ fixed, rotations free
    (deck line 3552).  Node numbers 20010 + 100 k + 2 j (segment k, station j)
    as the deck's NGEN generates them.

Pads (SUBPAD1 / SUBPAD2, thesis §4.4.1, lines 3580-4238)
    8-node bricks with incompatible modes (ANSYS STIF45 analogue) incl. the
    deck's degenerate wedges; backplate mild steel E = 207 GPa,
    rho = 7725 kg/m^3, friction material E = 8 GPa, rho = 2500 kg/m^3 (deck
    values; the text of §4.4.1 gives 205 GPa, 7750 and 2250 kg/m^3); nu = 0.3
    (ANSYS default).  Free-free for the Chapter 4 modal analysis; the deck's
    support springs (piston ring / paw nodes to fixed ground) can be added.

Each model solves its real eigenproblem once per band and caches it.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np
import pandas as pd
import scipy.linalg as sla
import scipy.sparse as sp
from numpy.polynomial import legendre as _leg

from squeal.fe.assembly import Assembly, Constrained, assemble, cylindrical_frames
from squeal.fe.mesh import Mesh, cylindrical_to_cartesian
from squeal.fe.refine import Refinement, check_refine
from squeal.io import checks, deck
from squeal.solve.modal import DiscModes, Modes, disc_mode_order, guyan, guyan_compare, solve_modes

__all__ = [
    "clear_caches",
    "disc_radii_m",
    "disc_thickness_m",
    "ComponentModel",
    "DiscModel",
    "PAD_LABEL_RULE",
    "PadModel",
    "disc_model",
    "disc_mesh",
    "pad_model",
    "pad_mesh",
    "pad_model_backplate",
    "pad_reading_moves",
    "refined_disc_stations",
    "refined_disc_mesh",
]



@lru_cache(maxsize=1)
def _disc() -> deck.DeckModel:
    """The SUBDISC deck, read on first use (nothing is read at import time)."""
    return deck.disc_deck()


def clear_caches() -> None:
    """Forget the cached SUBDISC deck (read again from ``data/`` on next use).

    The component models cache their own modes (per model object).

    Examples
    --------
    >>> clear_caches()
    """
    _disc.cache_clear()


def disc_radii_m() -> np.ndarray:
    """Radial node stations of the thesis disc (deck lines 3523-3528), m (a new array).

    Examples
    --------
    >>> disc_radii_m() * 1e3
    array([ 68. ,  78.5,  89.5,  98.5, 107.5, 120. ])
    """
    return np.sort(_disc().nodes["r_m"].unique())


def disc_thickness_m() -> np.ndarray:
    """Shell thickness per radial ring of elements (real sets 13, 14, 14, 14, 14), m (a new array).

    Examples
    --------
    >>> disc_thickness_m() * 1e3
    array([ 8.3, 10.2, 10.2, 10.2, 10.2])
    """
    rc = _disc().real_constants.set_index("real")["value"]
    return np.array([rc.loc[13]] + [rc.loc[14]] * (disc_radii_m().size - 2))


def _disc_mat():
    return _disc().materials.loc[1]

_DISC_FIRST_NODE = 20010
_INNER_EDGES = {"pinned": ("ux", "uy", "uz"), "clamped": ("ux", "uy", "uz", "rx", "ry", "rz")}


def _positive(name, value, unit):
    return checks.reals(name, value, 0.0, unit=unit, lo_open=True)


def _poisson(nu):
    return float(checks.quantity("poisson", "nu (Poisson ratio)", nu, allow_extreme=True))


#: Largest shell aspect ratio (radial / circumferential element length) accepted without
#: ``allow_extreme``: the common FE element-shape warning limit (ANSYS SHAPE: 20).  Past it the
#: mesh is refined in one direction only: 2000 segments on the deck radii (ratio 49) makes the
#: sparse factorisation fall back to pivoting and the band solve does not finish.
_MAX_ASPECT = 20.0


def _check_disc_size(radii_m, n_segments, allow_extreme):
    """Memory guard and element-shape check of a disc mesh, before it is built."""
    r = disc_radii_m() if radii_m is None else np.sort(np.atleast_1d(np.asarray(radii_m, float)))
    # peak of build + band solve, the factorisations' fill included (benchmarks/bench_memory.py)
    checks.model_memory_guard("n_segments", n_segments * r.size * 6, "shell",
                              what=f"a disc of {n_segments} x {r.size} nodes")
    if allow_extreme or r.size < 2:
        return
    dr, ds = np.diff(r), 2 * np.pi * r[:-1] / n_segments
    aspect = np.maximum(dr / ds, ds / dr)
    k = int(np.argmax(aspect))
    if aspect[k] > _MAX_ASPECT:
        raise ValueError(f"n_segments={n_segments} with these radii gives shell elements of aspect ratio "
                         f"{aspect[k]:.3g} (radial {dr[k] * 1e3:.3g} mm / circumferential {ds[k] * 1e3:.3g} "
                         f"mm at r = {r[k] * 1e3:.4g} mm), above {_MAX_ASPECT:g}: refine the radii too "
                         "(radii_m) or pass allow_extreme=True")


def _read_only(modes: Modes) -> Modes:
    """The cached modes with read-only arrays (a caller cannot change the next result)."""
    for a in (modes.freq_hz, modes.eigval, modes.shapes):
        a.flags.writeable = False
    return modes


@dataclass
class ComponentModel:
    """A constrained component with cached real modes.

    Attributes
    ----------
    name : str
    mesh : Mesh
    assembly : Assembly
        Global K and M in the nodal coordinate systems.
    system : Constrained
        K and M over the free DOFs.
    """

    name: str
    mesh: Mesh
    assembly: Assembly
    system: Constrained
    _cache: dict = field(default_factory=dict, repr=False)

    @property
    def n_dof(self) -> int:
        """Number of free DOFs."""
        return self.system.K.shape[0]

    def modes(self, fmin_hz: float = 0.0, fmax_hz: float = 14000.0) -> Modes:
        """All real modes with fmin_hz <= f <= fmax_hz (sparse shift-invert, cached; read-only arrays)."""
        if not (np.isfinite(fmin_hz) and np.isfinite(fmax_hz) and 0 <= fmin_hz < fmax_hz):
            raise ValueError(f"need 0 <= fmin_hz < fmax_hz, got {fmin_hz!r}, {fmax_hz!r}")
        key = (float(fmin_hz), float(fmax_hz))
        if key not in self._cache:
            self._cache[key] = _read_only(solve_modes(self.system.K, self.system.M, band_hz=key))
        return self._cache[key]

    def natural_frequencies(self, fmin_hz: float = 0.0, fmax_hz: float = 14000.0) -> np.ndarray:
        """Sorted natural frequencies (Hz) in the band."""
        return np.sort(self.modes(fmin_hz, fmax_hz).freq_hz)

    def nodal_shapes(self, fmin_hz: float = 0.0, fmax_hz: float = 14000.0, frame: str = "global"):
        """Mode shapes per node, array (n_nodes, 6, m) (NaN where a node lacks a DOF)."""
        return self.system.nodal_field(self.modes(fmin_hz, fmax_hz).shapes, frame)

    def master_index(self, masters) -> np.ndarray:
        """Free-set indices of master DOFs ``[(node_ids, dof), ...]`` (sorted, unique)."""
        idx = np.concatenate([np.atleast_1d(self.system.index(n, d)) for n, d in masters])
        return np.unique(idx)

    def guyan(self, masters, band_hz=(1000.0, 14000.0)):
        """Guyan-reduced vs full frequencies for master DOFs ``[(node_ids, dof), ...]``."""
        return guyan_compare(self.system.K, self.system.M, self.master_index(masters),
                             band_hz=band_hz)

    def guyan_modes(self, masters, fmin_hz: float = 1000.0, fmax_hz: float = 14000.0) -> Modes:
        """Modes of the Guyan-reduced model (thesis eqs 4.7, 4.11, 4.12) in a band.

        The reduced eigenproblem K_hat u_m = omega^2 M_hat u_m is solved densely
        and each mode is expanded to all free DOFs with the static Guyan
        transformation u = T u_m (eq 4.5 with F_s = 0), so the shapes can be
        classified like full-model modes.  Cached per (masters, band).
        """
        if not (np.isfinite(fmin_hz) and np.isfinite(fmax_hz) and 0 <= fmin_hz < fmax_hz):
            raise ValueError(f"need 0 <= fmin_hz < fmax_hz, got {fmin_hz!r}, {fmax_hz!r}")
        idx = self.master_index(masters)
        key = ("guyan", idx.tobytes(), float(fmin_hz), float(fmax_hz))
        if key not in self._cache:
            red = guyan(self.system.K, self.system.M, idx)
            lam, Y = sla.eigh(red.K, red.M)
            f = np.sign(lam) * np.sqrt(np.abs(lam)) / (2 * np.pi)
            sel = (f >= fmin_hz) & (f <= fmax_hz)
            self._cache[key] = _read_only(Modes(f[sel], lam[sel], red.T @ Y[:, sel], 1))
        return self._cache[key]


@dataclass
class DiscModel(ComponentModel):
    """The disc model; adds the nodal-diameter classification of its modes."""

    def classify(self, fmin_hz: float = 0.0, fmax_hz: float = 14000.0) -> DiscModes:
        """Circumferential classification (:func:`squeal.solve.modal.disc_mode_order`) of the band's modes."""
        return self.classify_shapes(self.modes(fmin_hz, fmax_hz).shapes)

    def classify_shapes(self, shapes) -> DiscModes:
        """:func:`squeal.solve.modal.disc_mode_order` of free-set shapes (n_dof, m), e.g. Guyan modes."""
        f = self.system.nodal_field(np.asarray(shapes, float).reshape(self.n_dof, -1))
        r, th, _ = self.mesh.cylindrical()
        # transverse = global z; in-plane = the two global in-plane components
        return disc_mode_order(f[:, 2, :], th, radius=r,
                               inplane=np.nan_to_num(np.hypot(f[:, 0, :], f[:, 1, :])))

    def diametral_orders(self, fmin_hz: float = 0.0, fmax_hz: float = 14000.0) -> np.ndarray:
        """Nodal-diameter order of each mode of :meth:`natural_frequencies` (-1: not diametral).

        Orders 0 (axisymmetric, nodal circles only) and 1 are reported as such;
        the thesis's diametral modes are the orders >= 2.
        """
        m = self.modes(fmin_hz, fmax_hz)
        order = self.classify(fmin_hz, fmax_hz).order
        return order[np.argsort(m.freq_hz, kind="stable")]

    def master_dofs(self):
        """The SUBDISC masters (UZ of every node outside the inner ring, deck lines 3566-3570)."""
        md = _disc().master_dofs
        return [(md.loc[md["dof"] == "UZ", "node"].to_numpy(), "uz")]


#: Thresholds of the pad mode-label rule (:class:`PadModel`, thesis §4.4.2).
PAD_LABEL_RULE = {
    "transverse_min": 0.5,   # below: in-plane mode 'IP'
    "ear_ratio": 0.2,        # rms w(face) / rms w(ears) below: ear mode 'BE' / 'TE'
    "even_min": 0.5,         # even-in-rho share of w(face) at or above: bending
    "floor": 0.05,           # sign changes ignore |values| < floor x max |profile|
    "deg_s": 6,              # Legendre degree along the pad (face fit)
}


def _sign_changes(values, floor):
    v = np.asarray(values, float)
    v = v[np.abs(v) > floor]
    return int(np.sum(np.sign(v[1:]) != np.sign(v[:-1])))


@dataclass
class PadModel(ComponentModel):
    r"""A pad model; adds the bending / twisting / ear labels of §4.4.2.

    Pad coordinates (:meth:`pad_coordinates`)
        s = (theta - 30 deg) / 30 deg along the pad: the 60 degree sector of
        the backplate (§4.4.1) maps to [-1, 1]; the *ears* are the nodes
        beyond it (|s| > 1, backplate only).  rho = (r - r_c) / h across the
        pad, with r_c, h the centre and half-width of the friction face's radial
        extent (80.5 ... 116.5 mm), so the face spans rho in [-1, 1].

    Label rule (:meth:`shape_features`, thresholds :data:`PAD_LABEL_RULE`)
        w is the transverse (global z) displacement, u the in-plane one.

        1. ``IP`` if the transverse share sum w^2 / sum (w^2 + |u|^2) over all
           nodes is below 0.5 (an in-plane mode).
        2. ``BE`` / ``TE`` (ear mode) if the friction face hardly moves compared
           with the ears: rms w(face) < 0.2 rms w(ears).  Each ear is fitted with
           a plane w = a + b x_s + c x_r (x_s arc length along the pad, x_r
           radial offset, both from the ear's centroid); 'BE' (bent ears) if
           the bending part sum (b x_s)^2 over both ears is at least the
           twisting part sum (c x_r)^2, else 'TE' (twisted ears).
        3. Otherwise w on the 53 friction-face nodes (ears excluded) is fitted
           with Legendre products P_i(s) P_j(rho), i <= 6, j <= 2.  If the part
           even in rho carries at least half of the fitted w^2 the mode is
           bending, ``B<k>``, else twisting, ``T<k>``:

           * k + 1 (bending) = number of nodal lines across the whole pad =
             sign changes of the sequence (left ear tip, centre-line profile
             c(s) = even part at rho = 0 on 201 points over the face, right ear
             tip), the ear tip being the bending part a + b x_s of the ear's
             plane at its outermost angle.  B1 has two nodal lines, B2 three
             (one at the centre, one at each end of the face), B3 four, B4 five
             (one in each ear), as §4.4.2 and Table 4.3 describe them;
           * k (twisting) = sign changes of the twist profile phi(s) (the
             P_1(rho) coefficient): T1 has one nodal line across the pad
             besides the longitudinal one, T2 two.

        Sign changes ignore values below 5 % of the profile's largest value
        (the ear tips are compared with the centre-line's largest value).
        The thesis's suffixes (T2a, T2b) are the frequency order of modes with
        the same label.  The rule reads the displacement field only, so it
        applies to Guyan-reduced modes (expanded) as well.

    Attributes
    ----------
    side : {'inboard', 'outboard'}
    node_reading : {'primary', 'literal', 'mirror'}
        Reading of the pad node positions the mesh was built with
        (:func:`pad_model`, ``data/pad_node_readings.csv``).
    """

    side: str = "inboard"
    node_reading: str = "primary"

    def pad_coordinates(self):
        """Normalised (s, rho) of every node and the ear mask (see the class docstring)."""
        r, th, _ = self.mesh.cylindrical()
        s = (np.degrees(th) - 30.0) / 30.0
        face = self._layer("friction_face_layer")
        rc = 0.5 * (r[face].min() + r[face].max())
        h = 0.5 * (r[face].max() - r[face].min())
        return s, (r - rc) / h, np.abs(s) > 1 + 1e-9

    def _layer(self, layer):
        nodes = deck.pad_deck(self.side).nodes
        ids = nodes.index[(nodes["layer"] == layer) & nodes["in_elements"]]
        return np.isin(self.mesh.node_ids, ids.to_numpy())

    def face_mask(self) -> np.ndarray:
        """Mask of the friction-face nodes (the 53 nodes in contact with the disc)."""
        return self._layer("friction_face_layer")

    def shape_features(self, shapes, rule=None) -> pd.DataFrame:
        """Label and the quantities of the label rule for free-set mode shapes.

        Parameters
        ----------
        shapes : ndarray (n_dof, m)
            Mode shapes over the free DOFs (e.g. ``modes().shapes`` or
            :meth:`guyan_modes` shapes).
        rule : dict, optional
            Overrides of :data:`PAD_LABEL_RULE`.

        Returns
        -------
        pandas.DataFrame
            One row per mode: ``label``, ``transverse`` (share of w^2),
            ``even`` (even-in-rho share on the face), ``centre_changes`` (sign
            changes of c(s)), ``pad_lines`` (nodal lines across the pad incl.
            the ears), ``twist_changes`` (sign changes of phi(s)),
            ``face_ear_ratio`` (rms w face / rms w ears), ``ear_bend_share``
            (bending part / (bending + twisting part) of the ears).
        """
        rr = dict(PAD_LABEL_RULE, **(rule or {}))
        U = np.asarray(shapes, float)
        U = U[:, None] if U.ndim == 1 else U
        f = np.nan_to_num(self.system.nodal_field(U))
        s, rho, ear = self.pad_coordinates()
        r, th, _ = self.mesh.cylindrical()
        face = self.face_mask()
        deg = int(rr["deg_s"])
        V = _leg.legvander(s[face], deg)[:, :, None] * _leg.legvander(rho[face], 2)[:, None, :]
        A = V.reshape(face.sum(), -1)
        grid = np.linspace(s[face].min(), s[face].max(), 201)
        Pg = _leg.legvander(grid, deg)
        ears = []
        for sel, sgn in ((ear & (s < 0), -1), (ear & (s > 0), 1)):
            t0, r0 = th[sel].mean(), r[sel].mean()
            xs, xr = r[sel] * (th[sel] - t0), r[sel] - r0
            xtip = r0 * ((th[sel].min() if sgn < 0 else th[sel].max()) - t0)
            ears.append((sel, xs, xr, np.column_stack([np.ones(sel.sum()), xs, xr]), xtip))
        rows = []
        for j in range(U.shape[1]):
            w = f[:, 2, j]
            ip2 = float(np.sum(f[:, 0, j] ** 2 + f[:, 1, j] ** 2))
            w2 = float(w @ w)
            trans = w2 / max(w2 + ip2, 1e-300)
            C = np.linalg.lstsq(A, w[face], rcond=None)[0].reshape(deg + 1, 3)
            ev = np.einsum("nij,ij->n", V[:, :, [0, 2]], C[:, [0, 2]])
            od = V[:, :, 1] @ C[:, 1]
            even = float(ev @ ev) / max(float(ev @ ev + od @ od), 1e-300)
            centre = Pg @ (C[:, 0] - 0.5 * C[:, 2])             # P_2(0) = -1/2
            twist = Pg @ C[:, 1]
            vb = vt = 0.0
            tips = []
            for sel, xs, xr, E, xtip in ears:
                a, b, c = np.linalg.lstsq(E, w[sel], rcond=None)[0]
                vb += float(np.sum((b * xs) ** 2))
                vt += float(np.sum((c * xr) ** 2))
                tips.append(a + b * xtip)
            fl = rr["floor"] * np.abs(centre).max(initial=0.0)
            n_c = _sign_changes(centre, fl)
            lines = _sign_changes(np.r_[tips[0], centre, tips[1]], fl)
            n_t = _sign_changes(twist, rr["floor"] * np.abs(twist).max(initial=0.0))
            rms_face = np.sqrt(np.mean(w[face] ** 2))
            rms_ear = np.sqrt(np.mean(w[ear] ** 2))
            ratio = rms_face / max(rms_ear, 1e-300)
            bend = vb / max(vb + vt, 1e-300)
            if trans < rr["transverse_min"]:
                label = "IP"
            elif ratio < rr["ear_ratio"]:
                label = "BE" if bend >= 0.5 else "TE"
            elif even >= rr["even_min"]:
                label = f"B{max(lines - 1, 0)}"
            else:
                label = f"T{n_t}"
            rows.append(dict(label=label, transverse=trans, even=even, centre_changes=n_c,
                             pad_lines=lines, twist_changes=n_t, face_ear_ratio=ratio,
                             ear_bend_share=bend))
        return pd.DataFrame(rows)

    def mode_features(self, fmin_hz: float = 1000.0, fmax_hz: float = 14000.0,
                      modes: Modes | None = None) -> pd.DataFrame:
        """:meth:`shape_features` of the band's modes (or of ``modes``), with ``freq_hz``, in frequency order."""
        m = self.modes(fmin_hz, fmax_hz) if modes is None else modes
        order = np.argsort(m.freq_hz, kind="stable")
        out = self.shape_features(m.shapes[:, order])
        out.insert(0, "freq_hz", m.freq_hz[order])
        return out

    def mode_labels(self, fmin_hz: float = 1000.0, fmax_hz: float = 14000.0) -> list[str]:
        """Labels (B<k>, T<k>, BE, TE, IP) of the band's modes, in frequency order."""
        return self.mode_features(fmin_hz, fmax_hz)["label"].tolist()

    def master_dofs(self):
        """The pad deck's master DOFs as ``[(node_ids, dof), ...]`` (only nodes in the model)."""
        md = deck.pad_deck(self.side).master_dofs
        present = set(self.mesh.node_ids.tolist())
        out = []
        for dof, grp in md.groupby("dof"):
            nodes = np.array([n for n in grp["node"].to_numpy() if n in present], np.int64)
            if nodes.size:
                out.append((nodes, dof.lower()))
        return out


# ----------------------------------------------------------------------------- disc
def disc_mesh(radii_m=None, thickness_m=None, n_segments: int = 60, E_pa=None, nu=None,
              rho=None) -> Mesh:
    """Shell mesh of the thesis disc (annulus) with deck numbering.

    Parameters are those of :func:`disc_model`.  Node id 20010 + 100 k + 2 j for
    segment k (angle 360 k / n_segments degrees) and radial station j; element
    ids 1001 + 5 k + j as the deck's EGEN produces them for 5 stations.
    """
    radii = disc_radii_m() if radii_m is None else np.sort(_positive("radii_m", radii_m, "m"))
    if radii.size < 2 or np.any(np.diff(radii) <= 0):
        raise ValueError("radii_m must hold at least two distinct radial stations")
    if radii.size > 50:
        raise ValueError("radii_m: at most 50 radial stations (node numbering 20010 + 100 k + 2 j)")
    n_ring = radii.size - 1
    if thickness_m is None:
        if radii_m is not None and radii.size != disc_radii_m().size:
            thickness = np.where(0.5 * (radii[:-1] + radii[1:]) < disc_radii_m()[1],
                                 disc_thickness_m()[0], disc_thickness_m()[1])
        else:
            thickness = disc_thickness_m().copy()
    else:
        thickness = np.broadcast_to(_positive("thickness_m", thickness_m, "m"), (n_ring,)).copy() \
            if np.ndim(thickness_m) == 0 else _positive("thickness_m", thickness_m, "m")
        if thickness.size != n_ring:
            raise ValueError(f"thickness_m: give a scalar or one value per ring ({n_ring}), "
                             f"got {thickness.size}")
    n_segments = checks.integer("n_segments", n_segments, 8)
    E = float(_positive("E_pa", _disc_mat().E_pa if E_pa is None else E_pa, "Pa"))
    dens = float(_positive("rho", _disc_mat().rho_kg_m3 if rho is None else rho, "kg/m^3"))
    nu = _poisson(_disc_mat().nu_ansys_default if nu is None else nu)

    k = np.arange(n_segments)
    j = np.arange(radii.size)
    ids = _DISC_FIRST_NODE + 100 * k[:, None] + 2 * j[None, :]
    theta = 2 * np.pi * k / n_segments
    R, T = np.meshgrid(radii, theta)
    z = float(_disc().nodes["z_m"].iloc[0])
    mesh = Mesh(ids.ravel(), cylindrical_to_cartesian(R.ravel(), T.ravel(), z))
    nxt = np.roll(ids, -1, axis=0)
    conn = np.stack([ids[:, :-1], ids[:, 1:], nxt[:, 1:], nxt[:, :-1]], axis=-1).reshape(-1, 4)
    el_ids = 1001 + n_ring * k[:, None] + np.arange(n_ring)[None, :]
    mesh.add_block("shell4", conn, ids=el_ids.ravel(), name="disc", E=E, nu=nu, rho=dens,
                   thickness=np.tile(thickness, n_segments))
    return mesh


def disc_model(radii_m=None, thickness_m=None, n_segments: int = 60, E_pa=None, nu=None,
               rho=None, inner_edge: str = "pinned", *, allow_extreme: bool = False) -> DiscModel:
    """The thesis disc (§4.3.1, SUBDISC deck) or a variant of it.

    Parameters
    ----------
    radii_m : array_like, optional
        Radial node stations, m (default 68, 78.5, 89.5, 98.5, 107.5, 120 mm).
    thickness_m : float or array_like, optional
        Shell thickness, scalar or one per ring of elements (default 8.3 mm for
        the inner ring, 10.2 mm for the others; with other radii: 8.3 mm inside
        78.5 mm, 10.2 mm outside).
    n_segments : int
        Elements around the circumference (60 = the thesis's 6 degrees).
    E_pa, nu, rho : float, optional
        Material (default: deck, E = 120 GPa, nu = 0.3, rho = 7520 kg/m^3).
    inner_edge : {'pinned', 'clamped'}
        'pinned' as the deck (translations of the inner periphery fixed,
        rotations free), 'clamped' also fixes the rotations.
    allow_extreme : bool
        Accept implausible values (:data:`squeal.io.checks.QUANTITIES`: radii
        above 1 m, a thickness above 0.1 m, E outside 0.1-1000 GPa, ...) and
        elements of aspect ratio above 20.

    Returns
    -------
    DiscModel

    Raises
    ------
    TypeError
        A string, None (where no default is meant) or bool for a number.
    ValueError
        NaN / inf, a non-positive size or material value, nu outside (-1, 0.5),
        n_segments < 8, an unknown inner_edge, an implausible value (unit
        slip) or element aspect ratio without ``allow_extreme``.
    MemoryError
        If the estimated peak memory (:func:`squeal.io.checks.model_memory_bytes`, a shell
        mesh, the sparse factorisations' fill-in included) exceeds 80 % of the memory free.

    Examples
    --------
    >>> disc = disc_model()
    >>> disc.natural_frequencies(1000.0, 3000.0).round(0)
    array([1129., 1129., 1939., 1939.])
    """
    checks.choice("inner_edge", inner_edge, sorted(_INNER_EDGES))
    ax = dict(allow_extreme=checks.flag("allow_extreme", allow_extreme), optional=True)
    checks.quantity("radius", "radii_m", radii_m, array=True, **ax)
    checks.quantity("thickness", "thickness_m", thickness_m, array=True, **ax)
    checks.quantity("modulus", "E_pa", E_pa, **ax)
    checks.quantity("density", "rho", rho, **ax)
    _check_disc_size(radii_m, checks.integer("n_segments", n_segments, 8), allow_extreme)
    mesh = disc_mesh(radii_m, thickness_m, n_segments, E_pa, nu, rho)
    asm = assemble(mesh, frames=cylindrical_frames(mesh))
    r, _, _ = mesh.cylindrical()
    inner = mesh.node_ids[np.isclose(r, r.min())]
    system = asm.constrain([(inner, _INNER_EDGES[inner_edge])])
    return DiscModel("disc", mesh, asm, system)


# ----------------------------------------------------------------------------- pads
def pad_mesh(side: str = "inboard", E_backplate_pa=None, E_friction_pa=None, nu=None,
             rho_backplate=None, rho_friction=None, supports: bool = False,
             node_reading: str = "primary") -> Mesh:
    """Brick mesh of a thesis pad from its deck (SUBPAD1 inboard / SUBPAD2 outboard).

    Elements whose deck node order has a negative Jacobian (the outboard pad is
    the mirror image of the inboard one, and some chamfer wedges) get their two
    faces swapped, which changes nothing but the orientation.  ``supports=True``
    adds the deck's support springs (UZ, 1.2 MN/m each, to ground).
    ``node_reading`` selects the node positions (see :func:`pad_model`); the
    other parameters are those of :func:`pad_model`.

    Raises
    ------
    ValueError
        If ``side`` or ``node_reading`` is not valid, or a material value is
        not positive.
    """
    d = deck.pad_deck(side, node_reading)
    mats = d.materials
    E = {2: E_backplate_pa, 3: E_friction_pa}
    R = {2: rho_backplate, 3: rho_friction}
    for m in (2, 3):
        E[m] = float(_positive("E_pa", mats.loc[m, "E_pa"] if E[m] is None else E[m], "Pa"))
        R[m] = float(_positive("rho", mats.loc[m, "rho_kg_m3"] if R[m] is None else R[m], "kg/m^3"))
    nu = _poisson(float(mats["nu_ansys_default"].iloc[0]) if nu is None else nu)
    conn = d.connectivity.copy()
    flip = d.elements["orientation"].to_numpy() < 0
    conn[flip] = conn[flip][:, [4, 5, 6, 7, 0, 1, 2, 3]]
    used = np.unique(conn)
    mesh = Mesh(used, d.xyz(used))
    mat = d.elements["mat"].to_numpy()
    mesh.add_block("hex8", conn, ids=d.elements.index.to_numpy(), name=f"pad_{side}",
                   E=np.where(mat == 2, E[2], E[3]), nu=nu,
                   rho=np.where(mat == 2, R[2], R[3]))
    if supports:
        sp_ = d.springs[d.springs["role"].str.startswith("support")]
        mesh.add_block("spring_ground", sp_["pad_node"].to_numpy(), name=f"support_{side}",
                       dof="uz", k=sp_["stiffness_n_per_m"].to_numpy())
    return mesh


def pad_model(side: str = "inboard", E_backplate_pa=None, E_friction_pa=None, nu=None,
              rho_backplate=None, rho_friction=None, supports: bool = False,
              node_reading: str = "primary", *, allow_extreme: bool = False) -> PadModel:
    """A thesis pad (§4.4.1), free-free unless ``supports=True``.

    Parameters
    ----------
    side : {'inboard', 'outboard'}
    E_backplate_pa, E_friction_pa : float, optional
        Moduli (default deck: 207 GPa, 8 GPa).
    nu : float, optional
        Poisson ratio of both materials (default 0.3, the ANSYS default).
    rho_backplate, rho_friction : float, optional
        Densities (default deck: 7725, 2500 kg/m^3).
    supports : bool
        Add the deck's support springs (piston ring inboard, paw nodes outboard).
    node_reading : {'primary', 'literal', 'mirror'}
        Positions of the pad nodes that break the outline's mirror symmetry
        about theta = 30 deg (``data/pad_node_readings.csv``, applied to the base
        back-face node and every copy of it through the thickness, and to the
        outboard pad, node + 10000):

        * ``'primary'`` -- the node tables as stored: node 838 at theta = 57 deg,
          the mirror image of node 16 (copying slip of deck lines 3659 / 4008
          corrected; the printed 60 deg is node 848's, line 3657);
        * ``'literal'`` -- node 838 at the printed 60 deg;
        * ``'mirror'`` -- also 842 at 58.5 deg (printed 57.5, line 3663), 1042
          at r = 112 mm (printed 112.5, line 3677) and 1048 at 60.33 deg
          (printed 59, line 3683), the images of nodes 19, 2 and 5.

        :func:`pad_reading_moves` lists the nodes a reading moves.
    allow_extreme : bool
        Accept moduli outside 0.1-1000 GPa and densities outside
        500-25 000 kg/m^3 (:data:`squeal.io.checks.QUANTITIES`).

    Returns
    -------
    PadModel

    Raises
    ------
    TypeError
        A string, bool or None-in-a-list for a number; a non-bool ``supports``.
    ValueError
        If ``side`` or ``node_reading`` is not valid, a material value is
        not finite and positive, nu is outside (-1, 0.5), or a value is
        implausible (unit slip) without ``allow_extreme``.

    Examples
    --------
    >>> pad_model("inboard").natural_frequencies(1000.0, 6000.0).round(0)
    array([2619., 4613., 5757.])
    """
    checks.choice("side", side, sorted(deck.SIDES))
    checks.flag("supports", supports)
    ax = dict(allow_extreme=checks.flag("allow_extreme", allow_extreme), optional=True)
    for name, v in (("E_backplate_pa", E_backplate_pa), ("E_friction_pa", E_friction_pa)):
        checks.quantity("modulus", name, v, **ax)
    for name, v in (("rho_backplate", rho_backplate), ("rho_friction", rho_friction)):
        checks.quantity("density", name, v, **ax)
    mesh = pad_mesh(side, E_backplate_pa, E_friction_pa, nu, rho_backplate, rho_friction, supports,
                    node_reading)
    asm = assemble(mesh)
    return PadModel(f"pad_{side}", mesh, asm, asm.constrain([]), side=side, node_reading=node_reading)


def pad_reading_moves(side: str = "inboard", node_reading: str = "literal") -> pd.DataFrame:
    """The pad nodes ``node_reading`` moves away from the primary data, old and new (r, theta).

    A thin wrapper of :func:`squeal.io.deck.reading_moves` (deck lines 3659, 3663,
    3677, 3683 and their SUBPAD2 copies 4008, 4010, 4019, 4022).  Empty for
    ``'primary'``.

    Raises
    ------
    ValueError
        If ``side`` or ``node_reading`` is not valid.
    """
    return deck.reading_moves(side, node_reading)


def pad_model_backplate(backplate_m: float, side: str = "inboard", node_reading: str = "primary",
                        **kwargs) -> PadModel:
    """A pad with another backplate thickness (text of §4.4.1: 5 mm; decks: 4.75 mm).

    The deck's node positions through the thickness are mapped, measured from
    the back face along the pad normal, by d' = d t / t0 inside the backplate
    (0 <= d <= t0) and d' = d + (t - t0) in the friction material, t0 = 4.75 mm
    the deck's backplate, t = ``backplate_m``.  The friction layer keeps its
    12.5 mm and the mesh its topology; nodes behind the back face (support
    ground nodes) stay put.

    Parameters
    ----------
    backplate_m : float
        Backplate thickness (m), 1 mm ... 20 mm.
    side : {'inboard', 'outboard'}
    node_reading : {'primary', 'literal', 'mirror'}
        Pad node positions, as in :func:`pad_model` (deck lines 3659 / 4008 for
        node 838; ``data/pad_node_readings.csv``).
    **kwargs
        Passed to :func:`pad_mesh` (materials, ``supports``).

    Raises
    ------
    ValueError
        If ``backplate_m`` is out of range, or ``side`` or ``node_reading`` is
        not valid.
    """
    t = float(backplate_m)
    if not (np.isfinite(t) and 1e-3 <= t <= 2e-2):
        raise ValueError(f"backplate_m must lie in [0.001, 0.02] m, got {backplate_m!r}")
    if side not in deck.SIDES:
        raise ValueError(f"side must be one of {sorted(deck.SIDES)}, got {side!r}")
    z_back = deck.z_layout()[f"{side}_back"]
    mesh = pad_mesh(side, node_reading=node_reading, **kwargs)
    nodes = deck.pad_deck(side).nodes
    z_top = float(nodes.loc[nodes["layer"] == "backplate_top", "z_m"].iloc[0])
    t0 = abs(z_top - z_back)
    sgn = np.sign(z_top - z_back)
    d = sgn * (mesh.coords[:, 2] - z_back)
    d_new = np.where(d < 0, d, np.where(d <= t0 * (1 + 1e-9), d * t / t0, d + (t - t0)))
    mesh.coords = mesh.coords.copy()
    mesh.coords[:, 2] = z_back + sgn * d_new
    asm = assemble(mesh)
    return PadModel(f"pad_{side}", mesh, asm, asm.constrain([]), side=side, node_reading=node_reading)


# ----------------------------------------------------------------------------- refinement
def refined_disc_stations(q: int):
    """Radial stations and ring thicknesses of the thesis disc refined ``q`` times (m).

    Each deck ring (68-78.5-89.5-98.5-107.5-120 mm) is split into ``q`` equal
    rings that keep its thickness (real set 13 / 14), so the refined disc has
    the deck's geometry exactly; ``q = 1`` gives the deck's stations.
    """
    q = check_refine("disc_refine", q)
    r0, t0 = disc_radii_m(), disc_thickness_m()
    radii = np.concatenate([np.linspace(a, b, q + 1)[:-1] for a, b in zip(r0[:-1], r0[1:])]
                           + [r0[-1:]])
    return radii, np.repeat(t0, q)


def refined_disc_mesh(q: int, E_pa=None, rho=None):
    """The thesis disc with q x 60 segments and q x 5 rings, and its parent weights.

    Returns ``(mesh, refinement)``: ``mesh`` as :func:`disc_mesh` (node ids
    20010 + 100 k + 2 j on the refined grid), ``refinement`` a
    :class:`squeal.fe.refine.Refinement` whose ``W`` holds the bilinear
    weights in (r, theta) of each refined node on the four deck nodes of its
    parent segment (None for ``q = 1``, when ``mesh`` is the deck's).
    """
    q = check_refine("disc_refine", q)
    if q == 1:
        return disc_mesh(E_pa=E_pa, rho=rho), None
    radii, thick = refined_disc_stations(q)
    mesh = disc_mesh(radii, thick, 60 * q, E_pa, None, rho)
    n0, j0 = 60, disc_radii_m().size
    nr = radii.size
    k, j = np.divmod(np.arange(mesh.n_nodes), nr)          # refined (segment, station)
    ka, t = np.divmod(k, q)
    ja, u = np.divmod(j, q)
    t, u = t / q, u / q
    jb = np.minimum(ja + 1, j0 - 1)
    rows, cols, vals = [], [], []
    for kk, wt in ((ka, 1 - t), ((ka + 1) % n0, t)):
        for jj, wu in ((ja, 1 - u), (jb, u)):
            rows.append(np.arange(mesh.n_nodes))
            cols.append(kk * j0 + jj)
            vals.append(wt * wu)
    W = sp.csr_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))),
                      shape=(mesh.n_nodes, n0 * j0))
    W.eliminate_zeros()
    parent_ids = disc_mesh().node_ids
    return mesh, Refinement(mesh, parent_ids, W)
