"""The paper study's workflow as its tests run it: the study's folder, the build check, snakemake
with every file under a given folder, the job counts of a dry run."""
import os
import shutil
import subprocess
from pathlib import Path

import pytest

STUDY = Path(__file__).resolve().parents[1]
SNAKEMAKE = shutil.which("snakemake")


def needs_build():
    """Skip unless build/env.sh was sourced (LMP, the cd-* programs on PATH)."""
    if not os.environ.get("LMP") or not shutil.which("cd-forces"):
        pytest.skip("source build/env.sh first (LMP and the cd-* programs)")
    if SNAKEMAKE is None:
        pytest.skip("snakemake is not installed (tools/setup.sh installs it)")


def workflow_config(folder, **more):
    """--config pairs putting every file of the workflow under `folder`."""
    pairs = dict(records=folder / "records", runs=folder / "runs",
                 results=folder / "results.json", report=folder / "report", **more)
    return [f"{k}={v}" for k, v in pairs.items()]


def snakemake(folder, *args, config=(), env=None, check=True):
    """Run the study's Snakefile from `folder` (its .snakemake/ there) with its files under
    `folder`."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    cmd = [SNAKEMAKE, "-s", str(STUDY / "Snakefile"), *args, "--config",
           *workflow_config(folder), *config]
    proc = subprocess.run(cmd, cwd=folder, capture_output=True, text=True, timeout=600,
                          env=env or os.environ)
    if check:
        assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    return proc


def job_counts(dry_run_output):
    """{rule: count} of a dry run's job-stats table."""
    counts, table = {}, False
    for line in dry_run_output.splitlines():
        words = line.split()
        if words[:2] == ["job", "count"]:
            table = True
        elif table and len(words) >= 2 and words[1].isdigit():
            counts[words[0]] = int(words[1])
            if words[0] == "total":
                break
    return counts
