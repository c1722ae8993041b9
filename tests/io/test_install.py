"""A regular (non-editable) install ships the data tables inside the package.

The checkout's package files are copied to a temporary directory and installed
with ``pip install --no-deps --no-build-isolation`` into a fresh virtual
environment that sees the dependencies of the project's environment through a
``.pth`` file (a bare path: the project's own editable install is not activated).
The README's one-liner then runs from another temporary directory.
"""

import shutil
import subprocess
import sys
import sysconfig
from pathlib import Path

import numpy as np
import pytest

import squeal

ROOT = Path(__file__).resolve().parents[2]
ONE_LINER = "import squeal; print(squeal.disc_model().natural_frequencies()[:3])"


@pytest.fixture(scope="module")
def installed(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("install")
    src = tmp / "checkout"
    src.mkdir()
    for name in ("pyproject.toml", "README.md"):
        shutil.copy2(ROOT / name, src / name)
    ignore = shutil.ignore_patterns("__pycache__", "*.pyc")
    shutil.copytree(ROOT / "squeal", src / "squeal", ignore=ignore)
    shutil.copytree(ROOT / "data", src / "data", ignore=ignore)
    venv = tmp / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(venv)], check=True)
    py = venv / "bin" / "python"
    site = subprocess.run([py, "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
                          check=True, capture_output=True, text=True).stdout.strip()
    Path(site, "project_dependencies.pth").write_text(sysconfig.get_paths()["purelib"] + "\n")
    subprocess.run([py, "-m", "pip", "install", "--quiet", "--no-deps", "--no-build-isolation",
                    "--no-index", str(src)], check=True, cwd=tmp, capture_output=True)
    shutil.rmtree(src)  # the installed package must not need the copied checkout
    return py, Path(site)


def _run(py, code, cwd):
    return subprocess.run([py, "-c", code], check=True, capture_output=True, text=True, cwd=cwd,
                          env={"OPENBLAS_NUM_THREADS": "1", "PATH": "/usr/bin:/bin"}).stdout


def test_installed_package_is_a_copy_with_its_data(installed, tmp_path):
    py, site = installed
    where = _run(py, "import squeal, squeal.io.data as d; print(squeal.__file__); print(d.data_dir())",
                 tmp_path).split()
    assert Path(where[0]).is_relative_to(site) and Path(where[1]).is_relative_to(site)
    assert (Path(where[1]) / "disc_nodes.csv").is_file()
    assert (Path(where[1]) / "transcription_note.md").is_file()


def test_one_liner_from_another_directory(installed, tmp_path):
    py, _ = installed
    out = _run(py, ONE_LINER, tmp_path)
    got = np.array(out.strip().strip("[]").split(), float)
    np.testing.assert_allclose(got, squeal.disc_model().natural_frequencies()[:3],
                               rtol=1e-6)


def test_installed_package_ships_the_book_style(installed, tmp_path):
    py, site = installed
    where = _run(py, "from squeal.chapters import style; print(style.STYLE); print(style.STYLE.is_file())",
                 tmp_path).split()
    assert Path(where[0]).is_relative_to(site) and where[1] == "True"


def test_every_package_folder_is_listed_in_pyproject():
    """A subpackage missing from ``[tool.setuptools] packages`` would be left out of a regular install."""
    import tomllib

    listed = set(tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]["packages"])
    found = {".".join(p.parent.relative_to(ROOT).parts) for p in (ROOT / "squeal").rglob("__init__.py")}
    assert listed - {"squeal._data"} == found
