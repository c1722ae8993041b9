"""The explorer's controls: their starting values and the ipywidgets that hold them."""

from __future__ import annotations

import ipywidgets as W
import numpy as np

from squeal.thesis.coupled import DISTRIBUTIONS
from squeal.thesis.forms import form_from_alias

__all__ = ["DEFAULTS", "make_controls", "start_values"]

#: Starting values of the controls (the Ch 7 baseline at K_c = 300 MN/m).
DEFAULTS = dict(mu=0.4, kc_mn=300.0, ks_mn=24.0, pad_modulus=1.0, distribution="thesis",
                form="reduced", friction="literal", locus="kc")


def start_values(values) -> dict:
    """The controls' starting values: :data:`DEFAULTS` updated by ``values``, checked.

    ``components`` is the deprecated name of ``form`` (a ``FutureWarning``).

    Raises
    ------
    ValueError
        A name that is not a control (the valid names listed).

    Examples
    --------
    >>> start_values({"kc_mn": 150.0})["kc_mn"], start_values({})["form"]
    (150.0, 'reduced')
    """
    values = dict(values)
    if "components" in values:          # the deprecated name of ``form``
        values["form"] = form_from_alias(values.get("form"), values.pop("components"), given=True)
    bad = sorted(set(values) - set(DEFAULTS))
    if bad:
        raise ValueError(f"unknown control(s) {bad}; valid: {sorted(DEFAULTS)}")
    return {**DEFAULTS, **values}


def make_controls(v) -> dict:
    """The input widgets by name, set to the values ``v`` (:func:`start_values`).

    ``mu``, ``kc`` (MN/m), ``ks`` (MN/m), ``pad_modulus``, ``distribution``,
    ``form``, ``friction``, ``locus`` and ``mode`` (its choices set by the explorer).

    Examples
    --------
    >>> c = make_controls(start_values({}))
    >>> c["kc"].value, c["form"].value
    (300.0, 'reduced')
    """
    st = dict(continuous_update=False, style={"description_width": "9em"},
              layout=W.Layout(width="340px"))
    return {
        "mu": W.FloatSlider(value=v["mu"], min=0.0, max=0.7, step=0.01, readout_format=".2f",
                            description="friction μ", **st),
        "kc": W.FloatSlider(value=v["kc_mn"], min=50.0, max=600.0, step=10.0,
                            readout_format=".0f", description="K_c (MN/m)", **st),
        "ks": W.FloatLogSlider(value=v["ks_mn"], base=10, min=np.log10(2.4), max=np.log10(240.0),
                               step=0.05, readout_format=".3g", description="K_s (MN/m)", **st),
        "pad_modulus": W.FloatSlider(value=v["pad_modulus"], min=0.5, max=1.5, step=0.1,
                                     readout_format=".1f", description="pad modulus ×", **st),
        "distribution": W.Dropdown(options=list(DISTRIBUTIONS), value=v["distribution"],
                                   description="distribution", style=st["style"]),
        "form": W.ToggleButtons(options=[("as run (reduced)", "reduced"), ("full FE", "full")],
                                value=v["form"], description="model form", style=st["style"]),
        "friction": W.ToggleButtons(options=[("global Y (deck)", "literal"),
                                             ("tangential", "tangential")],
                                    value=v["friction"], description="friction along",
                                    style=st["style"]),
        "locus": W.ToggleButtons(options=[("K_c", "kc"), ("μ", "mu")], value=v["locus"],
                                 description="root locus over", style=st["style"]),
        "mode": W.Dropdown(options=[("-", -1)], value=-1, description="mode",
                           style=st["style"], layout=W.Layout(width="420px")),
    }
