r"""The coupled pad–disc model of the thesis's stability analysis (Ch 7, Appendix II STABILITY).

One mesh holds the disc (shells, cylindrical nodal axes), the inboard and the
outboard pad (bricks, Cartesian nodal axes), the pads' support and abutment
springs and, between the 53 + 53 pad friction-face nodes and their disc
partners, the friction interface elements of eqs 3.17 (outboard) / 3.18
(inboard).  The linearised equation of motion (eq 3.64, no damping) is

.. math::  M \ddot u + \big(K_s + K_c\,(\hat K_n + \mu \hat K_\mu)\big) u = 0,

with :math:`K_s` the structure (disc, pads, springs), :math:`\hat K_n` the
normal contact springs and :math:`\hat K_\mu` the friction part of the
interface at unit total contact stiffness and unit friction coefficient.
The nodal contact stiffness is eq 3.3, :math:`k_i = (F_i / F_{TOT})\,K_c`,
with the Appendix II nodal forces :math:`F_i` and :math:`F_{TOT} = 1734.9` N
(deck line 4259).

Two forms of the structure (option ``form``, :mod:`squeal.thesis.forms`)
    ``'reduced'`` (the default, the book's primary model) and ``'full'`` (the
    physics check: the disc shells and the full brick pads, every FE DOF).
    ``'reduced'`` is the model *as run* (§7.2: "the reduced (substructured)
    models of the pads and the disc are coupled"): the disc and each pad
    (with its support springs, which belong to SUBPAD1/2) are Guyan
    superelements on the decks' master DOFs (thesis §4.2.2, eqs 4.5-4.11),

    .. math::  u_c = T_c\,u_{m,c},\quad T_c = \begin{bmatrix} I \\ -K_{ss}^{-1}K_{sm}\end{bmatrix},
               \quad \hat K_c = T_c^T K_c T_c,\quad \hat M_c = T_c^T M_c T_c,

    in the nodal frames of the full model (disc cylindrical; pads Cartesian,
    or cylindrical friction-face nodes with ``pad_friction_frame='tangential'``).
    The interface elements and the abutment springs (elements of the
    STABILITY deck) act on master DOFs only.  The masters
    (``data/model_master_dofs.csv``): disc UZ at the 300 nodes r >= 78.5 mm;
    each pad 247 (back-face UZ, ear UX/UY, friction-face UY/UZ; 1115 and
    1148 carry no element).  The friction-face node 4824 (14824 outboard) has
    no master in the deck; its deck force is 0, so with ``distribution='thesis'``
    it is not needed, but a distribution that loads it (``'uniform'``,
    ``'trailing'``, custom forces) adds its UY and UZ to the masters,
    listed in :attr:`CoupledModel.added_masters`.  ``masters='all'`` makes every
    DOF a master (T = I: the reduced model is the full one; a verification).
    The support springs act on masters too (back-face UZ), so reducing a pad
    with or without them gives the same T, and the springs enter
    :math:`\hat K` unchanged.  Eigenvectors of the reduced model are in its
    master coordinates; :meth:`CoupledModel.expand` (u = T u_m) and
    :meth:`CoupledModel.nodal_field` give the displacement of every node.

Reading of the deck (see ``data/transcription_note.md`` and
``data/declared_deviations.csv``, ids ``ch7-*``):

* disc: full shell bending DOFs (UZ, ROTX, ROTY); the SUBDISC masters are UZ
  only, so its in-plane (membrane) DOFs did not exist in the thesis's reduced
  model.  By default they are left out (``disc_inplane=False``): on a flat
  shell they are decoupled from bending, and with them the disc-side friction
  row of the interface element (it acts on disc UY) cannot change any
  eigenvalue (block-triangular system).  ``disc_inplane=True`` keeps them and
  applies the disc-side friction (full model only).
* pads: the friction-face nodes are not rotated by NROTAT, so the pad
  friction force acts along global Y (``pad_friction_frame='literal'``);
  ``'tangential'`` rotates those nodes into cylindrical axes (friction along
  e_theta), a labelled variant.
* support springs (UZ, piston ring inboard, paw fingers outboard): their real
  constant set is never defined in the decks, so the text governs: K_s is
  "24 MN/m for both" connections (§7.2) and the "total stiffness" of the
  support (§7.3.2).  ``support_mode='total'`` (primary reading, default): each
  pad's springs sum to K_s (inboard 20 springs of K_s/20, outboard 30 of
  K_s/30).  ``'per_node'`` (labelled variant, the deck's spring count): each
  spring K_s/20, so inboard K_s and outboard 1.5 K_s.
* abutments (reconstructed, rule R-AB): UX and UY springs of
  ``abutment_stiffness`` at two back-face nodes per ear (nodes 1, 2, 1040,
  1042 and +10000: all masters).

Mesh refinement (``disc_refine`` = q, ``pad_refine`` = p; 1 = the deck's mesh, bit-identical)
    Disc: q x 60 segments and each deck ring split into q rings of its own
    thickness (:func:`squeal.thesis.components.refined_disc_mesh`; q <= 8).
    Pads: every brick split p x p x p on its own trilinear map, so volume and
    mass are kept (:func:`squeal.fe.refine.refine_hex8`; p <= 2: the deck's
    non-convex brick at node 19 folds at p = 3).  New pad nodes are numbered
    from 100000 (inboard) / 200000 (outboard).  The nodal forces of the
    distribution, the support springs and the abutment springs are mapped
    to the refined faces by tributary area (nodal pressure F_i / A_i,
    interpolated bilinearly, integrated with the refined tributary areas,
    :func:`squeal.fe.refine.map_face_quantity`): each pad's total force, so
    its total K_c, its total K_s and each ear's abutment stiffness are kept.
    Disc points (``disc_points``): ``'deck'`` keeps the deck's node-to-node
    MATRIX27 pairs (the deck's disc node (k, j) is refined node (q k, q j));
    ``'beneath'`` pairs every friction-face node with the disc point beneath
    it, whose displacement is the bilinear interpolation of the disc shell
    (:mod:`squeal.brake.interface`; the force goes to the same four nodes by
    the same weights) -- needed when the pads are refined (default then).
    Reduced form on a refined mesh: a node is a master in a DOF iff every
    deck node with weight at it (the corners of the deck vertex, edge or face
    it lies on) is a master in that DOF, so the disc keeps UZ at r >= 78.5 mm
    and the pads their back-face UZ, ear UX/UY and friction-face UY/UZ on
    every new node of those faces; loaded interface DOFs without a master are
    added as before.

All quantities SI (N/m, Pa, kg/m^3); Hz only for band limits.
"""

from squeal.thesis.coupled.forces import interface_forces
from squeal.thesis.coupled.model import CoupledModel, clear_caches, coupled_model
from squeal.thesis.coupled.options import (
    ABUTMENT_NODES,
    COMPONENTS,
    DISTRIBUTIONS,
    MAX_DISC_REFINE,
    MAX_PAD_REFINE,
    SUPPORT_NODES_REFERENCE,
    CoupledOptions,
    ftot_n,
    rigid_pad_factor,
)
from squeal.thesis.coupled.structure import build_structure

__all__ = [
    "ftot_n",
    "SUPPORT_NODES_REFERENCE",
    "DISTRIBUTIONS",
    "COMPONENTS",
    "MAX_DISC_REFINE",
    "MAX_PAD_REFINE",
    "CoupledOptions",
    "CoupledModel",
    "coupled_model",
    "interface_forces",
    "rigid_pad_factor",
    "build_structure",
    "clear_caches",
    "ABUTMENT_NODES",
]
