"""Peak memory per DOF of a disc model (build + band solve 0-14 kHz): the constant of the memory guard.

``squeal.thesis.components`` refuses a disc whose estimate ``n_dof x 10 kB`` exceeds 80 % of
the memory free (:func:`squeal.io.checks.memory_guard`).  This script measures the peak
resident memory of fresh processes (one per size) for a few circumferential refinements of
the deck disc and prints kB per DOF; run it after changing the element or solver code:

    OPENBLAS_NUM_THREADS=1 .venv/bin/python benchmarks/bench_disc_memory.py

Measured on the project machine (Dec 2026): 8.6, 10.0, 8.3 kB/DOF for 250, 500, 1000
segments (8 250-33 000 DOFs); the guard uses 10 kB.
"""

import subprocess
import sys

CODE = """
import resource, sys
from squeal.thesis.components import disc_model
r0 = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
d = disc_model(n_segments=int(sys.argv[1]), allow_extreme=True)
d.natural_frequencies()
print(d.n_dof, (resource.getrusage(resource.RUSAGE_SELF).ru_maxrss - r0) / d.n_dof)
"""


def main():
    for n in (250, 500, 1000):
        out = subprocess.run([sys.executable, "-c", CODE, str(n)], check=True, capture_output=True,
                             text=True).stdout.split()
        print(f"n_segments={n:5d}  n_dof={int(out[0]):6d}  peak {float(out[1]):.1f} kB/DOF")


if __name__ == "__main__":
    main()
