"""The test suites' layout: a test module imports no other test module (nor a conftest.py).

What several modules share lives in helper modules (lammps_runner, final_states, ...) and
their fixtures in conftest.py.  An imported test module is collected again under the importer's
name, runs its module-scoped fixtures twice and ties the two modules' edits together.
"""
import ast
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]


def suite_files():
    """Every Python file of the product's tests (tests/) and of each study's (studies/*/tests)."""
    files = set(REPO.glob("tests/**/*.py")) | set(REPO.glob("studies/*/tests/**/*.py"))
    return sorted(files)


def is_test_module(dotted):
    """A dotted module name one of whose parts is a test module or a conftest."""
    return any(part.startswith("test_") or part == "conftest" for part in dotted.split("."))


def imported_test_modules(source):
    """The names of the test modules (and conftests) that `source` imports, in any form: import,
    from-import (absolute or relative, a test function imported by name included), and
    importlib.import_module or __import__ of a literal name."""
    found = []
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Import):
            found += [alias.name for alias in node.names if is_test_module(alias.name)]
        elif isinstance(node, ast.ImportFrom):
            if node.module and is_test_module(node.module):
                found.append(node.module)
            found += [alias.name for alias in node.names if is_test_module(alias.name)]
        elif isinstance(node, ast.Call) and node.args and isinstance(node.args[0], ast.Constant):
            called = node.func.attr if isinstance(node.func, ast.Attribute) else \
                getattr(node.func, "id", None)
            name = node.args[0].value
            if called in ("import_module", "__import__") and isinstance(name, str) \
                    and is_test_module(name):
                found.append(name)
    return found


def test_the_check_finds_every_form_of_import():
    imports = {
        "from test_baro import KN, packing_scene": ["test_baro"],
        "import test_nve_disk as nve": ["test_nve_disk"],
        "def f():\n    from test_pair_many_body import final_state\n": ["test_pair_many_body"],
        "from . import test_tradeoff": ["test_tradeoff"],
        "from tests.integration.test_baro import KN": ["tests.integration.test_baro"],
        "from conftest import packing_data": ["conftest"],
        "import importlib\nimportlib.import_module('test_bad_input')": ["test_bad_input"],
        "m = __import__('test_elastic')": ["test_elastic"],
    }
    for source, expected in imports.items():
        assert imported_test_modules(source) == expected, source
    helpers = ("from lammps_runner import run_lammps\nimport final_states\n"
               "from cohesive_disk.istate import make_istate\nimportlib.import_module('scenes')\n")
    assert imported_test_modules(helpers) == []


def test_no_test_module_imports_another():
    files = suite_files()
    assert len(files) > 40 and any("studies" in f.parts for f in files), "the suites were found"
    offenders = {str(f.relative_to(REPO)): names for f in files
                 if (names := imported_test_modules(f.read_text()))}
    assert not offenders, f"test modules imported (move what they share to a helper module or " \
                          f"a conftest.py fixture): {offenders}"
