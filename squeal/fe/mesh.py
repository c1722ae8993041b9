"""A small finite element mesh: nodes with arbitrary integer ids and element blocks.

The thesis models (Appendix II) are defined with ANSYS node numbers such as
20010 or 1115 and with cylindrical coordinates (``CSYS,1``: r, theta in
degrees, z).  :class:`Mesh` keeps those ids as they are and stores Cartesian
coordinates in metres; :func:`cylindrical_to_cartesian` and
:func:`cartesian_to_cylindrical` convert (angles in radians inside the package).

An element block is a set of elements of one kind:

``'shell4'``
    4-node flat shell (ANSYS STIF63 analogue), props ``E``, ``nu``, ``rho``,
    ``thickness``.
``'hex8'``
    8-node brick (ANSYS STIF45 analogue), props ``E``, ``nu``, ``rho``.
    Degenerate prisms are written with repeated ids (``I,J,K,K,M,N,O,O``).
    Block option ``brick``: the formulation of :func:`squeal.fe.elements.brick.hex8_matrices`
    (``'taylor'`` incompatible modes, the default of :func:`squeal.fe.assembly.assemble`;
    ``'plain'`` the fully integrated trilinear brick, CalculiX C3D8).
``'spring'``
    two-node spring (ANSYS COMBIN14 analogue), prop ``k``; acts along
    ``direction`` (global Cartesian unit vector per element), or, with the
    block option ``dof='uz'`` etc., between the same nodal DOF of both nodes
    in the *nodal* coordinate systems (COMBIN14 KEYOPT(2) = 1..6); without
    either it acts along the line joining the nodes.
``'spring_ground'``
    one-node spring to ground, prop ``k`` and ``direction`` or ``dof``.

Per-element properties are stored as arrays of length ``n_el`` (scalars are
broadcast); string options (``dof``) are block-wide.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from squeal.io import checks

__all__ = [
    "ELEMENT_KINDS",
    "BRICK_FORMULATIONS",
    "PLATE_THEORIES",
    "ElementBlock",
    "Mesh",
    "cylindrical_to_cartesian",
    "cartesian_to_cylindrical",
    "annulus_shell_mesh",
    "box_brick_mesh",
]

#: Element kinds and their number of nodes and required per-element properties.
ELEMENT_KINDS = {
    "shell4": (4, ("E", "nu", "rho", "thickness")),
    "hex8": (8, ("E", "nu", "rho")),
    "hex20": (20, ("E", "nu", "rho")),
    "spring": (2, ("k",)),
    "spring_ground": (1, ("k",)),
}

#: Brick formulations of a ``hex8`` block (option ``brick``) -> ``extra_shapes`` of hex8_matrices.
BRICK_FORMULATIONS = {"taylor": "taylor", "wilson": "wilson", "plain": None}

#: Plate theories of a ``shell4`` block (option ``plate``): thin DKQ or Mindlin (MITC4).
PLATE_THEORIES = ("kirchhoff", "mindlin")

_DOF_NAMES = ("ux", "uy", "uz", "rx", "ry", "rz")


def cylindrical_to_cartesian(r, theta, z):
    """Cartesian coordinates of cylindrical points.

    x = r cos(theta), y = r sin(theta), z = z (ANSYS ``CSYS,1`` about the
    global z axis).  ``theta`` in radians.  Returns an array of shape (n, 3).
    """
    r, theta, z = np.broadcast_arrays(np.asarray(r, float), np.asarray(theta, float),
                                      np.asarray(z, float))
    return np.stack([r * np.cos(theta), r * np.sin(theta), z], axis=-1)


def cartesian_to_cylindrical(xyz):
    """(r, theta, z) of Cartesian points, theta in (-pi, pi] radians."""
    xyz = np.asarray(xyz, float)
    if xyz.shape[-1] != 3:
        raise ValueError(f"xyz: last axis must have length 3, got shape {xyz.shape}")
    r = np.hypot(xyz[..., 0], xyz[..., 1])
    theta = np.arctan2(xyz[..., 1], xyz[..., 0])
    return r, theta, xyz[..., 2].copy()


@dataclass
class ElementBlock:
    """Elements of one kind.

    Attributes
    ----------
    kind : str
        One of :data:`ELEMENT_KINDS`.
    conn : ndarray of int, shape (n_el, n_nodes)
        Connectivity by node *id* (not position).
    props : dict of str -> ndarray
        Per-element properties (SI units), each of shape (n_el,) or, for
        ``direction``, (n_el, 3).
    ids : ndarray of int, shape (n_el,)
        Element ids (ANSYS element numbers where known).
    name : str
        Block name (used for element sets on export).
    options : dict
        Block-wide options, e.g. ``{'dof': 'uz'}`` for a DOF spring.
    """

    kind: str
    conn: np.ndarray
    props: dict
    ids: np.ndarray
    name: str
    options: dict = field(default_factory=dict)

    @property
    def n_el(self) -> int:
        return self.conn.shape[0]


class Mesh:
    """Nodes (arbitrary integer ids, Cartesian coordinates in m) and element blocks.

    Parameters
    ----------
    node_ids : array_like of int, shape (n,)
    coords : array_like of float, shape (n, 3)
        Cartesian coordinates in metres.
    """

    def __init__(self, node_ids=(), coords=None):
        self.node_ids = np.zeros(0, dtype=np.int64)
        self.coords = np.zeros((0, 3))
        self.blocks: list[ElementBlock] = []
        self._pos: dict[int, int] = {}
        if len(node_ids):
            self.add_nodes(node_ids, coords)

    # ------------------------------------------------------------------ nodes
    def add_nodes(self, node_ids, coords):
        """Add nodes; ids must be new and unique."""
        ids = np.asarray(node_ids, dtype=np.int64).ravel()
        xyz = np.asarray(coords, float).reshape(-1, 3) if coords is not None else None
        if xyz is None or xyz.shape[0] != ids.size:
            raise ValueError("coords: need one (x, y, z) row per node id")
        if np.unique(ids).size != ids.size:
            raise ValueError("node_ids: duplicate ids")
        dup = [i for i in ids.tolist() if i in self._pos]
        if dup:
            raise ValueError(f"node_ids: ids already in the mesh: {dup[:5]}")
        if not np.all(np.isfinite(xyz)):
            raise ValueError("coords: must be finite")
        start = self.node_ids.size
        self.node_ids = np.concatenate([self.node_ids, ids])
        self.coords = np.vstack([self.coords, xyz])
        self._pos.update({int(i): start + k for k, i in enumerate(ids.tolist())})

    @property
    def n_nodes(self) -> int:
        return self.node_ids.size

    def index_of(self, node_ids) -> np.ndarray:
        """Positions (rows of :attr:`coords`) of the given node ids (same shape)."""
        ids = np.asarray(node_ids, dtype=np.int64)
        try:
            return np.vectorize(self._pos.__getitem__, otypes=[np.int64])(ids) if ids.size \
                else np.zeros(ids.shape, np.int64)
        except KeyError as exc:
            raise ValueError(f"node_ids: unknown node id {exc.args[0]}") from None

    def coords_of(self, node_ids) -> np.ndarray:
        """Cartesian coordinates of the given node ids, shape (..., 3)."""
        return self.coords[self.index_of(node_ids)]

    def cylindrical(self, node_ids=None):
        """(r, theta, z) of the given (default all) nodes, theta in radians."""
        xyz = self.coords if node_ids is None else self.coords_of(node_ids)
        return cartesian_to_cylindrical(xyz)

    # --------------------------------------------------------------- elements
    def add_block(self, kind, conn, *, ids=None, name=None, dof=None, brick=None, plate=None,
                  **props) -> ElementBlock:
        """Add an element block.

        Parameters
        ----------
        kind : {'shell4', 'hex8', 'hex20', 'spring', 'spring_ground'}
        conn : array_like of int, shape (n_el, n_nodes)
            Node ids per element (ANSYS order I, J, K, L, M, N, O, P for bricks;
            ``hex20``: the 8 corners, then the mid-side nodes of edges 1-2, 2-3,
            3-4, 4-1, 5-6, 6-7, 7-8, 8-5, 1-5, 2-6, 3-7, 4-8, as Abaqus C3D20 / VTK).
        ids : array_like of int, optional
            Element ids; default consecutive after the largest existing id.
        name : str, optional
        dof : str, optional
            Springs only: nodal DOF the spring acts on (``'ux'`` ... ``'rz'``),
            in the nodal coordinate system.
        brick : {'taylor', 'wilson', 'plain'}, optional
            ``hex8`` only: the brick formulation of this block (default: the
            assembly's, :func:`squeal.fe.assembly.assemble` ``brick_options``).
        plate : {'kirchhoff', 'mindlin'}, optional
            ``shell4`` only: thin plate (DKQ, the default) or Mindlin plate with
            MITC4 transverse shear (:mod:`squeal.fe.elements.mindlin`).
        **props
            Per-element properties, scalars or arrays of length n_el:
            ``E`` (Pa), ``nu``, ``rho`` (kg/m^3), ``thickness`` (m), ``k``
            (N/m or N m/rad), ``direction`` (unit 3-vector(s), global Cartesian).
        """
        if kind not in ELEMENT_KINDS:
            raise ValueError(f"kind: must be one of {sorted(ELEMENT_KINDS)}, got {kind!r}")
        nn, required = ELEMENT_KINDS[kind]
        conn = np.asarray(conn, dtype=np.int64)
        if conn.ndim == 1 and nn == 1:
            conn = conn[:, None]
        if conn.ndim != 2 or conn.shape[1] != nn:
            raise ValueError(f"conn: {kind} elements need shape (n_el, {nn}), got {conn.shape}")
        self.index_of(conn)  # validates ids
        n_el = conn.shape[0]
        missing = [p for p in required if p not in props]
        if missing:
            raise ValueError(f"props: {kind} elements need {missing}")
        out = {}
        for key, val in props.items():
            if key == "direction":
                d = np.broadcast_to(np.asarray(val, float), (n_el, 3)).copy()
                nrm = np.linalg.norm(d, axis=1)
                if np.any(nrm == 0) or not np.all(np.isfinite(nrm)):
                    raise ValueError("direction: must be non-zero finite vectors")
                out[key] = d / nrm[:, None]
            else:
                out[key] = np.broadcast_to(np.asarray(val, float), (n_el,)).copy()
        for key in ("E", "rho", "thickness"):
            if key in out and np.any(out[key] <= 0):
                raise ValueError(f"{key}: must be > 0")
        if "nu" in out and np.any((out["nu"] <= -1) | (out["nu"] >= 0.5)):
            raise ValueError("nu: must lie in (-1, 0.5)")
        if "k" in out and np.any(out["k"] < 0):
            raise ValueError("k: must be >= 0")
        options = {}
        if dof is not None:
            if kind not in ("spring", "spring_ground"):
                raise ValueError("dof: only springs take a dof option")
            if dof not in _DOF_NAMES:
                raise ValueError(f"dof: must be one of {_DOF_NAMES}, got {dof!r}")
            if "direction" in out:
                raise ValueError("dof: give either dof or direction, not both")
            options["dof"] = dof
        elif kind == "spring_ground" and "direction" not in out:
            raise ValueError("direction: a ground spring needs a direction or a dof")
        if brick is not None:
            if kind != "hex8":
                raise ValueError("brick: only hex8 blocks take a brick formulation")
            if brick not in BRICK_FORMULATIONS:
                raise ValueError(f"brick: must be one of {list(BRICK_FORMULATIONS)}, got {brick!r}")
            options["brick"] = brick
        if plate is not None:
            if kind != "shell4":
                raise ValueError("plate: only shell4 blocks take a plate theory")
            if plate not in PLATE_THEORIES:
                raise ValueError(f"plate: must be one of {PLATE_THEORIES}, got {plate!r}")
            options["plate"] = plate
        if ids is None:
            last = max((int(b.ids.max()) for b in self.blocks if b.n_el), default=0)
            ids = np.arange(last + 1, last + 1 + n_el)
        ids = np.asarray(ids, dtype=np.int64).ravel()
        if ids.size != n_el:
            raise ValueError("ids: need one id per element")
        block = ElementBlock(kind, conn, out, ids, name or f"{kind}_{len(self.blocks) + 1}",
                             options)
        self.blocks.append(block)
        return block

    def blocks_of(self, kind):
        """The blocks of one kind."""
        return [b for b in self.blocks if b.kind == kind]

    def used_node_ids(self) -> np.ndarray:
        """Ids of nodes referenced by at least one element (sorted)."""
        if not self.blocks:
            return np.zeros(0, np.int64)
        return np.unique(np.concatenate([b.conn.ravel() for b in self.blocks]))

    def __repr__(self):
        parts = ", ".join(f"{b.name}: {b.n_el} {b.kind}" for b in self.blocks)
        return f"Mesh({self.n_nodes} nodes; {parts})"


def annulus_shell_mesh(a, b, n_r, n_theta, *, E, nu, rho, thickness, z=0.0, radii=None,
                       first_id=1):
    """Structured 4-node shell mesh of a flat annulus a <= r <= b (z = const).

    Parameters
    ----------
    a, b : float
        Inner and outer radius (m).
    n_r, n_theta : int
        Elements across the radius and around the circumference.
    E, nu, rho, thickness : float or array_like (n_r,)
        Properties; arrays give one value per radial ring of elements.
    radii : array_like (n_r + 1,), optional
        Explicit ring radii (overrides a, b, n_r spacing).
    first_id : int
        First node id; node id = first_id + i_theta * (n_r + 1) + i_r.

    Returns
    -------
    Mesh
        One 'shell4' block named ``'disc'``; elements counter-clockwise seen
        from +z.
    """
    if radii is None:
        if n_r < 1 or not 0 < a < b:
            raise ValueError("a, b, n_r: need 0 < a < b and n_r >= 1")
        radii = np.linspace(a, b, n_r + 1)
    radii = np.asarray(radii, float)
    n_r = radii.size - 1
    if n_theta < 3:
        raise ValueError("n_theta: need at least 3 elements around")
    th = 2 * np.pi * np.arange(n_theta) / n_theta
    R, T = np.meshgrid(radii, th)                         # (n_theta, n_r+1)
    ids = first_id + np.arange(R.size).reshape(R.shape)
    mesh = Mesh(ids.ravel(), cylindrical_to_cartesian(R.ravel(), T.ravel(), z))
    i0 = ids[:, :-1]
    i1 = ids[:, 1:]
    j0 = np.roll(ids, -1, axis=0)[:, :-1]
    j1 = np.roll(ids, -1, axis=0)[:, 1:]
    conn = np.stack([i0, i1, j1, j0], axis=-1).reshape(-1, 4)
    ring = np.broadcast_to(np.arange(n_r), (n_theta, n_r)).ravel()

    def per_ring(v):
        v = np.asarray(v, float)
        return v[ring] if v.ndim else v

    mesh.add_block("shell4", conn, name="disc", E=per_ring(E), nu=per_ring(nu),
                   rho=per_ring(rho), thickness=per_ring(thickness))
    return mesh


def box_brick_mesh(lx, ly, lz, nx, ny, nz, *, E, nu, rho, origin=(0.0, 0.0, 0.0), first_id=1):
    """Structured 8-node brick mesh of a box [0, lx] x [0, ly] x [0, lz] (+ origin).

    Node id = first_id + i + (nx+1) (j + (ny+1) k).  One 'hex8' block ``'box'``.
    """
    if min(nx, ny, nz) < 1 or min(lx, ly, lz) <= 0:
        raise ValueError("lx, ly, lz, nx, ny, nz: sizes > 0 and counts >= 1")
    # peak of building and solving the solid, fill-in included (benchmarks/bench_memory.py)
    checks.model_memory_guard("nx, ny, nz", 3 * (nx + 1) * (ny + 1) * (nz + 1), "solid",
                              what=f"a brick mesh of {nx} x {ny} x {nz} elements")
    x = np.linspace(0, lx, nx + 1)
    y = np.linspace(0, ly, ny + 1)
    z = np.linspace(0, lz, nz + 1)
    Z, Y, X = np.meshgrid(z, y, x, indexing="ij")
    ids = first_id + np.arange(X.size).reshape(X.shape)   # (nz+1, ny+1, nx+1)
    xyz = np.stack([X.ravel(), Y.ravel(), Z.ravel()], 1) + np.asarray(origin, float)
    mesh = Mesh(ids.ravel(), xyz)
    c = ids
    conn = np.stack([c[:-1, :-1, :-1], c[:-1, :-1, 1:], c[:-1, 1:, 1:], c[:-1, 1:, :-1],
                     c[1:, :-1, :-1], c[1:, :-1, 1:], c[1:, 1:, 1:], c[1:, 1:, :-1]],
                    axis=-1).reshape(-1, 8)
    mesh.add_block("hex8", conn, name="box", E=E, nu=nu, rho=rho)
    return mesh
