"""Compare the stored outputs of every ``# NBVAL_CHECK_OUTPUT`` cell with another git revision.

Usage: python tools/check_nbval_outputs.py [REV] [book/<nb>.ipynb ...]

For each notebook (default: every ``book/*.ipynb``) the checked cells of the working
tree are paired, in order, with those of ``git show REV:<path>`` (default ``main``) and
their outputs (stream text, ``text/plain`` results, errors) compared exactly.  Prints
one line per notebook and exits 1 on any difference.
"""

import subprocess
import sys
from pathlib import Path

import nbformat

ROOT = Path(__file__).resolve().parents[1]
MARK = "# NBVAL_CHECK_OUTPUT"


def _checked(nb):
    out = []
    for c in nb.cells:
        if c.cell_type == "code" and MARK in c.source:
            parts = []
            for o in c.get("outputs", []):
                if o.output_type == "stream":
                    parts.append((o.name, o.text))
                elif o.output_type in ("execute_result", "display_data"):
                    parts.append((o.output_type, o.get("data", {}).get("text/plain", "")))
                elif o.output_type == "error":
                    parts.append(("error", o.ename + ": " + o.evalue))
            out.append((c.get("id"), parts))
    return out


def compare(path: Path, rev: str) -> list[str]:
    rel = path.resolve().relative_to(ROOT).as_posix()
    old = nbformat.reads(subprocess.run(["git", "show", f"{rev}:{rel}"], cwd=ROOT, check=True,
                                        capture_output=True, text=True).stdout, as_version=4)
    new = nbformat.read(path, as_version=4)
    a, b = _checked(old), _checked(new)
    problems = []
    if len(a) != len(b):
        problems.append(f"{len(a)} checked cells in {rev}, {len(b)} now")
    for i, ((ida, oa), (idb, ob)) in enumerate(zip(a, b)):
        if oa != ob:
            problems.append(f"checked cell {i} (id {idb}) differs")
    return problems


def main(argv):
    rev = "main"
    if argv and not argv[0].endswith(".ipynb"):
        rev, argv = argv[0], argv[1:]
    paths = [Path(p) for p in argv] or sorted((ROOT / "book").glob("*.ipynb"))
    bad = 0
    for p in paths:
        problems = compare(p, rev)
        n = len(_checked(nbformat.read(p, as_version=4)))
        print(f"{p.name}: {n} checked cells, " + ("identical to " + rev if not problems
                                                  else "; ".join(problems)))
        bad += bool(problems)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
