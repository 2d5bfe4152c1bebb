"""The audit's report is a function of its record: written again from
records/structure_audit.json into a scratch folder it is the committed report.md, line for
line, with one residual figure per state and per averaged fit."""
import subprocess
import sys
from pathlib import Path

import pytest

STUDY = Path(__file__).resolve().parents[1]
pytest.importorskip("matplotlib")


def test_report_is_regenerated_from_the_record(tmp_path):
    report = tmp_path / "report.md"
    subprocess.run([sys.executable, str(STUDY / "scripts" / "structure_audit.py"), "write",
                    "--report", str(report), "--figures", str(tmp_path)],
                   check=True, capture_output=True, text=True, timeout=120)
    assert report.read_text() == (STUDY / "report.md").read_text()
    linked = {line.split("](figures/")[1].rstrip(")") for line in report.read_text().splitlines()
              if "](figures/" in line}
    assert len(linked) == 12
    assert linked == {p.name for p in tmp_path.glob("*.png")}
    assert linked == {p.name for p in (STUDY / "figures").glob("*.png")}
