"""`python3 -m cohesive_disk.istate` is the I-state command line, and make_istate.py the same
command: the same arguments write the same file; --a and --ma write the same disks in the
scene's length and mass units (positions and diameters times a, masses m(a) (d/a)^2)."""
import os
import subprocess
import sys

import numpy as np

from lammps_runner import ENV, ROOT

ARGS = ["--n", "30", "--phi", "0.25", "--seed", "7"]


def run(cmd, cwd):
    proc = subprocess.run(cmd, cwd=cwd, env=ENV, capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0, proc.stderr
    return proc.stdout


def atoms(path):
    """(side, rows id type diameter density x y z) of a data file written by write_data."""
    lines = open(path).read().splitlines()
    side = float(next(l for l in lines if l.endswith("xlo xhi")).split()[1])
    start = lines.index("Atoms # sphere") + 2
    rows = [l.split() for l in lines[start:] if l.strip()][:30]
    return side, np.array(rows, dtype=float)


def test_module_command_line_writes_the_make_istate_file(tmp_path):
    out = run([sys.executable, "-m", "cohesive_disk.istate", *ARGS, "--out", "m.data"], tmp_path)
    assert "wrote m.data: N=30 phi=0.2500" in out
    run([sys.executable, os.path.join(ROOT, "examples/common/make_istate.py"), *ARGS, "--out",
         "s.data"], tmp_path)
    assert (tmp_path / "m.data").read_text() == (tmp_path / "s.data").read_text()


def test_length_and_mass_units_scale_the_same_disks(tmp_path):
    run([sys.executable, "-m", "cohesive_disk.istate", *ARGS, "--out", "lj.data"], tmp_path)
    run([sys.executable, "-m", "cohesive_disk.istate", *ARGS, "--a", "10", "--ma", "630",
         "--out", "um.data"], tmp_path)
    side_lj, lj = atoms(tmp_path / "lj.data")
    side_um, um = atoms(tmp_path / "um.data")
    assert np.isclose(side_um, 10 * side_lj, rtol=1e-14)
    for column in (2, 4, 5):  # diameter, x, y
        assert np.allclose(um[:, column], 10 * lj[:, column], rtol=1e-14)
    d = um[:, 2]
    sphere_mass = um[:, 3] * 4 / 3 * np.pi * (d / 2) ** 3  # what read_data makes of the density
    assert np.allclose(sphere_mass, 630 * (d / 10) ** 2, rtol=1e-12)


def test_velocities_in_physical_units_need_vstar(tmp_path):
    proc = subprocess.run([sys.executable, "-m", "cohesive_disk.istate", *ARGS, "--a", "10",
                           "--v0", "9.48", "--out", "v.data"], cwd=tmp_path, env=ENV,
                          capture_output=True, text=True)
    assert proc.returncode == 2 and "give --vstar" in proc.stderr
    assert not (tmp_path / "v.data").exists()
