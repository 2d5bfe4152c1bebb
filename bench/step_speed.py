#!/usr/bin/python3
"""Whole time steps, side by side in one run: the examples' scenes run for a fixed number of
steps (method 1 from Phi_I = 0.13, and a loose cohesive aggregate freed at P* = 0 as in
method 2 and series A), at 1 and 2 MPI ranks, with LAMMPS's timer breakdown (Pair, Neigh,
Comm, Output, Modify, Other).  Prints the whole step per disk, the ratio whole step / Pair,
and the 2-rank efficiency t1 / (2 t2).

Each case runs the examples' own scripts (examples/method1/in.method1 and, for the aggregate,
scene.lmp + fix pr/baro aniso 0 + monitor.lmp + equilibrate.lmp: method 2's P0 stage) for
--steps steps, far fewer than equilibrium takes, so fix halt never ends a run early (checked).
With --baseline DIR (a source tree with its plugin built in DIR/build, e.g. main exported by
`git archive`), each case also runs DIR's scripts and plugin, interleaved with this tree's:
before and after under the same load.  Times are the best of --repeat runs, because other work
on the machine only ever adds time.

    source build/env.sh && /usr/bin/python3 bench/step_speed.py [--n 1400,5600] [--steps 20000]
        [--baseline /tmp/cd-main] [--repeat 3] [--markdown] [--newton on,off]
        [--transport default,eager] [--whole-run 5600] [--by-latency 30]

--newton on,off runs the multi-rank cases with the pair's newton flag on (forces of pairs across
ranks computed once and sent back) and off (computed on both ranks, no reverse communication;
examples/common/scene.lmp's -var newton, which a --baseline tree older than it ignores).

--transport default,eager runs the multi-rank cases with Open MPI's default shared-memory
transport and with its eager limit raised to 64 KiB (TRANSPORTS below; bench/README.md says why).

With --whole-run N, instead: one method-1 sample of N disks (--sample-vars) run to equilibrium
on each of --ranks and --transport: its wall time, steps and time per step, and the 2-rank
efficiency of whole runs, per step (the trajectories on 1 and 2 ranks part after a while, so
they take different numbers of steps).  With --whole-run N --series-a norr|rr, one series-A
sample of N disks instead (SERIES_A below, seed 1, through its three stages).

With --equilibrium, instead: one method-1 sample run to equilibrium by each tree (N = 1400,
Phi_I = 0.13, kappa = 1e4, mu = 0.15, no rolling resistance by default; --sample-vars to
change), its wall time, steps and EQUILIBRIUM line (Phi, z, the criteria) side by side; with
--series-a norr|rr too, one series-A sample (SERIES_A below, N = 1400, seed 1, in.method2's
command line from cohesive_disk.scene: aggregation, P* = 0 and P* = 0.01 with their settling),
its three stages side by side.

Before and after each run on more than one rank, cd-bench-core-latency (built beside the
plugin, build/bin) times a cache line's round trip between CPUs 0 and 1: on a virtual machine the
host may run the two ranks' CPUs close together (a short round trip) or far apart (several times
longer), and it moves them at will; the message times of every 2-rank run follow (bench/README.md).
The tables print it as "core RTT ns" (before/after).  With --by-latency K, instead: the loose
aggregate of the first --n on 2 ranks, K runs of --steps steps, each with the round trip before
and after, grouped by it (both below --near-ns: "near"; both above: "far"; else "moved").
With --mpi-calls-every S, the runs on more than one rank go under libcd-mpi-calls.so
(bench/mpi_calls.cpp) with its time series every S seconds, kept as mpi_calls.txt in the run's
folder: how the message times moved during a long run.

The I-states and the aggregates are built once and cached in bench/out/ (the aggregate: the
I-state at Phi_I = 0.36 with Maxwell velocities of quadratic mean 9.48 V*, 50000 steps in the
fixed cell with this tree's scene).
"""
import argparse
import os
import re
import subprocess
import sys
import time

import numpy as np

import harness
from cohesive_disk.istate import make_istate, maxwell_velocities, write_data
from cohesive_disk.log import equilibrium_lines, timer_breakdowns
from cohesive_disk.method_sample import VSTAR  # V* = sqrt(F0 D0)
# a round trip between the CPUs at or below this is "near" (--by-latency)
NEAR_NS = 220.0
SECTIONS = ("Pair", "Neigh", "Comm", "Output", "Modify", "Other")

# MPI transport settings (environment of mpirun; None: unset) of --transport.  "default": Open
# MPI's own (the variable unset, whatever build/env.sh set); "eager": its shared-memory btl
# copies messages of up to 64 KiB eagerly instead of switching to its rendezvous and single-copy
# (CMA) protocol above 4 KiB, which costs about 4.5 us more per message on this machine
# (cd-bench-mpi-exchange): the ghost messages of N >= 5600 cross it.  build/env.sh sets the
# eager one unless the variable is already set.
EAGER_LIMIT = "OMPI_MCA_btl_vader_eager_limit"
TRANSPORTS = {"default": {EAGER_LIMIT: None}, "eager": {EAGER_LIMIT: "65536"}}

# method 2's P0 stage from a given state: the cell freed at zero stress
LOOSE_AT_ZERO_STRESS = """variable root getenv COHESIVE_DISK_ROOT
variable cdPlugin getenv COHESIVE_DISK_PLUGIN
variable kappa index 1e4
variable mu index 0.5
variable mur index 0.005
variable cohesion index 1
variable thermo_every index 5000
include ${root}/examples/common/scene.lmp
fix baro all pr/baro aniso 0.0
variable baro string baro
include ${root}/examples/common/monitor.lmp
thermo ${thermo_every}
variable stage string P0
include ${root}/examples/common/equilibrate.lmp
"""

# aggregation in the fixed cell, to build the aggregate (method 2's first stage, cut short)
AGGREGATE = """variable root getenv COHESIVE_DISK_ROOT
variable cdPlugin getenv COHESIVE_DISK_PLUGIN
variable kappa index 1e4
variable mu index 0.5
variable mur index 0.005
variable cohesion index 1
include ${root}/examples/common/scene.lmp
thermo 10000
run ${steps}
write_data ${result}
"""


class Tree:
    """A source tree (its examples' scripts) and the plugin built from it."""

    def __init__(self, label, root, plugin, mpi_calls_every=None):
        self.label, self.root, self.plugin = label, root, plugin
        self.mpi_calls_every = mpi_calls_every

    def lammps(self, args, cwd, nprocs=1, transport="default"):
        """The log of `$LMP ARGS` run in cwd with this tree's scripts and plugin, on `nprocs`
        ranks with the MPI `transport`; with mpi_calls_every, the multi-rank runs go under
        libcd-mpi-calls.so and its output is kept as cwd/mpi_calls.txt."""
        env = dict(TRANSPORTS[transport], COHESIVE_DISK_ROOT=self.root,
                   COHESIVE_DISK_PLUGIN=self.plugin)
        calls = []
        if nprocs > 1 and self.mpi_calls_every:
            # libcd-mpi-calls.so's time series of the run (bench/mpi_calls.cpp)
            env["CD_MPI_CALLS_EVERY"] = str(self.mpi_calls_every)
            calls = ["-x", f"LD_PRELOAD={mpi_calls_library()}", "-x", "CD_MPI_CALLS_EVERY"]
        log, proc = harness.lammps(args, cwd, nprocs, env, mpirun_options=calls,
                                   label=self.label)
        if calls:
            with open(os.path.join(cwd, "mpi_calls.txt"), "w") as fh:
                fh.write(proc.stderr)
        return log


def core_round_trip():
    """ns per round trip of a cache line between CPUs 0 and 1 (cd-bench-core-latency, in build/bin
    beside the plugin), or None where it is not built or cannot pin."""
    probe = harness.probe("cd-bench-core-latency")
    if probe is None:
        return None
    proc = subprocess.run([probe], capture_output=True, text=True)
    return float(proc.stdout.split()[0]) if proc.returncode == 0 else None


def mpi_calls_library():
    path = harness.probe("libcd-mpi-calls.so", "lib")
    if path is None:
        sys.exit(f"--mpi-calls-every: libcd-mpi-calls.so is not built (configure with "
                 f"{harness.PROBES_OPTION})")
    return path


def send_time_series(path):
    """Rank 0's microseconds per MPI_Send in each interval of libcd-mpi-calls.so's time series
    (the file of a run made with --mpi-calls-every)."""
    with open(path) as fh:
        return [float(m.group(1)) for m in re.finditer(
            r"^cd-mpi-calls-every rank 0 t\s+\S+ s Send\s+\d+ calls\s+(\S+) us/call", fh.read(),
            re.M)]


def with_round_trips(nprocs, run):
    """run()'s result and the CPUs' round trips (core_round_trip()) just before and after it, on
    more than one rank; (None, None) on one."""
    if nprocs == 1:
        return run(), (None, None)
    before = core_round_trip()
    result = run()
    return result, (before, core_round_trip())


def round_trips_text(before, after):
    if before is None or after is None:
        return ""
    return f"{before:.0f}/{after:.0f}"


def write_script(path, text):
    with open(path, "w") as fh:
        fh.write(text)
    return path


def build_states(n, out, tree):
    """{case: data file}: the method-1 I-state and the loose aggregate of n disks."""
    istate = os.path.join(out, f"istate_m1_{n}.data")
    if not os.path.exists(istate):
        pos, diam, side = make_istate(n, 0.13, 1)
        write_data(istate, pos, diam, side)
    loose = os.path.join(out, f"aggregate_{n}.data")
    if not os.path.exists(loose):
        print(f"building a loose aggregate of {n} disks (cached in {loose}) ...", flush=True)
        pos, diam, side = make_istate(n, 0.36, 2)
        vel = maxwell_velocities(diam, 9.48 * VSTAR, np.random.default_rng([2, 2]))
        start = os.path.join(out, f"istate_v0_{n}.data")
        write_data(start, pos, diam, side, velocities=vel)
        cwd = os.path.join(out, "build")
        script = write_script(os.path.join(out, "in.aggregate"), AGGREGATE)
        tree.lammps(["-in", script, "-var", "data", start, "-var", "steps", "50000",
                     "-var", "result", loose], cwd)
    return {f"method1 N={n}": ("method1", istate), f"aggregate P*=0 N={n}": ("loose", loose)}


def run_case(tree, kind, data, steps, nprocs, cwd, newton="on", transport="default"):
    os.makedirs(cwd, exist_ok=True)
    common = ["-var", "data", data, "-var", "max_steps", str(steps), "-var", "thermo_every", "5000",
              "-var", "newton", newton]
    if kind == "method1":
        args = ["-in", os.path.join(tree.root, "examples/method1/in.method1"),
                "-var", "out", os.path.join(cwd, "m1")] + common
    else:
        args = ["-in", write_script(os.path.join(cwd, "in.loose"), LOOSE_AT_ZERO_STRESS)] + common
    log, round_trips = with_round_trips(nprocs, lambda: tree.lammps(args, cwd, nprocs, transport))
    run = max(timer_breakdowns(log), key=lambda r: r["steps"])    # the equilibration run
    run["round_trips"] = round_trips
    if run["steps"] != steps:
        sys.exit(f"{tree.label} {kind}: the run stopped after {run['steps']} of {steps} steps "
                 f"(fix halt): use fewer --steps")
    return run


def damped_runs(log, runs):
    """The runs of `runs` (timer_breakdowns of `log`, in order) made under the settling
    damping (fix cdSettle of examples/common/settle.lmp, whatever its style)."""
    starts = [m.start() for m in re.finditer(r"^Loop time of ", log, re.M)]
    damped = [m.start() for m in re.finditer(r"^\s*fix cdSettle all ", log, re.M)]
    undamped = [m.start() for m in re.finditer(r"^\s*unfix cdSettle", log, re.M)]
    out = []
    for run, start in zip(runs, starts):
        last_fix = max([d for d in damped if d < start], default=-1)
        last_unfix = max([u for u in undamped if u < start], default=-1)
        if last_fix > last_unfix:
            out.append(run)
    return out


def run_totals(runs):
    """Loop time, steps and {section: time} summed over the runs of a log (timer_breakdowns)."""
    return (sum(r["loop"] for r in runs), sum(r["steps"] for r in runs),
            {k: sum(r["sections"].get(k, 0.0) for r in runs) for k in SECTIONS})


def time_to_equilibrium(trees, script_args, stages, state, cwd, title):
    """Each tree runs its copy of an example to equilibrium: script_args(tree, run_dir) is the
    LAMMPS arguments (-in and -var), stages the EQUILIBRIUM lines to compare, state the state
    file (in run_dir) compared byte for byte."""
    print(f"\n{title}:")
    results, walls = {}, {}
    for tree in trees:
        run_dir = os.path.join(cwd, tree.label.replace(" ", "_"))
        os.makedirs(run_dir, exist_ok=True)
        start = time.perf_counter()
        log = tree.lammps(script_args(tree, run_dir), run_dir)
        wall = time.perf_counter() - start
        lines = equilibrium_lines(log)
        runs = timer_breakdowns(log)
        loop, _, sec = run_totals(runs)
        pair, modify = sec["Pair"], sec["Modify"]
        damped = sum(r["steps"] for r in damped_runs(log, runs))
        results[tree.label] = [lines[s] for s in stages]
        walls[tree.label] = loop
        print(f"  {tree.label:10s} wall {wall:7.1f} s (runs {loop:7.1f} s: Pair {pair:.1f} s, "
              f"Modify {modify:.1f} s, whole/Pair {loop / pair:.2f}), {damped} damped steps")
        for stage, eq in zip(stages, results[tree.label]):
            print(f"    {stage:8s} steps {eq['step']}  phi {eq['phi']!r}  z {eq['z']!r}  "
                  f"equilibrated {eq['eq']}  criteria {eq['criteria']}")
    if len(results) == 2:
        (la, wa), (lb, wb) = walls.items()
        print(f"  speed-up of the runs ({lb} against {la}): {wa / wb:.2f}")
        a, b = results.values()
        same = all(x[k] == y[k] for x, y in zip(a, b) for k in ("step", "phi", "z", "criteria"))
        print(f"  same EQUILIBRIUM lines (step, phi to 8 digits, z, criteria): {same}")
        states = []
        for tree in trees:
            with open(os.path.join(cwd, tree.label.replace(" ", "_"), state), "rb") as fh:
                states.append(fh.read())
        print(f"  same final state file (positions, velocities, forces to 17 digits): "
              f"{states[0] == states[1]}")


def whole_runs(tree, script_args, stage, ranks, transports, cwd, title):
    """One sample to equilibrium (script_args(tree, run_dir): its command line; `stage`: the
    EQUILIBRIUM line that ends it) at each number of ranks and transport: wall time, steps,
    time per step and the efficiency t1/(p tp) per step against the first rank count."""
    print(f"\n{title}:")
    serial = None
    for nprocs in ranks:
        for transport in (["default"] if nprocs == 1 else transports):
            run_dir = os.path.join(cwd, f"np{nprocs}_{transport}")
            start = time.perf_counter()
            log, round_trips = with_round_trips(
                nprocs, lambda: tree.lammps(script_args(tree, run_dir), run_dir, nprocs, transport))
            wall = time.perf_counter() - start
            rtt = round_trips_text(*round_trips)
            series = ""
            if nprocs > 1 and tree.mpi_calls_every:
                sends = send_time_series(os.path.join(run_dir, "mpi_calls.txt"))
                if sends:
                    q = np.percentile(sends, [10, 50, 90])
                    series = (f"; MPI_Send per {tree.mpi_calls_every:g} s interval (rank 0): "
                              f"p10 {q[0]:.2f}, median {q[1]:.2f}, p90 {q[2]:.2f} us/call over "
                              f"{len(sends)} intervals")
            loop, steps, sec = run_totals(timer_breakdowns(log))
            eq = equilibrium_lines(log)[stage]
            per_step = loop / steps
            if serial is None:
                serial = (nprocs, per_step)
            eff = serial[0] * serial[1] / (nprocs * per_step)
            print(f"  {nprocs} rank(s), {transport:7s}: wall {wall:7.1f} s, runs {loop:7.1f} s, "
                  f"{steps} steps, {1e6 * per_step:.1f} us/step, whole/Pair "
                  f"{loop / sec['Pair']:.2f}, Comm {100 * sec['Comm'] / loop:.1f} %, "
                  f"Modify {100 * sec['Modify'] / loop:.1f} %, "
                  f"efficiency per step {eff:.2f}; {stage} phi {eq['phi']!r} z {eq['z']!r} "
                  f"equilibrated {eq['eq']}" + (f"; core RTT {rtt} ns" if rtt else "") + series,
                  flush=True)


def by_latency(tree, data, steps, repeats, near_ns, transport, cwd, title):
    """The loose aggregate on 2 ranks, `repeats` runs of `steps` steps, grouped by the CPUs'
    round trip before and after each run (near: both <= near_ns; far: both above; moved)."""
    print(f"\n{title}:")
    groups = {"near": [], "far": [], "moved": []}
    for k in range(repeats):
        run = run_case(tree, "loose", data, steps, 2, cwd, "on", transport)
        before, after = run["round_trips"]
        if before is None or after is None:
            sys.exit("--by-latency needs build/bin/cd-bench-core-latency (built with the plugin)")
        group = "near" if max(before, after) <= near_ns else \
            "far" if min(before, after) > near_ns else "moved"
        per_step = {s: 1e6 * run["sections"].get(s, 0.0) / steps for s in SECTIONS}
        row = dict(step=1e6 * run["loop"] / steps, ratio=run["loop"] / run["sections"]["Pair"],
                   **per_step)
        groups[group].append(row)
        print(f"  run {k + 1:3d}: core RTT {before:6.1f}/{after:6.1f} ns ({group:5s}) "
              f"{row['step']:6.2f} us/step: Pair {row['Pair']:5.2f}, Comm {row['Comm']:5.2f}, "
              f"Modify {row['Modify']:5.2f}, Other {row['Other']:5.2f}; whole/Pair "
              f"{row['ratio']:.3f}", flush=True)
    print(f"  medians per group (near: core RTT <= {near_ns:.0f} ns before and after):")
    for group, rows in groups.items():
        if not rows:
            print(f"    {group:5s}: no run")
            continue
        med = {key: float(np.median([r[key] for r in rows])) for key in rows[0]}
        ratios = [r["ratio"] for r in rows]
        print(f"    {group:5s}: {len(rows):3d} runs, {med['step']:6.2f} us/step, Pair "
              f"{med['Pair']:5.2f}, Comm {med['Comm']:5.2f}, Modify {med['Modify']:5.2f}, Other "
              f"{med['Other']:5.2f} us; whole/Pair {med['ratio']:.3f} "
              f"({min(ratios):.3f}-{max(ratios):.3f})")


def method1_args(data, variables):
    """script_args of examples/method1/in.method1 on `data` with -var pairs `variables`."""
    return lambda tree, run_dir: (["-in", os.path.join(tree.root, "examples/method1/in.method1"),
                                   "-var", "data", data, "-var", "out",
                                   os.path.join(run_dir, "m1")] + variables)


# The series-A sample the benchmark times (the paper study's seriesA_k1e5 case, seed 1):
# method 2 from Phi_I = 0.36 with Maxwell velocities of quadratic mean 9.48 V*, kappa = 1e5,
# mu = 0.5, aggregation at the same kappa, the settling of examples/common/equilibrate.lmp
# (caps counted at kappa = 1e4, dt = tau/50, scaled to the sample's time step).
SERIES_A = dict(phi_I=0.36, v0=9.48, kappa=1e5, mu=0.5, mur_rr=0.005, max_steps=4700000,
                ramp_time=100.0)
SETTLE_AT_1E4 = dict(settle_damping=1.0, settle_steps=100000, settle_check_steps=20000,
                     settle_cycles=4)


def series_a_args(out, rolling, n=1400):
    """(name, script_args) of one series-A sample of n disks, seed 1 (SERIES_A: its I-state and
    in.method2's command line from cohesive_disk.scene) with each tree's
    examples/method2/in.method2."""
    from cohesive_disk.scene import method2_command, step_scale
    c = SERIES_A
    pos, diam, side = make_istate(n, c["phi_I"], 1)
    vel = maxwell_velocities(diam, c["v0"] * VSTAR, np.random.default_rng([1, 2]))
    name = f"seriesA_k1e5_N{n}_{'rr' if rolling else 'norr'}"
    data = os.path.join(out, f"istate_{name}.data")
    write_data(data, pos, diam, side, velocities=vel)
    scale = step_scale(c["kappa"])
    settle = {k: (v if k in ("settle_damping", "settle_cycles") else int(round(v * scale)))
              for k, v in SETTLE_AT_1E4.items()}

    def script_args(tree, run_dir):
        command = method2_command(
            examples=os.path.join(tree.root, "examples"), lmp="lmp", data=data,
            out=os.path.join(run_dir, "s"), kappa=c["kappa"], mu=c["mu"],
            mur=c["mur_rr"] if rolling else 0.0, cohesive=True, max_steps=c["max_steps"],
            settle=settle, kappa_agg=c["kappa"], ramp_time=c["ramp_time"], stop_unaggregated=1)
        args, k = [], 1
        while k < len(command):                         # drop lmp itself, -log and -screen
            if command[k] in ("-log", "-screen"):
                k += 2
                continue
            args.append(command[k])
            k += 1
        return args
    return name, script_args


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--n", default="1400,5600", help="numbers of disks")
    ap.add_argument("--steps", type=int, default=20000)
    ap.add_argument("--ranks", default="1,2")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--baseline", help="source tree whose build/cohesivediskplugin.so to compare")
    ap.add_argument("--newton", default="on",
                    help="pair newton settings of the multi-rank runs, e.g. on,off (1 rank: on)")
    ap.add_argument("--transport", default="default",
                    help="MPI transport settings of the multi-rank runs: default and/or eager "
                         f"({' '.join(f'{k}={v}' for k, v in TRANSPORTS['eager'].items())}), "
                         "e.g. default,eager")
    ap.add_argument("--markdown", action="store_true", help="also print the table in markdown")
    ap.add_argument("--equilibrium", action="store_true",
                    help="time one method-1 sample to equilibrium instead")
    ap.add_argument("--sample-vars", default="kappa 1e4 mu 0.15 mur 0",
                    help="-var pairs of the method-1 sample (default: %(default)s)")
    ap.add_argument("--whole-run", type=int, metavar="N",
                    help="time one method-1 sample of N disks to equilibrium on each of --ranks "
                         "and --transport instead")
    ap.add_argument("--series-a", choices=("norr", "rr"),
                    help="with --equilibrium or --whole-run: one series-A sample at kappa = 1e5 "
                         "(N = 1400, or N of --whole-run; seed 1; without or with rolling "
                         "resistance) instead of the method-1 one")
    ap.add_argument("--by-latency", type=int, metavar="K",
                    help="K runs of the loose aggregate (first --n) on 2 ranks, grouped by the "
                         "CPUs' round trip before and after each (first --transport)")
    ap.add_argument("--mpi-calls-every", type=float, metavar="S",
                    help="multi-rank runs under libcd-mpi-calls.so with its time series every S "
                         "seconds (mpi_calls.txt in the run's folder; --whole-run prints rank 0's "
                         "MPI_Send times per interval)")
    ap.add_argument("--near-ns", type=float, default=NEAR_NS,
                    help="with --by-latency: the largest round trip called near (ns)")
    args = ap.parse_args()
    harness.environment()
    if args.by_latency and harness.probe("cd-bench-core-latency") is None:
        sys.exit(f"--by-latency: cd-bench-core-latency is not built (configure with "
                 f"{harness.PROBES_OPTION})")
    if core_round_trip() is None:
        print("core RTT ns: not measured (cd-bench-core-latency is built with "
              f"{harness.PROBES_OPTION})", flush=True)
    this = Tree("this tree", os.environ["COHESIVE_DISK_ROOT"], os.environ["COHESIVE_DISK_PLUGIN"],
                args.mpi_calls_every)
    trees = [this]
    if args.baseline:
        base = os.path.abspath(args.baseline)
        trees.insert(0, Tree("baseline", base, os.path.join(base, "build", "cohesivediskplugin.so")))
    out = harness.out_folder()
    words = args.sample_vars.split()
    variables = [w for k in range(0, len(words), 2) for w in ("-var", words[k], words[k + 1])]
    transports = args.transport.split(",")
    if any(t not in TRANSPORTS for t in transports):
        sys.exit(f"--transport: {' and/or '.join(TRANSPORTS)}, got {args.transport}")
    if args.by_latency:
        n = int(args.n.split(",")[0])
        data = build_states(n, out, this)[f"aggregate P*=0 N={n}"][1]
        by_latency(this, data, args.steps, args.by_latency, args.near_ns, transports[0],
                   os.path.join(out, "latency_runs"),
                   f"loose aggregate, N = {n}, 2 ranks, {args.steps} steps, transport "
                   f"{transports[0]}, grouped by the CPUs' round trip")
        return
    if args.whole_run:
        ranks = [int(r) for r in args.ranks.split(",")]
        if args.series_a:
            name, script_args = series_a_args(out, args.series_a == "rr", args.whole_run)
            whole_runs(this, script_args, "P001", ranks, transports,
                       os.path.join(out, f"whole_runs_{name}"),
                       f"series A to equilibrium ({name}, seed 1: aggregation, P* = 0, "
                       "P* = 0.01)")
            return
        data = build_states(args.whole_run, out, this)[f"method1 N={args.whole_run}"][1]
        whole_runs(this, method1_args(data, variables), "METHOD1", ranks, transports,
                   os.path.join(out, f"whole_runs_{args.whole_run}"),
                   f"method 1 to equilibrium, N = {args.whole_run} ({' '.join(variables)})")
        return
    if args.equilibrium:
        if args.series_a:
            name, script_args = series_a_args(out, args.series_a == "rr")
            time_to_equilibrium(trees, script_args, ["AGGREGATE", "P0", "P001"], "s_p001.atoms",
                                os.path.join(out, "equilibrium_runs_" + name),
                                f"series A to equilibrium ({name}, seed 1)")
            return
        data = build_states(1400, out, this)["method1 N=1400"][1]
        time_to_equilibrium(trees, method1_args(data, variables), ["METHOD1"], "m1.atoms",
                            os.path.join(out, "equilibrium_runs"),
                            f"method 1 to equilibrium ({' '.join(variables)})")
        return
    cases = {}
    for n in [int(v) for v in args.n.split(",")]:
        cases.update(build_states(n, out, this))
    ranks = [int(r) for r in args.ranks.split(",")]

    newtons = args.newton.split(",")
    if any(flag not in ("on", "off") for flag in newtons):
        sys.exit(f"--newton: on and/or off, got {args.newton}")
    # (ranks, newton, transport) of the runs: one rank needs no reverse communication (newton
    # on only) and sends no message (the default transport only)
    layouts = [(p, flag, t) for p in ranks for flag in (["on"] if p == 1 else newtons)
               for t in (["default"] if p == 1 else transports)]
    best = {}
    for _ in range(args.repeat):
        for case, (kind, data) in cases.items():
            for nprocs, flag, transport in layouts:
                for tree in trees:
                    run = run_case(tree, kind, data, args.steps, nprocs,
                                   os.path.join(out, "step_runs", kind), flag, transport)
                    key = (case, nprocs, flag, transport, tree.label)
                    if key not in best or run["loop"] < best[key]["loop"]:
                        best[key] = run

    header = ["case", "ranks", "newton", "transport", "tree", "ns/disk-step"] + \
             [f"{s} %" for s in SECTIONS] + ["whole/Pair", "2-rank eff", "speed-up", "core RTT ns"]
    rows = []
    for case in cases:
        for nprocs, flag, transport in layouts:
            for tree in trees:
                run = best[(case, nprocs, flag, transport, tree.label)]
                loop, sec = run["loop"], run["sections"]
                serial = best.get((case, 1, "on", "default", tree.label))
                eff = serial["loop"] / (nprocs * loop) if serial and nprocs > 1 else None
                speedup = None
                if args.baseline and tree is this:
                    speedup = best[(case, nprocs, flag, transport, "baseline")]["loop"] / loop
                rows.append([case, str(nprocs), flag, transport, tree.label,
                             f"{1e9 * loop * nprocs / (run['atoms'] * run['steps']):.1f}"] +
                            [f"{100 * sec.get(s, 0.0) / loop:.1f}" for s in SECTIONS] +
                            [f"{loop / sec['Pair']:.2f}", f"{eff:.2f}" if eff else "",
                             f"{speedup:.2f}" if speedup else "",
                             round_trips_text(*run["round_trips"])])
    print(f"\nwhole runs of {args.steps} steps, best of {args.repeat} "
          "(ns/disk-step: wall time x ranks / (disks x steps); whole/Pair: loop time / pair time; "
          "2-rank eff: t1 / (2 t2); speed-up: baseline / this tree)")
    widths = [max(len(r[k]) for r in rows + [header]) for k in range(len(header))]
    for r in [header] + rows:
        print("  ".join(v.ljust(w) for v, w in zip(r, widths)))
    if args.markdown:
        print("\n| " + " | ".join(header) + " |\n|" + "---|" * len(header))
        for r in rows:
            print("| " + " | ".join(r) + " |")


if __name__ == "__main__":
    main()
