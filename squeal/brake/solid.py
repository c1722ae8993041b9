r"""Thick and solid discs: a disc of 8-node bricks from a hexahedral mesh file, and a generator.

A brake disc that is thick for its radial width, hatted or vented is meshed
as a solid.  :func:`disc_from_solid_mesh_file` reads one with meshio
(``hexahedron`` cells; Abaqus ``.inp``, VTU ...): the node set ``mount``
(bolt holes, the hat flange, the bore) is held fixed in all three
translations, every other node keeps its three translations -- in-plane and
out-of-plane motion both, in cylindrical nodal axes (UX radial, UY
tangential, UZ axial) as the shell disc.  The bricks are those of
:func:`squeal.fe.elements.brick.hex8_matrices`: by default with the
Taylor-Beresford-Wilson incompatible modes (``formulation='taylor'``, the
pads' element, CalculiX C3D8I), or the fully integrated trilinear brick
(``'plain'``, CalculiX C3D8: the same stiffness and mass on the same mesh).

Friction surfaces
    The pads rub the disc's outer faces normal to its axis.  The boundary faces
    of the mesh (faces of one brick only) whose outward normal is within 25 deg
    of :math:`\pm e_z` form the surfaces facing +z and -z; the disc point beneath
    a pad node is the point of the outermost such face containing the node's
    (x, y) (highest +z face, lowest -z face: in a vented disc the vanes' faces
    lie inside).  Its parent coordinates invert the face's bilinear map and its
    displacement is :math:`u = \sum_a N_a(\xi, \eta)\,u_a` of the face's four
    nodes, so the friction force reaches the disc's in-plane DOFs too
    (:func:`squeal.brake.interface.directional_operators`).  The mid-plane and
    half-thickness there, :math:`(z_+ + z_-)/2` and :math:`(z_+ - z_-)/2`, decide
    the side and the gap of each pad (:func:`squeal.brake.build.pad_on_disc`).

Mode labels
    The disc modes are labelled (nodal diameters, nodal circles, in-plane /
    out-of-plane, :func:`squeal.solve.modal.disc_mode_order`, as Ch 4) from the
    nodes of the +z friction surface.

:func:`solid_disc_mesh` generates a generic thick disc (optionally hatted) as
a revolved structured mesh; :func:`write_solid_disc_inp` writes it with its
node sets (meshio, Abaqus ``.inp``).
"""

from __future__ import annotations

import os
from dataclasses import dataclass

import numpy as np
import pandas as pd

from squeal.brake.interface import locate_in_quads
from squeal.brake.modal import disc_mode_labels
from squeal.brake.parts import (
    Beneath,
    DiscPart,
    checked_brick_nodes,
    mesh_path,
    node_set,
    read_mesh_file,
    refuse_coincident_nodes,
)
from squeal.fe.elements.hex20 import HEX20_EDGES, quad8_shape
from squeal.fe.mesh import Mesh
from squeal.io import checks
from squeal.io.deferred import meshio

__all__ = ["SolidDiscPart", "disc_from_solid_mesh_file", "solid_disc_mesh", "write_solid_disc_inp",
           "boundary_faces", "quadratic_bricks", "labelled_field_modes", "FORMULATIONS"]

#: Brick formulations of a solid disc (``formulation``) and their CalculiX element:
#: 8-node bricks with incompatible modes or plain, 20-node serendipity bricks (``hexahedron20``).
FORMULATIONS = {"taylor": "C3D8I", "plain": "C3D8", "quadratic": "C3D20"}

#: Faces of a VTK / ANSYS-ordered hexahedron (corners I..P = 0..7).
_HEX_FACES = np.array([[0, 3, 2, 1], [4, 5, 6, 7], [0, 1, 5, 4], [1, 2, 6, 5], [2, 3, 7, 6],
                       [3, 0, 4, 7]])
_COS_FACE = np.cos(np.radians(25.0))


def boundary_faces(conn, coords):
    """Boundary quads of a hexahedral mesh and their outward unit normals.

    Parameters
    ----------
    conn : ndarray (n, 8)
        Corner indices (positions in ``coords``) of each brick.
    coords : ndarray (p, 3)

    Returns
    -------
    faces : ndarray (f, 4)
        Corner indices of each face used by one brick only.
    normals : ndarray (f, 3)
        Outward unit normals (from the brick's centroid to the face's).

    Examples
    --------
    >>> from squeal.fe.mesh import box_brick_mesh
    >>> b = box_brick_mesh(1.0, 1.0, 1.0, 2, 2, 2, E=1.0, nu=0.3, rho=1.0)
    >>> f, n = boundary_faces(b.index_of(b.blocks[0].conn), b.coords)
    >>> len(f), int(np.sum(n[:, 2] > 0.99))
    (24, 4)
    """
    conn = np.asarray(conn, np.int64)
    X = np.asarray(coords, float)
    faces = conn[:, _HEX_FACES].reshape(-1, 4)
    key = np.sort(faces, axis=1)
    _, inv, count = np.unique(key, axis=0, return_inverse=True, return_counts=True)
    once = count[inv.ravel()] == 1
    faces = faces[once]
    owner = np.repeat(np.arange(len(conn)), 6)[once]
    P = X[faces]
    n = np.cross(P[:, 2] - P[:, 0], P[:, 3] - P[:, 1])
    n /= np.linalg.norm(n, axis=1)[:, None]
    out = P.mean(axis=1) - X[conn[owner]].mean(axis=1)
    n *= np.sign(np.einsum("fi,fi->f", n, out))[:, None]
    return faces, n


@dataclass
class SolidDiscPart(DiscPart):
    """A solid disc: brick mesh, mounting nodes (``inner_nodes``, held fixed) and friction surfaces.

    ``surfaces``: node ids (f, 4) of the faces facing -z and +z (outermost
    first); ``source``: the file.  ``inner_edge`` is ``'mounted'``.
    """

    surfaces: tuple = ()
    source: str = ""

    @property
    def shell(self) -> str:
        """``'solid'``: no shell theory (the friction faces are the bricks' own faces)."""
        return "solid"

    def fixed_dofs(self):
        """``[(mount node ids, ('ux', 'uy', 'uz'))]``: the mounting set held in all translations."""
        return [(self.inner_nodes, ("ux", "uy", "uz"))]

    def label_nodes(self) -> np.ndarray:
        """Nodes of the +z friction surface (the mode labels' nodes, module docstring)."""
        return np.unique(self.surfaces[1])

    def beneath(self, xy) -> Beneath:
        """The disc point beneath each point ``xy`` on both friction surfaces (module docstring).

        On the 8-node faces of 20-node bricks the point found in the corners'
        bilinear map is refined by Newton steps on the face's serendipity map
        and weighted with its 8 functions (:func:`squeal.fe.elements.hex20.quad8_shape`).
        """
        xy = np.asarray(xy, float)
        nodes, weights, level = [], [], []
        found = np.ones(len(xy), bool)
        for faces in self.surfaces:
            X = self.mesh.coords_of(faces)
            q, w = locate_in_quads(X[:, :4, :2], xy, missing="mark")
            ok = q >= 0
            qq = np.where(ok, q, 0)
            found &= ok
            if faces.shape[1] == 8:
                w = _serendipity_weights(X[qq][:, :, :2], xy, w)
            nodes.append(faces[qq])
            weights.append(w)
            level.append(np.einsum("ma,ma->m", w, X[qq][:, :, 2]))
        lo, hi = level
        return Beneath(found, 0.5 * (lo + hi), np.where(found, 0.5 * (hi - lo), 0.0),
                       np.stack(nodes), np.stack(weights))


def _serendipity_weights(X, xy, w4):
    """8-node face weights (m, 8) at points xy (m, 2), faces X (m, 8, 2), from bilinear w4 (m, 4)."""
    xi = w4 @ np.array([-1.0, 1.0, 1.0, -1.0])
    eta = w4 @ np.array([-1.0, -1.0, 1.0, 1.0])
    for _ in range(20):
        N, dN = quad8_shape(xi, eta)
        r = np.einsum("ma,mai->mi", N, X) - xy
        J = np.einsum("mka,mai->mik", dN, X)                    # d x_i / d xi_k
        step = np.linalg.solve(J, r[:, :, None])[:, :, 0]
        xi, eta = xi - step[:, 0], eta - step[:, 1]
        if np.abs(step).max(initial=0.0) < 1e-13:
            break
    N, _ = quad8_shape(np.clip(xi, -1, 1), np.clip(eta, -1, 1))
    return N


def _face_midsides(conn20, faces):
    """Mid-side node positions (f, 4) of corner faces (f, 4) of 20-node bricks conn20 (n, 20)."""
    c = conn20[:, HEX20_EDGES]                                 # (n, 12, 2)
    key = np.sort(c, axis=2).reshape(-1, 2)
    lookup = dict(zip(map(tuple, key.tolist()), conn20[:, 8:].ravel().tolist()))
    ends = np.stack([faces, np.roll(faces, -1, axis=1)], axis=2)
    return np.array([[lookup[tuple(sorted(e))] for e in row] for row in ends.tolist()], np.int64)


def _surfaces(mesh):
    blk = mesh.blocks[0]
    pos = mesh.index_of(blk.conn)
    faces, n = boundary_faces(pos[:, :8], mesh.coords)
    zc = mesh.coords[faces][:, :, 2].mean(axis=1)
    out = []
    for sign in (-1.0, 1.0):
        sel = np.flatnonzero(sign * n[:, 2] >= _COS_FACE)
        sel = sel[np.argsort(-sign * zc[sel], kind="stable")]      # outermost first
        f = faces[sel]
        if blk.kind == "hex20":
            f = np.hstack([f, _face_midsides(pos, f)])
        out.append(mesh.node_ids[f])
    return tuple(out)


def disc_from_solid_mesh_file(path, *, mount="MOUNT", E_pa, nu, rho, formulation=None,
                              first_id=1, allow_extreme=False) -> SolidDiscPart:
    """A solid disc from a hexahedral mesh file with a mounting node set (module docstring).

    Parameters
    ----------
    path : str or path-like
        A file meshio reads with ``hexahedron`` cells (8-node bricks) or
        ``hexahedron20`` cells (20-node bricks, Abaqus C3D20 node order); the
        disc axis is the global z axis.
    mount : str
        Node set held fixed in UX, UY, UZ (bolt holes, hat flange, bore).
    E_pa, nu, rho : float
        Disc material (Pa, -, kg/m^3).
    formulation : {'taylor', 'plain', 'quadratic'}, optional
        Brick formulation: incompatible modes (C3D8I) or fully integrated
        trilinear (C3D8) for 8-node bricks; 'quadratic' (C3D20, 27-point
        Gauss, :mod:`squeal.fe.elements.hex20`) for 20-node bricks.  Default:
        'taylor', or 'quadratic' for a file of 20-node bricks.
    first_id : int
        Id of the first node (nodes numbered in file order).
    allow_extreme : bool
        Accept implausible material values (:mod:`squeal.io.checks`).

    Returns
    -------
    SolidDiscPart

    Raises
    ------
    TypeError, ValueError
        A parameter of the wrong type, out of range or implausible (named); a
        missing, unreadable or truncated file, cells other than hexahedra, a
        degenerate brick, coincident nodes, a missing or empty mounting set, or
        a disc without surfaces facing +z and -z (the file named).

    Examples
    --------
    >>> import tempfile, os
    >>> path = write_solid_disc_inp(os.path.join(tempfile.mkdtemp(), "disc.inp"),
    ...                             *solid_disc_mesh(0.066, 0.13, 0.011, 3, 24, 2))
    >>> d = disc_from_solid_mesh_file(path, E_pa=110e9, nu=0.28, rho=7200.0)
    >>> d.mesh.n_nodes, d.inner_nodes.size, len(d.surfaces[1])
    (288, 72, 72)
    """
    path = mesh_path(path)
    ext = checks.flag("allow_extreme", allow_extreme)
    E = checks.quantity("modulus", "E_pa", E_pa, allow_extreme=ext)
    nu = checks.quantity("poisson", "nu", nu, allow_extreme=ext)
    rho = checks.quantity("density", "rho", rho, allow_extreme=ext)
    if formulation is not None:
        formulation = checks.choice("formulation", formulation, sorted(FORMULATIONS))
    if not isinstance(mount, str):
        raise TypeError(f"mount must be a node-set name (str), got {type(mount).__name__}")
    first = checks.integer("first_id", first_id, 1, 10**9)
    m = read_mesh_file(path)
    other = {c.type: len(c.data) for c in m.cells
             if c.type not in ("hexahedron", "hexahedron20", "vertex")}
    if other:
        raise ValueError(f"mesh file {path!r}: cells {other} are not 8- or 20-node bricks: a solid "
                         "disc is meshed with hexahedra")
    kinds = sorted({c.type for c in m.cells if c.type != "vertex"})
    if not kinds:
        raise ValueError(f"mesh file {path!r}: no hexahedron cells")
    if len(kinds) > 1:
        raise ValueError(f"mesh file {path!r}: mixes 8- and 20-node bricks; use one kind")
    quadratic = kinds[0] == "hexahedron20"
    if formulation is None:
        formulation = "quadratic" if quadratic else "taylor"
    if quadratic != (formulation == "quadratic"):
        raise ValueError(f"formulation={formulation!r} does not fit the {kinds[0]} cells of mesh "
                         f"file {path!r} ('quadratic' is for 20-node bricks only)")
    conn = np.vstack([c.data for c in m.cells if c.type == kinds[0]])
    ids, pts, _ = checked_brick_nodes(path, m, conn[:, :8], first, "a solid disc")
    used = np.unique(conn)
    if quadratic:
        refuse_coincident_nodes(path, pts, used)
    mesh = Mesh(ids[used], pts[used])
    if quadratic:
        mesh.add_block("hex20", ids[conn], name="disc", E=E, nu=nu, rho=rho)
    else:
        mesh.add_block("hex8", ids[conn], name="disc", E=E, nu=nu, rho=rho, brick=formulation)
    pos = node_set(m, mount, path)
    if pos.size == 0:
        raise ValueError(f"mesh file {path!r}: the mounting node set {mount!r} is empty")
    loose = pos[~np.isin(pos, used)]
    if loose.size:
        raise ValueError(f"mesh file {path!r}: node set {mount!r} (mount) names {loose.size} "
                         f"nodes that no brick uses (e.g. node {int(loose[0]) + 1} in file order)")
    if np.any(np.hypot(pts[used, 0], pts[used, 1]) < 1e-9 * np.ptp(pts[used], axis=0).max()):
        raise ValueError(f"mesh file {path!r}: nodes on the disc axis: a disc needs a bore "
                         "(cylindrical nodal axes)")
    surfaces = _surfaces(mesh)
    for s, faces in zip("-+", surfaces):
        if len(faces) == 0:
            raise ValueError(f"mesh file {path!r}: no boundary face faces {s}z: not a disc "
                             "with its axis along z")
    return SolidDiscPart(mesh, ids[pos], "mounted", surfaces, os.fspath(path))


def labelled_field_modes(freq_hz, node_ids, coords, displacements, disc):
    """Frequencies of another code's disc modes with the Ch 4 labels of their shapes.

    Parameters
    ----------
    freq_hz : array_like (m,)
    node_ids : array_like (p,)
    coords : array_like (p, 3)
        Nodes of ``displacements`` (e.g. :class:`squeal.io.export.CalculixResult`).
    displacements : array_like (m, p, 3)
        Global translations of each mode.
    disc : DiscPart
        The disc as meshed in the other code: where the other code kept its
        nodes (solids) they are labelled on ``disc.label_nodes()``; where it
        made new ones (CalculiX expands a shell into a brick layer) on its
        nodes above their median height (the +z layer).

    Returns
    -------
    pandas.DataFrame
        ``mode, f_hz, nodal_diameters, nodal_circles, plane, dominance``.

    Examples
    --------
    >>> import tempfile, os
    >>> from squeal.brake.modal import part_modes
    >>> path = write_solid_disc_inp(os.path.join(tempfile.mkdtemp(), "disc.inp"),
    ...                             *solid_disc_mesh(0.066, 0.13, 0.011, 2, 24, 1))
    >>> d = disc_from_solid_mesh_file(path, E_pa=110e9, nu=0.28, rho=7200.0)
    >>> m = part_modes(d, 1.0, 3000.0)                 # stands in for another code's shapes
    >>> u = np.transpose(np.nan_to_num(m.nodal_field()), (2, 0, 1))
    >>> t = labelled_field_modes(m.freq_hz, d.mesh.node_ids, d.mesh.coords, u, d)
    >>> t["nodal_diameters"].tolist() == m.table["nodal_diameters"].tolist()
    True
    """
    f = np.asarray(freq_hz, float)
    ids = np.asarray(node_ids, np.int64)
    X = np.asarray(coords, float)
    U = np.asarray(displacements, float)
    if U.shape != (f.size, ids.size, 3) or X.shape != (ids.size, 3):
        raise ValueError(f"displacements, coords: shapes must be ({f.size}, {ids.size}, 3) and "
                         f"({ids.size}, 3), got {U.shape}, {X.shape}")
    lab = disc.label_nodes()
    if not np.all(np.isin(lab, ids)):
        lab = ids[X[:, 2] >= np.median(X[:, 2])]
    mesh = Mesh(ids, X)
    return pd.DataFrame({"mode": np.arange(1, f.size + 1), "f_hz": f,
                         **disc_mode_labels(np.transpose(U, (1, 2, 0)), mesh, lab)})


def solid_disc_mesh(inner_radius_m, outer_radius_m, thickness_m, n_radial, n_segments, n_thick,
                    *, hat_height_m=0.0, hat_wall_m=None, hat_radius_m=None, n_hat=2, z_m=0.0,
                    quadratic=False):
    """A generic thick disc of 8-node bricks, optionally hatted: points, bricks, node sets.

    The friction ring spans ``inner_radius_m`` to ``outer_radius_m`` and
    ``z_m -/+ thickness_m / 2`` (``n_radial`` x ``n_thick`` bricks in the
    r-z section, ``n_segments`` around).  With ``hat_height_m > 0`` a hat rises
    from the ring's -z face at its inner edge: a cylindrical wall
    ``hat_wall_m`` thick (default the ring thickness / 2), ``hat_height_m``
    high, closed by a flange (the wall's thickness) reaching in to
    ``hat_radius_m`` (default half the inner radius); the mounting set is then
    the flange's inner edge, otherwise the ring's bore.  With ``quadratic``
    the bricks get mid-side nodes (:func:`quadratic_bricks`: 20-node bricks,
    circumferential edges on the circle).

    Returns
    -------
    points : ndarray (p, 3)
    hexes : ndarray (n, 8) or (n, 20)
        Point indices (VTK order: -z face counter-clockwise seen from +z, then
        +z face; then the 12 mid-side nodes, Abaqus C3D20 order).
    node_sets : dict
        ``MOUNT`` (the mounting nodes), ``FRICTION_TOP`` / ``FRICTION_BOTTOM``
        (the ring's friction faces), point indices.

    Examples
    --------
    >>> p, h, s = solid_disc_mesh(0.066, 0.13, 0.011, 3, 24, 2, hat_height_m=0.03)
    >>> h.shape[1], sorted(s)
    (8, ['FRICTION_BOTTOM', 'FRICTION_TOP', 'MOUNT'])
    """
    a = checks.quantity("radius", "inner_radius_m", inner_radius_m)
    b = checks.quantity("radius", "outer_radius_m", outer_radius_m)
    t = checks.quantity("thickness", "thickness_m", thickness_m)
    if not a < b:
        raise ValueError(f"need inner_radius_m < outer_radius_m, got {a!r}, {b!r}")
    n_r = checks.integer("n_radial", n_radial, 1, 60)
    n_t = checks.integer("n_segments", n_segments, 8, 720)
    n_z = checks.integer("n_thick", n_thick, 1, 20)
    h = checks.real("hat_height_m", hat_height_m, 0.0, 0.3, unit="m")
    z0 = checks.real("z_m", z_m, unit="m")
    r_nodes = list(np.linspace(a, b, n_r + 1))
    z_nodes = list(z0 + np.linspace(-t / 2, t / 2, n_z + 1))
    hat = h > 0
    if hat:
        w = checks.real("hat_wall_m", t / 2 if hat_wall_m is None else hat_wall_m, 0.0, b - a,
                        unit="m", lo_open=True)
        c = checks.real("hat_radius_m", a / 2 if hat_radius_m is None else hat_radius_m, 0.0,
                        a, unit="m", lo_open=True, hi_open=True)
        nh = checks.integer("n_hat", n_hat, 1, 20)
        wall_in = a - w
        if not w < h:
            raise ValueError(f"hat_height_m = {h:g} m must exceed the hat wall {w:g} m")
        if not c < wall_in:
            raise ValueError(f"hat_radius_m = {c:g} m must be inside the hat wall (< {wall_in:g} m)")
        n_fl = max(1, int(round((wall_in - c) / (b - a) * n_r)))
        r_nodes = list(np.linspace(c, wall_in, n_fl + 1)) + r_nodes
        z_bot = z0 - t / 2
        z_nodes = list(np.linspace(z_bot - h, z_bot - h + w, 2))[:1] + \
            list(np.linspace(z_bot - h + w, z_bot, nh + 1)) + z_nodes[1:]
        z_nodes = sorted(set(np.round(z_nodes, 15)))
    r_nodes, z_nodes = np.array(r_nodes), np.array(z_nodes)
    rc, zc = 0.5 * (r_nodes[1:] + r_nodes[:-1]), 0.5 * (z_nodes[1:] + z_nodes[:-1])
    R, Z = np.meshgrid(rc, zc, indexing="ij")
    solid = (R > a) & (np.abs(Z - z0) < t / 2)                         # the friction ring
    if hat:
        z_bot = z0 - t / 2
        solid |= (R > a - w) & (R < a) & (Z < z_bot + 1e-15) & (Z > z_bot - h)      # wall
        solid |= (R < a) & (Z < z_bot - h + w) & (Z > z_bot - h)                      # flange
        solid |= (R > a - w) & (R < a) & (np.abs(Z - z0) < t / 2)                    # joint
    nr, nz = len(r_nodes), len(z_nodes)
    used = np.zeros((nr, nz), bool)
    ci, cj = np.nonzero(solid)
    for di in (0, 1):
        for dj in (0, 1):
            used[ci + di, cj + dj] = True
    num = -np.ones((nr, nz), np.int64)
    num[used] = np.arange(used.sum())
    n2 = int(used.sum())
    th = np.linspace(0.0, 2 * np.pi, n_t, endpoint=False)
    ri, zi = np.nonzero(used)
    pts = np.column_stack([np.outer(np.cos(th), r_nodes[ri]).ravel(),
                           np.outer(np.sin(th), r_nodes[ri]).ravel(),
                           np.tile(z_nodes[zi], n_t)])
    k = np.arange(n_t)[:, None]
    k1 = (k + 1) % n_t

    def node(i, j, kk):
        return kk * n2 + num[i, j]

    hexes = np.stack([node(ci, cj, k), node(ci + 1, cj, k), node(ci + 1, cj, k1), node(ci, cj, k1),
                      node(ci, cj + 1, k), node(ci + 1, cj + 1, k), node(ci + 1, cj + 1, k1),
                      node(ci, cj + 1, k1)], axis=-1).reshape(-1, 8)
    if checks.flag("quadratic", quadratic):
        pts, hexes = quadratic_bricks(pts, hexes)
    pr, pz = np.hypot(pts[:, 0], pts[:, 1]), pts[:, 2]
    tol = 1e-9 * b
    mount = np.flatnonzero(np.abs(pr - r_nodes[0]) < tol)
    ring = pr >= a - tol
    sets = {"MOUNT": mount,
            "FRICTION_TOP": np.flatnonzero(ring & (np.abs(pz - (z0 + t / 2)) < tol)),
            "FRICTION_BOTTOM": np.flatnonzero(ring & (np.abs(pz - (z0 - t / 2)) < tol))}
    return pts, hexes, sets


def quadratic_bricks(points, hexes):
    """20-node bricks from 8-node bricks of a revolved mesh: one mid-side node per edge.

    The mid-side node of an edge lies at the mean radius, mean angle and mean
    height of its ends (cylindrical coordinates about z), so edges around the
    disc follow the circle and radial and axial edges stay straight.

    Parameters
    ----------
    points : ndarray (p, 3)
    hexes : ndarray (n, 8)
        Corner indices (VTK order).

    Returns
    -------
    points : ndarray (p + e, 3)
        The corners, then the e mid-side nodes.
    hex20 : ndarray (n, 20)
        Corners, then the mid-sides of edges 1-2, 2-3, 3-4, 4-1, 5-6, ..., 4-8.

    Examples
    --------
    >>> p, h, _ = solid_disc_mesh(0.066, 0.13, 0.011, 2, 12, 1)
    >>> q, h20 = quadratic_bricks(p, h)
    >>> h20.shape, len(q) - len(p)
    ((24, 20), 156)
    """
    P = np.asarray(points, float)
    H = np.asarray(hexes, np.int64)
    if H.ndim != 2 or H.shape[1] != 8:
        raise ValueError(f"hexes: shape must be (n, 8), got {H.shape}")
    ends = np.sort(H[:, HEX20_EDGES], axis=2).reshape(-1, 2)
    uniq, inv = np.unique(ends, axis=0, return_inverse=True)
    a, b = P[uniq[:, 0]], P[uniq[:, 1]]
    r = 0.5 * (np.hypot(a[:, 0], a[:, 1]) + np.hypot(b[:, 0], b[:, 1]))
    th = np.angle(np.exp(1j * np.arctan2(a[:, 1], a[:, 0])) + np.exp(1j * np.arctan2(b[:, 1], b[:, 0])))
    mid = np.column_stack([r * np.cos(th), r * np.sin(th), 0.5 * (a[:, 2] + b[:, 2])])
    return np.vstack([P, mid]), np.hstack([H, len(P) + inv.reshape(len(H), 12)])


def write_solid_disc_inp(path, points, hexes, node_sets):
    """Write a solid disc mesh (:func:`solid_disc_mesh`) as Abaqus ``.inp`` with meshio; returns ``path``.

    Node sets become ``*NSET`` blocks (meshio's writer); ids are 1-based in point order.
    20-node bricks are written as meshio's ``hexahedron20`` (its Abaqus writer
    names them C3D20RH; only the node list matters when the file is read back).
    """
    hexes = np.asarray(hexes)
    kind = "hexahedron20" if hexes.shape[1] == 20 else "hexahedron"
    mio = meshio()
    mio.write(os.fspath(path), mio.Mesh(np.asarray(points, float), [(kind, hexes)],
                                        point_sets={k: np.asarray(v) for k, v in node_sets.items()}),
              file_format="abaqus")
    return path
