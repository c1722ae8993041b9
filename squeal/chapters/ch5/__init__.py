"""Chapter 5: its studies, comparison tables and plots."""
