"""Whether a dask scheduler address is encrypted and authenticated: the warning for plain ``tcp://``.

A dask scheduler and its workers execute whatever pickled function a connecting
client sends them.  Over ``tls://`` with mutual authentication (dask's
``distributed.security.Security``: a CA, and a certificate it signed for every
scheduler, worker and client) only the holders of such a certificate can
connect, and the traffic is encrypted.  Over plain ``tcp://`` anyone who can
reach the port can run code as the workers' user and read every model sent;
on the loopback interface (``127.0.0.0/8``, ``::1``, ``localhost``) that is
only someone already on this machine.

:func:`plaintext_warning` gives the one-line warning for an address that is
neither (an unencrypted scheme to another host); :func:`warn_if_plaintext`
issues it as an :class:`InsecureClusterWarning` for a client's scheduler.  A
warning, not a refusal: a private network may be trusted.  Nothing here imports
dask (a client is recognised by its ``scheduler.address``).
"""

from __future__ import annotations

import ipaddress
import warnings
from urllib.parse import urlsplit

__all__ = ["InsecureClusterWarning", "PLAINTEXT_SCHEMES", "plaintext_warning", "warn_if_plaintext"]

#: dask communication schemes that neither encrypt nor authenticate (no scheme means ``tcp``).
PLAINTEXT_SCHEMES = ("tcp", "ws", "ucx")

#: How to secure the connection from Python (the command line gives its own options).
PYTHON_FIX = ("open the client on the scheduler's tls:// address with "
              "security=distributed.security.Security(tls_ca_file=..., tls_client_cert=..., "
              "tls_client_key=..., require_encryption=True)")


class InsecureClusterWarning(UserWarning):
    """A sweep runs on a dask scheduler reached over an unencrypted, unauthenticated connection."""


def _is_loopback(host: str) -> bool:
    if host.lower() == "localhost" or host.lower().endswith(".localhost"):
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:          # a host name: not known to be this machine
        return False


def plaintext_warning(address, fix=PYTHON_FIX):
    """The warning for a scheduler address that is unencrypted and not on the loopback, else ``None``.

    Parameters
    ----------
    address : str
        A dask address, ``scheme://host:port`` or ``host:port`` (dask's default
        scheme ``tcp``); IPv6 hosts in brackets (``tcp://[::1]:8786``).
    fix : str
        How to secure it, appended to the warning.

    Returns
    -------
    str or None
        One line naming the address, what an unauthenticated scheduler exposes
        and ``fix``; ``None`` for ``tls://`` (or another encrypted scheme), for
        a loopback host and for an address without a host (``inproc://``).

    Examples
    --------
    >>> plaintext_warning("tcp://127.0.0.1:8786") is None
    True
    >>> plaintext_warning("tls://10.0.0.5:8786") is None
    True
    >>> "neither encrypted nor authenticated" in plaintext_warning("tcp://10.0.0.5:8786")
    True
    """
    if not isinstance(address, str):
        raise TypeError(f"address must be a string, got {type(address).__name__}")
    scheme, sep, rest = address.strip().partition("://")
    if not sep:
        scheme, rest = "tcp", address.strip()
    if scheme.lower() not in PLAINTEXT_SCHEMES:
        return None
    try:
        host = urlsplit("//" + rest).hostname
    except ValueError:          # not a host[:port]: dask will refuse it with its own error
        return None
    if not host or _is_loopback(host):
        return None
    return (f"the dask scheduler at {address} is reached over {scheme}://, neither encrypted nor "
            "authenticated: anyone who can reach its port can run code on the workers and read "
            f"the models sent; {fix}")


def warn_if_plaintext(client, stacklevel=2):
    """Issue :func:`plaintext_warning` for a dask client's scheduler, as an :class:`InsecureClusterWarning`.

    Parameters
    ----------
    client : object
        A ``distributed.Client`` (its ``scheduler.address`` is read; an object
        without one is ignored).
    stacklevel : int
        Passed to :func:`warnings.warn` (2: the caller of this function).

    Returns
    -------
    str or None
        The warning issued, or ``None``.

    Examples
    --------
    >>> class Client:
    ...     class scheduler:
    ...         address = "tcp://127.0.0.1:8786"
    >>> warn_if_plaintext(Client()) is None
    True
    """
    address = getattr(getattr(client, "scheduler", None), "address", None)
    message = plaintext_warning(address) if isinstance(address, str) else None
    if message is not None:
        warnings.warn(message, InsecureClusterWarning, stacklevel=stacklevel + 1)
    return message
