"""A state's description (write_state.lmp's PREFIX.json beside PREFIX.atoms): the programs and
the Python reader take its coefficients as defaults, explicit options win, a bad one is an
error naming the file."""

import json

import pytest

from analysis_builders import cluster_state, save, triangle
from analysis_programs import run, run_json
from cohesive_disk import DumpError, read_state

COEFFICIENTS = dict(kn=1e4, kt=5e3, zeta=0.8, mu=0.5, f0=2.0, d0=1e-3, kr=0.0, mur=0.0)


def described(tmp_path, coefficients=COEFFICIENTS, name="s"):
    prefix = save(tmp_path, name, cluster_state(triangle(), f0=coefficients["f0"]))
    with open(f"{prefix}.json", "w") as f:
        json.dump({"format": "cohesive-disk state 1", "units": "lj", "a": 1,
                   "coefficients": coefficients, "pressure": 0.0, "pstar": 0.0}, f)
    return prefix


def test_rigidity_takes_the_described_coefficients_and_options_win(tmp_path):
    prefix = described(tmp_path)
    p = run_json("cd-rigidity", prefix)["parameters"]
    # kr = 0 (no rolling resistance): the default 1e-4 kn a^2 with a = 1 (unit disks)
    assert (p["kn"], p["kt"], p["f0"], p["d0"]) == (1e4, 5e3, 2.0, 1e-3)
    assert p["kr"] == pytest.approx(1e-4 * 1e4 * p["a"] ** 2)
    p = run_json("cd-rigidity", prefix, "--kn", "3e4", "--f0", "0.5")["parameters"]
    assert (p["kn"], p["kt"], p["f0"]) == (3e4, 5e3, 0.5)


def test_without_a_description_the_defaults_are_the_documented_ones(tmp_path):
    prefix = save(tmp_path, "plain", cluster_state(triangle()))
    p = run_json("cd-rigidity", prefix)["parameters"]
    assert (p["kn"], p["kt"], p["f0"], p["d0"]) == (1e5, 1e5, 1.0, 1e-3)
    assert run_json("cd-forces", prefix)["F0"] == 1.0


def test_forces_take_the_described_f0(tmp_path):
    prefix = described(tmp_path)
    assert run_json("cd-forces", prefix)["F0"] == 2.0
    assert run_json("cd-forces", prefix, "--f0", "1")["F0"] == 1.0


def test_a_bad_description_is_an_error_naming_the_file_and_the_option(tmp_path):
    prefix = described(tmp_path, dict(COEFFICIENTS, kn=-1.0))
    proc = run("cd-rigidity", "--atoms", f"{prefix}.atoms", "--contacts", f"{prefix}.contacts",
               check=False)
    assert proc.returncode == 2
    assert f"{prefix}.json: kn must be > 0, got -1 (give --kn)" in proc.stderr
    with open(f"{prefix}.json", "w") as f:
        f.write("{not json")
    proc = run("cd-forces", "--atoms", f"{prefix}.atoms", "--contacts", f"{prefix}.contacts",
               check=False)
    assert proc.returncode == 2 and f"{prefix}.json: not a JSON state description" in proc.stderr


def test_python_reader_reads_the_description_and_explicit_coefficients_win(tmp_path):
    prefix = described(tmp_path)
    assert read_state(prefix).coefficients == COEFFICIENTS
    assert read_state(prefix, coefficients={"kn": 1.0}).coefficients == dict(COEFFICIENTS, kn=1.0)
    plain = save(tmp_path, "plain", cluster_state(triangle()))
    assert read_state(plain).description is None and read_state(plain).coefficients == {}
    with open(f"{prefix}.json", "w") as f:
        f.write("[]")
    with pytest.raises(DumpError, match=r"s\.json:1: not a state description"):
        read_state(prefix)
