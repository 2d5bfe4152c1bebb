"""A sample of the examples' assembling methods (examples/method1/in.method1, and
examples/method2/in.method2 one stage per job, chained by its stage restart files): the case
format, the I-state, the LAMMPS run, and the sample's records, one per equilibrium stage,
measured on the written states (cohesive_disk.measure).  A study's workflow includes the
Snakemake rules RULES (method_sample.smk) and calls main() from its own script with its own
case lookup:

    sample.py method1 --case CASE --seed S --runs DIR --record FILE [--nprocs P]
    sample.py stage AGGREGATE|P0 --case CASE --seed S --runs DIR [--nprocs P]
    sample.py stage P001 --case CASE --seed S --runs DIR --record FILE [--nprocs P]
    (either last one with --keep-restart: the sample's last restart file, in.method1's
    state.restart or in.method2's state_p001.restart, is kept as <run folder>/LAST_RESTART,
    the start of a later path; without it, it is removed once the record is written, as the
    stages' restart files of the chain are)

A failure of the machine (a program missing, a run killed, a full disk) is no outcome of the
sample: it is raised (cohesive_disk.environment), main() stops with one line and exit status
1, and nothing is recorded.  A failure of the simulation (a LAMMPS ERROR, a stage at its cap)
is an outcome: it is recorded.

Units are the paper's (a = F0 = 1, D0 = 1e-3 a).
"""
import argparse
import json
import math
import os
import time

import numpy as np

from . import aggregation_rate, istate, log
from .aggregates import aggregate_sizes
from .dump import read_state
from .lammps_run import LammpsRun, run_lammps
from .measure import measure_state, rigidity_model
from .record_store import StoreError, main_guard, write_json_atomic
from .scene import default_cell_mass, method_script, step_scale, steps_at_divisor

VSTAR = math.sqrt(1e-3)  # V* = sqrt(F0 D0), F0 = 1, D0 = 1e-3 a
PAPER_V0 = 9.48          # V0/V*: the paper's (its series A)
# numerical settling of a stage that is not equilibrated at its step cap (settle.lmp): cycles
# of a damping of translations and rotations, each followed by an undamped check, at kappa =
# 1e4 and dt = tau/50 (scaled to last as long at another kappa and dt); not the paper's
# model; every record says whether it was used ("settled")
SETTLE = {"settle_damping": 1.0, "settle_steps": 100000, "settle_check_steps": 20000,
          "settle_cycles": 4}
# the settling protocol of the records (version 1, fix viscous ending on the damped dynamics,
# flagged states whose contact forces were not balanced: those records were discarded)
SETTLE_PROTOCOL = 2
# the criterion's force tolerance, checked again on the written state from its pair forces
FORCE_TOLERANCE = 1e-4
STATE_SUFFIX = {"METHOD1": "", "AGGREGATE": "_agg", "P0": "_p0", "P001": "_p001"}
# an aggregation stopped at its cap with several aggregates (in.method2 -var stop_unaggregated 1)
CAPPED_AGGREGATION = "STOP: the aggregation stage reached its cap"
AGGREGATE_COMPUTE = "compute aggregate all cohesive/aggregates"    # in.method2's count
METHOD2_STAGES = ("AGGREGATE", "P0", "P001")
# what a stage job continues from (in.method2's -var resume) and where it stops (-var stop_after)
RESUME = {"AGGREGATE": None, "P0": "P0", "P001": "P001"}
STOP_AFTER = {"AGGREGATE": "AGGREGATE", "P0": "P0", "P001": None}
# the restart file of a sample's last stage (METHOD1 or P001) kept with --keep-restart
LAST_RESTART = "state_last.restart"
# series B's stiffness ramps (in.method2's -var ramp_shape)
RAMP_SHAPES = ("linear", "geometric")
# the Snakemake rules running a study's samples as jobs (a Snakefile's `include:`)
RULES = os.path.join(os.path.dirname(os.path.abspath(__file__)), "method_sample.smk")


def case(name, method, phi_I, mu, rolling, cohesive=True, series=None, kappa=1e4, kappa_agg=None,
         v0=PAPER_V0, n=1400, seeds=(1, 2), max_steps=200000, ramp_time=100.0, undamped=False,
         erate=None, dt_divisor=None, tolerance=None, mass_scale=None, agg_max_steps=None,
         ramp_shape=None):
    """A case: method 1 or 2 on N = n disks from Phi_I = phi_I, the law (mu, rolling = mu_r / a,
    0 = no rolling resistance, cohesive, kappa; kappa_agg: method 2's aggregation stiffness,
    series B's ramp over ramp_time, linear or, ramp_shape "geometric", at a constant relative
    rate: examples/method2/ramp_stiffness.lmp; None = in.method2's default, linear), V0/V* = v0 (method 2), the seeds, the step cap per stage
    max_steps (at dt = tau/50; agg_max_steps: the aggregation's when it differs).  undamped:
    no settling stage (the paper's dynamics only, up to max_steps).  erate: method 1's cap on
    the areal rate |Adot/A| (fix pr/baro erate ... cap area), method 2's P* = 0.01 stage's;
    None: uncapped (method 1) or in.method2's default.  Numerical knobs, None = the examples'
    default: dt_divisor (dt = tau/dt_divisor, default 50; the step caps and the settling
    scale with it), tolerance (the criterion's, default the paper's 1e-4, the kinetic one as
    its square), mass_scale (the cell mass in units of fix pr/baro's default 0.3 sum(m) a/L)."""
    return dict(case=name, method=method, series=series, phi_I=phi_I, mu=mu, rolling=rolling,
                cohesive=cohesive, kappa=kappa, kappa_agg=kappa_agg or kappa, v0=v0, N=n,
                seeds=list(seeds), max_steps=max_steps, ramp_time=ramp_time, undamped=undamped,
                erate=erate, dt_divisor=dt_divisor, tolerance=tolerance, mass_scale=mass_scale,
                agg_max_steps=agg_max_steps, ramp_shape=ramp_shape)


def samples_of(case_sets, names):
    """{(case name, seed): case} of the named sets `names` of `case_sets` ({name: function
    returning a list of cases}).  A case named in several sets must be defined the same way in
    each (its seeds joined); anything else is a ValueError naming the case or the set."""
    out, defined = {}, {}
    for name in names:
        if name not in case_sets:
            raise ValueError(f"'{name}' is not a case set ({', '.join(case_sets)})")
        for c in case_sets[name]():
            shape = {k: v for k, v in c.items() if k != "seeds"}
            if defined.setdefault(c["case"], shape) != shape:
                raise ValueError(f"case {c['case']} is defined in two ways (set {name})")
            for seed in c["seeds"]:
                out[(c["case"], seed)] = c
    return out


def paper_rolling(mu):
    """The paper's small rolling resistance mu_r / a = 1e-2 mu."""
    return 1e-2 * mu


def sample_folder(runs, case, seed):
    """The run folder of one sample: <runs>/<case>/s<seed>."""
    return os.path.join(runs, case, f"s{seed}")


def write_istate(c, seed, folder):
    """The sample's I-state (positions from the seed; Maxwell velocities for method 2) as
    <folder>/istate.data; returns (path, the default cell mass of fix pr/baro)."""
    pos, diam, side = istate.make_istate(c["N"], c["phi_I"], seed)
    vel = None
    if c["method"] == 2:
        vel = istate.maxwell_velocities(diam, c["v0"] * VSTAR,
                                        np.random.default_rng([seed, 2]))
    os.makedirs(folder, exist_ok=True)
    data = os.path.join(folder, "istate.data")
    istate.write_data(data, pos, diam, side, velocities=vel)
    return data, default_cell_mass(diam, side)


def case_variables(c, data, out, cell_mass, settle=None):
    """The -var variables of case `c`'s run (in.method1 or in.method2): step caps given at the
    examples' dt (tau/50) counted at the case's dt, the settling (`settle`, default SETTLE, at
    kappa = 1e4 and tau/50) lasting as long in time units whatever kappa and dt."""
    scale = step_scale(c["kappa"], c.get("dt_divisor"))
    var = {"data": data, "out": out, "kappa": c["kappa"], "mu": c["mu"], "mur": c["rolling"],
           "cohesion": 1 if c["cohesive"] else 0,
           "max_steps": steps_at_divisor(c["max_steps"], c.get("dt_divisor")),
           "thermo_every": 20000}
    var.update({k: (v if k in ("settle_damping", "settle_cycles") else int(round(v * scale)))
                for k, v in (settle or SETTLE).items()})
    if c.get("undamped"):
        var["settle_damping"] = 0
    if c["method"] == 2:
        # stages after an aggregation that ended at its cap with several aggregates are not
        # method 2: the run ends there (its STOP line is the records' error)
        var.update(kappa_agg=c["kappa_agg"], ramp_time=c["ramp_time"], stop_unaggregated=1)
        if c.get("ramp_shape"):
            if c["ramp_shape"] not in RAMP_SHAPES:
                raise ValueError(f"ramp_shape {c['ramp_shape']!r}: one of {RAMP_SHAPES}")
            var["ramp_shape"] = c["ramp_shape"]
        if c.get("agg_max_steps"):
            var["agg_max_steps"] = steps_at_divisor(c["agg_max_steps"], c.get("dt_divisor"))
    extra = []
    if c.get("erate") and c["method"] == 2:
        var["erate"] = c["erate"]       # the P* = 0.01 stage's cap (on the area)
    elif c.get("erate"):
        extra.append(f"erate {c['erate']:g} cap area")
    if c.get("mass_scale"):
        extra.append(f"mass {c['mass_scale'] * cell_mass:.10g}")
    if extra:
        var["baro_extra"] = " ".join(extra)
    if c.get("dt_divisor"):
        var["dt_divisor"] = c["dt_divisor"]
    if c.get("tolerance"):
        var["eq_tolerance"] = c["tolerance"]
    return var


def written_aggregates(prefix):
    """(the exact number of aggregates, the isolated disks among them) of the state PREFIX,
    None if there is none."""
    if not os.path.exists(prefix + ".contacts"):
        return None
    sizes = aggregate_sizes(read_state(prefix))
    return int(len(sizes)), int((sizes == 1).sum())


def one_aggregate_with_rattlers(r):
    """Whether record `r`'s aggregation ended, with agg_rattlers exclude, as one aggregate and
    isolated disks only."""
    exact, isolated = r.get("aggregates_exact"), r.get("isolated_disks")
    return (r.get("agg_rattlers") == "exclude" and isinstance(exact, int)
            and isinstance(isolated, int) and exact - isolated == 1)


def ended_unaggregated(r):
    """Whether record `r` is of a run whose aggregation ended with several aggregates: capped
    (in.method2 stopped it), or ended by the lower bound of the aggregate count that
    in.method2 used before compute cohesive/aggregates (no error, but the exact count of the
    written state above 1), unless the others were isolated disks left out as rattlers."""
    if str(r.get("error") or "").startswith(CAPPED_AGGREGATION):
        return True
    exact = r.get("aggregates_exact")
    if r.get("error") or not isinstance(exact, int) or exact <= 1:
        return False
    return not one_aggregate_with_rattlers(r)


def measure_record(r, prefix):
    """Add the measurements of the state PREFIX to record `r` (cohesive_disk.measure); the
    force balance summed from the pair forces can only withdraw r["equilibrated"]."""
    m = measure_state(prefix, rigidity_model(r["mu"], r["rolling"]),
                      coefficients={"kn": r["kappa"], "f0": 1 if r["cohesive"] else 0,
                                    "d0": 1e-3},
                      cohesive=r["cohesive"], kappa=r["kappa"])
    r.pop("analysis_errors", None)
    r.update(m)
    r["equilibrated"] = bool(r["equilibrated"] and r["max_pair_force_balance"]
                             < (r.get("tolerance") or FORCE_TOLERANCE))
    errors = m.get("analysis_errors") or []
    if any(e.startswith("forces:") for e in errors):
        r["equilibrated"] = False  # not measured


def ramp_error(c, run, ramp):
    """Why the stiffness ramp in the log `run` of a sample of case `c` is not the case's (a
    method-2 case whose kappa_agg differs from kappa ramps before P* = 0 with its ramp_shape,
    linear by default): a message, or None."""
    designed = c["method"] == 2 and c["kappa_agg"] != c["kappa"]
    if not designed:
        return "the log has a RAMP line, the case no stiffness ramp" if ramp else None
    shape = c.get("ramp_shape") or "linear"
    if ramp is None:
        return (f"the log has no RAMP line, the case a {shape} stiffness ramp"
                if "P0" in run.stages else None)    # not reached: the run's own error says why
    if ramp["shape"] != shape:
        return f"the log's RAMP line is {ramp['shape']}, the case's stiffness ramp {shape}"
    return None


def sample_records(c, seed, folder, run, wall, nprocs, parts):
    """The records of one sample (one per equilibrium stage) from its finished LAMMPS run
    `run` (a LammpsRun of every part's log), measured on the states in `folder`."""
    ramp = log.ramp_line(run.log_text)    # the shape that ran, as the log says it
    base = {k: c.get(k) for k in ("case", "method", "series", "phi_I", "cohesive", "mu",
                                  "rolling", "kappa", "N", "undamped", "erate", "dt_divisor",
                                  "tolerance", "mass_scale")}
    base.update(seed=seed, wall_s=round(wall, 1), v0=c["v0"] if c["method"] == 2 else None,
                kappa_agg=c["kappa_agg"] if c["method"] == 2 else None,
                ramp_shape=ramp["shape"] if ramp else None,
                max_steps_per_stage=c["max_steps"], agg_max_steps=c.get("agg_max_steps"),
                nprocs=nprocs, settle_protocol=SETTLE_PROTOCOL, resumed=None,
                parts=parts, **SETTLE)
    stages_pstar = ([("METHOD1", 0.01 if c["cohesive"] else None)] if c["method"] == 1
                    else [("P0", 0.0), ("P001", 0.01)])
    out = os.path.join(folder, "state")
    error = run.error or ramp_error(c, run, ramp)
    aggregation = run.stages.get("AGGREGATE")
    agg_series = aggregation_rate.aggregation_series(run.log_text) if c["method"] == 2 else []
    agg_exact = isolated = None
    if c["method"] == 2:
        agg_exact, isolated = written_aggregates(out + "_agg") or (None, None)
    records = []
    for stage, pstar in stages_pstar:
        prefix = out + STATE_SUFFIX[stage]
        r = dict(base, stage=stage, pstar=pstar,
                 p_over_kn=None if c["cohesive"] else 1e-5, error=error)
        for k in ("phi", "z", "z_plus", "z_minus", "z_zero", "x_k", "h", "k", "dF", "xi", "Rw",
                  "steps"):
            r.setdefault(k, None)
        s = run.stages.get(stage)
        r["equilibrated"] = bool(s and s["eq"] and error is None)
        if c["method"] == 2:
            # the paper's procedure: the cell is freed once all disks form one aggregate
            r["aggregation"] = aggregation
            r["aggregates_series"] = aggregation_rate.thinned(agg_series)
            r["one_aggregate_time"] = aggregation_rate.time_first_one(agg_series)
            r["aggregates_exact"] = agg_exact
            r["isolated_disks"] = isolated
            r["agg_rattlers"] = "include"
            r["aggregates_counted_by"] = ("cohesive/aggregates" if AGGREGATE_COMPUTE
                                          in run.log_text else "cluster/atom")
            r["equilibrated"] = bool(r["equilibrated"] and (agg_exact == 1
                                                            or one_aggregate_with_rattlers(r)))
        if s:
            r.update(steps=s["step"], time=s["time"], criteria=s["criteria"], phi_lammps=s["phi"],
                     settled=s["settled"])
        rates = run.cell_rates.get(stage)
        # the peak strain rates of the stage's cell (P0 of series B includes its stiffness ramp)
        r["peak_rate_axis"] = rates["axis"] if rates else None
        r["peak_rate_area"] = rates["area"] if rates else None
        if s and os.path.exists(prefix + ".contacts"):
            measure_record(r, prefix)
        elif error is None:
            r["error"] = f"stage {stage} not reached"
        records.append(r)
    return records


def last_restart(folder, stage, keep):
    """The restart file the last stage (METHOD1 or P001) wrote in `folder`: renamed to
    LAST_RESTART when `keep`, else removed (the chain's restart files are temporary).  A
    sample that failed before writing it (e.g. an aggregation capped with several aggregates)
    gets an empty LAST_RESTART when `keep`, as the chain's files do: the rule's second output
    exists, so its record, which says why, is kept (a path must read the record first)."""
    path = os.path.join(folder, f"state{STATE_SUFFIX[stage]}.restart")
    kept = os.path.join(folder, LAST_RESTART)
    if not os.path.exists(path):
        if keep:
            open(kept, "w").close()
        return
    if keep:
        os.replace(path, kept)
    else:
        os.remove(path)


def run_method1(c, seed, runs, record, nprocs=1, keep_restart=False):
    """Run a method-1 sample in its folder and write its records to `record` (its restart
    file kept as LAST_RESTART with keep_restart, else removed)."""
    folder = sample_folder(runs, c["case"], seed)
    data, cell_mass = write_istate(c, seed, folder)
    start = time.time()
    run = run_lammps(method_script(1), case_variables(c, data, os.path.join(folder, "state"),
                                                      cell_mass), folder, nprocs=nprocs)
    records = sample_records(c, seed, folder, run, time.time() - start, nprocs, 1)
    last_restart(folder, "METHOD1", keep_restart)
    write_json_atomic(record, records)


def stage_log(stage):
    """The log file of a method-2 stage job."""
    return f"log.{STATE_SUFFIX[stage][1:]}.lammps"


def outcome_file(folder, stage):
    """The outcome of a method-2 stage job in the run folder: the wall times and errors of
    that stage and of those before it (a list, one per stage)."""
    return os.path.join(folder, f"outcome{STATE_SUFFIX[stage]}.json")


class StaleStage(StoreError):
    """A method-2 stage would continue from an earlier stage's files in the run folder that
    were made with other variables (another case design, or an older version that did not
    record them): never continued silently."""


def check_earlier_variables(earlier, var, folder):
    """Refuse (StaleStage) to continue from the earlier stages' outcomes `earlier` unless each
    was run with the variables `var` of this case."""
    for o in earlier:
        if "variables" not in o:
            raise StaleStage(f"{folder}: stage {o['stage']}'s outcome was written without its "
                             "variables (an older version): its restart file may come from "
                             "another design; remove the run folder to make the sample again")
        if o["variables"] != var:
            diff = sorted(k for k in set(o["variables"]) | set(var)
                          if o["variables"].get(k) != var.get(k))
            named = ", ".join(f"{k} {o['variables'].get(k)!r} (now {var.get(k)!r})"
                              for k in diff)
            raise StaleStage(f"{folder}: stage {o['stage']} was run with other variables: "
                             f"{named}; remove the run folder to make the sample again")


def run_stage(c, seed, runs, stage, record=None, nprocs=1, keep_restart=False):
    """Run one method-2 stage of a sample (in.method2 -var resume/stop_after), continuing from
    the restart file the stage before wrote.  AGGREGATE and P0 write their restart file and
    outcome_file (a stage after a failed one is not run: its outcome repeats the error); P001
    writes the sample's records to `record`, from the three stages' logs, and keeps its
    restart file as LAST_RESTART with keep_restart (else removes it).  Each outcome records the
    stage's variables (case_variables): a stage continues only from earlier stages run with
    its own (StaleStage otherwise, e.g. a run folder left by another design)."""
    folder = sample_folder(runs, c["case"], seed)
    data, cell_mass = write_istate(c, seed, folder)
    k = METHOD2_STAGES.index(stage)
    earlier = read_outcome(outcome_file(folder, METHOD2_STAGES[k - 1])) if k else []
    failed = next((o for o in earlier if o["error"]), None)
    wall = 0.0
    stage_var = case_variables(c, data, os.path.join(folder, "state"), cell_mass)
    stage_var = json.loads(json.dumps(stage_var))      # as an outcome file holds them
    check_earlier_variables(earlier, stage_var, folder)
    if failed is None:
        var = dict(stage_var)
        if RESUME[stage]:
            var["resume"] = RESUME[stage]
        if STOP_AFTER[stage]:
            var["stop_after"] = STOP_AFTER[stage]
        start = time.time()
        run = run_lammps(method_script(2), var, folder, nprocs=nprocs, log_file=stage_log(stage))
        wall = time.time() - start
        error = run.error
    else:
        error = failed["error"]
    outcomes = earlier + [{"stage": stage, "wall_s": wall, "error": error,
                           "variables": stage_var}]
    if stage != "P001":
        restart = os.path.join(folder, f"state{STATE_SUFFIX[stage]}.restart")
        if not os.path.exists(restart):
            open(restart, "w").close()    # the chain's file; the outcome says why it is empty
        write_json_atomic(outcome_file(folder, stage), outcomes)
        return
    logs = [os.path.join(folder, stage_log(s)) for s in METHOD2_STAGES]
    text = "".join(open(p, errors="replace").read() for p in logs if os.path.exists(p))
    run = LammpsRun.from_log(0, text)
    parts = sum(1 for o in outcomes if o["wall_s"])
    last_restart(folder, stage, keep_restart)
    write_json_atomic(record, sample_records(c, seed, folder, run,
                                             sum(o["wall_s"] for o in outcomes), nprocs, parts))


def read_outcome(path):
    """A stage's outcome file (run_stage)."""
    with open(path) as fh:
        return json.load(fh)


def main(argv, find_case, prog="sample.py"):
    """The command line `argv` (see the module) of a study's sample script; find_case(name):
    the study's case of that name.  Environment failures end it with one line (main_guard)."""
    ap = argparse.ArgumentParser(prog=prog, description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("what", choices=("method1", "stage"))
    ap.add_argument("stage", nargs="?", choices=METHOD2_STAGES)
    ap.add_argument("--case", required=True)
    ap.add_argument("--seed", type=int, required=True)
    ap.add_argument("--runs", required=True, help="the run folders RUNS/<case>/s<seed>/")
    ap.add_argument("--record", help="the sample's record file (method1, stage P001)")
    ap.add_argument("--nprocs", type=int, default=1)
    ap.add_argument("--keep-restart", action="store_true",
                    help=f"keep the last stage's restart file as <run folder>/{LAST_RESTART}")
    a = ap.parse_args(argv)

    def run():
        c = find_case(a.case)
        if a.what == "method1":
            run_method1(c, a.seed, a.runs, a.record, a.nprocs, a.keep_restart)
        else:
            run_stage(c, a.seed, a.runs, a.stage, a.record, a.nprocs, a.keep_restart)
    main_guard(run, prog)
