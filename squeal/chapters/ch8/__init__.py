"""Chapter 8: its studies, comparison tables and plots."""

from squeal.chapters.page import ParametersNote

__all__ = ["ParametersNote"]
