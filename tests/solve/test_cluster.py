"""The warning for a dask scheduler reached over plain TCP from another host (:mod:`squeal.solve.cluster`).

No address here is contacted: the sweep's client is a stand-in that runs the
points on a thread pool and only reports a scheduler address.
"""

import warnings
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest

from squeal.solve.cluster import InsecureClusterWarning, plaintext_warning, warn_if_plaintext
from squeal.solve.sweeps import sweep

WARNED = ["tcp://10.0.0.5:8786", "10.0.0.5:8786", "TCP://10.0.0.5:8786", "tcp://[2001:db8::1]:8786",
          "tcp://scheduler.example.org:8786", "ws://10.0.0.5:8786", "tcp://0.0.0.0:8786"]
QUIET = ["tcp://127.0.0.1:8786", "tcp://127.0.1.1:8786", "127.0.0.1:8786", "tcp://localhost:8786",
         "tcp://[::1]:8786", "tls://10.0.0.5:8786", "wss://10.0.0.5:8786", "inproc://10.0.0.5/1/2",
         "tls://scheduler.example.org:8786"]


@pytest.mark.parametrize("address", WARNED)
def test_plain_address_to_another_host_is_warned(address):
    text = plaintext_warning(address, fix="use tls://")
    assert address in text and "neither encrypted nor authenticated" in text
    assert "run code on the workers" in text and text.endswith("; use tls://")
    assert "\n" not in text


@pytest.mark.parametrize("address", QUIET)
def test_loopback_or_encrypted_address_is_not_warned(address):
    assert plaintext_warning(address) is None


def test_address_of_the_wrong_type():
    with pytest.raises(TypeError, match="address must be a string"):
        plaintext_warning(8786)


class _Scheduler:
    def __init__(self, address):
        self.address = address


class _StandInClient:
    """What :func:`squeal.solve.sweeps.sweep` uses of a ``distributed.Client``, on a thread pool."""

    def __init__(self, address):
        self.scheduler = _Scheduler(address)
        self.pool = ThreadPoolExecutor(1)

    def scatter(self, obj, **kwargs):
        return obj

    def get_executor(self, **kwargs):
        return self.pool


def _system(p):
    return np.array([[2.0, p], [-1.0, 2.0]]) * 1e6, np.eye(2)


def test_sweep_warns_for_a_plain_client_to_another_host():
    client = _StandInClient("tcp://10.0.0.5:8786")
    with pytest.warns(InsecureClusterWarning, match="tcp://10.0.0.5:8786 is reached over tcp://") as w:
        res = sweep(_system, [0.0, 0.5], executor=client)
    assert w[0].filename == __file__                    # points at the caller's line
    assert "security=distributed.security.Security(" in str(w[0].message)
    assert res.errors.empty
    assert res.table.equals(sweep(_system, [0.0, 0.5]).table)


@pytest.mark.parametrize("address", ["tls://10.0.0.5:8786", "tcp://127.0.0.1:8786"])
def test_sweep_is_silent_for_tls_or_loopback(address):
    with warnings.catch_warnings():
        warnings.simplefilter("error", InsecureClusterWarning)
        res = sweep(_system, [0.0, 0.5], executor=_StandInClient(address))
    assert res.errors.empty


def test_warn_if_plaintext_ignores_objects_without_a_scheduler():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert warn_if_plaintext(ThreadPoolExecutor(1)) is None
