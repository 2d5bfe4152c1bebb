"""The reproduction driver on its smoke set (N = 100, three samples, seconds): one record per
sample and stage with the issue's keys, the equilibrium flag backed by the written state's own
force balance, and a second call that finds everything done (resumable, nothing re-run).

A results.json that is not a list of records stops the driver, with the file's name, before
anything is run or written."""
import json
import os
import subprocess

import pytest

from lammps_runner import ENV, ROOT, requires_lammps

PYTHON = "/usr/bin/python3"
DRIVER = os.path.join(ROOT, "examples", "reproduction", "driver.py")
KEYS = ["case", "method", "series", "phi_I", "cohesive", "mu", "rolling", "kappa", "pstar", "N",
        "seed", "phi", "z", "z_plus", "z_minus", "z_zero", "x_k", "h", "k", "dF", "xi", "Rw",
        "wall_s", "steps", "equilibrated"]


def files_env(tmp_path):
    """The environment naming the test's records and run folders (CD_REPRO_*)."""
    return dict(ENV, CD_REPRO_RESULTS=str(tmp_path / "results.json"),
                CD_REPRO_RUNS=str(tmp_path / "out"))


def driver_call(env, *args):
    return subprocess.run([PYTHON, DRIVER, *args], env=env, capture_output=True, text=True,
                          timeout=600)


def drive(tmp_path, *args):
    proc = driver_call(files_env(tmp_path), *args)
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]
    return proc.stdout


@pytest.fixture(scope="module")
def smoke(tmp_path_factory):
    """The smoke set run in one folder, named by --results/--runs (CD_REPRO_* pointing
    elsewhere), as the later calls find it."""
    tmp = tmp_path_factory.mktemp("driver")
    decoy = tmp / "decoy"
    env = dict(ENV, CD_REPRO_RESULTS=str(decoy / "results.json"),
               CD_REPRO_RUNS=str(decoy / "out"))
    proc = driver_call(env, "run", "smoke", "--jobs", "2", "--results", str(tmp / "results.json"),
                       "--runs", str(tmp / "out"))
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]
    return dict(tmp=tmp, first=proc.stdout, records=json.load(open(tmp / "results.json")),
                decoy=decoy)


@requires_lammps
def test_smoke_set_writes_one_record_per_sample_and_stage(smoke):
    assert "3 samples to run, 0 already" in smoke["first"]
    assert sorted((r["case"], r["stage"]) for r in smoke["records"]) == sorted([
        ("m1_coh_phi0.13_mu0.15_norr_N100", "METHOD1"),
        ("m1_coh_phi0.13_mu0.15_rr_N100", "METHOD1"),
        ("m2B_phi0.26_mu0.5_norr_N100", "P0"), ("m2B_phi0.26_mu0.5_norr_N100", "P001")])
    for r in smoke["records"]:
        assert set(KEYS) <= set(r), set(KEYS) - set(r)
        assert r["error"] is None, r["error"]
        assert r["steps"] > 0 and 0 < r["phi"] < 1


@requires_lammps
def test_equilibrated_means_the_criterion_and_the_written_force_balance(smoke):
    """A record is equilibrated exactly when its stage met the four criteria (undamped), its
    written state balances within 1e-4 F1 by its own pair forces, and (method 2) it is one
    aggregate; a record that is not is still there, flagged."""
    for r in smoke["records"]:
        met = all(c < t for c, t in zip(r["criteria"], (1e-4, 1e-4, 1e-4, 5e-8)))
        balanced = r["max_pair_force_balance"] < 1e-4
        one = r["method"] == 1 or r["aggregates_exact"] == 1
        assert r["equilibrated"] == (met and balanced and one), r
        # the criterion's max force and the pair-force sum are the same number
        assert r["max_pair_force_balance"] == pytest.approx(r["criteria"][0], rel=1e-2, abs=1e-9)


@requires_lammps
def test_second_call_resumes_with_nothing_to_run(smoke):
    """The run named its files with --results/--runs, this call with CD_REPRO_*: the same
    files, and the variables the run was given instead were not used."""
    again = drive(smoke["tmp"], "run", "smoke", "--jobs", "2")
    assert "0 samples to run, 3 already" in again
    assert json.load(open(smoke["tmp"] / "results.json")) == smoke["records"]
    assert not smoke["decoy"].exists()


@requires_lammps
def test_reanalyse_measures_the_written_states_again_without_running_lammps(smoke):
    """Records lacking a measurement (as after a post-processor change) get it back from the
    written states; nothing else changes and no LAMMPS run is started."""
    tmp, records = smoke["tmp"], smoke["records"]
    stripped = [{k: v for k, v in r.items() if k not in ("xi_resolved", "dF", "h")}
                for r in records]
    with open(tmp / "results.json", "w") as fh:
        json.dump(stripped, fh)
    logs = sorted(tmp.glob("out/*/s*/log.lammps"))
    before = [p.stat().st_mtime for p in logs]
    out = drive(tmp, "reanalyse", "--only-missing")
    assert "4 records measured again, 0 without their state" in out
    assert json.load(open(tmp / "results.json")) == records
    assert [p.stat().st_mtime for p in logs] == before


BAD_RESULTS = {
    "object": ("{}", "holds an object, not a JSON list of records"),
    "empty": ("", "is empty"),
    "null": ("null", "holds null"),
    "truncated": ('[{"case": "m1_coh_phi0.13_mu0.15_norr_N100", "se', "is not valid JSON"),
    "not_a_record": ("[1]", "record 0 is a number, not an object"),
    "keys_missing": ('[{"case": "m1_coh_phi0.13_mu0.15_norr_N100", "seed": 1}]',
                     "record 0 lacks the record keys method, series"),
}


@requires_lammps
@pytest.mark.parametrize("command", ["run", "reanalyse"])
@pytest.mark.parametrize("name", sorted(BAD_RESULTS))
def test_a_bad_results_file_stops_the_driver_before_anything_is_run_or_written(
        tmp_path, name, command):
    """Exit status 1 and one line naming the file and what is wrong with it, no traceback; no
    run folder made (no state overwritten) and the file left as it was."""
    content, message = BAD_RESULTS[name]
    results = tmp_path / "results.json"
    results.write_text(content)
    args = ["run", "smoke", "--jobs", "1"] if command == "run" else ["reanalyse"]
    proc = driver_call(files_env(tmp_path), *args)
    assert proc.returncode == 1, proc.stdout + proc.stderr
    assert f"{results} {message}" in proc.stderr or f"{results}: {message}" in proc.stderr, \
        proc.stderr
    assert "Traceback" not in proc.stderr, proc.stderr
    assert not (tmp_path / "out").exists()
    assert results.read_text() == content


def test_help_names_the_files_options_and_their_variables():
    main_help = driver_call(ENV, "--help").stdout
    assert "CD_REPRO_RESULTS" in main_help and "CD_REPRO_RUNS" in main_help
    for command in ("run", "reanalyse", "report"):
        text = driver_call(ENV, command, "--help").stdout
        for word in ("--results FILE", "$CD_REPRO_RESULTS", "--runs DIR", "$CD_REPRO_RUNS"):
            assert word in text, (command, word, text)
