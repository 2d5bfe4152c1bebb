"""The documentation site builds with `sphinx-build -W` (warnings are errors): every RST page
of docs/, the Python API of cohesive_disk (one section per public module, from its docstrings)
and the generated report of every study (studies/*/report.md, through the docs/studies link),
with their figures; the build writes nothing into the checkout but its output folder.

tools/setup.sh installs Sphinx, myst-parser and furo (Debian's python3-sphinx,
python3-myst-parser, furo); skipped without them."""

import pkgutil
import shutil
import subprocess
from pathlib import Path

import pytest

pytest.importorskip("sphinx")
pytest.importorskip("myst_parser")
pytest.importorskip("furo")
ROOT = Path(__file__).resolve().parents[2]
DOCS = ROOT / "docs"
SPHINX_BUILD = shutil.which("sphinx-build")
if SPHINX_BUILD is None:
    pytest.skip("sphinx-build not on PATH (apt-get install python3-sphinx)", allow_module_level=True)


def checkout_files():
    """Every file under the checkout that git does not track, ignored ones included, except
    the build folder (the site is not allowed to add any)."""
    out = subprocess.run(["git", "-C", str(ROOT), "ls-files", "--others", "--ignored",
                          "--exclude-standard"], capture_output=True, text=True, check=True)
    return {line for line in out.stdout.splitlines() if not line.startswith("build/")}


@pytest.fixture(scope="module")
def site(tmp_path_factory):
    out = tmp_path_factory.mktemp("site")
    before = checkout_files()
    # README.md's command (quiet), from the top of the checkout, into a scratch folder
    proc = subprocess.run([SPHINX_BUILD, "-W", "-b", "html", "-q", "docs", str(out / "html")],
                          cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-5000:]
    assert checkout_files() == before
    return out / "html"


def test_every_page_is_built(site):
    for page in sorted(p.stem for p in DOCS.glob("*.rst")):
        assert (site / f"{page}.html").exists(), page


def test_every_study_report_is_built_with_its_figures(site):
    reports = sorted(ROOT.glob("studies/*/report.md"))
    assert reports
    for report in reports:
        html = site / report.relative_to(ROOT).with_suffix(".html")
        assert html.exists(), html
        text = html.read_text()
        for line in report.read_text().splitlines():
            if line.startswith("![") and "](" in line:
                image = Path(line.split("](", 1)[1].split(")", 1)[0]).name
                assert f"_images/{image}" in text, (report, image)
                assert (site / "_images" / image).exists()
    index = (site / "studies.html").read_text()
    for report in reports:
        assert f'href="{report.relative_to(ROOT).with_suffix(".html")}"' in index, report


def test_api_page_documents_every_public_module(site):
    package = ROOT / "analysis" / "python" / "cohesive_disk"  # listed, not imported here
    modules = [m.name for m in pkgutil.iter_modules([str(package)], "cohesive_disk.")
               if not m.name.rsplit(".", 1)[1].startswith("_") and not m.ispkg]
    text = (site / "api.html").read_text()
    assert modules
    for name in modules:
        assert f'id="module-{name}"' in text, name
    assert 'id="cohesive_disk.dump.read_state"' in text  # a function, from its docstring
