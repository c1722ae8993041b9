"""Nodal forces F_i that set the contact stiffness k_i = F_i K_c / F_TOT (eq 3.3) of each pad."""

from __future__ import annotations

import numpy as np
import pandas as pd

from squeal.io import checks, deck
from squeal.thesis.coupled.options import DISTRIBUTIONS, SIDES
from squeal.thesis.pad_contact import ch5_force_distribution

__all__ = ["interface_forces"]


def _mirror_map(side):
    """Pad node -> its mirror about the pad centreline (theta = 30 deg), by grid position."""
    nodes = deck.friction_face_nodes(side)
    base = nodes - (10000 if side == "outboard" else 0)
    lead = sorted(n for n in base if n < 4020)
    trail = sorted(n for n in base if n > 4830)
    m = {}
    for a, b in zip(lead, trail):                       # edge rows 0 <-> 10, same slot
        m[a], m[b] = b, a
    for n in base:
        if 4020 < n <= 4830:                            # 40jm: row j (6..54 deg) <-> 8 - j
            j, slot = (n - 4000) // 100, n % 100
            m[n] = 4000 + 100 * (8 - j) + slot
    off = 10000 if side == "outboard" else 0
    return {k + off: v + off for k, v in m.items()}


def interface_forces(side, distribution="thesis") -> pd.Series:
    """Nodal forces F_i (N) of one pad that set the contact stiffness k_i = F_i K_c / F_TOT.

    Parameters
    ----------
    side : {'inboard', 'outboard'}
    distribution : str or pandas.Series or dict
        ``'thesis'``: Appendix II F(201..253) / F(301..353) (lines 4279-4443);
        ``'uniform'``: their sum shared equally by the 53 nodes (§8.5);
        ``'trailing'``: the thesis forces mirrored about the pad centreline
        (theta = 30 deg, grid rows k <-> 10 - k; §8.5);
        ``'ch5'``: our Chapter 5 contact solution (mu = 0.4, 10 bar, both
        abutments, :func:`squeal.thesis.pad_contact.ch5_force_distribution`);
        a Series indexed by pad node (covering this pad's 53 nodes), or a dict
        ``{side: Series}``.

    Returns
    -------
    pandas.Series
        Index: the 53 friction-face nodes in ascending order; ``force_n``.
    """
    checks.choice("side", side, SIDES)
    F = deck.nodal_forces(side)
    if isinstance(distribution, dict):
        if side not in distribution:
            raise ValueError(f"distribution dict needs a {side!r} entry")
        distribution = distribution[side]
    if isinstance(distribution, pd.Series):
        missing = sorted(set(F.index) - set(distribution.index))
        if missing:
            raise ValueError(f"distribution Series lacks {side} pad nodes {missing[:5]}")
        out = distribution.reindex(F.index).astype(float)
        if not np.all(np.isfinite(out)) or np.any(out < 0):
            raise ValueError("distribution forces must be finite and >= 0 (N)")
    elif distribution == "thesis":
        out = F.copy()
    elif distribution == "uniform":
        out = pd.Series(F.sum() / F.size, index=F.index)
    elif distribution == "trailing":
        mm = _mirror_map(side)
        out = pd.Series(F.loc[[mm[n] for n in F.index]].to_numpy(), index=F.index)
    elif distribution == "ch5":
        out = ch5_force_distribution(side).reindex(F.index).astype(float)
    else:
        raise ValueError(f"distribution must be one of {DISTRIBUTIONS} or forces by pad node, "
                         f"got {distribution!r}")
    out.name = "force_n"
    return out
