"""Comparison rows and tables, the published values (one accessor), the declared tolerances."""
