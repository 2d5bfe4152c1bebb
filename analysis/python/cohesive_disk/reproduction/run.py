"""One sample: its I-state, its LAMMPS run (examples/method1|2/in.method*), and its records,
one per equilibrium stage, measured on the written states."""
import fcntl
import os
import time

import numpy as np

from .. import istate, log, read_state
from ..aggregates import aggregate_sizes
from . import aggregation_rate
from .cases import SETTLE, SETTLE_PROTOCOL, VSTAR, step_scale
from .folders import ROOT
from .measure import measure_state
from .processes import CHILDREN


def default_cell_mass(diameters, side):
    """fix pr/baro's default M = 0.3 sum(m) a/L of an I-state (m = d^2, a = the largest d,
    L = the side of the square cell)."""
    diameters = np.asarray(diameters, float)
    return 0.3 * float(np.sum(diameters ** 2)) * float(diameters.max()) / float(side)


def lammps_command(c, data, out, nprocs=1, cell_mass=None, resume=None, agg_rattlers=None):
    """The LAMMPS command line running case `c` on data file `data` with state prefix
    `out` (in.method1 or in.method2 with the case's variables), on `nprocs` ranks;
    cell_mass: the default M of the I-state, for the case's mass_scale; resume: the method-2
    stage to continue from (in.method2's -var resume, see resume_stage); agg_rattlers:
    in.method2's -var agg_rattlers (None: its default, include; see aggregation_reading)."""
    lmp = os.environ["LMP"]
    script = os.path.join(ROOT, "examples", f"method{c['method']}", f"in.method{c['method']}")
    var = {"data": data, "out": out, "kappa": c["kappa"], "mu": c["mu"], "mur": c["rolling"],
           "cohesion": 1 if c["cohesive"] else 0, "max_steps": c["max_steps"],
           "thermo_every": 20000}
    # the settling stage lasts as long in time units whatever the time step
    steps_scale = step_scale(c["kappa"], c.get("dt_divisor"))
    def at_dt(steps):
        """A step cap of the examples' dt (tau/50) at the case's time step."""
        return int(round(steps * (c.get("dt_divisor") or 50) / 50))
    var["max_steps"] = at_dt(c["max_steps"])
    var.update({k: (v if k in ("settle_damping", "settle_cycles") else int(round(v * steps_scale)))
                for k, v in SETTLE.items()})
    if c.get("undamped"):
        var["settle_damping"] = 0
    if c["method"] == 2:
        # stages after an aggregation that ended at its cap with several aggregates are not
        # method 2: the run ends there (its STOP line is the records' error)
        var.update(kappa_agg=c["kappa_agg"], ramp_time=c["ramp_time"], stop_unaggregated=1)
        if c.get("agg_max_steps"):
            var["agg_max_steps"] = at_dt(c["agg_max_steps"])
        if resume:
            var["resume"] = resume
        if agg_rattlers:
            var["agg_rattlers"] = agg_rattlers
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
    cmd = [lmp, "-in", script, "-log", "log.lammps", "-screen", "none"]
    for k, v in var.items():
        cmd += ["-var", k, str(v)]
    return (["mpirun", "-np", str(nprocs)] + cmd) if nprocs > 1 else cmd


# a method-2 run writes a restart file at the end of these stages (in.method2): (the stage a
# continuation starts from, its restart file in the run folder, the stage it follows); an
# aggregation that ended at its cap with several aggregates is continued ("AGGREGATE")
AGGREGATE_RESTART = "state_agg.restart"
RESUME_POINTS = (("P001", "state_p0.restart", "P0"), ("P0", AGGREGATE_RESTART, "AGGREGATE"))
LOG_PART = "log.part{}.lammps"
SUPERSEDED_LOG = "log.superseded{}.lammps"
AGGREGATE_COMPUTE = "compute aggregate all cohesive/aggregates"    # in.method2's count
# the error of a run that in.method2 stopped after an aggregation capped with several
# aggregates (-var stop_unaggregated 1): such a sample can go on aggregating
CAPPED_AGGREGATION = "STOP: the aggregation stage reached its cap"


def ended_unaggregated(r):
    """Whether record `r` is of a run whose aggregation ended with several aggregates: capped
    (in.method2 stopped it), or ended by the lower bound of the aggregate count that
    in.method2 used before compute cohesive/aggregates (no error, but the exact count of the
    written state above 1), unless the others were isolated disks left out as rattlers
    (agg_rattlers exclude)."""
    if str(r.get("error") or "").startswith(CAPPED_AGGREGATION):
        return True
    exact = r.get("aggregates_exact")
    if r.get("error") or not isinstance(exact, int) or exact <= 1:
        return False
    return not one_aggregate_with_rattlers(r)


def one_aggregate_with_rattlers(r):
    """Whether record `r`'s aggregation ended, with agg_rattlers exclude, as one aggregate and
    isolated disks only."""
    exact, isolated = r.get("aggregates_exact"), r.get("isolated_disks")
    return (r.get("agg_rattlers") == "exclude" and isinstance(exact, int)
            and isinstance(isolated, int) and exact - isolated == 1)


def may_continue(sample_records):
    """Whether a sample with these records (all its records so far) may continue from its
    restart files: none (its run was interrupted), or only runs whose aggregation ended with
    several aggregates (ended_unaggregated: the driver's --retry-failed, or
    --retry-unequilibrated for one ended by the lower bound, continues the aggregation)."""
    return all(ended_unaggregated(r) for r in sample_records)


def log_parts(folder):
    """The logs of the earlier parts of an interrupted sample, in order."""
    parts = []
    while os.path.exists(os.path.join(folder, LOG_PART.format(len(parts) + 1))):
        parts.append(os.path.join(folder, LOG_PART.format(len(parts) + 1)))
    return parts


def resume_stage(c, folder):
    """The stage an interrupted method-2 sample continues from: the latest stage whose restart
    file is in its folder and whose EQUILIBRIUM line an earlier part printed; after an
    aggregation, P0 if it ended as one aggregate, else AGGREGATE (aggregate on); None: start
    afresh."""
    if c["method"] != 2:
        return None
    texts = log_parts(folder) + [os.path.join(folder, "log.lammps")]
    stages = log.equilibrium_lines("".join(open(t).read() for t in texts if os.path.exists(t)))
    line = stages.get("AGGREGATE")
    if line and line.get("isolated") is None and \
            os.path.exists(os.path.join(folder, AGGREGATE_RESTART)) and \
            (written_aggregates(folder) or (0, 0))[0] > 1:
        return "AGGREGATE"    # ended by the old lower bound with several aggregates
    for resume, restart, before in RESUME_POINTS:
        done = stages.get(before)
        if done and os.path.exists(os.path.join(folder, restart)):
            if before == "AGGREGATE" and done["aggregates"] != 1:
                return "AGGREGATE"
            return resume
    return None


def written_aggregates(folder):
    """(the exact number of aggregates, the isolated disks among them) of the state the
    aggregation wrote (state_agg), None if there is none."""
    prefix = os.path.join(folder, "state_agg")
    if not os.path.exists(prefix + ".contacts"):
        return None
    sizes = aggregate_sizes(read_state(prefix))
    return int(len(sizes)), int((sizes == 1).sum())


def aggregation_reading(folder, resume):
    """in.method2's agg_rattlers for a part continuing from `resume`: "exclude" when it aggregates
    on (AGGREGATE) from a state of one aggregate and isolated disks only, which the strict count
    has already run a whole part on (an isolated disk at rest joins in no affordable time:
    docs/reproduction, the V0 scan); else None (the default, every disk in the aggregate)."""
    if resume != "AGGREGATE":
        return None
    written = written_aggregates(folder)
    if written and written[1] >= 1 and written[0] - written[1] == 1:
        return "exclude"
    return None


def cut_after_aggregation(folder, part):
    """A part whose aggregation ended with several aggregates but went on to the later stages
    (the old lower bound): the part log keeps the run up to its EQUILIBRIUM AGGREGATE line (the
    aggregation, which goes on), the whole log is kept as log.superseded<k>.lammps, and the
    later stages' restart files go."""
    text = open(part).read()
    end = log.equilibrium_line_end(text, "AGGREGATE")
    if end is None or not log.equilibrium_lines(text[end:]):
        return    # no later stage: a capped aggregation's log stays whole
    k = 1
    while os.path.exists(os.path.join(folder, SUPERSEDED_LOG.format(k))):
        k += 1
    os.replace(part, os.path.join(folder, SUPERSEDED_LOG.format(k)))
    with open(part, "w") as fh:
        fh.write(text[:end] + "\n")
    for _, restart, before in RESUME_POINTS:
        if before != "AGGREGATE" and os.path.exists(os.path.join(folder, restart)):
            os.remove(os.path.join(folder, restart))


def start_part(c, folder, resume_allowed):
    """Prepare the run folder for this part of a sample: its resume stage (None: a fresh run,
    whose folder loses the earlier parts' logs and restart files) and the logs of the earlier
    parts, the interrupted one's log.lammps kept as the last of them."""
    resume = resume_stage(c, folder) if resume_allowed else None
    if resume is None:
        for f in log_parts(folder) + [os.path.join(folder, r) for _, r, _ in RESUME_POINTS]:
            if os.path.exists(f):
                os.remove(f)
        return None, []
    part = os.path.join(folder, LOG_PART.format(len(log_parts(folder)) + 1))
    os.replace(os.path.join(folder, "log.lammps"), part)
    if resume == "AGGREGATE":
        cut_after_aggregation(folder, part)
    return resume, log_parts(folder)


def sample_records(c, seed, folders, nprocs=1, lock=None, resume_allowed=False):
    """Run one sample in its folder of `folders` (a RunFolders) and return its records (one
    per equilibrium stage reported); LAMMPS inherits the descriptor `lock` of the run folder's
    lock (see lock_sample).  resume_allowed (a sample without records: its last run was
    interrupted): a method-2 sample continues from the last stage its restart files hold
    (resume_stage); the records then read the earlier parts' logs too, and their wall time
    adds the loop times those logs report."""
    folder = folders.sample(c["case"], seed)
    os.makedirs(folder, exist_ok=True)
    resume, parts = start_part(c, folder, resume_allowed)
    data = os.path.join(folder, "istate.data")
    pos, diam, side = istate.make_istate(c["N"], c["phi_I"], seed)
    vel = None
    if c["method"] == 2:
        vel = istate.maxwell_velocities(diam, c["v0"] * VSTAR, np.random.default_rng([seed, 2]))
    istate.write_data(data, pos, diam, side, velocities=vel)
    out = os.path.join(folder, "state")
    start = time.time()
    agg_rattlers = aggregation_reading(folder, resume)
    command = lammps_command(c, data, out, nprocs, cell_mass=default_cell_mass(diam, side),
                             resume=resume, agg_rattlers=agg_rattlers)
    returncode, stdout, stderr = CHILDREN.run(command, cwd=folder,
                                              pass_fds=() if lock is None else (lock,))
    wall = time.time() - start
    log_text = open(os.path.join(folder, "log.lammps")).read() if os.path.exists(
        os.path.join(folder, "log.lammps")) else ""
    earlier = "".join(open(p).read() for p in parts)
    wall += sum(run["loop"] for run in log.timer_breakdowns(earlier))
    stages = log.equilibrium_lines(earlier + log_text)
    cell_rates = log.cell_rate_lines(earlier + log_text)
    base = {k: c.get(k) for k in ("case", "method", "series", "phi_I", "cohesive", "mu",
                                  "rolling", "kappa", "N", "undamped", "erate", "dt_divisor",
                                  "tolerance", "mass_scale")}
    base.update(seed=seed, wall_s=round(wall, 1), v0=c["v0"] if c["method"] == 2 else None,
                kappa_agg=c["kappa_agg"] if c["method"] == 2 else None,
                max_steps_per_stage=c["max_steps"], agg_max_steps=c.get("agg_max_steps"),
                nprocs=nprocs,
                settle_protocol=SETTLE_PROTOCOL, resumed=resume, parts=len(parts) + 1,
                **SETTLE)
    stages_pstar = ([("METHOD1", 0.01 if c["cohesive"] else None)] if c["method"] == 1
                    else [("P0", 0.0), ("P001", 0.01)])
    wanted = [(stage, folders.state_prefix(c["case"], seed, stage), p) for stage, p in stages_pstar]
    error = None
    if returncode != 0:
        error = log.error_line(log_text + stdout + stderr) or f"LAMMPS exit {returncode}"
    aggregation = stages.get("AGGREGATE")
    agg_series = aggregation_rate.aggregation_series(earlier + log_text) if c["method"] == 2 else []
    agg_exact = isolated = None
    if c["method"] == 2 and os.path.exists(out + "_agg.contacts"):
        try:
            agg_exact, isolated = written_aggregates(folder)
        except Exception as e:  # noqa: BLE001 (recorded, not fatal)
            agg_exact = f"error: {e}"
    records = []
    for stage, prefix, pstar in wanted:
        r = dict(base, stage=stage, pstar=pstar,
                 p_over_kn=None if c["cohesive"] else 1e-5, error=error)
        for k in ("phi", "z", "z_plus", "z_minus", "z_zero", "x_k", "h", "k", "dF", "xi", "Rw",
                  "steps"):
            r.setdefault(k, None)
        s = stages.get(stage)
        r["equilibrated"] = bool(s and s["eq"] and error is None)
        if c["method"] == 2:
            # the paper's procedure: the cell is freed once all disks form one aggregate
            r["aggregation"] = aggregation
            # how fast it got there (the count against time, thinned) and when it first did
            r["aggregates_series"] = aggregation_rate.thinned(agg_series)
            r["one_aggregate_time"] = aggregation_rate.time_first_one(agg_series)
            r["aggregates_exact"] = agg_exact
            r["isolated_disks"] = isolated
            r["agg_rattlers"] = agg_rattlers or "include"
            # which count ended the aggregation: in.method2's compute since December 2026, a
            # lower bound (cluster/atom) before
            r["aggregates_counted_by"] = ("cohesive/aggregates" if AGGREGATE_COMPUTE in log_text
                                          else "cluster/atom" if log_text else None)
            # (the aggregation-stage criterion itself is recorded in "aggregation")
            r["equilibrated"] = bool(r["equilibrated"] and (agg_exact == 1
                                                            or one_aggregate_with_rattlers(r)))
        if s:
            r.update(steps=s["step"], time=s["time"], criteria=s["criteria"], phi_lammps=s["phi"],
                     settled=s["settled"])
        rates = cell_rates.get(stage)
        # the peak strain rates of the stage's cell (P0 of series B includes its stiffness ramp)
        r["peak_rate_axis"] = rates["axis"] if rates else None
        r["peak_rate_area"] = rates["area"] if rates else None
        if s and os.path.exists(prefix + ".contacts"):
            measure_state(r, prefix)
        elif error is None:
            r["error"] = f"stage {stage} not reached"
        records.append(r)
    return records


class SampleLocked(Exception):
    """Raised when another process holds the lock of a sample's run folder."""


def lock_sample(folder):
    """The descriptor of <folder>/lock, exclusively locked (fcntl.flock) for this driver;
    SampleLocked if another process holds it.  The lock goes with the last descriptor of it:
    the LAMMPS run inherits one, so a LAMMPS that outlives its driver still holds it."""
    os.makedirs(folder, exist_ok=True)
    fd = os.open(os.path.join(folder, "lock"), os.O_RDWR | os.O_CREAT, 0o644)
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        holder = os.read(fd, 200).decode(errors="replace").strip() or "unknown pid"
        os.close(fd)
        raise SampleLocked(f"{folder} is locked by another process ({holder}, or the LAMMPS "
                           "it started)") from None
    os.ftruncate(fd, 0)
    os.write(fd, f"driver pid {os.getpid()}\n".encode())
    return fd
