"""``--model brake.toml``: the commands on a generated example brake; bad model files exit 2 with one line."""

import re
import shlex
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest
from click.testing import CliRunner

from squeal.brake.example import write_example_brake
from squeal.cli.app import cli

ROOT = Path(__file__).resolve().parents[2]


def _readme_commands():
    text = (ROOT / "README.md").read_text()
    sec = text.split("## A model file for the command line", 1)[1].split("\n## ", 1)[0]
    blocks = re.findall(r"```console\n(.*?)```", sec, flags=re.S)
    assert len(blocks) == 1
    return [line for line in blocks[0].splitlines() if line.strip()]


def _run(args, cwd):
    r = CliRunner().invoke(cli, args, catch_exceptions=False)
    assert r.exit_code == 0, (args, r.stderr)
    return r


def test_readme_model_file_commands(tmp_path, monkeypatch):
    """Every command of the README section, run in a fresh directory."""
    monkeypatch.chdir(tmp_path)
    out = {}
    for line in _readme_commands():
        args = shlex.split(line)
        if args[0] == "python":
            subprocess.run([sys.executable, str(ROOT / args[1])] + args[2:], check=True,
                           capture_output=True)
        else:
            assert args[0] == "squeal"
            out[line] = _run(args[1:], tmp_path).stdout
    brake = [v for k, v in out.items() if k.startswith("squeal modal --model my_brake/brake.toml --band")]
    t = pd.read_csv(pd.io.common.StringIO(brake[0]))
    assert {"f_hz", "nodal_diameters", "plane", "disc_mass_share"} <= set(t.columns)
    assert t["f_hz"].between(1000, 3000).all() and len(t) > 3
    sw = pd.read_csv(tmp_path / "sweep.csv")
    assert sorted(sw["kc_mn_per_m"].unique()) == [100.0, 350.0, 600.0]
    assert (tmp_path / "brake.vtu").stat().st_size > 0
    solid = pd.read_csv(pd.io.common.StringIO(out["squeal modal --model my_solid/brake.toml "
                                                  "--part disc --band 0:4000"]))
    assert set(solid["plane"]) <= {"in-plane", "out-of-plane"} and (solid["nodal_diameters"] >= 0).any()


def test_command_line_values_replace_the_files(tmp_path):
    toml = write_example_brake(tmp_path)
    a = pd.read_csv(pd.io.common.StringIO(_run(["cea", "--model", toml], tmp_path).stdout))
    b = pd.read_csv(pd.io.common.StringIO(_run(["cea", "--model", toml, "--mu", "0"], tmp_path).stdout))
    c = pd.read_csv(pd.io.common.StringIO(_run(["cea", "--model", toml, "--mu", "0.4", "--band",
                                                "1000:8000"], tmp_path).stdout))
    assert (b["sigma_per_s"].abs() < 1e-6).all()
    pd.testing.assert_frame_equal(a, c)          # the file's mu = 0.4 and band 1000:8000


def _edit(toml, old, new):
    p = Path(toml)
    p.write_text(p.read_text().replace(old, new))
    return str(p)


BAD = [
    (("kc_mn_per_m", "kc"), "contact.kc: unknown key"),
    (("pad_inboard.inp", "missing.inp"), "pads[1].mesh: file 'missing.inp' does not exist"),
    (("kc_mn_per_m = 300.0", "kc_mn_per_m = 3e8"), "is above the plausible 1e+11 N/m"),
    (("E_gpa = 110.0", "E_gpa = 1.1e11"), "disc.E_gpa: = 110000000000.0"),
    (("[contact]", "[contact"), "not valid TOML"),
]


@pytest.mark.parametrize("edit, fragment", BAD, ids=[b[1][:30] for b in BAD])
@pytest.mark.parametrize("command", [["modal"], ["cea"], ["sweep", "--kc", "100,200"],
                                     ["export", "-o", "x.vtu"]], ids=lambda c: c[0])
def test_bad_model_file_is_one_line_and_exit_2(edit, fragment, command, tmp_path):
    toml = _edit(write_example_brake(tmp_path), *edit)
    args = [a if a != "x.vtu" else str(tmp_path / a) for a in command] + ["--model", toml]
    r = CliRunner().invoke(cli, args, catch_exceptions=False)
    assert r.exit_code == 2, (r.exit_code, r.stderr)
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in r.stderr and r.stdout == ""
    assert ": error: " in lines[0] and "brake.toml" in lines[0] and fragment in lines[0], lines[0]


def test_bad_model_file_from_a_shell(tmp_path):
    """The installed command: status 2, one line, no traceback."""
    toml = _edit(write_example_brake(tmp_path), "kc_mn_per_m", "kc")
    r = subprocess.run([sys.executable, "-m", "squeal", "cea", "--model", toml], capture_output=True,
                       text=True)
    assert r.returncode == 2 and "Traceback" not in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1 and "unknown key" in r.stderr


@pytest.mark.parametrize("args, fragment", [
    (["cea", "--components", "full"], "options of the thesis model do not apply with --model: --components"),
    (["modal", "--part", "rotor"], "'rotor' is no part of"),
    (["modal", "--model", "TOML", "disc"], "go without a subcommand"),
    (["export", "pad", "--side", "inboard", "-o", "p.inp"], None),
])
def test_model_option_misuse(args, fragment, tmp_path):
    toml = write_example_brake(tmp_path)
    args = [{"p.inp": str(tmp_path / "p.inp"), "TOML": toml}.get(a, a) for a in args]
    full = args + (["--model", toml] if "--model" not in args else [])
    r = CliRunner().invoke(cli, full, catch_exceptions=False)
    if fragment is None:
        assert r.exit_code == 0 and (tmp_path / "p.inp").read_text().count("*ELEMENT") >= 1
        return
    assert r.exit_code == 2 and fragment in r.stderr, r.stderr
