"""Set-up of the analysis tests: the Python package (analysis/python) and this folder on
sys.path. The helpers live in analysis_programs.py and analysis_builders.py."""

import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "analysis" / "python"))
sys.path.insert(0, str(Path(__file__).resolve().parent))
