"""Running a LAMMPS input with -var variables in a folder, and what its log says: the
EQUILIBRIUM and CELLRATE lines of each stage (cohesive_disk.log), the ERROR or STOP line,
the loop times.

The machine's failures are raised as cohesive_disk.environment exceptions, never returned as
the run's outcome: a program that is missing (ProgramMissing), a run killed by a signal
(KilledBySignal), a full disk (DiskFull: ENOSPC met by Python, or "No space left on device"
in LAMMPS's error), another input/output error (IOFailure).  A LAMMPS ERROR of the input or
of the physics (a bad value, lost atoms) is an outcome: LammpsRun.error.

>>> run = run_lammps("examples/method1/in.method1", {"data": "istate.data", "out": "state"},
...                  folder="run1")
>>> run.stages["METHOD1"]["eq"], run.loop_seconds
"""
import os
import signal
import subprocess
from dataclasses import dataclass, field

from . import log
from .environment import NO_SPACE, DiskFull, KilledBySignal, ProgramMissing, from_os_error


def lammps_executable(lmp=None):
    """`lmp`, else $LMP (build/env.sh sets it), else ProgramMissing."""
    lmp = lmp or os.environ.get("LMP")
    if not lmp:
        raise ProgramMissing("LAMMPS: no executable given and $LMP is not set "
                             "(source build/env.sh)")
    return lmp


def lammps_command(script, variables, lmp=None, nprocs=1, log_file="log.lammps"):
    """The command line running `script` with `variables` ({name: value}, each a -var) on
    `nprocs` ranks (mpirun -np above 1), its log in `log_file`, no screen output."""
    cmd = [lammps_executable(lmp), "-in", str(script), "-log", log_file, "-screen", "none"]
    for name, value in variables.items():
        cmd += ["-var", name, str(value)]
    return (["mpirun", "-np", str(nprocs)] + cmd) if nprocs > 1 else cmd


@dataclass
class LammpsRun:
    """A finished LAMMPS run: exit code, its log text, stdout and stderr, and read from the
    log: stages {stage: EQUILIBRIUM line} (log.equilibrium_lines), cell_rates {stage:
    CELLRATE line}, error (the first ERROR line, else a STOP line; None) and loop_seconds (the
    sum of its runs' loop times)."""
    returncode: int
    log_text: str
    stdout: str = ""
    stderr: str = ""
    stages: dict = field(default_factory=dict)
    cell_rates: dict = field(default_factory=dict)
    error: str = None
    loop_seconds: float = 0.0

    @classmethod
    def from_log(cls, returncode, log_text, stdout="", stderr=""):
        """The run read from its log text (and its output, for an error LAMMPS printed
        there only)."""
        error = log.error_line(log_text) or log.error_line(stdout + stderr)
        if returncode != 0 and error is None:
            error = f"LAMMPS exit {returncode}: {(stderr or stdout).strip()[-200:]}"
        return cls(returncode, log_text, stdout, stderr, log.equilibrium_lines(log_text),
                   log.cell_rate_lines(log_text), error,
                   sum(run["loop"] for run in log.timer_breakdowns(log_text)))


def raise_environment_failure(command, returncode, text):
    """Raise the environment failure a finished command shows, if any: killed by a signal
    (negative exit code, or 128 + signal from mpirun or a shell), or a full disk named in its
    output or log `text`."""
    name = os.path.basename(command[0])
    signum = -returncode if returncode < 0 else (returncode - 128 if 128 < returncode < 160
                                                  else None)
    if signum:
        try:
            sig = signal.Signals(signum).name
        except ValueError:
            sig = f"signal {signum}"
        raise KilledBySignal(f"{name} was killed by {sig} (exit {returncode})", signum)
    if NO_SPACE in text:
        line = next(ln for ln in text.splitlines() if NO_SPACE in ln)
        raise DiskFull(f"{name}: {line.strip()}")


def run_command(command, folder=None):
    """Run `command` in `folder` to its end: (exit code, stdout, stderr).  ProgramMissing when
    it cannot be started, the other environment failures as raise_environment_failure says."""
    try:
        proc = subprocess.run(command, cwd=folder, capture_output=True, text=True,
                              errors="replace")
    except OSError as e:
        raise from_os_error(e, f"running {command[0]}") from None
    raise_environment_failure(command, proc.returncode, proc.stdout + proc.stderr)
    return proc.returncode, proc.stdout, proc.stderr


def run_lammps(script, variables, folder, lmp=None, nprocs=1, log_file="log.lammps"):
    """Run the LAMMPS input `script` with -var `variables` in `folder` (made if missing) and
    return its LammpsRun.  Environment failures are raised (see the module)."""
    try:
        os.makedirs(folder, exist_ok=True)
    except OSError as e:
        raise from_os_error(e, f"making {folder}") from None
    command = lammps_command(os.path.abspath(script), variables, lmp, nprocs, log_file)
    returncode, stdout, stderr = run_command(command, folder)
    path = os.path.join(folder, log_file)
    try:
        with open(path, errors="replace") as fh:
            text = fh.read()
    except FileNotFoundError:
        text = ""
    except OSError as e:
        raise from_os_error(e, f"reading {path}") from None
    raise_environment_failure(command, returncode, text)
    return LammpsRun.from_log(returncode, text, stdout, stderr)
