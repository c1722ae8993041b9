"""Bad arguments: one line on stderr, exit status 2, never a traceback (click or package errors)."""

import pytest
from click.testing import CliRunner

from squeal.cli.app import cli

#: (arguments, a fragment the one-line message must contain)
BAD = [
    (["cea", "--kc", "abc"], "'abc' is not a valid float"),
    (["cea", "--mu", "1.5"], "mu (friction coefficient) must lie in [0, 1)"),
    (["cea", "--kc", "-5"], "kc (total contact stiffness, N/m) must be >= 0 N/m"),
    (["cea", "--band", "11000:2000"], "fmax_hz"),
    (["cea", "--band", "2000"], "give the band as LO:HI in Hz"),
    (["cea", "--band", "a:b"], "is not a number (Hz)"),
    (["cea", "--method", "qr"], "'qr' is not one of 'direct', 'projected'"),
    (["cea", "--slots", "7"], "slots must be 0 or a divisor of 60"),
    (["cea", "--slot-rotation", "5"], "slot_rotation_deg must be a multiple of 6"),
    (["cea", "--form", "full", "--masters", "all"], "needs form='reduced'"),
    (["cea", "--disc-inplane"], "disc_inplane=True needs form='full'"),
    (["cea", "--rigid-pads", "0.5"], "rigid_pads (a bool or a modulus factor >= 1) must be >= 1"),
    (["cea", "--kc", "nan"], "must be finite"),
    (["cea", "--frobnicate"], "No such option '--frobnicate'"),
    (["modal", "disc", "--segments", "3"], "n_segments must be an integer in [8, inf]"),
    (["modal", "disc", "--band", "5000:100"], "need 0 <= fmin_hz < fmax_hz"),
    (["modal", "disc", "--poisson", "0.7"], "nu (Poisson ratio) must lie in (-1, 0.5)"),
    (["modal", "pad", "--side", "middle"], "'middle' is not one of 'inboard', 'outboard'"),
    (["modal", "pad", "--friction-modulus", "-8"], "E_friction_pa must be > 0 Pa"),
    (["modal", "rotor"], "No such command 'rotor'"),
    (["contact", "--pressure", "0"], "pressure_bar (line pressure, bar) must be > 0 bar"),
    (["contact", "--mu", "-0.1"], "mu (friction coefficient) must lie in [0, 1)"),
    (["contact", "--friction-modulus", "0"], "friction_modulus_pa (friction material modulus, Pa) must be > 0 Pa"),
    (["stiffness", "--pressure", "-3"], "pressure_bar must be > 0 bar"),
    (["stiffness", "--pressure", "1:10:0"], "COUNT in START:STOP:COUNT must be >= 1"),
    (["stiffness", "--pressure", "1:10"], "give one value, A,B,C or START:STOP:COUNT (bar)"),
    (["stiffness", "--pressure", "5000"], "pressure_bar must be <"),
    (["sweep", "--kc", "100:300:3", "--mu", "0.1:0.4:3"], "sweep one parameter at a time"),
    (["sweep", "--kc", "1:3:x"], "COUNT in START:STOP:COUNT must be an integer"),
    (["sweep", "--workers", "0"], "0 is not in the range x>=1"),
    (["sweep", "--workers", "2", "--scheduler", "tcp://127.0.0.1:9"], "give --workers or --scheduler"),
    (["sweep", "--kc", "100,200", "--timeout", "-1", "--workers", "1"], "timeout must be a number"),
    (["sweep", "--kc", "100,200", "--scheduler", "tcp://127.0.0.1:9", "--connect-timeout", "1"],
     "cannot reach the dask scheduler"),
    (["cea", "--disc-refine", "0"], "disc_refine must be an integer in [1, 8]"),
    (["sweep", "--mu", "0.2,1.2"], "mu (friction coefficient) must lie in [0, 1), got 1.2"),
    (["sweep", "--ks", "24,-1"], "ks (support stiffness, N/m) must be >= 0 N/m"),
    (["export", "disc", "-o", "disc.txt"], "cannot tell the format"),
    (["export", "coupled", "--modes", "-o", "c.vtu"], "mode shapes are exported to .vtu for the disc"),
    (["export", "disc"], "Missing option '-o' / '--output'"),
    (["export", "rotor", "-o", "r.vtu"], "'rotor' is not one of 'disc', 'pad', 'coupled'"),
    (["nonsense"], "No such command 'nonsense'"),
]


@pytest.mark.parametrize("args, fragment", BAD, ids=[" ".join(a) for a, _ in BAD])
def test_bad_argument_is_one_line_and_exit_2(args, fragment, tmp_path):
    r = CliRunner().invoke(cli, args, catch_exceptions=False) if args[0] != "export" else \
        CliRunner().invoke(cli, [a if not a.endswith((".txt", ".vtu")) else str(tmp_path / a)
                                 for a in args], catch_exceptions=False)
    assert r.exit_code == 2, (r.exit_code, r.stdout, r.stderr)
    assert "Traceback" not in r.stderr and r.stdout == ""
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1, r.stderr
    assert lines[0].startswith("squeal") and ": error: " in lines[0]
    assert fragment in lines[0], lines[0]


def test_failed_sweep_points_exit_1_after_writing_the_rest(tmp_path):
    """A point whose solve fails is named on stderr (exit 1); the others are in the table."""
    r = CliRunner().invoke(cli, ["sweep", "--kc", "100,200", "--timeout", "1e-9", "--workers", "1"])
    assert r.exit_code == 1 and "Traceback" not in r.stderr
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and "2 of 2 points failed" in lines[0] and "TimeoutError" in lines[0]
