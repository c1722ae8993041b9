r"""Friction interface element coupling a disc node to a pad node (thesis §3.5.1).

Each element couples one disc friction-face node (1) to the facing pad node
(2: outboard pad, 3: inboard pad) through a normal contact spring of stiffness
:math:`k` (the nodal contact stiffness :math:`k_c`) and the Amontons friction
law applied to the *variation* of the normal force, :math:`dF = \mu\,dN`
(eqs 3.4–3.11).  Only the tangential (circumferential, ``y``) and normal
(axial, ``z``) DOFs of the two nodes take part; the element DOF order is
always ``(y1, z1, y2, z2)`` = (disc-y, disc-z, pad-y, pad-z).

What the thesis prints (force form)
-----------------------------------
The thesis writes the element as the *force* it applies, ``f = K_r u``:

outboard pad–disc, eq 3.17::

    [F_y1]   [0  -mu k  0   mu k] [y1]
    [F_z1] = [0    -k   0     k ] [z1]          F_z1 = -k (z1 - z2),  F_y1 =  mu F_z1
    [F_y2]   [0   mu k  0  -mu k] [y2]          F_z2 =  k (z1 - z2),  F_y2 =  mu F_z2
    [F_z2]   [0     k   0    -k ] [z2]

inboard pad–disc, eq 3.18 (same normal law, friction of opposite sign)::

    K_r' = [[0,  mu k, 0, -mu k],
            [0,    -k, 0,     k],            F_y1' = -mu F_z1',  F_y3 = -mu F_z3
            [0, -mu k, 0,  mu k],
            [0,     k, 0,    -k]]

(The thesis's text writes the friction forces with their brackets swapped,
e.g. ``F_y1 = -mu k (z2 - z1)``; the printed matrices are consistent with
``F_y = +/- mu F_z`` and those are what we implement.)  Both matrices follow
from one global frame: ``z`` points from the disc towards the outboard pad
(the inboard pad lies on the -z side), and the disc surface slides in +y
relative to both pads, so the friction increment on the disc opposes +y and
the pads are dragged along +y.  With that frame the compressive normal-force
increment is ``k (z1 - z2)`` at the outboard face and ``k (z3 - z1)`` at the
inboard face; this sign change is the only difference between 3.17 and 3.18.

Sign in the equation of motion
------------------------------
Section 3.8 moves the interface forces to the left-hand side,
``M u'' + K u = K_f u``  ->  ``M u'' + (K - K_f) u = 0`` (eqs 3.63–3.64), with
``K_f`` the assembly of the element force matrices ``K_r``.  So the
contribution of one element **to the global stiffness** is

.. math::  K^e = -K_r = K^e_n + K^e_\mu,

* the **normal part** (symmetric, positive semi-definite: an ordinary spring
  ``k`` between ``z1`` and ``z2``)

  .. math:: K^e_n = k\,(e_{z1}-e_{z2})(e_{z1}-e_{z2})^T,

* the **friction part** (unsymmetric, rank one; forces in ``y`` proportional
  to the normal gap change)

  .. math:: K^e_\mu = s\,\mu k\,(e_{y1}-e_{y2})(e_{z1}-e_{z2})^T,

  with ``s = +1`` for the outboard pad (eq 3.17) and ``s = -1`` for the inboard
  pad (eq 3.18).

Entering ``K_r`` itself as a stiffness would make the normal contact a
*negative* spring; ``-K_r`` is what makes the normal part a positive spring,
and it is what the MATRIX27 real constants of the Appendix II STABILITY deck
show (``-MUK`` / ``+MUK`` in the disc-y row and ``+K`` / ``-K`` in the disc-z
row of the inboard element).  Only the friction part is unsymmetric: for the
assembled stiffness, ``K - K^T = K_mu - K_mu^T`` exactly, and ``mu = 0`` gives
a symmetric matrix.

Which global DOFs are "y" and "z" (nodal coordinate rotations, NROTAT) is the
caller's business: :func:`assemble_interface` takes the four global DOF
indices of each pair.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp

__all__ = [
    "SIDES",
    "side_sign",
    "thesis_force_matrix",
    "normal_part",
    "friction_part",
    "interface_stiffness",
    "assemble_interface",
]

#: Friction sign ``s`` of each pad side (eq 3.17 outboard, eq 3.18 inboard).
SIDES = {"outboard": 1, "inboard": -1}

_N = np.array([0.0, 1.0, 0.0, -1.0])  # e_z1 - e_z2 in (y1, z1, y2, z2)
_T = np.array([1.0, 0.0, -1.0, 0.0])  # e_y1 - e_y2
_NORMAL = np.outer(_N, _N)
_FRICTION = np.outer(_T, _N)


def side_sign(side) -> np.ndarray | int:
    """Friction sign ``s`` (+1 outboard / eq 3.17, -1 inboard / eq 3.18).

    Parameters
    ----------
    side : {'outboard', 'inboard', +1, -1} or array_like of those
        One value or one per pair.

    Returns
    -------
    int or ndarray of int
    """
    arr = np.asarray(side)
    if arr.dtype.kind in "USO":
        flat = [SIDES.get(str(v)) for v in arr.ravel()]
        if any(v is None for v in flat):
            raise ValueError(f"side must be 'outboard' or 'inboard' (or +1/-1), got {side!r}")
        out = np.array(flat, dtype=int).reshape(arr.shape)
    else:
        if not np.all(np.isin(arr, (1, -1))):
            raise ValueError(f"side must be 'outboard' or 'inboard' (or +1/-1), got {side!r}")
        out = arr.astype(int)
    return int(out) if out.ndim == 0 else out


def _broadcast(k, mu, side):
    k = np.atleast_1d(np.asarray(k, dtype=float))
    mu = np.atleast_1d(np.asarray(mu, dtype=float))
    s = np.atleast_1d(side_sign(side))
    if not np.all(np.isfinite(k)) or np.any(k < 0):
        raise ValueError("k (contact stiffness, N/m) must be finite and >= 0")
    if not np.all(np.isfinite(mu)) or np.any(mu < 0):
        raise ValueError("mu (friction coefficient) must be finite and >= 0; "
                         "reverse the sliding direction with `side`")
    try:
        k, mu, s = np.broadcast_arrays(k, mu, s)
    except ValueError:
        raise ValueError("k, mu and side must broadcast to one length (one per pair)") from None
    return k, mu, s


def thesis_force_matrix(k, mu, side="outboard") -> np.ndarray:
    """Element force matrix ``K_r`` exactly as printed (eq 3.17 / 3.18).

    ``f = K_r u`` gives the interface forces on ``(y1, z1, y2, z2)``.  This is
    *not* the stiffness to add to ``K``; see :func:`interface_stiffness`.

    Parameters
    ----------
    k : float or array_like
        Normal contact stiffness of each pair (N/m), >= 0.
    mu : float or array_like
        Friction coefficient, >= 0.
    side : str, int or array_like
        'outboard' (eq 3.17) or 'inboard' (eq 3.18), per pair or for all.

    Returns
    -------
    ndarray, shape (n_pairs, 4, 4)
    """
    return -interface_stiffness(k, mu, side)


def normal_part(k) -> np.ndarray:
    """Symmetric normal-spring part ``k (e_z1 - e_z2)(e_z1 - e_z2)^T``, shape (n, 4, 4)."""
    k, _, _ = _broadcast(k, 0.0, 1)
    return k[:, None, None] * _NORMAL


def friction_part(k, mu, side="outboard") -> np.ndarray:
    """Unsymmetric friction part ``s mu k (e_y1 - e_y2)(e_z1 - e_z2)^T``, shape (n, 4, 4).

    ``s`` is +1 for the outboard pad (eq 3.17) and -1 for the inboard pad (eq 3.18).
    """
    k, mu, s = _broadcast(k, mu, side)
    return (s * mu * k)[:, None, None] * _FRICTION


def interface_stiffness(k, mu, side="outboard") -> np.ndarray:
    """Stiffness contribution ``K^e = -K_r`` of each pair to the global ``K``.

    ``M u'' + (K_struct + sum K^e) u = 0`` is the thesis's eq 3.64 with
    ``K_f = sum K_r``.  ``K^e = normal_part(k) + friction_part(k, mu, side)``.

    Returns
    -------
    ndarray, shape (n_pairs, 4, 4)
        DOF order (disc-y, disc-z, pad-y, pad-z).
    """
    k, mu, s = _broadcast(k, mu, side)
    return k[:, None, None] * _NORMAL + (s * mu * k)[:, None, None] * _FRICTION


def assemble_interface(dofs, k, mu, side="outboard", n_dof=None, part="total"):
    """Scatter interface elements into a global sparse stiffness matrix.

    Parameters
    ----------
    dofs : array_like of int, shape (n_pairs, 4)
        Global DOF indices (disc-y, disc-z, pad-y, pad-z) of each pair.  A disc
        node coupled to both pads appears in two rows; contributions are summed.
        ``-1`` marks a DOF that is not in the model (e.g. a disc UY that is not a
        master DOF of a Guyan-reduced substructure): its row and column are
        dropped, i.e. its displacement is held at zero and the force on it is
        discarded.
    k, mu, side
        As in :func:`interface_stiffness` (scalars or one per pair).
    n_dof : int
        Size of the global matrix.
    part : {'total', 'normal', 'friction'}
        Which part to assemble: ``total = normal + friction``.

    Returns
    -------
    scipy.sparse.csr_matrix, shape (n_dof, n_dof)
        Contribution to add to the structural stiffness (``-K_f`` of eq 3.64).
    """
    if part not in ("total", "normal", "friction"):
        raise ValueError(f"part must be 'total', 'normal' or 'friction', got {part!r}")
    dofs = np.asarray(dofs)
    if dofs.ndim == 1 and dofs.size == 4:
        dofs = dofs[None, :]
    if dofs.ndim != 2 or dofs.shape[1] != 4 or dofs.dtype.kind not in "iu":
        raise ValueError("dofs must be an integer array of shape (n_pairs, 4): "
                         "(disc-y, disc-z, pad-y, pad-z)")
    if n_dof is None or int(n_dof) < 1:
        raise ValueError("n_dof (global matrix size) must be a positive integer")
    n_dof = int(n_dof)
    if dofs.size and (dofs.min() < -1 or dofs.max() >= n_dof):
        raise ValueError(f"dofs entries must lie in [0, n_dof={n_dof}) or be -1 (absent)")
    srt = np.sort(dofs, axis=1)
    if np.any((srt[:, 1:] == srt[:, :-1]) & (srt[:, 1:] >= 0)):
        raise ValueError("dofs: the four DOFs of a pair must be distinct")
    n = dofs.shape[0]
    if part == "normal":
        ke = normal_part(k)
    elif part == "friction":
        ke = friction_part(k, mu, side)
    else:
        ke = interface_stiffness(k, mu, side)
    if ke.shape[0] == 1 and n > 1:
        ke = np.broadcast_to(ke, (n, 4, 4))
    if ke.shape[0] != n:
        raise ValueError(f"k, mu, side give {ke.shape[0]} pairs but dofs has {n}")
    rows = np.repeat(dofs, 4, axis=1).ravel()
    cols = np.tile(dofs, (1, 4)).ravel()
    vals = ke.reshape(n, 16).ravel()
    keep = (vals != 0.0) & (rows >= 0) & (cols >= 0)
    out = sp.coo_matrix((vals[keep], (rows[keep], cols[keep])), shape=(n_dof, n_dof))
    return out.tocsr()
