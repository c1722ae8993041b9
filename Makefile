# The two commands of the README:
#   make book   build the HTML book (executes every notebook) -> book/_build/html/index.html
#   make test   unit + verification tests, and every notebook's checked cells against the current
#               execution (nbval's comparison; executed first if not current); with a built book
#               and chromium + chromedriver, also the browser test of every page
# Both create the virtual environment .venv from environment.txt first if needed.
#   make lab    open the chapter notebooks in JupyterLab (interactive use)

PYTHON ?= python3.11
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed

.PHONY: book ccx test venv bench lab clean

# One BLAS thread per process: the dense eigen-solves are small and a 2-core machine
# runs the kernels of several notebooks/tests at once (oversubscription costs 10x).
export OPENBLAS_NUM_THREADS := 1
export OMP_NUM_THREADS := 1
export MKL_NUM_THREADS := 1

$(STAMP): environment.txt pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -r environment.txt
	$(BIN)/python -m pip install --quiet --no-deps --no-build-isolation -e .
	touch $(STAMP)

venv: $(STAMP)

# CalculiX (ccx) computes the Ch 4 cross-check section: use the one on PATH, else try to
# install the Debian package as .ci/run does; without it the section says it was skipped.
ccx:
	@command -v ccx >/dev/null 2>&1 || \
	  (apt-get install -y -qq calculix-ccx >/dev/null 2>&1 || \
	   (apt-get update -qq >/dev/null 2>&1 && apt-get install -y -qq calculix-ccx >/dev/null 2>&1)) || \
	  echo "warning: ccx not found and calculix-ccx could not be installed; the CalculiX cross-check of Ch 4 will be skipped"

# Each notebook is executed once: tools/book_notebooks.py runs the stale ones (all, the first
# time; none when nothing they read has changed), BOOK_JOBS (2) at a time, into the Jupyter
# cache book/_build/.jupyter_cache; jupyter-book (execute_notebooks: cache) renders those
# outputs, and make test compares the stored checked cells with the same execution.
BOOK_JOBS ?= 2
TEST_JOBS ?= 2

# The disk cache of chapter tables (squeal.io.diskcache), shared by the notebooks and the tests of
# make book and make test: a table computed by one process (a chapter notebook) is loaded by the
# next (the Scorecard and Conclusions pages, the scorecard and conclusions tests) instead of
# computed again. Every entry is keyed by the function, its arguments and a SHA-256 stamp of the
# package, the data, the numpy/scipy/pandas and Python versions, the BLAS variables and ccx, so
# it is never reused for other code or data. Git-ignored (book/_build); make clean removes it.
TABLE_CACHE ?= $(CURDIR)/book/_build/.squeal_tables
book test: export SQUEAL_TABLE_CACHE := $(TABLE_CACHE)

book: $(STAMP) ccx
	$(BIN)/python tools/book_notebooks.py --jobs $(BOOK_JOBS)
	$(BIN)/jupyter-book build book --warningiserror --keep-going
	@echo "book written to book/_build/html/index.html"

# The stale notebooks executed into the cache as for make book (none after make book), then the
# test files in parallel on TEST_JOBS processes (pytest-xdist, whole files per process);
# tests/book/test_notebook_outputs.py compares the stored checked cells with that execution
# (run on its own without a current cache, it executes the notebooks itself); the 30 slowest
# tests are listed at the end (where the time goes).
test: $(STAMP)
	$(BIN)/python tools/book_notebooks.py --jobs $(BOOK_JOBS)
	$(BIN)/python -m pytest -n $(TEST_JOBS) --dist loadfile --durations=30 --doctest-modules squeal tests

# BENCH_ARGS="--large" adds the 250 000-DOF hat-disc brake, "--million" the 10^6-DOF feasibility
# check (both long: not run by CI).
BENCH_ARGS ?=

bench: $(STAMP)
	$(BIN)/python benchmarks/run.py $(BENCH_ARGS)

# JupyterLab on the book's notebooks (LAB_ARGS, e.g. --no-browser --port 8890, passed through).
lab: $(STAMP)
	$(BIN)/jupyter lab --notebook-dir=book $(LAB_ARGS)

clean:
	rm -rf book/_build .pytest_cache $(TABLE_CACHE)
