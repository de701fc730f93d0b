"""Sphinx configuration of the documentation site (``make docs``, docs/_build/html).

Markdown pages through myst-parser, the API reference from the numpydoc docstrings by
autodoc and autosummary (every module of the ``cosim`` package, found recursively).
"""

import sys
from pathlib import Path

from docutils import nodes
from docutils.transforms import Transform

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
]
source_suffix = {".md": "markdown", ".rst": "restructuredtext"}
root_doc = "index"
exclude_patterns = ["_build", "api/generated/*.md", "**/README.md"]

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
html_theme_options = {"page_width": "1100px", "sidebar_width": "260px"}


class AbsoluteValues(Transform):
    """``|e_i|`` in a docstring is an absolute value, not a substitution: an undefined
    substitution reference is kept as its text."""

    default_priority = 205  # before docutils resolves (and reports) substitutions
    SPHINX = {"version", "release", "today", "translation progress"}

    def apply(self):
        known = set(self.document.substitution_names) | self.SPHINX
        for ref in list(self.document.findall(nodes.substitution_reference)):
            if ref["refname"] not in known:
                ref.replace_self(nodes.Text(f"|{ref.astext()}|"))


def setup(app):
    app.add_transform(AbsoluteValues)
