"""``--model brake.toml``: the commands on a brake of one's own (:mod:`squeal.brake.modelfile`).

``squeal modal|cea|sweep|export --model FILE`` read the model file and run on
that brake instead of the thesis's.  Values given on the command line
(``--kc``, ``--ks``, ``--mu``, ``--band``) replace the file's; the thesis
model's options (``--form``, ``--pad-refine``, ...) do not apply and
are refused.  A bad model file ends the command with one line on stderr and
exit status 2 (:func:`squeal.cli.common.package_errors`).
"""

from __future__ import annotations

from dataclasses import dataclass

import click
from click.core import ParameterSource

from squeal.brake.build import BrakeOptions
from squeal.brake.modal import part_modes
from squeal.brake.modelfile import ModelFile, read_model_file
from squeal.cli.common import MN

__all__ = ["MODEL_OPTION", "given", "load", "overrides", "refuse_thesis_options", "band_of",
           "part_of", "OwnKsPoint"]

#: The ``--model FILE`` option of the commands.
MODEL_OPTION = click.option(
    "--model", "model_file", type=click.Path(dir_okay=False), default=None, metavar="FILE",
    help="Run on your own brake: a TOML model file (disc, pads, K_c, K_s, mu; README 'A model "
         "file for the command line'). Values given here replace the file's.")


def given(ctx, name) -> bool:
    """True if option ``name`` was given on the command line (or the environment), not defaulted."""
    return ctx.get_parameter_source(name) in (ParameterSource.COMMANDLINE,
                                              ParameterSource.ENVIRONMENT)


def load(path) -> ModelFile:
    """The model file at ``path`` (:func:`squeal.brake.modelfile.read_model_file`)."""
    return read_model_file(path)


def overrides(ctx, **values) -> dict:
    """:func:`brake_model` keywords (SI) of the options given: ``kc``/``ks`` in MN/m, ``mu``."""
    out = {}
    for name, v in values.items():
        if given(ctx, name):
            out[name] = float(v) * (MN if name in ("kc", "ks") else 1.0)
    return out


def refuse_thesis_options(raw: dict):
    """Usage error if a thesis-model option (:mod:`squeal.cli.model_options`) was given with --model."""
    bad = sorted(k for k, v in raw.items() if v is not None)
    if bad:
        raise click.UsageError("options of the thesis model do not apply with --model: "
                               + ", ".join("--" + k.replace("_", "-") for k in bad))


def band_of(ctx, band, mf: ModelFile, default):
    """The band: ``--band`` if given, else the file's ``[analysis] band_hz``, else ``default``."""
    if given(ctx, "band") or mf.band_hz is None:
        return band if band is not None else default
    return mf.band_hz


def part_of(mf: ModelFile, name, band):
    """Real modes of part ``name`` ('disc' or a pad's name) of a model file, pads on their springs."""
    if name == "disc":
        return part_modes(mf.disc, *band)
    if name not in mf.pad_names:
        raise click.BadParameter(f"{name!r} is no part of {mf.path}: give brake, disc or one of "
                                 f"the pads {mf.pad_names}", param_hint="--part")
    d = BrakeOptions()
    springs = (mf.options.get("ks", d.ks), mf.options.get("abutment_stiffness", d.abutment_stiffness))
    return part_modes(mf.pads[mf.pad_names.index(name)], *band, springs=springs)


@dataclass(frozen=True)
class OwnKsPoint:
    """``ks [N/m] -> (s, V)``: complex modes of a model file's brake at one support stiffness.

    Picklable (process pools, dask): the file is read where the point runs.
    """

    path: str
    band_hz: tuple
    method: str = "direct"
    options: tuple = ()

    def __call__(self, ks):
        """Complex modes ``(s, V)`` at support stiffness ``ks`` (N/m)."""
        m = read_model_file(self.path).build(**dict(self.options), ks=ks)
        return m.complex_modes(self.band_hz[0], self.band_hz[1], self.method)
