"""The installed entry points as real processes: ``python -m squeal`` and the ``squeal`` console script."""

import io
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from squeal.solve.cea import is_unstable
from squeal.solve.modal import TWO_PI
from squeal.thesis.coupled import coupled_model

SCRIPT = Path(sys.executable).with_name("squeal")
ENV = dict(os.environ, OPENBLAS_NUM_THREADS="1")


def _run(cmd):
    return subprocess.run(cmd, capture_output=True, text=True, env=ENV, timeout=300)


def test_python_m_squeal_help():
    r = _run([sys.executable, "-m", "squeal", "--help"])
    assert r.returncode == 0, r.stderr
    for cmd in ("modal", "contact", "stiffness", "cea", "sweep", "export"):
        assert cmd in r.stdout
    assert r.stderr == ""


@pytest.mark.skipif(not SCRIPT.exists(), reason=f"console script not installed ({SCRIPT}); run make venv")
def test_console_script_cea_equals_api():
    r = _run([str(SCRIPT), "cea", "--kc", "150", "--ks", "24", "--mu", "0.4", "--method", "projected"])
    assert r.returncode == 0, r.stderr
    t = pd.read_csv(io.StringIO(r.stdout))
    s, _ = coupled_model(kc=150e6).complex_modes(2000.0, 11000.0, "projected")
    assert np.allclose(t["f_hz"], s.imag / TWO_PI, rtol=1e-9)
    assert np.allclose(t["sigma_per_s"], s.real, rtol=1e-8, atol=1e-6)
    assert t["unstable"].tolist() == is_unstable(s).tolist() and t["unstable"].any()


@pytest.mark.skipif(not SCRIPT.exists(), reason=f"console script not installed ({SCRIPT}); run make venv")
def test_console_script_bad_argument_exit_2_one_line():
    r = _run([str(SCRIPT), "cea", "--mu", "1.5"])
    assert r.returncode == 2
    assert r.stdout == "" and "Traceback" not in r.stderr
    assert r.stderr.strip() == "squeal cea: error: mu (friction coefficient) must lie in [0, 1), got 1.5"
