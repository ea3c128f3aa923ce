"""Sphinx configuration of the gtm-adaptive documentation.

Build: ``python -m sphinx -W --keep-going docs OUT`` (``pip install -e '.[docs]'``). The pages
are MyST Markdown; the reference pages are written at build time from the code and from the
committed reproduction results (``_ext/gtm_docs.py``), the command line from its argparse parser.

``GTM_DOCS_FAST=1`` leaves out the API reference's pages (``reference/api/``), the one part
that imports every module of the package: ``tests/project/test_docs.py`` builds that way in the default
suite and builds everything in its slow test.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE / "_ext"))

from gtm_adaptive import __version__

project = "gtm-adaptive"
author = "the gtm-adaptive authors"
copyright = "the gtm-adaptive authors, MIT licence"
release = version = __version__

extensions = [
    "myst_parser",
    "sphinx.ext.autodoc",
    "sphinx.ext.mathjax",
    "numpydoc",
    "gtm_docs",
]

source_suffix = {".md": "markdown"}
# curly quotes, but "--flag" stays two hyphens
smartquotes_action = "qe"
root_doc = "index"
exclude_patterns = ["_build", "_ext", "_data", "README.md"]
FAST = os.environ.get("GTM_DOCS_FAST") == "1"
if FAST:
    exclude_patterns += ["reference/api/**"]
    # the toctree of the API page still names its pages
    suppress_warnings = ["toc.excluded"]

myst_enable_extensions = ["colon_fence", "dollarmath", "deflist"]
myst_heading_anchors = 3

# autodoc: the docstrings are numpydoc with Sphinx roles, as in numpy, scipy and python-control.
# numpydoc loads autosummary; the API pages are written by gtm_docs, not by it.
autosummary_generate = False
autodoc_default_options = {"members": True, "show-inheritance": False}
autodoc_member_order = "bysource"
autodoc_typehints = "none"
numpydoc_show_class_members = False
numpydoc_class_members_toctree = False
numpydoc_xref_param_type = False
numpydoc_validation_checks: set[str] = set()

html_theme = "furo"
html_title = f"gtm-adaptive {release}"
html_static_path = ["_static"]
html_show_sourcelink = False
