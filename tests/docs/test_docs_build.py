"""The RST pages build with Sphinx (Debian's python3-sphinx) without a warning: every LAMMPS
page is linked by URL, every :doc: link names a page of docs/, every page is in the toctree.

The build collects the warnings (-w FILE) and fails on any.  tools/setup.sh installs Sphinx;
skipped without it (apt-get install python3-sphinx)."""

import subprocess
import sys
from pathlib import Path

import pytest

pytest.importorskip("sphinx")
DOCS = Path(__file__).resolve().parents[2] / "docs"


def test_docs_build_without_warnings(tmp_path):
    warnings = tmp_path / "warnings.txt"
    proc = subprocess.run([sys.executable, "-m", "sphinx", "-b", "html", "-q", "-w", str(warnings),
                           "-d", str(tmp_path / "doctrees"), str(DOCS), str(tmp_path / "html")],
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-3000:]
    lines = [line for line in warnings.read_text().splitlines() if line.strip()]
    assert not lines, "\n".join(lines)
    for page in sorted(p.stem for p in DOCS.glob("*.rst")):
        assert (tmp_path / "html" / f"{page}.html").exists(), page
