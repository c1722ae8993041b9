"""The ``squeal`` command group: global options and the subcommands.

``squeal [--quiet] [--progress/--no-progress] COMMAND ...``; commands:
``modal``, ``contact``, ``stiffness``, ``cea``, ``sweep``, ``export``.
"""

from __future__ import annotations

from importlib.metadata import PackageNotFoundError, version

import click

from squeal.cli.cea import cea
from squeal.cli.common import OneLineGroup
from squeal.cli.contact import contact
from squeal.cli.export import export
from squeal.cli.modal import modal
from squeal.cli.stiffness import stiffness
from squeal.cli.sweep import sweep

__all__ = ["cli", "main"]


def _version():
    try:
        return version("squeal")
    except PackageNotFoundError:  # pragma: no cover - running from a checkout without install
        return "unknown"


@click.group(name="squeal", cls=OneLineGroup, context_settings={"help_option_names": ["-h", "--help"],
                                                 "max_content_width": 100})
@click.option("-q", "--quiet", is_flag=True, help="No progress bar and no notes on stderr.")
@click.option("--progress/--no-progress", default=None,
              help="Force the progress bar on stderr on or off (default: on a terminal only).")
@click.version_option(_version(), prog_name="squeal")
@click.pass_context
def cli(ctx, quiet, progress):
    """Disc brake squeal analyses of the 1995 Leeds thesis model, from the command line.

    Every command writes a CSV table (stdout, or -o FILE). Units: stiffness MN/m,
    pressure bar, frequency Hz, growth rate 1/s, modulus GPa.
    """
    ctx.obj = {"quiet": quiet, "progress": False if quiet else progress}


cli.add_command(modal)
cli.add_command(contact)
cli.add_command(stiffness)
cli.add_command(cea)
cli.add_command(sweep)
cli.add_command(export)


def main(args=None):
    """Console-script entry point (``squeal``, ``python -m squeal``)."""
    return cli.main(args=args, prog_name="squeal")
