"""The thesis disc (SUBDISC, §4.3.1): its stations and thicknesses, its shell mesh and model."""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from squeal.fe.assembly import assemble, cylindrical_frames
from squeal.fe.mesh import Mesh, cylindrical_to_cartesian
from squeal.io import checks, deck
from squeal.solve.modal import DiscModes, disc_mode_order
from squeal.thesis.components.base import ComponentModel, poisson_ratio

__all__ = [
    "clear_caches",
    "disc_radii_m",
    "disc_thickness_m",
    "DiscModel",
    "disc_mesh",
    "disc_model",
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


def disc_mesh(radii_m=None, thickness_m=None, n_segments: int = 60, E_pa=None, nu=None,
              rho=None) -> Mesh:
    """Shell mesh of the thesis disc (annulus) with deck numbering.

    Parameters are those of :func:`disc_model`.  Node id 20010 + 100 k + 2 j for
    segment k (angle 360 k / n_segments degrees) and radial station j; element
    ids 1001 + 5 k + j as the deck's EGEN produces them for 5 stations.
    """
    positive = dict(lo=0.0, lo_open=True)
    radii = disc_radii_m() if radii_m is None else np.sort(checks.reals("radii_m", radii_m, unit="m",
                                                                        **positive))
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
        t = checks.reals("thickness_m", thickness_m, unit="m", **positive)
        thickness = np.broadcast_to(t, (n_ring,)).copy() if np.ndim(thickness_m) == 0 else t
        if thickness.size != n_ring:
            raise ValueError(f"thickness_m: give a scalar or one value per ring ({n_ring}), "
                             f"got {thickness.size}")
    n_segments = checks.integer("n_segments", n_segments, 8)
    E = float(checks.reals("E_pa", _disc_mat().E_pa if E_pa is None else E_pa, unit="Pa", **positive))
    dens = float(checks.reals("rho", _disc_mat().rho_kg_m3 if rho is None else rho, unit="kg/m^3",
                              **positive))
    nu = poisson_ratio(_disc_mat().nu_ansys_default if nu is None else nu)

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
