"""One subpackage per thesis chapter (studies, tables, plots); readings and scorecard pages."""
