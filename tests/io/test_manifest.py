"""The data manifest: committed hashes match the files; edited tables are refused, or marked.

The tables are copied to a temporary directory (``SQUEAL_DATA_DIR``) and edited
there -- the disc modulus times 100, a 1e6 N nodal force -- then read through
the package's loaders.  The in-process tests reset the module's per-file caches
(monkeypatched); the end-to-end one runs a fresh interpreter so that no cache
of the model builders hides the edit.
"""

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest

import squeal.io.data as data
from squeal.validation.table import Row, compare

ROOT = Path(__file__).resolve().parents[2]
DATA = ROOT / "data"


def test_committed_manifest_matches_the_files():
    """Forgetting tools/update_manifest.py after editing data/ fails here (and in CI)."""
    committed = (DATA / data.MANIFEST_NAME).read_text(encoding="utf-8")
    assert committed == data.manifest_text(data.build_manifest(DATA)), \
        "data/MANIFEST.csv is stale: run tools/update_manifest.py"
    shipped = {p.name for p in DATA.iterdir() if p.suffix in (".csv", ".md")} - {data.MANIFEST_NAME}
    assert set(data.manifest()) == shipped


def test_update_manifest_tool_check_mode():
    r = subprocess.run([sys.executable, str(ROOT / "tools" / "update_manifest.py"), "--check"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "up to date" in r.stdout


@pytest.fixture
def copy(tmp_path, monkeypatch):
    """An editable copy of data/ that the package reads, with fresh integrity caches."""
    d = tmp_path / "data"
    shutil.copytree(DATA, d, ignore=shutil.ignore_patterns("__pycache__", "*.py", data.MANIFEST_NAME))
    monkeypatch.setenv(data.ENV_DATA_DIR, str(d))
    monkeypatch.delenv(data.ENV_ALLOW_MODIFIED, raising=False)
    data.clear_caches()
    previous = data.allow_modified_data(None)
    yield d
    data.allow_modified_data(previous)
    data.clear_caches()


def _edit(path, old, new, count=1):
    text = path.read_text(encoding="utf-8")
    assert text.count(old) >= count, old
    path.write_text(text.replace(old, new, count), encoding="utf-8")


def test_unedited_copy_reads_like_the_package(copy):
    assert data.load_table("model_materials").equals(
        pd.read_csv(DATA / "model_materials.csv", comment="#", skipinitialspace=True))
    assert data.modified_tables() == () and data.modified_banner() == ""


def test_disc_modulus_times_100_is_refused_with_its_name(copy):
    _edit(copy / "model_materials.csv", "SUBDISC,1,disc (grey cast iron),120000000000.0",
          "SUBDISC,1,disc (grey cast iron),12000000000000.0")
    with pytest.raises(data.ModifiedDataError, match=r"model_materials\.csv .*differs from the shipped data"):
        data.load_table("model_materials")
    with pytest.raises(data.ModifiedDataError, match="allow_modified_data"):
        data.data_path("model_materials")         # every loader goes through data_path
    assert data.load_table("disc_nodes").shape[0] == 360   # other tables are unaffected


def test_a_1e6_newton_nodal_force_is_refused(copy):
    f = copy / "pad_nodal_forces.csv"
    lines = f.read_text().splitlines()
    head = next(i for i, s in enumerate(lines) if s.startswith("side,"))
    cols = lines[head].split(",")
    row = lines[head + 1].split(",")
    row[cols.index("force_n")] = "1e6"
    lines[head + 1] = ",".join(row)
    f.write_text("\n".join(lines) + "\n")
    with pytest.raises(data.ModifiedDataError, match=r"pad_nodal_forces\.csv"):
        data.load_table("pad_nodal_forces")
    with pytest.raises(data.ModifiedDataError, match=r"pad_nodal_forces\.csv"):
        data.read_csv("pad_nodal_forces", dtype=str)


def test_opt_in_reads_the_edit_warns_and_marks_every_table(copy):
    _edit(copy / "model_materials.csv", ",120000000000.0,", ",12000000000000.0,")
    prev = data.allow_modified_data(True)
    try:
        with pytest.warns(UserWarning, match="modified data table model_materials.csv"):
            t = data.load_table("model_materials")
        assert t.loc[t["deck"] == "SUBDISC", "E_pa"].iloc[0] == 1.2e13
        assert data.modified_tables() == ("model_materials.csv",)
        table = compare("Table X: a check", [Row("f", 1.0, 1.0, kind="count", source="s", unit="Hz")])
        first = table.to_text().splitlines()[0]
        assert first == "Table X: a check [modified data: model_materials.csv]"
        assert "modified data" in table._repr_html_()
    finally:
        data.allow_modified_data(prev)
    with pytest.raises(data.ModifiedDataError):      # opting out again refuses again
        data.load_table("model_materials")


def test_opt_in_by_environment_variable(copy, monkeypatch):
    _edit(copy / "model_materials.csv", ",120000000000.0,", ",12000000000000.0,")
    monkeypatch.setenv(data.ENV_ALLOW_MODIFIED, "1")
    with pytest.warns(UserWarning):
        data.load_table("model_materials")
    assert "modified data" in data.modified_banner()


@pytest.mark.parametrize("edit, pattern", [
    (("deck,mat,component,E_pa", "deck,mat,component,E"), r"model_materials\.csv, line 4 \(header\): missing column\(s\) \['E_pa'\]"),
    ((",120000000000.0,", ",120 GPa,"), r"model_materials\.csv, line 5, column 'E_pa': '120 GPa' is not a number"),
    ((",120000000000.0,", ",120000000000.0,,"), r"model_materials\.csv, line 5: 9 fields, the header \(line 4\) has 8"),
])
def test_malformed_tables_name_file_and_line(copy, edit, pattern):
    _edit(copy / "model_materials.csv", *edit)
    with pytest.raises(data.MalformedTableError, match=pattern):
        data.load_table("model_materials")
    data.allow_modified_data(True)                  # malformed is refused even when modified data is allowed
    with pytest.raises(data.MalformedTableError, match=pattern):
        data.load_table("model_materials")


def test_unknown_and_non_string_table_names():
    with pytest.raises(FileNotFoundError, match="no data table 'nope'.*available: .*disc_nodes"):
        data.load_table("nope")
    with pytest.raises(FileNotFoundError):
        data.load_table("MANIFEST")
    with pytest.raises(TypeError, match="name .*must be a string"):
        data.load_table(None)


def _fresh(code, env_extra, cwd):
    env = {k: v for k, v in os.environ.items() if not k.startswith("SQUEAL_")}
    env.update(env_extra, OPENBLAS_NUM_THREADS="1")
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, cwd=cwd)


def test_end_to_end_the_model_builders_refuse_or_mark_an_edited_copy(copy, tmp_path):
    _edit(copy / "model_materials.csv", ",120000000000.0,", ",12000000000000.0,")
    code = ("import warnings, squeal\nwarnings.simplefilter('ignore')\n"
            "print(round(float(squeal.disc_model().natural_frequencies()[0]), 1))\n"
            "from squeal.validation.table import compare, Row\n"
            "print(compare('T', [Row('f', 1.0, 1.0, kind='count', source='s', unit='Hz')]).to_text().splitlines()[0])")
    refused = _fresh(code, {data.ENV_DATA_DIR: str(copy)}, tmp_path)
    assert refused.returncode != 0
    assert "ModifiedDataError: data table model_materials.csv" in refused.stderr
    allowed = _fresh(code, {data.ENV_DATA_DIR: str(copy), data.ENV_ALLOW_MODIFIED: "1"}, tmp_path)
    assert allowed.returncode == 0, allowed.stderr
    f0, title = allowed.stdout.splitlines()
    assert float(f0) == pytest.approx(10 * 579.3, rel=2e-3)      # E x 100: frequencies x 10
    assert title == "T [modified data: model_materials.csv]"
