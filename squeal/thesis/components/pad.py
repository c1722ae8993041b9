"""The thesis pads (SUBPAD1 / SUBPAD2, §4.4.1): their brick meshes, models and node readings."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from squeal.fe.assembly import assemble
from squeal.fe.mesh import Mesh
from squeal.io import checks, deck
from squeal.solve.modal import Modes
from squeal.thesis.components.base import ComponentModel, poisson_ratio
from squeal.thesis.components.pad_labels import pad_shape_features

__all__ = ["PadModel", "pad_mesh", "pad_model", "pad_model_backplate", "pad_reading_moves"]


@dataclass
class PadModel(ComponentModel):
    r"""A pad model; adds the bending / twisting / ear labels of §4.4.2.

    Pad coordinates (:meth:`pad_coordinates`)
        s = (theta - 30 deg) / 30 deg along the pad: the 60 degree sector of
        the backplate (§4.4.1) maps to [-1, 1]; the *ears* are the nodes
        beyond it (|s| > 1, backplate only).  rho = (r - r_c) / h across the
        pad, with r_c, h the centre and half-width of the friction face's radial
        extent (80.5 ... 116.5 mm), so the face spans rho in [-1, 1].

    Label rule (:meth:`shape_features`, thresholds :data:`PAD_LABEL_RULE`)
        w is the transverse (global z) displacement, u the in-plane one.

        1. ``IP`` if the transverse share sum w^2 / sum (w^2 + |u|^2) over all
           nodes is below 0.5 (an in-plane mode).
        2. ``BE`` / ``TE`` (ear mode) if the friction face hardly moves compared
           with the ears: rms w(face) < 0.2 rms w(ears).  Each ear is fitted with
           a plane w = a + b x_s + c x_r (x_s arc length along the pad, x_r
           radial offset, both from the ear's centroid); 'BE' (bent ears) if
           the bending part sum (b x_s)^2 over both ears is at least the
           twisting part sum (c x_r)^2, else 'TE' (twisted ears).
        3. Otherwise w on the 53 friction-face nodes (ears excluded) is fitted
           with Legendre products P_i(s) P_j(rho), i <= 6, j <= 2.  If the part
           even in rho carries at least half of the fitted w^2 the mode is
           bending, ``B<k>``, else twisting, ``T<k>``:

           * k + 1 (bending) = number of nodal lines across the whole pad =
             sign changes of the sequence (left ear tip, centre-line profile
             c(s) = even part at rho = 0 on 201 points over the face, right ear
             tip), the ear tip being the bending part a + b x_s of the ear's
             plane at its outermost angle.  B1 has two nodal lines, B2 three
             (one at the centre, one at each end of the face), B3 four, B4 five
             (one in each ear), as §4.4.2 and Table 4.3 describe them;
           * k (twisting) = sign changes of the twist profile phi(s) (the
             P_1(rho) coefficient): T1 has one nodal line across the pad
             besides the longitudinal one, T2 two.

        Sign changes ignore values below 5 % of the profile's largest value
        (the ear tips are compared with the centre-line's largest value).
        The thesis's suffixes (T2a, T2b) are the frequency order of modes with
        the same label.  The rule reads the displacement field only, so it
        applies to Guyan-reduced modes (expanded) as well.

    Attributes
    ----------
    side : {'inboard', 'outboard'}
    node_reading : {'primary', 'literal', 'mirror'}
        Reading of the pad node positions the mesh was built with
        (:func:`pad_model`, ``data/pad_node_readings.csv``).
    """

    side: str = "inboard"
    node_reading: str = "primary"

    def pad_coordinates(self):
        """Normalised (s, rho) of every node and the ear mask (see the class docstring)."""
        r, th, _ = self.mesh.cylindrical()
        s = (np.degrees(th) - 30.0) / 30.0
        face = self._layer("friction_face_layer")
        rc = 0.5 * (r[face].min() + r[face].max())
        h = 0.5 * (r[face].max() - r[face].min())
        return s, (r - rc) / h, np.abs(s) > 1 + 1e-9

    def _layer(self, layer):
        nodes = deck.pad_deck(self.side).nodes
        ids = nodes.index[(nodes["layer"] == layer) & nodes["in_elements"]]
        return np.isin(self.mesh.node_ids, ids.to_numpy())

    def face_mask(self) -> np.ndarray:
        """Mask of the friction-face nodes (the 53 nodes in contact with the disc)."""
        return self._layer("friction_face_layer")

    def shape_features(self, shapes, rule=None) -> pd.DataFrame:
        """Label and the quantities of the label rule for free-set mode shapes (:func:`pad_shape_features`)."""
        return pad_shape_features(self, shapes, rule)

    def mode_features(self, fmin_hz: float = 1000.0, fmax_hz: float = 14000.0,
                      modes: Modes | None = None) -> pd.DataFrame:
        """:meth:`shape_features` of the band's modes (or of ``modes``), with ``freq_hz``, in frequency order."""
        m = self.modes(fmin_hz, fmax_hz) if modes is None else modes
        order = np.argsort(m.freq_hz, kind="stable")
        out = self.shape_features(m.shapes[:, order])
        out.insert(0, "freq_hz", m.freq_hz[order])
        return out

    def mode_labels(self, fmin_hz: float = 1000.0, fmax_hz: float = 14000.0) -> list[str]:
        """Labels (B<k>, T<k>, BE, TE, IP) of the band's modes, in frequency order."""
        return self.mode_features(fmin_hz, fmax_hz)["label"].tolist()

    def master_dofs(self):
        """The pad deck's master DOFs as ``[(node_ids, dof), ...]`` (only nodes in the model)."""
        md = deck.pad_deck(self.side).master_dofs
        present = set(self.mesh.node_ids.tolist())
        out = []
        for dof, grp in md.groupby("dof"):
            nodes = np.array([n for n in grp["node"].to_numpy() if n in present], np.int64)
            if nodes.size:
                out.append((nodes, dof.lower()))
        return out


def pad_mesh(side: str = "inboard", E_backplate_pa=None, E_friction_pa=None, nu=None,
             rho_backplate=None, rho_friction=None, supports: bool = False,
             node_reading: str = "primary") -> Mesh:
    """Brick mesh of a thesis pad from its deck (SUBPAD1 inboard / SUBPAD2 outboard).

    Elements whose deck node order has a negative Jacobian (the outboard pad is
    the mirror image of the inboard one, and some chamfer wedges) get their two
    faces swapped, which changes nothing but the orientation.  ``supports=True``
    adds the deck's support springs (UZ, 1.2 MN/m each, to ground).
    ``node_reading`` selects the node positions (see :func:`pad_model`); the
    other parameters are those of :func:`pad_model`.

    Raises
    ------
    ValueError
        If ``side`` or ``node_reading`` is not valid, or a material value is
        not positive.
    """
    d = deck.pad_deck(side, node_reading)
    mats = d.materials
    E = {2: E_backplate_pa, 3: E_friction_pa}
    R = {2: rho_backplate, 3: rho_friction}
    for m in (2, 3):
        E[m] = float(checks.reals("E_pa", mats.loc[m, "E_pa"] if E[m] is None else E[m], 0.0,
                                  unit="Pa", lo_open=True))
        R[m] = float(checks.reals("rho", mats.loc[m, "rho_kg_m3"] if R[m] is None else R[m], 0.0,
                                  unit="kg/m^3", lo_open=True))
    nu = poisson_ratio(float(mats["nu_ansys_default"].iloc[0]) if nu is None else nu)
    conn = d.connectivity.copy()
    flip = d.elements["orientation"].to_numpy() < 0
    conn[flip] = conn[flip][:, [4, 5, 6, 7, 0, 1, 2, 3]]
    used = np.unique(conn)
    mesh = Mesh(used, d.xyz(used))
    mat = d.elements["mat"].to_numpy()
    mesh.add_block("hex8", conn, ids=d.elements.index.to_numpy(), name=f"pad_{side}",
                   E=np.where(mat == 2, E[2], E[3]), nu=nu,
                   rho=np.where(mat == 2, R[2], R[3]))
    if supports:
        sp_ = d.springs[d.springs["role"].str.startswith("support")]
        mesh.add_block("spring_ground", sp_["pad_node"].to_numpy(), name=f"support_{side}",
                       dof="uz", k=sp_["stiffness_n_per_m"].to_numpy())
    return mesh


def pad_model(side: str = "inboard", E_backplate_pa=None, E_friction_pa=None, nu=None,
              rho_backplate=None, rho_friction=None, supports: bool = False,
              node_reading: str = "primary", *, allow_extreme: bool = False) -> PadModel:
    """A thesis pad (§4.4.1), free-free unless ``supports=True``.

    Parameters
    ----------
    side : {'inboard', 'outboard'}
    E_backplate_pa, E_friction_pa : float, optional
        Moduli (default deck: 207 GPa, 8 GPa).
    nu : float, optional
        Poisson ratio of both materials (default 0.3, the ANSYS default).
    rho_backplate, rho_friction : float, optional
        Densities (default deck: 7725, 2500 kg/m^3).
    supports : bool
        Add the deck's support springs (piston ring inboard, paw nodes outboard).
    node_reading : {'primary', 'literal', 'mirror'}
        Positions of the pad nodes that break the outline's mirror symmetry
        about theta = 30 deg (``data/pad_node_readings.csv``, applied to the base
        back-face node and every copy of it through the thickness, and to the
        outboard pad, node + 10000):

        * ``'primary'`` -- the node tables as stored: node 838 at theta = 57 deg,
          the mirror image of node 16 (copying slip of deck lines 3659 / 4008
          corrected; the printed 60 deg is node 848's, line 3657);
        * ``'literal'`` -- node 838 at the printed 60 deg;
        * ``'mirror'`` -- also 842 at 58.5 deg (printed 57.5, line 3663), 1042
          at r = 112 mm (printed 112.5, line 3677) and 1048 at 60.33 deg
          (printed 59, line 3683), the images of nodes 19, 2 and 5.

        :func:`pad_reading_moves` lists the nodes a reading moves.
    allow_extreme : bool
        Accept moduli outside 0.1-1000 GPa and densities outside
        500-25 000 kg/m^3 (:data:`squeal.io.checks.QUANTITIES`).

    Returns
    -------
    PadModel

    Raises
    ------
    TypeError
        A string, bool or None-in-a-list for a number; a non-bool ``supports``.
    ValueError
        If ``side`` or ``node_reading`` is not valid, a material value is
        not finite and positive, nu is outside (-1, 0.5), or a value is
        implausible (unit slip) without ``allow_extreme``.

    Examples
    --------
    >>> pad_model("inboard").natural_frequencies(1000.0, 6000.0).round(0)
    array([2619., 4613., 5757.])
    """
    checks.choice("side", side, sorted(deck.SIDES))
    checks.flag("supports", supports)
    ax = dict(allow_extreme=checks.flag("allow_extreme", allow_extreme), optional=True)
    for name, v in (("E_backplate_pa", E_backplate_pa), ("E_friction_pa", E_friction_pa)):
        checks.quantity("modulus", name, v, **ax)
    for name, v in (("rho_backplate", rho_backplate), ("rho_friction", rho_friction)):
        checks.quantity("density", name, v, **ax)
    mesh = pad_mesh(side, E_backplate_pa, E_friction_pa, nu, rho_backplate, rho_friction, supports,
                    node_reading)
    asm = assemble(mesh)
    return PadModel(f"pad_{side}", mesh, asm, asm.constrain([]), side=side, node_reading=node_reading)


def pad_reading_moves(side: str = "inboard", node_reading: str = "literal") -> pd.DataFrame:
    """The pad nodes ``node_reading`` moves away from the primary data, old and new (r, theta).

    A thin wrapper of :func:`squeal.io.deck.reading_moves` (deck lines 3659, 3663,
    3677, 3683 and their SUBPAD2 copies 4008, 4010, 4019, 4022).  Empty for
    ``'primary'``.

    Raises
    ------
    ValueError
        If ``side`` or ``node_reading`` is not valid.
    """
    return deck.reading_moves(side, node_reading)


def pad_model_backplate(backplate_m: float, side: str = "inboard", node_reading: str = "primary",
                        **kwargs) -> PadModel:
    """A pad with another backplate thickness (text of §4.4.1: 5 mm; decks: 4.75 mm).

    The deck's node positions through the thickness are mapped, measured from
    the back face along the pad normal, by d' = d t / t0 inside the backplate
    (0 <= d <= t0) and d' = d + (t - t0) in the friction material, t0 = 4.75 mm
    the deck's backplate, t = ``backplate_m``.  The friction layer keeps its
    12.5 mm and the mesh its topology; nodes behind the back face (support
    ground nodes) stay put.

    Parameters
    ----------
    backplate_m : float
        Backplate thickness (m), 1 mm ... 20 mm.
    side : {'inboard', 'outboard'}
    node_reading : {'primary', 'literal', 'mirror'}
        Pad node positions, as in :func:`pad_model` (deck lines 3659 / 4008 for
        node 838; ``data/pad_node_readings.csv``).
    **kwargs
        Passed to :func:`pad_mesh` (materials, ``supports``).

    Raises
    ------
    TypeError
        ``side`` is not a string.
    ValueError
        If ``backplate_m`` is out of range, or ``side`` or ``node_reading`` is
        not valid.
    """
    t = float(backplate_m)
    if not (np.isfinite(t) and 1e-3 <= t <= 2e-2):
        raise ValueError(f"backplate_m must lie in [0.001, 0.02] m, got {backplate_m!r}")
    checks.choice("side", side, sorted(deck.SIDES))
    z_back = deck.z_layout()[f"{side}_back"]
    mesh = pad_mesh(side, node_reading=node_reading, **kwargs)
    nodes = deck.pad_deck(side).nodes
    z_top = float(nodes.loc[nodes["layer"] == "backplate_top", "z_m"].iloc[0])
    t0 = abs(z_top - z_back)
    sgn = np.sign(z_top - z_back)
    d = sgn * (mesh.coords[:, 2] - z_back)
    d_new = np.where(d < 0, d, np.where(d <= t0 * (1 + 1e-9), d * t / t0, d + (t - t0)))
    mesh.coords = mesh.coords.copy()
    mesh.coords[:, 2] = z_back + sgn * d_new
    asm = assemble(mesh)
    return PadModel(f"pad_{side}", mesh, asm, asm.constrain([]), side=side, node_reading=node_reading)


# ----------------------------------------------------------------------------- refinement
