"""One sample's pressure path, as the Snakefile's path job runs it: in.consolidation from the
sample's last restart file along its case's path (cohesive_disk.pressure_path), then one
record per stage: the table's line, the stage's criteria and peak rates, the measurements of
its state (cohesive_disk.measure: cd-forces, cd-rigidity, cd-structure; h/N; "elastic": the
moduli and p(N) of scripts/moduli.py's stage_elastic) and what changed since
the stage before (cohesive_disk.state_change: contacts opened, closed, slid; the non-affine
displacement field's rms).  The record file is a list of those records, each with the
sample's case, seed and the path's wall time (one record with stage None if no stage ended).

    path.py --case CASE --seed S --runs DIR --record FILE [--nprocs P] [--sample-record F]

The path's run folder is DIR/<case>/s<seed>/path/; it starts from the last restart file of
the sample DIR/<sample_of>/s<seed>/, or, when the folder holds finished stages of an earlier
job cut short, from the last of them (cohesive_disk.pressure_path.resume_stage; the record
says resumed_at_stage) (sample_of: the case itself, or its base case for a
variant of cases.iso_variants, loaded under the case's couple).  A failure of the machine is
raised and nothing is recorded (cohesive_disk.record_store.main_guard); a LAMMPS error is
recorded, and so is a sample that failed (--sample-record: no path is run from it)."""
import argparse
import os
import sys
import time

import numpy as np

from cohesive_disk import method_sample, read_state
from cohesive_disk.measure import measure_state, rigidity_model
from cohesive_disk.pressure_path import resume_stage, run_path
from cohesive_disk.record_store import main_guard, read_records, write_json_atomic
from cohesive_disk.state_change import contact_changes, nonaffine_displacements

import cases
from moduli import indeterminacy, stage_elastic


def branches(path):
    """'load' (P* above every earlier one), 'unload' (below the one before) or 'reload'
    (above the one before, not above the maximum so far) for every stage; the first 'load'."""
    out, top = [], path[0]
    for k, p in enumerate(path):
        if k == 0 or p > top:
            out.append("load")
        elif p < path[k - 1]:
            out.append("unload")
        else:
            out.append("reload")
        top = max(top, p)
    return out


def start_stage(run_folder, restart, path):
    """The stage a path job starts from: a path cut short by an earlier job (a session's end)
    goes on from its last finished stage (cohesive_disk.pressure_path.resume_stage), unless
    its sample was made again since (its restart file `restart` newer than the path's table):
    then from stage 1."""
    table = os.path.join(run_folder, "path.table")
    if not os.path.exists(table):
        return 1
    if os.path.exists(restart) and os.path.getmtime(restart) > os.path.getmtime(table):
        return 1
    return resume_stage(run_folder, path)


def stage_records(c, result):
    """One record per stage of a finished path (`result`, a PathResult)."""
    table, records, previous = result.table, [], None
    names = list(table) if table else []
    for k, prefix in enumerate(result.states):
        r = {name: table[name][k].item() for name in names}
        r.update(stage=k + 1, branch=branches(c["path"])[k])
        line = result.run.stages.get(f"PATH{k + 1}") or {}
        r["criteria"] = line.get("criteria")
        rates = result.run.cell_rates.get(f"PATH{k + 1}") or {}
        r["peak_rate_area"] = rates.get("area")
        r.update(measure_state(prefix, rigidity_model(c["mu"], c["rolling"])))
        r["h_over_N"] = indeterminacy(dict(r, N=c["N"]))
        r["elastic"] = stage_elastic(prefix)
        state = read_state(prefix)
        if previous is not None:
            changes = contact_changes(previous, state)
            r["contacts"] = {k2: v for k2, v in changes.items() if k2.startswith("n_")
                             or k2 == "changed_fraction"}
            u, strain = nonaffine_displacements(previous, state)
            r["nonaffine_rms"] = float(np.sqrt((u ** 2).sum(axis=1).mean()))
            r["strain"] = strain.tolist()
        previous = state
        records.append(r)
    return records


def sample_error(record_file):
    """The error of the sample a path starts from (its record file), None if it has none: a
    failed sample (e.g. its aggregation capped with several aggregates) keeps an empty restart
    file (method_sample.last_restart), from which no path is run."""
    return next((r["error"] for r in read_records(record_file) if r.get("error")), None)


def run(a):
    c = cases.find_case(a.case)
    folder = method_sample.sample_folder(a.runs, c["case"], a.seed)
    sample = method_sample.sample_folder(a.runs, c.get("sample_of") or c["case"], a.seed)
    restart = os.path.join(sample, method_sample.LAST_RESTART)
    run_folder = os.path.join(folder, "path")
    failed = sample_error(a.sample_record) if a.sample_record else None
    if failed:
        write_json_atomic(a.record, [dict(case=c["case"], seed=a.seed, series=c["series"],
                                          stage=None, error=f"its sample failed: {failed}")])
        return
    first = start_stage(run_folder, restart, c["path"])
    start = time.time()
    result = run_path(c, restart, run_folder, c["path"], nprocs=a.nprocs,
                      couple=c.get("couple", "aniso"), first_stage=first,
                      max_steps=c.get("path_max_steps"))
    wall = time.time() - start
    if first > 1 and result.table:
        # with the LAMMPS wall time of the stages done before (the table's, ramps included)
        wall += float(result.table["wall_s"][:first - 1].sum())
    base = dict(case=c["case"], seed=a.seed, series=c["series"], method=c["method"],
                rolling=c["rolling"], kappa=c["kappa"], N=c["N"], path=c["path"],
                couple=c.get("couple", "aniso"), sample_of=c.get("sample_of") or c["case"],
                nprocs=a.nprocs, resumed_at_stage=first if first > 1 else None,
                max_steps_per_stage=c.get("path_max_steps") or c["max_steps"],
                path_wall_s=round(wall, 1),
                error=result.run.error)
    stages = stage_records(c, result) or [dict(stage=None)]
    write_json_atomic(a.record, [dict(base, **r) for r in stages])


def main(argv):
    ap = argparse.ArgumentParser(prog="path.py", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--case", required=True)
    ap.add_argument("--seed", type=int, required=True)
    ap.add_argument("--runs", required=True)
    ap.add_argument("--record", required=True)
    ap.add_argument("--nprocs", type=int, default=1)
    ap.add_argument("--sample-record", help="the sample's record file: a failed sample's path "
                    "is recorded as not run (one record of stage None with its error)")
    a = ap.parse_args(argv)
    main_guard(lambda: run(a), "path.py")


if __name__ == "__main__":
    main(sys.argv[1:])
