"""The accuracy of a lower step cap for the RR paths (README "The RR paths and their step
cap"): each stage of a recorded path's run folder that reached its cap and was settled is run
again from the restart file of the stage before, alone, with the step cap CAP, and its settled
state is compared with the state of the full cap (Phi, z, the moduli B and G of
scripts/moduli.py's stage_elastic).  One record per stage re-run, in a list:

    cap_check.py --case CASE --run-folder DIR --cap CAP --scratch TMP --record OUT
                 [--source LABEL] [--stages K ...]

DIR is a path's run folder (path.table, path_<k>.restart and the stage states); TMP receives
one folder per stage re-run (the folder is only read).  Without --stages, every settled stage
whose previous stage's restart file exists.  LABEL names the run folder in the records (default
DIR: a run folder is a machine's, a record is the study's).  Re-runs already in OUT are kept (the script
resumes)."""
import argparse
import json
import os
import shutil
import sys

from cohesive_disk.pressure_path import PREFIX, record_variables, run_path
from cohesive_disk.record_store import main_guard, write_json_atomic
from cohesive_disk.state_change import read_table

import cases
from moduli import stage_elastic

FIELDS = ("pstar", "phi", "z", "steps", "wall_s", "eq", "settled")


def stage_row(table, k):
    """The table's line of stage k (1-based) as a dict of FIELDS."""
    return {f: table[f][k - 1].item() for f in FIELDS}


def settled_stages(folder):
    """The stages of the run folder that were settled and can be run again (the restart file
    of the stage before exists)."""
    table = read_table(os.path.join(folder, f"{PREFIX}.table"))
    return [k for k in range(2, len(table["pstar"]) + 1) if table["settled"][k - 1] > 0
            and os.path.exists(os.path.join(folder, f"{PREFIX}_{k - 1}.restart"))]


def rerun_stage(c, folder, k, cap, scratch):
    """Stage k of the run folder `folder` run again alone with the step cap `cap` in
    scratch/stage_k; returns (table row, state prefix) of the re-run."""
    table = read_table(os.path.join(folder, f"{PREFIX}.table"))
    work = os.path.join(scratch, f"stage_{k}")
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    shutil.copy(os.path.join(folder, f"{PREFIX}_{k - 1}.restart"), work)
    for ext in (".atoms", ".contacts", ".json"):
        shutil.copy(os.path.join(folder, f"{PREFIX}_{k - 1}{ext}"), work)
    # run_path from stage k cuts the table to its first k - 1 stage lines
    shutil.copy(os.path.join(folder, f"{PREFIX}.table"), work)
    path = [float(p) for p in table["pstar"][:k]]
    lower = dict(c, max_steps=cap)
    # the stage is run as if the earlier ones had had the lower cap: its design, declared
    record_variables(work, lower, path)
    result = run_path(lower, None, work, path, first_stage=k)
    if result.run.error:
        raise RuntimeError(f"stage {k}: {result.run.error}")
    return stage_row(result.table, k), os.path.join(work, f"{PREFIX}_{k}")


def moduli(prefix):
    e = stage_elastic(prefix)
    return {k: e.get(k) for k in ("bulk", "shear", "stable")}


def run(a):
    c = cases.find_case(a.case)
    records = []
    if os.path.exists(a.record):
        with open(a.record) as fh:
            records = json.load(fh)
    done = {r["stage"] for r in records}
    table = read_table(os.path.join(a.run_folder, f"{PREFIX}.table"))
    for k in a.stages or settled_stages(a.run_folder):
        if k in done:
            continue
        row, prefix = rerun_stage(c, a.run_folder, k, a.cap, a.scratch)
        full = dict(stage_row(table, k), **moduli(os.path.join(a.run_folder, f"{PREFIX}_{k}")))
        records.append(dict(case=c["case"], run_folder=a.source or a.run_folder, stage=k,
                            cap=a.cap,
                            full_cap=c["max_steps"], full=full, low=dict(row, **moduli(prefix))))
        write_json_atomic(a.record, records)
        print(f"stage {k}: Phi {full['phi']:.6f} -> {row['phi']:.6f}, z {full['z']:.5g} -> "
              f"{row['z']:.5g}, steps {full['steps']} -> {row['steps']}", flush=True)


def main(argv):
    ap = argparse.ArgumentParser(prog="cap_check.py", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--case", required=True)
    ap.add_argument("--run-folder", required=True)
    ap.add_argument("--cap", type=int, required=True)
    ap.add_argument("--scratch", required=True)
    ap.add_argument("--record", required=True)
    ap.add_argument("--stages", type=int, nargs="*")
    ap.add_argument("--source", help="the run folder's name in the records (default DIR)")
    a = ap.parse_args(argv)
    main_guard(lambda: run(a), "cap_check.py")


if __name__ == "__main__":
    main(sys.argv[1:])
