"""Execute the book's notebooks once, in parallel, into the Jupyter cache the book build reads.

Usage: python tools/book_notebooks.py [--jobs N] [--force] [book/<nb>.ipynb ...]

One execution serves both README commands:

* ``make book`` runs this script, then ``jupyter-book build`` with
  ``execute_notebooks: cache`` (``book/_config.yml``). myst-nb matches every notebook to its
  record in ``book/_build/.jupyter_cache`` (by the hash jupyter-cache takes of the code
  cells and the kernel spec) and renders the cached outputs instead of executing again.
* ``make test`` runs ``tests/book/test_notebook_outputs.py``: for every notebook it takes
  the cached execution when it is *current* (see below) and otherwise executes the
  notebook itself (without writing the cache), then compares the outputs of the checked
  cells (tag ``nbval-check-output``) with the stored ones by nbval's own comparison.

A cache record is *current* when the record's ``squeal_stamp`` (written here) equals
:func:`stamp` now: a SHA-256 over the bytes of every file the notebooks can read (the
package ``squeal/``, ``data/``, ``environment.txt``, ``pyproject.toml``, this script; the
notebooks read no other file), the Python version, the BLAS-thread variables and where
``ccx`` (CalculiX, the Ch 4 cross-check) is found. The notebook's own code cells are in the
cache's hash key. So a change of code, data, pins or notebook makes the record stale; this
script then executes the notebook again and replaces the record, before the book is
rendered. The book therefore shows what the code computes now, and the test compares the
stored checked outputs with what the code computes now.

Execution is jupyter-cache's (the function myst-nb itself calls): the kernel runs in
``book/`` with the book's timeout and no errors allowed, one BLAS thread per kernel
(``OPENBLAS_NUM_THREADS=1`` etc., set here if unset), ``--jobs`` notebooks at a time
(default 2), the notebooks of :data:`PRODUCERS` first, each group the longest first (by the
last recorded run time, else the file size), and a page of :data:`REUSES` starts only when the
notebooks it reuses have finished: with the
disk cache of tables (``SQUEAL_TABLE_CACHE``, set by the Makefile; :mod:`squeal.io.diskcache`)
the Scorecard and Conclusions pages then load the chapter tables, Chapter 8 cases, mesh ladder
and readings sweeps those notebooks have just computed instead of computing them again. Their
entries are keyed by the same kind of stamp (package, data, versions, BLAS variables, ``ccx``),
so a reused table is the one the code computes now.
"""

import argparse
import hashlib
import os
import shutil
import sys
import time
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from pathlib import Path

for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import nbformat  # noqa: E402
import yaml  # noqa: E402
from jupyter_cache import get_cache  # noqa: E402
from jupyter_cache.base import CacheBundleIn  # noqa: E402
from jupyter_cache.executors.utils import single_nb_execution  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
BOOK = ROOT / "book"
CACHE = BOOK / "_build" / ".jupyter_cache"  # myst-nb's default: <outdir>/../.jupyter_cache
STAMP_KEY = "squeal_stamp"
_SKIP_PARTS = {"_build", "__pycache__", ".ipynb_checkpoints", ".pytest_cache"}
#: The notebooks whose tables (through the disk cache of tables) the Scorecard and Conclusions reuse.
PRODUCERS = ("ch4_modal.ipynb", "ch5_contact.ipynb", "ch6_contact_stiffness.ipynb", "ch7_stability.ipynb",
             "ch8_parametric.ipynb", "readings.ipynb", "convergence.ipynb")
#: page -> the notebooks that must have finished before it starts (when they are executed too):
#: the Conclusions page also loads the chapter tables the Scorecard page stores.
REUSES = {"scorecard.ipynb": PRODUCERS, "conclusions.ipynb": (*PRODUCERS, "scorecard.ipynb")}


def _config():
    return yaml.safe_load((BOOK / "_config.yml").read_text()).get("execute", {})


def notebooks():
    """The book's notebooks (``book/*.ipynb``), sorted by name."""
    return sorted(BOOK.glob("*.ipynb"))


def _files():
    yield from (ROOT / f for f in ("environment.txt", "pyproject.toml"))
    yield Path(__file__).resolve()
    for top in (ROOT / "squeal", ROOT / "data"):
        for p in sorted(top.rglob("*")):
            if p.is_file() and not _SKIP_PARTS & set(p.relative_to(ROOT).parts) and p.suffix != ".pyc":
                yield p


def stamp() -> str:
    """SHA-256 of everything besides a notebook's code cells that its outputs depend on."""
    h = hashlib.sha256()
    for p in _files():
        if p.exists():
            h.update(p.relative_to(ROOT).as_posix().encode() + b"\0" + hashlib.sha256(p.read_bytes()).digest())
    env = [sys.version, str(shutil.which("ccx"))] + [f"{v}={os.environ.get(v)}" for v in
                                                     ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS")]
    h.update("\0".join(env).encode())
    return h.hexdigest()


def current_execution(path: Path, cache=None, tree_stamp: str | None = None):
    """The cached executed notebook of ``path`` if it is current, else None."""
    if not CACHE.exists() and cache is None:
        return None
    cache = cache or get_cache(str(CACHE))
    nb = nbformat.read(path, as_version=4)
    try:
        record = cache.match_cache_notebook(nb)
    except KeyError:
        return None
    if record.data.get(STAMP_KEY) != (tree_stamp or stamp()):
        return None
    try:
        return cache.get_cache_bundle(record.pk).nb
    except KeyError:
        return None


def execute(path: Path):
    """Execute one notebook as myst-nb would (in ``book/``, the book's timeout, no errors allowed).

    Returns
    -------
    tuple
        ``(executed notebook, seconds, error text or None)``.
    """
    cfg = _config()
    nb = nbformat.read(path, as_version=4)
    result = single_nb_execution(nb, cwd=str(path.parent), timeout=cfg.get("timeout", 30),
                                 allow_errors=bool(cfg.get("allow_errors", False)), meta_override=True)
    return result.nb, result.time, (result.exc_string if result.err is not None else None)


def _expected_seconds(cache, path):
    try:
        rec = cache.match_cache_notebook(nbformat.read(path, as_version=4))
        return float(rec.data.get("execution_seconds", 0.0))
    except KeyError:
        return path.stat().st_size / 1e5


def ready(pending, running) -> list:
    """The notebooks of ``pending`` (in order) none of whose :data:`REUSES` is pending or running.

    If every pending notebook waits (it cannot, :data:`REUSES` has no cycle), the first is ready.
    """
    busy = {p.name for p in pending} | {p.name for p in running}
    out = [p for p in pending if not busy & set(REUSES.get(p.name, ()))]
    return out or ([pending[0]] if pending and not list(running) else [])


def run(paths=None, jobs: int = 2, force: bool = False, out=sys.stdout) -> int:
    """Execute every stale notebook of ``paths`` into the cache; returns the number that failed."""
    CACHE.parent.mkdir(parents=True, exist_ok=True)
    cache = get_cache(str(CACHE))
    tree = stamp()
    paths = [Path(p).resolve() for p in (paths or notebooks())]
    todo = [p for p in paths if force or current_execution(p, cache, tree) is None]
    print(f"notebooks: {len(paths) - len(todo)} of {len(paths)} current in the cache, "
          f"executing {len(todo)} on {jobs} processes", file=out, flush=True)
    pending = sorted(todo, key=lambda p: (p.name not in PRODUCERS, -_expected_seconds(cache, p)))
    failed, t0, running = 0, time.perf_counter(), {}
    with ProcessPoolExecutor(max_workers=max(1, jobs)) as pool:
        while pending or running:
            for p in ready(pending, running.values()):
                if len(running) >= max(1, jobs):
                    break
                pending.remove(p)
                running[pool.submit(execute, p)] = p
            done, _ = wait(running, return_when=FIRST_COMPLETED)
            for fut in done:
                p = running.pop(fut)
                nb, seconds, err = fut.result()
                if err is not None:
                    failed += 1
                    print(f"{p.name}: FAILED after {seconds:.1f} s\n{err}", file=out, flush=True)
                    continue
                cache.cache_notebook_bundle(
                    CacheBundleIn(nb, str(p), data={"execution_seconds": seconds, STAMP_KEY: tree}),
                    check_validity=False, overwrite=True)
                print(f"{p.name}: executed in {seconds:.1f} s "
                      f"({time.perf_counter() - t0:.0f} s since the start)", file=out, flush=True)
    if todo:
        print(f"notebooks executed in {time.perf_counter() - t0:.1f} s wall", file=out, flush=True)
    return failed


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("notebooks", nargs="*", help="notebooks (default: every book/*.ipynb)")
    ap.add_argument("--jobs", "-j", type=int, default=int(os.environ.get("BOOK_JOBS", 2)),
                    help="notebooks executed at once (default 2, or $BOOK_JOBS)")
    ap.add_argument("--force", action="store_true", help="execute even the current ones")
    args = ap.parse_args(argv)
    return 1 if run(args.notebooks, jobs=args.jobs, force=args.force) else 0


if __name__ == "__main__":
    sys.exit(main())
