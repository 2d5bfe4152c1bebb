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
"""
import os
from dataclasses import dataclass, field

from .lammps_run import LammpsRun, run_lammps
from .method_sample import case_variables
from .scene import examples_folder
from .state_change import read_table

PREFIX = "path"
# case_variables' keys that in.consolidation takes (the others are the assembling method's:
# its data file, in.method2's ramp of kappa, its aggregation caps, the cell fix's extras)
PATH_KEYS = ("kappa", "mu", "mur", "cohesion", "max_steps", "thermo_every", "settle_damping",
             "settle_steps", "settle_check_steps", "settle_cycles", "dt_divisor", "eq_tolerance")


def consolidation_script(examples=None):
    """The path of examples/consolidation/in.consolidation (examples: the examples folder,
    default $COHESIVE_DISK_ROOT/examples)."""
    return os.path.join(examples_folder(examples), "consolidation", "in.consolidation")


def path_variables(c, restart, path, out=PREFIX, couple="aniso", ramp_time=None, erate=None):
    """The -var variables of in.consolidation for case `c` (cohesive_disk.method_sample.case)
    from the restart file `restart` along `path` (the P* values): the case's law, step cap per
    stage and settling as case_variables gives them; ramp_time (T0) and erate (the cap on
    |Adot/A|) default to in.consolidation's (10 and 0.05)."""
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


def run_path(c, restart, folder, path, nprocs=1, **options):
    """Run in.consolidation for case `c` from `restart` along `path` in `folder`
    (path_variables' options: couple, ramp_time, erate) and return its PathResult."""
    var = path_variables(c, restart, path, **options)
    run = run_lammps(consolidation_script(), var, folder, nprocs=nprocs)
    table_file = os.path.join(folder, f"{PREFIX}.table")
    table = read_table(table_file) if os.path.exists(table_file) else None
    n = len(table["pstar"]) if table else 0
    return PathResult(run, table, [os.path.join(folder, f"{PREFIX}_{k + 1}") for k in range(n)])
