"""Solvers: real modes (incl. Guyan), complex eigenvalues, projection bases, mode tracking, sweeps, contact LCP."""
