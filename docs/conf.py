# Sphinx configuration of the cohesive-disk documentation (Debian's python3-sphinx 5.3 is
# enough; no extension outside Sphinx itself):  sphinx-build -b html docs /tmp/cd-docs
# The pages follow LAMMPS's documentation style: their LAMMPS links are URLs of
# https://docs.lammps.org/, their `:doc:` links point to pages of this folder.
import re
from pathlib import Path

project = "cohesive-disk"
author = "cohesive-disk developers"
release = re.search(r'__version__ = "([^"]+)"',
                    (Path(__file__).resolve().parents[1] / "analysis" / "python" / "cohesive_disk"
                     / "_version.py").read_text()).group(1)
version = release
root_doc = "index"
extensions = ["sphinx.ext.mathjax"]
exclude_patterns = ["_build", "reproduction"]  # reproduction/: Markdown written by the driver
html_theme = "alabaster"
highlight_language = "none"


def setup(app):
    """The LAMMPS input language of the code blocks: comments, commands and variables."""
    from pygments.lexer import RegexLexer
    from pygments import token

    class LammpsLexer(RegexLexer):
        name = "LAMMPS"
        aliases = ["lammps", "LAMMPS"]
        tokens = {"root": [(r"#.*?$", token.Comment), (r"^\s*[a-z_/]+", token.Keyword),
                           (r"\$\{[^}]*\}|\$\([^)]*\)|v_\w+|c_\w+(\[\d+\])?|f_\w+", token.Name.Variable),
                           (r"\s+|.", token.Text)]}

    app.add_lexer("LAMMPS", LammpsLexer)
