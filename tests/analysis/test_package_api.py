"""The Python package as a user installs and reads it: a version (the project's, from
CMakeLists.txt), and a docstring on every public module, class and function."""

import importlib
import inspect
import pkgutil
import re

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

