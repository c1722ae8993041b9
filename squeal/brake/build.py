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
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import pandas as pd
import scipy.sparse as sp

from squeal.brake.interface import interface_operators, locate_in_quads, unit_interface_matrices
from squeal.brake.model import BrakeModel
from squeal.brake.parts import INNER_EDGES, DiscPart, PadPart
from squeal.fe.assembly import assemble, cylindrical_frames
from squeal.fe.mesh import Mesh
from squeal.solve.lcp import solve_contact

__all__ = ["BrakeOptions", "OwnBrakeModel", "brake_model", "pad_contact_forces"]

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


@dataclass
class _Space:
    K: sp.csr_matrix
    M: sp.csr_matrix
    labels: tuple
    comp: dict
    T: object = None
    masters: object = None
    cache: dict = field(default_factory=dict)


def pad_contact_forces(pad: PadPart, mu=0.4, load_n=1734.9) -> pd.Series:
    """Normal contact forces of ``pad`` pressed on a rigid flat disc (Ch 5, gap elements).

    The load ``load_n`` (N) is shared equally by the support nodes and pushes
    the pad towards the disc (from the support nodes' side to the face's); the abutment nodes are held in UX and UY; the
    friction-face nodes may lift off or stick/slide with friction ``mu``
    along the disc's sliding direction e_theta (thesis §5.2).
    """
    if pad.supports.size == 0:
        raise ValueError("distribution='contact' needs support nodes (where the load acts)")
    asm = assemble(pad.mesh)
    con = asm.constrain([(pad.abutments, ("ux", "uy"))] if pad.abutments.size else [])
    face = pad.friction_face
    toward = float(np.sign(pad.mesh.coords_of(face)[:, 2].mean()
                           - pad.mesh.coords_of(pad.supports)[:, 2].mean()))
    r, th, _ = pad.mesh.cylindrical(face)
    f = np.zeros(con.K.shape[0])
    f[con.index(pad.supports, "uz")] = toward * load_n / pad.supports.size
    res = solve_contact(con.K, f, con.index(face, "uz"),
                        np.column_stack([con.index(face, "ux"), con.index(face, "uy")]), mu=mu,
                        normal_sign=toward, tangent_direction=np.column_stack([-np.sin(th),
                                                                               np.cos(th)]),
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
            F = pad_contact_forces(pad, o.mu, o.contact_load_n)
        else:
            raise ValueError(f"distribution must be one of {_DISTRIBUTIONS} or a dict "
                             f"{{pad index: forces by node}}, got {d!r}")
        total = F.sum() if o.ftot is None else o.ftot
        out.append((F.to_numpy(float), float(total)))
    return out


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
                mesh.add_block(b.kind, b.conn, ids=b.ids, name=b.name, **b.props)
        for i, p in enumerate(self.pads):
            if options.ks > 0 and p.supports.size:
                mesh.add_block("spring_ground", p.supports, name=f"support_{i}", dof="uz",
                               k=options.ks / p.supports.size)
            if options.abutment_stiffness > 0 and p.abutments.size:
                for dof in ("ux", "uy"):
                    mesh.add_block("spring_ground", p.abutments, name=f"abutment_{i}_{dof}",
                                   dof=dof, k=options.abutment_stiffness)
        asm = assemble(mesh, frames=cylindrical_frames(mesh, disc.mesh.node_ids))
        fixed = [(disc.mesh.node_ids, ("ux", "uy", "rz"))]
        if INNER_EDGES[disc.inner_edge]:
            fixed.append((disc.inner_nodes, INNER_EDGES[disc.inner_edge]))
        self.mesh, self.system = mesh, asm.constrain(fixed)
        node, dof = self.system.parent.dofs.labels()
        labels = (node[self.system.free], dof[self.system.free])
        comp = np.array([comp_of[int(n)] for n in labels[0]])
        self._st = _Space(self.system.K, self.system.M, labels,
                          {c: np.flatnonzero(comp == c) for c in dict.fromkeys(comp_of.values())})
        self.K_struct, self.M = self._st.K, self._st.M
        blk = disc.mesh.blocks[0]
        quad_xy = disc.mesh.coords_of(blk.conn)[:, :, :2]
        rows = []
        for i, (p, (F, total)) in enumerate(zip(self.pads, _forces(self.pads, options))):
            q, w = locate_in_quads(quad_xy, p.mesh.coords_of(p.friction_face)[:, :2])
            nodes = blk.conn[q]
            rows.append(pd.DataFrame({"side": p.side, "pad": i,
                                      "disc_node": nodes[np.arange(len(q)), w.argmax(1)],
                                      "pad_node": p.friction_face, "force_n": F,
                                      "unit": F / total, "_nodes": list(nodes), "_w": list(w)}))
        pairs = pd.concat(rows, ignore_index=True)
        pairs["k_n_per_m"] = pairs["unit"] * options.kc
        self.interface_operators = interface_operators(
            self.system, pairs["pad_node"].to_numpy(), np.stack(pairs["_nodes"]),
            np.stack(pairs["_w"]))
        self.interface_dofs = None
        self.K_normal_unit, self.K_friction_unit = unit_interface_matrices(
            self.interface_operators, pairs["unit"].to_numpy(), pairs["side"].to_numpy())
        self.pairs = pairs.drop(columns=["_nodes", "_w", "unit"])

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
        """The model with some options changed (rebuilt)."""
        return OwnBrakeModel(self.disc, self.pads, BrakeOptions(**{**self.options.__dict__,
                                                                   **changes}))


def brake_model(disc: DiscPart, pads, *, kc=350e6, mu=0.4, ks=24e6, abutment_stiffness=1.2e6,
                distribution="uniform", ftot=None, contact_load_n=1734.9) -> OwnBrakeModel:
    """The coupled disc-pad model of your own brake (module docstring).

    Parameters
    ----------
    disc : DiscPart
        :func:`squeal.brake.parts.disc_from_geometry` or ``disc_from_mesh_file``.
    pads : sequence of PadPart
        :func:`squeal.brake.parts.pad_from_mesh_file` (one or two pads).
    kc : float
        Total contact stiffness per pad, N/m (>= 0).
    mu : float
        Friction coefficient, 0 <= mu < 1.
    ks : float
        Total support stiffness per pad, N/m (shared by its support nodes).
    abutment_stiffness : float
        N/m per abutment node and direction (UX, UY).
    distribution : {'uniform', 'contact'} or dict
        Nodal forces behind k_i (module docstring).
    ftot : float, optional
        F_TOT of eq 3.3 (default: each pad's own total force).
    contact_load_n : float
        Load of the contact analysis (``'contact'``), N.

    Examples
    --------
    The README section "Use it on your own brake" builds pads from files; here
    the thesis's pads (the same objects a file gives):

    >>> from squeal.brake.parts import PadPart, disc_from_geometry
    >>> from squeal.io import deck
    >>> from squeal.thesis.components import pad_mesh
    >>> disc = disc_from_geometry(0.068, 0.12, 0.0102, E_pa=120e9, nu=0.3, rho=7520.0,
    ...                           first_id=20000)
    >>> pads = [PadPart(pad_mesh(s), s, deck.friction_face_nodes(s), np.zeros(0, int),
    ...                 np.zeros(0, int)) for s in ("inboard", "outboard")]
    >>> m = brake_model(disc, pads, kc=300e6, ks=0.0, abutment_stiffness=0.0)
    >>> m.n_dof, round(m.pairs["k_n_per_m"].sum() / 1e6)
    (2478, 600)
    """
    for name, v in (("kc", kc), ("ks", ks), ("abutment_stiffness", abutment_stiffness)):
        if not (np.isfinite(float(v)) and float(v) >= 0):
            raise ValueError(f"{name} must be finite and >= 0 (N/m), got {v!r}")
    if not (np.isfinite(float(mu)) and 0 <= float(mu) < 1):
        raise ValueError(f"mu (friction coefficient) must lie in [0, 1), got {mu!r}")
    if ftot is not None and not (np.isfinite(float(ftot)) and float(ftot) > 0):
        raise ValueError(f"ftot must be finite and > 0 (N), got {ftot!r}")
    pads = list(pads)
    if not pads or not all(isinstance(p, PadPart) for p in pads) or not isinstance(disc, DiscPart):
        raise ValueError("need a DiscPart and one or more PadPart (squeal.brake.parts)")
    return OwnBrakeModel(disc, pads, BrakeOptions(float(kc), float(mu), float(ks),
                                                  float(abutment_stiffness), distribution,
                                                  None if ftot is None else float(ftot),
                                                  float(contact_load_n)))
