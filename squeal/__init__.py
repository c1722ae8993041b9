"""squeal: an open replication of a 1995 finite-element study of disc brake squeal.

The curated API (the names below) is what users, notebooks and outside checks
call; the subpackages are organised by layer, imports running downward only
(``import squeal`` loads the solver layers, no chapter module and no matplotlib:
a chapter imports on use, e.g. ``from squeal.chapters.scorecard import chapter_tables``)::

    cli/        the ``squeal`` command line (click): modal, contact, stiffness, cea,
                sweep (process pool or dask cluster), export; ``python -m squeal``
    chapters/   ch4 ... ch8: one chapter's studies, tables, plots; readings, scorecard
    validation/ Row / ComparisonTable, the published values, the tolerance table
    thesis/     the thesis's models: disc and pads, coupled system, pad contact,
                interface stiffness, the Appendix I program path
    brake/      your own brake: parts from geometry / mesh files, interface, generic model
    solve/      modal (incl. Guyan), cea (complex modes), projection, tracking, sweeps, lcp
    physics/    Greenwood-Williamson formulas, lumped and analytic references
    fe/         mesh, refine, assembly, elements (shell, brick, spring, interface)
    io/         data (package resources), the deck interpreter, export (meshio, CalculiX)

Examples
--------
>>> import squeal
>>> squeal.disc_model().natural_frequencies()[:3].round(0)
array([579., 695., 695.])
"""

from squeal.brake.build import brake_model
from squeal.brake.parts import disc_from_geometry, pad_from_mesh_file
from squeal.io.data import load_table
from squeal.io.export import ccx_available
from squeal.physics.gw import contact_stiffness, gw_integral
from squeal.solve.cea import complex_modes, match_modes
from squeal.solve.lcp import solve_contact
from squeal.solve.sweeps import sweep
from squeal.solve.tracking import mac_matrix, track_modes
from squeal.thesis.components import disc_model, pad_model
from squeal.thesis.coupled import CoupledOptions, coupled_model
from squeal.thesis.interface_stiffness import thesis_contact_stiffness
from squeal.thesis.pad_contact import piston_area, thesis_pad_contact
from squeal.validation.published import published
from squeal.validation.table import declared_deviations

__version__ = "0.1.0"

__all__ = [
    "__version__",
    "disc_model",
    "pad_model",
    "coupled_model",
    "CoupledOptions",
    "complex_modes",
    "match_modes",
    "solve_contact",
    "thesis_pad_contact",
    "piston_area",
    "contact_stiffness",
    "gw_integral",
    "thesis_contact_stiffness",
    "sweep",
    "track_modes",
    "mac_matrix",
    "published",
    "declared_deviations",
    "load_table",
    "ccx_available",
    "brake_model",
    "disc_from_geometry",
    "pad_from_mesh_file",
]
