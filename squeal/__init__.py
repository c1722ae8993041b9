"""squeal: an open replication of a 1995 finite-element study of disc brake squeal.

The package is organised by responsibility (see ``DESIGN.md``):

``data``        loading the thesis's published tables and model definition from ``data/``
``validation``  thesis-versus-replication comparison tables
``gw``          Greenwood–Williamson contact stiffness (thesis Ch 6)
``gw_appendix`` the thesis's own graph-look-up contact-stiffness program (Appendix I)
``gw_tables``   the Ch 6 comparison tables shared by the notebook and the tests
``deck``        the Appendix II model tables (disc, pads, springs, interface)
``contact``     exact frictional unilateral contact (LCP) of an elastic body on a rigid plane (Ch 5)
``mesh``        nodes with ANSYS ids, element blocks, cylindrical coordinates
``elements``    shell (membrane + DKQ), brick (incompatible modes), springs, interface element
``assembly``    DOF numbering, sparse assembly, nodal rotation (NROTAT), constraints
``export``      Abaqus/CalculiX .inp and VTK export (meshio), CalculiX runner
``analytic``    Kirchhoff annular plate and Euler-Bernoulli beam reference solutions
``modal_tables`` the Ch 4 comparison tables and studies (angular definition, convergence, variants)
``plots_modal`` the Ch 4 contour and comparison plots
``models``      builders of the thesis disc, pads and coupled system, every parameter overridable
``modal``       real eigenproblems in a band, Guyan reduction, mode classification
``stability``   complex eigenvalue analysis (direct, projected), conventions, thresholds
``projection``  real projection bases with interface residual-flexibility vectors
``tracking``    mode tracking across sweeps (complex MAC, Hungarian matching)
``sweeps``      parameter sweeps over any concurrent.futures executor
``lumped``      the 2-DOF mode-coupling model and a synthetic plate-pad lattice
``coupled``     the coupled disc + two pads model of Ch 7 (``models.coupled_model``)
``coupled_analysis`` K_c / mu sweeps, unstable episodes, mode shapes, phase, participation
``stability_tables`` the Ch 7 comparison tables
``plots_stability`` s-plane, root loci, mode contours and complex-mode animations
``parametric``  the Ch 8 studies (mu, abutments, distribution, rigid pads, disc material, slots)
``parametric_tables`` the Ch 8 comparison tables
``scorecard``   status counts of every chapter's comparison tables (README summary)
``contact_thesis`` the thesis pad contact analysis (``squeal.solve.lcp.thesis_pad_contact``)

Modules are imported on demand: ``import squeal.solve.modal`` etc.
"""

__version__ = "0.1.0"

__all__ = ["__version__"]
