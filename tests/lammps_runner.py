"""Run LAMMPS input scripts with the cohesive-disk plugin, for the integration tests.

The environment comes from build/env.sh (LMP, COHESIVE_DISK_PLUGIN); tests are skipped when
the plugin has not been built.
"""
import os
import subprocess

import numpy as np
import pytest

from cohesive_disk import log, read_frames
from cohesive_disk.lammps_input import HEAD_2D  # noqa: F401 (the tests' script head)

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BUILD = os.environ.get("COHESIVE_DISK_BUILD", os.path.join(ROOT, "build"))


def _env_from_build():
    """Read build/env.sh's exports when the tests run without it sourced."""
    env = dict(os.environ)
    env_sh = os.path.join(BUILD, "env.sh")
    if "LMP" not in env and os.path.exists(env_sh):
        out = subprocess.run(["bash", "-c", f"source {env_sh} && env -0"], capture_output=True,
                             check=True).stdout.decode()
        env.update(dict(kv.split("=", 1) for kv in out.split("\0") if "=" in kv))
    if os.geteuid() == 0:
        env["OMPI_ALLOW_RUN_AS_ROOT"] = "1"
        env["OMPI_ALLOW_RUN_AS_ROOT_CONFIRM"] = "1"
    env.setdefault("OMPI_MCA_rmaps_base_oversubscribe", "1")
    return env


ENV = _env_from_build()
LMP = ENV.get("LMP")
PLUGIN = ENV.get("COHESIVE_DISK_PLUGIN", os.path.join(BUILD, "cohesivediskplugin.so"))

requires_lammps = pytest.mark.skipif(
    not (LMP and os.path.exists(LMP) and os.path.exists(PLUGIN)),
    reason="LAMMPS or the plugin is not built (run tools/setup.sh --build-only)")


class Run:
    def __init__(self, proc, cwd):
        self.returncode = proc.returncode
        self.output = proc.stdout + proc.stderr
        self.cwd = cwd

    def path(self, name):
        return os.path.join(self.cwd, name)

    def printed(self, key):
        """Float values of lines `key v1 v2 ...` written with LAMMPS `print`."""
        rows = []
        for line in self.output.splitlines():
            if line.startswith(key + " "):
                rows.append([float(v) for v in line.split()[1:]])
        return np.array(rows)

    def error(self):
        return log.error_line(self.output)

    def thermo(self):
        """The thermo table of the last run, as a dict of numpy columns."""
        tables = log.thermo_tables(self.output)
        return tables[-1] if tables else {}


def run_lammps(script, cwd, nprocs=1, variables=None, check=True, timeout=600, plugin=None):
    """Run `script` (text; `${plugin}` is the plugin path) in folder `cwd`."""
    cwd = str(cwd)
    os.makedirs(cwd, exist_ok=True)
    with open(os.path.join(cwd, "in.test"), "w") as fh:
        fh.write(script)
    cmd = [LMP, "-in", "in.test", "-log", "log.lammps", "-var", "plugin", plugin or PLUGIN]
    for k, v in (variables or {}).items():
        cmd += ["-var", k, str(v)]
    if nprocs > 1:
        cmd = ["mpirun", "-np", str(nprocs), "--oversubscribe"] + cmd
    env = dict(ENV)
    env.pop("LAMMPS_PLUGIN_PATH", None)  # tests load the plugin explicitly
    proc = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, env=env, timeout=timeout)
    run = Run(proc, cwd)
    if check and proc.returncode != 0:
        raise AssertionError(f"LAMMPS failed ({proc.returncode}): {run.error()}\n"
                             + run.output[-3000:])
    return run


def read_dump(path):
    """All timesteps of a LAMMPS text dump (custom or local): list of (step, box, dict), box the
    (3, 2) bounds as dumped (cohesive_disk.read_frames reads it)."""
    return [(f.timestep, f.bounds, f.columns) for f in read_frames(path)]
