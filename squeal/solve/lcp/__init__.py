"""Static frictional unilateral contact of an elastic body on a rigid flat plane.

Thesis Chapter 5 (§5.2) computes the nodal reaction forces between a brake pad
and a rigid, flat disc face with ABAQUS gap elements: no penetration, no
tension, and -- because the disc slides continuously -- a friction force
``mu * N`` in the sliding direction at every node in contact.  Those forces set
the nodal contact stiffness of the stability analysis (§3.4, eq. 3.3:
``k_i = F_i K / F``).  This module solves that contact problem exactly for any
small-displacement linear-elastic body; the thesis pad is built on it in
:mod:`squeal.thesis.pad_contact`.

Formulation
-----------
A body with symmetric positive semi-definite stiffness ``K`` (supports already
eliminated) carries a load ``f``.  Candidate node ``i`` has a normal DOF ``n_i``
and one or more tangential DOFs ``t_i``.  With ``s_i = +-1`` the sign of the
normal DOF that moves the node towards the plane and ``g0_i`` the initial
gap, the gap and the contact forces on the body are::

    g_i = g0_i - s_i u[n_i]                       (gap, >= 0 means open)
    r   = B lam,   B[:, i] = -s_i e_{n_i} + mu sum_j tau_ij e_{t_ij}

``lam_i >= 0`` is the normal contact force and ``tau_i`` the unit sliding
direction of the rigid surface: the surface drags the body along with it
(Amontons/Coulomb sliding, ``|F_t| = mu N``, §3.5 and §5.2).  Equilibrium
``K u = f + B lam`` with the Signorini conditions

    g >= 0,   lam >= 0,   g . lam = 0

is a linear complementarity problem (LCP) in ``lam``; friction makes it
non-symmetric.

Solution method
---------------
1. *Reduction.*  The DOFs are split into interface DOFs ``I`` (normal and
   tangential DOFs of the candidates) and the rest ``O``.  One sparse
   factorisation of ``K_OO`` gives the Schur complement (condensed stiffness)
   ``K_r = K_II - K_IO K_OO^-1 K_OI`` and condensed load
   ``f_r = f_I - K_IO K_OO^-1 f_O``.  ``K_OO`` must be non-singular: every
   rigid-body mode of the body must move some interface DOF.
2. *Rigid modes.*  ``K_r`` may be singular when only the contact restrains the
   body (the thesis pad is free normal to the disc).  Its spectral
   decomposition gives the flexibility ``F = K_r^+`` and the rigid modes ``R``
   (``K_r R = 0``).  With ``u_I = F (f_r + B_r lam) + R alpha`` the problem is
   the mixed LCP::

       g = q + A lam + W alpha >= 0,  lam >= 0,  g.lam = 0,  h + C lam = 0
       q = g0 - S E F f_r,  A = -S E F B_r,  W = -S E R,  C = R^T B_r,  h = R^T f_r

   the last equation being the rigid-body equilibrium of the load and the
   contact forces (the sum of the normal contact forces equals the applied
   normal load when nothing else carries it).
3. *LCP.*  A primal-dual active-set method (semismooth Newton on
   ``min(lam, c g) = 0``; Hintermueller, Ito & Kunisch 2003) starts from "all
   candidates in contact", solves ``g_A = 0, lam_I = 0`` and updates the set by
   ``A <- {lam_i > 0} U {g_i < 0}`` until it repeats.  If the iteration cycles
   or meets a singular active-set system, Lemke's complementary pivoting
   algorithm solves the LCP instead (the mixed form is made standard by
   ``alpha = alpha+ - alpha-``), and its contact set is polished by one more
   active-set solve.
4. *Checks.*  Convergence means an unchanged active set and a complementarity
   residual ``max_i |min(lam_i / F_s, g_i / g_s)|`` below ``tol`` (``F_s``,
   ``g_s``: force and gap scales).  The full equilibrium residual
   ``|K u - f - B lam|`` is then checked, and optionally the sum of the
   normal contact forces against a given applied normal load.

:func:`solve_contact_penalty` is the ABAQUS-style alternative of §5.2: gap
elements with a penalty stiffness (``lam_i = k max(0, -g_i)``), solved by
Newton iteration on the contact set.  It converges to :func:`solve_contact`
as ``k`` grows, with an error of order ``1/k``.

Modules: ``result`` (:class:`ContactResult`, :class:`ContactError`), ``problem``
(the checked input), ``condensation`` (step 1), ``complementarity`` (step 3:
:func:`solve_lcp`, :func:`active_set`; ``lemke``: :func:`lemke`), ``exact``
(:func:`solve_contact`), ``penalty`` (:func:`solve_contact_penalty`); every
public name is importable from ``squeal.solve.lcp`` itself.

Exceptions: :class:`ContactError` (a :class:`RuntimeError`) when the contact
problem has no acceptable solution -- no node comes into contact, the load
cannot be carried, the body is unrestrained, or the iteration fails -- and
:class:`ValueError` for bad input.
"""

from squeal.solve.lcp.complementarity import active_set, mixed_lcp, solve_lcp
from squeal.solve.lcp.condensation import Condensed
from squeal.solve.lcp.exact import solve_contact
from squeal.solve.lcp.lemke import lemke
from squeal.solve.lcp.penalty import solve_contact_penalty
from squeal.solve.lcp.problem import ContactProblem, check_iteration, contact_problem
from squeal.solve.lcp.result import ContactError, ContactResult

__all__ = [
    "ContactError",
    "ContactResult",
    "solve_contact",
    "solve_contact_penalty",
    "solve_lcp",
    "lemke",
    "active_set",
    "mixed_lcp",
    "Condensed",
    "ContactProblem",
    "contact_problem",
    "check_iteration",
]
