"""``squeal modal disc|pad``: natural frequencies of the thesis disc or a pad, classified (thesis Ch 4).

``squeal modal --model brake.toml [--part brake|disc|PAD]``: the real modes of
one's own brake (:mod:`squeal.cli.own`, :mod:`squeal.brake.modal`).

Disc modes are classified by nodal diameters and circles
(:meth:`squeal.thesis.components.DiscModel.classify`); pad modes get the §4.4.2
labels (B<k> bending, T<k> twisting, BE/TE ear modes, IP in-plane;
:meth:`squeal.thesis.components.PadModel.mode_features`).
"""

from __future__ import annotations

import click
import numpy as np
import pandas as pd

from squeal.cli.common import GPA, Band, info, package_errors, progress_bar, write_table
from squeal.cli.own import MODEL_OPTION, band_of, given, load, part_of
from squeal.thesis.components import disc_model, pad_model

__all__ = ["modal"]

_OUT = click.option("-o", "--output", type=click.Path(dir_okay=False, writable=True), default=None,
                    help="CSV file (default: stdout).")
_REDUCED = click.option("--reduced", is_flag=True,
                        help="Guyan-reduced model on the deck's master DOFs (§4.2.2) instead of the "
                             "full FE model.")


@click.group(invoke_without_command=True)
@MODEL_OPTION
@click.option("--part", default="brake", show_default=True, metavar="NAME",
              help="With --model: 'brake' (the coupled brake at mu = 0), 'disc' or a pad's name "
                   "(on its support and abutment springs).")
@click.option("--band", type=Band(), default=None,
              help="With --model: frequency band LO:HI, Hz (default the file's [analysis] band_hz, "
                   "else 0:10000).")
@click.option("--vtu", type=click.Path(dir_okay=False, writable=True), default=None,
              help="With --model: also write the mode shapes to this VTU file (ParaView).")
@_OUT
@click.pass_context
@package_errors
def modal(ctx, model_file, part, band, vtu, output):
    """Natural frequencies (Hz) of the disc or a pad, with mode classification (Ch 4).

    With --model FILE (no subcommand): the real modes of your own brake at
    mu = 0, of its disc or of a pad. Columns: mode, f_hz (Hz), nodal_diameters,
    nodal_circles, plane (in-plane / out-of-plane), dominance and, for the
    brake, disc_mass_share.

    Example: squeal modal --model brake.toml --part disc
    """
    if ctx.invoked_subcommand is not None:
        if model_file or vtu or band is not None or output or given(ctx, "part"):
            raise click.UsageError("--model, --part, --band, --vtu and -o of 'squeal modal' go "
                                   "without a subcommand (disc, pad: the thesis's parts)")
        return
    if model_file is None:
        raise click.UsageError("give a subcommand (disc, pad: the thesis's parts) or --model FILE")
    with progress_bar(ctx, "reading the model file", total=2) as bar:
        mf = load(model_file)
        band = band_of(ctx, band, mf, (0.0, 10000.0))
        bar.step(f"solving ({part})")
        modes = mf.build().modes(*band) if part == "brake" else part_of(mf, part, band)
        bar.step("done")
    if vtu:
        modes.write_vtu(vtu)
        info(ctx, f"wrote {vtu} ({modes.freq_hz.size} mode shapes)")
    write_table(modes.table, output)


def _gpa(x):
    return None if x is None else x * GPA


@modal.command()
@click.option("--band", type=Band(), default="0:14000", show_default=True,
              help="Frequency band LO:HI, Hz.")
@click.option("--inner-edge", type=click.Choice(("pinned", "clamped")), default="pinned",
              show_default=True, help="Inner periphery: translations fixed (deck) or also rotations.")
@click.option("--segments", type=int, default=60, show_default=True,
              help="Elements around the circumference (60 = the thesis's 6 degrees).")
@click.option("--modulus", type=float, default=None, metavar="GPa",
              help="Young's modulus, GPa (default deck 120 GPa).")
@click.option("--density", type=float, default=None, metavar="kg/m^3",
              help="Density, kg/m^3 (default deck 7520 kg/m^3).")
@click.option("--poisson", type=float, default=None, metavar="[-]",
              help="Poisson ratio, dimensionless (default 0.3, the ANSYS default).")
@_REDUCED
@_OUT
@click.pass_context
@package_errors
def disc(ctx, band, inner_edge, segments, modulus, density, poisson, reduced, output):
    """Disc modes in a band, classified by nodal diameters and circles.

    Columns: mode, f_hz (Hz), order (nodal diameters, -1 unclassified),
    nodal_circles, dominance and transverse (shares, 0-1).

    Example: squeal modal disc --band 0:5000
    """
    with progress_bar(ctx, "building the disc model", total=2) as bar:
        d = disc_model(n_segments=segments, E_pa=_gpa(modulus), nu=poisson, rho=density,
                       inner_edge=inner_edge)
        bar.step("solving")
        m = d.guyan_modes(d.master_dofs(), *band) if reduced else d.modes(*band)
        c = d.classify_shapes(m.shapes)
        bar.step("done")
    k = np.argsort(m.freq_hz, kind="stable")
    write_table(pd.DataFrame({"mode": np.arange(1, k.size + 1), "f_hz": m.freq_hz[k],
                              "order": c.order[k], "nodal_circles": c.nodal_circles[k],
                              "dominance": c.dominance[k], "transverse": c.transverse[k]}), output)


@modal.command()
@click.option("--side", type=click.Choice(("inboard", "outboard")), default="inboard",
              show_default=True, help="Which pad (SUBPAD1 inboard, SUBPAD2 outboard).")
@click.option("--band", type=Band(), default="1000:14000", show_default=True,
              help="Frequency band LO:HI, Hz.")
@click.option("--node-reading", type=click.Choice(("primary", "literal", "mirror")),
              default="primary", show_default=True,
              help="Pad node positions: 'primary' = node 838 at 57 deg, 'literal' = printed 60 deg.")
@click.option("--supports", is_flag=True, help="Add the deck's support springs (free-free otherwise).")
@click.option("--backplate-modulus", type=float, default=None, metavar="GPa",
              help="Backplate Young's modulus, GPa (default deck 207 GPa).")
@click.option("--friction-modulus", type=float, default=None, metavar="GPa",
              help="Friction material Young's modulus, GPa (default deck 8 GPa).")
@_REDUCED
@_OUT
@click.pass_context
@package_errors
def pad(ctx, side, band, node_reading, supports, backplate_modulus, friction_modulus, reduced,
        output):
    """Pad modes in a band, labelled as in §4.4.2.

    Columns: mode, f_hz (Hz), label (B<k> bending, T<k> twisting, BE/TE ear,
    IP in-plane) and the shape features behind it (shares 0-1, sign-change counts).

    Example: squeal modal pad --side outboard --band 1000:14000
    """
    with progress_bar(ctx, f"building the {side} pad model", total=2) as bar:
        p = pad_model(side, E_backplate_pa=_gpa(backplate_modulus),
                      E_friction_pa=_gpa(friction_modulus), supports=supports,
                      node_reading=node_reading)
        bar.step("solving")
        m = p.guyan_modes(p.master_dofs(), *band) if reduced else None
        feat = p.mode_features(*band, modes=m)
        bar.step("done")
    feat = feat.rename(columns={"freq_hz": "f_hz"})
    feat.insert(0, "mode", np.arange(1, len(feat) + 1))
    write_table(feat, output)
