"""Material values of a part, checked: (E_pa, nu, rho) with the unit-slip checks of :mod:`squeal.io.checks`."""

from __future__ import annotations

from squeal.io import checks

__all__ = ["material_values", "material_tuple"]


def material_values(prefix, E_pa, nu, rho, allow_extreme=False):
    """Checked ``(E_pa, nu, rho)`` of one material; ``prefix`` names a tuple entry in errors.

    Parameters
    ----------
    prefix : str
        Put before each parameter name in an error (``""``, ``"material: "``).
    E_pa, nu, rho : float
        Young's modulus (Pa), Poisson's ratio, density (kg/m^3).
    allow_extreme : bool
        Accept implausible values (E 0.1-1000 GPa, rho 500-25 000 kg/m^3 otherwise).

    Returns
    -------
    tuple of float
        ``(E_pa, nu, rho)``.

    Raises
    ------
    TypeError, ValueError
        A value of the wrong type, out of range or implausible (named).

    Examples
    --------
    >>> material_values("", 120e9, 0.3, 7520.0)
    (120000000000.0, 0.3, 7520.0)
    """
    return (checks.quantity("modulus", f"{prefix}E_pa", E_pa, allow_extreme=allow_extreme),
            checks.quantity("poisson", f"{prefix}nu", nu, allow_extreme=allow_extreme),
            checks.quantity("density", f"{prefix}rho", rho, allow_extreme=allow_extreme))


def material_tuple(name, mat, allow_extreme=False):
    """Checked ``(E_pa, nu, rho)`` given as one tuple ``mat`` named ``name`` (e.g. ``material=``).

    Raises
    ------
    TypeError
        ``mat`` is not a 3-tuple.
    TypeError, ValueError
        An entry of the wrong type, out of range or implausible (named ``name: E_pa`` ...).

    Examples
    --------
    >>> material_tuple("material", (1e10, 0.3, 2500.0))
    (10000000000.0, 0.3, 2500.0)
    """
    if isinstance(mat, (str, bytes)) or not hasattr(mat, "__len__") or len(mat) != 3:
        raise TypeError(f"{name} must be a tuple (E_pa, nu, rho), got {mat!r}")
    return material_values(f"{name}: ", *mat, allow_extreme)
