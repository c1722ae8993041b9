"""Chapter 8: its studies, comparison tables and plots."""
