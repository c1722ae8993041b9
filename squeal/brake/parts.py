"""Components of your own brake: a disc from geometry or a shell mesh file, pads from hex mesh files.

Units SI (m, Pa, kg/m^3).  The disc axis is the global z axis, the disc's
mid-plane a plane z = const; its nodes get cylindrical nodal axes (UX radial,
UY tangential) as in the thesis (NROTAT, Appendix II).  A pad file gives the
pad already placed: its friction face lies on the disc surface it rubs
(mid-plane +/- half the shell thickness); the coupled model pairs each
friction-face node with the disc point beneath it (the thesis's model couples
the pad face to the disc mid-plane nodes, §7.2; a shell's surface moves
axially with its mid-plane; a Mindlin shell's surface also slides by
its rotation x t/2, :meth:`DiscPart.surface_lever`).  Which side a pad is on (inboard: -z,
outboard: +z) follows from the coordinates (:mod:`squeal.brake.build`); a
``side`` label, if given, is checked against them.

Mesh files are read with meshio (Abaqus ``.inp``, VTU, any format meshio reads):
cells ``quad`` (disc shells), ``hexahedron`` and ``wedge`` (pad bricks; a wedge
I,J,K,M,N,O becomes the degenerate brick I,J,K,K,M,N,O,O of
:mod:`squeal.fe.mesh`); node sets (``*NSET``, VTU point data is not a set)
name the friction face, the supports and the abutments; element sets
(``*ELSET``) can carry different materials (backplate, friction material).
"""

from __future__ import annotations

import contextlib
import io
import os
from dataclasses import dataclass, replace
from typing import NamedTuple

import numpy as np
import scipy.sparse as sp

from squeal.brake.interface import locate_in_quads
from squeal.fe.elements.brick import hex8_jacobian
from squeal.fe.mesh import Mesh, annulus_shell_mesh
from squeal.io import checks
from squeal.io.deferred import meshio
from squeal.io.export import inp_text

__all__ = ["INNER_EDGES", "INNER_EDGES_INPLANE", "SHELLS", "Beneath", "DiscPart", "PadPart", "disc_from_geometry", "disc_from_mesh_file",
           "pad_from_mesh_file", "write_pad_inp", "transformed", "mesh_path", "read_mesh_file",
           "refuse_degenerate_bricks", "refuse_coincident_nodes", "node_set", "checked_brick_nodes"]

#: Inner-edge conditions of the disc: DOFs fixed at the inner periphery (nodal axes).
INNER_EDGES = {"clamped": ("uz", "rx", "ry"), "pinned": ("uz",), "free": ()}
#: The same with the in-plane DOFs modelled (``shell='mindlin'``): the bore also held in its plane.
INNER_EDGES_INPLANE = {"clamped": ("ux", "uy", "uz", "rx", "ry", "rz"), "pinned": ("ux", "uy", "uz"),
                       "free": ()}
#: Shell theories of a disc (``shell``): thin DKQ (in-plane DOFs not modelled) or Mindlin (MITC4).
SHELLS = ("kirchhoff", "mindlin")
_MAX_NODES = 200_000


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


@dataclass
class PadPart:
    """A pad: brick mesh, side label (None: from the geometry) and named node sets (ids of ``mesh``)."""

    mesh: Mesh
    side: str
    friction_face: np.ndarray
    supports: np.ndarray
    abutments: np.ndarray
    source: str = ""


def _material(prefix, E_pa, nu, rho, ext):
    """Checked (E_pa, nu, rho) of one material (names prefixed for a tuple entry)."""
    return (checks.quantity("modulus", f"{prefix}E_pa", E_pa, allow_extreme=ext),
            checks.quantity("poisson", f"{prefix}nu", nu, allow_extreme=ext),
            checks.quantity("density", f"{prefix}rho", rho, allow_extreme=ext))


def _material_tuple(name, mat, ext):
    if isinstance(mat, (str, bytes)) or not hasattr(mat, "__len__") or len(mat) != 3:
        raise TypeError(f"{name} must be a tuple (E_pa, nu, rho), got {mat!r}")
    return _material(f"{name}: ", *mat, ext)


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
    E, nu, rho = _material("", E_pa, nu, rho, ext)
    mesh = annulus_shell_mesh(a, b, n_r, n_t, E=E, nu=nu, rho=rho, thickness=t,
                              z=checks.real("z_m", z_m, unit="m"), radii=radii_m,
                              first_id=checks.integer("first_id", first_id, 1, 10**9))
    _set_shell(mesh, shell)
    return DiscPart(mesh, _inner(mesh), _edge(inner_edge))


def _set_shell(mesh, shell):
    """Mark the disc's shell block with its plate theory (default thin: unmarked, as before)."""
    if checks.choice("shell", shell, list(SHELLS)) == "mindlin":
        mesh.blocks[0].options["plate"] = "mindlin"


def _scan_inp(path):
    """Problems meshio passes over in an Abaqus ``.inp``: (message or None).

    Reads the ``*NODE`` and ``*NSET`` blocks line by line: a node line that is
    not ``id, x, y[, z]`` (a truncated file), a node id given twice, and a node
    set naming ids that are not nodes, each with its line number.
    """
    nodes, where, sets = {}, {}, []
    block = None
    with open(path, errors="replace") as f:
        for lineno, raw in enumerate(f, 1):
            line = raw.strip()
            if not line or line.startswith("**"):
                continue
            if line.startswith("*"):
                words = [w.strip() for w in line[1:].split(",")]
                key = words[0].upper()
                opts = {w.split("=")[0].strip().upper(): w.partition("=")[2].strip() for w in words[1:]}
                block = None
                if key == "NODE":
                    block = ("node", None)
                elif key == "NSET":
                    block = ("nset", opts.get("NSET", "?"), "GENERATE" in opts)
                continue
            if block is None:
                continue
            tok = [t.strip() for t in line.split(",") if t.strip()]
            if block[0] == "node":
                try:
                    nid, xyz = int(tok[0]), [float(t) for t in tok[1:]]
                except (ValueError, IndexError):
                    return f"line {lineno}: node line {line[:60]!r} is not 'id, x, y, z'"
                if len(xyz) not in (2, 3):
                    return (f"line {lineno}: node {nid} has {len(xyz)} coordinates "
                            "(truncated file?)")
                if nid in nodes:
                    return (f"line {lineno}: node id {nid} given twice (first at line "
                            f"{where[nid]}): duplicated node ids")
                nodes[nid], where[nid] = xyz, lineno
            else:
                try:
                    ids = [int(t) for t in tok]
                except ValueError:
                    continue                                  # a set of sets: meshio's business
                if block[2] and len(ids) >= 2:
                    ids = list(range(ids[0], ids[1] + 1, ids[2] if len(ids) > 2 else 1))
                sets.append((block[1], lineno, ids))
    for name, lineno, ids in sets:
        bad = [i for i in ids if i not in nodes]
        if bad:
            return (f"line {lineno}: node set {name!r} names {len(bad)} ids that are no nodes "
                    f"(e.g. {bad[:3]})")
    return None


def mesh_path(path) -> str:
    """``path`` as a string, or ``TypeError`` if it is not a file path."""
    if not isinstance(path, (str, os.PathLike)):
        raise TypeError(f"path must be a file path (str or path-like), got {type(path).__name__}")
    return os.fspath(path)


def read_mesh_file(path):
    """Meshio's reading of ``path``, every failure a ``ValueError`` naming the file (and line).

    meshio ends the process (``sys.exit``) when no reader succeeds (e.g. a
    truncated file); that is caught here together with its printed reason.
    """
    path = mesh_path(path)
    if not os.path.isfile(path):
        raise ValueError(f"mesh file {path!r} does not exist")
    problem = _scan_inp(path) if path.lower().endswith(".inp") else None
    if problem:
        raise ValueError(f"mesh file {path!r}: {problem}")
    out = io.StringIO()
    try:
        with contextlib.redirect_stdout(out):
            return meshio().read(path)
    except SystemExit:
        said = " ".join(out.getvalue().split())
        raise ValueError(f"mesh file {path!r}: meshio cannot read it"
                         f"{' (' + said + ')' if said else ''}; truncated or not a mesh file?") from None
    except Exception as exc:                      # meshio raises many kinds; name the file
        said = " ".join(str(exc).split())
        raise ValueError(f"mesh file {path!r}: meshio cannot read it ({type(exc).__name__}: "
                         f"{said}); truncated or not a mesh file?") from None


def _degenerate_quads(path, X):
    """Refuse quads of zero or negative area in the xy plane (named by position in the file)."""
    d1, d2 = X[:, 2] - X[:, 0], X[:, 3] - X[:, 1]
    area = 0.5 * (d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0])
    size = np.ptp(X.reshape(-1, 3), axis=0).max()
    bad = np.flatnonzero(np.abs(area) <= 1e-12 * size ** 2)
    if bad.size:
        raise ValueError(f"mesh file {path!r}: quad cell {int(bad[0])} (0-based, in file order) has "
                         f"zero area: degenerate element ({bad.size} in all)")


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
    E, nu, rho = _material("", E_pa, nu, rho, ext)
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
    _degenerate_quads(path, pts[conn])
    ids = first + np.arange(len(pts))
    mesh = Mesh(ids, pts)
    mesh.add_block("shell4", ids[conn], name="disc", E=E, nu=nu, rho=rho, thickness=t)
    _set_shell(mesh, shell)
    return DiscPart(mesh, _inner(mesh), edge)


#: 2 x 2 x 2 Gauss points and the centre, where a brick's Jacobian must keep its sign.
_JAC_POINTS = np.vstack([np.array(np.meshgrid(*[[-1.0, 1.0]] * 3)).reshape(3, -1).T / np.sqrt(3),
                         np.zeros((1, 3))])


def checked_brick_nodes(path, m, conn, first, what):
    """``(ids, points, used)`` of a brick mesh read by meshio, after the file's node checks.

    ``conn``: the stacked brick connectivity (0-based rows of ``m.points``);
    ``first``: the id of the first node; ``what``: the part named in errors
    (e.g. ``"a pad"``).  Refuses 2-D coordinates, coincident (unmerged) nodes
    and degenerate bricks (:func:`refuse_coincident_nodes`,
    :func:`refuse_degenerate_bricks`).
    """
    pts = np.asarray(m.points, float)
    if pts.shape[1] != 3:
        raise ValueError(f"mesh file {path!r}: {what} needs 3-D node coordinates")
    used = np.unique(conn)
    refuse_coincident_nodes(path, pts, used)
    refuse_degenerate_bricks(path, pts[conn])
    return first + np.arange(len(pts)), pts, used


def refuse_degenerate_bricks(path, X):
    """Refuse bricks whose Jacobian vanishes or changes sign (named by position in the file)."""
    try:
        hex8_jacobian(X, _JAC_POINTS)
        return
    except ValueError:
        pass
    bad = []
    for k in range(len(X)):
        try:
            hex8_jacobian(X[k:k + 1], _JAC_POINTS)
        except ValueError:
            bad.append(k)
    raise ValueError(f"mesh file {path!r}: brick cell {bad[0]} (0-based, in file order; "
                     f"{len(bad)} in all) is degenerate: its Jacobian vanishes or changes sign "
                     "(zero volume, self-intersecting or wrongly collapsed)")


def refuse_coincident_nodes(path, pts, used):
    """Refuse two used nodes at one point (an unmerged, duplicated node: the mesh falls apart)."""
    P = pts[used]
    scale = max(np.ptp(P, axis=0).max(), 1e-30)
    key = np.round(P / (1e-9 * scale)).astype(np.int64)
    _, first, count = np.unique(key, axis=0, return_index=True, return_counts=True)
    if np.any(count > 1):
        k = first[np.flatnonzero(count > 1)[0]]
        twins = np.flatnonzero(np.all(key == key[k], axis=1))
        raise ValueError(f"mesh file {path!r}: nodes {[int(used[j]) + 1 for j in twins]} (1-based, "
                         f"in file order) coincide at {np.round(P[k], 9).tolist()} m: duplicated "
                         "nodes; merge them")


def node_set(m, name, path, required=True):
    """Positions (0-based, file order) of node set ``name`` of a meshio mesh read from ``path``."""
    if name is None:
        return np.zeros(0, np.int64)
    if name not in m.point_sets:
        if not required:
            return np.zeros(0, np.int64)
        raise ValueError(f"mesh file {path!r} has no node set {name!r} "
                         f"(node sets: {sorted(m.point_sets)})")
    return np.unique(np.asarray(m.point_sets[name], np.int64))


def pad_from_mesh_file(path, side, *, friction_face="FRICTION_FACE", supports="SUPPORTS",
                       abutments="ABUTMENTS", material=None, materials=None,
                       first_id=1, allow_extreme=False) -> PadPart:
    """A pad from a hexahedral mesh file with named node sets.

    Parameters
    ----------
    path : str or path-like
        A file meshio reads (``.inp``, ``.vtu`` ...).
    side : {'inboard', 'outboard'} or None
        Which face of the disc it rubs: a label checked against the geometry
        when the brake is built (inboard: the -z face, outboard: +z); None:
        taken from the geometry.
    friction_face, supports, abutments : str or None
        Node-set names: friction-face nodes (paired with the disc), support nodes
        (UZ springs sharing K_s) and abutment nodes (UX, UY springs); None: none.
    material : (E_pa, nu, rho), optional
        One material for every brick.
    materials : dict, optional
        Element-set name -> (E_pa, nu, rho) (e.g. backplate and friction
        material); every brick must be in exactly one of the sets.
    first_id : int
        Id of the first node (nodes numbered in file order).
    allow_extreme : bool
        Accept implausible material values (unit-slip checks, :mod:`squeal.io.checks`).

    Raises
    ------
    TypeError, ValueError
        A parameter of the wrong type, out of range or implausible (named);
        missing, unreadable or truncated file (with the line where it can be
        told), duplicated node ids, coincident nodes, a node set naming ids that
        are no nodes or no brick's, missing node or element set (named with the
        file), cells other than hexahedra / wedges, a degenerate brick, or
        neither/both of ``material``/``materials``.

    Returns
    -------
    PadPart
        The brick mesh, the side label (None: from the geometry) and the
        friction-face, support and abutment node ids.

    Examples
    --------
    >>> import os, tempfile
    >>> from squeal.fe.mesh import box_brick_mesh
    >>> box = box_brick_mesh(0.04, 0.05, 0.015, 2, 2, 1, E=1e10, nu=0.3, rho=2500.0)
    >>> top = box.node_ids[box.coords[:, 2] > 0.01]
    >>> path = write_pad_inp(os.path.join(tempfile.mkdtemp(), "pad.inp"), box,
    ...                      {"FRICTION_FACE": top, "SUPPORTS": box.node_ids[:9]})
    >>> pad = pad_from_mesh_file(path, "inboard", abutments=None, material=(1e10, 0.3, 2500.0))
    >>> pad.friction_face.size, pad.supports.size, pad.mesh.blocks[0].n_el
    (9, 9, 4)
    """
    path = mesh_path(path)
    if side is not None:
        checks.choice("side", side, ("inboard", "outboard"))
    ext = checks.flag("allow_extreme", allow_extreme)
    if (material is None) == (materials is None):
        raise ValueError("give one of material=(E_pa, nu, rho) or materials={element set: (...)}")
    if material is not None:
        material = _material_tuple("material", material, ext)
    else:
        if not isinstance(materials, dict) or not materials:
            raise TypeError("materials must be a non-empty dict {element set name: (E_pa, nu, rho)}")
        materials = {k: _material_tuple(f"materials[{k!r}]", v, ext) for k, v in materials.items()}
    for nm, v in (("friction_face", friction_face), ("supports", supports),
                  ("abutments", abutments)):
        if v is not None and not isinstance(v, str):
            raise TypeError(f"{nm} must be a node-set name (str) or None, got {type(v).__name__}")
    if friction_face is None:
        raise ValueError("friction_face must name the node set of the friction face")
    first = checks.integer("first_id", first_id, 1, 10**9)
    m = read_mesh_file(path)
    if len(m.points) > _MAX_NODES:
        raise ValueError(f"mesh file {path!r}: {len(m.points)} nodes, more than {_MAX_NODES}")
    conn, where = [], []
    other = {c.type: 0 for c in m.cells if c.type not in ("hexahedron", "wedge", "vertex")}
    for c in m.cells:
        if c.type in other:
            other[c.type] += len(c.data)
    if other:
        raise ValueError(f"mesh file {path!r}: cells {other} are not pad bricks: a pad is "
                         "meshed with 8-node hexahedra (wedges allowed as collapsed bricks)")
    for bi, c in enumerate(m.cells):
        if c.type == "hexahedron":
            conn.append(c.data)
        elif c.type == "wedge":
            conn.append(c.data[:, [0, 1, 2, 2, 3, 4, 5, 5]])
        else:
            continue
        where.append((bi, len(c.data)))
    if not conn:
        raise ValueError(f"mesh file {path!r}: no hexahedron or wedge cells")
    conn = np.vstack(conn)
    ids, pts, used = checked_brick_nodes(path, m, conn, first, "a pad")
    mesh = Mesh(ids[used], pts[used])
    props = np.empty((len(conn), 3))
    if material is not None:
        props[:] = material
    else:
        got = np.zeros(len(conn), int)
        for name, mat in materials.items():
            if name not in m.cell_sets:
                raise ValueError(f"mesh file {path!r} has no element set {name!r} "
                                 f"(element sets: {sorted(m.cell_sets)})")
            off = 0
            for bi, n in where:
                sel = np.asarray(m.cell_sets[name][bi], np.int64)
                props[off + sel] = mat
                got[off + sel] += 1
                off += n
        if np.any(got != 1):
            raise ValueError(f"mesh file {path!r}: {int(np.sum(got != 1))} bricks are in no or "
                             f"several of the element sets {sorted(materials)}")
    mesh.add_block("hex8", ids[conn], name=f"pad_{side or 'pad'}", E=props[:, 0], nu=props[:, 1],
                   rho=props[:, 2])
    sets = []
    for nm, s_name in (("friction_face", friction_face), ("supports", supports),
                       ("abutments", abutments)):
        pos = node_set(m, s_name, path)
        loose = pos[~np.isin(pos, used)]
        if loose.size:
            raise ValueError(f"mesh file {path!r}: node set {s_name!r} ({nm}) names "
                             f"{loose.size} nodes that no brick uses (e.g. node "
                             f"{int(loose[0]) + 1} in file order)")
        sets.append(ids[pos])
    if sets[0].size == 0:
        raise ValueError(f"mesh file {path!r}: the friction-face node set is empty")
    return PadPart(mesh, side, *sets, source=os.fspath(path))


def write_pad_inp(path, mesh, node_sets, element_sets=None):
    """Write a pad mesh as Abaqus ``.inp`` (:func:`squeal.io.export.inp_text`) with named sets.

    ``node_sets``: name -> node ids; ``element_sets``: name -> element ids.
    Returns ``path``.
    """
    lines = [inp_text(mesh, n_modes=1).rstrip("\n").split("*STEP")[0].rstrip("\n")]
    for kind, sets in (("NSET", node_sets), ("ELSET", element_sets or {})):
        for name, ids in sets.items():
            ids = [str(int(i)) for i in np.asarray(ids).ravel()]
            lines.append(f"*{kind}, {kind}={name}")
            lines += [", ".join(ids[k:k + 16]) for k in range(0, len(ids), 16)]
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    return path


def transformed(part, matrix=None, shift_m=(0.0, 0.0, 0.0)):
    r"""A copy of a disc or pad part with its nodes moved: :math:`x' = A x + b`.

    ``matrix`` A (3x3, default identity) may be a rotation or a reflection
    (det = -1; the bricks are integrated with :math:`|\det J|`, so the
    reflected element has the matrices of the re-ordered one), ``shift_m`` b
    (m).  Ids, sets and properties are kept.  Used to place a pad file on the
    disc surface and in the rotation and mirror tests of the coupled model.

    Examples
    --------
    >>> d = disc_from_geometry(0.068, 0.12, 0.0102, n_radial=2, n_segments=16,
    ...                        E_pa=120e9, nu=0.3, rho=7520.0)
    >>> float(transformed(d, shift_m=(0, 0, 0.01)).mesh.coords[:, 2].max())
    0.01
    """
    A = np.eye(3) if matrix is None else np.asarray(matrix, float)
    b = np.asarray(shift_m, float)
    if A.shape != (3, 3) or not np.allclose(A @ A.T, np.eye(3), atol=1e-12):
        raise ValueError("matrix must be an orthogonal 3x3 matrix (rotation or reflection)")
    if b.shape != (3,) or not np.all(np.isfinite(b)):
        raise ValueError(f"shift_m must be a finite 3-vector (m), got {shift_m!r}")
    old = part.mesh
    mesh = Mesh(old.node_ids, old.coords @ A.T + b)
    for blk in old.blocks:
        mesh.add_block(blk.kind, blk.conn, ids=blk.ids, name=blk.name, **blk.options, **blk.props)
    return replace(part, mesh=mesh)
