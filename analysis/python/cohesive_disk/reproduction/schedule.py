"""Running case sets: samples in interleaved order, several at once (threads, one LAMMPS run
each), a time budget, progress lines, each sample's records stored as soon as it is done;
a sample whose run folder another driver holds is skipped."""
import os
import signal
import sys
import threading
import time
from concurrent.futures import ThreadPoolExecutor

from .cases import interleave
from .folders import ROOT
from .processes import CHILDREN, Interrupted, end_as_killed, signals_forwarded
from .records import KEYS
from .run import SampleLocked, lock_sample, may_continue, sample_records


def say(line):
    """Print a line in one write: the samples' threads print at the same time."""
    sys.stdout.write(line + "\n")
    sys.stdout.flush()


def run_sets(names, records, folders, jobs, budget_min, nprocs, reverse=False,
             retry_failed=False, retry_unequilibrated=False, seeds=None):
    """Run the samples of the case sets `names` not yet in `records` (a Records; see
    Records.done for the retries) in the run folders `folders` (a RunFolders); with `seeds`
    (a collection of seeds), only those seeds of each case."""
    todo = [t for t in interleave(names) if seeds is None or t[1] in seeds]
    if reverse:
        todo.reverse()

    def done_keys():
        return records.done(retry_failed, retry_unequilibrated)

    have = done_keys()
    skipped = [t for t in todo if (t[0]["case"], t[1]) in have]
    todo = [t for t in todo if (t[0]["case"], t[1]) not in have]
    print(f"{len(todo)} samples to run, {len(skipped)} already in {os.path.relpath(records.path, ROOT)}",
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
            lock = lock_sample(folders.sample(c["case"], seed))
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
                # a sample without records was interrupted (or never started), one stopped at a
                # capped aggregation may aggregate on: both continue from the restart files of
                # their last run; any other retried sample starts afresh
                mine = [r for r in records.load() if (r["case"], r["seed"]) == (c["case"], seed)]
                recs = sample_records(c, seed, folders, nprocs, lock,
                                      resume_allowed=may_continue(mine))
            except Interrupted:
                state["interrupted"].append(tag)
                say(f"  interrupted {tag}: nothing recorded")
                return
            except Exception as e:  # noqa: BLE001 (recorded as a failed sample)
                recs = [dict({k: None for k in KEYS}, case=c["case"], method=c["method"],
                             series=c["series"], phi_I=c["phi_I"], cohesive=c["cohesive"],
                             mu=c["mu"], rolling=c["rolling"], kappa=c["kappa"], N=c["N"],
                             seed=seed, equilibrated=False, error=f"driver: {e}")]
            records.append(recs)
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
