"""A state's description (write_state.lmp's PREFIX.json beside PREFIX.atoms): the programs and
the Python reader take its coefficients as defaults, explicit options win, a bad one is an
error naming the file."""

import json

import pytest

from analysis_builders import cluster_state, elastic_contacts, save, triangle
from analysis_programs import run, run_json
from cohesive_disk import DumpError, read_state

COEFFICIENTS = dict(kn=1e4, kt=5e3, zeta=0.8, mu=0.5, f0=2.0, d0=1e-3, kr=0.0, mur=0.0)


def described(tmp_path, coefficients=COEFFICIENTS, name="s"):
    state = cluster_state(triangle(), f0=coefficients["f0"])
    if coefficients["kn"] > 0:
        elastic_contacts(state, coefficients["kn"])
    prefix = save(tmp_path, name, state)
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


def state_args(prefix):
    return ["--atoms", f"{prefix}.atoms", "--contacts", f"{prefix}.contacts"]


@pytest.mark.parametrize("program", ["cd-rigidity", "cd-elastic"])
@pytest.mark.parametrize("coefficients,model,why", [
    (dict(COEFFICIENTS, kr=1.0, mur=0.005), "rolling", "kr, mur > 0"),
    (dict(COEFFICIENTS, mu=0.0), "frictionless", "mu = 0"),
    (dict(COEFFICIENTS, mu=0.0, kr=1.0, mur=0.005), "frictionless", "mu = 0"),
    (COEFFICIENTS, "friction", "mu > 0, no rolling resistance"),
])
def test_default_model_follows_the_description(tmp_path, program, coefficients, model, why):
    prefix = described(tmp_path, coefficients)
    proc = run(program, *state_args(prefix), "--json", tmp_path / "out.json", "--no-modes"
               if program == "cd-elastic" else "--fixed-cell")
    out = json.loads((tmp_path / "out.json").read_text())
    assert out["model"] == model and out["parameter_sources"]["model"] == "description"
    assert f"model {model} (description: {why})" in proc.stderr
    # an explicit --model wins
    out = run_json(program, prefix, "--model", "friction")
    assert out["model"] == "friction" and out["parameter_sources"]["model"] == "option"


@pytest.mark.parametrize("program", ["cd-rigidity", "cd-elastic", "cd-forces"])
def test_values_taken_by_default_are_named_on_one_line_and_in_the_json(tmp_path, program):
    prefix = save(tmp_path, "plain", cluster_state(triangle()))
    proc = run(program, *state_args(prefix), "--json", tmp_path / "out.json")
    out = json.loads((tmp_path / "out.json").read_text())
    line = f"{program}: values not given as options (no description): "
    assert proc.stderr.count("\n") == 1 and proc.stderr.startswith(line), proc.stderr
    if program == "cd-forces":
        assert proc.stderr == line + "f0 1 (default), a 1 (default: largest diameter)\n"
        assert out["parameter_sources"] == {"f0": "default", "a": "default"}
        return
    assert proc.stderr == line + (
        "model friction (default), kn 100000 (default), kt 100000 (default: kn), kr 10 "
        "(default: 1e-4 kn a^2), f0 1 (default), d0 0.001 (default), a 1 (default: largest "
        "diameter)\n")
    assert out["parameter_sources"] == {name: "default" for name in
                                        ("model", "kn", "kt", "kr", "f0", "d0", "a")}
    # with a description: its values are named as such, the options given are not named
    prefix = described(tmp_path)
    proc = run(program, *state_args(prefix), "--json", tmp_path / "out.json", "--kn", "3e4")
    out = json.loads((tmp_path / "out.json").read_text())
    assert f"(description {prefix}.json): model friction (description: " in proc.stderr
    assert ", kn " not in proc.stderr and "kt 5000 (description)" in proc.stderr
    assert out["parameter_sources"]["kn"] == "option"
    assert out["parameter_sources"]["kt"] == "description"
    # every value given: nothing to say
    proc = run(program, *state_args(prefix), "--json", tmp_path / "out.json", "--model",
               "friction", "--kn", "1", "--kt", "1", "--kr", "1", "--f0", "1", "--d0", "1",
               "--a", "1")
    assert proc.stderr == ""


def test_kt_zero_is_accepted_by_the_frictionless_model(tmp_path):
    # the pair style accepts kt 0 for a frictionless scene: so do the analyses of its states
    prefix = described(tmp_path, dict(COEFFICIENTS, mu=0.0, kt=0.0))
    out = run_json("cd-elastic", prefix, "--no-modes")
    assert out["model"] == "frictionless" and out["parameters"]["kt"] == 0.0
    reference = run_json("cd-elastic", prefix, "--no-modes", "--kt", "1e4")
    assert out["moduli"]["bulk"] == reference["moduli"]["bulk"]
    assert run_json("cd-rigidity", prefix, "--kt", "0")["positive_definite"] == \
        run_json("cd-rigidity", prefix, "--kt", "1e4")["positive_definite"]
    proc = run("cd-elastic", *state_args(prefix), "--kt", "0", "--model", "friction", check=False)
    assert proc.returncode == 2 and "option --kt must be > 0, got 0" in proc.stderr


def swapped_ne_nv(prefix):
    """The contacts file with its Ne and Nv columns' names exchanged (a relabelled header the
    identity N = Ne + Nv - F0 cannot tell, being symmetric in them)."""
    path = f"{prefix}.contacts"
    text = open(path).read().replace("N Ne Nv", "N Nv Ne")
    with open(path, "w") as f:
        f.write(text)


def test_a_described_kn_catches_exchanged_ne_and_nv_columns(tmp_path):
    prefix = described(tmp_path)
    assert read_state(prefix).pairs["Ne"] == pytest.approx(-1e4 * read_state(prefix).pairs["h"])
    swapped_ne_nv(prefix)
    with pytest.raises(DumpError, match=r"columns Ne, h contradict Ne = -K_N h in a contact: "
                                        r"Ne = 0, h = -9.99999997\d*e-07, K_N = 10000 "
                                        r"\(from .*s\.json\)"):
        read_state(prefix)
    proc = run("cd-forces", "--atoms", f"{prefix}.atoms", "--contacts", f"{prefix}.contacts",
               check=False)
    assert proc.returncode == 2
    assert ("columns Ne, h contradict Ne = -K_N h in a contact: Ne = 0, h = -9.99999997"
            in proc.stderr)
    assert "K_N = 10000 (from " in proc.stderr


def test_without_a_description_exchanged_ne_and_nv_are_not_detected(tmp_path):
    """What the check cannot do: rows do not imply K_N (hand-made states give touching disks
    any Ne), so an undescribed state is read as it is."""
    prefix = described(tmp_path)
    swapped_ne_nv(prefix)
    import os
    os.remove(f"{prefix}.json")
    assert read_state(prefix).pairs["Nv"] == pytest.approx(0.01, rel=1e-6)
