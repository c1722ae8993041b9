"""Finite elements: mesh (ANSYS node numbers kept), assembly, nodal frames, element matrices."""
