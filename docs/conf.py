"""Sphinx configuration of the documentation site (`make docs` builds it into site/).

Sphinx with numpydoc and MyST, as python-control does: the test-bench's docstrings are numpydoc
with Sphinx roles (:func:, :class:), which autodoc and numpydoc render and cross-link as
written, and MyST reads the Markdown pages (the specification, the compatibility page the tests
write) as they are, with GitHub's heading anchors, so a link works the same on the site and in a
clone. The reference pages are generated from the code at every build (``_ext/reference.py``).
"""

import sys
from pathlib import Path

DOCS = Path(__file__).resolve().parent
sys.path.insert(0, str(DOCS / "_ext"))

project = "mobman"
author = "the mobman developers"
copyright = "2026, the mobman developers"

extensions = [
    "myst_parser",
    "numpydoc",
    "sphinx.ext.autodoc",
    "sphinx.ext.intersphinx",
    "reference",
]

source_suffix = {".md": "markdown", ".rst": "restructuredtext"}
root_doc = "index"
exclude_patterns = ["_build", "_ext", "Thumbs.db", ".DS_Store"]

# GitHub's anchors for headings down to level 4: the links of the Markdown pages resolve the
# same in a clone and on the site.
myst_heading_anchors = 4
myst_enable_extensions = ["colon_fence", "deflist"]

# numpydoc renders the sections; autodoc lists members in source order.
numpydoc_show_class_members = False
numpydoc_class_members_toctree = False
autodoc_member_order = "bysource"
autodoc_default_options = {"members": True, "undoc-members": False, "show-inheritance": False}
# The studies import dask and SALib at call time; everything the test-bench needs is installed
# where the site is built (the test-bench's venv).
autodoc_typehints = "none"

# Offline: no inventories are fetched.
intersphinx_mapping = {}

html_theme = "furo"
html_title = "mobman"
html_static_path = []
html_show_sourcelink = False
