r"""``squeal cea``: complex eigenvalues of the coupled pad-disc model at one point (thesis Ch 7).

Solves :math:`(s^2 M + K_s + K_c (\hat K_n + \mu \hat K_\mu)) v = 0` in a band with
:meth:`squeal.thesis.coupled.CoupledModel.complex_modes` and prints one row per
mode: :math:`\sigma` (1/s), f (Hz), :math:`\sigma/2\pi` (the ANSYS real part the
thesis prints), damping ratio and whether the mode is unstable
(:func:`squeal.solve.cea.is_unstable`).
"""

from __future__ import annotations

import click
import numpy as np
import pandas as pd

from squeal.cli.common import MN, Band, package_errors, progress_bar, write_table
from squeal.cli.model_options import coupled_kwargs, model_options
from squeal.cli.own import MODEL_OPTION, band_of, load, overrides, refuse_thesis_options
from squeal.solve.cea import is_unstable
from squeal.solve.modal import TWO_PI
from squeal.thesis.coupled import coupled_model

__all__ = ["cea", "modes_table"]


def modes_table(s) -> pd.DataFrame:
    """One row per complex mode: ``mode, sigma_per_s, f_hz, sigma_2pi_per_s, zeta, unstable``."""
    s = np.asarray(s)
    return pd.DataFrame({
        "mode": np.arange(1, s.size + 1),
        "sigma_per_s": s.real,
        "f_hz": s.imag / TWO_PI,
        "sigma_2pi_per_s": s.real / TWO_PI,
        "zeta": -s.real / np.maximum(np.abs(s), 1e-300),
        "unstable": is_unstable(s),
    })


@click.command()
@click.option("--kc", type=float, default=350.0, show_default=True, metavar="MN/m",
              help="Total contact stiffness K_c, MN/m (deck KC; Ch 7 sweeps 50-600 MN/m).")
@click.option("--ks", type=float, default=24.0, show_default=True, metavar="MN/m",
              help="Support stiffness K_s per pad, MN/m (§7.2).")
@click.option("--mu", type=float, default=0.4, show_default=True, metavar="[-]",
              help="Friction coefficient mu, dimensionless (§7.2).")
@click.option("--method", type=click.Choice(("direct", "projected")), default="direct",
              show_default=True,
              help="Eigen-solver: 'direct' sparse shift-invert on the model's matrices, or "
                   "'projected' on the component-mode basis.")
@click.option("--band", type=Band(), default="2000:11000", show_default=True,
              help="Frequency band LO:HI, Hz (the STABILITY deck's MODOPT band).")
@model_options
@MODEL_OPTION
@click.option("-o", "--output", type=click.Path(dir_okay=False, writable=True), default=None,
              help="CSV file (default: stdout).")
@click.pass_context
@package_errors
def cea(ctx, kc, ks, mu, method, band, model_file, output, **model):
    """Complex eigenvalues of the coupled model at one K_c, K_s, mu.

    Writes a CSV of the modes in the band: mode, sigma_per_s (growth rate,
    1/s), f_hz (Hz), sigma_2pi_per_s (sigma/2pi, 1/s: the real part as the
    thesis prints it), zeta (damping ratio, -sigma/|s|), unstable.

    With --model FILE: your own brake (K_c, K_s, mu and the band from the
    file unless given here).

    Example: squeal cea --kc 350 --ks 24 --mu 0.4 --method projected
    """
    if model_file is not None:
        refuse_thesis_options(model)
        with progress_bar(ctx, "building the model", total=2) as bar:
            mf = load(model_file)
            m = mf.build(**overrides(ctx, kc=kc, ks=ks, mu=mu))
            band = band_of(ctx, band, mf, band)
            bar.step(f"solving ({method}, {m.n_dof} DOFs)")
            s, _ = m.complex_modes(band[0], band[1], method)
            bar.step("done")
        write_table(modes_table(s), output)
        return
    with progress_bar(ctx, "building the coupled model", total=2) as bar:
        m = coupled_model(kc=kc * MN, ks=ks * MN, mu=mu, **coupled_kwargs(model))
        bar.step(f"solving ({method}, {m.n_dof} DOFs)")
        s, _ = m.complex_modes(band[0], band[1], method)
        bar.step("done")
    write_table(modes_table(s), output)
