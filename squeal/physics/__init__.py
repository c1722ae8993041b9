"""Physics references: Greenwood-Williamson formulas, lumped models, analytic plate and beam solutions."""
