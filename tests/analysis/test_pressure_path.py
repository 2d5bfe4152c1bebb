"""cohesive_disk.pressure_path: in.consolidation's variables for a method_sample case."""
from cohesive_disk import method_sample, pressure_path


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
