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
