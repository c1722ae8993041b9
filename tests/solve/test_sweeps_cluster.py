"""Sweeps on a real dask cluster: a ``dask scheduler`` and two ``dask worker`` processes over TCP.

The cluster (the ``dask_cluster`` fixture of ``tests/conftest.py``) is started from the
environment's own ``dask`` command (random free
ports, one thread per worker, no dashboard, no nanny so that a worker can be
killed outright) and torn down by the fixture.  The sweeps -- through the Python
API (a ``distributed.Client``, a scheduler address, ``client.get_executor()``)
and through the command line's ``--scheduler`` -- must give the serial table,
and a worker killed while the sweep runs must lose no point silently.

The test that kills a worker is the last of the module (it leaves one worker).
"""

import io

import numpy as np
import pandas as pd
import pytest
from click.testing import CliRunner

from squeal.cli.app import cli
from squeal.solve.sweeps import sweep
from squeal.thesis.coupled import coupled_model

distributed = pytest.importorskip("distributed")

KC = np.linspace(50e6, 600e6, 8)
BAND = dict(fmin_hz=2000.0, fmax_hz=11000.0)


@pytest.fixture(scope="module")
def cluster(dask_cluster):
    return dask_cluster()


@pytest.fixture(scope="module")
def model():
    return coupled_model()


@pytest.fixture(scope="module")
def family(model):
    return model.reduced_family("kc", 11000.0)


@pytest.fixture(scope="module")
def serial(family):
    return sweep(family, KC, **BAND)


def _same_table(a, b):
    pd.testing.assert_frame_equal(a.reset_index(drop=True), b.reset_index(drop=True),
                                  check_exact=False, rtol=1e-9, atol=1e-9)


def test_python_api_client_address_and_executor_match_serial(cluster, family, serial):
    client = cluster["client"]
    with distributed.get_task_stream(client=client) as ts:
        by_client = sweep(family, KC, executor=client, **BAND)
    used = {client.scheduler_info(n_workers=-1)["workers"][t["worker"]]["name"]
            for t in ts.data if "worker" in t}
    assert used == {"w1", "w2"}, used                  # both worker processes did points
    with distributed.Client(cluster["address"], timeout=60, set_as_default=False) as own:
        by_address = sweep(family, KC, executor=own, **BAND)
    by_executor = sweep(family, KC, executor=client.get_executor(), **BAND)
    assert len(serial.table) > 0 and serial.table["unstable"].any()
    for r in (by_client, by_address, by_executor):
        assert r.errors.empty
        _same_table(r.table, serial.table)
        _same_table(r.branches, serial.branches)


def test_cli_scheduler_matches_serial(cluster):
    runner = CliRunner()
    args = ["sweep", "--kc", "50:600:8"]
    local = runner.invoke(cli, args)
    remote = runner.invoke(cli, args + ["--scheduler", cluster["address"]])
    assert local.exit_code == 0, local.output
    assert remote.exit_code == 0, remote.output
    a, b = pd.read_csv(io.StringIO(local.stdout)), pd.read_csv(io.StringIO(remote.stdout))
    assert len(a) > 0 and a["unstable"].any()
    _same_table(b, a)


def test_unreachable_scheduler_is_one_line_exit_2():
    r = CliRunner().invoke(cli, ["sweep", "--kc", "50:600:3", "--scheduler", "tcp://127.0.0.1:9",
                                    "--connect-timeout", "2"])
    assert r.exit_code == 2
    assert "Traceback" not in r.output
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and "cannot reach the dask scheduler" in lines[0]


def test_worker_killed_mid_sweep_loses_no_point(cluster, model):
    """Kill one worker (SIGKILL) when the first result arrives: every point is there or reported."""
    client, workers = cluster["client"], cluster["workers"]
    fam = model.family("kc")                           # direct solves: ~0.3 s a point
    values = np.linspace(50e6, 600e6, 10)
    killed = {}

    def on_progress(done, total):
        if killed:
            return
        busy = [a for a, keys in client.processing().items() if keys]
        info = client.scheduler_info(n_workers=-1)["workers"]
        name = info[busy[0]]["name"] if busy else "w2"
        workers[name].kill()
        workers[name].wait(10)
        killed.update(name=name, done=done, total=total, busy=bool(busy))

    res = sweep(fam, values, executor=client, progress=on_progress, timeout=120, **BAND)
    assert killed and killed["done"] < killed["total"]  # the kill happened mid-sweep,
    assert killed["busy"]                              # on a worker that was running a point
    assert workers[killed["name"]].poll() is not None
    got = set(res.table["point"]) | set(res.errors["point"])
    assert got == set(range(values.size))              # nothing silently missing
    ref = sweep(fam, values, **BAND).table                # eigenvalues point by point
    cols = ["point", "mode", "sigma", "f_hz"]
    _same_table(res.table[cols], ref[ref["point"].isin(set(res.table["point"]))][cols])
    if len(res.errors):                                # lost points carry the reason
        assert res.errors["error"].str.len().min() > 0
