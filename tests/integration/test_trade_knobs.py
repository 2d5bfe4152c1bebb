"""The knobs of the speed-accuracy study (issue 14) reach the run: the driver's command line
for a case with dt_divisor, tolerance, mass_scale and erate, and what LAMMPS then does with it
(time step, criterion tolerance, cell mass, cap) on a small method-1 sample."""
import math
import os
import re
import subprocess

import pytest

from cohesive_disk import log as lammps_log
from cohesive_disk.istate import make_istate, write_data
from cohesive_disk.reproduction import cases, run
from lammps_runner import ENV, requires_lammps


def variables(command):
    """The -var name value pairs of a LAMMPS command line."""
    return {command[k + 1]: command[k + 2] for k in range(len(command) - 2)
            if command[k] == "-var"}


def test_knobs_reach_the_command_line_with_scaled_step_caps():
    os.environ.setdefault("LMP", "lmp")
    c = cases.case("t", 1, 0.13, 0.5, 0.005, kappa=1e5, max_steps=1000, erate=0.05,
                   dt_divisor=100, tolerance=1e-5, mass_scale=10.0)
    v = variables(run.lammps_command(c, "d", "o", cell_mass=3.5))
    assert v["dt_divisor"] == "100" and v["eq_tolerance"] == "1e-05"
    assert v["baro_extra"] == "erate 0.05 cap area mass 35"
    assert v["max_steps"] == "2000"    # twice the steps at half the time step
    # the settling lasts as long in time: sqrt(kappa/1e4) and the time step's factor
    assert int(v["settle_steps"]) == round(100000 * math.sqrt(10) * 2)
    default = variables(run.lammps_command(cases.case("d", 1, 0.13, 0.5, 0.0), "d", "o"))
    assert "dt_divisor" not in default and "eq_tolerance" not in default
    assert "baro_extra" not in default and default["max_steps"] == "200000"


def test_default_cell_mass_is_the_fix_default():
    """0.3 sum(d^2) max(d) / L for a square cell."""
    assert run.default_cell_mass([1.0, 0.5], 10.0) == pytest.approx(0.3 * 1.25 * 1.0 / 10.0)


@requires_lammps
def test_a_method1_run_takes_the_time_step_tolerance_and_mass_it_is_given(tmp_path):
    pos, diam, side = make_istate(40, 0.3, 5)
    write_data(tmp_path / "is.data", pos, diam, side)
    mass = 2.5 * run.default_cell_mass(diam, side)
    c = cases.case("t", 1, 0.3, 0.5, 0.0, kappa=1e4, max_steps=300, dt_divisor=80,
                   tolerance=3e-4, mass_scale=2.5, n=40)
    command = run.lammps_command(c, str(tmp_path / "is.data"), str(tmp_path / "s"),
                                 cell_mass=run.default_cell_mass(diam, side))
    command = [a for a in command]
    command[command.index("settle_damping") + 1] = "0"       # the paper's dynamics only
    proc = subprocess.run(command, cwd=tmp_path, env=ENV, capture_output=True, text=True,
                          timeout=300)
    text = open(tmp_path / "log.lammps").read()
    assert proc.returncode == 0, lammps_log.error_line(text) or proc.stderr[-2000:]
    dt = 2 * math.pi * math.sqrt(0.125 / 1e4) / 80
    steps = [float(m) for m in re.findall(r"^timestep ([-+.0-9eE]+)$", text, re.M)]
    assert steps and steps[-1] == pytest.approx(dt, rel=1e-9)
    assert "cohesive/equilibrium baro baro tolerance 0.0003" in text
    assert f"mass {mass:.10g}" in text
