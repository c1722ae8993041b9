"""``squeal export disc|pad|coupled``: a model's mesh as an Abaqus/CalculiX deck or a VTU file.

Uses :func:`squeal.io.export.write_inp` (``*FREQUENCY`` step, the model's
boundary conditions and nodal frames) and :func:`squeal.io.export.write_vtu`
(meshio; optionally with the real mode shapes of the disc or a pad as point
data).  The coupled mesh holds the disc, both pads and their support and
abutment springs; the friction interface (unsymmetric) is not exported.
"""

from __future__ import annotations

from pathlib import Path

import click
import numpy as np

from squeal.cli.common import Band, info, package_errors, progress_bar
from squeal.io.export import mode_point_data, write_inp, write_vtu
from squeal.thesis.components import disc_model, pad_model
from squeal.thesis.coupled import coupled_model

__all__ = ["export", "fixed_list", "frame_dict"]


def fixed_list(system):
    """``[(node_ids, (dof,)), ...]`` of the DOFs a constrained system fixed (``system.fixed``)."""
    node, dof = system.parent.dofs.labels()
    fixed = np.asarray(system.fixed, np.int64)
    return [(node[fixed][dof[fixed] == d], (d,)) for d in np.unique(dof[fixed])]


def frame_dict(assembly):
    """``{node id: 3x3}`` of the rotated nodal frames of an assembly (identity frames left out)."""
    F = assembly.frames
    rotated = np.abs(F - np.eye(3)).max(axis=(1, 2)) > 0
    return {int(i): F[k] for k, i in zip(np.flatnonzero(rotated), assembly.mesh.node_ids[rotated])}


@click.command()
@click.argument("model", type=click.Choice(("disc", "pad", "coupled")))
@click.option("-o", "--output", type=click.Path(dir_okay=False, writable=True), required=True,
              help="Output file: .inp (Abaqus/CalculiX deck) or .vtu (VTK unstructured grid).")
@click.option("--format", "fmt", type=click.Choice(("inp", "vtu")), default=None,
              help="File format (default: from the suffix of --output).")
@click.option("--side", type=click.Choice(("inboard", "outboard")), default="inboard",
              show_default=True, help="Which pad (MODEL pad only).")
@click.option("--modes", is_flag=True,
              help="VTU: add the real mode shapes in --band as point data mode_1, mode_2, ... "
                   "(global translations, m, mass-normalised; disc and pad only).")
@click.option("--band", type=Band(), default=None,
              help="Frequency band LO:HI, Hz: of --modes (default 0:14000 disc, 1000:14000 pad) "
                   "and of the *FREQUENCY step of an .inp.")
@click.option("--n-modes", type=int, default=20, show_default=True,
              help=".inp: number of eigenfrequencies the *FREQUENCY step asks for.")
@click.pass_context
@package_errors
def export(ctx, model, output, fmt, side, modes, band, n_modes):
    """Write the mesh of the disc, a pad or the coupled model (disc + pads + springs).

    Node and element numbers are the decks' (ANSYS) numbers; coordinates in m,
    moduli in Pa, densities in kg/m^3, spring stiffnesses in N/m.

    Example: squeal export disc -o disc.inp ; squeal export pad --modes -o pad.vtu
    """
    fmt = fmt or Path(output).suffix.lstrip(".").lower()
    if fmt not in ("inp", "vtu"):
        raise click.BadParameter(f"cannot tell the format from {output!r}: use a .inp or .vtu "
                                 "file name or --format", param_hint="--output")
    if modes and (fmt != "vtu" or model == "coupled"):
        raise click.BadParameter("mode shapes are exported to .vtu for the disc or a pad only",
                                 param_hint="--modes")
    with progress_bar(ctx, f"building the {model} model", total=2) as bar:
        if model == "disc":
            m = disc_model()
            mesh, assembly, system = m.mesh, m.assembly, m.system
        elif model == "pad":
            m = pad_model(side)
            mesh, assembly, system = m.mesh, m.assembly, m.system
        else:
            m = coupled_model(components="full")
            mesh, system = m.mesh, m.system
            assembly = system.parent
        bar.step(f"writing {output}")
        if fmt == "inp":
            write_inp(output, mesh, fixed_list(system), frames=frame_dict(assembly) or None,
                      n_modes=n_modes, band_hz=band, title=f"squeal export {model}")
        else:
            pdata = None
            if modes:
                lo, hi = band or ((0.0, 14000.0) if model == "disc" else (1000.0, 14000.0))
                md = m.modes(lo, hi)
                k = np.argsort(md.freq_hz, kind="stable")
                pdata = mode_point_data(assembly, system.expand(md.shapes[:, k]))
            write_vtu(str(output), mesh, pdata)
        bar.step("done")
    info(ctx, f"wrote {output} ({fmt}: {mesh.n_nodes} nodes, "
              f"{sum(b.n_el for b in mesh.blocks)} elements"
              + (f", {len(pdata)} mode shapes" if fmt == "vtu" and pdata else "") + ")")
