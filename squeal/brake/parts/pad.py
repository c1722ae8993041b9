"""A pad of your own brake: a brick mesh read from a file with its named node sets.

A pad file gives the pad already placed: its friction face lies on the disc
surface it rubs; cells ``hexahedron`` and ``wedge`` (a wedge I,J,K,M,N,O
becomes the degenerate brick I,J,K,K,M,N,O,O of :mod:`squeal.fe.mesh`); node
sets name the friction face, the supports and the abutments; element sets can
carry different materials (backplate, friction material).
"""

from __future__ import annotations

import os
from dataclasses import dataclass

import numpy as np

from squeal.brake.parts.material import material_tuple
from squeal.brake.parts.meshfile import checked_brick_nodes, mesh_path, node_set, read_mesh_file
from squeal.fe.mesh import Mesh
from squeal.io import checks

__all__ = ["MAX_NODES", "PadPart", "pad_from_mesh_file"]

#: The most nodes a pad file may have.
MAX_NODES = 200_000


@dataclass
class PadPart:
    """A pad: brick mesh, side label (None: from the geometry) and named node sets (ids of ``mesh``)."""

    mesh: Mesh
    side: str
    friction_face: np.ndarray
    supports: np.ndarray
    abutments: np.ndarray
    source: str = ""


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
    >>> from squeal.brake.parts.meshfile import write_pad_inp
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
        material = material_tuple("material", material, ext)
    else:
        if not isinstance(materials, dict) or not materials:
            raise TypeError("materials must be a non-empty dict {element set name: (E_pa, nu, rho)}")
        materials = {k: material_tuple(f"materials[{k!r}]", v, ext) for k, v in materials.items()}
    for nm, v in (("friction_face", friction_face), ("supports", supports),
                  ("abutments", abutments)):
        if v is not None and not isinstance(v, str):
            raise TypeError(f"{nm} must be a node-set name (str) or None, got {type(v).__name__}")
    if friction_face is None:
        raise ValueError("friction_face must name the node set of the friction face")
    first = checks.integer("first_id", first_id, 1, 10**9)
    m = read_mesh_file(path)
    if len(m.points) > MAX_NODES:
        raise ValueError(f"mesh file {path!r}: {len(m.points)} nodes, more than {MAX_NODES}")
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
