"""The coupled model at one parameter set (:class:`CoupledModel`) and its builder :func:`coupled_model`."""

from __future__ import annotations

from dataclasses import replace

import pandas as pd

from squeal.brake.interface import unit_interface_matrices
from squeal.brake.model import BrakeModel
from squeal.fe.elements.interface import assemble_interface
from squeal.fe.refine import map_face_quantity
from squeal.io import checks, deck
from squeal.thesis.coupled.forces import interface_forces
from squeal.thesis.coupled.options import COMPONENTS, SIDES, CoupledOptions, deck_parameters
from squeal.thesis.coupled.reduction import model_space, reduction_of
from squeal.thesis.coupled.structure import Structure, component_of, structure_of
from squeal.thesis.forms import check_form, form_from_alias

__all__ = ["CoupledModel", "coupled_model", "clear_caches"]


def clear_caches(structures: bool = True) -> None:
    """Empty the caches of the coupled model: reductions and (``structures``) full structures.

    Models built afterwards rebuild what was cleared; models that exist keep
    theirs.  ``structures=False`` keeps the full structures and the deck
    parameters (e.g. to time the Guyan reduction alone).

    Examples
    --------
    >>> clear_caches()
    """
    reduction_of.cache_clear()
    if structures:
        structure_of.cache_clear()
        deck_parameters.cache_clear()


def _side_forces(st: Structure, side, distribution) -> pd.Series:
    """Nodal forces of one pad's friction face; mapped to the refined face (total kept)."""
    F = interface_forces(side, distribution)
    coarse, ref = st.refinements.get(side, (None, None))
    if ref is None:
        return F
    ids, v, _ = map_face_quantity(coarse, ref, deck.friction_face_nodes(side), F)
    return pd.Series(v, index=pd.Index(ids, name="node"), name="force_n")


def _pairs_with_forces(st: Structure, o: CoupledOptions) -> pd.DataFrame:
    forces = pd.concat([_side_forces(st, s, o.distribution) for s in SIDES])
    pairs = st.pairs.copy()
    pairs["force_n"] = forces.loc[pairs["pad_node"]].to_numpy()
    pairs["k_n_per_m"] = pairs["force_n"].to_numpy() / o.ftot * o.kc
    return pairs


class CoupledModel(BrakeModel):
    r"""The coupled disc + two pads system at one parameter set (full or Guyan-reduced).

    Parameters
    ----------
    options : CoupledOptions
        Checked here (:meth:`CoupledOptions.validate`).
    structure : object, optional
        A full structure from :func:`squeal.thesis.coupled.build_structure` to
        use instead of the cached one of ``options`` (its reduction is then
        not cached either); a verification seam.

    Raises
    ------
    TypeError, ValueError
        A bad option (:meth:`CoupledOptions.validate`).

    Attributes
    ----------
    options : CoupledOptions
    mesh : Mesh
        Disc, both pads and springs (ANSYS node numbers; deck z placement,
        see :func:`squeal.io.deck.z_layout`).
    system : squeal.fe.assembly.Constrained
        Free-DOF partition of the *full* structure (for the reduced model the
        eigenvectors are mapped to it by :meth:`expand`; use :meth:`index`,
        :meth:`nodal_field`, :meth:`dof_labels` for the model's own DOFs).
    pairs : DataFrame
        ``side, pair, disc_node, pad_node, force_n, k_n_per_m`` for the 106 elements.
    interface_dofs : ndarray (106, 4)
        Model DOFs (disc-y or -1, disc-z, pad-y, pad-z) of each pair; in the
        reduced model -1 also marks a slave DOF of a pair without contact force.
    K_struct, M : sparse (n, n)
        Structure stiffness (symmetric) and mass: the full matrices, or the
        superelements ``K_hat = T^T K_s T``, ``M_hat = T^T M T`` (eqs 4.7, 4.11).
    K_normal_unit, K_friction_unit : sparse (n, n)
        Interface parts at K_c = 1 N/m (with the distribution) and mu = 1.
    reduction : object or None
        The Guyan reduction (``masters``: full free-set index of each DOF,
        ``T``); None for the full model.
    added_masters : DataFrame
        ``component, node, dof`` of masters added to the deck's (loaded
        interface DOFs without a deck master, e.g. node 4824 for
        ``distribution='uniform'``); empty for the full model.
    """

    def __init__(self, options: CoupledOptions, structure=None):
        self.options = options.validate()
        st = structure_of(options.full_key()) if structure is None else structure
        self.mesh, self.system = st.mesh, st.system
        self.pairs = _pairs_with_forces(st, options)
        unit = self.pairs["force_n"].to_numpy() / options.ftot
        self._st = model_space(st, options, unit > 0, cached=structure is None)
        self.K_struct, self.M = self._st.K, self._st.M
        self.interface_dofs = self._st.dofs
        n, side = self.K_struct.shape[0], self.pairs["side"].to_numpy()
        self.interface_operators = self._st.G
        if self._st.G is None:
            self.K_normal_unit = assemble_interface(self.interface_dofs, unit, 0.0, side, n,
                                                    part="normal")
            self.K_friction_unit = assemble_interface(self.interface_dofs, unit, 1.0, side, n,
                                                      part="friction")
        else:
            self.K_normal_unit, self.K_friction_unit = unit_interface_matrices(self._st.G, unit,
                                                                               side)

    def grounded(self) -> bool:
        """Supports and abutments hold both pads (else the basis uses a static shift)."""
        o = self.options
        return o.ks > 0 and o.abutment_stiffness > 0 and o.abutments != "none"

    def __repr__(self):
        o = self.options
        return (f"CoupledModel(form={o.form!r}, n_dof={self.n_dof}, "
                f"kc={o.kc / 1e6:g} MN/m, ks={o.ks / 1e6:g} MN/m, mu={o.mu:g}, distribution="
                f"{o.distribution if isinstance(o.distribution, str) else 'custom'})")

    @property
    def reduction(self):
        """The Guyan reduction (None for the full model)."""
        return None if self.options.form == "full" else self._st

    @property
    def added_masters(self) -> pd.DataFrame:
        """Masters added beyond the deck's (a copy)."""
        return self._st.added.copy()

    def with_(self, **changes) -> "CoupledModel":
        """A model with some options changed (the structure is shared when it can be)."""
        if "components" in changes:
            changes["form"] = form_from_alias(changes.get("form"), changes.pop("components"),
                                              given=True)
        return CoupledModel(replace(self.options, **changes))

    def component_nodes(self) -> dict:
        """ANSYS node ids of ``'disc'``, ``'inboard'``, ``'outboard'`` (all mesh nodes)."""
        ids = self.mesh.node_ids
        comp = component_of(ids)
        return {c: ids[comp == c] for c in COMPONENTS}

def coupled_model(kc=350e6, ks=24e6, mu=0.4, **options) -> CoupledModel:
    """The thesis's coupled pad–disc system (Ch 7 baseline) or a variant of it.

    Parameters
    ----------
    kc : float
        Total contact stiffness K_c, N/m (deck KC = 350 MN/m; Ch 7 sweeps 50-600).
    ks : float
        Support stiffness K_s, N/m (24 MN/m baseline, §7.2).
    mu : float
        Friction coefficient, 0 <= mu < 1 (0.4, §7.2).
    form : {'reduced', 'full'}, optional
        'reduced' (default): the Guyan superelements on the deck masters, as
        run (§7.2); 'full': every FE DOF.
    masters : {'deck', 'all'}, optional
        Masters of the reduced form: the deck's (default) or every DOF.
    support_mode : {'total', 'per_node'}, optional
        'total' (default, primary reading): each pad's springs sum to ``ks``;
        'per_node': each deck spring ks/20, outboard total 1.5 ks.
    abutment_stiffness : float, optional
        N/m per node and direction (deck 1.2 MN/m).
    abutments : {'both', 'leading', 'trailing', 'none'}, optional
        Ears carrying abutment springs (default 'both').
    abutment_nodes : {'ear_end', 'ear_outer'}, optional
        The reconstructed deck nodes 1, 2 / 1040, 1042 (default) or 2, 3 / 1042, 1044.
    pad_nodes : {'primary', 'literal', 'mirror'}, optional
        Pad node reading: node 838 at 57 deg (default), at the printed 60 deg,
        or also 842, 1042, 1048 on the mirror pattern.
    distribution : {'thesis', 'uniform', 'trailing', 'ch5'} or Series or dict, optional
        Nodal forces behind the contact stiffness (default the Appendix II
        forces; :func:`interface_forces`).
    ftot : float, optional
        F_TOT of eq 3.3, N (deck 1734.9 N).
    rigid_pads : bool or float, optional
        True: both pad moduli x 1e3 (§8.6); a number >= 1: that factor (default False).
    disc_E_pa, disc_rho : float, optional
        Disc modulus (Pa) and density (kg/m^3) (default the deck's 120 GPa, 7520 kg/m^3).
    slots : int, optional
        Equispaced disc slots, 0 (default) or a divisor of 60 (§8.8).
    slot_depth_m : float, optional
        Slot depth, m, in [0, 10.2 mm) (default 5.5 mm, §8.8).
    slot_rotation_deg : float, optional
        Disc rotation relative to the pads, a multiple of 6 deg (default 0).
    pad_friction_frame : {'literal', 'tangential'}, optional
        Pad friction along global Y (default) or e_theta.
    disc_inplane : bool, optional
        Keep the disc's membrane DOFs and disc-side friction (full form only; default False).
    disc_refine : int, optional
        q, 1-8: q x the disc's segments and rings (default 1, the deck's mesh).
    pad_refine : int, optional
        p, 1-2: pad bricks split p x p x p (default 1).
    disc_points : {'deck', 'beneath'}, optional
        Node-to-node pairs (default for pad_refine=1) or the disc point beneath
        each pad node (default for pad_refine > 1).
    allow_extreme : bool, optional
        Accept implausible values (:data:`squeal.io.checks.QUANTITIES`; default False).
    components : str, optional
        Deprecated name of ``form`` (FutureWarning).

    Every option is a field of :class:`CoupledOptions` (more detail there
    and in the module docstring of :mod:`squeal.thesis.coupled`).

    Returns
    -------
    CoupledModel

    Raises
    ------
    TypeError
        For a string, None or bool where a number is expected (None for
        ``kc``, ``ks``, ``mu`` too: omit them for the defaults), a non-string
        option value.
    ValueError
        For NaN / inf, a negative stiffness, mu outside [0, 1), an unknown
        option or option value, ``disc_inplane=True`` with
        ``form='reduced'``, or an implausible value (K_c below 1 MN/m,
        probably MN/m given as N/m; see :data:`squeal.io.checks.QUANTITIES`)
        unless ``allow_extreme=True``.

    Examples
    --------
    >>> m = coupled_model(form="reduced")
    >>> m.n_dof
    794
    >>> s, V = m.complex_modes(2000.0, 11000.0)
    """
    bad = sorted(set(options) - set(CoupledOptions.__dataclass_fields__))
    if bad:
        raise ValueError(f"unknown option(s) {bad}; valid: {sorted(CoupledOptions.__dataclass_fields__)}")
    for name, v in (("kc", kc), ("ks", ks), ("mu", mu)):
        if v is None:          # no default here (in CoupledOptions None means the deck's value)
            checks.real(name, v)
    if "components" in options:
        options["form"] = form_from_alias(options.get("form"), options.pop("components"), given=True)
    if "form" in options:       # None is no default here either
        check_form(options["form"])
    return CoupledModel(CoupledOptions(kc=kc, ks=ks, mu=mu, **options))
