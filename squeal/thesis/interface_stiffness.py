"""The thesis's interface contact stiffness (Ch 6): the GW formulas on the thesis's surfaces.

The Greenwood-Williamson formulas live in :mod:`squeal.physics.gw` (no data);
this module reads the Ch 6 tables (surfaces, Table 6.2 bandwidths, the
interface of Appendix I) on first use and builds the thesis's interface,
its line force and its contact stiffness against line pressure.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from squeal.io import checks
from squeal.io.data import load_table
from squeal.physics.gw import Interface, Surface, effective_modulus

__all__ = ["clear_caches", "thesis_interface", "line_force", "max_pressure_bar", "thesis_contact_stiffness"]


def _inputs():
    s = load_table("ch6_surfaces").set_index("surface")
    s["omega_thesis"] = load_table("ch6_table6_2").set_index("surface")["omega"]
    i = load_table("ch6_interface").iloc[0]
    return s, i


#: choices of ``omega`` in :func:`thesis_interface`
OMEGA_RULES = ("table", "reconstructed", "eq6.30")


def thesis_interface(omega: str = "table", **overrides) -> Interface:
    """The thesis's baseline pad–disc interface (Tables 6.1–6.2, §6.4.4, Appendix I).

    Parameters
    ----------
    omega : {'table', 'reconstructed', 'eq6.30'}
        Where the bandwidths come from:

        ``'table'``
            the printed values ``Omega = 24.148`` (pad), ``1088.3`` (disc)
            (§6.4.4), from which the thesis's beta and eta follow;
        ``'reconstructed'``
            from the materials with ``m2 = (2/pi) sigma_y/E`` and each surface's
            own modulus (reproduces the printed Omega);
        ``'eq6.30'``
            from the materials with eq 6.30 as printed,
            ``m2 = (2/pi) (sigma_y/E')^2``, as in the Appendix I program.
    **overrides
        Any of ``pad_rms, pad_decay, pad_modulus, pad_poisson, pad_yield,
        disc_rms, disc_decay, disc_modulus, disc_poisson, disc_yield`` (SI) and
        ``area`` (m^2).  With ``omega='table'`` only roughness/area/modulus
        overrides that keep the printed Omega meaningful make sense; use a
        material rule for material studies.

    Notes
    -----
    The disc rms is the program's 11.384 um (Table 6.1 prints 11.38 um).
    """
    checks.choice("omega", omega, OMEGA_RULES)
    s, i = _inputs()
    allowed = {f"{w}_{q}" for w in ("pad", "disc") for q in ("rms", "decay", "modulus", "poisson", "yield")} | {"area"}
    unknown = set(overrides) - allowed
    if unknown:
        raise ValueError(f"unknown override(s) {sorted(unknown)}; allowed: {sorted(allowed)}")
    par = {}
    for w in ("pad", "disc"):
        r = s.loc[w]
        par[w] = dict(
            rms=r["rms_program_um"] * 1e-6,
            decay=r["decay_per_mm"] * 1e3,
            modulus=r["modulus_mpa"] * 1e6,
            poisson=r["poisson"],
            yield_=r["yield_mpa"] * 1e6,
            omega=r["omega_thesis"],
        )
        for q in ("rms", "decay", "modulus", "poisson", "yield"):
            key = f"{w}_{q}"
            if key in overrides:
                par[w]["yield_" if q == "yield" else q] = float(overrides[key])
    area = float(overrides.get("area", i["nominal_area_mm2"] * 1e-6))
    e_eff = effective_modulus(par["pad"]["modulus"], par["pad"]["poisson"], par["disc"]["modulus"], par["disc"]["poisson"])
    surf = {}
    for w, p in par.items():
        if omega == "table":
            surf[w] = Surface(p["rms"], p["decay"], p["omega"])
        elif omega == "reconstructed":
            surf[w] = Surface.from_material(p["rms"], p["decay"], p["yield_"], p["modulus"], squared=False)
        else:
            surf[w] = Surface.from_material(p["rms"], p["decay"], p["yield_"], e_eff, squared=True)
    return Interface(pad=surf["pad"], disc=surf["disc"], modulus=e_eff, area=area)


def line_force(pressure_bar):
    """Total pad load (N) for a line pressure (bar): the thesis's 173.49 N per bar.

    The thesis's loads (Appendix I: 173.5 N per bar; Ch 7 deck: 1734.9 N at
    10 bar) correspond to a piston area of 1734.9 mm^2 (diameter 47.0 mm), not
    to the 46.84 mm diameter quoted in §6.4.5 (1723.2 N at 10 bar); see the
    declared deviation ``ch6-piston-force``.
    """
    p = checks.reals("pressure_bar", pressure_bar)
    _, i = _inputs()
    return checks.like_input(p * (i["total_force_10bar_n"] / 10.0), pressure_bar)


def max_pressure_bar(interface: Interface | None = None) -> float:
    """Largest line pressure (bar) keeping positive separation for an interface."""
    itf = thesis_interface() if interface is None else interface
    return float(itf.max_load("disc") / line_force(1.0))


def thesis_contact_stiffness(pressure_bar, *, allow_extreme: bool = False):
    """Total pad–disc contact stiffness (N/m) of the thesis's baseline interface.

    Measured disc roughness (Table 6.1, rms 11.384 um), printed Omega values
    (§6.4.4), baseline materials (Table 6.2, E' = 8 GPa), nominal area
    3212 mm^2, load 173.49 N per bar (:func:`line_force`); exact GW functions
    (eqs 6.21, 6.24).

    Parameters
    ----------
    pressure_bar : float or array_like
        Line pressure (bar); finite, > 0 and below the positive-separation limit
        (:func:`max_pressure_bar`, about 2 600 bar).
    allow_extreme : bool
        Accept pressures above 200 bar (otherwise refused as a probable unit slip).

    Returns
    -------
    float or ndarray
        ``K`` in N/m (float for scalar input).

    Raises
    ------
    TypeError
        A string, None or bool (or an array of them).
    ValueError
        NaN / inf, a pressure <= 0 or at / beyond the positive-separation limit,
        or above 200 bar without ``allow_extreme``.

    Examples
    --------
    >>> round(thesis_contact_stiffness(10.0) / 1e6, 1)  # MN/m at 10 bar
    487.2
    """
    p = checks.reals("pressure_bar", pressure_bar, 0.0, unit="bar", lo_open=True)
    itf = _baseline()
    pmax = itf.max_load("disc") / line_force(1.0)
    if np.any(p >= pmax):
        raise ValueError(
            f"pressure_bar must be < {pmax:.1f} bar (positive mean-plane separation, §6.2.3.1), got {np.max(p):.6g}"
        )
    checks.quantity("pressure_bar", "pressure_bar", p, array=True, allow_extreme=allow_extreme)
    return checks.like_input(np.asarray(itf.stiffness(line_force(p)), dtype=float), pressure_bar)


@lru_cache(maxsize=1)
def _baseline() -> Interface:
    return thesis_interface("table")


def clear_caches() -> None:
    """Forget the cached baseline interface (rebuilt from ``data/`` on next use).

    Examples
    --------
    >>> clear_caches()
    """
    _baseline.cache_clear()
