"""Data access (package resources), the Appendix II deck interpreter, export (meshio, CalculiX)."""
