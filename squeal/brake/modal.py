r"""Real modes of your own parts and of the coupled brake at mu = 0, labelled, with VTU export.

The first check of a brake model is its real modes, against test or another
FE code, before any complex eigenvalue analysis.  Each is the generalised
symmetric eigenproblem

.. math::  K\,\phi = \omega^2 M\,\phi,\qquad f = \omega / 2\pi,

solved in a band with Sturm counts (:func:`squeal.solve.modal.solve_modes`):

* a disc part (:class:`squeal.brake.parts.DiscPart`): its shells with the
  inner-edge condition, in-plane DOFs not modelled (as the coupled model);
* a pad part: free-free bricks (six rigid-body modes at 0 Hz when the band
  starts at 0), optionally on its support and abutment springs;
* the coupled brake at mu = 0: :math:`K = K_s + K_c \hat K_n` (eq 3.64 with
  mu = 0, symmetric), the same matrices the complex modes use.

Disc modes are labelled as in Ch 4 (:func:`squeal.solve.modal.disc_mode_order`):
nodal diameters (the dominant circumferential harmonic of the transverse
displacement), nodal circles (sign changes of that harmonic across the rings)
and in-plane / out-of-plane (transverse share of the displacement below or
above 0.5); an in-plane mode of a solid disc takes its diameters and circles
from the larger of its radial and tangential displacement fields.  For the
coupled brake the labels are those of the disc part of each shape, with the disc's share of the modal mass
:math:`\phi_d^T M_{dd} \phi_d / \phi^T M \phi`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from squeal.brake.parts import DiscPart, PadPart
from squeal.fe.assembly import assemble, cylindrical_frames
from squeal.io import checks
from squeal.io.export import write_vtu
from squeal.solve.modal import disc_mode_order, solve_modes

__all__ = ["RealModes", "part_modes", "coupled_real_modes", "disc_mode_labels"]


@dataclass
class RealModes:
    """Real modes of a part or of the coupled brake.

    Attributes
    ----------
    freq_hz : ndarray (m,)
        Natural frequencies, ascending.
    shapes : ndarray (n_free, m)
        Mass-normalised shapes in the free DOFs of ``system``.
    table : pandas.DataFrame
        ``mode, f_hz`` and, where a disc is present, ``nodal_diameters,
        nodal_circles, plane, dominance`` (and ``disc_mass_share`` for the brake).
    system : squeal.fe.assembly.Constrained
        The free-DOF partition the shapes live in.
    mesh : squeal.fe.mesh.Mesh
    """

    freq_hz: np.ndarray
    shapes: np.ndarray
    table: pd.DataFrame
    system: object
    mesh: object

    def nodal_field(self) -> np.ndarray:
        """Displacements (n_nodes, 3, m) in global axes (NaN where a node has no DOF)."""
        return self.system.nodal_field(self.shapes)[:, :3, :]

    def write_vtu(self, path, modes=None):
        """Write the mesh with each shape as point data ``mode_<k>_<f>Hz`` (ParaView: Warp By Vector).

        ``modes``: indices to write (default all).  Returns ``path``.
        """
        f = np.nan_to_num(self.nodal_field())
        idx = range(self.freq_hz.size) if modes is None else [
            checks.integer("modes[i]", int(k) if isinstance(k, np.integer) else k, 0,
                           self.freq_hz.size - 1) for k in modes]
        data = {f"mode_{k + 1}_{self.freq_hz[k]:.0f}Hz": f[:, :, k] for k in idx}
        write_vtu(path, self.mesh, data)
        return path


def _band(fmin_hz, fmax_hz):
    return checks.band("(fmin_hz, fmax_hz)", (fmin_hz, fmax_hz), 0.0, unit="Hz")


def disc_mode_labels(field, mesh, disc_ids):
    """Ch 4 labels of the disc part of nodal fields (n_nodes, 3, m), global axes (module docstring).

    Returns a dict of arrays (m,): ``nodal_diameters, nodal_circles, plane, dominance``.
    ``field`` may come from another code (e.g. CalculiX shapes on the same nodes).

    Examples
    --------
    >>> from squeal.brake.parts import disc_from_geometry
    >>> d = disc_from_geometry(0.068, 0.12, 0.0102, n_radial=2, n_segments=24,
    ...                        E_pa=120e9, nu=0.3, rho=7520.0)
    >>> r, th, _ = d.mesh.cylindrical(d.mesh.node_ids)
    >>> u = np.zeros((d.mesh.n_nodes, 3, 1))
    >>> u[:, 2, 0] = (r - 0.068) * np.cos(3 * th)
    >>> disc_mode_labels(u, d.mesh, d.mesh.node_ids)["nodal_diameters"].tolist()
    [3]
    """
    pos = mesh.index_of(disc_ids)
    r, th, _ = mesh.cylindrical(disc_ids)
    u = np.nan_to_num(field[pos])
    c = disc_mode_order(u[:, 2, :], th, radius=r, inplane=np.hypot(u[:, 0, :], u[:, 1, :]))
    order, circles, dom = c.order.copy(), c.nodal_circles.copy(), c.dominance.copy()
    inplane = c.transverse < 0.5
    if np.any(inplane):                      # a solid disc: the in-plane field's own harmonic
        cos, sin = np.cos(th)[:, None], np.sin(th)[:, None]
        ur = cos * u[:, 0, :] + sin * u[:, 1, :]
        ut = -sin * u[:, 0, :] + cos * u[:, 1, :]
        comp = np.where(np.sum(ut ** 2, axis=0) > np.sum(ur ** 2, axis=0), 1, 0)
        for k, w in enumerate((ur, ut)):
            sel = inplane & (comp == k)
            if np.any(sel):
                ci = disc_mode_order(w[:, sel], th, radius=r)
                order[sel], circles[sel], dom[sel] = ci.order, ci.nodal_circles, ci.dominance
    return {"nodal_diameters": order, "nodal_circles": circles,
            "plane": np.where(inplane, "in-plane", "out-of-plane"), "dominance": dom}


def _result(K, M, system, mesh, band, disc_ids=None, disc_dofs=None):
    res = solve_modes(K, M, band_hz=band)
    order = np.argsort(res.freq_hz, kind="stable")
    f, V = np.asarray(res.freq_hz)[order], np.asarray(res.shapes)[:, order]
    table = pd.DataFrame({"mode": np.arange(1, f.size + 1), "f_hz": f})
    out = RealModes(f, V, table, system, mesh)
    if disc_ids is not None and f.size:
        for k, v in disc_mode_labels(out.nodal_field(), mesh, disc_ids).items():
            table[k] = v
        if disc_dofs is not None:
            MV = M @ V
            table["disc_mass_share"] = (np.sum(V[disc_dofs] * MV[disc_dofs], axis=0)
                                        / np.sum(V * MV, axis=0))
    return out


def part_modes(part, fmin_hz=0.0, fmax_hz=10000.0, *, springs=None) -> RealModes:
    """Real modes of a disc or pad part in a band (module docstring).

    Parameters
    ----------
    part : DiscPart or PadPart
    fmin_hz, fmax_hz : float
        Band (Hz), 0 <= fmin < fmax.
    springs : (ks, abutment_stiffness), optional
        A pad on its support springs (UZ, summing to ks, N/m) and abutment
        springs (UX, UY per node, N/m), as in the coupled model; default free-free.

    Returns
    -------
    RealModes
        For a disc with the Ch 4 labels.

    Examples
    --------
    >>> from squeal.brake.parts import disc_from_geometry
    >>> d = disc_from_geometry(0.068, 0.12, 0.0102, n_radial=4, n_segments=48,
    ...                        E_pa=120e9, nu=0.3, rho=7520.0)
    >>> m = part_modes(d, 500.0, 4000.0)
    >>> m.table[["nodal_diameters", "nodal_circles"]].iloc[:4].values.tolist()
    [[0, 0], [1, 0], [1, 0], [2, 0]]
    """
    band = _band(fmin_hz, fmax_hz)
    if isinstance(part, DiscPart):
        mesh = part.mesh
        asm = assemble(mesh, frames=cylindrical_frames(mesh))
        con = asm.constrain(part.fixed_dofs())
        return _result(con.K, con.M, con, mesh, band, disc_ids=part.label_nodes())
    if not isinstance(part, PadPart):
        raise TypeError(f"part must be a DiscPart or PadPart, got {type(part).__name__}")
    mesh = part.mesh
    if springs is not None:
        if isinstance(springs, (str, bytes)) or not hasattr(springs, "__len__") or len(springs) != 2:
            raise TypeError(f"springs must be a pair (ks, abutment_stiffness) in N/m, got {springs!r}")
        ks = checks.quantity("spring_stiffness", "springs[0] (ks)", springs[0])
        ka = checks.quantity("spring_stiffness", "springs[1] (abutment_stiffness)", springs[1])
        from_mesh = mesh
        mesh = type(from_mesh)(from_mesh.node_ids, from_mesh.coords)
        for b in from_mesh.blocks:
            mesh.add_block(b.kind, b.conn, ids=b.ids, name=b.name, **b.options, **b.props)
        if ks > 0 and part.supports.size:
            mesh.add_block("spring_ground", part.supports, dof="uz", k=ks / part.supports.size)
        if ka > 0 and part.abutments.size:
            for dof in ("ux", "uy"):
                mesh.add_block("spring_ground", part.abutments, dof=dof, k=ka)
    con = assemble(mesh).constrain([])
    return _result(con.K, con.M, con, mesh, band)


def coupled_real_modes(model, fmin_hz=0.0, fmax_hz=10000.0) -> RealModes:
    """Real modes of a coupled brake model at mu = 0: ``K_s + K_c K_n`` (module docstring).

    ``model``: an :class:`squeal.brake.build.OwnBrakeModel` (full FE model).
    The frequencies are the imaginary parts / 2 pi of its complex modes at mu = 0.
    """
    band = _band(fmin_hz, fmax_hz)
    K = model.stiffness(mu=0.0)
    return _result(K, model.M, model.system, model.mesh, band,
                   disc_ids=model.disc.label_nodes(), disc_dofs=model.component_dofs()["disc"])
