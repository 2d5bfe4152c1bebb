# Sphinx configuration of the cohesive-disk documentation site (Debian's python3-sphinx 5.3,
# python3-myst-parser 0.18, furo):  sphinx-build -W -b html docs build/docs
# The site holds the hand-written pages of this folder (LAMMPS-style RST: LAMMPS links are
# URLs of https://docs.lammps.org/, `:doc:` links point to pages of this folder), the Python
# API of the cohesive_disk package (autodoc of every public module, see api.rst), and the
# generated report of every study: docs/studies is a committed symbolic link to ../studies,
# and include_patterns admits only the reports (studies/NAME/report.md) from it, so a new
# study's report is on the site without an edit here, and nothing is copied into docs/.
# Building writes only into the output folder: no bytecode of the imported package.
# The package comes from the environment: after `source build/env.sh` (PYTHONPATH) or an
# install; this file does not edit sys.path.
import sys

sys.dont_write_bytecode = True  # autodoc imports cohesive_disk, perhaps from the checkout
try:
    import cohesive_disk
except ImportError as exc:
    raise SystemExit("docs/conf.py: cohesive_disk is not importable: run `source build/env.sh` "
                     f"(or install analysis/python) first ({exc})")

project = "cohesive-disk"
author = "cohesive-disk developers"
release = cohesive_disk.__version__
version = release
root_doc = "index"
extensions = ["sphinx.ext.mathjax", "sphinx.ext.autodoc", "sphinx.ext.napoleon", "myst_parser"]
source_suffix = {".rst": "restructuredtext", ".md": "markdown"}
include_patterns = ["*.rst", "studies/*/report.md"]
exclude_patterns = []
myst_heading_anchors = 3  # a report's sections are link targets: [text](report.md#a-section)
html_theme = "furo"
html_title = f"cohesive-disk {release}"
highlight_language = "none"
autodoc_default_options = {"members": True, "show-inheritance": True}
autodoc_member_order = "bysource"
# Modules of the package left out of the API page (none today).
API_SKIP = set()


def api_modules():
    """The public modules of cohesive_disk, sorted: every module not starting with _."""
    import pkgutil
    return sorted(m.name for m in pkgutil.iter_modules(cohesive_disk.__path__, "cohesive_disk.")
                  if not m.name.rsplit(".", 1)[1].startswith("_") and m.name not in API_SKIP)


def append_api(app, docname, source):
    """api.rst ends with one section per module (its automodule), so that a module added to
    the package is documented without an edit here."""
    if docname != "api":
        return
    for name in api_modules():
        source[0] += f"\n\n``{name}``\n{'-' * (len(name) + 4)}\n\n.. automodule:: {name}\n"


def plain_text(app, what, name, obj, options, lines):
    """The package's docstrings are plain text in which |x| is an absolute value and
    f(**kwargs) a call, not RST substitutions or emphasis: escape bars and stars, except in
    doctest blocks (shown verbatim)."""
    in_doctest = False
    for n, line in enumerate(lines):
        in_doctest = line.lstrip().startswith(">>>") or (in_doctest and line.strip() != "")
        if not in_doctest:
            lines[n] = line.replace("|", "\\|").replace("*", "\\*")


def setup(app):
    """The LAMMPS input language of the code blocks (comments, commands and variables) and the
    API page's module list."""
    from pygments.lexer import RegexLexer
    from pygments import token

    class LammpsLexer(RegexLexer):
        name = "LAMMPS"
        aliases = ["lammps", "LAMMPS"]
        tokens = {"root": [(r"#.*?$", token.Comment), (r"^\s*[a-z_/]+", token.Keyword),
                           (r"\$\{[^}]*\}|\$\([^)]*\)|v_\w+|c_\w+(\[\d+\])?|f_\w+", token.Name.Variable),
                           (r"\s+|.", token.Text)]}

    app.add_lexer("LAMMPS", LammpsLexer)
    app.connect("source-read", append_api)
    app.connect("autodoc-process-docstring", plain_text)
