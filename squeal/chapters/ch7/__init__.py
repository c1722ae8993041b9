"""Chapter 7: its studies, comparison tables and plots."""
