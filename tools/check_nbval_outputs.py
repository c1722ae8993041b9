"""Compare the stored outputs of every checked cell with another git revision.

Usage: python tools/check_nbval_outputs.py [REV] [book/<nb>.ipynb ...]

A checked cell is one tagged ``nbval-check-output`` (nbval's cell tag; the book's
convention) or, in older revisions, one whose source holds ``# NBVAL_CHECK_OUTPUT``.
For each notebook (default: every ``book/*.ipynb``) the checked cells of the working
tree are paired, in order, with those of ``git show REV:<path>`` (default ``main``) and
their *text* compared exactly: the stream text and the ``text/plain`` form of every
result or display (each followed by a newline, as ``print`` would end it), concatenated,
and errors.  So a table that was ``print()``ed before and is displayed now (text/plain
is its deterministic text form, text/html what the book renders) compares equal when
its rows are the same.  Prints one line per notebook and exits 1 on any difference.
"""

import subprocess
import sys
from pathlib import Path

import nbformat

ROOT = Path(__file__).resolve().parents[1]
MARK = "# NBVAL_CHECK_OUTPUT"
TAG = "nbval-check-output"


def is_checked(cell) -> bool:
    """Whether nbval (``--nbval-lax``) compares this cell's outputs."""
    return cell.cell_type == "code" and (TAG in cell.get("metadata", {}).get("tags", [])
                                         or MARK in cell.source)


def _text(cell) -> str:
    parts = []
    for o in cell.get("outputs", []):
        if o.output_type == "stream":
            parts.append(o.text)
        elif o.output_type in ("execute_result", "display_data"):
            t = o.get("data", {}).get("text/plain", "")
            parts.append(t if t.endswith("\n") else t + "\n")
        elif o.output_type == "error":
            parts.append("error: " + o.ename + ": " + o.evalue + "\n")
    return "".join(parts)


def _checked(nb):
    return [(c.get("id"), _text(c)) for c in nb.cells if is_checked(c)]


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
