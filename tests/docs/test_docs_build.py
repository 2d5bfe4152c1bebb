"""The RST pages build with Sphinx (Debian's python3-sphinx) without a warning: every LAMMPS
page is linked by URL, every :doc: link names a page of docs/, every page is in the toctree.

Sphinx's -W would fail on any page; docs/fix_pr_baro.rst and docs/analysis.rst are being
rewritten elsewhere (their LAMMPS links are still :doc: links), so the build collects the
warnings (-w FILE) and fails on those of every other page.  Skipped without Sphinx
(apt-get install python3-sphinx)."""

import subprocess
import sys
from pathlib import Path

import pytest

pytest.importorskip("sphinx")
DOCS = Path(__file__).resolve().parents[2] / "docs"
NOT_CHECKED = ("fix_pr_baro.rst", "analysis.rst")


def test_docs_build_without_warnings(tmp_path):
    warnings = tmp_path / "warnings.txt"
    proc = subprocess.run([sys.executable, "-m", "sphinx", "-b", "html", "-q", "-w", str(warnings),
                           "-d", str(tmp_path / "doctrees"), str(DOCS), str(tmp_path / "html")],
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-3000:]
    lines = [line for line in warnings.read_text().splitlines() if line.strip()]
    checked = [line for line in lines if not any(f"{name}:" in line for name in NOT_CHECKED)]
    assert not checked, "\n".join(checked)
    for page in sorted(p.stem for p in DOCS.glob("*.rst")):
        assert (tmp_path / "html" / f"{page}.html").exists(), page
