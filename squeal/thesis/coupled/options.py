"""Options of the coupled model (:class:`CoupledOptions`), their choice lists and the deck's defaults."""

from __future__ import annotations

from dataclasses import InitVar, dataclass
from functools import lru_cache
from types import MappingProxyType

import pandas as pd

from squeal.fe.refine import check_refine
from squeal.io import checks, deck
from squeal.thesis.forms import check_form, form_from_alias
from squeal.thesis.slotted import check_slots

__all__ = [
    "ftot_n",
    "deck_parameters",
    "SUPPORT_NODES_REFERENCE",
    "DISTRIBUTIONS",
    "COMPONENTS",
    "SIDES",
    "ABUTMENT_NODES",
    "FULL_FIELDS",
    "MAX_DISC_REFINE",
    "MAX_PAD_REFINE",
    "rigid_pad_factor",
    "CoupledOptions",
]


@lru_cache(maxsize=1)
def deck_parameters():
    """The STABILITY deck parameters by name (read on first use, not at import; a read-only mapping).

    Examples
    --------
    >>> float(deck_parameters()["KC"])
    350000000.0
    """
    return MappingProxyType(dict(deck.stability_parameters()))


def ftot_n() -> float:
    """Total force F_TOT of eq 3.3 in the STABILITY deck (line 4259), N.

    Examples
    --------
    >>> ftot_n()
    1734.9
    """
    return float(deck_parameters()["FTOT"])


#: Options whose default (None) is the STABILITY deck's value, read on first use.
_DECK_DEFAULTS = {"kc": "KC", "mu": "MU", "abutment_stiffness": "KA", "ftot": "FTOT"}
#: Number of inboard support springs: the deck ratio behind ``support_mode='per_node'``.
SUPPORT_NODES_REFERENCE = 20
#: Named contact-stiffness distributions (Ch 7 baseline and the Ch 8.5 variants).
DISTRIBUTIONS = ("thesis", "uniform", "trailing", "ch5")
#: The three components (substructures) of the coupled model, in DOF order.
COMPONENTS = ("disc", "inboard", "outboard")
SIDES = ("inboard", "outboard")
_ABUTMENTS = ("both", "leading", "trailing", "none")
_MASTERS = ("deck", "all")
_SUPPORT_MODES = ("total", "per_node")
_PAD_NODES = ("primary", "literal", "mirror")
#: Abutment spring nodes per ear (base numbers; +10000 outboard): the reconstruction R-AB
#: (``'ear_end'``: the two extreme-theta nodes of each ear) and the next pair along the
#: ear's end edge (``'ear_outer'``), a reading variant (Appendix II line 4534, §8.4).
ABUTMENT_NODES = {"ear_end": ((1, 2), (1040, 1042)), "ear_outer": ((2, 3), (1042, 1044))}
#: Factor on both pad moduli for ``rigid_pads=True`` (lowest flexible pad mode ~ 80 kHz).
_RIGID_FACTOR = 1e3
#: Options that define the full structure (K_s, M) -- the key of :func:`structure_of`.
FULL_FIELDS = ("ks", "support_mode", "abutment_stiffness", "abutments", "rigid_pads",
                "disc_E_pa", "disc_rho", "slots", "slot_depth_m", "slot_rotation_deg",
                "pad_friction_frame", "disc_inplane", "pad_nodes", "abutment_nodes",
                "disc_refine", "pad_refine", "disc_points")
#: Largest refinement factors: disc (node numbering 20010 + 100 k + 2 j holds 41 radial
#: stations, 480 segments), thesis pads (the deck's brick at node 19 / 1119 / 18 is not convex
#: in plane: its 3 x 3 x 3 sub-bricks fold, det J < 0).
MAX_DISC_REFINE, MAX_PAD_REFINE = 8, 2
_DISC_POINTS = ("deck", "beneath")


def rigid_pad_factor(rigid_pads) -> float:
    """Modulus factor for ``rigid_pads``: False -> 1, True -> 1e3, a number >= 1 as given.

    Examples
    --------
    >>> rigid_pad_factor(True)
    1000.0
    """
    if rigid_pads is False or rigid_pads is None:
        return 1.0
    if rigid_pads is True:
        return _RIGID_FACTOR
    return checks.real("rigid_pads (a bool or a modulus factor >= 1)", rigid_pads, 1.0)


@dataclass(frozen=True)
class CoupledOptions:
    """Every parameter of the coupled model (SI units), checked by :meth:`validate`.

    Built by :func:`squeal.thesis.coupled.coupled_model` (which documents the
    same options); ``None`` for ``kc``, ``mu``, ``abutment_stiffness`` and
    ``ftot`` means the STABILITY deck's value, read on first use.

    Parameters
    ----------
    kc : float, optional
        Total contact stiffness K_c, N/m (eq 3.3; deck KC = 350 MN/m).
    ks : float
        Support stiffness K_s, N/m (24 MN/m, §7.2); see ``support_mode``.
    mu : float, optional
        Friction coefficient, 0 <= mu < 1 (deck MU = 0.4).
    support_mode : {'total', 'per_node'}
        'total' (primary reading of §7.2 / §7.3.2): each pad's support springs
        sum to ``ks`` (inboard 20 springs of ks/20, outboard 30 of ks/30);
        'per_node' (labelled variant, the deck's spring count): every spring
        ks/20, outboard total 1.5 ks.
    abutment_stiffness : float, optional
        Abutment spring stiffness per node and direction (UX, UY), N/m (deck KA = 1.2 MN/m).
    abutments : {'both', 'leading', 'trailing', 'none'}
        Which ears carry abutment springs (§8.4).
    distribution : {'thesis', 'uniform', 'trailing', 'ch5'} or Series or dict
        Nodal forces F_i behind k_i = F_i K_c / F_TOT
        (:func:`squeal.thesis.coupled.interface_forces`): the Appendix II
        forces, their mean, their mirror image (§8.5), our Ch 5 contact
        solution, or forces by pad node (a Series, or ``{side: Series}``).
    ftot : float, optional
        F_TOT of eq 3.3, N (deck FTOT = 1734.9 N).
    rigid_pads : bool or float
        False: the deck's pad moduli; True: both moduli x 1e3 (§8.6, lowest
        flexible pad mode near 80 kHz); a number >= 1: that factor.
    disc_E_pa, disc_rho : float, optional
        Disc modulus (Pa) and density (kg/m^3); None: the deck's 120 GPa,
        7520 kg/m^3 (§8.7 materials).
    slots : int
        Equispaced disc slots, 0 or a divisor of 60 (§8.8; :mod:`squeal.thesis.slotted`).
    slot_depth_m : float
        Thickness removed by a slot, m, in [0, 10.2 mm) (5.5 mm, §8.8).
    slot_rotation_deg : float
        Rotation of the disc relative to the pads, deg, a multiple of 6.
    pad_friction_frame : {'literal', 'tangential'}
        Pad friction along global Y (the decks' unrotated friction-face
        nodes, primary) or along e_theta (a labelled variant).
    disc_inplane : bool
        Keep the disc's membrane DOFs and the disc-side friction row (``form='full'`` only).
    pad_nodes : {'primary', 'literal', 'mirror'}
        Pad node reading: node 838 at 57 deg (primary), at the printed 60 deg,
        or also 842, 1042, 1048 moved onto the mirror pattern
        (:func:`squeal.thesis.components.pad_mesh` ``node_reading``).
    abutment_nodes : {'ear_end', 'ear_outer'}
        Abutment spring nodes: the reconstructed deck nodes 1, 2 / 1040, 1042
        (rule R-AB, primary) or the next pair 2, 3 / 1042, 1044 (:data:`ABUTMENT_NODES`).
    form : {'reduced', 'full'}, optional
        'reduced' (None, the default): the Guyan superelements on the deck
        masters, as run (§7.2); 'full': every FE DOF (:mod:`squeal.thesis.forms`).
    masters : {'deck', 'all'}
        Masters of the reduced form: the deck's, or every DOF (T = I, a verification).
    disc_refine : int
        q, 1-8: q x the 60 segments and q x the 5 rings of the disc.
    pad_refine : int
        p, 1-2: each pad brick split p x p x p.
    disc_points : {'deck', 'beneath'}, optional
        Disc side of the interface pairs: the deck's node-to-node pairs
        (default for ``pad_refine=1``) or the interpolated disc point beneath
        each pad node (default, and needed, for ``pad_refine > 1``).
    allow_extreme : bool
        Accept values outside the plausible ranges of
        :data:`squeal.io.checks.QUANTITIES` (e.g. a K_c below 1 MN/m, a 'rigid'
        disc of 120 TPa); it changes no result.
    components : str, optional
        Deprecated name of ``form`` (FutureWarning); not stored.

    Examples
    --------
    >>> o = CoupledOptions(form="full", slots=6)
    >>> o.kc, o.form, o.disc_points
    (350000000.0, 'full', 'deck')
    """

    kc: float = None                    # deck KC (350 MN/m)
    ks: float = 24e6
    mu: float = None                    # deck MU (0.4)
    support_mode: str = "total"
    abutment_stiffness: float = None    # deck KA (1.2 MN/m)
    abutments: str = "both"
    distribution: object = "thesis"
    ftot: float = None                  # deck FTOT (1734.9 N)
    rigid_pads: object = False
    disc_E_pa: float | None = None
    disc_rho: float | None = None
    slots: int = 0
    slot_depth_m: float = 5.5e-3
    slot_rotation_deg: float = 0.0
    pad_friction_frame: str = "literal"
    disc_inplane: bool = False
    pad_nodes: str = "primary"
    abutment_nodes: str = "ear_end"
    form: str = None                    # 'reduced' (None): the as-run substructured model (§7.2)
    masters: str = "deck"
    disc_refine: int = 1                # q: q x the 60 segments and q x the 5 rings
    pad_refine: int = 1                 # p: each brick split p x p x p
    disc_points: str = None             # 'deck' (p = 1) / 'beneath' (needed for p > 1)
    allow_extreme: bool = False         # accept implausible values (squeal.io.checks.QUANTITIES)
    components: InitVar[str] = None     # deprecated name of ``form`` (FutureWarning)

    def __post_init__(self, components=None):
        object.__setattr__(self, "form", form_from_alias(self.form, components, stacklevel=4))
        for name, key in _DECK_DEFAULTS.items():
            if getattr(self, name) is None:
                object.__setattr__(self, name, float(deck_parameters()[key]))
        if self.disc_points is None:
            object.__setattr__(self, "disc_points", "deck" if self.pad_refine == 1 else "beneath")

    def full_key(self):
        """The options that define the full structure's K_s and M (key of the structure cache)."""
        return tuple(rigid_pad_factor(self.rigid_pads) if f == "rigid_pads" else getattr(self, f)
                     for f in FULL_FIELDS)

    def structural_key(self):
        """The options that change K_s or M (not kc, mu, distribution, ftot)."""
        return self.full_key() + (self.form, self.masters)

    def validate(self):
        """Check every option; returns ``self``, raises naming the bad one.

        ``TypeError`` for a wrong type (a string or None for a number), ``ValueError``
        for a value out of range or implausible (unless ``allow_extreme``).
        """
        ax = dict(allow_extreme=checks.flag("allow_extreme", self.allow_extreme))
        checks.quantity("contact_stiffness", "kc (total contact stiffness, N/m)", self.kc, **ax)
        checks.quantity("spring_stiffness", "ks (support stiffness, N/m)", self.ks, **ax)
        checks.quantity("spring_stiffness", "abutment_stiffness (N/m per node and direction)",
                        self.abutment_stiffness, **ax)
        checks.quantity("force", "ftot (total force of eq 3.3, N)", self.ftot, **ax)
        checks.quantity("friction", "mu (friction coefficient)", self.mu)
        checks.flag("disc_inplane", self.disc_inplane)
        checks.choice("support_mode", self.support_mode, _SUPPORT_MODES)
        checks.choice("abutments", self.abutments, _ABUTMENTS)
        checks.choice("pad_friction_frame", self.pad_friction_frame, ("literal", "tangential"))
        checks.choice("pad_nodes", self.pad_nodes, _PAD_NODES)
        checks.choice("abutment_nodes", self.abutment_nodes, tuple(ABUTMENT_NODES))
        if isinstance(self.distribution, str) and self.distribution not in DISTRIBUTIONS:
            raise ValueError(f"distribution must be one of {DISTRIBUTIONS} or forces by pad "
                             f"node, got {self.distribution!r}")
        if not isinstance(self.distribution, (str, pd.Series, dict)):
            raise TypeError(f"distribution must be one of {DISTRIBUTIONS} or forces by pad node "
                            f"(a pandas Series or a dict of them), got {self.distribution!r}")
        rigid_pad_factor(self.rigid_pads)
        checks.quantity("modulus", "disc_E_pa", self.disc_E_pa, optional=True, **ax)
        checks.quantity("density", "disc_rho", self.disc_rho, optional=True, **ax)
        self._validate_slots()
        self._validate_form()
        self._validate_refine()
        return self

    def _validate_refine(self):
        check_refine("disc_refine", self.disc_refine, MAX_DISC_REFINE)
        check_refine("pad_refine", self.pad_refine, MAX_PAD_REFINE)
        checks.choice("disc_points", self.disc_points, _DISC_POINTS)
        if self.pad_refine > 1 and self.disc_points == "deck":
            raise ValueError("disc_points='deck' (the deck's node-to-node pairs) needs "
                             "pad_refine=1: the new friction-face nodes have no deck partner; "
                             "use disc_points='beneath'")

    def _validate_slots(self):
        check_slots(self.slots, self.slot_depth_m, self.slot_rotation_deg)

    def _validate_form(self):
        check_form(self.form)
        checks.choice("masters", self.masters, _MASTERS)
        if self.form == "full" and self.masters != "deck":
            raise ValueError(f"masters={self.masters!r} needs form='reduced' "
                             "(the full model has no masters)")
        if self.form == "reduced" and self.disc_inplane:
            raise ValueError("disc_inplane=True needs form='full': the SUBDISC masters "
                             "are UZ only, so the reduced disc has no in-plane DOFs")
