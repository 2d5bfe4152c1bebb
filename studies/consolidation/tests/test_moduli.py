"""The moduli job (scripts/moduli.py) on the smoke path's stage states: one record per stage,
the moduli with the prestress term in the model of the state's description, p(N) in units of
<N> (its mean is 1, computed here from the dumped pair forces), h/N from the path record, the
run folder only read; path.py records the same stage_elastic (one definition)."""
import json
import shutil

import numpy as np

from cohesive_disk import read_state

from moduli import indeterminacy, stage_elastic

SMOKE = "smoke_M1_N60"


def test_every_stage_has_its_moduli_with_prestress_in_the_described_model(smoke):
    records = json.loads((smoke / "moduli" / SMOKE / "s1.json").read_text())
    paths = json.loads((smoke / "paths" / SMOKE / "s1.json").read_text())
    assert [r["stage"] for r in records] == [1, 2, 3]
    for m, p in zip(records, paths):
        assert m.get("analysis_errors") is None and m["solved"]
        assert m["prestress"] is True and m["elastic_model"] == "friction"
        assert m["elastic_model_source"] == "description"
        assert abs(m["bulk"] - (m["C11"] + m["C22"] + 2 * m["C12"]) / 4) < 1e-9 * m["bulk"]
        assert 0 < m["bulk"] < m["bulk_affine"]
        assert m["h_over_N"] == p["h"] / 60 and m["k"] == p["k"]
        # one definition: the path job recorded the same measurement of the same state
        assert p["elastic"] == {k: v for k, v in m.items() if k in p["elastic"]}
        assert p["h_over_N"] == m["h_over_N"]
    # the smoke sample's compaction at P* = 1 stiffens it
    assert records[1]["bulk"] > 1.5 * records[0]["bulk"]


def test_p_of_N_is_in_units_of_the_mean_normal_force(smoke):
    prefix = smoke / "runs" / SMOKE / "s1" / "path" / "path_2"
    m = stage_elastic(str(prefix))
    normal = read_state(prefix).pairs["N"]
    x, pdf = np.array(m["pN"]["N_over_mean"]), np.array(m["pN"]["pdf"])
    width = x[1] - x[0]
    assert abs((pdf * width).sum() - 1) < 1e-6
    assert abs((x * pdf * width).sum() - 1) < width / 2
    assert abs(m["N_mean"] - np.mean(normal)) < 1e-6 * abs(np.mean(normal))


def test_a_rolling_state_is_measured_in_the_rolling_model_and_the_folder_is_only_read(
        smoke, tmp_path):
    source = smoke / "runs" / SMOKE / "s1" / "path" / "path_2"
    for ext in (".atoms", ".contacts", ".json"):
        shutil.copy(f"{source}{ext}", tmp_path / f"rr{ext}")
    description = json.loads((tmp_path / "rr.json").read_text())
    description["coefficients"].update(kr=10.0, mur=5e-3)
    (tmp_path / "rr.json").write_text(json.dumps(description))
    before = sorted(p.name for p in tmp_path.iterdir())
    m = stage_elastic(str(tmp_path / "rr"))
    assert m["elastic_model"] == "rolling" and m["elastic_model_source"] == "description"
    assert sorted(p.name for p in tmp_path.iterdir()) == before


def test_a_refused_state_is_recorded_not_raised(tmp_path):
    (tmp_path / "bad.atoms").write_text("not a dump\n")
    (tmp_path / "bad.contacts").write_text("not a dump\n")
    m = stage_elastic(str(tmp_path / "bad"))
    assert m["bulk"] is None and m["pN"] is None and len(m["analysis_errors"]) == 2


def test_indeterminacy_is_h_per_disk():
    assert indeterminacy({"h": 30, "N": 60}) == 0.5
    assert indeterminacy({"h": None, "N": 60}) is None
