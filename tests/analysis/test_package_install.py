"""cohesive_disk installed as a user installs it, not used from the checkout: a non-editable
install into a fresh venv that sees the system's numpy and matplotlib imports from outside the
checkout, passes the package's own tests there, writes nothing into the checkout and names no
study and no issue.

pip builds a local folder in place (setuptools writes analysis/python/build and an .egg-info
there, and a stale build/lib is shipped again: a module deleted since would be installed), so
the package is installed from a clean copy of analysis/python, as a fresh clone holds it.
"""
import ast
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

import cohesive_disk
from analysis_programs import REPO

SOURCE = REPO / "analysis" / "python"
TESTS = REPO / "tests" / "analysis"
# what the package's own tests may import: the package, the state builders, the libraries the
# package uses and pytest
PACKAGE_TEST_IMPORTS = {"cohesive_disk", "analysis_builders", "numpy", "scipy", "matplotlib",
                        "pytest"} | set(sys.stdlib_module_names)
# a word naming a study or an issue, in any installed file
STUDY_OR_ISSUE = re.compile(r"studies/|issue |paper2007|reproduction", re.IGNORECASE)
# the paper study's campaign is still inside the package until it moves to studies/paper2007
CAMPAIGN_INSIDE = (SOURCE / "cohesive_disk" / "reproduction" / "__init__.py").exists()

# written into a temporary folder (not the checkout) and loaded with -p: which cohesive_disk
# the package's tests imported
PROBE = '''import sys


def pytest_sessionfinish(session):
    module = sys.modules.get("cohesive_disk")
    with open(__file__ + ".out", "w") as out:
        out.write(module.__file__ if module else "not imported")
'''


def imported_modules(path):
    """The dotted names of the modules a Python file imports (absolute imports)."""
    names = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            names |= {alias.name for alias in node.names}
        elif isinstance(node, ast.ImportFrom) and node.level == 0:
            names.add(node.module)
    return names


def package_tests():
    """The modules of tests/analysis that test the Python package alone: they import only what
    PACKAGE_TEST_IMPORTS allows (no program runner, no LAMMPS, no study code)."""
    return [path for path in sorted(TESTS.glob("test_*.py"))
            if all(name.split(".")[0] in PACKAGE_TEST_IMPORTS and "reproduction" not in name
                   for name in imported_modules(path))]


def checkout_files():
    """{path: (size, mtime)} of every file of the checkout but git's own, ignored ones included."""
    files = {}
    for folder, subfolders, names in os.walk(REPO):
        subfolders[:] = [name for name in subfolders if name != ".git"]
        for name in names:
            path = os.path.join(folder, name)
            if name != ".git":
                stat = os.lstat(path)
                files[os.path.relpath(path, REPO)] = (stat.st_size, stat.st_mtime_ns)
    return files


def run(args, cwd, **env):
    """A command with the environment of the tests minus PYTHONPATH (which names the checkout's
    package), plus `env`."""
    environment = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    return subprocess.run([str(a) for a in args], capture_output=True, text=True, cwd=cwd,
                          env=dict(environment, **env), timeout=300)


@pytest.fixture(scope="module")
def installed(tmp_path_factory):
    """Install into a fresh venv, import from a temporary folder and run the package's tests
    there; the checkout's files are listed before and after."""
    tmp = tmp_path_factory.mktemp("install")
    before = checkout_files()
    source = tmp / "source"
    shutil.copytree(SOURCE, source, ignore=shutil.ignore_patterns("__pycache__", "build",
                                                                  "*.egg-info"))
    venv = tmp / "venv"
    created = run([sys.executable, "-m", "venv", "--system-site-packages", venv], tmp)
    assert created.returncode == 0, created.stderr
    python = venv / "bin" / "python"
    install = run([python, "-m", "pip", "install", "--no-deps", "--no-build-isolation",
                   "--no-index", "--quiet", source], tmp)
    assert install.returncode == 0, install.stderr
    probe = run([python, "-c", "import cohesive_disk, cohesive_disk.plot, cohesive_disk.extxyz; "
                 "print(cohesive_disk.__version__, cohesive_disk.__file__)"], tmp)
    assert probe.returncode == 0, probe.stderr
    (tmp / "pytest.ini").write_text("[pytest]\n")
    (tmp / "installed_probe.py").write_text(PROBE)
    tests = package_tests()
    # PYTHONPATH names the probe's folder alone; pytest puts tests/analysis (the builders) on
    # sys.path, and writes no bytecode or cache there
    package_run = run([python, "-m", "pytest", "-q", "-p", "no:cacheprovider", "-p",
                       "installed_probe", "-c", tmp / "pytest.ini", "--rootdir", tmp,
                       "--confcutdir", TESTS, *tests], tmp, PYTHONPATH=str(tmp),
                      PYTHONDONTWRITEBYTECODE="1")
    tested = tmp / "installed_probe.py.out"
    version, where = probe.stdout.split()
    return dict(venv=venv, probe=(version, where), site=Path(where).parents[1], tests=tests,
                run=package_run,
                tested=tested.read_text() if tested.exists() else "(pytest did not finish)",
                before=before, after=checkout_files())


def test_installs_offline_into_a_venv_with_the_system_packages(installed):
    """pip install --no-deps --no-build-isolation (no index) into a venv that sees Debian's numpy
    and matplotlib: the installed copy imports from outside the checkout with its version, and
    holds every file of the package (modules and data)."""
    version, where = installed["probe"]
    assert version == cohesive_disk.__version__
    assert Path(where).is_relative_to(installed["venv"]), where
    assert not Path(where).is_relative_to(REPO), where
    package = SOURCE / "cohesive_disk"
    site = installed["site"]
    shipped = {path.relative_to(site) for path in site.glob("cohesive_disk/**/*")}
    missing = [str(path.relative_to(SOURCE)) for path in package.glob("**/*")
               if path.is_file() and "__pycache__" not in path.parts
               and path.relative_to(SOURCE) not in shipped]
    assert not missing, f"files of the package not installed: {missing}"


def test_package_tests_pass_on_the_installed_copy(installed):
    """The tests of tests/analysis that test the package alone pass with the venv's python, from
    a temporary folder, on the installed copy."""
    names = {path.name for path in installed["tests"]}
    assert {"test_python_package.py", "test_stats.py", "test_extxyz.py"} <= names, names
    assert "test_bad_input.py" not in names    # runs the cd-* programs
    run = installed["run"]
    assert run.returncode == 0, run.stdout[-3000:] + run.stderr[-3000:]
    assert re.search(r"\b\d+ passed", run.stdout), run.stdout
    assert Path(installed["tested"]).is_relative_to(installed["venv"]), installed["tested"]


def test_nothing_is_written_into_the_checkout(installed):
    """Installing, importing and testing the installed copy leave every file of the checkout as
    it was (ignored ones included: no bytecode, no build folder, no cache)."""
    before, after = installed["before"], installed["after"]
    changed = sorted(path for path in before.keys() | after.keys()
                     if before.get(path) != after.get(path))
    assert not changed, f"written into the checkout: {changed[:20]}"


@pytest.mark.xfail(CAMPAIGN_INSIDE, strict=True,
                   reason="cohesive_disk/reproduction (the paper study's campaign) is still in "
                          "the package; it fails until the campaign moves to studies/")
def test_installed_files_name_no_study_and_no_issue(installed):
    site = installed["site"]
    files = [path for path in site.glob("cohesive_disk*/**/*")
             if path.is_file() and "__pycache__" not in path.parts]
    assert any(path.name == "state.py" for path in files), files
    named = [f"{path.relative_to(site)}:{number}: {line.strip()}"
             for path in files
             for number, line in enumerate(path.read_text(errors="replace").splitlines(), 1)
             if STUDY_OR_ISSUE.search(line)]
    assert not named, "\n".join(named[:20])
