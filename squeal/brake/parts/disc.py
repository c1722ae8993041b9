"""A disc of your own brake: a flat annulus of shells from geometry or from a shell mesh file.

The disc axis is the global z axis, the disc's mid-plane a plane z = const;
its nodes get cylindrical nodal axes (UX radial, UY tangential) as in the
thesis (NROTAT, Appendix II).  :meth:`DiscPart.beneath` gives the disc point
beneath a pad node; a Mindlin shell's surface also slides by its rotation
x t/2 (:meth:`DiscPart.surface_lever`).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
import scipy.sparse as sp

from squeal.brake.interface import locate_in_quads
from squeal.brake.parts.material import material_values
from squeal.brake.parts.meshfile import (
    mesh_path,
    read_mesh_file,
    refuse_coincident_nodes,
    refuse_degenerate_quads,
)
from squeal.fe.mesh import Mesh, annulus_shell_mesh
from squeal.io import checks

__all__ = ["INNER_EDGES", "INNER_EDGES_INPLANE", "SHELLS", "Beneath", "DiscPart", "disc_from_geometry",
           "disc_from_mesh_file"]

#: Inner-edge conditions of the disc: DOFs fixed at the inner periphery (nodal axes).
INNER_EDGES = {"clamped": ("uz", "rx", "ry"), "pinned": ("uz",), "free": ()}
#: The same with the in-plane DOFs modelled (``shell='mindlin'``): the bore also held in its plane.
INNER_EDGES_INPLANE = {"clamped": ("ux", "uy", "uz", "rx", "ry", "rz"), "pinned": ("ux", "uy", "uz"),
                       "free": ()}
#: Shell theories of a disc (``shell``): thin DKQ (in-plane DOFs not modelled) or Mindlin (MITC4).
SHELLS = ("kirchhoff", "mindlin")



class Beneath(NamedTuple):
    """The disc beneath points (m of them): see :meth:`DiscPart.beneath`."""

    found: np.ndarray          # (m,) bool: a disc point lies beneath
    z_mid: np.ndarray          # (m,) mid-plane level there (m)
    half: np.ndarray           # (m,) half the thickness there (m)
    nodes: np.ndarray          # (2, m, k) disc nodes of the surface point, [-z side, +z side]
    weights: np.ndarray        # (2, m, k) their interpolation weights


@dataclass
class DiscPart:
    """A disc: shell mesh (one ``shell4`` block), inner-periphery nodes and their condition."""

    mesh: Mesh
    inner_nodes: np.ndarray
    inner_edge: str = "clamped"

    @property
    def shell(self) -> str:
        """The shell theory of the disc's elements, ``'kirchhoff'`` or ``'mindlin'``."""
        return self.mesh.blocks[0].options.get("plate", "kirchhoff")

    def fixed_dofs(self):
        """``[(node ids, dofs), ...]`` held fixed (nodal axes): in-plane and drilling DOFs, inner edge.

        Thin shells: their in-plane DOFs (UX, UY) and drilling rotation (ROTZ)
        are not modelled (decoupled from bending, §7.2).  Mindlin shells keep
        them (the in-plane modes appear, friction loads the disc in its plane
        at its surface, :meth:`surface_lever`) and hold the inner edge in its
        plane too (:data:`INNER_EDGES_INPLANE`).
        """
        if self.shell == "mindlin":
            dofs = INNER_EDGES_INPLANE[self.inner_edge]
            return [(self.inner_nodes, dofs)] if dofs else []
        fixed = [(self.mesh.node_ids, ("ux", "uy", "rz"))]
        if INNER_EDGES[self.inner_edge]:
            fixed.append((self.inner_nodes, INNER_EDGES[self.inner_edge]))
        return fixed

    def surface_lever(self, system, xy, tangent, side_sign):
        r"""Rotation part of the sliding displacement of the disc surface beneath ``xy``, or None.

        A Mindlin shell's surface point moves by :math:`u_m + \theta\times c` with
        :math:`c = \pm\tfrac{t}{2} e_z` the offset from the mid-plane to the rubbed
        surface (sign ``side_sign``: +1 for the +z face); its component along the
        sliding direction is :math:`\theta\cdot(c\times t)`, interpolated with
        the mid-plane weights.  Returns the sparse (m, n_free) rows of that term
        (rotations in the nodal frames of ``system``; fixed DOFs contribute
        nothing), to add to the tangential interface operator.  Thin shells:
        None (their in-plane DOFs are not modelled, §7.2: no change to the thesis model).
        """
        if self.shell != "mindlin":
            return None
        bn = self.beneath(np.asarray(xy, float))
        s = np.asarray(side_sign, float)
        c = np.zeros((len(s), 3))
        c[:, 2] = s * bn.half
        arm = np.cross(c, np.asarray(tangent, float))                  # c x t, global
        nodes, w = bn.nodes[0], bn.weights[0]
        F = system.parent.frames[system.parent.mesh.index_of(nodes)]   # (m, k, 3, 3)
        comp = np.einsum("mkji,mj->mki", F, arm)                        # Lambda^T (c x t)
        rows, cols, vals = [], [], []
        for k, dof in enumerate(("rx", "ry", "rz")):
            idx = system.index(nodes, dof, strict=False)
            v = w * comp[:, :, k]
            keep = (idx >= 0) & (v != 0)
            rows.append(np.broadcast_to(np.arange(len(s))[:, None], v.shape)[keep])
            cols.append(idx[keep])
            vals.append(v[keep])
        return sp.csr_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))),
                             shape=(len(s), system.K.shape[0]))

    def label_nodes(self) -> np.ndarray:
        """Nodes whose displacements label the disc modes (Ch 4): every shell node."""
        return self.mesh.node_ids

    def beneath(self, xy) -> Beneath:
        r"""The disc point beneath each point ``xy`` (m, 2): mid-plane, thickness, surface nodes.

        The point lies in one shell quad; its bilinear weights :math:`N_a(\xi, \eta)`
        (:func:`squeal.brake.interface.locate_in_quads`) interpolate the
        mid-plane level and, for either surface (a shell's surface moves axially
        with its mid-plane), the displacement from the quad's four nodes.
        """
        blk = self.mesh.blocks[0]
        quad = self.mesh.coords_of(blk.conn)
        q, w = locate_in_quads(quad[:, :, :2], xy, missing="mark")
        ok = q >= 0
        qq = np.where(ok, q, 0)
        z_mid = np.einsum("ma,ma->m", w, quad[qq][:, :, 2])
        half = np.where(ok, 0.5 * blk.props["thickness"][qq], 0.0)
        nodes = blk.conn[qq]
        return Beneath(ok, z_mid, half, np.stack([nodes, nodes]), np.stack([w, w]))



def _edge(inner_edge):
    return checks.choice("inner_edge", inner_edge, sorted(INNER_EDGES))


def _inner(mesh):
    r = np.hypot(mesh.coords[:, 0], mesh.coords[:, 1])
    return mesh.node_ids[np.isclose(r, r.min(), rtol=1e-9, atol=1e-12)]


def disc_from_geometry(inner_radius_m, outer_radius_m, thickness_m, *, inner_edge="clamped",
                       n_radial=5, n_segments=60, E_pa, nu, rho, z_m=0.0, radii_m=None,
                       first_id=1, shell="kirchhoff", allow_extreme=False) -> DiscPart:
    """A flat annular disc of 4-node shells (the thesis's disc model, §4.3.1, for any geometry).

    Parameters
    ----------
    inner_radius_m, outer_radius_m : float
        0 < a < b (m).
    thickness_m : float or array_like (n_radial,)
        Shell thickness, one value or one per ring of elements (m).
    inner_edge : {'clamped', 'pinned', 'free'}
        'clamped': w and both slopes fixed at the inner periphery; 'pinned': w
        fixed (the thesis deck, rotations free); 'free'.  The in-plane DOFs of
        the disc are not modelled (flat shell: decoupled from bending, §7.2).
    n_radial, n_segments : int
        Rings of elements (1-40) and segments around (8-720).
    E_pa, nu, rho : float
    z_m : float
        Mid-plane level (m).
    radii_m : array_like, optional
        Explicit radial stations (then ``n_radial = len - 1``).
    first_id : int
        Id of the first node.
    shell : {'kirchhoff', 'mindlin'}
        'kirchhoff': thin DKQ shells, in-plane DOFs not modelled (the thesis's
        disc, bit-identical); 'mindlin': Mindlin-Reissner shells with MITC4
        transverse shear and rotary inertia, in-plane DOFs included
        (:mod:`squeal.fe.elements.mindlin`), for thick discs.
    allow_extreme : bool
        Accept implausible values (unit-slip checks of :mod:`squeal.io.checks`:
        radii 5 mm-1 m, thickness 0.1 mm-0.1 m, E 0.1-1000 GPa, rho 500-25 000 kg/m^3).

    Returns
    -------
    DiscPart
        The shell mesh (one ``shell4`` block), its inner-periphery nodes and
        the inner-edge condition.

    Raises
    ------
    TypeError, ValueError
        A parameter of the wrong type, out of range or implausible (named).

    Examples
    --------
    >>> d = disc_from_geometry(0.068, 0.12, 0.0102, n_radial=5, n_segments=60,
    ...                        E_pa=120e9, nu=0.3, rho=7520.0)
    >>> d.mesh.n_nodes, d.inner_nodes.size
    (360, 60)
    """
    ext = checks.flag("allow_extreme", allow_extreme)
    a = checks.quantity("radius", "inner_radius_m", inner_radius_m, allow_extreme=ext)
    b = checks.quantity("radius", "outer_radius_m", outer_radius_m, allow_extreme=ext)
    if not a < b:
        raise ValueError(f"need inner_radius_m < outer_radius_m, got {a!r}, {b!r}")
    if radii_m is None:
        n_r = checks.integer("n_radial", n_radial, 1, 40)
    else:
        radii_m = checks.quantity("radius", "radii_m", radii_m, allow_extreme=ext, array=True, ndim=1)
        if radii_m.size < 2 or np.any(np.diff(radii_m) <= 0) or not (
                np.isclose(radii_m[0], a) and np.isclose(radii_m[-1], b)):
            raise ValueError("radii_m must hold at least two increasing stations from "
                             f"inner_radius_m to outer_radius_m, got {radii_m.tolist()!r}")
        n_r = radii_m.size - 1
    n_t = checks.integer("n_segments", n_segments, 8, 720)
    t = checks.quantity("thickness", "thickness_m", thickness_m, allow_extreme=ext, array=True)
    if t.ndim > 1 or (t.ndim == 1 and t.size != n_r):
        raise ValueError(f"thickness_m must be one value or one per ring ({n_r}), got shape {t.shape}")
    if np.any(t >= b - a):
        raise ValueError(f"thickness_m must be smaller than the radial width {b - a:g} m, got "
                         f"{np.max(t):g} m")
    E, nu, rho = material_values("", E_pa, nu, rho, ext)
    mesh = annulus_shell_mesh(a, b, n_r, n_t, E=E, nu=nu, rho=rho, thickness=t,
                              z=checks.real("z_m", z_m, unit="m"), radii=radii_m,
                              first_id=checks.integer("first_id", first_id, 1, 10**9))
    _set_shell(mesh, shell)
    return DiscPart(mesh, _inner(mesh), _edge(inner_edge))


def _set_shell(mesh, shell):
    """Mark the disc's shell block with its plate theory (default thin: unmarked, as before)."""
    if checks.choice("shell", shell, list(SHELLS)) == "mindlin":
        mesh.blocks[0].options["plate"] = "mindlin"


def disc_from_mesh_file(path, thickness_m, *, E_pa, nu, rho, inner_edge="clamped",
                        first_id=1, shell="kirchhoff", allow_extreme=False) -> DiscPart:
    """A disc from a shell mesh file (``quad`` cells, flat, normal along z): see :func:`disc_from_geometry`.

    Raises
    ------
    TypeError, ValueError
        A parameter of the wrong type, out of range or implausible (named); an
        unreadable or truncated file, no quad cells, a disc that is not flat,
        coincident or duplicated nodes, or a degenerate quad (the file named).
    """
    path = mesh_path(path)
    ext = checks.flag("allow_extreme", allow_extreme)
    t = checks.quantity("thickness", "thickness_m", thickness_m, allow_extreme=ext)
    E, nu, rho = material_values("", E_pa, nu, rho, ext)
    edge = _edge(inner_edge)
    first = checks.integer("first_id", first_id, 1, 10**9)
    m = read_mesh_file(path)
    quads = [c.data for c in m.cells if c.type == "quad"]
    if not quads:
        raise ValueError(f"mesh file {path!r}: no quad (4-node shell) cells")
    pts = np.asarray(m.points, float)
    if pts.shape[1] == 2:
        pts = np.column_stack([pts, np.zeros(len(pts))])
    if np.ptp(pts[:, 2]) > 1e-9 * np.ptp(pts[:, 0]):
        raise ValueError(f"mesh file {path!r}: the disc must be flat (z = const)")
    conn = np.vstack(quads)
    refuse_coincident_nodes(path, pts, np.unique(conn))
    refuse_degenerate_quads(path, pts[conn])
    ids = first + np.arange(len(pts))
    mesh = Mesh(ids, pts)
    mesh.add_block("shell4", ids[conn], name="disc", E=E, nu=nu, rho=rho, thickness=t)
    _set_shell(mesh, shell)
    return DiscPart(mesh, _inner(mesh), edge)

