"""Components of your own brake: a disc from geometry or a shell mesh file, pads from hex mesh files.

Units SI (m, Pa, kg/m^3).  The disc axis is the global z axis, the disc's
mid-plane a plane z = const; its nodes get cylindrical nodal axes (UX radial,
UY tangential) as in the thesis (NROTAT, Appendix II).  A pad file gives the
pad already placed: its friction face lies on the disc surface it rubs
(mid-plane +/- half the shell thickness); the coupled model pairs each
friction-face node with the disc point beneath it (the thesis's model couples
the pad face to the disc mid-plane nodes, §7.2; a shell's surface moves
axially with its mid-plane).  Which side a pad is on (inboard: -z,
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

import os
from dataclasses import dataclass, replace

import meshio
import numpy as np

from squeal.fe.mesh import Mesh, annulus_shell_mesh
from squeal.io.export import inp_text

__all__ = ["INNER_EDGES", "DiscPart", "PadPart", "disc_from_geometry", "disc_from_mesh_file",
           "pad_from_mesh_file", "write_pad_inp", "transformed"]

#: Inner-edge conditions of the disc: DOFs fixed at the inner periphery (nodal axes).
INNER_EDGES = {"clamped": ("uz", "rx", "ry"), "pinned": ("uz",), "free": ()}
_MAX_NODES = 200_000


@dataclass
class DiscPart:
    """A disc: shell mesh (one ``shell4`` block), inner-periphery nodes and their condition."""

    mesh: Mesh
    inner_nodes: np.ndarray
    inner_edge: str = "clamped"


@dataclass
class PadPart:
    """A pad: brick mesh, side label (None: from the geometry) and named node sets (ids of ``mesh``)."""

    mesh: Mesh
    side: str
    friction_face: np.ndarray
    supports: np.ndarray
    abutments: np.ndarray
    source: str = ""


def _pos(name, v):
    v = float(v)
    if not (np.isfinite(v) and v > 0):
        raise ValueError(f"{name} must be finite and > 0, got {v!r}")
    return v


def _count(name, v, lo, hi):
    if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or not lo <= v <= hi:
        raise ValueError(f"{name} must be an integer in [{lo}, {hi}], got {v!r}")
    return int(v)


def _edge(inner_edge):
    if inner_edge not in INNER_EDGES:
        raise ValueError(f"inner_edge must be one of {sorted(INNER_EDGES)}, got {inner_edge!r}")
    return inner_edge


def _inner(mesh):
    r = np.hypot(mesh.coords[:, 0], mesh.coords[:, 1])
    return mesh.node_ids[np.isclose(r, r.min(), rtol=1e-9, atol=1e-12)]


def disc_from_geometry(inner_radius_m, outer_radius_m, thickness_m, *, inner_edge="clamped",
                       n_radial=5, n_segments=60, E_pa, nu, rho, z_m=0.0, radii_m=None,
                       first_id=1) -> DiscPart:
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

    Examples
    --------
    >>> d = disc_from_geometry(0.068, 0.12, 0.0102, n_radial=5, n_segments=60,
    ...                        E_pa=120e9, nu=0.3, rho=7520.0)
    >>> d.mesh.n_nodes, d.inner_nodes.size
    (360, 60)
    """
    a, b = _pos("inner_radius_m", inner_radius_m), _pos("outer_radius_m", outer_radius_m)
    if not a < b:
        raise ValueError(f"need inner_radius_m < outer_radius_m, got {a!r}, {b!r}")
    n_r = _count("n_radial", n_radial, 1, 40) if radii_m is None else len(radii_m) - 1
    n_t = _count("n_segments", n_segments, 8, 720)
    t = np.asarray(thickness_m, float)
    if not (np.all(np.isfinite(t)) and np.all(t > 0) and np.all(t < b - a)):
        raise ValueError(f"thickness_m must be > 0 and smaller than the radial width, got {thickness_m!r}")
    mesh = annulus_shell_mesh(a, b, n_r, n_t, E=_pos("E_pa", E_pa), nu=float(nu), rho=_pos("rho", rho),
                              thickness=t, z=float(z_m), radii=radii_m, first_id=first_id)
    return DiscPart(mesh, _inner(mesh), _edge(inner_edge))


def _read(path):
    path = os.fspath(path)
    if not os.path.isfile(path):
        raise ValueError(f"mesh file {path!r} does not exist")
    try:
        return meshio.read(path)
    except Exception as exc:                      # meshio raises many kinds; name the file
        raise ValueError(f"mesh file {path!r}: meshio cannot read it ({exc})") from None


def disc_from_mesh_file(path, thickness_m, *, E_pa, nu, rho, inner_edge="clamped",
                        first_id=1) -> DiscPart:
    """A disc from a shell mesh file (``quad`` cells, flat, normal along z): see :func:`disc_from_geometry`."""
    m = _read(path)
    quads = [c.data for c in m.cells if c.type == "quad"]
    if not quads:
        raise ValueError(f"mesh file {path!r}: no quad (4-node shell) cells")
    pts = np.asarray(m.points, float)
    if pts.shape[1] == 2:
        pts = np.column_stack([pts, np.zeros(len(pts))])
    if np.ptp(pts[:, 2]) > 1e-9 * np.ptp(pts[:, 0]):
        raise ValueError(f"mesh file {path!r}: the disc must be flat (z = const)")
    ids = first_id + np.arange(len(pts))
    mesh = Mesh(ids, pts)
    conn = ids[np.vstack(quads)]
    mesh.add_block("shell4", conn, name="disc", E=_pos("E_pa", E_pa), nu=float(nu),
                   rho=_pos("rho", rho), thickness=_pos("thickness_m", thickness_m))
    return DiscPart(mesh, _inner(mesh), _edge(inner_edge))


def _set(m, name, path, required=True):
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
                       first_id=1) -> PadPart:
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

    Raises
    ------
    ValueError
        Missing file, unreadable file, missing node or element set (named with
        the file), no brick cells, or neither/both of ``material``/``materials``.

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
    if side not in ("inboard", "outboard", None):
        raise ValueError(f"side must be 'inboard', 'outboard' or None (from the geometry), got {side!r}")
    if (material is None) == (materials is None):
        raise ValueError("give one of material=(E_pa, nu, rho) or materials={element set: (...)}")
    m = _read(path)
    if len(m.points) > _MAX_NODES:
        raise ValueError(f"mesh file {path!r}: {len(m.points)} nodes, more than {_MAX_NODES}")
    conn, where = [], []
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
    pts = np.asarray(m.points, float)
    used = np.unique(conn)
    ids = first_id + np.arange(len(pts))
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
    sets = [ids[_set(m, s, path)] for s in (friction_face, supports, abutments)]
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
