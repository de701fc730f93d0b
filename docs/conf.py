"""Sphinx configuration of the documentation site (``make docs``, docs/_build/html).

Markdown pages through myst-parser, the API reference from the numpydoc docstrings by
autodoc and autosummary (every module of the ``cosim`` package, found recursively).
"""

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "python"))

import cosim  # noqa: E402  (after the path)

project = "AFTC co-simulation"
author = "the AFTC co-simulation authors"
copyright = "the AFTC co-simulation authors"
release = version = cosim.__version__

extensions = [
    "myst_parser",
    "numpydoc",
    "sphinx.ext.autodoc",
    "sphinx.ext.autosummary",
    "sphinx.ext.mathjax",
    "sphinx.ext.viewcode",
]
source_suffix = {".md": "markdown", ".rst": "restructuredtext"}
root_doc = "index"
exclude_patterns = ["_build", "api/generated/*.md", "**/README.md"]
templates_path = ["_templates"]

myst_heading_anchors = 4
myst_enable_extensions = ["colon_fence"]

autosummary_generate = True
autosummary_imported_members = False
autodoc_default_options = {"members": True, "show-inheritance": True}
autodoc_member_order = "bysource"
numpydoc_show_class_members = False
numpydoc_validation_checks = set()
numpydoc_xref_param_type = False

html_theme = "alabaster"
html_title = f"AFTC co-simulation {release}"
html_static_path = []
