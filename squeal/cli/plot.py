r"""Root-locus figure of a sweep table (``squeal sweep --png``).

Left: every eigenvalue as :math:`\sigma/2\pi` (the thesis's real part, 1/s)
against frequency (kHz), coloured by the swept parameter, unstable ones
ringed.  Right: the growth rate :math:`\sigma` (1/s) of each tracked branch
against the parameter; branches unstable somewhere in colour, the others grey.
Drawn on a :class:`matplotlib.figure.Figure` (no pyplot, no backend change).
"""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

__all__ = ["root_locus_figure"]


def root_locus_figure(table, param_col: str, param_label: str) -> Figure:
    """The two-panel root-locus figure of a ``squeal sweep`` table.

    Parameters
    ----------
    table : DataFrame
        Columns ``param_col, branch, f_hz, sigma_per_s, sigma_2pi_per_s, unstable``.
    param_col : str
        The swept parameter's column.
    param_label : str
        Its axis label (with units).

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig = Figure(figsize=(11, 4.5), layout="constrained")
    ax1, ax2 = fig.subplots(1, 2)
    p = table[param_col].to_numpy(float)
    sc = ax1.scatter(table["f_hz"] / 1e3, table["sigma_2pi_per_s"], c=p, s=10, cmap="viridis")
    u = table["unstable"].to_numpy(bool)
    ax1.scatter(table["f_hz"][u] / 1e3, table["sigma_2pi_per_s"][u], s=40, facecolors="none",
                edgecolors="crimson", linewidths=0.8, label="unstable")
    ax1.axhline(0.0, color="k", lw=0.5)
    ax1.set_xlabel("frequency f (kHz)")
    ax1.set_ylabel(r"real part $\sigma/2\pi$ (1/s)")
    ax1.set_title("root loci")
    if u.any():
        ax1.legend(loc="upper left", fontsize=8)
    fig.colorbar(sc, ax=ax1, label=param_label)
    unstable_branches = set(table.loc[u, "branch"])
    for b, g in table.groupby("branch"):
        g = g.sort_values(param_col)
        if b in unstable_branches:
            f = float(np.median(g["f_hz"]))
            ax2.plot(g[param_col], g["sigma_per_s"], "o-", ms=3, lw=1.2,
                     label=f"branch {int(b)} ({f / 1e3:.2f} kHz)")
        else:
            ax2.plot(g[param_col], g["sigma_per_s"], "-", color="0.8", lw=0.6)
    ax2.axhline(0.0, color="k", lw=0.5)
    ax2.set_xlabel(param_label)
    ax2.set_ylabel(r"growth rate $\sigma$ (1/s)")
    ax2.set_title("real part by tracked branch")
    if unstable_branches:
        ax2.legend(fontsize=7, loc="upper left")
    return fig
