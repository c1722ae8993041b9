"""The ``squeal`` command group: global options and the subcommands.

``squeal [--quiet] [--progress/--no-progress] COMMAND ...``; commands:
``modal``, ``contact``, ``stiffness``, ``cea``, ``sweep``, ``export``.
"""

from __future__ import annotations

import importlib
from importlib.metadata import PackageNotFoundError, version

import click

from squeal.cli.common import OneLineGroup

__all__ = ["cli", "main", "COMMANDS", "LazyGroup"]

#: The subcommands: name -> (module defining the click command of that name, its first help
#: sentence). A subcommand's module is imported only when that subcommand runs or its help
#: is asked for, so ``squeal --help`` and each command pay only for what they use (``sweep``
#: imports dask's ``distributed``, ``modal --plot`` matplotlib). ``tests/test_import_graph.py``
#: counts these modules as imports of this one (layers and cycles are checked as for any
#: import); ``tests/cli/test_cli_commands.py`` checks each sentence against the command's help.
COMMANDS = {
    "cea": ("squeal.cli.cea", "Complex eigenvalues of the coupled model at one K_c, K_s, mu."),
    "contact": ("squeal.cli.contact", "Nodal contact forces of a pad pressed on the disc (Ch 5)."),
    "export": ("squeal.cli.export",
               "Write the mesh of the disc, a pad or the coupled model (disc + pads + springs)."),
    "modal": ("squeal.cli.modal",
              "Natural frequencies (Hz) of the disc or a pad, with mode classification (Ch 4)."),
    "stiffness": ("squeal.cli.stiffness", "Contact stiffness K_c (MN/m) of the pad-disc interface "
                  "at line pressures (bar), Ch 6."),
    "sweep": ("squeal.cli.sweep", "Complex modes over a range of K_c, K_s or mu, tracked into branches."),
}


class LazyGroup(OneLineGroup):
    """The command group of :data:`COMMANDS`: a subcommand's module is imported on use.

    ``squeal --help`` lists the commands from the table's sentences (shortened as click
    shortens a command's help) without importing any of them.
    """

    def list_commands(self, ctx):
        """The subcommand names, sorted."""
        return sorted(COMMANDS)

    def get_command(self, ctx, name):
        """The click command ``name`` (its module imported now), or None for an unknown name."""
        if name not in COMMANDS:
            return None
        return getattr(importlib.import_module(COMMANDS[name][0]), name)

    def format_commands(self, ctx, formatter):
        """The "Commands" section of the help, from :data:`COMMANDS` (nothing imported)."""
        names = self.list_commands(ctx)
        limit = formatter.width - 6 - max(len(n) for n in names)
        rows = [(n, click.utils.make_default_short_help(COMMANDS[n][1], limit)) for n in names]
        with formatter.section("Commands"):
            formatter.write_dl(rows)


def _version():
    try:
        return version("squeal")
    except PackageNotFoundError:  # pragma: no cover - running from a checkout without install
        return "unknown"


@click.group(name="squeal", cls=LazyGroup, context_settings={"help_option_names": ["-h", "--help"],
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


def main(args=None):
    """Console-script entry point (``squeal``, ``python -m squeal``)."""
    return cli.main(args=args, prog_name="squeal")
