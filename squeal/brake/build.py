r"""Build the coupled model of your own brake from its parts (:mod:`squeal.brake.parts`).

The model is the thesis's Ch 7 model for another geometry: the disc shells
(bending DOFs UZ, ROTX, ROTY in cylindrical nodal axes; in-plane DOFs not
modelled), the pad bricks (Cartesian axes), support springs (UZ, to ground;
each pad's springs sum to K_s, the thesis's ``support_mode='total'``, §7.2),
abutment springs (UX, UY, ``abutment_stiffness`` per node and direction), and
between every friction-face node and the disc point beneath it the friction
interface element (eqs 3.17 / 3.18, :mod:`squeal.brake.interface`).  The
nodal contact stiffness is eq 3.3, :math:`k_i = (F_i / F_{TOT})\,K_c`, with
the nodal forces :math:`F_i` of the chosen distribution and, by default,
:math:`F_{TOT}` the pad's own total, so each pad's contact stiffnesses sum to
K_c.  Distributions: ``'uniform'`` (the same force at every face node, as
§8.5), ``'contact'`` (the frictional contact analysis of that pad on a rigid
disc, Ch 5: gap elements, :func:`squeal.solve.lcp.solve_contact`, load
shared by the support nodes, abutment nodes held in UX, UY), or given per
node (a mapping pad index -> Series of forces by node id).  The model is the
full FE model (no Guyan reduction; the thesis's own model offers it).

Directions from the geometry
    The side of each pad follows from its coordinates: a pad whose nodes lie on
    the +z side of the disc mid-plane is outboard, on the -z side inboard, and
    its friction face must be its face nearest the disc and lie on the disc
    surface (mid-plane +/- half the shell thickness of the element beneath,
    within ``gap_tolerance_mm``).  The friction-face normal :math:`n_i` points
    from the pad towards the disc (:math:`\mp e_z`).  The friction force acts
    along the sliding direction :math:`t_i = a \times x_i / |a \times x_i|` of the
    disc at the pad node (``rotation_axis`` a: the disc's angular velocity
    direction, default +z, the thesis's sense;
    :func:`squeal.brake.interface.sliding_directions`), or along one fixed
    global direction (``friction_direction=(0, 1, 0)``: the thesis deck's
    reading, friction-face nodes not rotated, global Y).  Hence a rigid
    rotation of the whole brake about its axis changes no eigenvalue, and
    reversing the rotation is the mirror image of the brake
    (``tests/brake/test_directions.py``).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import pandas as pd
import scipy.sparse as sp

from squeal.brake.interface import (
    directional_interface_matrices,
    directional_operators,
    sliding_directions,
)
from squeal.brake.modal import RealModes, coupled_real_modes
from squeal.brake.model import BrakeModel
from squeal.brake.parts import DiscPart, PadPart
from squeal.fe.assembly import assemble, cylindrical_frames
from squeal.fe.mesh import Mesh
from squeal.io import checks
from squeal.solve.lcp import solve_contact

__all__ = ["BrakeOptions", "OwnBrakeModel", "brake_model", "pad_contact_forces", "pad_on_disc"]

_DISTRIBUTIONS = ("uniform", "contact")


@dataclass(frozen=True)
class BrakeOptions:
    """Parameters of an own-brake model (SI): see :func:`brake_model`."""

    kc: float = 350e6
    mu: float = 0.4
    ks: float = 24e6
    abutment_stiffness: float = 1.2e6
    distribution: object = "uniform"
    ftot: float | None = None
    contact_load_n: float = 1734.9
    rotation_axis: tuple = (0.0, 0.0, 1.0)
    friction_direction: object = "sliding"
    gap_tolerance_mm: float = 0.1
    allow_extreme: bool = False


@dataclass
class _Space:
    K: sp.csr_matrix
    M: sp.csr_matrix
    labels: tuple
    comp: dict
    T: object = None
    masters: object = None
    cache: dict = field(default_factory=dict)


def pad_contact_forces(pad: PadPart, mu=0.4, load_n=1734.9,
                       rotation_axis=(0.0, 0.0, 1.0)) -> pd.Series:
    """Normal contact forces of ``pad`` pressed on a rigid flat disc (Ch 5, gap elements).

    The load ``load_n`` (N) is shared equally by the support nodes and pushes
    the pad towards the disc (from the support nodes' side to the face's); the
    abutment nodes are held in UX and UY; the friction-face nodes may lift off
    or stick/slide with friction ``mu`` along the disc's sliding direction
    (thesis §5.2; :func:`squeal.brake.interface.sliding_directions` of
    ``rotation_axis``, default e_theta).
    """
    if not isinstance(pad, PadPart):
        raise TypeError(f"pad must be a PadPart (squeal.brake.parts), got {type(pad).__name__}")
    mu = checks.quantity("friction", "mu", mu)
    load_n = checks.quantity("force", "load_n", load_n)
    if pad.supports.size == 0:
        raise ValueError("distribution='contact' needs support nodes (where the load acts)")
    asm = assemble(pad.mesh)
    con = asm.constrain([(pad.abutments, ("ux", "uy"))] if pad.abutments.size else [])
    face = pad.friction_face
    toward = float(np.sign(pad.mesh.coords_of(face)[:, 2].mean()
                           - pad.mesh.coords_of(pad.supports)[:, 2].mean()))
    tangent = sliding_directions(pad.mesh.coords_of(face), rotation_axis)[:, :2]
    f = np.zeros(con.K.shape[0])
    f[con.index(pad.supports, "uz")] = toward * load_n / pad.supports.size
    res = solve_contact(con.K, f, con.index(face, "uz"),
                        np.column_stack([con.index(face, "ux"), con.index(face, "uy")]), mu=mu,
                        normal_sign=toward, tangent_direction=tangent,
                        applied_normal_load=load_n)
    return pd.Series(res.normal_forces, index=pd.Index(face, name="node"), name="force_n")


def _forces(pads, o: BrakeOptions):
    out = []
    for i, pad in enumerate(pads):
        d = o.distribution
        if isinstance(d, dict):
            if i not in d:
                raise ValueError(f"distribution dict needs an entry for pad {i}")
            F = pd.Series(d[i], dtype=float).reindex(pad.friction_face)
            if F.isna().any() or np.any(F < 0):
                raise ValueError(f"distribution for pad {i}: a force >= 0 for every friction-face node")
        elif d == "uniform":
            F = pd.Series(1.0, index=pad.friction_face)
        elif d == "contact":
            F = pad_contact_forces(pad, o.mu, o.contact_load_n, o.rotation_axis)
        else:
            raise ValueError(f"distribution must be one of {_DISTRIBUTIONS} or a dict "
                             f"{{pad index: forces by node}}, got {d!r}")
        total = F.sum() if o.ftot is None else o.ftot
        out.append((F.to_numpy(float), float(total)))
    return out


def pad_on_disc(disc: DiscPart, pad: PadPart, gap_tolerance_mm=0.1, name="pad") -> pd.DataFrame:
    """Side, disc points beneath and measured gaps of a pad's friction face (module docstring).

    Returns one row per friction-face node: ``side`` ('inboard' / 'outboard',
    from the coordinates), ``side_sign`` (+1: the pad on the +z side),
    ``disc_node`` (the nearest corner of the disc quad beneath), ``pad_node``,
    ``gap_mm`` (distance of the node from the disc surface, > 0 off it) and the
    quad's corner nodes and bilinear weights (``_nodes``, ``_w``).

    Raises
    ------
    ValueError
        Naming the pad, the node and the measured gap: a node with no disc point
        beneath it, a friction face off the disc surface by more than
        ``gap_tolerance_mm``, a pad node nearer the disc than its friction face
        (the face's normal does not point towards the disc), a pad straddling
        the disc, or a ``side`` label that disagrees with the geometry.
    """
    tol = checks.real("gap_tolerance_mm", gap_tolerance_mm, 0.0, unit="mm") * 1e-3
    src = f" ({pad.source})" if pad.source else ""
    face = pad.friction_face
    xyz = pad.mesh.coords_of(face)
    bn = disc.beneath(xyz[:, :2])
    if not np.all(bn.found):
        k = int(np.flatnonzero(~bn.found)[0])
        r_disc = np.hypot(disc.mesh.coords[:, 0], disc.mesh.coords[:, 1])
        raise ValueError(
            f"{name}{src}: friction-face node {int(face[k])} at r = {np.hypot(*xyz[k, :2]) * 1e3:.2f}"
            f" mm, theta = {np.degrees(np.arctan2(xyz[k, 1], xyz[k, 0])):.2f} deg has no disc point "
            f"beneath it (the disc spans r = {r_disc.min() * 1e3:.2f}-{r_disc.max() * 1e3:.2f} mm): "
            f"{int(np.sum(~bn.found))} of {face.size} face nodes are off the disc")
    z_mid, half = bn.z_mid, bn.half
    side = np.sign(pad.mesh.coords[:, 2].mean() - z_mid.mean())
    if side == 0:
        raise ValueError(f"{name}{src}: the pad's centroid lies on the disc mid-plane: "
                         "which side it rubs is undefined")
    geo = "outboard" if side > 0 else "inboard"
    if pad.side is not None and pad.side != geo:
        k = int(np.argmin(side * (xyz[:, 2] - z_mid)))
        raise ValueError(
            f"{name}{src}: labelled side={pad.side!r} but it lies on the {'+' if side > 0 else '-'}z "
            f"side of the disc, the {geo} side (friction-face node {int(face[k])} at z = "
            f"{xyz[k, 2] * 1e3:.3f} mm, disc mid-plane z = {z_mid[k] * 1e3:.3f} mm); "
            "pass side=None to take it from the geometry")
    gap = side * (xyz[:, 2] - z_mid) - half
    k = int(np.argmax(np.abs(gap)))
    if abs(gap[k]) > tol:
        raise ValueError(
            f"{name}{src}: friction-face node {int(face[k])} is {gap[k] * 1e3:+.3f} mm from the disc "
            f"surface (node z = {xyz[k, 2] * 1e3:.3f} mm, surface z = "
            f"{(z_mid[k] + side * half[k]) * 1e3:.3f} mm), beyond gap_tolerance_mm = "
            f"{tol * 1e3:g} mm: place the friction face on the disc surface")
    depth = side * (pad.mesh.coords[:, 2] - z_mid.mean())
    level = (side * (xyz[:, 2] - z_mid.mean())).min()
    j = int(np.argmin(depth))
    if depth[j] < level - tol:
        raise ValueError(
            f"{name}{src}: pad node {int(pad.mesh.node_ids[j])} lies "
            f"{(level - depth[j]) * 1e3:.3f} mm nearer the disc than the friction face: the "
            "friction face must be the pad's face towards the disc (its normal pointing to the disc)")
    nodes, w = bn.nodes[int(side > 0)], bn.weights[int(side > 0)]
    return pd.DataFrame({"side": geo, "side_sign": int(side),
                         "disc_node": nodes[np.arange(face.size), w.argmax(1)], "pad_node": face,
                         "gap_mm": gap * 1e3, "_nodes": list(nodes), "_w": list(w)})


class OwnBrakeModel(BrakeModel):
    """The coupled model of an own brake (full FE model); interface as :class:`BrakeModel`.

    Attributes: ``options`` (:class:`BrakeOptions`), ``disc``, ``pads``,
    ``mesh``, ``system``, ``pairs`` (``side, pad, disc_node, pad_node,
    force_n, k_n_per_m``), ``K_struct``, ``M``, ``K_normal_unit``,
    ``K_friction_unit``, ``interface_operators``.
    """

    def __init__(self, disc: DiscPart, pads, options: BrakeOptions):
        self.options, self.disc, self.pads = options, disc, list(pads)
        mesh, comp_of = Mesh(), {}
        for name, part in [("disc", disc)] + [(f"pad{i}", p) for i, p in enumerate(self.pads)]:
            clash = np.intersect1d(part.mesh.node_ids, mesh.node_ids)
            if clash.size:
                raise ValueError(f"node ids of {name} clash with another part's ({clash[:3]}); "
                                 "give the parts different first_id")
            mesh.add_nodes(part.mesh.node_ids, part.mesh.coords)
            comp_of.update(dict.fromkeys(part.mesh.node_ids.tolist(), name))
        for part in [disc] + self.pads:
            for b in part.mesh.blocks:
                mesh.add_block(b.kind, b.conn, ids=b.ids, name=b.name, **b.options, **b.props)
        for i, p in enumerate(self.pads):
            if options.ks > 0 and p.supports.size:
                mesh.add_block("spring_ground", p.supports, name=f"support_{i}", dof="uz",
                               k=options.ks / p.supports.size)
            if options.abutment_stiffness > 0 and p.abutments.size:
                for dof in ("ux", "uy"):
                    mesh.add_block("spring_ground", p.abutments, name=f"abutment_{i}_{dof}",
                                   dof=dof, k=options.abutment_stiffness)
        asm = assemble(mesh, frames=cylindrical_frames(mesh, disc.mesh.node_ids))
        self.mesh, self.system = mesh, asm.constrain(disc.fixed_dofs())
        node, dof = self.system.parent.dofs.labels()
        labels = (node[self.system.free], dof[self.system.free])
        comp = np.array([comp_of[int(n)] for n in labels[0]])
        self._st = _Space(self.system.K, self.system.M, labels,
                          {c: np.flatnonzero(comp == c) for c in dict.fromkeys(comp_of.values())})
        self.K_struct, self.M = self._st.K, self._st.M
        rows = []
        for i, (p, (F, total)) in enumerate(zip(self.pads, _forces(self.pads, options))):
            geo = pad_on_disc(disc, p, options.gap_tolerance_mm, name=f"pad {i}")
            rows.append(geo.assign(pad=i, force_n=F, unit=F / total))
        pairs = pd.concat(rows, ignore_index=True)
        pairs["k_n_per_m"] = pairs["unit"] * options.kc
        pad_xyz = self.mesh.coords_of(pairs["pad_node"].to_numpy())
        normal = np.column_stack([np.zeros((len(pairs), 2)), -pairs["side_sign"].to_numpy(float)])
        if isinstance(options.friction_direction, str):
            tangent = sliding_directions(pad_xyz, options.rotation_axis)
        else:
            tangent = np.broadcast_to(np.asarray(options.friction_direction, float), pad_xyz.shape)
        self.interface_operators = directional_operators(
            self.system, pairs["pad_node"].to_numpy(), np.stack(pairs["_nodes"]),
            np.stack(pairs["_w"]), normal, tangent)
        lever = disc.surface_lever(self.system, pad_xyz[:, :2], tangent, pairs["side_sign"])
        if lever is not None:                          # Mindlin disc: surface = mid-plane + theta x c
            self.interface_operators = (self.interface_operators[0] + lever,
                                        self.interface_operators[1])
        self.interface_dofs = None
        self.K_normal_unit, self.K_friction_unit = directional_interface_matrices(
            self.interface_operators, pairs["unit"].to_numpy())
        self.pairs = pairs.drop(columns=["_nodes", "_w", "unit", "side_sign"])

    def modes(self, fmin_hz=0.0, fmax_hz=10000.0) -> RealModes:
        """Real modes of the coupled brake at mu = 0 (:func:`squeal.brake.modal.coupled_real_modes`)."""
        return coupled_real_modes(self, fmin_hz, fmax_hz)

    def natural_frequencies(self, fmin_hz=0.0, fmax_hz=10000.0) -> np.ndarray:
        """Natural frequencies (Hz) of the coupled brake at mu = 0, ascending."""
        return self.modes(fmin_hz, fmax_hz).freq_hz

    def grounded(self) -> bool:
        """Supports and abutments present and the disc's inner edge held."""
        o = self.options
        return (o.ks > 0 and o.abutment_stiffness > 0 and self.disc.inner_edge != "free"
                and all(p.abutments.size for p in self.pads))

    def __repr__(self):
        o = self.options
        return (f"OwnBrakeModel(n_dof={self.n_dof}, pads={len(self.pads)}, kc={o.kc / 1e6:g} MN/m, "
                f"ks={o.ks / 1e6:g} MN/m, mu={o.mu:g})")

    def with_(self, **changes) -> "OwnBrakeModel":
        """The model with some options changed (rebuilt and checked by :func:`brake_model`)."""
        unknown = sorted(set(changes) - set(self.options.__dict__))
        if unknown:
            raise ValueError(f"with_: unknown options {unknown}; valid: {sorted(self.options.__dict__)}")
        return brake_model(self.disc, self.pads, **{**self.options.__dict__, **changes})


def brake_model(disc: DiscPart, pads, *, kc=350e6, mu=0.4, ks=24e6, abutment_stiffness=1.2e6,
                distribution="uniform", ftot=None, contact_load_n=1734.9,
                rotation_axis=(0.0, 0.0, 1.0), friction_direction="sliding",
                gap_tolerance_mm=0.1, allow_extreme=False) -> OwnBrakeModel:
    """The coupled disc-pad model of your own brake (module docstring).

    Parameters
    ----------
    disc : DiscPart
        :func:`squeal.brake.parts.disc_from_geometry` or ``disc_from_mesh_file``.
    pads : sequence of PadPart
        :func:`squeal.brake.parts.pad_from_mesh_file` (one or more pads, each
        with its friction face on a disc surface).
    kc : float
        Total contact stiffness per pad, N/m (>= 0; plausible 1e6-1e11).
    mu : float
        Friction coefficient, 0 <= mu < 1.
    ks : float
        Total support stiffness per pad, N/m (shared by its support nodes).
    abutment_stiffness : float
        N/m per abutment node and direction (UX, UY).
    distribution : {'uniform', 'contact'} or dict
        Nodal forces behind k_i (module docstring).
    ftot : float, optional
        F_TOT of eq 3.3, N (default: each pad's own total force).
    contact_load_n : float
        Load of the contact analysis (``'contact'``), N.
    rotation_axis : 3-vector
        Direction of the disc's angular velocity (right-hand rule), parallel to
        the disc axis (global z): ``(0, 0, 1)`` the thesis's sense, ``(0, 0, -1)``
        the reverse.
    friction_direction : 'sliding' or 3-vector
        'sliding': along the disc's sliding direction at each pad node; a vector
        perpendicular to the axis: one fixed global direction for every pair
        (``(0, 1, 0)``: the thesis deck's global Y).
    gap_tolerance_mm : float
        Largest distance (mm) of a friction-face node from the disc surface.
    allow_extreme : bool
        Accept implausible stiffnesses and forces (unit-slip checks,
        :mod:`squeal.io.checks`).

    Returns
    -------
    OwnBrakeModel
        The coupled brake (disc, pads, springs, interface at unit K_c and mu),
        with real modes (:meth:`OwnBrakeModel.modes`) and complex modes.

    Raises
    ------
    TypeError, ValueError
        A parameter of the wrong type, out of range or implausible (named), or
        a pad that is not on a disc surface (:func:`pad_on_disc`).

    Examples
    --------
    The README section "Use it on your own brake" builds pads from files; here
    the thesis's pads (the same objects a file gives), placed on the disc
    surfaces (the deck places both above the disc):

    >>> from squeal.brake.parts import PadPart, disc_from_geometry, transformed
    >>> from squeal.io import deck
    >>> from squeal.thesis.components import pad_mesh
    >>> disc = disc_from_geometry(0.068, 0.12, 0.0102, E_pa=120e9, nu=0.3, rho=7520.0,
    ...                           first_id=20000)
    >>> pads = []
    >>> for s, face_z in (("inboard", -0.0051), ("outboard", 0.0051)):
    ...     p = PadPart(pad_mesh(s), s, deck.friction_face_nodes(s), np.zeros(0, int),
    ...                 np.zeros(0, int))
    ...     dz = face_z - p.mesh.coords_of(p.friction_face)[0, 2]
    ...     pads.append(transformed(p, shift_m=(0.0, 0.0, dz)))
    >>> m = brake_model(disc, pads, kc=300e6, ks=0.0, abutment_stiffness=0.0)
    >>> m.n_dof, round(m.pairs["k_n_per_m"].sum() / 1e6), sorted(set(m.pairs["side"]))
    (2478, 600, ['inboard', 'outboard'])
    """
    ext = checks.flag("allow_extreme", allow_extreme)
    kc = checks.quantity("contact_stiffness", "kc", kc, allow_extreme=ext)
    mu = checks.quantity("friction", "mu", mu)
    ks = checks.quantity("spring_stiffness", "ks", ks, allow_extreme=ext)
    ab = checks.quantity("spring_stiffness", "abutment_stiffness", abutment_stiffness,
                         allow_extreme=ext)
    ftot = checks.quantity("force", "ftot", ftot, allow_extreme=ext, optional=True)
    load = checks.quantity("force", "contact_load_n", contact_load_n, allow_extreme=ext)
    gap = checks.real("gap_tolerance_mm", gap_tolerance_mm, 0.0, 10.0, unit="mm")
    axis = checks.reals("rotation_axis", rotation_axis, ndim=1)
    if axis.shape != (3,) or np.linalg.norm(axis) == 0 or np.hypot(*axis[:2]) > 1e-9 * abs(axis[2]):
        raise ValueError(f"rotation_axis must be (0, 0, +1) or (0, 0, -1) (the disc axis is the "
                         f"global z axis, squeal.brake.parts; its sign is the sense), got "
                         f"{np.asarray(rotation_axis).tolist()!r}")
    axis = (0.0, 0.0, float(np.sign(axis[2])))
    if isinstance(friction_direction, str):
        checks.choice("friction_direction", friction_direction, ("sliding",))
    else:
        d = checks.reals("friction_direction", friction_direction, ndim=1)
        if d.shape != (3,) or np.linalg.norm(d) == 0 or abs(d[2]) > 1e-9 * np.linalg.norm(d):
            raise ValueError("friction_direction must be 'sliding' or a non-zero 3-vector "
                             f"perpendicular to the disc axis (z), got {d.tolist()!r}")
        friction_direction = tuple((d / np.linalg.norm(d)).tolist())
    if isinstance(distribution, str):
        checks.choice("distribution", distribution, _DISTRIBUTIONS)
    elif not isinstance(distribution, dict):
        raise TypeError(f"distribution must be one of {list(_DISTRIBUTIONS)} or a dict "
                        f"{{pad index: forces by node}}, got {type(distribution).__name__}")
    pads = list(pads)
    if not isinstance(disc, DiscPart):
        raise TypeError(f"disc must be a DiscPart (squeal.brake.parts), got {type(disc).__name__}")
    if not pads or not all(isinstance(p, PadPart) for p in pads):
        raise TypeError("pads must be one or more PadPart (squeal.brake.parts.pad_from_mesh_file)")
    return OwnBrakeModel(disc, pads, BrakeOptions(kc, mu, ks, ab, distribution, ftot, load, axis,
                                                  friction_direction, gap, ext))
