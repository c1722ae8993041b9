"""Components of your own brake: a disc from geometry or a shell mesh file, pads from hex mesh files.

Units SI (m, Pa, kg/m^3).  The disc axis is the global z axis, the disc's
mid-plane a plane z = const; its nodes get cylindrical nodal axes (UX radial,
UY tangential) as in the thesis (NROTAT, Appendix II).  A pad file gives the
pad already placed: its friction face lies on the disc surface it rubs
(mid-plane +/- half the shell thickness); the coupled model pairs each
friction-face node with the disc point beneath it (the thesis's model couples
the pad face to the disc mid-plane nodes, §7.2; a shell's surface moves
axially with its mid-plane; a Mindlin shell's surface also slides by
its rotation x t/2, :meth:`DiscPart.surface_lever`).  Which side a pad is on (inboard: -z,
outboard: +z) follows from the coordinates (:mod:`squeal.brake.build`); a
``side`` label, if given, is checked against them.

Mesh files are read with meshio (Abaqus ``.inp``, VTU, any format meshio reads):
cells ``quad`` (disc shells), ``hexahedron`` and ``wedge`` (pad bricks; a wedge
I,J,K,M,N,O becomes the degenerate brick I,J,K,K,M,N,O,O of
:mod:`squeal.fe.mesh`); node sets (``*NSET``, VTU point data is not a set)
name the friction face, the supports and the abutments; element sets
(``*ELSET``) can carry different materials (backplate, friction material).

This package re-exports the names of its modules: :mod:`~squeal.brake.parts.disc`
(the disc part), :mod:`~squeal.brake.parts.pad` (the pad part),
:mod:`~squeal.brake.parts.meshfile` (reading and checking mesh files, writing a
pad), :mod:`~squeal.brake.parts.material` (checked material values) and
:mod:`~squeal.brake.parts.transform` (a moved copy of a part).
"""

from squeal.brake.parts.disc import (
    INNER_EDGES,
    INNER_EDGES_INPLANE,
    SHELLS,
    Beneath,
    DiscPart,
    disc_from_geometry,
    disc_from_mesh_file,
)
from squeal.brake.parts.material import material_tuple, material_values
from squeal.brake.parts.meshfile import (
    checked_brick_nodes,
    mesh_path,
    node_set,
    read_mesh_file,
    refuse_coincident_nodes,
    refuse_degenerate_bricks,
    refuse_degenerate_quads,
    write_pad_inp,
)
from squeal.brake.parts.pad import PadPart, pad_from_mesh_file
from squeal.brake.parts.transform import transformed

__all__ = ["INNER_EDGES", "INNER_EDGES_INPLANE", "SHELLS", "Beneath", "DiscPart", "PadPart", "disc_from_geometry", "disc_from_mesh_file",
           "pad_from_mesh_file", "write_pad_inp", "transformed", "mesh_path", "read_mesh_file",
           "refuse_degenerate_bricks", "refuse_coincident_nodes", "node_set", "checked_brick_nodes",
           "refuse_degenerate_quads", "material_values", "material_tuple"]
