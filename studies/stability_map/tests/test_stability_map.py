"""The stability map's report is a function of its records, and a measurement writes the
record the report reads.

- The report written again from records/*.json, in the Snakefile's order, is the committed
  report.md line for line.
- A short measurement of the reference (20 disks, 100 steps) records tau = 2 pi sqrt(m_eff / K_N) for the conservative gas,
  m_eff half the lightest mass: the normal period, since K_N > F0/D0 and the gas has neither
  friction nor rolling resistance."""
import json
import math
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

STUDY = Path(__file__).resolve().parents[1]
SCRIPT = STUDY / "scripts" / "stability_map.py"
FRACTIONS = [500, 200, 100, 50, 30, 20, 14, 10, 7, 5, 3, 2]  # the dt = tau / k tried


def report_command():
    """The report rule's command, as the Snakefile gives it (a dry run that prints it)."""
    out = subprocess.run(["snakemake", "-s", str(STUDY / "Snakefile"), "-n", "-p", "--forcerun",
                          "report"], capture_output=True, text=True, timeout=120, cwd=STUDY)
    assert out.returncode == 0, out.stderr
    lines = [line.strip() for line in out.stdout.splitlines() if "stability_map.py report" in line]
    assert len(lines) == 1, out.stdout
    return lines[0].split()


@pytest.mark.skipif(not shutil.which("snakemake"), reason="apt-get install snakemake")
def test_report_is_regenerated_from_the_records(tmp_path):
    command = report_command()
    records = [word for word in command if word.startswith("records/")]
    assert len(records) == 16 and all((STUDY / r).exists() for r in records)
    assert command[-2:] == ["--markdown", "report.md"]
    report = tmp_path / "report.md"
    subprocess.run([sys.executable, *command[1:-1], str(report)], check=True, cwd=STUDY,
                   timeout=60)
    assert report.read_text() == (STUDY / "report.md").read_text()


@pytest.mark.skipif(not (os.environ.get("LMP") and os.environ.get("COHESIVE_DISK_PLUGIN")),
                    reason="source build/env.sh first (LMP, COHESIVE_DISK_PLUGIN)")
def test_short_measurement_records_the_normal_period(tmp_path):
    record = tmp_path / "reference.json"
    subprocess.run([sys.executable, str(SCRIPT), "measure", "--setting", "reference",
                    "--steps", "100", "--n", "20", "--json", str(record)],
                   check=True, capture_output=True, text=True, timeout=170)
    r = json.loads(record.read_text())
    assert (r["n"], r["steps"]) == (20, 100)
    row = r["result"]
    assert row["setting"] == "reference" and row["kappa"] == 1e4
    assert row["gas"] in FRACTIONS and row["packing"] in FRACTIONS
    import numpy as np
    diam = np.random.default_rng(7).uniform(0.5, 1.0, 20)  # the gas's first draw (seed 7)
    m_eff = diam.min() ** 2 / 2
    assert row["tau_gas"] == pytest.approx(2 * math.pi * math.sqrt(m_eff / 1e4), rel=1e-12)
