"""Fixtures shared by test files of several folders.

``dask_cluster``: starts a real dask scheduler and workers from the environment's
own ``dask`` command on 127.0.0.1 (free ports, one thread per worker, no
dashboard, no nanny so that a worker can be killed outright), used by
``tests/solve/test_sweeps_cluster.py`` (plain TCP) and
``tests/cli/test_cluster_tls.py`` (mutual TLS).  Every process it starts is
stopped by its own process id when the requesting module ends.

``no_table_cache``: the test computes every table afresh, whatever ``SQUEAL_TABLE_CACHE``
says (the disk cache of tables that ``make test`` shares with ``make book``,
:mod:`squeal.io.diskcache`): for the tests that recompute on purpose (round-off and
perturbation tests, cache behaviour).
"""

import contextlib
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from squeal.io.diskcache import no_disk_cache

DASK = Path(sys.executable).with_name("dask")
#: One BLAS thread per process and no inherited dask settings.
DASK_ENV = {k: v for k, v in dict(os.environ, OPENBLAS_NUM_THREADS="1", OMP_NUM_THREADS="1",
                                  MKL_NUM_THREADS="1").items() if not k.startswith("DASK_")}


@pytest.fixture
def no_table_cache():
    with no_disk_cache():
        yield


def _wait_for(path, proc, timeout):
    t0 = time.monotonic()
    while not path.exists():
        if proc.poll() is not None:
            raise RuntimeError(f"{proc.args[:2]} exited with {proc.returncode}")
        if time.monotonic() - t0 > timeout:
            raise TimeoutError(f"{path} not written within {timeout} s")
        time.sleep(0.1)


def _stop(procs, grace=5.0):
    """SIGTERM each process by its pid; SIGKILL those still running ``grace`` seconds later."""
    for p in reversed(procs):
        if p.poll() is None:
            os.kill(p.pid, signal.SIGTERM)
    deadline = time.monotonic() + grace
    for p in procs:
        try:
            p.wait(max(0.1, deadline - time.monotonic()))
        except subprocess.TimeoutExpired:   # a dask scheduler can linger after "End scheduler"
            os.kill(p.pid, signal.SIGKILL)
            p.wait()


@contextlib.contextmanager
def _cluster(d, node_args, client_kwargs, n_workers):
    import distributed

    procs, logs, client = [], [], None

    def start(*args):
        log = open(d / f"{args[0]}-{len(logs)}.log", "w")
        logs.append(log)
        procs.append(subprocess.Popen([str(DASK), *args, *node_args], stdout=log,
                                      stderr=subprocess.STDOUT, env=DASK_ENV, cwd=d))
        return procs[-1]

    sched_file = d / "scheduler.json"
    try:
        start("scheduler", "--host", "127.0.0.1", "--port", "0", "--no-dashboard",
              "--scheduler-file", str(sched_file))
        _wait_for(sched_file, procs[0], 60)
        address = json.loads(sched_file.read_text())["address"]
        workers = {}
        for k in range(1, n_workers + 1):
            name = f"w{k}"
            workers[name] = start("worker", address, "--nthreads", "1", "--no-nanny",
                                  "--no-dashboard", "--host", "127.0.0.1", "--name", name,
                                  "--local-directory", str(d / name))
        client = distributed.Client(address, timeout=60, set_as_default=False, **client_kwargs)
        client.wait_for_workers(n_workers, timeout=60)
        yield dict(address=address, client=client, procs=procs, workers=workers)
    finally:
        if client is not None:
            client.close()
        _stop(procs)
        for log in logs:
            log.close()


@pytest.fixture(scope="module")
def dask_cluster(tmp_path_factory):
    """A factory: ``dask_cluster(node_args=(), client_kwargs={}, n_workers=2)`` -> cluster dict.

    The dict has the scheduler ``address``, the ``client`` (a ``distributed.Client``),
    the started ``procs`` and the worker processes by name (``workers``).  The
    clusters are stopped at the end of the requesting test module.
    """
    pytest.importorskip("distributed")
    if not DASK.exists():
        pytest.skip(f"the dask executable is missing ({DASK})")
    with contextlib.ExitStack() as stack:
        def make(node_args=(), client_kwargs=None, n_workers=2):
            d = tmp_path_factory.mktemp("dask")
            return stack.enter_context(_cluster(d, list(node_args), dict(client_kwargs or {}),
                                                n_workers))
        yield make


@contextlib.contextmanager
def _chromium(width, height, page_load_timeout):
    import shutil
    import tempfile

    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    profile = tempfile.mkdtemp(prefix="squeal-chromium-")
    opts = webdriver.ChromeOptions()
    opts.binary_location = shutil.which("chromium") or "/usr/bin/chromium"
    for arg in ("--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
                "--disable-background-networking", "--disable-component-update",
                "--disable-sync", "--no-first-run", "--disable-dev-shm-usage",
                f"--user-data-dir={profile}", f"--window-size={width},{height}"):
        opts.add_argument(arg)
    opts.set_capability("goog:loggingPrefs", {"browser": "ALL", "performance": "ALL"})
    driver = webdriver.Chrome(service=Service(shutil.which("chromedriver") or "/usr/bin/chromedriver"),
                              options=opts)
    try:
        driver.set_page_load_timeout(page_load_timeout)
        yield driver
    finally:
        driver.quit()
        shutil.rmtree(profile, ignore_errors=True)


@pytest.fixture(scope="module")
def headless_chromium():
    """A factory: ``headless_chromium(width, height, page_load_timeout)`` -> a selenium driver.

    Headless Chromium on a fresh temporary profile, with nothing of its own on the network
    (no QUIC, sync, component updates or background requests) and the browser and
    performance logs on (the browser tests read both). Quit at the end of the module.
    """
    pytest.importorskip("selenium")
    with contextlib.ExitStack() as stack:
        yield lambda width, height, page_load_timeout=120: stack.enter_context(
            _chromium(width, height, page_load_timeout))
