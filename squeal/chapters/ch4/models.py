"""The Chapter 4 models as the tables use them: the thesis disc and pads, cached per variant (§4.3-4.4).
"""

from __future__ import annotations

import numpy as np

from squeal.chapters.caching import cached_copy
from squeal.fe.assembly import assemble, cylindrical_frames
from squeal.thesis.components import (
    DiscModel,
    PadModel,
    disc_mesh,
    disc_model,
    disc_radii_m,
    pad_model,
    pad_model_backplate,
)

__all__ = ["thesis_disc", "thesis_pad", "refined_radii", "disc_no_rotary", "clear_caches"]


# --------------------------------------------------------------------------- models
@cached_copy(maxsize=32)
def thesis_disc(n_segments: int = 60, refine: int = 1, **kw) -> DiscModel:
    """Cached :func:`squeal.thesis.components.disc_model` (``refine`` splits each deck ring in ``refine``)."""
    radii = None if refine == 1 else refined_radii(refine)
    return disc_model(radii_m=radii, n_segments=n_segments, **kw)


@cached_copy(maxsize=32)
def thesis_pad(side: str = "inboard", backplate_m: float | None = None, **kw) -> PadModel:
    """Cached :func:`squeal.thesis.components.pad_model` (or :func:`pad_model_backplate`)."""
    if backplate_m is None:
        return pad_model(side, **kw)
    return pad_model_backplate(backplate_m, side, **kw)


def refined_radii(q: int) -> np.ndarray:
    """Radial stations with every deck ring (68, 78.5, 89.5, 98.5, 107.5, 120 mm) split in ``q``.

    The thickness step at 78.5 mm stays a station, so the default thickness
    rule of :func:`squeal.thesis.components.disc_mesh` (8.3 mm inside 78.5 mm) keeps the
    deck's two thicknesses.
    """
    if not (isinstance(q, (int, np.integer)) and 1 <= q <= 9):
        raise ValueError(f"q (refinement factor) must be an integer in [1, 9], got {q!r}")
    R = disc_radii_m()
    return np.unique(np.concatenate([np.linspace(a, b, q + 1) for a, b in zip(R[:-1], R[1:])]))


@cached_copy(maxsize=8)
def disc_no_rotary(n_segments: int, refine: int, thickness_m=None, **kw) -> DiscModel:
    """The thesis disc assembled without the shells' rotary inertia (Kirchhoff mass)."""
    radii = None if refine == 1 else refined_radii(refine)
    mesh = disc_mesh(radii, thickness_m, n_segments, **kw)
    asm = assemble(mesh, frames=cylindrical_frames(mesh), shell_options={"rotary_inertia": False})
    r, _, _ = mesh.cylindrical()
    inner = mesh.node_ids[np.isclose(r, r.min())]
    return DiscModel("disc", mesh, asm, asm.constrain([(inner, ("ux", "uy", "uz"))]))


def clear_caches() -> None:
    """Empty this module's caches (the next call recomputes)."""
    for f in (thesis_disc, thesis_pad, disc_no_rotary):
        f.cache_clear()
