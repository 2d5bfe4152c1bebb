"""The compaction study's workflow: its report is a function of its records, a capped sample
whose uncapped twin never reached the cap is not run, and a short run (60 disks at Phi_I = 0.36) gives a record
and a watched record through the product's runner and dump reader."""
import importlib
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

STUDY = Path(__file__).resolve().parents[1]
SCRIPT = STUDY / "scripts" / "compaction_study.py"
needs_lammps = pytest.mark.skipif(
    not (os.environ.get("LMP") and os.environ.get("COHESIVE_DISK_PLUGIN")),
    reason="source build/env.sh first (LMP, COHESIVE_DISK_PLUGIN)")


@pytest.fixture
def study(monkeypatch):
    """The study's script as a module (its folder first on the path, as when it is run)."""
    monkeypatch.syspath_prepend(str(STUDY / "scripts"))
    return importlib.import_module("compaction_study")


@pytest.fixture
def design(study):
    return importlib.import_module("design")


def test_report_is_regenerated_from_the_records(tmp_path):
    pytest.importorskip("matplotlib")
    subprocess.run([sys.executable, str(SCRIPT), "report", "--report", str(tmp_path / "r.md"),
                    "--figures", str(tmp_path)], check=True, capture_output=True, timeout=120)
    assert (tmp_path / "r.md").read_text() == (STUDY / "report.md").read_text()
    assert (tmp_path / "compaction_watch.png").exists()


def test_every_sample_of_the_design_has_a_record(study):
    names = {p.stem for p in (STUDY / "records").glob("*.json")}
    assert set(study.samples()) <= names
    assert {"watch_" + s["name"] for s in study.WATCHED} <= names


def test_capped_sample_below_its_twins_peak_is_not_run(study, design, tmp_path, monkeypatch):
    monkeypatch.setattr(study, "RECORDS", str(tmp_path))
    capped = design.sample("remap", 0.13, 1, "mu0.15_norr", "cap0.05")
    twin = dict(design.sample("remap", 0.13, 1, "mu0.15_norr", "uncapped"), peak_rate=0.045)
    (tmp_path / f"{twin['name']}.json").write_text(json.dumps(twin))
    record = study.run_sample(capped)
    assert record == {"name": capped["name"],
                      "skipped": f"the cap cannot engage: {twin['name']} never reached it"}
    study.write_record(record)
    assert study.load(str(tmp_path)) == [twin]    # the skipped sample counts as not run


@needs_lammps
def test_short_run_gives_a_record_and_a_watched_record(study, design, tmp_path, monkeypatch):
    monkeypatch.setattr(study, "RUNS", str(tmp_path))
    s = design.sample("remap", 0.36, 1, "mu0.15_norr", "uncapped", n=60, max_steps=60000)
    r = study.run_sample(s)
    assert "error" not in r, r.get("error")
    assert r["steps"] == 60000 and 0.36 <= r["phi"] < 0.9 and r["peak_rate"] > 0
    w = study.watch(s, 20000, runs=str(tmp_path))
    assert "error" not in w, w.get("error")
    assert [f["step"] for f in w["frames"]] == [0, 20000, 40000, 60000]
    # the frames' solid fraction from the dumped box is the record's at the end
    assert w["frames"][-1]["phi"] == pytest.approx(w["phi"], rel=1e-3)
    assert 0 < w["phi_centre"] and 0 < w["phi_border"]
    # the interacting pairs read from the dump are the coordination LAMMPS printed: z N / 2
    assert w["frames"][-1]["contacts"] > 10
    assert abs(w["frames"][-1]["contacts"] - w["z"] * w["N"] / 2) < 1
    shutil.rmtree(tmp_path / s["name"], ignore_errors=True)
