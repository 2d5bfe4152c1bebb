"""Shared fixtures of the consolidation study's tests: the study's folder, the workflow run
from a test's own folder with every file under it, and the smoke set run once through it."""
import os
import shutil
import subprocess
from pathlib import Path

import pytest

STUDY = Path(__file__).resolve().parents[1]
SNAKEMAKE = shutil.which("snakemake")


def needs_build():
    """Skip unless build/env.sh was sourced (LMP, the cd-* programs) and snakemake exists."""
    if not os.environ.get("LMP") or not shutil.which("cd-forces"):
        pytest.skip("source build/env.sh first (LMP and the cd-* programs)")
    if SNAKEMAKE is None:
        pytest.skip("snakemake is not installed (tools/setup.sh installs it)")


def snakemake(folder, *args, config=()):
    """The study's Snakefile run from `folder`, its records, runs and report under it."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    pairs = [f"{k}={folder / k}" for k in ("records", "paths", "runs", "report")]
    proc = subprocess.run([SNAKEMAKE, "-s", str(STUDY / "Snakefile"), *args, "--config",
                           *pairs, *config], cwd=folder, capture_output=True, text=True,
                          timeout=600)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    return proc.stdout + proc.stderr


def job_counts(text):
    """{rule: count} of a dry run's job-stats table."""
    counts, table = {}, False
    for line in text.splitlines():
        words = line.split()
        if words[:2] == ["job", "count"]:
            table = True
        elif table and len(words) >= 2 and words[1].isdigit():
            counts[words[0]] = int(words[1])
            if words[0] == "total":
                break
    return counts


@pytest.fixture(scope="session")
def smoke(tmp_path_factory):
    """The smoke set (one method-1 sample of 60 disks, a 3-stage path) through the workflow,
    then its report: the folder."""
    needs_build()
    folder = tmp_path_factory.mktemp("smoke")
    snakemake(folder, "--cores", "1", config=["sets=smoke"])
    snakemake(folder, "--cores", "1", "report", config=["sets=smoke"])
    return folder
