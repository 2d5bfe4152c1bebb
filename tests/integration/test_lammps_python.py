"""A scene run from Python through LAMMPS's own module (`from lammps import lammps`, set up in
build/python/lammps by cmake/LammpsPython.cmake), the plugin loaded with lmp.command: the same
trajectory as the same script run by $LMP, and the liblammps the module loaded is the one of
the LAMMPS the plugin was built against."""
import os
import subprocess
import sys

import numpy as np
import pytest

from cohesive_disk.istate import make_istate, write_data
from lammps_runner import BUILD, ENV, LMP, PLUGIN, read_dump, requires_lammps

pytestmark = requires_lammps

SCENE = """units lj
dimension 2
atom_style sphere
atom_modify map array
comm_modify vel yes
read_data istate.data
pair_style cohesive/disk
pair_coeff * * kn 1e4 kt 1e4 zeta 0.8 mu 0.5 f0 1.0 d0 1e-3 kr 1.0 mur 0.005
neighbor 0.2 bin
fix 1 all nve/disk
fix 2 all pr/baro aniso 0.01
timestep 2e-4
run 300
write_dump all custom final.dump id x y vx vy fx fy modify sort id format float %.17g
"""

DRIVER = """import os, sys
from lammps import lammps
lmp = lammps(cmdargs=["-log", "none", "-screen", "none"])
lmp.command("plugin load " + os.environ["COHESIVE_DISK_PLUGIN"])
lmp.file("in.scene")
lib = [l.split()[-1] for l in open("/proc/self/maps") if "liblammps" in l]
print("LIBLAMMPS", os.path.realpath(lib[0]))
print("LX", lmp.get_thermo("lx"))
lmp.close()
"""


def test_lammps_python_module_runs_a_plugin_scene_as_lmp_does(tmp_path):
    module = os.path.join(BUILD, "python", "lammps", "core.py")
    assert os.path.exists(module), "build/python/lammps is missing: re-run cmake"
    pos, diam, side = make_istate(100, 0.3, 4)
    runs = {}
    for name in ("python", "lmp"):
        folder = tmp_path / name
        folder.mkdir()
        write_data(folder / "istate.data", pos, diam, side)
        (folder / "in.scene").write_text(SCENE)
        env = dict(ENV, COHESIVE_DISK_PLUGIN=PLUGIN)
        if name == "python":
            (folder / "driver.py").write_text(DRIVER)
            proc = subprocess.run(["/usr/bin/python3", "driver.py"], cwd=folder, env=env,
                                  capture_output=True, text=True, timeout=120)
        else:
            (folder / "in.lmp").write_text(f"plugin load {PLUGIN}\n" + SCENE)
            proc = subprocess.run([LMP, "-in", "in.lmp", "-log", "none"], cwd=folder, env=env,
                                  capture_output=True, text=True, timeout=120)
        assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]
        runs[name] = (proc.stdout, read_dump(str(folder / "final.dump"))[-1][2])
    loaded = [l.split()[1] for l in runs["python"][0].splitlines() if l.startswith("LIBLAMMPS")]
    lmp_lib = subprocess.run(["ldd", LMP], capture_output=True, text=True).stdout
    expected = next(l.split("=>")[1].split()[0] for l in lmp_lib.splitlines() if "liblammps" in l)
    assert loaded == [os.path.realpath(expected)]
    python, direct = runs["python"][1], runs["lmp"][1]
    for column in ("x", "y", "vx", "vy", "fx", "fy"):
        assert np.array_equal(python[column], direct[column]), column
    lx = [float(l.split()[1]) for l in runs["python"][0].splitlines() if l.startswith("LX")]
    assert lx[0] < side * (1 - 1e-6)  # P* = 0.01 shrank the cell
