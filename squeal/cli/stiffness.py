"""``squeal stiffness``: total pad-disc contact stiffness K_c against line pressure (thesis Ch 6).

Greenwood-Williamson stiffness of the thesis's baseline interface
(:func:`squeal.thesis.interface_stiffness.thesis_contact_stiffness`: Table 6.1
roughness, the printed Omega of §6.4.4, 173.49 N per bar), or of the interface
with the bandwidths from the materials (``--omega reconstructed`` / ``eq6.30``,
:func:`squeal.thesis.interface_stiffness.thesis_interface`).
"""

from __future__ import annotations

import click
import pandas as pd

from squeal.cli.common import MN, Values, package_errors, write_table
from squeal.thesis.interface_stiffness import (
    OMEGA_RULES,
    line_force,
    thesis_contact_stiffness,
    thesis_interface,
)

__all__ = ["stiffness"]


@click.command()
@click.option("--pressure", type=Values("bar"), default="10", show_default=True,
              help="Line pressure, bar: one value, A,B,C or START:STOP:COUNT (e.g. 1:10:10).")
@click.option("--omega", type=click.Choice(OMEGA_RULES), default="table", show_default=True,
              help="Surface bandwidths: the printed Omega ('table'), from the materials "
                   "('reconstructed') or by eq 6.30 as printed ('eq6.30').")
@click.option("-o", "--output", type=click.Path(dir_okay=False, writable=True), default=None,
              help="CSV file (default: stdout).")
@package_errors
def stiffness(pressure, omega, output):
    """Contact stiffness K_c (MN/m) of the pad-disc interface at line pressures (bar), Ch 6.

    Writes pressure_bar (bar), load_n (total pad load, N) and kc_mn_per_m (MN/m).

    Example: squeal stiffness --pressure 1:10:10
    """
    if omega == "table":
        k = thesis_contact_stiffness(pressure)
    else:
        k = thesis_interface(omega).stiffness(line_force(pressure))
    write_table(pd.DataFrame({"pressure_bar": pressure, "load_n": line_force(pressure),
                              "kc_mn_per_m": k / MN}), output)
