"""``squeal export disc|pad|coupled``: a model's mesh as an Abaqus/CalculiX deck or a VTU file.

Uses :func:`squeal.io.export.write_inp` (``*FREQUENCY`` step, the model's
boundary conditions and nodal frames) and :func:`squeal.io.export.write_vtu`
(meshio; optionally with the real mode shapes of the disc or a pad as point
data).  The coupled mesh holds the disc, both pads and their support and
abutment springs; the friction interface (unsymmetric) is not exported.
``--model brake.toml``: one's own brake or its parts (:mod:`squeal.cli.own`).
"""

from __future__ import annotations

from pathlib import Path

import click
import numpy as np

from squeal.cli.common import Band, info, package_errors, progress_bar
from squeal.cli.own import MODEL_OPTION, band_of, load, part_of
from squeal.fe.assembly import assemble, cylindrical_frames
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
@click.argument("model", type=click.Choice(("disc", "pad", "coupled")), required=False)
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
@MODEL_OPTION
@click.pass_context
@package_errors
def export(ctx, model, output, fmt, side, modes, band, n_modes, model_file):
    """Write the mesh of the disc, a pad or the coupled model (disc + pads + springs).

    Node and element numbers are the decks' (ANSYS) numbers; coordinates in m,
    moduli in Pa, densities in kg/m^3, spring stiffnesses in N/m.

    With --model FILE: your own brake (MODEL default coupled; a pad chosen by
    --side from the geometry); --modes then also works for the coupled brake
    (mu = 0).

    Example: squeal export disc -o disc.inp ; squeal export pad --modes -o pad.vtu
    """
    fmt = fmt or Path(output).suffix.lstrip(".").lower()
    if fmt not in ("inp", "vtu"):
        raise click.BadParameter(f"cannot tell the format from {output!r}: use a .inp or .vtu "
                                 "file name or --format", param_hint="--output")
    if model_file is not None:
        _export_own(ctx, model or "coupled", output, fmt, side, modes, band, n_modes, model_file)
        return
    if model is None:
        raise click.UsageError("missing argument MODEL (disc, pad or coupled), or give --model FILE")
    if modes and fmt != "vtu":
        raise click.BadParameter("mode shapes are exported to .vtu only", param_hint="--modes")
    if modes and model == "coupled" and model_file is None:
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
            m = coupled_model(form="full")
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


def _export_own(ctx, what, output, fmt, side, modes, band, n_modes, path):
    """``squeal export --model FILE``: the mesh (and modes) of a model file's brake or part."""
    with progress_bar(ctx, f"building the {what} model", total=2) as bar:
        mf = load(path)
        m = mf.build()
        if what == "coupled":
            mesh, system = m.mesh, m.system
            part = "brake"
        elif what == "disc":
            mesh = mf.disc.mesh
            system = assemble(mesh, frames=cylindrical_frames(mesh)).constrain(mf.disc.fixed_dofs())
            part = "disc"
        else:
            sides = m.pairs.groupby("pad")["side"].first()
            hit = [int(i) for i, s in sides.items() if s == side]
            if not hit:
                raise click.BadParameter(f"{path} has no pad on the {side} side (pads: "
                                         f"{dict(zip(mf.pad_names, sides))})", param_hint="--side")
            part = mf.pad_names[hit[0]]
            mesh = mf.pads[hit[0]].mesh
            system = assemble(mesh).constrain([])
        bar.step(f"writing {output}")
        n_shapes = 0
        if fmt == "inp":
            write_inp(output, mesh, fixed_list(system), frames=frame_dict(system.parent) or None,
                      n_modes=n_modes, band_hz=band, title=f"squeal export --model {path} {what}")
        elif modes:
            md = m.modes(*band_of(ctx, band, mf, (0.0, 10000.0))) if part == "brake" else part_of(
                mf, part, band_of(ctx, band, mf, (0.0, 10000.0)))
            md.write_vtu(str(output))
            n_shapes = md.freq_hz.size
        else:
            write_vtu(str(output), mesh)
        bar.step("done")
    info(ctx, f"wrote {output} ({fmt}: {mesh.n_nodes} nodes, "
              f"{sum(b.n_el for b in mesh.blocks)} elements"
              + (f", {n_shapes} mode shapes" if n_shapes else "") + ")")
