"""The picture scripts run on a small state and write PNG files."""

import json
import subprocess
import sys

import numpy as np
import pytest

from analysis_builders import make_state, save
from analysis_programs import REPO, run_json
from png_files import png_dpi

pytest.importorskip("matplotlib")
SCRIPTS = REPO / "analysis" / "scripts"


def script(name, *args):
    env = {"PYTHONPATH": str(REPO / "analysis" / "python"), "PATH": "/usr/bin:/bin"}
    proc = subprocess.run([sys.executable, str(SCRIPTS / name), *map(str, args)],
                          capture_output=True, text=True, env=env, timeout=120)
    assert proc.returncode == 0, proc.stderr


def is_png(path):
    return path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_network_forces_and_structure_pictures(tmp_path):
    x = np.array([[0.3, 2.0], [1.3, 2.0], [0.8, 2.0 + np.sqrt(0.75)], [3.6, 2.0]])
    pairs = [(0, 1, 1), (1, 2, 1), (0, 2, 1), (3, 0, 1)]  # the last one through the boundary
    forces = {"N": [0.5, -0.3, 0.0, 1e-6], "T": [0.1, 0.0, 0.0, 0.0], "Ne": [1.5, 0.7, 1.0, 1.0]}
    prefix = save(tmp_path, "s", make_state(x, 0.5, pairs, (4.0, 4.0), forces=forces))
    script("cd-plot-network", "--atoms", f"{prefix}.atoms", "--contacts", f"{prefix}.contacts",
           "--out", tmp_path / "net.png")
    assert is_png(tmp_path / "net.png")
    run_json("cd-forces", prefix, "--csv-prefix", tmp_path / "f")
    script("cd-plot-forces", "--csv-prefix", tmp_path / "f", "--out", tmp_path / "forces.png")
    assert is_png(tmp_path / "forces.png")
    k = np.geomspace(0.1, 5, 30)
    result = {"k": k.tolist(), "I": (1 / (1 + k ** 2)).tolist(), "I_err": (0.01 / (1 + k ** 2)).tolist(),
              "fit": {"k_min": 0, "k_max": 10, "dF": 1.5, "dF_err": None, "xi": 1.0, "xi_err": 0.1,
                      "I_model": (1 / (1 + k ** 2)).tolist()}}
    (tmp_path / "s.json").write_text(json.dumps(result))
    script("cd-plot-structure", tmp_path / "s.json", "--out", tmp_path / "sk.png")
    assert is_png(tmp_path / "sk.png")



def test_aggregates_picture_and_the_nearest_gap(tmp_path):
    """A chain of three touching disks and a lone one whose nearest gap, 0.4, is to disk 1
    through the periodic boundary (1.4 apart there, 2.6 from disk 3 inside the cell); the
    script writes the picture."""
    from cohesive_disk.plot import nearest_gap
    x = np.array([[1.0, 2.0], [2.0, 2.0], [3.0, 2.0], [5.6, 2.0]])
    state = make_state(x, 0.5, [(0, 1, 1), (1, 2, 1)], (6.0, 4.0))
    gap, lone, other = nearest_gap(state, np.array([3]))
    assert (lone, other) == (3, 0) and gap == pytest.approx(0.4, abs=1e-12)
    prefix = save(tmp_path, "s", state)
    script("cd-plot-aggregates", "--atoms", f"{prefix}.atoms", "--contacts", f"{prefix}.contacts",
           "--out", tmp_path / "agg.png", "--d0", 0.1)
    assert is_png(tmp_path / "agg.png")


def test_pictures_are_written_at_150_dpi_or_more(tmp_path):
    x = np.array([[1.0, 2.0], [2.0 - 1e-5, 2.0]])
    prefix = save(tmp_path, "s", make_state(x, 0.5, [(0, 1, 1)], (4.0, 4.0), forces={"N": [0.5]}))
    script("cd-plot-network", "--atoms", f"{prefix}.atoms", "--contacts", f"{prefix}.contacts",
           "--out", tmp_path / "net.png")
    run_json("cd-forces", prefix, "--csv-prefix", tmp_path / "f")
    script("cd-plot-forces", "--csv-prefix", tmp_path / "f", "--out", tmp_path / "forces.png")
    structure = run_json("cd-structure", prefix, "--no-fit")
    (tmp_path / "sk.json").write_text(json.dumps(structure))
    script("cd-plot-structure", tmp_path / "sk.json", "--out", tmp_path / "sk.png")
    script("cd-plot-aggregates", "--atoms", f"{prefix}.atoms", "--contacts", f"{prefix}.contacts",
           "--out", tmp_path / "agg.png")
    for name in ("net", "forces", "sk", "agg"):
        assert png_dpi(tmp_path / f"{name}.png") == pytest.approx(150, abs=0.1), name


@pytest.mark.parametrize("name,args", [
    ("cd-plot-network", ["--atoms", "missing.atoms", "--contacts", "missing.contacts"]),
    ("cd-plot-aggregates", ["--atoms", "missing.atoms", "--contacts", "missing.contacts"]),
    ("cd-plot-forces", ["--csv-prefix", "missing"]),
    ("cd-plot-structure", ["missing.json"]),
])
def test_a_missing_file_is_a_one_line_error(tmp_path, name, args):
    env = {"PYTHONPATH": str(REPO / "analysis" / "python"), "PATH": "/usr/bin:/bin"}
    proc = subprocess.run([sys.executable, str(SCRIPTS / name), *args, "--out", "x.png"],
                          capture_output=True, text=True, env=env, cwd=tmp_path, timeout=120)
    assert proc.returncode == 1 and proc.stdout == ""
    assert proc.stderr.startswith(f"{name}: error: ") and proc.stderr.count("\n") == 1, \
        proc.stderr
    assert "missing" in proc.stderr and "Traceback" not in proc.stderr
