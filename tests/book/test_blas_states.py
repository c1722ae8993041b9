"""The checked decisions are the same in every BLAS state (issue 17, perturbation test (c)).

``tests/book/decision_text.py`` prints the decision-bearing text of the Ch 7 and
convergence tables; it is run in subprocesses with OpenBLAS's kernel chosen by
``OPENBLAS_CORETYPE`` (the machine's default, Haswell, Sandybridge) and
with 1 or 2 BLAS threads.  The environment variables are changed in those
subprocesses alone, and every subprocess computes afresh (the disk cache of tables,
``SQUEAL_TABLE_CACHE``, is removed from its environment).  Before issue 17 the Sandybridge and Haswell kernels gave
different convergence families at level L1.
"""

import os
import subprocess
import sys
from pathlib import Path

import pytest

from squeal.io.diskcache import ENV_TABLE_CACHE

SCRIPT = Path(__file__).with_name("decision_text.py")
STATES = {"default, 1 thread": {"OPENBLAS_NUM_THREADS": "1"},
          "Haswell, 1 thread": {"OPENBLAS_CORETYPE": "Haswell", "OPENBLAS_NUM_THREADS": "1"},
          "Sandybridge, 1 thread": {"OPENBLAS_CORETYPE": "Sandybridge", "OPENBLAS_NUM_THREADS": "1"},
          "default, 2 threads": {"OPENBLAS_NUM_THREADS": "2"}}


def _run(extra):
    env = {k: v for k, v in os.environ.items() if not k.startswith("OPENBLAS_") and k != ENV_TABLE_CACHE}
    env.update(extra, OMP_NUM_THREADS=extra.get("OPENBLAS_NUM_THREADS", "1"))
    out = subprocess.run([sys.executable, str(SCRIPT)], env=env, capture_output=True, text=True,
                         timeout=900)
    assert out.returncode == 0, out.stderr[-2000:]
    return out.stdout


@pytest.fixture(scope="module")
def texts():
    return {name: _run(extra) for name, extra in STATES.items()}


def test_every_blas_state_prints_the_same_decisions(texts):
    ref = texts["default, 1 thread"]
    assert "Table 7.1" in ref or "table" in ref.lower()
    for name, text in texts.items():
        assert text == ref, f"{name} differs from the default state"
