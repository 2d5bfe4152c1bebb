"""cohesive_disk.pressure_path: in.consolidation's variables for a method_sample case."""
import os

import pytest

from cohesive_disk import method_sample, pressure_path, record_store


def test_path_variables_carry_the_case_law_caps_and_settling_not_the_assembling_method():
    c = method_sample.case("A", 2, 0.36, 0.5, 0.005, kappa=1e5, kappa_agg=1e2, ramp_time=100,
                           max_steps=4700000, dt_divisor=100, tolerance=1e-5)
    var = pressure_path.path_variables(c, "runs/A/s1/state_last.restart",
                                       [0.01, 0.0215, 0.1], couple="iso")
    same = method_sample.case_variables(c, "", "path", 0.0)
    for key in ("kappa", "mu", "mur", "cohesion", "max_steps", "settle_steps", "dt_divisor",
                "eq_tolerance"):
        assert var[key] == same[key], key
    # in.method2's kappa ramp (ramp_time) and aggregation knobs are not the path's
    for key in ("data", "kappa_agg", "ramp_time", "stop_unaggregated", "erate"):
        assert key not in var, key
    assert var["path"] == "0.01 0.0215 0.1" and var["couple"] == "iso"
    assert var["restart"].endswith("runs/A/s1/state_last.restart") and var["out"] == "path"
    assert pressure_path.path_variables(c, "r", [1], ramp_time=2, erate=0.1)["ramp_time"] == 2


HEADER = "# pstar phi e z sxy_over_p lx_over_ly steps wall_s eq settled\n"


def stage_folder(tmp_path, pressures, files=(".atoms", ".contacts", ".restart")):
    """A run folder whose table has a line per pressure, and stage k's files `files`."""
    lines = [f"{p:.6g} 0.5 1 3 0 1 100 1.0 1 0\n" for p in pressures]
    (tmp_path / "path.table").write_text(HEADER + "".join(lines))
    for k in range(1, len(pressures) + 1):
        for ext in files:
            (tmp_path / f"path_{k}{ext}").write_text("")
    return tmp_path


def test_a_path_resumes_after_its_last_stage_with_a_table_line_a_state_and_a_restart(tmp_path):
    path = [0.01, 0.0215, 0.0464, 0.1]
    folder = stage_folder(tmp_path, path[:3])
    assert pressure_path.finished_stages(folder, path) == 3
    assert pressure_path.resume_stage(folder, path) == 4
    (folder / "path_3.restart").unlink()          # cut between its table line and its restart
    assert pressure_path.resume_stage(folder, path) == 3
    assert pressure_path.resume_stage(tmp_path / "nothing", path) == 1


def test_a_table_of_another_path_is_not_resumed(tmp_path):
    folder = stage_folder(tmp_path, [0.01, 0.03])
    assert pressure_path.resume_stage(folder, [0.01, 0.0215, 0.1]) == 2    # stage 2 differs
    assert pressure_path.resume_stage(folder, [0.02, 0.03]) == 1


def test_every_stage_finished_is_one_past_the_path(tmp_path):
    folder = stage_folder(tmp_path, [0.01, 1.0])
    assert pressure_path.resume_stage(folder, [0.01, 1.0]) == 3


def test_a_path_step_cap_replaces_the_samples_and_is_counted_at_the_case_dt():
    # the case's max_steps caps its sample's stages; a path may cap its own stages lower
    # (studies/consolidation: the RR paths), given at dt = tau/50 like the case's
    c = method_sample.case("A", 2, 0.36, 0.5, 0.005, kappa=1e5, max_steps=4700000)
    assert pressure_path.path_variables(c, "r", [1])["max_steps"] == 4700000
    assert pressure_path.path_variables(c, "r", [1], max_steps=1200000)["max_steps"] == 1200000
    fine = dict(c, dt_divisor=100)
    assert (pressure_path.path_variables(fine, "r", [1], max_steps=1200000)["max_steps"]
            == method_sample.case_variables(dict(fine, max_steps=1200000), "", "p", 0.0)
            ["max_steps"] == 2400000)
    for bad in (0, -5, 1.5e6, "1e6", True):
        try:
            pressure_path.path_variables(c, "r", [1], max_steps=bad)
        except ValueError as e:
            assert "max_steps" in str(e)
        else:
            raise AssertionError(f"max_steps {bad!r} accepted")


def test_a_path_goes_on_only_from_stages_run_with_its_variables(tmp_path):
    """pressure_path.StalePath: a run folder of another design (here another step cap), or
    one without path_variables.json (an older version), is refused before anything runs."""
    c = method_sample.case("A", 2, 0.36, 0.5, 0.0, kappa=1e5, max_steps=4700000)
    path = [0.01, 0.0215, 0.0464]
    folder = stage_folder(tmp_path, path[:2])
    with pytest.raises(pressure_path.StalePath, match="without path_variables.json"):
        pressure_path.run_path(c, "r", str(folder), path, first_stage=3)
    pressure_path.record_variables(str(folder), c, path)
    var = pressure_path.path_variables(c, str(folder / "path_2.restart"), path)
    pressure_path.check_variables(str(folder), var)                    # the same design
    with pytest.raises(pressure_path.StalePath,
                       match=r"max_steps 4700000 \(now 1200000\); remove the folder"):
        pressure_path.run_path(c, "r", str(folder), path, first_stage=3, max_steps=1200000)
    with pytest.raises(pressure_path.StalePath, match=r"path '0.01 0.0215 0.0464' \(now"):
        pressure_path.run_path(c, "r", str(folder), path[:2] + [0.1], first_stage=3)
    assert not (folder / "log_from_3.lammps").exists()
    assert issubclass(pressure_path.StalePath, record_store.StoreError)    # one line, main_guard


def test_a_failed_samples_empty_restart_is_refused_naming_it_before_anything_runs(tmp_path):
    c = method_sample.case("A", 2, 0.36, 0.5, 0.0, kappa=1e5)
    restart = tmp_path / method_sample.LAST_RESTART
    method_sample.last_restart(str(tmp_path), "P001", True)      # a sample that failed
    folder = tmp_path / "path"
    with pytest.raises(ValueError, match=f"restart {restart}: the file is empty"):
        pressure_path.run_path(c, str(restart), str(folder), [0.01, 0.1])
    assert not os.path.exists(folder)
