"""``squeal sweep``: complex modes of the coupled model over K_c, K_s or mu, tracked (thesis Ch 7-8).

One of ``--kc``, ``--ks``, ``--mu`` is a range (``START:STOP:COUNT``) or a list.
K_c and mu sweeps project the model's linear family once
(:meth:`squeal.thesis.coupled.CoupledModel.reduced_family`, ``--method
projected``) or solve its matrices directly; a K_s sweep builds the model at each
point (:class:`squeal.cli.points.KsPoint`).  Points run serially, on a process
pool (``--workers N``) or on a dask cluster (``--scheduler ADDRESS``), all through
:func:`squeal.solve.sweeps.sweep`; a point that failed or was lost is reported
(stderr, exit status 1), never dropped silently.

A cluster only its owner can use: ``--scheduler tls://HOST:PORT --tls-ca-file CA
--tls-cert CERT --tls-key KEY`` connects with mutual TLS (dask's
``distributed.security.Security``; without the options, dask's configuration
``distributed.comm.tls.*``).  The client connects before the model is built, so
a refusal (no certificate, one from another CA, a scheduler whose certificate
the CA did not sign) ends the command at once with one line (exit status 2).  A
plain ``tcp://`` address to another host is warned about on stderr
(:func:`squeal.solve.cluster.plaintext_warning`), not refused.

``--model brake.toml``: the sweep runs on one's own brake (:mod:`squeal.cli.own`).
"""

from __future__ import annotations

import re
import ssl
import warnings
from concurrent.futures import ProcessPoolExecutor

import click
import distributed
import distributed.security

from squeal.cli.common import MN, Band, Values, info, one_line, package_errors, progress_bar, write_table
from squeal.cli.model_options import coupled_kwargs, model_options
from squeal.cli.own import MODEL_OPTION, OwnKsPoint, band_of, load, overrides, refuse_thesis_options
from squeal.cli.plot import root_locus_figure
from squeal.cli.points import KsPoint
from squeal.io import checks
from squeal.solve.cluster import InsecureClusterWarning, plaintext_warning
from squeal.solve.sweeps import sweep as run_sweep
from squeal.solve.threads import one_blas_thread
from squeal.thesis.coupled import CoupledOptions, coupled_model

__all__ = ["sweep", "sweep_table", "PARAMS"]

#: Swept parameter -> (CSV column, axis label, factor from the command line's unit to SI).
PARAMS = {"kc": ("kc_mn_per_m", "contact stiffness K_c (MN/m)", MN),
          "ks": ("ks_mn_per_m", "support stiffness K_s (MN/m)", MN),
          "mu": ("mu", "friction coefficient mu", 1.0)}


#: Quantity kind (squeal.io.checks) of each swept parameter.
_KIND = {"kc": "contact_stiffness", "ks": "spring_stiffness", "mu": "friction"}


def sweep_table(result, param):
    """The CSV table of a :class:`squeal.solve.sweeps.SweepResult` (parameter in command-line units)."""
    col, _, factor = PARAMS[param]
    t = result.table
    out = t[["point", "mode", "branch", "sigma", "f_hz", "sigma_ansys", "zeta", "unstable"]].copy()
    out.insert(0, col, t["param"].astype(float) / factor)
    out = out.rename(columns={"sigma": "sigma_per_s", "sigma_ansys": "sigma_2pi_per_s"})
    out["mode"] += 1
    return out


def _swept(kc, ks, mu):
    ranges = [name for name, v in (("kc", kc), ("ks", ks), ("mu", mu)) if v.size > 1]
    if len(ranges) > 1:
        raise click.UsageError(f"sweep one parameter at a time: {', '.join('--' + r for r in ranges)} "
                               "are each a range")
    return ranges[0] if ranges else "kc"


#: The command line's way to secure a plain connection (appended to the warning).
CLI_FIX = ("use its tls:// address with --tls-ca-file, --tls-cert and --tls-key (README: "
           "'On a cluster, securely')")
_TLS_OPTIONS = "--tls-ca-file, --tls-cert and --tls-key"


def _security(address, ca_file, cert, key):
    """The client's ``distributed.security.Security`` for ``address``, checked before connecting.

    Certificates given on the command line (all of them ``tls://`` only), else
    dask's configuration (``distributed.comm.tls.*``, also read from
    ``DASK_DISTRIBUTED__COMM__TLS__*``).  A ``tls://`` address without a client
    certificate, or a certificate or key that does not load, is a usage error.
    """
    scheme = address.partition("://")[0].lower() if "://" in address else "tcp"
    given = [name for name, v in (("--tls-ca-file", ca_file), ("--tls-cert", cert),
                                  ("--tls-key", key)) if v]
    if given:
        if scheme != "tls":
            raise click.BadParameter(f"{', '.join(given)} need a tls:// scheduler address, "
                                     f"got {address!r}", param_hint="--scheduler")
        if not (ca_file and cert):
            raise click.BadParameter("give --tls-ca-file and --tls-cert together (and --tls-key "
                                     "unless the key is in the certificate file)",
                                     param_hint="--tls-ca-file/--tls-cert")
        security = distributed.security.Security(tls_ca_file=ca_file, tls_client_cert=cert,
                                                 tls_client_key=key, require_encryption=True)
    else:
        security = distributed.security.Security()     # the dask configuration
    if scheme == "tls":
        try:
            context = security.get_connection_args("client")["ssl_context"]
        except (OSError, ValueError) as e:              # ssl.SSLError is an OSError
            raise click.BadParameter(f"cannot load the TLS certificate or key ({one_line(e)})",
                                     param_hint="--tls-cert/--tls-key") from e
        if context is None:
            raise click.BadParameter(
                f"a tls:// scheduler needs this client's certificate: give {_TLS_OPTIONS} (or set "
                "distributed.comm.tls.ca-file and distributed.comm.tls.client.cert/key in the dask "
                "configuration)", param_hint="--scheduler")
    elif security.require_encryption:
        raise click.BadParameter(f"the dask configuration requires encryption "
                                 f"(distributed.comm.require-encryption): {address!r} is not a "
                                 "tls:// address", param_hint="--scheduler")
    return security


def _refusal(address, error, connect_timeout):
    """One line saying why the scheduler at ``address`` could not be used (TLS refusal, closed, silent)."""
    chain = [error]
    while len(chain) < 10 and (chain[-1].__cause__ or chain[-1].__context__) is not None:
        chain.append(chain[-1].__cause__ or chain[-1].__context__)
    for e in chain:
        if isinstance(e, ssl.SSLCertVerificationError):
            return (f"the dask scheduler at {address!r} has a certificate that --tls-ca-file does not "
                    f"verify ({e.verify_message or e.reason}): not the cluster's CA, or not its "
                    "scheduler")
    text = " ".join(str(e) for e in chain)
    reason = re.search(r"\[SSL: \w+\] ([^(]+?) \(", text)
    closed = isinstance(error, distributed.comm.CommClosedError)
    if closed or reason:
        cause = next((e for e in chain[1:] if isinstance(e, OSError) and e.strerror), None)
        why = reason.group(1) if reason else cause.strerror if cause is not None else "closed"
        why = re.sub(r"\s*\(_ssl\.c:\d+\)", "", why)
        if address.lower().startswith("tls://"):
            return (f"the dask scheduler at {address!r} refused the TLS connection ({why.lower()}): "
                    "it accepts only a --tls-cert signed by the CA of the cluster's certificates")
        return (f"the dask scheduler at {address!r} closed the connection ({why.lower()}); if it "
                f"requires TLS, use its tls:// address with {_TLS_OPTIONS}")
    return (f"cannot reach the dask scheduler at {address!r} within {connect_timeout:g} s "
            f"({type(error).__name__})")


def _client(address, connect_timeout, security):
    """A dask client on the scheduler at ``address`` (a clear one-line error if it does not answer or refuses)."""
    try:
        return distributed.Client(address, set_as_default=False, timeout=connect_timeout,
                                  security=security)
    except (OSError, TimeoutError, ValueError) as e:
        raise click.BadParameter(_refusal(address, e, connect_timeout),
                                 param_hint="--scheduler") from e


@click.command()
@click.option("--kc", type=Values("MN/m"), default="350", show_default=True,
              help="Contact stiffness K_c, MN/m: one value, A,B,C or START:STOP:COUNT "
                   "(Ch 7: 50:600:12).")
@click.option("--ks", type=Values("MN/m"), default="24", show_default=True,
              help="Support stiffness K_s per pad, MN/m: one value, A,B,C or START:STOP:COUNT "
                   "(§7.3.2: 2.4,24,240).")
@click.option("--mu", type=Values("[-]"), default="0.4", show_default=True,
              help="Friction coefficient mu, dimensionless: one value, A,B,C or START:STOP:COUNT.")
@click.option("--method", type=click.Choice(("projected", "direct")), default=None,
              help="Eigen-solver: 'projected' on the component-mode basis (default for K_c and "
                   "mu) or 'direct' sparse shift-invert (default for K_s).")
@click.option("--band", type=Band(), default="2000:11000", show_default=True,
              help="Frequency band LO:HI, Hz.")
@model_options
@MODEL_OPTION
@click.option("--workers", type=click.IntRange(min=1), default=None, metavar="N",
              help="Run the points on a pool of N local processes.")
@click.option("--scheduler", default=None, metavar="ADDRESS",
              help="Run the points on a dask distributed cluster (e.g. tls://10.0.0.5:8786; a "
                   "tcp:// address to another host is unencrypted and unauthenticated: warned).")
@click.option("--tls-ca-file", type=click.Path(exists=True, dir_okay=False), default=None,
              metavar="CA", help="With a tls:// --scheduler: the CA certificate (PEM) that signed "
                                  "the cluster's certificates (default: dask's configuration).")
@click.option("--tls-cert", type=click.Path(exists=True, dir_okay=False), default=None,
              metavar="CERT", help="With a tls:// --scheduler: this client's certificate (PEM), "
                                    "signed by that CA.")
@click.option("--tls-key", type=click.Path(exists=True, dir_okay=False), default=None,
              metavar="KEY", help="With a tls:// --scheduler: the private key of --tls-cert "
                                   "(PEM; not needed if it is in the certificate file).")
@click.option("--connect-timeout", type=float, default=10.0, show_default=True, metavar="SECONDS",
              help="With --scheduler: seconds to wait for the scheduler to answer.")
@click.option("--timeout", type=float, default=None, metavar="SECONDS",
              help="With --workers/--scheduler: report points not finished after this many "
                   "seconds as failed (default: wait).")
@click.option("--png", type=click.Path(dir_okay=False, writable=True), default=None,
              help="Also write the root-locus figure (sigma/2pi vs f, sigma vs the parameter).")
@click.option("-o", "--output", type=click.Path(dir_okay=False, writable=True), default=None,
              help="CSV file (default: stdout).")
@click.pass_context
@package_errors
def sweep(ctx, kc, ks, mu, method, band, model_file, workers, scheduler, tls_ca_file, tls_cert,
          tls_key, connect_timeout, timeout, png, output, **model):
    """Complex modes over a range of K_c, K_s or mu, tracked into branches.

    Writes one row per (point, mode): the swept parameter (kc_mn_per_m in
    MN/m, ks_mn_per_m in MN/m or mu), point, mode, branch (tracked label),
    sigma_per_s (1/s), f_hz (Hz), sigma_2pi_per_s (1/s), zeta, unstable.

    With --model FILE: your own brake; the parameters not swept and the band
    come from the file unless given here.

    Example: squeal sweep --kc 50:600:12 --workers 2 --png loci.png -o sweep.csv
    """
    if workers and scheduler:
        raise click.UsageError("give --workers or --scheduler, not both")
    param = _swept(kc, ks, mu)
    options = coupled_kwargs(model)
    values = {"kc": kc, "ks": ks, "mu": mu}[param] * PARAMS[param][2]
    point = dict(kc=float(kc[0] * MN), ks=float(ks[0] * MN), mu=float(mu[0]))
    own = None
    if model_file is not None:
        refuse_thesis_options(model)
        own = load(model_file)
        fixed = {k: v for k, v in overrides(ctx, kc=kc[0], ks=ks[0], mu=mu[0]).items() if k != param}
        band = band_of(ctx, band, own, band)
        for v in values:                               # the package's checks, before any work
            checks.quantity(_KIND[param], param, float(v),
                            allow_extreme=own.options.get("allow_extreme", False))
    else:
        for v in values:                               # the package's checks, before any work
            CoupledOptions(**dict(point, **{param: float(v)}), **options).validate()
    client = None
    if scheduler is not None:   # connect first: a refused certificate costs no model build
        if not scheduler.strip():
            raise click.BadParameter("empty scheduler address", param_hint="--scheduler")
        security = _security(scheduler, tls_ca_file, tls_cert, tls_key)
        insecure = plaintext_warning(scheduler, fix=CLI_FIX)
        if insecure:
            click.echo(f"{ctx.command_path}: warning: {insecure}", err=True)
        client = _client(scheduler, connect_timeout, security)
    elif tls_ca_file or tls_cert or tls_key:
        raise click.UsageError(f"{_TLS_OPTIONS} secure a --scheduler connection: give --scheduler "
                               "tls://HOST:PORT")
    try:
        with progress_bar(ctx, "building the coupled model", total=len(values)) as bar:
            if param == "ks":
                method = method or "direct"
                if own is not None:
                    fn = OwnKsPoint(own.path, tuple(band), method, tuple(sorted(fixed.items())))
                else:
                    fn = KsPoint(point["kc"], point["mu"], tuple(band), method, options)
                kind = "modes"
            else:
                method = method or "projected"
                if own is not None:
                    m = own.build(**fixed)
                    fmax = band[1]
                else:
                    m = coupled_model(**point, **options)
                    fmax = max(band[1], 11000.0)
                fn = m.reduced_family(param, fmax) if method == "projected" else m.family(param)
                kind = "system"
            bar.label(f"sweep over {param} ({method})")
            # one BLAS thread per worker: the workers share the cores (squeal.solve.threads)
            pool = ProcessPoolExecutor(workers, initializer=one_blas_thread) if workers else None
            try:
                with warnings.catch_warnings():
                    warnings.simplefilter("ignore", RuntimeWarning)  # failures are reported below
                    warnings.simplefilter("ignore", InsecureClusterWarning)  # warned above
                    res = run_sweep(fn, values, kind=kind, fmin_hz=band[0], fmax_hz=band[1],
                                    executor=pool or client, progress=bar.update, timeout=timeout)
            finally:
                if pool is not None:
                    pool.shutdown(wait=False, cancel_futures=True)
    finally:
        if client is not None:
            client.close()
    table = sweep_table(res, param)
    write_table(table, output)
    if png:
        col, label, _ = PARAMS[param]
        root_locus_figure(table, col, label).savefig(png, dpi=120)
        info(ctx, f"wrote {png}")
    if len(res.errors):
        col, _, factor = PARAMS[param]
        lost = "; ".join(f"point {int(r.point)} ({col} = {float(r.param) / factor:g}): "
                         f"{one_line(r.error)[:160]}" for r in res.errors.itertuples())
        raise click.ClickException(f"{len(res.errors)} of {len(values)} points failed: {lost}")
