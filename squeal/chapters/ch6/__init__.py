"""Chapter 6: its studies, comparison tables and plots."""
