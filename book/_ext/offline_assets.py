"""Sphinx extension of the book: keep every page offline and free of script errors.

Jupyter Book 1.x always loads ``sphinx_thebe`` (live code cells on a remote
kernel), even with ``launch_buttons: thebe: false``.  It registers its inline
configuration script once per read of the environment, so a page carries the
``const THEBE_JS_URL = "https://unpkg.com/..."`` line twice (a JavaScript
``SyntaxError``: the constant is declared twice) and a loader for a CDN script.
This book has no live cells, so every thebe script and every script from an
``http(s)`` address is dropped from each page's script list.
"""

from __future__ import annotations


def _unwanted(js) -> bool:
    filename = getattr(js, "filename", js) or ""
    body = (getattr(js, "attributes", None) or {}).get("body", "")
    return ("THEBE_JS_URL" in body or str(filename).endswith("sphinx-thebe.js")
            or str(filename).startswith(("http://", "https://", "//")))


def _drop_scripts(app, pagename, templatename, context, doctree):
    scripts = context.get("script_files")
    if scripts:
        context["script_files"] = [js for js in scripts if not _unwanted(js)]


def setup(app):
    app.connect("html-page-context", _drop_scripts, priority=900)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
