"""Moving a part: a rotated, reflected or shifted copy of a disc or pad part."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from squeal.fe.mesh import Mesh

__all__ = ["transformed"]


def transformed(part, matrix=None, shift_m=(0.0, 0.0, 0.0)):
    r"""A copy of a disc or pad part with its nodes moved: :math:`x' = A x + b`.

    ``matrix`` A (3x3, default identity) may be a rotation or a reflection
    (det = -1; the bricks are integrated with :math:`|\det J|`, so the
    reflected element has the matrices of the re-ordered one), ``shift_m`` b
    (m).  Ids, sets and properties are kept.  Used to place a pad file on the
    disc surface and in the rotation and mirror tests of the coupled model.

    Examples
    --------
    >>> from squeal.brake.parts import disc_from_geometry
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
