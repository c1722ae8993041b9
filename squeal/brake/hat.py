r"""A hatted solid brake disc bolted at its flange, and pads to match: a parametric generator.

:func:`hat_disc_mesh` meshes, with 8-node bricks, the section of a solid hat disc revolved
about the z axis (all lengths in metres)::

      z
      ^          friction ring            r_in - wall .. r_in: the hat wall (cylinder)
      |   +-------------------------+     ring: r_in .. r_out, z = -t/2 .. +t/2
      |   |                         |     flange: r_flange .. r_in - wall, at the hat's
      |---+--+----------------------+             foot, z = z_f .. z_f + flange
      |   |  |
      |---+  |      hat wall, height ``hat_height_m`` below the ring's -z face
      |  flange
      +-----------------------------------> r

The section is a union of three rectangles on one tensor grid of (r, z) lines -- the ring,
the wall (from the flange's foot up to the ring's +z face, so it joins the ring over its
whole thickness) and the flange -- with one grid line at the bolt circle, so the cells share
their nodes.  Brick sizes follow one target edge length: ``n_thick`` bricks through the ring
(edge ``t / n_thick`` in z), about ``size_m`` in r and along the hat wall, and
``n_segments`` around (a multiple of ``n_bolts``, about ``size_m`` at the ring's mid
radius unless given).  The mounting node set ``MOUNT`` is the nodes on the bolt circle
through the flange's thickness within half a bolt diameter (``bolt_diameter_m``) of each of
the ``n_bolts`` bolt axes (at least the node on each axis): the disc is held there in all
three translations (:class:`squeal.brake.solid.SolidDiscPart`), as bolts clamp a real hat.

:func:`write_hat_brake` writes the disc (``disc.inp``) and two sector pads
(``pad_inboard.inp``, ``pad_outboard.inp``, :func:`squeal.brake.example.sector_pad_mesh`)
refined to the disc's brick size, into a directory; :func:`hat_brake_model` reads them back
through the own-brake path (:func:`squeal.brake.solid.disc_from_solid_mesh_file`,
:func:`squeal.brake.parts.pad_from_mesh_file`, :func:`squeal.brake.build.brake_model`).
The meshes are generated, never stored: write them into a temporary directory.
``benchmarks/bench_hat.py`` times this brake up to 250 000 DOF (and 10^6 on request).
"""

from __future__ import annotations

import os

import numpy as np

from squeal.brake.build import OwnBrakeModel, brake_model
from squeal.brake.example import sector_pad_mesh
from squeal.brake.parts import pad_from_mesh_file
from squeal.brake.solid import disc_from_solid_mesh_file, write_solid_disc_inp
from squeal.io import checks
from squeal.io.deferred import meshio

__all__ = ["hat_disc_mesh", "hat_disc_dofs", "write_hat_brake", "hat_brake_model", "HAT_DISC",
           "PAD_MATERIALS"]

#: The default hat disc (m): a 260 mm grey-iron disc, 11 mm friction ring, 35 mm hat.
HAT_DISC = dict(inner_radius_m=0.070, outer_radius_m=0.130, thickness_m=0.011,
                hat_height_m=0.035, wall_m=0.005, flange_m=0.006, flange_radius_m=0.030,
                bolt_circle_m=0.050, n_bolts=5, bolt_diameter_m=0.012)
#: Disc material: E (Pa), nu, rho (kg/m^3).
DISC_MATERIAL = (110e9, 0.28, 7200.0)
#: Pad element sets -> (E_pa, nu, rho): friction material on a steel backplate.
PAD_MATERIALS = {"FRICTION": (8e9, 0.25, 2500.0), "BACKPLATE": (210e9, 0.3, 7800.0)}


def _divisions(length, size):
    return max(1, int(round(length / size)))


def _section(g, size, n_thick):
    """(r nodes, z nodes, solid cell mask (nr-1, nz-1), index of the bolt-circle r line)."""
    a, b, t = g["inner_radius_m"], g["outer_radius_m"], g["thickness_m"]
    w, f, h = g["wall_m"], g["flange_m"], g["hat_height_m"]
    rc, rb = g["flange_radius_m"], g["bolt_circle_m"]
    wall_in = a - w
    zf = -t / 2 - h                      # foot of the hat: the flange's mounting face
    dz = t / n_thick
    r_parts = [np.linspace(rc, rb, _divisions(rb - rc, size) + 1),
               np.linspace(rb, wall_in, _divisions(wall_in - rb, size) + 1)[1:],
               np.linspace(wall_in, a, _divisions(w, min(size, dz * 1.5)) + 1)[1:],
               np.linspace(a, b, _divisions(b - a, size) + 1)[1:]]
    z_parts = [np.linspace(zf, zf + f, _divisions(f, min(size, dz * 1.5)) + 1),
               np.linspace(zf + f, -t / 2, _divisions(h - f, size) + 1)[1:],
               np.linspace(-t / 2, t / 2, n_thick + 1)[1:]]
    r, z = np.concatenate(r_parts), np.concatenate(z_parts)
    i_bolt = len(r_parts[0]) - 1
    R, Z = np.meshgrid(0.5 * (r[1:] + r[:-1]), 0.5 * (z[1:] + z[:-1]), indexing="ij")
    solid = ((R > a) & (np.abs(Z) < t / 2)) \
        | ((R > wall_in) & (R < a) & (Z > zf)) \
        | ((R < wall_in) & (Z < zf + f))
    return r, z, solid, i_bolt


def _check_geometry(geometry):
    g = dict(HAT_DISC)
    unknown = sorted(set(geometry) - set(g))
    if unknown:
        raise ValueError(f"hat disc: unknown geometry keys {unknown}; valid: {sorted(g)}")
    g.update(geometry)
    for k in ("inner_radius_m", "outer_radius_m", "flange_radius_m", "bolt_circle_m"):
        g[k] = checks.quantity("radius", k, g[k])
    for k in ("thickness_m", "wall_m", "flange_m", "bolt_diameter_m"):
        g[k] = checks.quantity("thickness", k, g[k])
    g["hat_height_m"] = checks.real("hat_height_m", g["hat_height_m"], 0.0, 0.3, unit="m",
                                    lo_open=True)
    g["n_bolts"] = checks.integer("n_bolts", g["n_bolts"], 1, 36)
    a, b = g["inner_radius_m"], g["outer_radius_m"]
    order = [("flange_radius_m", g["flange_radius_m"]), ("bolt_circle_m", g["bolt_circle_m"]),
             ("inner_radius_m - wall_m", a - g["wall_m"]), ("inner_radius_m", a),
             ("outer_radius_m", b)]
    for (n1, v1), (n2, v2) in zip(order, order[1:]):
        if not v1 < v2:
            raise ValueError(f"hat disc: need {n1} < {n2}, got {v1:g} m and {v2:g} m "
                             "(flange, bolt circle, hat wall, ring from the axis outwards)")
    if not g["flange_m"] < g["hat_height_m"]:
        raise ValueError(f"hat disc: hat_height_m = {g['hat_height_m']:g} m must exceed the "
                         f"flange thickness flange_m = {g['flange_m']:g} m")
    return g


def hat_disc_mesh(size_m=0.004, n_thick=3, *, n_segments=None, **geometry):
    """Points, bricks and node sets of a hatted solid disc bolted at its flange (module docstring).

    Parameters
    ----------
    size_m : float
        Target brick edge in r, along the hat and around (m), 0.5-50 mm.
    n_thick : int
        Bricks through the friction ring's thickness (1-40).
    n_segments : int, optional
        Bricks around (a multiple of ``n_bolts``, 8-4000); default: the multiple
        of ``n_bolts`` nearest to 2 pi (mid radius of the ring) / ``size_m``.
    **geometry
        Overrides of :data:`HAT_DISC` (radii, thicknesses, ``n_bolts``,
        ``bolt_diameter_m``; m).

    Returns
    -------
    points : ndarray (p, 3)
    hexes : ndarray (n, 8)
        Point indices, VTK order (-z face counter-clockwise seen from +z, then +z face).
    node_sets : dict
        ``MOUNT`` (bolt-circle nodes at the bolts), ``FRICTION_TOP`` /
        ``FRICTION_BOTTOM`` (the ring's faces), point indices.

    Raises
    ------
    TypeError, ValueError
        A parameter of the wrong type or out of range (named), radii out of
        order; MemoryError: the disc's estimated peak memory
        (:func:`squeal.io.checks.model_memory_guard`, ``'thin_solid'``) exceeds what is free.

    Examples
    --------
    >>> p, h, s = hat_disc_mesh(0.008, 2)
    >>> h.shape[1], sorted(s), len(s["MOUNT"]) % 5
    (8, ['FRICTION_BOTTOM', 'FRICTION_TOP', 'MOUNT'], 0)
    """
    g = _check_geometry(geometry)
    size = checks.real("size_m", size_m, 5e-4, 0.05, unit="m")
    n_z = checks.integer("n_thick", n_thick, 1, 40)
    nb = g["n_bolts"]
    a, b = g["inner_radius_m"], g["outer_radius_m"]
    if n_segments is None:
        n_t = max(nb, nb * int(round(np.pi * (a + b) / size / nb)), 8)
        n_t = nb * int(np.ceil(n_t / nb))
    else:
        n_t = checks.integer("n_segments", n_segments, 8, 4000)
        if n_t % nb:
            raise ValueError(f"n_segments = {n_t} must be a multiple of n_bolts = {nb} "
                             "(a bolt axis on a grid line)")
    r, z, solid, i_bolt = _section(g, size, n_z)
    used = np.zeros((len(r), len(z)), bool)
    ci, cj = np.nonzero(solid)
    for di in (0, 1):
        for dj in (0, 1):
            used[ci + di, cj + dj] = True
    n2 = int(used.sum())
    checks.model_memory_guard("size_m, n_thick", 3 * n2 * n_t, "thin_solid", what="the hat disc",
                              advice="choose a larger size_m or a smaller n_thick")
    num = -np.ones(used.shape, np.int64)
    num[used] = np.arange(n2)
    th = np.linspace(0.0, 2 * np.pi, n_t, endpoint=False)
    ri, zi = np.nonzero(used)
    pts = np.column_stack([np.outer(np.cos(th), r[ri]).ravel(),
                           np.outer(np.sin(th), r[ri]).ravel(), np.tile(z[zi], n_t)])
    k = np.arange(n_t)[:, None]
    k1 = (k + 1) % n_t

    def node(i, j, kk):
        return kk * n2 + num[i, j]

    hexes = np.stack([node(ci, cj, k), node(ci + 1, cj, k), node(ci + 1, cj, k1), node(ci, cj, k1),
                      node(ci, cj + 1, k), node(ci + 1, cj + 1, k), node(ci + 1, cj + 1, k1),
                      node(ci, cj + 1, k1)], axis=-1).reshape(-1, 8)
    seg = np.repeat(np.arange(n_t), n2)
    pr, pz = np.tile(r[ri], n_t), np.tile(z[zi], n_t)
    t = g["thickness_m"]
    zf = -t / 2 - g["hat_height_m"]
    # angular distance of each segment line to the nearest bolt axis (bolts at 2 pi j / nb)
    per = n_t // nb
    off = np.minimum(seg % per, per - seg % per) * (2 * np.pi / n_t)
    half = max(0.5 * g["bolt_diameter_m"] / g["bolt_circle_m"], 1e-12)
    tol = 1e-9 * b
    on_circle = (np.abs(pr - r[i_bolt]) < tol) & (pz <= zf + g["flange_m"] + tol)
    mount = np.flatnonzero(on_circle & (off <= half + 1e-12))
    ring = pr >= a - tol
    sets = {"MOUNT": mount,
            "FRICTION_TOP": np.flatnonzero(ring & (np.abs(pz - t / 2) < tol)),
            "FRICTION_BOTTOM": np.flatnonzero(ring & (np.abs(pz + t / 2) < tol))}
    return pts, hexes, sets


def hat_disc_dofs(size_m=0.004, n_thick=3, *, n_segments=None, **geometry) -> int:
    """DOFs of :func:`hat_disc_mesh` with these parameters (3 per node, before the mount is held).

    Examples
    --------
    >>> hat_disc_dofs(0.008, 2) == 3 * len(hat_disc_mesh(0.008, 2)[0])
    True
    """
    g = _check_geometry(geometry)
    r, z, solid, _ = _section(g, checks.real("size_m", size_m, 5e-4, 0.05, unit="m"),
                              checks.integer("n_thick", n_thick, 1, 40))
    used = np.zeros((len(r), len(z)), bool)
    ci, cj = np.nonzero(solid)
    for di in (0, 1):
        for dj in (0, 1):
            used[ci + di, cj + dj] = True
    nb = g["n_bolts"]
    a, b = g["inner_radius_m"], g["outer_radius_m"]
    if n_segments is None:
        n_t = max(nb, nb * int(round(np.pi * (a + b) / size_m / nb)), 8)
        n_t = nb * int(np.ceil(n_t / nb))
    else:
        n_t = int(n_segments)
    return 3 * int(used.sum()) * n_t


def write_hat_brake(directory, size_m=0.004, n_thick=3, *, pad_size_m=None, **geometry) -> dict:
    """Write the hat disc and two sector pads refined to match into ``directory`` (created).

    The pads (r = 84-126 mm, 56 deg, 10 mm friction material on a 5 mm
    backplate, :func:`squeal.brake.example.sector_pad_mesh`) get bricks of
    about ``pad_size_m`` (default ``size_m``) on the friction face and
    ``n_thick`` layers of friction material.  Returns the paths
    ``{'disc', 'pad_inboard', 'pad_outboard'}``.

    Examples
    --------
    >>> import tempfile
    >>> paths = write_hat_brake(tempfile.mkdtemp(), 0.008, 2)
    >>> sorted(os.path.basename(p) for p in paths.values())
    ['disc.inp', 'pad_inboard.inp', 'pad_outboard.inp']
    """
    if not isinstance(directory, (str, os.PathLike)):
        raise TypeError(f"directory must be a path, got {type(directory).__name__}")
    pad_size = checks.real("pad_size_m", size_m if pad_size_m is None else pad_size_m, 5e-4,
                           0.05, unit="m")
    pts, hexes, sets = hat_disc_mesh(size_m, n_thick, **geometry)
    t = _check_geometry(geometry)["thickness_m"]
    os.makedirs(directory, exist_ok=True)
    paths = {"disc": write_solid_disc_inp(os.path.join(directory, "disc.inp"), pts, hexes, sets)}
    n_r = _divisions(0.042, pad_size)
    n_theta = _divisions(0.105 * np.radians(56.0), pad_size)
    for side in ("inboard", "outboard"):
        p, h, ns, cs = sector_pad_mesh(side, n_r=n_r, n_theta=n_theta, n_friction=int(n_thick),
                                       n_back=1, disc_thickness=t)
        path = os.path.join(directory, f"pad_{side}.inp")
        mio = meshio()
        mio.write(path, mio.Mesh(p, [("hexahedron", h)], point_sets=ns,
                                 cell_sets={k: [v] for k, v in cs.items()}),
                  file_format="abaqus")
        paths[f"pad_{side}"] = path
    return paths


def hat_brake_model(directory, size_m=0.004, n_thick=3, *, kc=300e6, mu=0.4, ks=24e6,
                    pad_size_m=None, **geometry) -> OwnBrakeModel:
    """The hat-disc brake written by :func:`write_hat_brake` into ``directory``, read back and coupled.

    Disc: :data:`DISC_MATERIAL`, held at ``MOUNT``; pads: :data:`PAD_MATERIALS`,
    node ids from 10^7 (inboard) and 2 x 10^7 (outboard); uniform contact
    stiffness ``kc`` per pad, friction ``mu``, support ``ks`` (N/m).

    Examples
    --------
    >>> import tempfile
    >>> m = hat_brake_model(tempfile.mkdtemp(), 0.012, 1)
    >>> m.n_dof > 3000, sorted(set(m.pairs["side"]))
    (True, ['inboard', 'outboard'])
    """
    paths = write_hat_brake(directory, size_m, n_thick, pad_size_m=pad_size_m, **geometry)
    E, nu, rho = DISC_MATERIAL
    disc = disc_from_solid_mesh_file(paths["disc"], E_pa=E, nu=nu, rho=rho)
    pads = [pad_from_mesh_file(paths[f"pad_{s}"], s, materials=PAD_MATERIALS,
                               first_id=10**7 * (i + 1))
            for i, s in enumerate(("inboard", "outboard"))]
    return brake_model(disc, pads, kc=kc, mu=mu, ks=ks)
