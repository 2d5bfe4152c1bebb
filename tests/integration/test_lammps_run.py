"""cohesive_disk.lammps_run and cohesive_disk.measure as a study uses them: a LAMMPS input run
with -var variables in a folder, its EQUILIBRIUM line and loop times read from the log; a
written state measured into one dict by cd-forces, cd-rigidity and cd-structure; the machine's
failures raised (never returned as an outcome), the simulation's returned."""
import json
import os
import stat

import numpy as np
import pytest

from cohesive_disk import read_state
from cohesive_disk.environment import DiskFull, KilledBySignal, ProgramMissing
from cohesive_disk.istate import make_istate, write_data
from cohesive_disk.lammps_run import run_lammps
from cohesive_disk.measure import measure_state
from cohesive_disk.scene import method_script, method_variables
from lammps_runner import ENV, ROOT, requires_lammps

EXAMPLES = os.path.join(ROOT, "examples")


def small_method1(folder, **more):
    """in.method1's variables for 40 disks (seconds)."""
    pos, diam, side = make_istate(40, 0.3, 5)
    write_data(os.path.join(folder, "is.data"), pos, diam, side)
    return method_variables(data="is.data", out="state", kappa=1e4, mu=0.5, mur=0.0,
                            cohesive=True, max_steps=20000, **more)


@pytest.fixture(scope="module")
def method1(tmp_path_factory):
    for k in ("COHESIVE_DISK_ROOT", "COHESIVE_DISK_PLUGIN", "PATH"):
        os.environ.setdefault(k, ENV[k])
    folder = str(tmp_path_factory.mktemp("m1"))
    return folder, run_lammps(method_script(1, EXAMPLES), small_method1(folder), folder,
                              lmp=ENV["LMP"])


@requires_lammps
def test_a_run_gives_its_equilibrium_line_and_loop_times(method1):
    folder, run = method1
    assert run.returncode == 0 and run.error is None
    line = run.stages["METHOD1"]
    with open(os.path.join(folder, "log.lammps")) as fh:
        text = fh.read()
    raw = next(ln for ln in text.splitlines() if ln.startswith("EQUILIBRIUM METHOD1 "))
    assert line["step"] == int(raw.split()[2]) and line["phi"] == float(raw.split()[4])
    assert run.loop_seconds > 0 and "METHOD1" in run.cell_rates


@requires_lammps
def test_measure_state_is_the_programs_outputs_and_the_pair_force_balance(method1):
    folder, run = method1
    prefix = os.path.join(folder, "state")
    m = measure_state(prefix, "friction")
    assert "analysis_errors" not in m
    with open(prefix + "_forces.json") as fh:
        forces = json.load(fh)
    with open(prefix + "_rigidity.json") as fh:
        rigidity = json.load(fh)
    assert m["z"] == forces["z"] and m["phi"] == forces["phi"] and m["h"] == rigidity["h"]
    # the largest net force from the dumped pair forces, in units of F1 = F0 = 1 (cohesive)
    net = read_state(prefix).net_forces()
    assert m["max_pair_force_balance"] == np.linalg.norm(net, axis=1).max()
    if run.stages["METHOD1"]["eq"]:
        assert m["max_pair_force_balance"] < 1e-4


@requires_lammps
def test_a_refusing_program_is_a_finding_a_missing_one_an_environment_failure(method1,
                                                                              monkeypatch):
    folder, _ = method1
    prefix = os.path.join(folder, "state")
    m = measure_state(prefix, "no-such-model")
    assert m["h"] is None and m["z"] is not None
    assert [e.split(":")[0] for e in m["analysis_errors"]] == ["rigidity"]
    monkeypatch.setenv("PATH", "/nonexistent")
    with pytest.raises(ProgramMissing, match="running cd-forces"):
        measure_state(prefix, "friction")


@requires_lammps
def test_a_lammps_error_is_an_outcome(tmp_path):
    run = run_lammps(method_script(1, EXAMPLES), dict(small_method1(str(tmp_path)),
                                                      kappa=-1), str(tmp_path), lmp=ENV["LMP"])
    assert run.returncode != 0 and run.error.startswith("ERROR") and "kn" in run.error


def stand_in(tmp_path, body):
    path = tmp_path / "lmp"
    path.write_text("#!/bin/sh\n" + body)
    path.chmod(path.stat().st_mode | stat.S_IEXEC)
    return str(path)


def test_machine_failures_are_raised(tmp_path):
    full = stand_in(tmp_path, 'echo "ERROR: Cannot open dump file: No space left on device" '
                              '> log.lammps\nexit 1\n')
    with pytest.raises(DiskFull, match="No space left on device"):
        run_lammps("in.x", {}, str(tmp_path / "a"), lmp=full)
    killed = stand_in(tmp_path, "kill -9 $$\n")
    with pytest.raises(KilledBySignal, match="SIGKILL") as e:
        run_lammps("in.x", {}, str(tmp_path / "b"), lmp=killed)
    assert e.value.signum == 9
    with pytest.raises(ProgramMissing, match="no-lmp"):
        run_lammps("in.x", {}, str(tmp_path / "c"), lmp=str(tmp_path / "no-lmp"))
    # mpirun reports a rank killed by a signal as 128 + the signal
    mpirun_like = stand_in(tmp_path, "exit 137\n")
    with pytest.raises(KilledBySignal, match="SIGKILL"):
        run_lammps("in.x", {}, str(tmp_path / "d"), lmp=mpirun_like)
