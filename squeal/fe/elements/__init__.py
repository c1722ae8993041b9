"""Element matrices, vectorised over elements (arrays of shape (n_el, ndof, ndof)).

``shell``   4-node flat shell, 6 DOF/node: membrane + DKQ thin-plate bending (STIF63 analogue)
``brick``   8-node brick with Taylor-modified incompatible modes, degenerate prisms (STIF45)
``spring``  two-node, grounded and single-DOF springs (COMBIN14 analogue)

The friction interface element lives in ``squeal.fe.elements.interface``.
"""

from .brick import hex8_matrices
from .shell import shell_matrices
from .spring import dof_spring_matrices, ground_spring_matrices, spring_matrices

__all__ = ["shell_matrices", "hex8_matrices", "spring_matrices", "ground_spring_matrices",
           "dof_spring_matrices"]
