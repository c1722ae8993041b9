"""Mesh files of a part: reading them with meshio, the checks meshio does not make, writing a pad.

Every failure is a ``ValueError`` naming the file (and the line, where it can
be told): an unreadable or truncated file, duplicated node ids, node sets
naming ids that are no nodes, coincident (unmerged) nodes, degenerate quads
and bricks.
"""

from __future__ import annotations

import contextlib
import io
import os

import numpy as np

from squeal.fe.elements.brick import hex8_jacobian
from squeal.io.deferred import meshio
from squeal.io.export import inp_text

__all__ = ["mesh_path", "read_mesh_file", "refuse_degenerate_quads", "checked_brick_nodes",
           "refuse_degenerate_bricks", "refuse_coincident_nodes", "node_set", "write_pad_inp"]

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



def refuse_degenerate_quads(path, X):
    """Refuse quads of zero or negative area in the xy plane (named by position in the file)."""
    d1, d2 = X[:, 2] - X[:, 0], X[:, 3] - X[:, 1]
    area = 0.5 * (d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0])
    size = np.ptp(X.reshape(-1, 3), axis=0).max()
    bad = np.flatnonzero(np.abs(area) <= 1e-12 * size ** 2)
    if bad.size:
        raise ValueError(f"mesh file {path!r}: quad cell {int(bad[0])} (0-based, in file order) has "
                         f"zero area: degenerate element ({bad.size} in all)")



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

