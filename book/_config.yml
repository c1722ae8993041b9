title: "Disc brake squeal by the finite element method: an open replication"
author: "The squeal replication project"
copyright: "2026"
only_build_toc_files: true
exclude_patterns: ["_build", "**.ipynb_checkpoints"]

# Bibliography (sphinxcontrib-bibtex): {cite} roles in the pages, one list on bibliography.md.
bibtex_bibfiles:
  - references.bib

# make book first executes the stale notebooks into the cache (tools/book_notebooks.py: one
# execution, shared with make test); here the cached outputs are rendered (a notebook missing
# from the cache is executed by myst-nb itself).
execute:
  execute_notebooks: cache
  timeout: 600
  allow_errors: false
  stderr_output: show

sphinx:
  config:
    nb_execution_show_tb: true
    nb_merge_streams: true
    html_show_copyright: false
    suppress_warnings: ["mystnb.unknown_mime_type"]
    bibtex_reference_style: author_year
    # Figure numbers are in the captions, by chapter ("Fig 7.7 (ours)" beside the thesis's Fig 7.7)
    numfig: false
    # Comparison tables and wide frames that fit the content column (book/_static/squeal.css)
    html_css_files: ["squeal.css"]
  extra_extensions:
    - sphinx-mathjax-offline
  # book/_ext/offline_assets.py: no thebe scripts (declared twice by Jupyter Book) and no CDN scripts.
  local_extensions:
    offline_assets: _ext/
    plotly_assets: _ext/

parse:
  myst_enable_extensions:
    - dollarmath
    - amsmath
    - colon_fence

html:
  use_repository_button: false
  use_issues_button: false
  use_download_button: false
  home_page_in_navbar: true

launch_buttons:
  notebook_interface: classic
  thebe: false

# sphinx-jupyterbook-latex forces numfig on for every builder (also HTML); the book's figure
# numbers are in the captions, so the HTML build does without it
latex:
  use_jupyterbook_latex: false
