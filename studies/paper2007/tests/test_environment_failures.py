"""The machine's failures are no outcome of a sample (issue 33.4): a full file system under the
records or under the run folders, a run killed by a signal, a missing program.  The sample
script stops with one line naming the cause and exit status 1, records nothing, leaves no
temporary file; the next run of the workflow runs the sample again and stores one record
file (a retry replaces, never appends)."""
import json
import os
import stat
import subprocess
import sys

import pytest

from workflow_runs import STUDY, needs_build, snakemake

CASE = "m1_coh_phi0.13_mu0.15_norr_N100"   # a smoke-set method-1 sample, ~2 s


def sample_command(tmp_path):
    return [sys.executable, str(STUDY / "scripts" / "sample.py"), "method1", "--case", CASE,
            "--seed", "1", "--runs", str(tmp_path / "runs"),
            "--record", str(tmp_path / "records" / CASE / "s1.json")]


def run_sample(tmp_path, env=None, preload=None):
    """The sample script as the workflow runs it; `preload`: Python run first (a stand-in
    for the machine's failure)."""
    env = dict(env or os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(STUDY), str(STUDY / "scripts"),
                                         env.get("PYTHONPATH", "")])
    cmd = sample_command(tmp_path)
    if preload:
        cmd = [sys.executable, "-c", preload + "\nimport runpy, sys\nsys.argv = "
               + repr(cmd[1:]) + "\nrunpy.run_path(sys.argv[0], run_name='__main__')"]
    return subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=300)


def stand_in_lmp(tmp_path, body):
    """An executable standing in for LAMMPS: writes log.lammps as `body` says."""
    path = tmp_path / "lmp-standin"
    path.write_text("#!/bin/sh\n" + body)
    path.chmod(path.stat().st_mode | stat.S_IEXEC)
    return str(path)


def assert_nothing_recorded(tmp_path, proc, message):
    assert proc.returncode == 1, proc.stdout + proc.stderr
    assert proc.stderr.strip().splitlines() == [message], proc.stderr
    records = tmp_path / "records"
    assert not records.exists() or not any(p.is_file() for p in records.rglob("*"))


def test_full_records_file_system_is_one_line_no_temporary_no_record(tmp_path):
    needs_build()
    full = ("import errno, os\n"
            "def no_space(fd): raise OSError(errno.ENOSPC, 'No space left on device')\n"
            "os.fsync = no_space")
    proc = run_sample(tmp_path, preload=full)
    record = tmp_path / "records" / CASE / "s1.json"
    assert_nothing_recorded(tmp_path, proc,
                            f"sample.py: writing {record}: No space left on device")
    assert "Traceback" not in proc.stderr


def test_full_runs_folder_is_no_outcome_and_the_retry_stores_one_record(tmp_path):
    """LAMMPS refusing to write a dump on a full disk: not recorded as the sample's outcome;
    the plain re-run of the workflow runs the sample and stores exactly one record file."""
    needs_build()
    lmp = stand_in_lmp(tmp_path, 'echo "ERROR: Error writing dump atoms: No space left on '
                                 'device (../dump.cpp:123)" > log.lammps\nexit 1\n')
    proc = run_sample(tmp_path, env=dict(os.environ, LMP=lmp))
    assert_nothing_recorded(tmp_path, proc, "sample.py: lmp-standin: ERROR: Error writing dump "
                            "atoms: No space left on device (../dump.cpp:123)")
    # the workflow: the failed job leaves no record, the next run makes it, once
    target = tmp_path / "records" / CASE / "s1.json"
    failed = snakemake(tmp_path, "--cores", "1", str(target), config=["sets=smoke"],
                       env=dict(os.environ, LMP=lmp), check=False)
    assert failed.returncode != 0 and not target.exists()
    snakemake(tmp_path, "--cores", "1", str(target), config=["sets=smoke"])
    snakemake(tmp_path, "--cores", "1", "--forcerun", "sample", str(target),
              config=["sets=smoke"])
    assert [p.name for p in target.parent.iterdir()] == ["s1.json"]
    records = json.loads(target.read_text())
    assert len(records) == 1 and records[0]["equilibrated"] and records[0]["error"] is None


@pytest.mark.parametrize("signum, name", [(9, "SIGKILL"), (15, "SIGTERM")])
def test_a_run_killed_by_a_signal_is_no_outcome(tmp_path, signum, name):
    needs_build()
    lmp = stand_in_lmp(tmp_path, f"echo 'LAMMPS (stand-in)' > log.lammps\nkill -{signum} $$\n")
    proc = run_sample(tmp_path, env=dict(os.environ, LMP=lmp))
    assert_nothing_recorded(tmp_path, proc,
                            f"sample.py: lmp-standin was killed by {name} (exit -{signum})")


def test_a_missing_lammps_is_no_outcome(tmp_path):
    needs_build()
    proc = run_sample(tmp_path, env=dict(os.environ, LMP=str(tmp_path / "no-lmp")))
    assert_nothing_recorded(tmp_path, proc, f"sample.py: running {tmp_path / 'no-lmp'}: "
                                            "No such file or directory")


def test_a_missing_post_processor_is_no_outcome(tmp_path):
    """LAMMPS runs, cd-forces is not on PATH: nothing recorded (not an analysis error)."""
    needs_build()
    path = [p for p in os.environ["PATH"].split(os.pathsep)
            if not os.path.exists(os.path.join(p, "cd-forces"))]
    proc = run_sample(tmp_path, env=dict(os.environ, PATH=os.pathsep.join(path)))
    assert_nothing_recorded(tmp_path, proc,
                            "sample.py: running cd-forces: No such file or directory")
