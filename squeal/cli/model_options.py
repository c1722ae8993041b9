"""Options of the coupled pad-disc model shared by ``squeal cea`` and ``squeal sweep``.

Each option maps to one keyword of :func:`squeal.thesis.coupled.coupled_model`
(units converted to SI); an option not given keeps the package's default (the
thesis's STABILITY deck), so the command line adds no defaults of its own.
"""

from __future__ import annotations

import click

from squeal.cli.common import GPA, MN
from squeal.thesis.forms import FORMS, form_from_alias

__all__ = ["model_options", "coupled_kwargs"]

_CHOICES = [
    ("--form", "form", FORMS,
     "Form of the structure: 'reduced' = the Guyan superelements as run (§7.2, default), "
     "'full' = every FE DOF."),
    ("--masters", "masters", ("deck", "all"),
     "Masters of the reduced model: the deck's (default) or every DOF."),
    ("--distribution", "distribution", ("thesis", "uniform", "trailing", "ch5"),
     "Contact stiffness distribution over the friction face (Ch 7 'thesis' default; §8.5 variants; "
     "'ch5' = our Ch 5 contact forces)."),
    ("--support-mode", "support_mode", ("total", "per_node"),
     "K_s is each pad's total support stiffness ('total', default) or per deck spring x 20."),
    ("--abutments", "abutments", ("both", "leading", "trailing", "none"),
     "Which ears carry abutment springs (default both)."),
    ("--abutment-nodes", "abutment_nodes", ("ear_end", "ear_outer"),
     "Abutment spring nodes (default ear_end, the reconstructed deck nodes)."),
    ("--pad-nodes", "pad_nodes", ("primary", "literal", "mirror"),
     "Pad node reading: 'primary' = node 838 at 57 deg (default), 'literal' = printed 60 deg."),
    ("--pad-friction-frame", "pad_friction_frame", ("literal", "tangential"),
     "Pad friction force along global Y ('literal', default) or e_theta."),
    ("--disc-points", "disc_points", ("deck", "beneath"),
     "Disc side of the interface pairs: the deck's node pairs ('deck', default at --pad-refine 1) "
     "or the disc point beneath each pad node ('beneath', default with refined pads)."),
]

_NUMBERS = [
    ("--abutment-stiffness", "abutment_stiffness", MN, "MN/m",
     "Abutment spring stiffness per node and direction, MN/m (default deck 1.2 MN/m)."),
    ("--disc-modulus", "disc_E_pa", GPA, "GPa", "Disc Young's modulus, GPa (default deck 120 GPa)."),
    ("--disc-density", "disc_rho", 1.0, "kg/m^3", "Disc density, kg/m^3 (default deck 7520 kg/m^3)."),
    ("--slot-depth", "slot_depth_m", 1e-3, "mm", "Depth of the disc slots, mm (default 5.5 mm, §8.8)."),
    ("--slot-rotation", "slot_rotation_deg", 1.0, "deg",
     "Rotation of the slotted disc, degrees, a multiple of 6 (default 0)."),
    ("--rigid-pads", "rigid_pads", 1.0, "FACTOR",
     "Multiply both pad moduli by FACTOR >= 1 (1000 = the 'rigid pads' of §8.6; default 1)."),
]


def model_options(fn):
    """Decorator adding the coupled-model options (keyword ``model`` dict of raw values)."""
    for flag, key, choices, text in reversed(_CHOICES):
        fn = click.option(flag, key, type=click.Choice(choices), default=None, help=text)(fn)
    fn = click.option("--components", "components", type=click.Choice(FORMS), default=None,
                      hidden=True, help="Deprecated name of --form.")(fn)
    fn = click.option("--disc-inplane", "disc_inplane", is_flag=True, default=None,
                      help="Keep the disc's in-plane DOFs and the disc-side friction (full model only).")(fn)
    fn = click.option("--disc-refine", "disc_refine", type=int, default=None, metavar="Q",
                      help="Refine the disc mesh: Q x the segments and rings (default 1 = the deck).")(fn)
    fn = click.option("--pad-refine", "pad_refine", type=int, default=None, metavar="P",
                      help="Refine the pads: each brick split P x P x P (default 1 = the deck).")(fn)
    fn = click.option("--slots", "slots", type=int, default=None,
                      help="Number of equispaced disc slots, 0 or a divisor of 60 (default 0, §8.8).")(fn)
    for flag, key, _, metavar, text in reversed(_NUMBERS):
        fn = click.option(flag, key, type=float, default=None, metavar=metavar, help=text)(fn)
    return fn


def coupled_kwargs(raw: dict) -> dict:
    """Keyword arguments of ``coupled_model`` (SI) from the raw option values (``None`` = default)."""
    out = {}
    scale = {key: f for _, key, f, _, _ in _NUMBERS}
    for key, value in raw.items():
        if value is None:
            continue
        out[key] = value * scale[key] if key in scale else value
    if "components" in out:             # --components: the deprecated name of --form
        out["form"] = form_from_alias(out.get("form"), out.pop("components"), stacklevel=2)
    return out


#: The option keys :func:`model_options` adds (to pop them from a command's keywords).
MODEL_KEYS = tuple(k for _, k, _, _ in _CHOICES) + tuple(k for _, k, _, _, _ in _NUMBERS) + (
    "disc_inplane", "slots", "disc_refine", "pad_refine", "components")
