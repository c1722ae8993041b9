"""The ``squeal`` command line (click): one module per command; see :mod:`squeal.cli.app`."""

from squeal.cli.app import cli, main

__all__ = ["cli", "main"]
