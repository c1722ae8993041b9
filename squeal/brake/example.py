"""A worked example brake, generated: two sector pads (backplate + friction material), a model file.

:func:`write_example_brake` writes into a directory of the user's choice

* ``pad_inboard.inp``, ``pad_outboard.inp``: annular-sector pads (r = 84-126 mm,
  56 deg wide, centred at theta = 0), a 10 mm friction-material layer
  (element set ``FRICTION``, 8 GPa) on a 5 mm steel backplate (``BACKPLATE``,
  210 GPa), with node sets ``FRICTION_FACE`` (the face on the disc),
  ``SUPPORTS`` (the backplate's back face: piston and caliper fingers) and
  ``ABUTMENTS`` (the backplate's two end faces), written with meshio;
* for a solid disc (``solid=True``) ``disc.inp``: a hatted 11 mm disc of
  8-node bricks (:func:`squeal.brake.solid.solid_disc_mesh`) with its
  mounting set ``MOUNT`` (the hat flange's inner edge);
* ``brake.toml``: the model file (:mod:`squeal.brake.modelfile`) naming them:
  the disc (66-130 mm x 11 mm grey iron; shells from its geometry, or the
  solid), K_c = 300 MN/m, mu = 0.4, K_s = 24 MN/m, abutments 1.2 MN/m.

The meshes are generated, not stored: ``python tools/make_example_brake.py DIR``.
"""

from __future__ import annotations

import os

import numpy as np

from squeal.brake.solid import solid_disc_mesh, write_solid_disc_inp
from squeal.io import checks
from squeal.io.deferred import meshio

__all__ = ["sector_pad_mesh", "write_example_brake", "EXAMPLE_TOML"]

_T_DISC = 0.011

#: The model file written by :func:`write_example_brake` (``{disc}``: the [disc] table).
EXAMPLE_TOML = """\
# An example brake for `squeal modal|cea|sweep|export --model brake.toml`
# (written by squeal.brake.example.write_example_brake; units are in the keys).

[disc]
{disc}
E_gpa = 110.0
nu = 0.28
rho_kg_per_m3 = 7200.0

[[pads]]
name = "inboard"
mesh = "pad_inboard.inp"
side = "inboard"
first_id = 100000
materials.FRICTION = {{ E_gpa = 8.0, nu = 0.25, rho_kg_per_m3 = 2500.0 }}
materials.BACKPLATE = {{ E_gpa = 210.0, nu = 0.3, rho_kg_per_m3 = 7800.0 }}

[[pads]]
name = "outboard"
mesh = "pad_outboard.inp"
side = "outboard"
first_id = 200000
materials.FRICTION = {{ E_gpa = 8.0, nu = 0.25, rho_kg_per_m3 = 2500.0 }}
materials.BACKPLATE = {{ E_gpa = 210.0, nu = 0.3, rho_kg_per_m3 = 7800.0 }}

[contact]
kc_mn_per_m = 300.0
mu = 0.4
ks_mn_per_m = 24.0
abutment_mn_per_m = 1.2
distribution = "uniform"
rotation = "+z"

[analysis]
band_hz = [1000.0, 8000.0]
"""

_SHELL_DISC = """inner_radius_mm = 66.0
outer_radius_mm = 130.0
thickness_mm = 11.0
n_radial = 6
n_segments = 72
inner_edge = "clamped\""""

_SOLID_DISC = """solid = "disc.inp"
mount = "MOUNT\""""


def sector_pad_mesh(side, *, r_in=0.084, r_out=0.126, span_deg=56.0, t_friction=0.010,
                    t_back=0.005, n_r=6, n_theta=10, n_friction=2, n_back=1, disc_thickness=_T_DISC):
    """Points, bricks, node sets and element sets of one sector pad on a disc face.

    ``side``: 'inboard' (the -z face of a disc ``disc_thickness`` thick centred
    at z = 0) or 'outboard' (+z).  Returns ``(points (p, 3), hexes (n, 8),
    node_sets, cell_sets)`` (point / brick indices).

    Examples
    --------
    >>> p, h, ns, cs = sector_pad_mesh("outboard")
    >>> h.shape, sorted(ns), sorted(cs)
    ((180, 8), ['ABUTMENTS', 'FRICTION_FACE', 'SUPPORTS'], ['BACKPLATE', 'FRICTION'])
    """
    side = checks.choice("side", side, ("inboard", "outboard"))
    s = 1.0 if side == "outboard" else -1.0
    r = np.linspace(r_in, r_out, n_r + 1)
    th = np.radians(np.linspace(-span_deg / 2, span_deg / 2, n_theta + 1))
    depth = np.concatenate([np.linspace(0, t_friction, n_friction + 1),
                            t_friction + np.linspace(0, t_back, n_back + 1)[1:]])
    z = s * (disc_thickness / 2 + depth)
    R, T, Z = np.meshgrid(r, th, z, indexing="ij")
    pts = np.column_stack([(R * np.cos(T)).ravel(), (R * np.sin(T)).ravel(), Z.ravel()])
    nr, nt, nz = len(r), len(th), len(z)

    def idx(i, j, k):
        return (i * nt + j) * nz + k

    i, j, k = np.meshgrid(np.arange(nr - 1), np.arange(nt - 1), np.arange(nz - 1), indexing="ij")
    i, j, k = i.ravel(), j.ravel(), k.ravel()
    lo, hi = (k, k + 1) if s > 0 else (k + 1, k)        # -z face first: positive volume
    hexes = np.stack([idx(i, j, lo), idx(i + 1, j, lo), idx(i + 1, j + 1, lo), idx(i, j + 1, lo),
                      idx(i, j, hi), idx(i + 1, j, hi), idx(i + 1, j + 1, hi), idx(i, j + 1, hi)], 1)
    kk = np.arange(pts.shape[0]) % nz
    jj = (np.arange(pts.shape[0]) // nz) % nt
    node_sets = {"FRICTION_FACE": np.flatnonzero(kk == 0),
                 "SUPPORTS": np.flatnonzero(kk == nz - 1),
                 "ABUTMENTS": np.flatnonzero((kk >= n_friction) & ((jj == 0) | (jj == nt - 1)))}
    cell_sets = {"FRICTION": np.flatnonzero(k < n_friction),
                 "BACKPLATE": np.flatnonzero(k >= n_friction)}
    return pts, hexes, node_sets, cell_sets


def write_example_brake(directory, *, solid=False) -> str:
    """Write the example brake's meshes and model file into ``directory``; returns the TOML's path.

    ``solid=True``: the disc is the hatted solid ``disc.inp`` (module docstring)
    instead of shells from its geometry.  The directory is created if needed.

    Examples
    --------
    >>> import tempfile
    >>> path = write_example_brake(tempfile.mkdtemp())
    >>> sorted(os.listdir(os.path.dirname(path)))
    ['brake.toml', 'pad_inboard.inp', 'pad_outboard.inp']
    """
    if not isinstance(directory, (str, os.PathLike)):
        raise TypeError(f"directory must be a path, got {type(directory).__name__}")
    solid = checks.flag("solid", solid)
    os.makedirs(directory, exist_ok=True)
    for side in ("inboard", "outboard"):
        pts, hexes, ns, cs = sector_pad_mesh(side)
        cells = [("hexahedron", hexes)]
        mio = meshio()
        mio.write(os.path.join(directory, f"pad_{side}.inp"),
                  mio.Mesh(pts, cells, point_sets=ns, cell_sets={k: [v] for k, v in cs.items()}),
                  file_format="abaqus")
    if solid:
        write_solid_disc_inp(os.path.join(directory, "disc.inp"),
                             *solid_disc_mesh(0.066, 0.13, _T_DISC, 4, 48, 2, hat_height_m=0.03,
                                              hat_wall_m=0.006, hat_radius_m=0.04))
    path = os.path.join(directory, "brake.toml")
    with open(path, "w") as f:
        f.write(EXAMPLE_TOML.format(disc=_SOLID_DISC if solid else _SHELL_DISC))
    return path
