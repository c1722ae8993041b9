"""The curated top-level API (``squeal.<name>``): the names and keywords outside checks call."""

import inspect
import subprocess
import sys

import numpy as np

import squeal
from squeal.chapters.scorecard import chapter_tables
from squeal.io.deferred import DEFERRED

CURATED = ["disc_model", "pad_model", "coupled_model", "CoupledOptions", "complex_modes", "match_modes",
           "solve_contact", "thesis_pad_contact", "piston_area", "contact_stiffness", "gw_integral",
           "thesis_contact_stiffness", "sweep", "track_modes", "mac_matrix",
           "published", "declared_deviations", "load_table", "ccx_available",
           "brake_model", "disc_from_geometry", "pad_from_mesh_file"]


def test_all_lists_the_curated_names():
    assert sorted(squeal.__all__) == sorted(["__version__", *CURATED])
    for name in CURATED:
        assert callable(getattr(squeal, name)), name


def test_every_curated_function_has_a_runnable_example():
    for name in CURATED:
        obj = getattr(squeal, name)
        if inspect.isfunction(obj):
            doc = inspect.getdoc(obj)
            assert "\nExamples\n--------\n" in doc and ">>> " in doc.split("\nExamples\n")[1], name


def test_keywords_of_the_model_builders():
    assert list(inspect.signature(squeal.coupled_model).parameters)[:3] == ["kc", "ks", "mu"]
    assert "fmin_hz" in inspect.signature(squeal.complex_modes).parameters
    assert "pressure_bar" in inspect.signature(squeal.thesis_pad_contact).parameters


def test_coupled_model_surface():
    m = squeal.coupled_model(kc=350e6, ks=24e6, mu=0.4)
    assert m.n_dof == 794
    s, V = m.complex_modes(2000.0, 11000.0, method="projected")
    assert s.size and V.shape == (m.n_dof, s.size)
    xyz = m.mesh.coords_of([20010])
    np.testing.assert_allclose(np.hypot(*xyz[0, :2]), 0.068)


def test_chapter_tables_have_frames():
    tables = chapter_tables(6)
    assert tables and all(hasattr(t.frame(), "columns") for t in tables.values())


def test_import_squeal_loads_no_chapter_module_and_no_matplotlib():
    """``import squeal`` is the solver layers only: chapters and matplotlib import on use."""
    code = ("import sys, squeal\n"
            "print(sorted(m for m in sys.modules if m.startswith(('squeal.chapters', 'matplotlib'))))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"


def _loaded(code):
    out = subprocess.run([sys.executable, "-c", code + f"\nprint(sorted(m for m in {DEFERRED!r} if m in sys.modules))"],
                         capture_output=True, text=True, check=True)
    return out.stdout.strip().splitlines()[-1]


def test_import_squeal_and_help_load_no_deferred_module():
    """``import squeal`` and ``squeal --help`` load none of scipy.optimize, scipy.special, meshio, rich."""
    assert set(DEFERRED) >= {"scipy.optimize", "scipy.special", "meshio", "rich"}
    assert _loaded("import sys, squeal") == "[]"
    assert _loaded("import sys\nfrom squeal.cli.app import main\ntry:\n    main(['--help'])\n"
                   "except SystemExit:\n    pass") == "[]"


def test_deferred_modules_load_on_first_use():
    """The first call imports the module (so the test above can fail)."""
    code = ("import sys, squeal\nsqueal.gw_integral(0.5, -40.0)\n"
            "from squeal.io.deferred import linear_sum_assignment, meshio, metis_nested_dissection, rich_progress\n"
            "linear_sum_assignment([[1.0]]); meshio(); rich_progress(); metis_nested_dissection([0, 1, 2], [1, 0])")
    assert _loaded(code) == repr(sorted(DEFERRED))
