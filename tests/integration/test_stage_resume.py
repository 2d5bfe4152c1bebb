"""A method-2 sample in parts: in.method2 writes a restart file after the aggregation and after
P* = 0, `-var stop_after` ends a run there and `-var resume` continues from one; the three
stage jobs of cohesive_disk.method_sample, chained by those files, give the records of one
uninterrupted run (series B, N = 100, seconds)."""
import json
import os

import pytest

from cohesive_disk import log as lammps_log
from cohesive_disk import method_sample
from cohesive_disk.lammps_run import run_lammps
from cohesive_disk.scene import method_script
from lammps_runner import ENV, requires_lammps

CASE = method_sample.case("m2B_phi0.26_mu0.5_norr_N100", 2, 0.26, 0.5, 0.0, series="B",
                          kappa_agg=1e2, n=100, seeds=(1,), max_steps=400000)


@pytest.fixture(scope="module")
def whole(tmp_path_factory):
    """One uninterrupted in.method2 run of the case: its folder and records."""
    for k in ("LMP", "COHESIVE_DISK_ROOT", "COHESIVE_DISK_PLUGIN", "PATH"):
        os.environ.setdefault(k, ENV[k])
    folder = str(tmp_path_factory.mktemp("whole"))
    data, mass = method_sample.write_istate(CASE, 1, folder)
    run = run_lammps(method_script(2), method_sample.case_variables(
        CASE, data, os.path.join(folder, "state"), mass), folder)
    return folder, method_sample.sample_records(CASE, 1, folder, run, 0.0, 1, 1)


@requires_lammps
def test_the_stage_jobs_give_the_records_of_one_run(whole, tmp_path):
    _, records = whole
    runs = str(tmp_path / "runs")
    record = str(tmp_path / "s1.json")
    for stage in method_sample.METHOD2_STAGES:
        method_sample.run_stage(CASE, 1, runs, stage, record)
    parts = {r["stage"]: r for r in json.load(open(record))}
    for r in records:
        p = parts[r["stage"]]
        assert p["parts"] == 3 and p["error"] is None
        # the same stage ends, the same states: a continuation from the stage's restart
        assert p["equilibrated"] == r["equilibrated"] and p["steps"] == r["steps"]
        assert p["phi"] == pytest.approx(r["phi"], rel=1e-6)
        assert p["z"] == pytest.approx(r["z"], rel=1e-6)
        assert p["peak_rate_area"] == pytest.approx(r["peak_rate_area"], rel=1e-3)
        assert p["aggregation"]["step"] == r["aggregation"]["step"]
        assert p["aggregates_series"][-1] == list(r["aggregates_series"][-1])
        assert p["one_aggregate_time"] == r["one_aggregate_time"] is not None
    # a resumed stage prints its thermo rows every thermo_every steps, as a whole run does
    with open(os.path.join(runs, CASE["case"], "s1", "log.p0.lammps")) as fh:
        tables = lammps_log.thermo_tables(fh.read())
    assert tables and max(len(t["Step"]) for t in tables) > 2


@requires_lammps
@pytest.mark.parametrize("stage_end, restart, columns", [
    ("EQUILIBRIUM AGGREGATE", "state_agg.restart", (1, 2)),
    # P* = 0.01 starts without the P* = 0 cell fix, whose strain rate entered the contacts'
    # damping: the force balance moves (1.9e-3 against 9e-5 here), the moments must not
    ("EQUILIBRIUM P0 ", "state_p0.restart", (2,))])
def test_the_contact_history_survives_the_stage_restart(whole, stage_end, restart, columns):
    """The run after a stage's write_restart starts from the state the stage ended in: its first
    row has the balance of the stage's EQUILIBRIUM line.  Before write_stage_restart.lmp's run 0,
    fix NEIGH_HISTORY wrote (and handed on) every tangential and rolling spring as zero there:
    on series A with RR the force balance jumped from 8e-5 to 0.58 and the moment balance fell
    to exactly 0."""
    folder, _ = whole
    with open(os.path.join(folder, "log.lammps")) as fh:
        text = fh.read()
    end = next(line.split() for line in text.splitlines() if line.startswith(stage_end))
    after = text[text.index(f"{restart}.part {os.path.join(folder, restart)}"):]
    first = lammps_log.thermo_tables(after)[0]
    for k in columns:
        balance = float(end[5 + k])      # c_eq[k] of the EQUILIBRIUM line
        assert balance > 0
        column = ("eq_force", "eq_moment", "eq_stress", "eq_kinetic")[k - 1]  # monitor.lmp's
        assert first[column][0] == pytest.approx(balance, rel=0.05), k


@requires_lammps
@pytest.mark.parametrize("var, value, message", [
    ("resume", "P2", "resume takes AGGREGATE, P0 or P001"),
    ("stop_after", "P001", "stop_after takes AGGREGATE or P0")])
def test_bad_stage_names_are_errors_naming_them(tmp_path, var, value, message):
    run = run_lammps(method_script(2), {var: value}, str(tmp_path), lmp=ENV["LMP"])
    assert run.returncode == 2
    assert f"-var {var} {value}: {message}" in run.log_text


@requires_lammps
def test_a_stage_does_not_continue_from_files_of_another_design(tmp_path):
    """A run folder left by another design (here: the linear stiffness ramp, before the case
    asked for the geometric one) holds the P* = 0 stage's restart and outcome files; the
    P* = 0.01 job of the new design must not continue from them (it did, on 2026-12-24: a
    series-B sample recorded as geometric from a P* = 0 state of the linear ramp)."""
    runs = str(tmp_path / "runs")
    for stage in method_sample.METHOD2_STAGES[:2]:
        method_sample.run_stage(CASE, 1, runs, stage)
    folder = method_sample.sample_folder(runs, CASE["case"], 1)
    p0 = method_sample.outcome_file(folder, "P0")
    assert all(o["variables"]["kappa_agg"] == 1e2 for o in json.load(open(p0)))
    geometric = dict(CASE, ramp_shape="geometric")
    record = str(tmp_path / "s1.json")
    with pytest.raises(method_sample.StaleStage, match=r"stage AGGREGATE was run with other "
                       r"variables: ramp_shape None \(now 'geometric'\)"):
        method_sample.run_stage(geometric, 1, runs, "P001", record)
    assert not os.path.exists(record)
    # an outcome without its variables (written by an older version) is refused too
    outcomes = json.load(open(p0))
    json.dump([{k: v for k, v in o.items() if k != "variables"} for o in outcomes],
              open(p0, "w"))
    with pytest.raises(method_sample.StaleStage, match="without its variables"):
        method_sample.run_stage(CASE, 1, runs, "P001", record)
    # the same design continues
    json.dump(outcomes, open(p0, "w"))
    method_sample.run_stage(CASE, 1, runs, "P001", record)
    records = json.load(open(record))
    assert {r["stage"] for r in records} == {"P0", "P001"}
    assert {r["ramp_shape"] for r in records} == {"linear"}    # the RAMP line of its log
