"""cohesive_disk.log reads the stage's steps and wall seconds (its STAGECOST line, since
December 2026) with its EQUILIBRIUM line, and keeps reading the logs without one."""
from cohesive_disk import log

OLD = """EQUILIBRIUM AGGREGATE 100 0.5 0.27 2.5 0.0385 1e-3 0 1.4e-3 0 1 6 2
EQUILIBRIUM P0 200 1.0 0.28 2.9 6.7e-05 1e-06 2e-06 4.8e-09 1 0
CELLRATE P0 0.01 0.02
"""
NEW = """EQUILIBRIUM AGGREGATE 3000 0.5 0.27 2.5 0.0385 1e-3 0 1.4e-3 1 0 1 0
STAGECOST AGGREGATE 3000 1.250
EQUILIBRIUM P001 7000 1.0 0.28 2.9 6.7e-05 1e-06 2e-06 4.8e-09 1 1
STAGECOST P001 4000 12.500
CELLRATE P001 0.01 0.02
"""


def test_old_equilibrium_lines_have_no_stage_cost():
    lines = log.equilibrium_lines(OLD)
    assert lines["AGGREGATE"]["aggregates"] == 6 and lines["AGGREGATE"]["isolated"] == 2
    assert lines["P0"]["settled"] is False
    for stage in lines.values():
        assert stage["stage_steps"] is None and stage["wall_s"] is None


def test_new_equilibrium_lines_give_the_stage_steps_and_wall_seconds():
    lines = log.equilibrium_lines(NEW)
    agg, p001 = lines["AGGREGATE"], lines["P001"]
    assert (agg["aggregates"], agg["isolated"], agg["stage_steps"], agg["wall_s"]) == (
        1, 0, 3000, 1.25)
    assert (p001["step"], p001["settled"], p001["stage_steps"], p001["wall_s"]) == (
        7000, True, 4000, 12.5)
    assert p001["criteria"] == [6.7e-05, 1e-06, 2e-06, 4.8e-09]
    assert log.cell_rate_lines(NEW) == {"P001": dict(axis=0.01, area=0.02)}


RAMP = "RAMP kappa 100 -> 10000 geometric in 71062 steps (dt 0.00140)\n"


def test_the_ramp_line_gives_the_shape_that_ran():
    assert log.ramp_line(OLD) is None
    assert log.ramp_line(NEW + RAMP) == dict(kappa_from=100.0, kappa_to=10000.0,
                                             shape="geometric", steps=71062)
    # a log of before the shape was printed has no RAMP line that says it
    assert log.ramp_line("RAMP kappa 100 -> 10000 in 71062 steps (dt 0.00140)\n") is None


def test_a_sample_whose_log_ramp_is_not_the_case_s_is_an_error():
    from cohesive_disk import method_sample
    from cohesive_disk.lammps_run import LammpsRun
    b = method_sample.case("B", 2, 0.26, 0.5, 0.0, series="B", kappa=1e4, kappa_agg=1e2,
                           ramp_time=100, ramp_shape="geometric")
    a = method_sample.case("A", 2, 0.36, 0.5, 0.0, kappa=1e4)
    run = LammpsRun.from_log(0, OLD + RAMP)
    assert method_sample.ramp_error(b, run, log.ramp_line(run.log_text)) is None
    linear = RAMP.replace("geometric", "linear")
    assert "RAMP line is linear, the case's stiffness ramp geometric" in method_sample.ramp_error(
        b, run, log.ramp_line(linear))
    assert "no RAMP line" in method_sample.ramp_error(b, run, None)
    # P* = 0 not reached: the run's own error is the record's
    assert method_sample.ramp_error(b, LammpsRun.from_log(0, ""), None) is None
    assert "the case no stiffness ramp" in method_sample.ramp_error(a, run, log.ramp_line(RAMP))
    assert method_sample.ramp_error(a, run, None) is None
