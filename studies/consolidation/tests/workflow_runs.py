"""Helpers of the consolidation study's tests: the study's folder, the workflow run from a
test's own folder with every file under it, and the jobs a dry run plans."""
import collections
import os
import re
import shutil
import subprocess
from pathlib import Path

import pytest

STUDY = Path(__file__).resolve().parents[1]
SNAKEMAKE = shutil.which("snakemake")


def needs_build():
    """Skip unless LAMMPS, the cd-* programs (build/env.sh) and snakemake are there."""
    missing = [name for name, found in (("$LMP", os.environ.get("LMP")),
                                        ("cd-forces", shutil.which("cd-forces")),
                                        ("snakemake", SNAKEMAKE)) if not found]
    if missing:
        pytest.skip(f"{', '.join(missing)} missing: source build/env.sh (tools/setup.sh "
                    "installs snakemake)")


def snakemake(folder, *args, config=()):
    """The study's Snakefile run from `folder`, its records, runs and report under it."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    pairs = [f"{k}={folder / k}"
             for k in ("records", "paths", "moduli", "networks", "runs", "report")]
    proc = subprocess.run([SNAKEMAKE, "-s", str(STUDY / "Snakefile"), *args, "--config",
                           *pairs, *config], cwd=folder, capture_output=True, text=True,
                          timeout=600)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    return proc.stdout + proc.stderr


def planned_jobs(text):
    """{rule: number of jobs} that a dry run's output announces ("rule NAME:" or
    "localrule NAME:" per job)."""
    return dict(collections.Counter(re.findall(r"^(?:local)?rule (\w+):", text, re.M)))
