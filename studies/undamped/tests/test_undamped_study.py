"""The undamped comparison's workflow: its report is a function of its records, the
Snakefile's jobs are the script's samples, and a short run (60 disks, 3 frames) is measured
through the product's runner, dump readers and modal analysis."""
import importlib
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

STUDY = Path(__file__).resolve().parents[1]
SCRIPT = STUDY / "scripts" / "undamped_study.py"


@pytest.fixture
def study(monkeypatch):
    """The study's script as a module (its folder first on the path, as when it is run)."""
    monkeypatch.syspath_prepend(str(STUDY / "scripts"))
    return importlib.import_module("undamped_study")


def test_report_is_regenerated_from_the_records(tmp_path):
    subprocess.run([sys.executable, str(SCRIPT), "report", "--report", str(tmp_path / "r.md")],
                   check=True, capture_output=True, timeout=120)
    assert (tmp_path / "r.md").read_text() == (STUDY / "report.md").read_text()


@pytest.mark.skipif(not shutil.which("snakemake"), reason="apt-get install snakemake")
def test_snakefile_jobs_are_the_scripts_samples(study):
    out = subprocess.run(["snakemake", "-s", str(STUDY / "Snakefile"), "-n", "--forceall"],
                         capture_output=True, text=True, timeout=120, cwd=STUDY)
    assert out.returncode == 0, out.stderr
    jobs = set(re.findall(r"wildcards: name=(\S+)", out.stdout))
    assert jobs == set(study.samples())
    assert {p.stem for p in (STUDY / "records").glob("*.json")} == jobs


@pytest.mark.skipif(not (os.environ.get("LMP") and os.environ.get("COHESIVE_DISK_PLUGIN")),
                    reason="source build/env.sh first (LMP, COHESIVE_DISK_PLUGIN)")
def test_short_run_is_measured(study, tmp_path):
    case = dict(name="short", phi_I=0.36, mu=0.5, mur=0.0, kappa=1e4, n=60, max_steps=60000,
                frames=3, frame_every=100)
    folder, wall = study.run_sample(case, 1, str(tmp_path))
    r = study.measure(case, 1, folder, wall)
    assert r["sample"] == "short_s1" and len(r["analysed_frames"]) == 3
    assert [f["step"] for f in r["analysed_frames"]] == [60000, 60100, 60200]
    assert r["criteria_series"]["step"] == [60000.0, 60100.0, 60200.0]
    for f in r["analysed_frames"]:
        assert sum(f["disks_by_interactions"]) == 60
        assert 0.0 <= f["ke_rotational_share"] <= 1.0
        assert sum(f["ke_share_by_interactions"]) == pytest.approx(1.0)
