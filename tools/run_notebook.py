"""Execute notebooks in place and save them with their outputs (for nbval).

Usage: python tools/run_notebook.py book/ch6_contact_stiffness.ipynb [...]

Cells tagged ``strip-stored-output`` (e.g. complex-mode animations, several MB
of embedded frames) are executed but saved without outputs: the book build
re-executes every notebook and renders them, while the stored notebook that
nbval compares stays small.  Such cells must not be tagged ``nbval-check-output``.
"""

import os
import sys
import time
from pathlib import Path

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

import nbformat  # noqa: E402
from nbclient import NotebookClient  # noqa: E402

STRIP_TAG = "strip-stored-output"


def run(path: Path) -> float:
    nb = nbformat.read(path, as_version=4)
    t0 = time.perf_counter()
    NotebookClient(nb, timeout=600, kernel_name="python3",
                   resources={"metadata": {"path": str(path.parent)}}).execute()
    dt = time.perf_counter() - t0
    for cell in nb.cells:  # strip volatile metadata so diffs stay small
        cell.get("metadata", {}).pop("execution", None)
        if cell.cell_type == "code" and STRIP_TAG in cell.get("metadata", {}).get("tags", []):
            cell.outputs = []
            cell.execution_count = None
    nb.metadata.pop("widgets", None)     # live widgets' state (images): not stored
    nbformat.write(nb, path)
    return dt


if __name__ == "__main__":
    for arg in sys.argv[1:]:
        print(f"{arg}: executed in {run(Path(arg)):.1f} s")
