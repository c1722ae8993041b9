"""Chapter 4: its studies, comparison tables and plots."""
