"""The reproduction driver on its smoke set (N = 100, three samples, seconds): one record per
sample and stage with the issue's keys, the equilibrium flag backed by the written state's own
force balance, and a second call that finds everything done (resumable, nothing re-run)."""
import json
import os
import subprocess

import pytest

from lammps_runner import ENV, ROOT, requires_lammps

DRIVER = os.path.join(ROOT, "examples", "reproduction", "driver.py")
KEYS = ["case", "method", "series", "phi_I", "cohesive", "mu", "rolling", "kappa", "pstar", "N",
        "seed", "phi", "z", "z_plus", "z_minus", "z_zero", "x_k", "h", "k", "dF", "xi", "Rw",
        "wall_s", "steps", "equilibrated"]


def drive(tmp_path, *args):
    env = dict(ENV, CD_REPRO_RESULTS=str(tmp_path / "results.json"),
               CD_REPRO_RUNS=str(tmp_path / "out"))
    proc = subprocess.run(["/usr/bin/python3", DRIVER, *args], env=env, capture_output=True,
                          text=True, timeout=600)
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]
    return proc.stdout


@pytest.fixture(scope="module")
def smoke(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("driver")
    first = drive(tmp, "run", "smoke", "--jobs", "2")
    return tmp, first, json.load(open(tmp / "results.json"))


@requires_lammps
def test_smoke_set_writes_one_record_per_sample_and_stage(smoke):
    _, first, records = smoke
    assert "3 samples to run, 0 already" in first
    assert sorted((r["case"], r["stage"]) for r in records) == sorted([
        ("m1_coh_phi0.13_mu0.15_norr_N100", "METHOD1"),
        ("m1_coh_phi0.13_mu0.15_rr_N100", "METHOD1"),
        ("m2B_phi0.26_mu0.5_norr_N100", "P0"), ("m2B_phi0.26_mu0.5_norr_N100", "P001")])
    for r in records:
        assert set(KEYS) <= set(r), set(KEYS) - set(r)
        assert r["error"] is None, r["error"]
        assert r["steps"] > 0 and 0 < r["phi"] < 1


@requires_lammps
def test_equilibrated_means_the_criterion_and_the_written_force_balance(smoke):
    """A record is equilibrated exactly when its stage met the four criteria (undamped), its
    written state balances within 1e-4 F1 by its own pair forces, and (method 2) it is one
    aggregate; a record that is not is still there, flagged."""
    for r in smoke[2]:
        met = all(c < t for c, t in zip(r["criteria"], (1e-4, 1e-4, 1e-4, 5e-8)))
        balanced = r["max_pair_force_balance"] < 1e-4
        one = r["method"] == 1 or r["aggregates_exact"] == 1
        assert r["equilibrated"] == (met and balanced and one), r
        # the criterion's max force and the pair-force sum are the same number
        assert r["max_pair_force_balance"] == pytest.approx(r["criteria"][0], rel=1e-2, abs=1e-9)


@requires_lammps
def test_second_call_resumes_with_nothing_to_run(smoke):
    tmp, _, records = smoke
    again = drive(tmp, "run", "smoke", "--jobs", "2")
    assert "0 samples to run, 3 already" in again
    assert json.load(open(tmp / "results.json")) == records


@requires_lammps
def test_reanalyse_measures_the_written_states_again_without_running_lammps(smoke):
    """Records lacking a measurement (as after a post-processor change) get it back from the
    written states; nothing else changes and no LAMMPS run is started."""
    tmp, _, records = smoke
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
