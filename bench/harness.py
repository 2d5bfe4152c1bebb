"""What the benchmarks share: the environment of build/env.sh, the cache folder bench/out, one
way of running LAMMPS (on 1 or more ranks, under a wrapper such as valgrind, with environment
changes), and the machine probes built with -D COHESIVE_DISK_BENCH_PROBES=ON.

The scripts beside this file import it (`import harness`: Python puts a script's own folder
first on its path); the package they measure is cohesive_disk and the LAMMPS styles.
"""
import os
import subprocess
import sys

from cohesive_disk.log import error_line

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "out")  # cached packings and the runs' folders (git-ignored)
PROBES_OPTION = "-D COHESIVE_DISK_BENCH_PROBES=ON"


def environment():
    """(LMP, COHESIVE_DISK_PLUGIN) of build/env.sh; exits with what to do when unset."""
    lmp, plugin = os.environ.get("LMP"), os.environ.get("COHESIVE_DISK_PLUGIN")
    if not (lmp and plugin):
        sys.exit("source build/env.sh first (LMP, COHESIVE_DISK_PLUGIN)")
    return lmp, plugin


def out_folder(*parts):
    """A folder under bench/out, made if missing."""
    path = os.path.join(OUT, *parts)
    os.makedirs(path, exist_ok=True)
    return path


def lammps(args, cwd, nprocs=1, env=None, wrapper=(), mpirun_options=(), label="LAMMPS"):
    """Run `$LMP -log log.lammps -screen none ARGS` in `cwd` (made if missing) on `nprocs`
    ranks (mpirun --oversubscribe with `mpirun_options` above 1), under `wrapper`, with the
    environment changed by `env` ({name: value}, None removes the name; LAMMPS_PLUGIN_PATH is
    always removed: the scripts load their plugin by path).  Returns (log text, the finished
    process); exits with the run's ERROR line when LAMMPS fails."""
    lmp, _ = environment()
    os.makedirs(cwd, exist_ok=True)
    cmd = list(wrapper) + [lmp, "-log", "log.lammps", "-screen", "none"] + list(args)
    if nprocs > 1:
        cmd = ["mpirun", "-np", str(nprocs), "--oversubscribe"] + list(mpirun_options) + cmd
    run_env = dict(os.environ)
    run_env.pop("LAMMPS_PLUGIN_PATH", None)
    for key, value in (env or {}).items():
        if value is None:
            run_env.pop(key, None)
        else:
            run_env[key] = str(value)
    proc = subprocess.run(cmd, cwd=cwd, env=run_env, capture_output=True, text=True)
    log_path = os.path.join(cwd, "log.lammps")
    log = open(log_path).read() if os.path.exists(log_path) else ""
    if proc.returncode != 0:
        sys.exit(f"{label}: {' '.join(cmd)} failed in {cwd}: "
                 f"{error_line(log) or proc.stderr.strip()[-500:]}")
    return log, proc


def probe(name, folder="bin"):
    """The path of a machine probe built beside the plugin (build/bin/NAME or build/lib/NAME),
    or None when it is not built (they are built with -D COHESIVE_DISK_BENCH_PROBES=ON)."""
    _, plugin = environment()
    path = os.path.join(os.path.dirname(plugin), folder, name)
    return path if os.path.exists(path) else None
