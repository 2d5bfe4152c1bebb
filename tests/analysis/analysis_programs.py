"""Running the built programs (COHESIVE_DISK_BUILD, default <repo>/build, + /bin) from tests."""

import json
import os
import subprocess
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
BIN = Path(os.environ.get("COHESIVE_DISK_BUILD", str(REPO / "build"))) / "bin"


def program(name):
    path = BIN / name
    if not path.exists():
        pytest.skip(f"{name} is not built (looked in {BIN}; set COHESIVE_DISK_BUILD)")
    return str(path)


def run(name, *args, check=True):
    """Run one of the programs; returns the CompletedProcess."""
    proc = subprocess.run([program(name), *map(str, args)], capture_output=True, text=True,
                          timeout=120)
    if check and proc.returncode != 0:
        raise AssertionError(f"{name} failed ({proc.returncode}):\n{proc.stderr}")
    return proc


def run_json(name, prefix, *args):
    """Run a program on PREFIX.atoms / PREFIX.contacts and return its JSON output."""
    out = f"{prefix}.{name}.json"
    run(name, "--atoms", f"{prefix}.atoms", "--contacts", f"{prefix}.contacts", "--json", out,
        *args)
    with open(out) as f:
        return json.load(f)
