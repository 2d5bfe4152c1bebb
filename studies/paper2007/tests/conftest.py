"""Shared fixtures of the paper study's tests: the study's folder, the environment of
build/env.sh (the tests need it: `source build/env.sh` first), and one run of the smoke set
through the workflow in the module's own temporary folders (no default path of the study is
used by any test: records, runs, results, report and .snakemake are all under tmp)."""
import json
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


@pytest.fixture(scope="session")
def smoke(tmp_path_factory):
    """The smoke set (two method-1 samples and one method-2 sample, N = 100) run through the
    workflow on 2 cores: (its folder, {(case, seed): records})."""
    needs_build()
    folder = tmp_path_factory.mktemp("smoke")
    snakemake(folder, "--cores", "2", config=["sets=smoke"])
    records = {}
    for path in sorted((folder / "records").glob("*/s*.json")):
        records[(path.parent.name, int(path.stem[1:]))] = json.loads(path.read_text())
    return folder, records
