"""A pressure path of a sample (examples/consolidation/in.consolidation) run from Python: the
-var variables of a method_sample case (its law, step caps and settling, as case_variables
gives them for the sample itself), the run, its table and the states of its stages.

>>> from cohesive_disk import method_sample, pressure_path
>>> c = method_sample.case("m1", 1, 0.36, 0.5, 0.0, n=100, kappa=1e4)
>>> result = pressure_path.run_path(c, "runs/m1/s1/state_last.restart", "path1",
...                                 [0.01, 1, 0.01])
>>> result.table["phi"], result.states[-1]

Stage k's state is <folder>/path_k (.atoms/.contacts/.json), its restart file
<folder>/path_k.restart; the table <folder>/path.table (state_change.read_table).

A path cut short (a machine stopped, a session ended) goes on from its last finished stage:

>>> k = pressure_path.resume_stage("path1", [0.01, 1, 0.01])     # 1: nothing done yet
>>> result = pressure_path.run_path(c, "runs/m1/s1/state_last.restart", "path1",
...                                 [0.01, 1, 0.01], first_stage=k)

with first_stage > 1 the run starts from <folder>/path_<k-1>.restart (the `restart` argument
is then not used), its log is <folder>/log_from_<k>.lammps, and the result holds every stage,
the earlier ones read back from the folder.  A path goes on only from stages run with its own
variables (the law, the caps, the path, the coupling: <folder>/path_variables.json, written
by the run from stage 1); a folder of another design, or of a version that did not write the
file, is refused with StalePath, never continued silently.
"""
import glob
import json
import os
import re
from dataclasses import dataclass, field

from .lammps_run import LammpsRun, run_lammps
from .method_sample import case_variables
from .record_store import StoreError, write_json_atomic
from .scene import examples_folder
from .state_change import read_table

PREFIX = "path"
VARIABLES_FILE = "path_variables.json"    # the variables the folder's stages were run with
# case_variables' keys that in.consolidation takes (the others are the assembling method's:
# its data file, in.method2's ramp of kappa, its aggregation caps, the cell fix's extras)
PATH_KEYS = ("kappa", "mu", "mur", "cohesion", "max_steps", "thermo_every", "settle_damping",
             "settle_steps", "settle_check_steps", "settle_cycles", "dt_divisor", "eq_tolerance")


def consolidation_script(examples=None):
    """The path of examples/consolidation/in.consolidation (examples: the examples folder,
    default $COHESIVE_DISK_ROOT/examples)."""
    return os.path.join(examples_folder(examples), "consolidation", "in.consolidation")


def path_variables(c, restart, path, out=PREFIX, couple="aniso", ramp_time=None, erate=None,
                   max_steps=None):
    """The -var variables of in.consolidation for case `c` (cohesive_disk.method_sample.case)
    from the restart file `restart` along `path` (the P* values): the case's law, step cap per
    stage and settling as case_variables gives them; ramp_time (T0) and erate (the cap on
    |Adot/A|) default to in.consolidation's (10 and 0.05); max_steps, the step cap of each
    stage when it differs from the sample's (the case's max_steps), is given, like it, at the
    examples' dt (tau/50) and counted at the case's dt."""
    if max_steps is not None:
        if not isinstance(max_steps, int) or isinstance(max_steps, bool) or max_steps < 1:
            raise ValueError(f"max_steps {max_steps!r}: a path's step cap per stage is a "
                             "positive integer")
        c = dict(c, max_steps=max_steps)
    var = {k: v for k, v in case_variables(c, "", out, 0.0).items() if k in PATH_KEYS}
    var.update(restart=os.path.abspath(restart), out=out, couple=couple,
               path=" ".join(f"{p:g}" for p in path))
    if ramp_time is not None:
        var["ramp_time"] = ramp_time
    if erate is not None:
        var["erate"] = erate
    return var


@dataclass
class PathResult:
    """A finished path: its LammpsRun (stages PATH1, PATH2, ...), its table (None if the run
    wrote none) and the prefixes of the states it wrote, in order."""
    run: LammpsRun
    table: dict = None
    states: list = field(default_factory=list)


def finished_stages(folder, path):
    """How many stages of `path` the run folder `folder` holds finished, in order from the first:
    stage k is finished when the table has its line, with P* = path[k-1] as the table prints
    it (%.6g), and its state and restart file exist."""
    table_file = os.path.join(folder, f"{PREFIX}.table")
    if not os.path.exists(table_file):
        return 0
    table = read_table(table_file)
    n = 0
    for k, p in enumerate(table["pstar"][:len(path)]):
        prefix = os.path.join(folder, f"{PREFIX}_{k + 1}")
        done = all(os.path.exists(prefix + ext) for ext in (".atoms", ".contacts", ".restart"))
        if not done or float(f"{path[k]:.6g}") != float(p):
            break
        n = k + 1
    return n


def resume_stage(folder, path):
    """The stage a run of `path` in `folder` starts from: 1 + finished_stages() (len(path) + 1
    when every stage is done)."""
    return finished_stages(folder, path) + 1


class StalePath(StoreError):
    """A path would go on from stages of its run folder that were run with other variables
    (another design, another step cap), or by a version that did not record them."""


def _design(var):
    """The variables that make a path's design: all but its start (restart, first_stage)."""
    return {k: v for k, v in var.items() if k not in ("restart", "first_stage")}


def record_variables(folder, c, path, **options):
    """Write <folder>/path_variables.json: the stages in `folder` were run with case `c`
    along `path` with `options` (path_variables').  run_path writes it when it starts from
    stage 1; call it to declare the design of stages run otherwise (copied into a scratch
    folder to be run again under another cap, or run by a version that did not write it)."""
    os.makedirs(folder, exist_ok=True)
    write_json_atomic(os.path.join(folder, VARIABLES_FILE),
                      _design(path_variables(c, "", path, **options)))


def check_variables(folder, var):
    """Refuse (StalePath) to go on in `folder` unless its stages were run with `var`."""
    file = os.path.join(folder, VARIABLES_FILE)
    if not os.path.exists(file):
        raise StalePath(f"{folder}: its stages were run without {VARIABLES_FILE} (an older "
                        "version, or by hand): they may be of another design; remove the "
                        "folder to run the path again, or declare their variables with "
                        "pressure_path.record_variables")
    with open(file) as fh:
        earlier = json.load(fh)
    now = _design(var)
    if earlier != now:
        diff = sorted(k for k in set(earlier) | set(now) if earlier.get(k) != now.get(k))
        named = ", ".join(f"{k} {earlier.get(k)!r} (now {now.get(k)!r})" for k in diff)
        raise StalePath(f"{folder}: its stages were run with other variables: {named}; remove "
                        "the folder to run the path again")


def _keep_table_lines(folder, n):
    """Cut the table to its header and first n stage lines (a line of a stage whose restart
    file was not written is run again)."""
    table_file = os.path.join(folder, f"{PREFIX}.table")
    with open(table_file) as fh:
        lines = [line for line in fh.read().splitlines() if line.strip()]
    with open(table_file, "w") as fh:
        fh.write("\n".join(lines[:n + 1]) + "\n")


def _stage_logs(folder, current):
    """The logs of the earlier runs of a path in `folder` (log.lammps, log_from_<k>.lammps), in
    the order they ran, without `current`."""
    def first(name):
        m = re.match(r"log_from_(\d+)\.lammps$", os.path.basename(name))
        return int(m[1]) if m else 1
    logs = [f for f in glob.glob(os.path.join(folder, "log*.lammps"))
            if os.path.basename(f) != current and (os.path.basename(f) == "log.lammps"
                                                    or first(f) > 1)]
    return sorted(logs, key=first)


def run_path(c, restart, folder, path, nprocs=1, first_stage=1, **options):
    """Run in.consolidation for case `c` from `restart` along `path` in `folder`
    (path_variables' options: couple, ramp_time, erate, max_steps) and return its PathResult.  With
    first_stage K > 1 (resume_stage), from stage K-1's restart file in `folder`: stages
    K, K+1, ... are run, and the result's stages and cell rates of the earlier stages come from
    the folder's earlier logs (first_stage = len(path) + 1: nothing is run, every stage is read
    back).  An empty restart file (a failed sample's, method_sample.last_restart) is a
    ValueError naming it, before anything runs."""
    log_file = "log.lammps"
    if first_stage > 1:
        restart = os.path.join(folder, f"{PREFIX}_{first_stage - 1}.restart")
    elif os.path.isfile(restart) and os.path.getsize(restart) == 0:
        # LAMMPS would say "Invalid LAMMPS restart file" only
        raise ValueError(f"restart {restart}: the file is empty, there is no state to start "
                         "from (method_sample leaves an empty last restart file beside the "
                         "record of a sample that failed: the record says why)")
    var = path_variables(c, restart, path, **options)
    if first_stage > 1:
        check_variables(folder, var)
        _keep_table_lines(folder, first_stage - 1)
        log_file = f"log_from_{first_stage}.lammps"
    else:
        os.makedirs(folder, exist_ok=True)
        write_json_atomic(os.path.join(folder, VARIABLES_FILE), _design(var))
    if first_stage > len(path):
        # every stage finished: nothing to run, the result read back from the folder
        run = LammpsRun.from_log(0, "")
    else:
        if first_stage > 1:
            var["first_stage"] = first_stage
        run = run_lammps(consolidation_script(), var, folder, nprocs=nprocs, log_file=log_file)
    if first_stage > 1:
        stages, rates = {}, {}
        for name in _stage_logs(folder, log_file):
            with open(name) as fh:
                earlier = LammpsRun.from_log(0, fh.read())
            stages.update(earlier.stages)
            rates.update(earlier.cell_rates)
        run.stages = {**{k: v for k, v in stages.items() if _stage_number(k) < first_stage},
                      **run.stages}
        run.cell_rates = {**{k: v for k, v in rates.items()
                             if _stage_number(k) < first_stage}, **run.cell_rates}
    table_file = os.path.join(folder, f"{PREFIX}.table")
    table = read_table(table_file) if os.path.exists(table_file) else None
    n = len(table["pstar"]) if table else 0
    return PathResult(run, table, [os.path.join(folder, f"{PREFIX}_{k + 1}") for k in range(n)])


def _stage_number(name):
    """k of a stage name PATHk (0 for any other name)."""
    m = re.match(r"PATH(\d+)$", name)
    return int(m[1]) if m else 0
