"""The study's design is issue 31's protocol: P* from 0.01 to at least 100 at 3 steps per
decade or more, unloading from P* = 1 and from the maximum back to 0.01, one reloading, in the
rigid limit K_N/P >= 1e3 throughout; the seeds the issue asks."""
import math

import cases


def test_the_path_loads_unloads_reloads_and_reaches_100_at_three_steps_per_decade():
    path = cases.protocol_path()
    assert path[0] == path[-1] == 0.01 and max(path) == 100.0
    ratios = [abs(math.log10(b / a)) for a, b in zip(path, path[1:])]
    assert max(ratios) <= 1 / 3 + 1e-2
    top = path.index(1.0)
    assert path[2 * top] == 0.01 and path[3 * top] == 1.0      # unloaded from 1, reloaded
    assert path[path.index(100.0):] == sorted(path[path.index(100.0):], reverse=True)


def test_every_campaign_case_is_in_the_rigid_limit_with_the_seeds_asked():
    seeds = {}
    for (name, seed), c in cases.samples().items():
        pressure = max(c["path"]) if c["path"] else 1e-5 * c["kappa"]     # the reference's
        assert c["kappa"] / pressure >= 1e3
        seeds.setdefault((c["series"], c["rolling"] > 0, c["N"]), set()).add(seed)
    assert {k: len(v) for k, v in seeds.items()} == {
        # with RR, 9 samples: seed 8's aggregation did not end in one aggregate (cases.py)
        ("A", False, 1400): 8, ("A", True, 1400): 9, ("A", False, 5600): 2,
        ("B", False, 1400): 4, ("B", True, 1400): 4, ("M1", False, 1400): 4,
        ("M1", True, 1400): 4, ("M1c", False, 1400): 4, ("M1c", True, 1400): 4}


def test_the_iso_variants_start_from_the_aniso_samples_along_the_same_path():
    design = cases.samples(["iso_aniso"])
    iso = {k: c for k, c in design.items() if c.get("couple") == "iso"}
    assert sorted(iso) == [("A_norr_N1400_iso", s) for s in (1, 2, 3, 4)]
    for (name, seed), c in iso.items():
        base = design[(c["sample_of"], seed)]
        assert base.get("couple") is None and base["path"] == c["path"]
        assert {k: v for k, v in c.items() if k not in ("case", "couple", "sample_of")} == \
            {k: v for k, v in base.items() if k != "case"}
    assert not any(c.get("couple") for c in cases.samples().values())     # not in the campaign


def test_the_cohesionless_reference_is_method_1_without_cohesion_and_without_a_path():
    refs = [c for c in cases.samples(["cohesionless"]).values()]
    assert refs and all(c["method"] == 1 and not c["cohesive"] and c["path"] == []
                        and c["phi_I"] == 0.36 and c["mu"] == cases.MU for c in refs)


def test_the_method_2_rr_and_n5600_paths_are_capped_lower_than_their_samples_and_b_ramps_geometrically():
    from cohesive_disk.method_sample import case_variables
    from cohesive_disk.pressure_path import path_variables
    capped = set()
    for (name, seed), c in cases.samples().items():
        if c["method"] == 2 and (c["rolling"] > 0 or c["N"] > 1400):
            capped.add(name)
            assert c["path_max_steps"] == cases.PATH_MAX_STEPS < c["max_steps"] == 4700000
            # the path job's variables carry the lower cap, the sample's the case's
            var = path_variables(c, "r", c["path"], max_steps=c["path_max_steps"])
            assert var["max_steps"] == cases.PATH_MAX_STEPS
            assert case_variables(c, "d", "o", 0.0)["max_steps"] == 4700000
        else:
            assert "path_max_steps" not in c, name
        if c["series"] == "B":
            assert case_variables(c, "d", "o", 0.0)["ramp_shape"] == "geometric"
        elif c["method"] == 2:
            assert "ramp_shape" not in case_variables(c, "d", "o", 0.0)
    assert capped == {"A_rr_N1400", "B_rr_N1400", "A_norr_N5600"}
