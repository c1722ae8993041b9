"""Chapter 4: its studies, comparison tables and plots."""

from squeal.chapters.page import ParametersNote

__all__ = ["ParametersNote"]
