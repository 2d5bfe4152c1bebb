"""Reproduction driver: run a named set of the paper's cases, analyse each equilibrium state
with cd-forces, cd-rigidity and cd-structure, and append one record per sample (and per
pressure stage of method 2) to docs/reproduction/results.json.

    source build/env.sh
    /usr/bin/python3 examples/reproduction/driver.py list
    /usr/bin/python3 examples/reproduction/driver.py run method1 seriesB --jobs 2 --budget-min 55
    /usr/bin/python3 examples/reproduction/driver.py report          # docs/reproduction/README.md

(examples/reproduction/driver.py is `python3 -m cohesive_disk.reproduction`: this module.)
Files: the records are docs/reproduction/results.json, or --results FILE, or $CD_REPRO_RESULTS;
the runs (LAMMPS logs, states) go to examples/reproduction/out/<case>/s<seed>/, or to
--runs DIR, or to $CD_REPRO_RUNS (an option wins over its variable; the tests use both).

Resumable: a sample whose records are already in results.json is skipped, so an interrupted
driver is simply started again.  SIGINT (Ctrl-C) and SIGTERM are forwarded to the LAMMPS and
post-processor runs (each in its own process group; what is left of them is killed when they
or the driver end, a second signal kills them at once), and a sample they interrupt is not
recorded at all: an interrupted run is no outcome of the sample (unlike a crash or a missed
criterion); the next run continues an interrupted method-2 sample from the last stage restart
its folder holds (in.method2 writes one after the aggregation and after P* = 0), any other
sample from its I-state.  Run folders do not outlive the machine: `driver.py checkpoint` packs
those of unfinished method-2 samples into docs/reproduction/checkpoints/ (commit them), and
`driver.py restore` unpacks them on the next machine before `run`.  Each run folder is locked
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
import os
import signal
import sys

from . import checkpoints, folders, presets, report, tradeoff
from .cases import CASE_SETS
from .measure import reanalyse
from .processes import CHILDREN, Interrupted, end_as_killed, signals_forwarded
from .records import Records, ResultsError, by_sample
from .run import CAPPED_AGGREGATION, ended_unaggregated, resume_stage
from .schedule import run_sets


def case_set(name):
    """An optional list of case sets (status, checkpoint): a name of CASE_SETS.  (argparse's
    choices= would refuse the empty list of a `nargs="*"` positional in Python 3.11.)"""
    if name not in CASE_SETS:
        raise argparse.ArgumentTypeError(f"'{name}' is not a case set (driver.py list names "
                                         "them)")
    return name


def seed_list(text):
    """--seeds: a comma-separated list of positive integers."""
    try:
        seeds = {int(s) for s in text.split(",")}
    except ValueError:
        seeds = set()
    if not seeds or min(seeds) < 1:
        raise argparse.ArgumentTypeError(f"'{text}' is not a comma-separated list of seeds "
                                         "(positive integers)")
    return seeds


def parser(prog):
    """The driver's argparse parser (commands list, run, reanalyse, report, ...), named `prog`."""
    ap = argparse.ArgumentParser(prog=prog, description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    files = argparse.ArgumentParser(add_help=False)
    files.add_argument("--results", metavar="FILE", default=folders.RESULTS,
                       help="the records (default: $CD_REPRO_RESULTS, else "
                            "docs/reproduction/results.json)")
    files.add_argument("--runs", metavar="DIR", default=folders.RUNS,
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
    r.add_argument("--seeds", type=seed_list, default=None, metavar="S[,S...]",
                   help="only these seeds of each case (e.g. 1 to finish one seed first)")
    r.add_argument("--reverse", action="store_true",
                   help="take the samples in reverse order (a second driver on the same sets)")
    ck = sub.add_parser("checkpoint", parents=[files],
                        help="pack the run folders of unfinished method-2 samples (interrupted, "
                             "or capped aggregations) into checkpoints that outlive the machine")
    ck.add_argument("sets", nargs="*", type=case_set, metavar="SET",
                    help="case sets (default: all)")
    ck.add_argument("--to", metavar="DIR", default=folders.CHECKPOINTS,
                    help="default: docs/reproduction/checkpoints")
    rs = sub.add_parser("restore", parents=[files],
                        help="unpack the checkpoints into the run folders (a sample whose "
                             "folder already holds a log is left alone)")
    rs.add_argument("--from", dest="frm", metavar="DIR", default=folders.CHECKPOINTS,
                    help="default: docs/reproduction/checkpoints")
    ra = sub.add_parser("reanalyse", parents=[files],
                        help="measure the written states again (no LAMMPS run)")
    ra.add_argument("--only-missing", action="store_true",
                    help="only records that lack measurements added since they were made")
    st = sub.add_parser("status", parents=[files],
                        help="what is left to run of case sets: per set, its samples with and "
                             "without records, and how they ended")
    st.add_argument("sets", nargs="*", type=case_set, metavar="SET",
                    help="the sets (default: all)")
    sub.add_parser("report", parents=[files],
                   help="write docs/reproduction/README.md from results.json")
    sub.add_parser("tradeoff", parents=[files],
                   help="write docs/tradeoff.md and the examples' presets from the records of the "
                        "trade_* sets")
    return ap


def main(argv=None, prog="driver.py"):
    """Run the driver's command line `argv` (sys.argv if None); a bad records file exits 1."""
    a = parser(prog).parse_args(argv)
    try:
        command(a)
    except ResultsError as e:
        sys.exit(f"{prog} {a.cmd}: {e}; nothing was run or written")


def sample_outcome(sample_records):
    """How a sample's latest run ended, from its records (all its records, in order; the
    latest of each stage)."""
    if not sample_records:
        return "not run"
    last_run = list({r.get("stage"): r for r in sample_records}.values())
    errors = [str(r.get("error") or "") for r in last_run if r.get("error")]
    if errors and all(e.startswith(CAPPED_AGGREGATION) for e in errors):
        return "capped aggregation (--retry-failed aggregates on)"
    if last_run and not errors and all(ended_unaggregated(r) for r in last_run):
        return ("aggregation ended by the old lower bound, several aggregates "
                "(--retry-unequilibrated aggregates on)")
    if errors:
        return "error: " + errors[0][:60]
    if all(r.get("equilibrated") for r in last_run):
        return "equilibrated"
    return "not equilibrated"


def status(records, sets, runs=None):
    """A text: per case set, its samples by outcome (sample_outcome), and those not run, with
    whether their run folder holds a restart to continue from (in.method2's stages)."""
    of_sample = by_sample(records)
    lines = []
    for name in sets:
        outcomes = {}
        for c in CASE_SETS[name]():
            for seed in c["seeds"]:
                outcome = sample_outcome(of_sample.get((c["case"], seed), []))
                if outcome == "not run" and runs is not None and c["method"] == 2:
                    stage = resume_stage(c, runs.sample(c["case"], seed))
                    if stage:
                        outcome = f"interrupted (continues from {stage})"
                outcomes.setdefault(outcome, []).append(f"{c['case']}/s{seed}")
        total = sum(len(v) for v in outcomes.values())
        done = len(outcomes.get("equilibrated", []))
        lines.append(f"{name}: {done} of {total} samples equilibrated")
        for outcome, samples in sorted(outcomes.items()):
            if outcome != "equilibrated":
                lines.append(f"  {outcome}: {len(samples)}: " + ", ".join(samples))
    return "\n".join(lines)


def command(a):
    """Carry out the parsed command `a` (argparse Namespace from parser())."""
    if a.cmd == "list":
        for name, make in CASE_SETS.items():
            cs = make()
            print(f"{name}: {sum(len(c['seeds']) for c in cs)} samples")
            for c in cs:
                print(f"   {c['case']} seeds {c['seeds']} max_steps/stage {c['max_steps']}")
        return
    records, runs = Records(a.results), folders.RunFolders(a.runs)
    if a.cmd == "status":
        print(status(records.load(), a.sets or list(CASE_SETS), runs))
        return
    if a.cmd == "run":
        if "LMP" not in os.environ:
            sys.exit("source build/env.sh first (LMP is not set)")
        run_sets(a.sets, records, runs, a.jobs, a.budget_min, a.nprocs, a.reverse,
                 a.retry_failed, a.retry_unequilibrated, a.seeds)
    elif a.cmd == "checkpoint":
        sets = a.sets or list(CASE_SETS)
        written = checkpoints.pack(records.load(), sets, runs, a.to)
        for path, stage in written:
            print(f"{os.path.relpath(path)}: continues from {stage}")
        if not written:
            print(f"no unfinished sample with a run folder in {runs.root} for "
                  f"{'the sets ' + ', '.join(sets) if a.sets else 'any case set'}: "
                  f"nothing to checkpoint (checkpoints of finished samples removed from {a.to})")
    elif a.cmd == "restore":
        for case, seed, unpacked in checkpoints.unpack(a.frm, runs):
            print(f"{case}/s{seed}: " + ("unpacked" if unpacked else
                                         "left alone (its run folder holds a log)"))
    elif a.cmd == "reanalyse":
        try:
            with signals_forwarded():
                reanalyse(records, runs, a.only_missing)
        except Interrupted:
            print(f"stopped by {signal.Signals(CHILDREN.stop_signal).name}: no record changed")
            end_as_killed(CHILDREN.stop_signal)
    elif a.cmd == "tradeoff":
        tradeoff.write_tradeoff(records.load(), presets_folder=presets.FOLDER)
    else:
        report.write_report(records.load(), runs)
