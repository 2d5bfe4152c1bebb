#!/usr/bin/python3
"""Reproduction driver: run a named set of the paper's cases, analyse each equilibrium state
with cd-forces, cd-rigidity and cd-structure, and append one record per sample (and per
pressure stage of method 2) to docs/reproduction/results.json.

    source build/env.sh
    /usr/bin/python3 examples/reproduction/driver.py list
    /usr/bin/python3 examples/reproduction/driver.py run method1 seriesB --jobs 2 --budget-min 55
    /usr/bin/python3 examples/reproduction/driver.py report          # docs/reproduction/README.md

Files: the records are docs/reproduction/results.json, or --results FILE, or $CD_REPRO_RESULTS;
the runs (LAMMPS logs, states) go to examples/reproduction/out/<case>/s<seed>/, or to
--runs DIR, or to $CD_REPRO_RUNS (an option wins over its variable; the tests use both).

Resumable: a sample whose records are already in results.json is skipped, so an interrupted
driver is simply started again.  SIGINT (Ctrl-C) and SIGTERM are forwarded to the LAMMPS and
post-processor runs (each in its own process group; what is left of them is killed when they
or the driver end, a second signal kills them at once), and a sample they interrupt is not
recorded at all: an interrupted run is no outcome of the sample (unlike a crash or a missed
criterion), and method 2 runs all its stages in one LAMMPS run, so nothing could be resumed
from it; a plain restart runs the sample again from its I-state.  Each run folder is locked
(fcntl.flock on <runs>/<case>/s<seed>/lock) by the driver running it and by its LAMMPS, which
inherits the lock, so the lock lasts while either lives and goes when both have ended, however
they end: another driver on the same sets skips that sample and says so.  Records are written
atomically (temporary file + rename, under a lock), one sample at a time, as soon as the
sample is done; results.json is checked first (a JSON list of records with the record keys),
and nothing is run or written while it is not.  A run that fails or that reaches its step cap
before the equilibrium criterion holds is recorded with "equilibrated": false (and "error" when
it failed); the report never counts it as a result.
"""
import argparse
import contextlib
import fcntl
import itertools
import json
import math
import os
import re
import signal
import subprocess
import sys
import tempfile
import threading
import time
from concurrent.futures import ThreadPoolExecutor

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "examples", "common"))
sys.path.insert(0, os.path.join(ROOT, "analysis", "python"))
import make_istate  # noqa: E402
import numpy as np  # noqa: E402
from aggregates import count_aggregates  # noqa: E402
from cohesive_disk import read_state  # noqa: E402
import runs  # noqa: E402
from runs import sample_folder, state_prefix  # noqa: E402

# the records; main() sets it from --results (CD_REPRO_RESULTS the default; the runs: runs.py)
RESULTS = os.environ.get("CD_REPRO_RESULTS",
                         os.path.join(ROOT, "docs", "reproduction", "results.json"))
# numerical settling of a stage that is not equilibrated at its step cap (settle.lmp): cycles
# of a damping of translations and rotations, each followed by an undamped check; not the
# paper's model; every record says whether it was used ("settled")
SETTLE = {"settle_damping": 1.0, "settle_steps": 100000, "settle_check_steps": 20000,
          "settle_cycles": 4}
# the settling protocol of the records (version 1, fix viscous ending on the damped dynamics,
# flagged states whose contact forces were not balanced: those records were discarded)
SETTLE_PROTOCOL = 2
# the criterion's force tolerance, checked again on the written state from its pair forces
FORCE_TOLERANCE = 1e-4
VSTAR = math.sqrt(1e-3)  # V* = sqrt(F0 D0), F0 = 1, D0 = 1e-3 a
KEYS = ["case", "method", "series", "phi_I", "cohesive", "mu", "rolling", "kappa", "pstar", "N",
        "seed", "phi", "z", "z_plus", "z_minus", "z_zero", "x_k", "h", "k", "dF", "xi", "Rw",
        "wall_s", "steps", "equilibrated"]
# the measurements of a record: missing in a record made before one was added, until reanalysed
MEASURED = ["phi", "z", "z_plus", "z_minus", "z_zero", "x_k", "h", "k", "dF", "xi", "Rw"]
RECORD_KEYS = [k for k in KEYS if k not in MEASURED]  # in every record


# --------------------------------------------------------------------------------------------
# the cases: paper section III (table I parameters; kappa = 1e4 throughout, see report)

def case(name, method, phi_I, mu, rolling, cohesive=True, series=None, kappa=1e4, kappa_agg=None,
         v0=9.48, n=1400, seeds=(1, 2), max_steps=200000, ramp_time=100.0, undamped=False):
    """rolling: mu_r / a (0 = no rolling resistance).  undamped: no settling stage (the
    paper's dynamics only, up to max_steps)."""
    return dict(case=name, method=method, series=series, phi_I=phi_I, mu=mu, rolling=rolling,
                cohesive=cohesive, kappa=kappa, kappa_agg=kappa_agg or kappa, v0=v0, N=n,
                seeds=list(seeds), max_steps=max_steps, ramp_time=ramp_time, undamped=undamped)


def rr(mu):
    return 1e-2 * mu  # the paper's small rolling resistance mu_r = 1e-2 mu a


def method1_set(n=1400, seeds=(1, 2), max_steps=200000, kappa=1e4):
    """Every Phi_I x mu x RR x cohesion; kappa != 1e4 is named in the case ("_k1e+05")."""
    out = []
    for cohesive, phi, mu, with_rr in itertools.product((True, False), (0.13, 0.36, 0.52),
                                                      (0.15, 0.5), (False, True)):
        name = (f"m1_{'coh' if cohesive else 'nocoh'}_phi{phi}_mu{mu}_{'rr' if with_rr else 'norr'}"
                f"_N{n}" + ("" if kappa == 1e4 else f"_k{kappa:.0e}"))
        out.append(case(name, 1, phi, mu, rr(mu) if with_rr else 0.0, cohesive, n=n, seeds=seeds,
                        max_steps=max_steps, kappa=kappa))
    return out


def undamped_set(max_steps=3000000):
    """Method-1 samples of the main set again, on the paper's dynamics alone with a 15x longer
    cap: does the criterion hold without the settling stage, and do the settled states differ?"""
    picked = [("coh", 0.36, 0.5, False, (1, 2)), ("coh", 0.36, 0.5, True, (1, 2)),
              ("nocoh", 0.36, 0.5, False, (1,))]
    return [case(f"m1_{coh}_phi{phi}_mu{mu}_{'rr' if with_rr else 'norr'}_N1400_undamped", 1,
                 phi, mu, rr(mu) if with_rr else 0.0, coh == "coh", seeds=seeds,
                 max_steps=max_steps, undamped=True)
            for coh, phi, mu, with_rr, seeds in picked]


def series_b_set(n=1400, seeds=(1, 2), max_steps=1000000):
    return [case(f"m2B_phi0.26_mu0.5_{'rr' if r else 'norr'}_N{n}", 2, 0.26, 0.5,
                 rr(0.5) if r else 0.0, series="B", kappa_agg=1e2, n=n, seeds=seeds,
                 max_steps=max_steps) for r in (False, True)]


def series_a_set(n=1400, seeds=(1, 2, 3, 4), max_steps=1500000):
    return [case(f"m2A_phi0.36_mu0.5_{'rr' if r else 'norr'}_N{n}", 2, 0.36, 0.5,
                 rr(0.5) if r else 0.0, series="A", n=n, seeds=seeds, max_steps=max_steps)
            for r in (False, True)]


def v0_scan_set(n=1400, seeds=(1,), max_steps=2000000):
    return [case(f"v0scan_{v0}_N{n}", 2, 0.36, 0.5, rr(0.5), series="V0", kappa_agg=1e2, v0=v0,
                 n=n, seeds=seeds, max_steps=max_steps) for v0 in (0.095, 0.95, 9.5, 95.0)]


def extremes_set(n=1400, seeds=(1,), max_steps=2000000):
    return [case(f"m2B_frictionless_N{n}", 2, 0.26, 0.0, 0.0, series="B-frictionless",
                 kappa_agg=1e2, n=n, seeds=seeds, max_steps=max_steps),
            case(f"m2B_largeRR_N{n}", 2, 0.26, 0.5, 0.5, series="B-largeRR", kappa_agg=1e2,
                 n=n, seeds=seeds, max_steps=max_steps)]


CASE_SETS = {
    "smoke": lambda: method1_set(n=100, seeds=(1,), max_steps=20000)[:2]
    + series_b_set(n=100, seeds=(1,), max_steps=20000)[:1],
    "method1": method1_set,
    "method1_undamped": undamped_set,
    # the paper's kappa for method 1: dt is sqrt(10) smaller, so are the caps in time units
    # unless scaled: the caps (and the settling steps, see lammps_command) scale with 1/dt
    "method1_k1e5": lambda: method1_set(seeds=(1,), max_steps=630000, kappa=1e5),
    "seriesB": series_b_set,
    "seriesA": series_a_set,
    "seriesA_short": lambda: series_a_set(seeds=(1, 2), max_steps=400000),
    "seriesA_N5600": lambda: series_a_set(n=5600, seeds=(1,)),
    "v0scan": v0_scan_set,
    "v0scan_small": lambda: v0_scan_set(n=400, max_steps=300000),
    "extremes": extremes_set,
    "extremes_small": lambda: extremes_set(n=400, max_steps=300000),
}


# --------------------------------------------------------------------------------------------
# child processes (LAMMPS, the post-processors): own process groups, signals forwarded

class Interrupted(BaseException):
    """The driver was told to stop while a sample ran: the sample has no outcome.  A
    BaseException, like KeyboardInterrupt, so that no `except Exception` records it as a failure."""


def signal_session(sid, signum):
    """signum to every live process of session sid: a child started in a session of its own
    and all it started (mpirun gives each rank a process group of its own, in its session)."""
    for entry in filter(str.isdigit, os.listdir("/proc")):
        try:
            with open(f"/proc/{entry}/stat") as fh:
                state, _, _, session = fh.read().rsplit(")", 1)[1].split()[:4]
            if int(session) == sid and state != "Z":
                os.kill(int(entry), signum)
        except (OSError, ValueError):
            pass  # ended meanwhile


class Children:
    """The driver's running children, each the leader of its own session and process group (so
    a terminal's Ctrl-C reaches the driver only, which forwards it).  A session is signalled
    only while its leader is unreaped: its pid, the session id, cannot be reused meanwhile."""

    GRACE_S = 10.0  # after a forwarded signal, what is still running is killed

    def __init__(self):
        self._lock = threading.RLock()
        self._running = set()
        self.stop_signal = None

    def run(self, cmd, cwd=None, pass_fds=()):
        """Run cmd to its end: (exit code, stdout, stderr).  Interrupted when the driver is
        stopping (before the start or during the run).  What the child leaves running in its
        session (e.g. MPI ranks) is killed when it ends."""
        with tempfile.TemporaryFile() as out, tempfile.TemporaryFile() as err:
            with self._lock:
                if self.stop_signal:
                    raise Interrupted()
                proc = subprocess.Popen(cmd, cwd=cwd, stdout=out, stderr=err, pass_fds=pass_fds,
                                        start_new_session=True)
                self._running.add(proc)
            try:
                os.waitid(os.P_PID, proc.pid, os.WEXITED | os.WNOWAIT)  # ended, not yet reaped
            finally:  # also when the driver ends meanwhile (an exception here)
                with self._lock:
                    self._running.discard(proc)
                    signal_session(proc.pid, signal.SIGKILL)
                    proc.wait()
            if self.stop_signal:
                raise Interrupted()
            out.seek(0)
            err.seek(0)
            return proc.returncode, out.read().decode(errors="replace"), err.read().decode(
                errors="replace")

    def stop(self, signum):
        """Start no child any more and forward signum to every running child's session
        (SIGCONT after it, so that a stopped process acts on it); from the second call on,
        and GRACE_S after the first, SIGKILL."""
        with self._lock:
            forward = signum if self.stop_signal is None else signal.SIGKILL
            self.stop_signal = self.stop_signal or signum
            for proc in self._running:
                signal_session(proc.pid, forward)
                signal_session(proc.pid, signal.SIGCONT)
        if forward != signal.SIGKILL:
            timer = threading.Timer(self.GRACE_S, self.stop, (signal.SIGKILL,))
            timer.daemon = True
            timer.start()


CHILDREN = Children()


@contextlib.contextmanager
def signals_forwarded():
    """SIGINT and SIGTERM stop the children (CHILDREN.stop) while in the block."""
    handlers = {s: signal.signal(s, lambda signum, frame: CHILDREN.stop(signum))
                for s in (signal.SIGINT, signal.SIGTERM)}
    try:
        yield
    finally:
        for s, handler in handlers.items():
            signal.signal(s, handler)


def end_as_killed(signum):
    """Exit as killed by signum (what a shell expects of a process it signalled)."""
    sys.stdout.flush()
    signal.signal(signum, signal.SIG_DFL)
    os.kill(os.getpid(), signum)


# --------------------------------------------------------------------------------------------
# one sample

def lammps_command(c, data, out, nprocs=1):
    lmp = os.environ["LMP"]
    script = os.path.join(ROOT, "examples", f"method{c['method']}", f"in.method{c['method']}")
    var = {"data": data, "out": out, "kappa": c["kappa"], "mu": c["mu"], "mur": c["rolling"],
           "cohesion": 1 if c["cohesive"] else 0, "max_steps": c["max_steps"],
           "thermo_every": 20000}
    # the settling stage lasts as long in time units whatever the time step (dt ~ 1/sqrt(k),
    # k = max(K_N, F0/D0) = K_N for kappa >= 1e3)
    steps_scale = math.sqrt(max(c["kappa"], 1e3) / 1e4)
    var.update({k: (v if k in ("settle_damping", "settle_cycles") else int(round(v * steps_scale)))
                for k, v in SETTLE.items()})
    if c.get("undamped"):
        var["settle_damping"] = 0
    if c["method"] == 2:
        var.update(kappa_agg=c["kappa_agg"], ramp_time=c["ramp_time"])
    cmd = [lmp, "-in", script, "-log", "log.lammps", "-screen", "none"]
    for k, v in var.items():
        cmd += ["-var", k, str(v)]
    return (["mpirun", "-np", str(nprocs)] + cmd) if nprocs > 1 else cmd


EQ_LINE = re.compile(r"^EQUILIBRIUM (\S+) (.*)$", re.M)


def equilibrium_lines(log_text):
    """{stage: dict(step, time, phi, z, criteria, eq, aggregates)} from the EQUILIBRIUM prints."""
    out = {}
    for stage, rest in EQ_LINE.findall(log_text):
        v = [float(x) for x in rest.split()]
        out[stage] = dict(step=int(v[0]), time=v[1], phi=v[2], z=v[3], criteria=v[4:8],
                          eq=bool(v[8]), settled=bool(v[9]) if len(v) > 9 else None,
                          aggregates=int(v[10]) if len(v) > 10 else None)
    return out


def run_json(cmd):
    returncode, _, stderr = CHILDREN.run(cmd)
    if returncode != 0:
        raise RuntimeError(f"{os.path.basename(cmd[0])} failed: {stderr.strip()[-300:]}")
    with open(cmd[cmd.index("--json") + 1]) as fh:
        return json.load(fh)


def analyse(c, prefix):
    """Forces, rigidity and structure of the state ${prefix}.atoms/.contacts: three dicts (empty
    when that program failed) and the list of failures."""
    a, k = prefix + ".atoms", prefix + ".contacts"
    f0 = "1" if c["cohesive"] else "0"
    model = "rolling" if c["rolling"] > 0 else ("frictionless" if c["mu"] == 0 else "friction")
    commands = {
        "forces": ["cd-forces", "--atoms", a, "--contacts", k, "--f0", f0],
        # d0 only sets the stiffness of distant pairs (none without cohesion)
        "rigidity": ["cd-rigidity", "--atoms", a, "--contacts", k, "--model", model,
                     "--kn", str(c["kappa"]), "--f0", f0, "--d0", "1e-3"],
        "structure": ["cd-structure", "--atoms", a, "--contacts", k],
    }
    results, failures = {}, []
    for name, cmd in commands.items():
        try:
            results[name] = run_json(cmd + ["--json", f"{prefix}_{name}.json"])
        except Exception as e:  # noqa: BLE001 (recorded, not fatal)
            results[name] = {}
            failures.append(f"{name}: {e}")
    return results["forces"], results["rigidity"], results["structure"], failures


def measure_state(r, prefix):
    """The measurements of record r from its written state ${prefix}.atoms/.contacts: the
    force balance summed from the pair forces (r["equilibrated"] can only be withdrawn here),
    then cd-forces, cd-rigidity and cd-structure.  r carries the case parameters (cohesive,
    rolling, mu, kappa)."""
    # independent of the criterion's per-atom forces: the net force on every disk
    # summed from the dumped pair forces, in units of F1 = max(F0, P a)
    f1 = 1.0 if r["cohesive"] else 1e-5 * r["kappa"]
    net = read_state(prefix).net_forces()
    r["max_pair_force_balance"] = float(np.linalg.norm(net, axis=1).max() / f1)
    r["equilibrated"] = bool(r["equilibrated"]
                             and r["max_pair_force_balance"] < FORCE_TOLERANCE)
    forces, rigidity, structure, failures = analyse(r, prefix)
    r.pop("analysis_errors", None)
    if failures:
        r["analysis_errors"] = failures
    r.update({k: forces.get(k) for k in ("phi", "z", "z_plus", "z_minus", "z_zero",
                                         "x_k", "rumpf_ratio", "z_star",
                                         "rattler_fraction", "N_plus_mean",
                                         "N_minus_mean", "N_plus_rms",
                                         "N_minus_rms")})
    r.update(h=rigidity.get("h"), k=rigidity.get("k"),
             rigidity_identity_holds=rigidity.get("identity_holds"))
    fit = structure.get("fit") or {}
    holes = structure.get("holes") or {}
    # a cut-off length is resolved only if the fitted k range reaches below 1/xi
    ks = [k for k in structure.get("k") or [] if k >= (fit.get("k_min") or 0.0)]
    r["xi_resolved"] = bool(fit.get("xi") and ks and fit["xi"] * min(ks) < 1.0)
    r.update(dF=fit.get("dF"), xi=fit.get("xi"), fit_converged=fit.get("converged"),
             Rw=None if holes.get("percolating", True) else holes.get("Rw"))
    if failures and not forces:
        r["equilibrated"] = False  # not measured


def sample_records(c, seed, nprocs=1, lock=None):
    """Run one sample and return its records (one per equilibrium stage reported); LAMMPS
    inherits the descriptor `lock` of the run folder's lock (see lock_sample)."""
    folder = sample_folder(c["case"], seed)
    os.makedirs(folder, exist_ok=True)
    data = os.path.join(folder, "istate.data")
    pos, diam, side = make_istate.make_istate(c["N"], c["phi_I"], seed)
    vel = None
    if c["method"] == 2:
        vel = make_istate.maxwell_velocities(diam, c["v0"] * VSTAR,
                                             make_istate.np.random.default_rng([seed, 2]))
    make_istate.write_data(data, pos, diam, side, velocities=vel)
    out = os.path.join(folder, "state")
    start = time.time()
    returncode, stdout, stderr = CHILDREN.run(lammps_command(c, data, out, nprocs), cwd=folder,
                                              pass_fds=() if lock is None else (lock,))
    wall = time.time() - start
    log = open(os.path.join(folder, "log.lammps")).read() if os.path.exists(
        os.path.join(folder, "log.lammps")) else ""
    stages = equilibrium_lines(log)
    base = {k: c.get(k) for k in ("case", "method", "series", "phi_I", "cohesive", "mu",
                                  "rolling", "kappa", "N", "undamped")}
    base.update(seed=seed, wall_s=round(wall, 1), v0=c["v0"] if c["method"] == 2 else None,
                kappa_agg=c["kappa_agg"] if c["method"] == 2 else None,
                max_steps_per_stage=c["max_steps"], nprocs=nprocs,
                settle_protocol=SETTLE_PROTOCOL, **SETTLE)
    stages_pstar = ([("METHOD1", 0.01 if c["cohesive"] else None)] if c["method"] == 1
                    else [("P0", 0.0), ("P001", 0.01)])
    wanted = [(stage, state_prefix(c["case"], seed, stage), p) for stage, p in stages_pstar]
    error = None
    if returncode != 0:
        m = re.search(r"^ERROR.*$", log + stdout + stderr, re.M)
        error = m.group(0) if m else f"LAMMPS exit {returncode}"
    aggregation = stages.get("AGGREGATE")
    agg_exact = None
    if c["method"] == 2 and os.path.exists(out + "_agg.contacts"):
        try:
            agg_exact = count_aggregates(out + "_agg.atoms", out + "_agg.contacts")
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
            r["aggregates_exact"] = agg_exact
            # (the aggregation-stage criterion itself is recorded in "aggregation")
            r["equilibrated"] = bool(r["equilibrated"] and agg_exact == 1)
        if s:
            r.update(steps=s["step"], time=s["time"], criteria=s["criteria"], phi_lammps=s["phi"],
                     settled=s["settled"])
        if s and os.path.exists(prefix + ".contacts"):
            measure_state(r, prefix)
        elif error is None:
            r["error"] = f"stage {stage} not reached"
        records.append(r)
    return records


# --------------------------------------------------------------------------------------------
# results.json: a list of records, rewritten atomically under a lock

_lock = threading.Lock()


class ResultsError(Exception):
    """RESULTS is not a list of records: nothing is run or written until it is mended."""


def json_type(value):
    return {dict: "an object", list: "an array", str: "a string", bool: "a boolean",
            int: "a number", float: "a number", type(None): "null"}[type(value)]


def load_results():
    """The records of RESULTS ([] if there is no such file yet), checked: a JSON list of
    objects, each with the RECORD_KEYS.  Anything else is a ResultsError naming the file."""
    if not os.path.exists(RESULTS):
        return []
    try:
        with open(RESULTS) as fh:
            text = fh.read()
    except (OSError, UnicodeDecodeError) as e:
        raise ResultsError(f"{RESULTS} cannot be read: {e}") from None
    if not text.strip():
        raise ResultsError(f"{RESULTS} is empty, not a JSON list of records (remove it to "
                           "start with none)")
    try:
        records = json.loads(text)
    except json.JSONDecodeError as e:
        raise ResultsError(f"{RESULTS} is not valid JSON (truncated?): {e}") from None
    if not isinstance(records, list):
        raise ResultsError(f"{RESULTS} holds {json_type(records)}, not a JSON list of records")
    for i, r in enumerate(records):
        if not isinstance(r, dict):
            raise ResultsError(f"{RESULTS}: record {i} is {json_type(r)}, not an object")
        missing = [k for k in RECORD_KEYS if k not in r]
        if missing:
            raise ResultsError(f"{RESULTS}: record {i} lacks the record keys {', '.join(missing)}")
    return records


def rewrite_records(change):
    """results.json := change(its records), under a thread lock and an exclusive file lock
    (several drivers may share the file), written to a temporary file then renamed: a reader
    never sees a partial file."""
    os.makedirs(os.path.dirname(RESULTS), exist_ok=True)
    with _lock, open(RESULTS + ".lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        allr = change(load_results())
        tmp = f"{RESULTS}.tmp{os.getpid()}"
        with open(tmp, "w") as fh:
            json.dump(allr, fh, indent=1)
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, RESULTS)


def append_records(records):
    rewrite_records(lambda old: old + records)


def record_key(r):
    return (r["case"], r["seed"], r["stage"], r.get("steps"), r.get("wall_s"))


def replace_records(updated):
    """Replace the records with the keys of `updated` (a record is one run of one stage:
    case, seed, stage, steps, wall time)."""
    by_key = {record_key(r): r for r in updated}
    rewrite_records(lambda old: [by_key.get(record_key(r), r) for r in old])


def reanalyse(only_missing):
    """Measure again the written state of the latest record of every sample and stage (after a
    change of the post-processors or of the measurements), without running LAMMPS.  A state
    is used only if its timestep is the record's last step (a later run of the sample has not
    overwritten it).  only_missing: only records without max_pair_force_balance/xi_resolved."""
    latest = {}
    for r in load_results():
        latest[(r["case"], r["seed"], r["stage"])] = r
    updated, skipped = [], 0
    for (case_name, seed, stage), r in sorted(latest.items(), key=lambda kv: str(kv[0])):
        if only_missing and "xi_resolved" in r and "max_pair_force_balance" in r:
            continue
        prefix = state_prefix(case_name, seed, stage)
        if not os.path.exists(prefix + ".contacts") or read_state(prefix).timestep != r.get("steps"):
            skipped += 1
            continue
        r = dict(r)
        measure_state(r, prefix)
        updated.append(r)
        print(f"  {case_name}/s{seed} {stage}: eq={r['equilibrated']} "
              f"balance={r['max_pair_force_balance']:.3g}", flush=True)
    replace_records(updated)
    print(f"{len(updated)} records measured again, {skipped} without their state")


RETRY_FAILED = False
RETRY_UNEQUILIBRATED = False


def done_keys():
    """Samples with records; with --retry-failed, those whose every record carries an error
    (a crash, not a missed criterion) count as not done; with --retry-unequilibrated, those
    with no equilibrated record.  A retry appends new records; the old ones stay in the file and
    the report uses the latest run of each sample, whatever its outcome."""
    records = load_results()
    done = {(r["case"], r["seed"]) for r in records}
    if RETRY_FAILED:
        done &= {(r["case"], r["seed"]) for r in records if not r.get("error")}
    if RETRY_UNEQUILIBRATED:
        done &= {(r["case"], r["seed"]) for r in records if r.get("equilibrated")}
    return done


def interleave(names):
    """Samples in an order that covers every set early: the first seed of every case of every
    set (sets taken in turn), then the second seeds, and so on."""
    per_set = [[(c, seed) for seed_rank in range(8) for c in CASE_SETS[name]()
                for seed in c["seeds"][seed_rank:seed_rank + 1]] for name in names]
    order = []
    for batch in itertools.zip_longest(*per_set):
        order += [item for item in batch if item is not None]
    return order


class SampleLocked(Exception):
    pass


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


def say(line):
    """Print a line in one write: the samples' threads print at the same time."""
    sys.stdout.write(line + "\n")
    sys.stdout.flush()


def run_sets(names, jobs, budget_min, nprocs, reverse=False):
    todo = interleave(names)
    if reverse:
        todo.reverse()
    have = done_keys()
    skipped = [t for t in todo if (t[0]["case"], t[1]) in have]
    todo = [t for t in todo if (t[0]["case"], t[1]) not in have]
    print(f"{len(todo)} samples to run, {len(skipped)} already in {os.path.relpath(RESULTS, ROOT)}",
          flush=True)
    start = time.time()
    state = {"done": 0, "running": set(), "walls": [], "unstarted": 0, "locked": [],
             "interrupted": [], "stopped_before": 0}
    stop = threading.Event()

    def progress():
        while not stop.wait(30):
            report_progress()

    def report_progress():
        el = time.time() - start
        left = (len(todo) - state["done"] - state["unstarted"] - len(state["locked"])
                - len(state["interrupted"]) - state["stopped_before"])
        mean = sum(state["walls"]) / len(state["walls"]) if state["walls"] else None
        eta = f"{mean * (left - len(state['running']) / 2) / jobs / 60:.1f} min" if mean else "?"
        say(f"[{el / 60:6.1f} min] done {state['done']}/{len(todo)}, running "
            f"{len(state['running'])} ({', '.join(sorted(state['running']))}), ETA {eta}")

    def work(item):
        c, seed = item
        if CHILDREN.stop_signal:
            state["stopped_before"] += 1
            return
        if budget_min and time.time() - start > budget_min * 60:
            state["unstarted"] += 1
            return
        tag = f"{c['case']}/s{seed}"
        try:
            lock = lock_sample(sample_folder(c["case"], seed))
        except SampleLocked as e:
            state["locked"].append(tag)
            say(f"  skipped {tag}: {e}")
            return
        try:
            if (c["case"], seed) in done_keys():
                state["unstarted"] += 1  # recorded by another driver since we started
                return
            state["running"].add(tag)
            try:
                recs = sample_records(c, seed, nprocs, lock)
            except Interrupted:
                state["interrupted"].append(tag)
                say(f"  interrupted {tag}: nothing recorded")
                return
            except Exception as e:  # noqa: BLE001 (recorded as a failed sample)
                recs = [dict({k: None for k in KEYS}, case=c["case"], method=c["method"],
                             series=c["series"], phi_I=c["phi_I"], cohesive=c["cohesive"],
                             mu=c["mu"], rolling=c["rolling"], kappa=c["kappa"], N=c["N"],
                             seed=seed, equilibrated=False, error=f"driver: {e}")]
            append_records(recs)
        finally:
            state["running"].discard(tag)
            os.close(lock)
        state["done"] += 1
        state["walls"].append(max(r["wall_s"] or 0 for r in recs))
        eq = ", ".join(f"{r.get('stage')}: phi={r['phi'] if r['phi'] is None else round(r['phi'], 4)}"
                       f" z={r['z'] if r['z'] is None else round(r['z'], 3)} eq={r['equilibrated']}"
                       for r in recs)
        say(f"  finished {tag} in {recs[0]['wall_s']} s: {eq}")
        report_progress()

    t = threading.Thread(target=progress, daemon=True)
    t.start()
    try:
        with signals_forwarded(), ThreadPoolExecutor(max_workers=jobs) as pool:
            try:
                list(pool.map(work, todo))
            except BaseException:
                CHILDREN.stop(signal.SIGKILL)  # no run outlives the driver
                raise
    finally:
        stop.set()
    if state["locked"]:
        print(f"{len(state['locked'])} samples skipped: their run folders are locked by another "
              "driver (or a LAMMPS it left running): run again once it has ended")
    if state["unstarted"]:
        print(f"{state['unstarted']} samples not started here (budget of {budget_min} min "
              "reached, or recorded by another driver): run again to resume")
    print(f"total {(time.time() - start) / 60:.1f} min", flush=True)
    signum = CHILDREN.stop_signal
    if signum:
        print(f"stopped by {signal.Signals(signum).name}: {len(state['interrupted'])} samples "
              f"interrupted and {state['stopped_before']} not started, nothing recorded for "
              "them: run the same command to resume")
        end_as_killed(signum)


def main():
    global RESULTS
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    files = argparse.ArgumentParser(add_help=False)
    files.add_argument("--results", metavar="FILE", default=RESULTS,
                       help="the records (default: $CD_REPRO_RESULTS, else "
                            "docs/reproduction/results.json)")
    files.add_argument("--runs", metavar="DIR", default=runs.RUNS,
                       help="the run folders DIR/<case>/s<seed>/ (default: $CD_REPRO_RUNS, else "
                            "examples/reproduction/out)")
    sub = ap.add_subparsers(dest="cmd", required=True)
    sub.add_parser("list", help="the case sets and their samples")
    r = sub.add_parser("run", parents=[files], help="run case sets")
    r.add_argument("sets", nargs="+", choices=sorted(CASE_SETS))
    r.add_argument("--jobs", type=int, default=max(1, (os.cpu_count() or 1)),
                   help="samples run at once (single-rank LAMMPS each; default: cores)")
    r.add_argument("--nprocs", type=int, default=1, help="MPI ranks per sample")
    r.add_argument("--budget-min", type=float, default=None,
                   help="start no new sample after this many minutes")
    r.add_argument("--retry-failed", action="store_true",
                   help="run again samples whose records all carry an error")
    r.add_argument("--retry-unequilibrated", action="store_true",
                   help="run again samples none of whose records met the criterion (e.g. after "
                        "a change of the settling protocol)")
    r.add_argument("--reverse", action="store_true",
                   help="take the samples in reverse order (a second driver on the same sets)")
    ra = sub.add_parser("reanalyse", parents=[files],
                        help="measure the written states again (no LAMMPS run)")
    ra.add_argument("--only-missing", action="store_true",
                    help="only records that lack measurements added since they were made")
    sub.add_parser("report", parents=[files],
                   help="write docs/reproduction/README.md from results.json")
    a = ap.parse_args()
    if a.cmd != "list":
        RESULTS = os.path.abspath(a.results)
        runs.RUNS = os.path.abspath(a.runs)
    try:
        command(a)
    except ResultsError as e:
        sys.exit(f"driver.py {a.cmd}: {e}; nothing was run or written")


def command(a):
    if a.cmd == "list":
        for name, make in CASE_SETS.items():
            cs = make()
            print(f"{name}: {sum(len(c['seeds']) for c in cs)} samples")
            for c in cs:
                print(f"   {c['case']} seeds {c['seeds']} max_steps/stage {c['max_steps']}")
    elif a.cmd == "run":
        if "LMP" not in os.environ:
            sys.exit("source build/env.sh first (LMP is not set)")
        global RETRY_FAILED, RETRY_UNEQUILIBRATED
        RETRY_FAILED = a.retry_failed
        RETRY_UNEQUILIBRATED = a.retry_unequilibrated
        run_sets(a.sets, a.jobs, a.budget_min, a.nprocs, a.reverse)
    elif a.cmd == "reanalyse":
        try:
            with signals_forwarded():
                reanalyse(a.only_missing)
        except Interrupted:
            print(f"stopped by {signal.Signals(CHILDREN.stop_signal).name}: no record changed")
            end_as_killed(CHILDREN.stop_signal)
    else:
        import report
        report.write_report(load_results())


if __name__ == "__main__":
    main()
