"""Chapter 5: its studies, comparison tables and plots."""

from squeal.chapters.page import ParametersNote, frame

__all__ = ["ParametersNote", "frame"]
