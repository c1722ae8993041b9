"""``squeal contact``: frictional contact forces of a thesis pad on the rigid disc face (thesis Ch 5).

Calls :func:`squeal.thesis.pad_contact.thesis_pad_contact` (the exact
unilateral frictional contact of :func:`squeal.solve.lcp.solve_contact`) and
writes one row per friction-face node.
"""

from __future__ import annotations

import click
import numpy as np
import pandas as pd

from squeal.cli.common import GPA, info, package_errors, progress_bar, write_table
from squeal.thesis.pad_contact import thesis_pad_contact

__all__ = ["contact"]


@click.command()
@click.option("--side", type=click.Choice(("inboard", "outboard")), default="inboard",
              show_default=True, help="Inboard pad (piston load) or outboard pad (paw load), §5.2.3.")
@click.option("--mu", type=float, default=0.4, show_default=True, metavar="[-]",
              help="Sliding friction coefficient, dimensionless (thesis 0 and 0.4).")
@click.option("--pressure", type=float, default=10.0, show_default=True, metavar="bar",
              help="Line pressure, bar (thesis 1-10 bar); total load = pressure x piston area.")
@click.option("--abutment", type=click.Choice(("leading", "trailing", "both")), default="both",
              show_default=True, help="Ears restrained radially and circumferentially (§5.4.3).")
@click.option("--friction-modulus", type=float, default=8.0, show_default=True, metavar="GPa",
              help="Young's modulus of the friction material, GPa (§5.4.4).")
@click.option("-o", "--output", type=click.Path(dir_okay=False, writable=True), default=None,
              help="CSV file (default: stdout).")
@click.pass_context
@package_errors
def contact(ctx, side, mu, pressure, abutment, friction_modulus, output):
    """Nodal contact forces of a pad pressed on the disc (Ch 5).

    Writes one row per friction-face node: node (ANSYS number), r_mm (mm),
    theta_deg (degrees), in_contact, normal_force_n (N), friction_fx_n and
    friction_fy_n (N, global x, y), gap_um (final gap to the disc face, um).  A
    one-line summary (nodes in contact, total and peak force) goes to stderr.

    Example: squeal contact --side inboard --mu 0.4 --pressure 10
    """
    with progress_bar(ctx, f"contact of the {side} pad", total=1) as bar:
        r = thesis_pad_contact(side, mu=mu, pressure_bar=pressure, abutment=abutment,
                               friction_modulus_pa=friction_modulus * GPA)
        bar.step("done")
    nodes = r.normal_forces.index.to_numpy()
    tang = np.asarray(r.result.tangential_forces, float).reshape(nodes.size, -1)
    table = pd.DataFrame({
        "node": nodes,
        "r_mm": r.r_m.to_numpy() * 1e3,
        "theta_deg": r.theta_deg.to_numpy(),
        "in_contact": r.in_contact.to_numpy(),
        "normal_force_n": r.normal_forces.to_numpy(),
        "friction_fx_n": tang[:, 0],
        "friction_fy_n": tang[:, 1] if tang.shape[1] > 1 else 0.0,
        "gap_um": np.asarray(r.result.gaps, float) * 1e6,
    })
    write_table(table, output)
    info(ctx, f"{side} pad, mu = {mu:g}, {pressure:g} bar: {r.n_contact} of {nodes.size} nodes in "
              f"contact, total {r.normal_forces.sum():.1f} N (applied {r.applied_load:.1f} N), "
              f"peak {r.normal_forces.max():.1f} N at node {int(r.normal_forces.idxmax())}")
