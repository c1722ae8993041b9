"""Shared pieces of the command line: parameter types with units, CSV output, one-line errors, progress.

Every command is thin: it parses its options (in the units its ``--help``
states), converts them to SI, calls the package's public API and writes a CSV
table.  Bad arguments -- whether click or the package finds them (a
``ValueError`` or ``TypeError`` raised by the API) -- end the command with one
line on stderr and exit status 2 (:class:`OneLineGroup`, :func:`package_errors`).
"""

from __future__ import annotations

import functools
import sys

import click
import numpy as np
import pandas as pd

from squeal.io import checks
from squeal.io.deferred import rich_console, rich_progress
from squeal.solve.lcp import ContactError

__all__ = ["OneLineGroup", "package_errors", "Band", "Values", "write_table", "progress_bar",
           "one_line", "MN", "GPA"]

#: N/m per MN/m and Pa per GPa (the command line's stiffness and modulus units).
MN = 1e6
GPA = 1e9


def one_line(text) -> str:
    """``text`` with every run of whitespace (newlines too) collapsed to one space."""
    return " ".join(str(text).split())


class OneLineGroup(click.Group):
    """A click group whose errors are one line on stderr: ``squeal cmd: error: ...``.

    Usage errors (bad or missing options, and the package's ``ValueError`` /
    ``TypeError`` turned into :class:`click.UsageError` by :func:`package_errors`)
    exit with status 2, other click errors (e.g. a failed contact solution)
    with their own status (1); no usage banner, no traceback.
    """

    def main(self, args=None, prog_name=None, complete_var=None, standalone_mode=True, **extra):
        """Run the command line; see :meth:`click.Group.main` (errors as one line)."""
        if not standalone_mode:
            return super().main(args, prog_name, complete_var, False, **extra)
        try:
            rv = super().main(args, prog_name, complete_var, False, **extra)
        except click.ClickException as e:
            where = e.ctx.command_path if getattr(e, "ctx", None) is not None else (prog_name or "squeal")
            click.echo(f"{where}: error: {one_line(e.format_message())}", err=True)
            sys.exit(e.exit_code)
        except click.Abort:
            click.echo("Aborted!", err=True)
            sys.exit(1)
        sys.exit(rv if isinstance(rv, int) else 0)


def package_errors(fn):
    """Decorator: ``ValueError``/``TypeError`` of the package -> usage error (exit 2), ``ContactError`` -> exit 1."""

    @functools.wraps(fn)
    def wrapper(*args, **kwargs):
        try:
            return fn(*args, **kwargs)
        except (ValueError, TypeError) as e:
            raise click.UsageError(one_line(e), ctx=click.get_current_context(silent=True)) from e
        except ContactError as e:
            raise click.ClickException(f"contact solution failed: {one_line(e)}") from e

    return wrapper


def _number(text, param, ctx, what):
    try:
        x = float(text)
    except ValueError:
        raise click.BadParameter(f"{text!r} is not a number ({what})", ctx=ctx, param=param) from None
    if not np.isfinite(x):
        raise click.BadParameter(f"{text!r} is not a finite number ({what})", ctx=ctx, param=param)
    return x


class Band(click.ParamType):
    """A frequency band ``LO:HI`` in Hz -> ``(lo, hi)`` floats (order checked by the package)."""

    name = "LO:HI"

    def convert(self, value, param, ctx):
        """Parse ``'2000:11000'``."""
        if isinstance(value, tuple):
            return value
        parts = str(value).split(":")
        if len(parts) != 2:
            self.fail(f"{value!r}: give the band as LO:HI in Hz, e.g. 2000:11000", param, ctx)
        return tuple(_number(p, param, ctx, "Hz") for p in parts)


class Values(click.ParamType):
    """One value, a list ``A,B,C`` or a range ``START:STOP:COUNT`` (both ends included) -> 1-D array."""

    name = "VALUES"

    def __init__(self, unit):
        self.unit = unit

    def convert(self, value, param, ctx):
        """Parse ``'350'``, ``'100,200'`` or ``'50:600:12'``."""
        if isinstance(value, np.ndarray):
            return value
        text = str(value).strip()
        if text.count(":") == 2:
            a, b, n = text.split(":")
            try:
                count = int(n)
            except ValueError:
                self.fail(f"{value!r}: COUNT in START:STOP:COUNT must be an integer", param, ctx)
            if count < 1:
                self.fail(f"{value!r}: COUNT in START:STOP:COUNT must be >= 1", param, ctx)
            if count > checks.MAX_POINTS:
                self.fail(f"{value!r}: COUNT = {count} points, more than the {checks.MAX_POINTS} a sweep or "
                          "table accepts; use a smaller COUNT", param, ctx)
            lo, hi = _number(a, param, ctx, self.unit), _number(b, param, ctx, self.unit)
            return np.linspace(lo, hi, count) if count > 1 else np.array([lo])
        if ":" in text:
            self.fail(f"{value!r}: give one value, A,B,C or START:STOP:COUNT ({self.unit})", param, ctx)
        parts = text.split(",")
        if len(parts) > checks.MAX_POINTS:
            self.fail(f"{len(parts)} values, more than the {checks.MAX_POINTS} a sweep or table accepts",
                      param, ctx)
        return np.array([_number(p, param, ctx, self.unit) for p in parts])


def write_table(df: pd.DataFrame, output, float_format="%.10g"):
    """Write ``df`` as CSV to ``output`` (a path, or ``None``/``'-'`` for stdout)."""
    if output is None or output == "-":
        click.echo(df.to_csv(index=False, float_format=float_format, lineterminator="\n"), nl=False)
    else:
        df.to_csv(output, index=False, float_format=float_format, lineterminator="\n")


class _Bar:
    """Progress of a command: ``step(label)`` for stages, ``update(done, total)`` for points."""

    def __init__(self, progress, label, total):
        self.progress = progress
        self.task = progress.add_task(label, total=total) if progress is not None else None

    def step(self, label=None):
        if self.progress is not None:
            self.progress.update(self.task, advance=1, **({"description": label} if label else {}))

    def label(self, label):
        if self.progress is not None:
            self.progress.update(self.task, description=label)

    def update(self, done, total):
        if self.progress is not None:
            self.progress.update(self.task, completed=done, total=total)


class progress_bar:
    """Context manager: a progress bar on stderr (shown on a terminal or with ``--progress``).

    ``with progress_bar(ctx, 'sweep', total=n) as bar: ...`` then
    ``bar.update(done, n)`` or ``bar.step('solving')``.  Hidden with ``--quiet``
    or when stderr is not a terminal (unless ``--progress`` forces it).
    """

    def __init__(self, ctx, label, total=None):
        obj = (ctx.find_root().obj or {}) if ctx is not None else {}
        mode = obj.get("progress")            # True / False / None (auto)
        console = rich_console().Console(stderr=True, force_terminal=True if mode else None)
        show = (mode is True or (mode is None and console.is_terminal)) and not obj.get("quiet")
        rp = rich_progress()
        self._progress = rp.Progress(rp.TextColumn("{task.description}"), rp.BarColumn(),
                                     rp.MofNCompleteColumn(), rp.TimeElapsedColumn(), console=console,
                                     transient=mode is None) if show else None
        self._label, self._total = label, total

    def __enter__(self):
        if self._progress is not None:
            self._progress.start()
        return _Bar(self._progress, self._label, self._total)

    def __exit__(self, *exc):
        if self._progress is not None:
            self._progress.stop()
        return False


def info(ctx, text):
    """A one-line note on stderr (suppressed by ``--quiet``)."""
    obj = (ctx.find_root().obj or {}) if ctx is not None else {}
    if not obj.get("quiet"):
        click.echo(text, err=True)
