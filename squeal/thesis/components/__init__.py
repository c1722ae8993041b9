r"""Builders for the thesis's component models (disc and pads), every parameter overridable.

The defaults are the Appendix II decks as transcribed into ``data/`` (see
``data/transcription_note.md``):

Disc (SUBDISC, thesis §4.3.1, Appendix II lines 3495-3579)
    Flat annulus of 4-node shells (ANSYS STIF63 analogue) between the radial
    stations 68, 78.5, 89.5, 98.5, 107.5 and 120 mm, 60 segments of 6 degrees;
    the inner ring of elements is 8.3 mm thick (real set 13), the other four
    10.2 mm (real set 14); grey cast iron E = 120 GPa, rho = 7520 kg/m^3 (deck;
    the text of §8.7 gives 7250), nu = 0.3 (ANSYS default, the deck gives none).
    All nodes are rotated into the cylindrical nodal system (``NROTAT,ALL``)
    and the inner periphery is pinned: UX, UY, UZ fixed, rotations free
    (deck line 3552).  Node numbers 20010 + 100 k + 2 j (segment k, station j)
    as the deck's NGEN generates them.

Pads (SUBPAD1 / SUBPAD2, thesis §4.4.1, lines 3580-4238)
    8-node bricks with incompatible modes (ANSYS STIF45 analogue) incl. the
    deck's degenerate wedges; backplate mild steel E = 207 GPa,
    rho = 7725 kg/m^3, friction material E = 8 GPa, rho = 2500 kg/m^3 (deck
    values; the text of §4.4.1 gives 205 GPa, 7750 and 2250 kg/m^3); nu = 0.3
    (ANSYS default).  Free-free for the Chapter 4 modal analysis; the deck's
    support springs (piston ring / paw nodes to fixed ground) can be added.

Each model solves its real eigenproblem once per band and caches it.
"""

from squeal.thesis.components.base import ComponentModel
from squeal.thesis.components.disc import DiscModel, clear_caches, disc_mesh, disc_model, disc_radii_m, disc_thickness_m
from squeal.thesis.components.pad import PadModel, pad_mesh, pad_model, pad_model_backplate, pad_reading_moves
from squeal.thesis.components.pad_labels import PAD_LABEL_RULE
from squeal.thesis.components.refined_disc import refined_disc_mesh, refined_disc_stations

__all__ = [
    "clear_caches",
    "disc_radii_m",
    "disc_thickness_m",
    "ComponentModel",
    "DiscModel",
    "PAD_LABEL_RULE",
    "PadModel",
    "disc_model",
    "disc_mesh",
    "pad_model",
    "pad_mesh",
    "pad_model_backplate",
    "pad_reading_moves",
    "refined_disc_stations",
    "refined_disc_mesh",
]
