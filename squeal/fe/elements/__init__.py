"""Element matrices, vectorised over elements (arrays of shape (n_el, ndof, ndof)).

``shell``   4-node flat shell, 6 DOF/node: membrane + DKQ thin-plate bending (STIF63 analogue)
``mindlin`` 4-node flat shell, 6 DOF/node: membrane + Mindlin plate, MITC4 transverse shear
``brick``   8-node brick with Taylor-modified incompatible modes, degenerate prisms (STIF45)
``hex20``   20-node serendipity brick, 3x3x3 Gauss (CalculiX C3D20)
``spring``  two-node, grounded and single-DOF springs (COMBIN14 analogue)

The friction interface element lives in ``squeal.fe.elements.interface``.
"""

from .brick import hex8_matrices
from .hex20 import hex20_matrices
from .mindlin import mindlin_shell_matrices
from .shell import shell_matrices
from .spring import dof_spring_matrices, ground_spring_matrices, spring_matrices

__all__ = ["shell_matrices", "mindlin_shell_matrices", "hex8_matrices", "hex20_matrices",
           "spring_matrices", "ground_spring_matrices", "dof_spring_matrices"]
