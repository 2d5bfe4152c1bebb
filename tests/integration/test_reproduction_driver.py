"""The reproduction driver on its smoke set (N = 100, three samples, seconds): one record per
sample and stage with the issue's keys, the equilibrium flag backed by the written state's own
force balance, and a second call that finds everything done (resumable, nothing re-run).

A driver stopped by SIGINT (Ctrl-C) or SIGTERM leaves no LAMMPS running and records nothing of
the samples it stopped, so a plain restart runs them; a second driver on the same set skips
the samples the first one is running; a results.json that is not a list of records stops the
driver, with the file's name, before anything is run or written."""
import fcntl
import glob
import json
import os
import re
import signal
import subprocess
import time

import pytest

from lammps_runner import ENV, LMP, ROOT, requires_lammps

PYTHON = "/usr/bin/python3"
DRIVER = os.path.join(ROOT, "examples", "reproduction", "driver.py")
KEYS = ["case", "method", "series", "phi_I", "cohesive", "mu", "rolling", "kappa", "pstar", "N",
        "seed", "phi", "z", "z_plus", "z_minus", "z_zero", "x_k", "h", "k", "dF", "xi", "Rw",
        "wall_s", "steps", "equilibrated"]
SMOKE_SAMPLES = 3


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


def proc_stat(pid):
    """(state, parent pid, process group) of a live process from /proc, None if it is gone."""
    try:
        with open(f"/proc/{pid}/stat") as fh:
            fields = fh.read().rsplit(")", 1)[1].split()
    except (OSError, IndexError):
        return None
    return fields[0], int(fields[1]), int(fields[2])


def lammps_children(pid):
    """The pids of the LAMMPS runs ($LMP) that process `pid` started."""
    out = []
    for entry in filter(str.isdigit, os.listdir("/proc")):
        stat = proc_stat(entry)
        try:
            with open(f"/proc/{entry}/cmdline", "rb") as fh:
                program = fh.read().split(b"\0")[0].decode()
        except OSError:
            continue
        if stat and stat[1] == pid and program == LMP:
            out.append(int(entry))
    return out


def lock_holders(path):
    """The live processes with `path` open (pid, state, command line): who holds a lock."""
    holders = []
    for entry in filter(str.isdigit, os.listdir("/proc")):
        try:
            fds = os.listdir(f"/proc/{entry}/fd")
            if not any(os.readlink(f"/proc/{entry}/fd/{fd}") == path for fd in fds):
                continue
            with open(f"/proc/{entry}/cmdline", "rb") as fh:
                cmdline = fh.read().replace(b"\0", b" ").decode(errors="replace")
        except OSError:
            continue  # gone meanwhile, or not ours to read
        holders.append((int(entry), (proc_stat(entry) or ("gone",))[0], cmdline[:300]))
    return holders


def wait_unlocked(folder, timeout=30.0):
    """Wait until no process holds a sample lock under `folder` (a killed run releases its lock
    when the kernel has torn it down, not when kill() returns); fail naming the holders."""
    deadline = time.time() + timeout
    for path in glob.glob(os.path.join(folder, "**", "lock"), recursive=True):
        while True:
            fd = os.open(path, os.O_RDONLY)
            try:
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
                break
            except BlockingIOError:
                if time.time() > deadline:
                    raise AssertionError(f"{path} still locked {timeout} s after the driver "
                                         f"ended, held by {lock_holders(path)}") from None
                time.sleep(0.05)
            finally:
                os.close(fd)


def wait_gone(pids, timeout=30.0):
    """Wait until none of `pids` is alive (zombies count as gone: their files are closed)."""
    deadline = time.time() + timeout
    while time.time() < deadline:
        if all((proc_stat(pid) or ("Z",))[0] == "Z" for pid in pids):
            return
        time.sleep(0.05)
    raise AssertionError(f"still running {timeout} s after SIGKILL: "
                         f"{[(pid, proc_stat(pid)) for pid in pids]}")


def alive_in_groups(pgids):
    """The processes, zombies aside, still in any of the process groups pgids."""
    stats = {int(e): proc_stat(e) for e in filter(str.isdigit, os.listdir("/proc"))}
    return [pid for pid, s in stats.items() if s and s[0] != "Z" and s[2] in pgids]


def stop_mid_run(tmp_path, signum, while_running=lambda: None):
    """Start the driver on the smoke set, all samples at once; once its LAMMPS runs are up,
    freeze them (SIGSTOP: none can end first), call while_running(), send signum to the driver
    alone, let the runs go on (SIGCONT) and wait for the driver.  Returns its exit code and
    output, the LAMMPS pids and process groups, those of them still running when the driver had
    ended (left, left_in_groups: then killed, and their locks waited for), what while_running
    returned and the records then in the results file (None: no file)."""
    driver = subprocess.Popen([PYTHON, DRIVER, "run", "smoke", "--jobs", str(SMOKE_SAMPLES)],
                              env=files_env(tmp_path), stdout=subprocess.PIPE,
                              stderr=subprocess.STDOUT, text=True)
    lammps = []
    try:
        deadline = time.time() + 120
        while len(lammps) < SMOKE_SAMPLES and driver.poll() is None and time.time() < deadline:
            time.sleep(0.01)
            lammps = lammps_children(driver.pid)
        groups = {stat[2] for stat in map(proc_stat, lammps) if stat}
        for pid in lammps:
            os.kill(pid, signal.SIGSTOP)
        during = while_running()
        driver.send_signal(signum)
        for pid in lammps:
            if proc_stat(pid):
                os.kill(pid, signal.SIGCONT)
        output = driver.communicate(timeout=120)[0]
        # what outlived the driver, seen before the cleanup below kills it
        left = [pid for pid in lammps if (proc_stat(pid) or ("Z",))[0] != "Z"]
        left_in_groups = alive_in_groups(groups)
    finally:
        if driver.poll() is None:
            driver.kill()
            driver.wait()
        for pid in lammps:  # what a driver that does not stop its runs left behind
            if proc_stat(pid):
                os.kill(pid, signal.SIGKILL)
        wait_gone(lammps)
    wait_unlocked(str(tmp_path / "out"))
    results = tmp_path / "results.json"
    records = json.load(open(results)) if results.exists() else None
    return dict(returncode=driver.returncode, output=output, lammps=lammps, groups=groups,
                left=left, left_in_groups=left_in_groups, during=during, records=records)


@pytest.fixture(scope="module")
def smoke(tmp_path_factory):
    """In one folder: a driver stopped by SIGINT, then a plain restart stopped by SIGTERM
    while a second driver is started on the same set, then a plain restart that runs the set
    (named by --results/--runs, with CD_REPRO_* pointing elsewhere), as the later calls find."""
    tmp = tmp_path_factory.mktemp("driver")
    sigint = stop_mid_run(tmp, signal.SIGINT)
    sigterm = stop_mid_run(tmp, signal.SIGTERM,
                           lambda: driver_call(files_env(tmp), "run", "smoke", "--jobs", "3"))
    decoy = tmp / "decoy"
    env = dict(ENV, CD_REPRO_RESULTS=str(decoy / "results.json"),
               CD_REPRO_RUNS=str(decoy / "out"))
    proc = driver_call(env, "run", "smoke", "--jobs", "2", "--results", str(tmp / "results.json"),
                       "--runs", str(tmp / "out"))
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]
    return dict(tmp=tmp, first=proc.stdout, records=json.load(open(tmp / "results.json")),
                stopped={signal.SIGINT: sigint, signal.SIGTERM: sigterm}, decoy=decoy)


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
def test_records_carry_the_peak_strain_rates_of_their_stage(smoke):
    """Every stage under the cell records its peak rates (CELLRATE): method 1 and P* = 0.01
    compact (both axes: -Adot/A = sum eps_dot_a L0_a/L_a exceeds either axis's rate), and
    method 2's P* = 0.01 stage holds -Adot/A under its cap on the area, 0.05."""
    for r in smoke["records"]:
        assert r["peak_rate_axis"] > 0 and r["peak_rate_area"] > 0, r
        if r["stage"] in ("METHOD1", "P001"):
            assert r["peak_rate_area"] > r["peak_rate_axis"], r
        if r["stage"] == "P001":
            assert r["peak_rate_area"] <= 0.05 * (1 + 1e-5), r


@requires_lammps
def test_second_call_resumes_with_nothing_to_run(smoke):
    """The run named its files with --results/--runs, this call with CD_REPRO_*: the same
    files, and the variables the run was given instead were not used."""
    again = drive(smoke["tmp"], "run", "smoke", "--jobs", "2")
    assert "0 samples to run, 3 already" in again
    assert json.load(open(smoke["tmp"] / "results.json")) == smoke["records"]
    assert not smoke["decoy"].exists()


@requires_lammps
def test_status_says_what_is_left_of_a_set(smoke, tmp_path):
    """After the smoke set: every sample equilibrated.  With one method-1 record dropped and
    the method-2 sample's records turned into a capped aggregation: one sample not run, one to
    aggregate on."""
    tmp = smoke["tmp"]
    out = drive(tmp, "status", "smoke", "--results", str(tmp / "results.json"),
                "--runs", str(tmp / "out"))
    assert out.splitlines()[0] == f"smoke: {SMOKE_SAMPLES} of {SMOKE_SAMPLES} samples equilibrated"
    records = [r for r in smoke["records"] if r["case"] != "m1_coh_phi0.13_mu0.15_rr_N100"]
    capped = "STOP: the aggregation stage reached its cap (agg_max_steps 1) with 2 aggregates"
    records = [dict(r, error=capped, equilibrated=False) if r["method"] == 2 else r
               for r in records]
    (tmp_path / "results.json").write_text(json.dumps(records))
    out = drive(tmp_path, "status", "smoke", "--results", str(tmp_path / "results.json"))
    assert "smoke: 1 of 3 samples equilibrated" in out
    assert "not run: 1: m1_coh_phi0.13_mu0.15_rr_N100/s1" in out
    assert ("capped aggregation (--retry-failed aggregates on): 1: m2B_phi0.26_mu0.5_norr_N100/s1"
            in out)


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


@requires_lammps
@pytest.mark.parametrize("signum", [signal.SIGINT, signal.SIGTERM], ids=["SIGINT", "SIGTERM"])
def test_a_stopped_driver_stops_its_lammps_runs_and_records_nothing_of_them(smoke, signum):
    """The signal reaches the LAMMPS runs through the driver (the test signals the driver
    alone): none of them, nor anything in their process groups, outlives the driver, which ends
    as killed by that signal; the samples it stopped have no record (none had ended)."""
    stopped = smoke["stopped"][signum]
    assert len(stopped["lammps"]) == 3, stopped["output"]
    assert stopped["groups"] == set(stopped["lammps"])  # each the leader of its own group
    assert stopped["returncode"] == -signum, stopped["output"]
    assert stopped["left"] == []
    assert stopped["left_in_groups"] == []
    assert len(re.findall(r"^  interrupted \S+: nothing recorded$", stopped["output"],
                          re.M)) == 3, stopped["output"]
    assert f"stopped by {signal.Signals(signum).name}: 3 samples interrupted" in stopped["output"]
    assert stopped["records"] is None


@requires_lammps
def test_a_plain_restart_runs_the_samples_a_stop_interrupted(smoke):
    """After SIGINT the restart (the one later stopped by SIGTERM) has all three samples to
    run, and after SIGTERM the next restart runs and records all three."""
    assert "3 samples to run, 0 already" in smoke["stopped"][signal.SIGTERM]["output"]
    assert "3 samples to run, 0 already" in smoke["first"]
    assert {(r["case"], r["seed"]) for r in smoke["records"] if r["error"] is None} == {
        ("m1_coh_phi0.13_mu0.15_norr_N100", 1), ("m1_coh_phi0.13_mu0.15_rr_N100", 1),
        ("m2B_phi0.26_mu0.5_norr_N100", 1)}


@requires_lammps
def test_a_second_driver_skips_the_samples_the_first_one_is_running(smoke):
    """Started while the first driver's three LAMMPS runs are going, it runs none of them (it
    would have written a second log and state in their folders) and says why."""
    second = smoke["stopped"][signal.SIGTERM]["during"]
    assert second.returncode == 0, second.stderr
    assert second.stdout.count("is locked by another process") == 3, second.stdout
    assert "3 samples skipped" in second.stdout
    assert "finished" not in second.stdout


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
@pytest.mark.parametrize("name, command", [(name, "run") for name in sorted(BAD_RESULTS)]
                         + [("object", "reanalyse")])
def test_a_bad_results_file_stops_the_driver_before_anything_is_run_or_written(
        tmp_path, name, command):
    """Exit status 1 and one line naming the file and what is wrong with it, no traceback; no
    run folder made (no state overwritten) and the file left as it was (reanalyse rewrote an
    object as an empty list)."""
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


@requires_lammps
def test_seeds_picks_the_seeds_to_run(tmp_path):
    """--seeds 2: the smoke set has seed 1 only, so nothing to run and nothing run; a list that
    is not one of positive integers is refused with its value."""
    out = drive(tmp_path, "run", "smoke", "--seeds", "2,3")
    assert "0 samples to run, 0 already" in out
    assert not (tmp_path / "out").exists()
    for bad in ("0", "1,x", ""):
        proc = driver_call(files_env(tmp_path), "run", "smoke", "--seeds", bad)
        assert proc.returncode == 2 and f"'{bad}' is not a comma-separated list of seeds" in (
            proc.stderr), proc.stderr


def test_status_and_checkpoint_take_every_set_by_default_and_refuse_unknown_ones(tmp_path):
    """No set named: every set (argparse's choices= would refuse the empty list), and with no
    unfinished sample checkpoint says that it has nothing to do; an unknown name is refused with
    its name."""
    out = drive(tmp_path, "status")
    assert "smoke: 0 of 3 samples equilibrated" in out and "seriesA_k1e5:" in out
    out = drive(tmp_path, "checkpoint", "--to", str(tmp_path / "ck"))
    assert "nothing to checkpoint" in out and "any case set" in out
    assert os.listdir(tmp_path / "ck") == []
    out = drive(tmp_path, "checkpoint", "smoke", "--to", str(tmp_path / "ck"))
    assert "for the sets smoke: nothing to checkpoint" in out
    for cmd in ("status", "checkpoint"):
        proc = driver_call(files_env(tmp_path), cmd, "nosuch")
        assert proc.returncode == 2 and "'nosuch' is not a case set" in proc.stderr, proc.stderr
