"""The Python package as a user installs and reads it: a version (the project's, from
CMakeLists.txt), and a docstring on every public module, class and function."""

import importlib
import inspect
import pkgutil
import os
import re
import shutil
import subprocess
import sys

import cohesive_disk
from analysis_programs import REPO


def public_modules():
    """cohesive_disk and every module below it whose name has no leading underscore."""
    yield cohesive_disk
    for info in pkgutil.walk_packages(cohesive_disk.__path__, "cohesive_disk."):
        if not any(part.startswith("_") for part in info.name.split(".")):
            yield importlib.import_module(info.name)


def public_objects(module):
    """(qualified name, object) of the functions, classes and methods `module` defines."""
    for name, obj in vars(module).items():
        if name.startswith("_") or getattr(obj, "__module__", None) != module.__name__:
            continue
        if inspect.isfunction(obj):
            yield f"{module.__name__}.{name}", obj
        elif inspect.isclass(obj):
            yield f"{module.__name__}.{name}", obj
            for attr, member in vars(obj).items():
                if attr.startswith("_"):
                    continue
                member = member.fget if isinstance(member, property) else member
                if inspect.isfunction(member) or isinstance(member, (staticmethod, classmethod)):
                    yield f"{module.__name__}.{name}.{attr}", getattr(member, "__func__", member)


def test_every_public_function_has_a_docstring():
    missing = [module.__name__ for module in public_modules() if not inspect.getdoc(module)]
    missing += [name for module in public_modules() for name, obj in public_objects(module)
                if not (obj.__doc__ or "").strip()]
    assert not missing, "no docstring: " + ", ".join(missing)


def test_version_is_the_projects():
    cmake = (REPO / "CMakeLists.txt").read_text()
    assert re.search(r"project\(cohesive_disk VERSION \$\{", cmake), "CMake reads the version"
    source = (REPO / "analysis" / "python" / "cohesive_disk" / "_version.py").read_text()
    assert re.fullmatch(r"\d+\.\d+(\.\d+)?", cohesive_disk.__version__)
    assert f'__version__ = "{cohesive_disk.__version__}"' in source


def test_installs_offline_into_a_venv_with_the_system_packages(tmp_path):
    """pip install --no-deps --no-build-isolation (no index) into a venv that sees Debian's numpy
    and matplotlib: the installed copy imports from outside the checkout with its version."""
    source = tmp_path / "source"  # setuptools builds in the source tree: a copy keeps it clean
    shutil.copytree(REPO / "analysis" / "python", source,
                    ignore=shutil.ignore_patterns("__pycache__", "build", "*.egg-info"))
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--system-site-packages", str(venv)], check=True)
    python = str(venv / "bin" / "python")
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    install = subprocess.run([python, "-m", "pip", "install", "--no-deps", "--no-build-isolation",
                              "--no-index", "--quiet", str(source)],
                             capture_output=True, text=True, env=env, cwd=tmp_path)
    assert install.returncode == 0, install.stderr
    probe = subprocess.run([python, "-c", "import cohesive_disk, cohesive_disk.plot, "
                            "cohesive_disk.extxyz; print(cohesive_disk.__version__, "
                            "cohesive_disk.__file__)"],
                           capture_output=True, text=True, env=env, cwd=tmp_path)
    assert probe.returncode == 0, probe.stderr
    version, where = probe.stdout.split()
    assert version == cohesive_disk.__version__
    assert str(venv) in where
