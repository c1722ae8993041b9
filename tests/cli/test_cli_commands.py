"""Every ``squeal`` subcommand against the Python API it wraps (click.testing.CliRunner, in-process)."""

import io

import meshio
import numpy as np
import pandas as pd
import pytest
from click.testing import CliRunner

from squeal.cli.app import cli
from squeal.fe.assembly import cylindrical_frames
from squeal.io.export import ccx_available, inp_text, run_calculix
from squeal.solve.modal import TWO_PI
from squeal.solve.sweeps import sweep
from squeal.thesis.components import disc_model, pad_model
from squeal.thesis.coupled import coupled_model
from squeal.thesis.interface_stiffness import line_force, thesis_contact_stiffness, thesis_interface
from squeal.thesis.pad_contact import thesis_pad_contact


@pytest.fixture(scope="module")
def run():
    runner = CliRunner()

    def invoke(*args, ok=True):
        r = runner.invoke(cli, [str(a) for a in args])
        if ok:
            assert r.exit_code == 0, (r.stdout, r.stderr, r.exception)
            assert "Traceback" not in r.stderr
        return r

    return invoke


def csv(r):
    return pd.read_csv(io.StringIO(r.stdout))


# ----------------------------------------------------------------------------- help
@pytest.mark.parametrize("cmd, units", [
    ([], ["MN/m", "bar", "Hz"]),
    (["modal", "disc"], ["Hz", "GPa", "kg/m^3"]),
    (["modal", "pad"], ["Hz", "GPa"]),
    (["contact"], ["bar", "GPa", "[-]"]),
    (["stiffness"], ["bar", "MN/m"]),
    (["cea"], ["MN/m", "Hz", "1/s", "[-]"]),
    (["sweep"], ["MN/m", "Hz", "1/s", "SECONDS", "ADDRESS"]),
    (["export"], ["Hz", "m,", "N/m"]),
])
def test_help_states_units(run, cmd, units):
    out = run(*cmd, "--help").stdout
    for u in units:
        assert u in out, (cmd, u)


def test_lazy_command_table_is_the_commands_own_help():
    """``squeal --help`` lists the commands from ``COMMANDS``: each sentence is its command's own."""
    import importlib

    import click

    from squeal.cli.app import COMMANDS

    assert sorted(COMMANDS) == ["cea", "contact", "export", "modal", "stiffness", "sweep"]
    for name, (module, sentence) in COMMANDS.items():
        cmd = getattr(importlib.import_module(module), name)
        assert cmd.name == name and isinstance(cmd, click.Command)
        assert " ".join(cmd.help.split("\n\n")[0].split()) == sentence, name


def test_help_imports_no_command_module():
    """``squeal --help`` (its own process) imports no subcommand, no matplotlib and no dask."""
    import subprocess
    import sys

    code = ("import sys\nfrom squeal.cli.app import main\ntry:\n    main(['--help'])\n"
            "except SystemExit:\n    pass\n"
            "print(sorted(m for m in sys.modules if m.startswith(('squeal.cli.', 'matplotlib', "
            "'distributed'))))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip().splitlines()[-1] == "['squeal.cli.app', 'squeal.cli.common']"


# ----------------------------------------------------------------------------- cea
def _modes(model, method="direct"):
    s, _ = model.complex_modes(2000.0, 11000.0, method)
    return s


@pytest.mark.parametrize("method", ["direct", "projected"])
def test_cea_baseline_equals_api(run, method):
    t = csv(run("cea", "--method", method))
    s = _modes(coupled_model(), method)
    assert len(t) == s.size > 20
    assert np.allclose(t["f_hz"], s.imag / TWO_PI, rtol=1e-9)
    assert np.allclose(t["sigma_per_s"], s.real, rtol=1e-8, atol=1e-6)
    assert np.allclose(t["sigma_2pi_per_s"], s.real / TWO_PI, rtol=1e-8, atol=1e-6)


def test_cea_point_and_options_equal_api(run):
    t = csv(run("cea", "--kc", 150, "--ks", 240, "--mu", 0.3, "--form", "full",
                "--band", "4000:10000", "--abutments", "leading"))
    m = coupled_model(kc=150e6, ks=240e6, mu=0.3, form="full", abutments="leading")
    s, _ = m.complex_modes(4000.0, 10000.0)
    assert np.allclose(t["f_hz"], s.imag / TWO_PI, rtol=1e-9)
    assert np.allclose(t["sigma_per_s"], s.real, rtol=1e-8, atol=1e-6)


@pytest.mark.parametrize("args, options", [
    (["--rigid-pads", "1000", "--kc", "300"], dict(kc=300e6, rigid_pads=True)),
    (["--slots", "4", "--disc-modulus", "110", "--distribution", "uniform", "--abutment-stiffness",
      "2.4"], dict(slots=4, disc_E_pa=110e9, distribution="uniform", abutment_stiffness=2.4e6)),
])
def test_cea_model_options_in_si(run, args, options):
    t = csv(run("cea", *args, "--band", "4000:9000"))
    s, _ = coupled_model(**options).complex_modes(4000.0, 9000.0)
    assert np.allclose(t["f_hz"], s.imag / TWO_PI, rtol=1e-9)
    assert np.allclose(t["sigma_per_s"], s.real, rtol=1e-8, atol=1e-6)


def test_cea_finds_the_ch7_mode_b(run):
    """K_c = 150 MN/m: the 5D mode B near 4.75 kHz is unstable (sigma/2pi about 13 1/s)."""
    t = csv(run("cea", "--kc", 150))
    b = t[t["unstable"] & t["f_hz"].between(4500, 5000)]
    assert len(b) == 1 and 12 < b["sigma_2pi_per_s"].iloc[0] < 14.5


def test_cea_output_file_and_quiet_stderr(run, tmp_path):
    out = tmp_path / "cea.csv"
    r = run("cea", "--kc", 200, "-o", out)
    assert r.stdout == "" and r.stderr == ""           # no progress bar off a terminal
    assert pd.read_csv(out).columns.tolist() == ["mode", "sigma_per_s", "f_hz", "sigma_2pi_per_s",
                                                 "zeta", "unstable"]


def test_progress_bar_forced_on_stderr(run):
    r = run("--progress", "cea", "--kc", 200)
    assert "2/2" in r.stderr and len(csv(r)) > 0


# ----------------------------------------------------------------------------- modal
def test_modal_disc_equals_api(run):
    t = csv(run("modal", "disc", "--band", "0:6000"))
    d = disc_model()
    assert np.allclose(t["f_hz"], d.natural_frequencies(0.0, 6000.0), rtol=1e-9)
    assert t["order"].tolist() == d.diametral_orders(0.0, 6000.0).tolist()
    assert {2, 3, 4, 5} <= set(t["order"])


def test_modal_disc_options_reach_the_model(run):
    t = csv(run("modal", "disc", "--band", "0:3000", "--modulus", 200, "--inner-edge", "clamped"))
    f = disc_model(E_pa=200e9, inner_edge="clamped").natural_frequencies(0.0, 3000.0)
    assert np.allclose(t["f_hz"], f, rtol=1e-9)


def test_modal_pad_equals_api(run):
    t = csv(run("modal", "pad", "--side", "outboard"))
    p = pad_model("outboard")
    assert np.allclose(t["f_hz"], p.natural_frequencies(1000.0, 14000.0), rtol=1e-9)
    assert t["label"].tolist() == p.mode_labels(1000.0, 14000.0)
    assert t["label"].iloc[0] == "B1"


def test_modal_reduced_pad_is_guyan(run):
    t = csv(run("modal", "pad", "--reduced", "--band", "1000:8000"))
    p = pad_model()
    g = p.guyan_modes(p.master_dofs(), 1000.0, 8000.0)
    assert np.allclose(t["f_hz"], np.sort(g.freq_hz), rtol=1e-9)


# ----------------------------------------------------------------------------- contact
def test_contact_equals_api(run):
    r = run("contact", "--side", "inboard", "--mu", 0.4, "--pressure", 10)
    t = csv(r)
    c = thesis_pad_contact("inboard", mu=0.4, pressure_bar=10.0)
    assert t["node"].tolist() == c.normal_forces.index.tolist()
    assert np.allclose(t["normal_force_n"], c.normal_forces.to_numpy(), rtol=1e-9, atol=1e-9)
    assert t["in_contact"].sum() == c.n_contact == 40
    assert abs(t["normal_force_n"].sum() - 1734.9) < 1e-3
    assert "40 of 53 nodes in contact" in r.stderr


def test_contact_parameters_reach_the_solver(run):
    t = csv(run("-q", "contact", "--side", "outboard", "--mu", 0, "--pressure", 5,
                "--abutment", "leading", "--friction-modulus", 4))
    c = thesis_pad_contact("outboard", mu=0.0, pressure_bar=5.0, abutment="leading",
                           friction_modulus_pa=4e9)
    assert np.allclose(t["normal_force_n"], c.normal_forces.to_numpy(), rtol=1e-9, atol=1e-9)
    assert np.allclose(t[["friction_fx_n", "friction_fy_n"]], 0.0)   # mu = 0


# ----------------------------------------------------------------------------- stiffness
def test_stiffness_equals_api(run):
    t = csv(run("stiffness", "--pressure", "1:10:10"))
    p = np.arange(1.0, 11.0)
    assert np.allclose(t["pressure_bar"], p)
    assert np.allclose(t["kc_mn_per_m"], thesis_contact_stiffness(p) / 1e6, rtol=1e-9)
    assert round(t["kc_mn_per_m"].iloc[-1], 1) == 487.2
    t2 = csv(run("stiffness", "--pressure", "2,10", "--omega", "eq6.30"))
    k2 = thesis_interface("eq6.30").stiffness(line_force(np.array([2.0, 10.0])))
    assert np.allclose(t2["kc_mn_per_m"], k2 / 1e6, rtol=1e-9)
    assert not np.allclose(t2["kc_mn_per_m"].iloc[1], t["kc_mn_per_m"].iloc[-1], rtol=1e-3)


# ----------------------------------------------------------------------------- sweep
def test_sweep_kc_equals_api_and_draws_the_loci(run, tmp_path):
    png = tmp_path / "loci.png"
    t = csv(run("sweep", "--kc", "100:300:3", "--png", png))
    m = coupled_model()
    ref = sweep(m.reduced_family("kc", 11000.0), [100e6, 200e6, 300e6], fmin_hz=2000.0,
                fmax_hz=11000.0).table
    assert np.allclose(t["kc_mn_per_m"], ref["param"] / 1e6)
    assert np.allclose(t["f_hz"], ref["f_hz"], rtol=1e-9)
    assert np.allclose(t["sigma_per_s"], ref["sigma"], rtol=1e-8, atol=1e-6)
    assert t["branch"].tolist() == ref["branch"].tolist()
    assert t["unstable"].any()
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_sweep_ks_builds_each_point(run):
    t = csv(run("sweep", "--ks", "2.4,240", "--kc", 200, "--band", "7000:9500"))
    for i, ks in enumerate((2.4e6, 240e6)):
        s, _ = coupled_model(kc=200e6, ks=ks).complex_modes(7000.0, 9500.0)
        pt = t[t["point"] == i]
        assert np.allclose(pt["ks_mn_per_m"], ks / 1e6)
        assert np.allclose(pt["f_hz"], s.imag / TWO_PI, rtol=1e-9)
        assert np.allclose(pt["sigma_per_s"], s.real, rtol=1e-8, atol=1e-6)


def test_sweep_mu_on_a_process_pool_equals_serial(run):
    a = csv(run("sweep", "--mu", "0.2:0.5:3", "--kc", 300))
    b = csv(run("sweep", "--mu", "0.2:0.5:3", "--kc", 300, "--workers", 2))
    pd.testing.assert_frame_equal(a, b, check_exact=False, rtol=1e-9)
    assert a.columns[0] == "mu" and a["unstable"].any()


# ----------------------------------------------------------------------------- export
def test_export_vtu_with_modes(run, tmp_path):
    out = tmp_path / "pad.vtu"
    r = run("export", "pad", "--modes", "--band", "1000:8000", "-o", out)
    m = meshio.read(out)
    p = pad_model()
    n = p.natural_frequencies(1000.0, 8000.0).size
    assert m.points.shape == (p.mesh.n_nodes, 3)
    assert sorted(k for k in m.point_data if k.startswith("mode_")) == sorted(
        f"mode_{i + 1}" for i in range(n))
    assert f"{n} mode shapes" in r.stderr


def test_export_coupled_vtu_and_inp(run, tmp_path):
    run("export", "coupled", "-o", tmp_path / "c.vtu")
    m = meshio.read(tmp_path / "c.vtu")
    assert m.points.shape[0] == coupled_model(form="full").mesh.n_nodes
    run("export", "coupled", "-o", tmp_path / "c.inp")
    text = (tmp_path / "c.inp").read_text()
    assert "*BOUNDARY" in text and "SPRING1" in text and "*TRANSFORM" in text


@pytest.mark.skipif(ccx_available() is None, reason="ccx (CalculiX) is not on PATH")
def test_export_disc_inp_runs_in_calculix(run, tmp_path):
    """The exported deck carries the pinned inner edge and the cylindrical frames.

    CalculiX on it gives the frequencies of the deck the Ch 4 cross-check writes
    (``inp_text`` with the inner-edge translations fixed in cylindrical frames),
    and its S4 shells expanded to solids are softer than our shells at the
    thesis thickness (tests/io/test_export.py: within 15 %).
    """
    out = tmp_path / "disc.inp"
    run("export", "disc", "-o", out, "--n-modes", 8)
    ccx = run_calculix(out.read_text()).freq_hz[:7]
    d = disc_model()
    r, _, _ = d.mesh.cylindrical()
    inner = d.mesh.node_ids[np.isclose(r, r.min())]
    ref = run_calculix(inp_text(d.mesh, [(inner, ("ux", "uy", "uz"))],
                                frames=cylindrical_frames(d.mesh), n_modes=8)).freq_hz[:7]
    assert np.allclose(ccx, ref, rtol=1e-6), (ccx, ref)
    ours = d.natural_frequencies(0.0, 2500.0)[:7]
    assert np.all(ccx / ours - 1 < 0.005) and np.all(ccx / ours - 1 > -0.15), (ccx, ours)
