"""A sweep cluster only its owner can use: a ``dask scheduler`` and two workers with mutual TLS.

The test makes its own certificates with ``openssl``, running the README's
commands (section "On a cluster, securely") twice into a temporary directory:
a CA whose certificates the cluster (``node``) and its owner hold, and another
CA with a stranger's certificate.  The scheduler and two workers
are started on 127.0.0.1 (free ports) with ``--tls-ca-file/--tls-cert/--tls-key``.
With the owner's certificate a sweep through Python
(``Client(..., security=Security(...))``), through ``squeal sweep --scheduler
tls://... --tls-*`` and through dask's ``DASK_DISTRIBUTED__COMM__TLS__*``
variables gives the serial table.  Without a certificate, over plain ``tcp://``,
with a certificate signed by another CA, or trusting another CA, ``squeal
sweep`` is refused at once (well within the connect timeout) with one line on
stderr, exit status 2 and no traceback -- also as its own process.  Every
process the test starts is stopped by its own process id.

The warning for a plain ``tcp://`` address to another host is tested without
one: the address is never contacted (``distributed.Client`` is replaced by one
that fails at once).
"""

import copy
import io
import os
import shutil
import socket
import ssl
import subprocess
import sys
import time
import warnings
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from click.testing import CliRunner

from squeal.cli.app import cli
from squeal.solve.cluster import InsecureClusterWarning
from squeal.solve.sweeps import sweep
from squeal.thesis.coupled import coupled_model

dask = pytest.importorskip("dask")
distributed = pytest.importorskip("distributed")
security = pytest.importorskip("distributed.security")

BIN = Path(sys.executable).parent
KC = np.linspace(50e6, 600e6, 6)
BAND = dict(fmin_hz=2000.0, fmax_hz=11000.0)
CLI_KC = ["sweep", "--kc", "50:600:6"]
ENV = dict(os.environ, OPENBLAS_NUM_THREADS="1", OMP_NUM_THREADS="1", MKL_NUM_THREADS="1")
ENV = {k: v for k, v in ENV.items() if not k.startswith("DASK_")}   # no inherited dask settings
#: Seconds a refused connection may take at most (the connect timeout given is longer still).
REFUSED_WITHIN = 8.0


README = Path(__file__).resolve().parents[2] / "README.md"


def _readme_certificate_commands():
    """The README's commands that make a CA and its certificates (section "On a cluster, securely")."""
    section = README.read_text().split("**On a cluster, securely.**", 1)[1]
    block = section.split("```bash\n", 1)[1].split("```", 1)[0].splitlines()
    upto = next(i for i, line in enumerate(block) if line.startswith("done"))
    return "\n".join(block[:upto + 1]) + "\n"


def _make_pki(d):
    """Run the README's commands in ``d``: ``ca.pem``, and ``node`` and ``me`` certificates it signed."""
    d.mkdir()
    subprocess.run(["bash", "-euo", "pipefail", "-c", _readme_certificate_commands()], cwd=d,
                   check=True, capture_output=True, timeout=60)
    return {name: dict(ca=str(d / "ca.pem"), cert=str(d / f"{name}.pem"),
                       key=str(d / f"{name}.key")) for name in ("node", "me")}


@pytest.fixture(scope="module")
def certs(tmp_path_factory):
    """``node`` (scheduler, workers) and ``owner`` from one CA; ``stranger`` from another CA."""
    assert shutil.which("openssl"), "the test makes its certificates with openssl (Debian: openssl)"
    d = tmp_path_factory.mktemp("pki")
    ours, theirs = _make_pki(d / "ours"), _make_pki(d / "theirs")
    return dict(node=ours["node"], owner=ours["me"], stranger=theirs["me"])


def _tls_args(c):
    return ["--tls-ca-file", c["ca"], "--tls-cert", c["cert"], "--tls-key", c["key"]]


def _security(c):
    return security.Security(tls_ca_file=c["ca"], tls_client_cert=c["cert"],
                             tls_client_key=c["key"], require_encryption=True)


@pytest.fixture(scope="module")
def cluster(dask_cluster, certs):
    """A TLS scheduler and two TLS workers on 127.0.0.1, and the owner's client."""
    return dask_cluster(node_args=_tls_args(certs["node"]),
                        client_kwargs=dict(security=_security(certs["owner"])))


@pytest.fixture(scope="module")
def family():
    return coupled_model().reduced_family("kc", 11000.0)


@pytest.fixture(scope="module")
def serial(family):
    return sweep(family, KC, **BAND)


@pytest.fixture(scope="module")
def serial_csv():
    r = CliRunner().invoke(cli, CLI_KC)
    assert r.exit_code == 0, r.output
    table = pd.read_csv(io.StringIO(r.stdout))
    assert len(table) > 0 and table["unstable"].any()
    return table


def _same_table(a, b):
    pd.testing.assert_frame_equal(a.reset_index(drop=True), b.reset_index(drop=True),
                                  check_exact=False, rtol=1e-9, atol=1e-9)


def test_cluster_speaks_tls_only(cluster):
    assert cluster["address"].startswith("tls://127.0.0.1:")
    assert cluster["client"].scheduler.address == cluster["address"]   # what the warning reads
    workers = cluster["client"].scheduler_info(n_workers=-1)["workers"]
    assert sorted(w["name"] for w in workers.values()) == ["w1", "w2"]
    assert all(a.startswith("tls://127.0.0.1:") for a in workers)


def test_python_client_with_certificate_matches_serial(cluster, family, serial):
    client = cluster["client"]
    with warnings.catch_warnings():
        warnings.simplefilter("error", InsecureClusterWarning)  # tls:// on 127.0.0.1: none
        with distributed.get_task_stream(client=client) as ts:
            res = sweep(family, KC, executor=client, **BAND)
    used = {client.scheduler_info(n_workers=-1)["workers"][t["worker"]]["name"]
            for t in ts.data if "worker" in t}
    assert used == {"w1", "w2"}, used
    assert res.errors.empty
    _same_table(res.table, serial.table)
    _same_table(res.branches, serial.branches)


def test_cli_with_certificate_matches_serial(cluster, certs, serial_csv):
    r = CliRunner().invoke(cli, CLI_KC + ["--scheduler", cluster["address"],
                                          *_tls_args(certs["owner"])])
    assert r.exit_code == 0, r.output
    assert r.stderr == ""                                      # no warning over tls://
    _same_table(pd.read_csv(io.StringIO(r.stdout)), serial_csv)


def test_cli_certificate_from_dask_environment_variables(cluster, certs, serial_csv):
    """No --tls-* options: the certificate from ``DASK_DISTRIBUTED__COMM__TLS__*``, parsed by dask."""
    c = certs["owner"]
    env = {"DASK_DISTRIBUTED__COMM__TLS__CA_FILE": c["ca"],
           "DASK_DISTRIBUTED__COMM__TLS__CLIENT__CERT": c["cert"],
           "DASK_DISTRIBUTED__COMM__TLS__CLIENT__KEY": c["key"]}
    saved = copy.deepcopy(dask.config.config)
    try:
        dask.config.refresh(env=dict(ENV, **env))      # what dask does at import
        assert dask.config.get("distributed.comm.tls.client.cert") == c["cert"]
        r = CliRunner().invoke(cli, CLI_KC + ["--scheduler", cluster["address"]])
    finally:
        dask.config.config.clear()
        dask.config.config.update(saved)
    assert dask.config.get("distributed.comm.tls.client.cert") is None
    assert r.exit_code == 0, r.output
    assert r.stderr == ""
    _same_table(pd.read_csv(io.StringIO(r.stdout)), serial_csv)


def test_scheduler_demands_a_client_certificate(cluster, certs):
    """Below dask: a TLS client that trusts the scheduler but shows no certificate is cut off."""
    host, port = cluster["address"].removeprefix("tls://").rsplit(":", 1)
    ctx = ssl.create_default_context(cafile=certs["node"]["ca"])
    ctx.check_hostname = False
    with socket.create_connection((host, int(port)), timeout=10) as raw:
        with pytest.raises((ssl.SSLError, ConnectionError)):
            with ctx.wrap_socket(raw) as tls:
                tls.sendall(b"\0" * 8)
                assert tls.recv(8) == b""                       # closed, or raises


def _refusals(cluster, certs):
    """(case, extra arguments, a fragment of the one-line error)."""
    tls, tcp = cluster["address"], cluster["address"].replace("tls://", "tcp://")
    owner, stranger = certs["owner"], certs["stranger"]
    return [
        ("no certificate", ["--scheduler", tls], "needs this client's certificate"),
        ("plain tcp to the TLS port", ["--scheduler", tcp], "closed the connection"),
        ("certificate from another CA", ["--scheduler", tls, "--tls-ca-file", owner["ca"],
                                         "--tls-cert", stranger["cert"], "--tls-key",
                                         stranger["key"]], "refused the TLS connection"),
        ("trusting another CA", ["--scheduler", tls, *_tls_args(stranger)],
         "has a certificate that --tls-ca-file does not verify"),
    ]


def _check_one_line(code, stdout, stderr, fragment):
    assert code == 2, (code, stderr)
    assert stdout == "" and "Traceback" not in stderr and "Exception" not in stderr, stderr
    lines = stderr.strip().splitlines()
    assert len(lines) == 1, stderr
    assert lines[0].startswith("squeal sweep: error: ") and fragment in lines[0], lines[0]


def test_strangers_are_refused_at_once_in_one_line(cluster, certs):
    for case, args, fragment in _refusals(cluster, certs):
        t0 = time.monotonic()
        r = CliRunner().invoke(cli, CLI_KC + args + ["--connect-timeout", "30"])
        elapsed = time.monotonic() - t0
        _check_one_line(r.exit_code, r.stdout, r.stderr, fragment)
        assert elapsed < REFUSED_WITHIN, (case, elapsed)     # refused, not timed out


def test_a_stranger_is_refused_by_the_squeal_process(cluster, certs):
    """The real ``squeal`` command, a certificate from another CA: one line, exit 2, no traceback at exit."""
    case, args, fragment = _refusals(cluster, certs)[2]
    t0 = time.monotonic()
    r = subprocess.run([str(BIN / "squeal"), *CLI_KC, *args, "--connect-timeout", "30"], env=ENV,
                       capture_output=True, text=True, timeout=120)
    elapsed = time.monotonic() - t0
    _check_one_line(r.returncode, r.stdout, r.stderr, fragment)
    assert elapsed < 100, elapsed                       # start-up included (loaded machines)
    assert all(p.poll() is None for p in cluster["procs"])   # the cluster still runs


def test_the_cluster_still_works_after_the_refusals(cluster, family, serial):
    res = sweep(family, KC[:2], executor=cluster["client"], **BAND)
    assert res.errors.empty
    _same_table(res.table, serial.table[serial.table["point"] < 2])


#: Bad TLS arguments, found before any connection: (arguments, fragment of the one-line error).
BAD = [
    (["--scheduler", ""], "empty scheduler address"),
    (["--scheduler", "  "], "empty scheduler address"),
    (["--tls-cert", "{owner[cert]}"], "secure a --scheduler connection"),
    (["--scheduler", "tcp://127.0.0.1:9", "--tls-ca-file", "{owner[ca]}", "--tls-cert",
      "{owner[cert]}"], "--tls-ca-file, --tls-cert need a tls:// scheduler address"),
    (["--scheduler", "tls://127.0.0.1:9"], "a tls:// scheduler needs this client's certificate"),
    (["--scheduler", "tls://127.0.0.1:9", "--tls-cert", "{owner[cert]}"],
     "give --tls-ca-file and --tls-cert together"),
    (["--scheduler", "tls://127.0.0.1:9", "--tls-ca-file", "{owner[ca]}", "--tls-cert",
      "{owner[cert]}", "--tls-key", "{stranger[key]}"], "cannot load the TLS certificate or key"),
    (["--scheduler", "tls://127.0.0.1:9", "--tls-ca-file", "{owner[ca]}", "--tls-cert",
      "{owner[key]}.missing"], "does not exist"),
]


@pytest.mark.parametrize("args, fragment", BAD, ids=[" ".join(a[:2]) + f" #{i}"
                                                     for i, (a, _) in enumerate(BAD)])
def test_bad_tls_arguments_are_one_line_exit_2(args, fragment, certs):
    t0 = time.monotonic()
    r = CliRunner().invoke(cli, ["sweep", "--kc", "100,200", "--connect-timeout", "30"]
                           + [a.format(**certs) for a in args])
    _check_one_line(r.exit_code, r.stdout, r.stderr, fragment)
    assert time.monotonic() - t0 < REFUSED_WITHIN


class _UnreachableClient:
    """Stands in for ``distributed.Client``: fails as an unreachable host would, contacting nobody."""

    opened = []

    def __init__(self, address, **kwargs):
        self.opened.append(address)
        raise OSError(f"Timed out trying to connect to {address} after {kwargs['timeout']} s")


@pytest.mark.parametrize("address", ["tcp://10.0.0.5:8786", "10.0.0.5:8786",
                                     "tcp://scheduler.example.org:8786"])
def test_plain_tcp_to_another_host_is_warned_not_refused(address, monkeypatch):
    monkeypatch.setattr(distributed, "Client", _UnreachableClient)
    _UnreachableClient.opened.clear()
    r = CliRunner().invoke(cli, ["sweep", "--kc", "100,200", "--scheduler", address,
                                 "--connect-timeout", "1"])
    assert _UnreachableClient.opened == [address]            # it did try to connect
    assert r.exit_code == 2 and "Traceback" not in r.stderr
    warning, error = r.stderr.strip().splitlines()
    assert warning.startswith("squeal sweep: warning: ") and address in warning
    assert "neither encrypted nor authenticated" in warning and "--tls-ca-file" in warning
    assert error.startswith("squeal sweep: error: ") and "cannot reach" in error


@pytest.mark.parametrize("address", ["tcp://127.0.0.1:9", "tcp://localhost:9", "tcp://[::1]:9"])
def test_plain_tcp_on_the_loopback_is_not_warned(address, monkeypatch):
    monkeypatch.setattr(distributed, "Client", _UnreachableClient)
    r = CliRunner().invoke(cli, ["sweep", "--kc", "100,200", "--scheduler", address,
                                 "--connect-timeout", "1"])
    assert r.exit_code == 2
    assert len(r.stderr.strip().splitlines()) == 1 and "warning" not in r.stderr
