"""The numerical knobs of a case (cohesive_disk.method_sample) reach the run: its command line
with dt_divisor, tolerance, mass_scale and erate, and what LAMMPS then does with it (time
step, criterion tolerance, cell mass, cap) on a small method-1 sample."""
import math
import os
import re
import subprocess

import pytest

from cohesive_disk import log as lammps_log
from cohesive_disk.istate import make_istate, write_data
from cohesive_disk import method_sample as cases
from cohesive_disk.lammps_run import lammps_command as lammps_command_line
from cohesive_disk.scene import default_cell_mass, method_script, scene_timestep
from lammps_runner import ENV, requires_lammps


def variables(command):
    """The -var name value pairs of a LAMMPS command line."""
    return {command[k + 1]: command[k + 2] for k in range(len(command) - 2)
            if command[k] == "-var"}


def lammps_command(c, data, out, cell_mass=None):
    """The command line of case `c` (in.method1 or in.method2 of this checkout)."""
    return lammps_command_line(method_script(c["method"], os.path.join(ENV["COHESIVE_DISK_ROOT"],
                                                                       "examples")),
                               cases.case_variables(c, data, out, cell_mass),
                               lmp=ENV.get("LMP", "lmp"))


def test_knobs_reach_the_command_line_with_scaled_step_caps():
    c = cases.case("t", 1, 0.13, 0.5, 0.005, kappa=1e5, max_steps=1000, erate=0.05,
                   dt_divisor=100, tolerance=1e-5, mass_scale=10.0)
    v = variables(lammps_command(c, "d", "o", cell_mass=3.5))
    assert v["dt_divisor"] == "100" and v["eq_tolerance"] == "1e-05"
    assert v["baro_extra"] == "erate 0.05 cap area mass 35"
    assert v["max_steps"] == "2000"    # twice the steps at half the time step
    # the settling lasts as long in time: sqrt(kappa/1e4) and the time step's factor
    assert int(v["settle_steps"]) == round(100000 * math.sqrt(10) * 2)
    default = variables(lammps_command(cases.case("d", 1, 0.13, 0.5, 0.0), "d", "o"))
    assert "dt_divisor" not in default and "eq_tolerance" not in default
    assert "baro_extra" not in default and default["max_steps"] == "200000"
    assert "agg_max_steps" not in default


def test_a_slow_aggregation_gets_its_own_cap():
    c = cases.case("t", 2, 0.36, 0.5, 0.005, series="V0A", kappa=1e5, max_steps=1000,
                   agg_max_steps=5000, dt_divisor=100)
    v = variables(lammps_command(c, "d", "o"))
    assert v["max_steps"] == "2000" and v["agg_max_steps"] == "10000"


def test_default_cell_mass_is_the_fix_default():
    """0.3 sum(d^2) max(d) / L for a square cell."""
    assert default_cell_mass([1.0, 0.5], 10.0) == pytest.approx(0.3 * 1.25 * 1.0 / 10.0)


@requires_lammps
def test_a_method1_run_takes_the_time_step_tolerance_and_mass_it_is_given(tmp_path):
    pos, diam, side = make_istate(40, 0.3, 5)
    write_data(tmp_path / "is.data", pos, diam, side)
    mass = 2.5 * default_cell_mass(diam, side)
    c = cases.case("t", 1, 0.3, 0.5, 0.0, kappa=1e4, max_steps=300, dt_divisor=80,
                   tolerance=3e-4, mass_scale=2.5, n=40)
    command = lammps_command(c, str(tmp_path / "is.data"), str(tmp_path / "s"),
                             cell_mass=default_cell_mass(diam, side))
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


def settled_run(tmp_path, tolerance):
    """A 40-disk method-1 sample with a short undamped stage, settled at `tolerance`: the
    steps of its damped stage(s) and its last EQUILIBRIUM line's force ratio."""
    pos, diam, side = make_istate(40, 0.3, 5)
    folder = tmp_path / f"t{tolerance:g}"
    folder.mkdir()
    write_data(folder / "is.data", pos, diam, side)
    c = cases.case("t", 1, 0.3, 0.5, 0.0, kappa=1e4, max_steps=2000, tolerance=tolerance,
                   n=40)
    command = lammps_command(c, str(folder / "is.data"), str(folder / "s"),
                             cell_mass=default_cell_mass(diam, side))
    proc = subprocess.run(command, cwd=folder, env=ENV, capture_output=True, text=True,
                          timeout=300)
    text = open(folder / "log.lammps").read()
    assert proc.returncode == 0, lammps_log.error_line(text) or proc.stderr[-2000:]
    # the damped stages are the runs under fix cdSettle (viscous/disk)
    damped = re.findall(r"fix cdSettle all viscous/disk.*?\nLoop time of \S+ on \d+ procs for (\d+) "
                        r"steps", text, re.S)
    line = re.findall(r"^EQUILIBRIUM METHOD1 .*$", text, re.M)[-1].split()
    return sum(int(s) for s in damped), float(line[6]), int(line[-1])


@requires_lammps
def test_the_settling_stops_at_the_tolerance_it_is_given(tmp_path):
    """The damped settling ends when the contact forces balance within the criterion's own
    tolerance: a 3e-3 settling stops well before a 1e-4 one (the damping time is 1 T0, so
    from 3e-3 to 1e-4 F1 takes ~3.4 T0, thousands of steps), and each ends within its own
    (1e-2 would pass the unloaded I-state: its stress ratio is 0.01)."""
    loose_steps, loose_force, loose_settled = settled_run(tmp_path, 3e-3)
    tight_steps, tight_force, tight_settled = settled_run(tmp_path, 1e-4)
    assert loose_settled == 1 and tight_settled == 1
    assert loose_force < 3e-3 and tight_force < 1e-4
    assert loose_steps < tight_steps - 2000, (loose_steps, tight_steps)


@requires_lammps
@pytest.mark.parametrize("preset, extra, kappa, divisor, tolerance", [
    ("converged", [], 1e5, 100, "1e-05"),
    ("converged", ["-var", "kappa", "1e4"], 1e4, 100, "1e-05"),     # a -var beside it wins
    ("paper", [], 1e5, 50, None)])
def test_method1_takes_a_preset_by_name(tmp_path, preset, extra, kappa, divisor, tolerance):
    pos, diam, side = make_istate(40, 0.3, 5)
    write_data(tmp_path / "is.data", pos, diam, side)
    command = [ENV["LMP"], "-in", os.path.join(ENV["COHESIVE_DISK_ROOT"], "examples", "method1",
                                                "in.method1"),
               "-var", "data", "is.data", "-var", "out", "s", "-var", "preset", preset,
               "-var", "max_steps", "200", "-log", "log.lammps", "-screen", "none"] + extra
    proc = subprocess.run(command, cwd=tmp_path, env=ENV, capture_output=True, text=True,
                          timeout=300)
    text = open(tmp_path / "log.lammps").read()
    assert proc.returncode == 0, lammps_log.error_line(text) or proc.stderr[-2000:]
    steps = [float(m) for m in re.findall(r"^timestep ([-+.0-9eE]+)$", text, re.M)]
    assert steps[-1] == pytest.approx(scene_timestep(kappa, divisor), rel=1e-9)
    assert re.search(r"^pair_coeff .* kn %g " % kappa, text, re.M)
    if tolerance:
        assert f"cohesive/equilibrium baro baro tolerance {tolerance}" in text
    else:
        assert re.search(r"^compute eq all cohesive/equilibrium baro baro\s*$", text, re.M)


@requires_lammps
def test_an_unknown_preset_is_an_error_naming_it(tmp_path):
    command = [ENV["LMP"], "-in", os.path.join(ENV["COHESIVE_DISK_ROOT"], "examples", "method1",
                                                "in.method1"),
               "-var", "preset", "fastest", "-log", "log.lammps", "-screen", "none"]
    proc = subprocess.run(command, cwd=tmp_path, env=ENV, capture_output=True, text=True,
                          timeout=60)
    assert proc.returncode != 0
    assert "presets/fastest.lmp" in open(tmp_path / "log.lammps").read() + proc.stdout
