"""The elastic moduli and the normal-force distribution of a path's stage states, one record
per stage: what scripts/path.py's stage records lacked until 2026-12-24 (the campaign's first
paths), read from the states the path job wrote in its run folder.

    moduli.py --path-record FILE --runs DIR --record OUT

Per stage (stage_elastic, which path.py calls too: one definition):
- cd-elastic --prestress --no-modes: the bulk modulus B = (C11 + C22 + 2 C12)/4, the shear
  modulus G (orientation average of pure and simple shear), C11, C22, C12, C33 and their affine
  estimates, in F0/a (docs/elastic.rst); the model (friction or rolling) is cd-elastic's
  default, taken from the state's description (rolling when kr and mur > 0), and recorded with
  its source as "elastic_model" and "elastic_model_source";
- cd-forces --force-unit mean: p(N), the pdf of the normal forces of every pair in units of
  <N> ("pN": bin centres N/<N> and densities, 50 bins);
- h/N, the force indeterminacy per disk, from the path record's h (cd-rigidity) when it has
  it; the record's k is the floppy-mode count.
The programs write into a temporary folder: the run folder is only read.  A program that
refuses a state is recorded in "analysis_errors" (the state's finding), its fields None."""
import argparse
import csv
import os
import sys
import tempfile

from cohesive_disk import method_sample
from cohesive_disk.measure import run_program_json
from cohesive_disk.pressure_path import PREFIX
from cohesive_disk.record_store import main_guard, read_records, write_json_atomic

MODULI_FIELDS = ("bulk", "shear", "pure_shear", "C11", "C22", "C12", "C33", "bulk_affine",
                 "shear_affine", "solved", "stable", "mechanisms", "negative_pivots")


def elastic_command(prefix):
    """cd-elastic on the state PREFIX: moduli with the prestress term, the model and the
    stiffnesses from the state's description (cd-elastic's defaults, named in its output)."""
    return ["cd-elastic", "--atoms", prefix + ".atoms", "--contacts", prefix + ".contacts",
            "--prestress", "--no-modes"]


def force_pdf_command(prefix, csv_prefix):
    """cd-forces on the state PREFIX writing p(N) in units of <N> to CSV_PREFIX_pdf_N.csv."""
    return ["cd-forces", "--atoms", prefix + ".atoms", "--contacts", prefix + ".contacts",
            "--force-unit", "mean", "--csv-prefix", csv_prefix]


def read_pdf(path):
    """{"N_over_mean": [...], "pdf": [...]} of cd-forces' P_pdf_N.csv."""
    with open(path, newline="") as fh:
        rows = list(csv.DictReader(fh))
    return {"N_over_mean": [float(r["N_over_mean"]) for r in rows],
            "pdf": [float(r["pdf"]) for r in rows]}


def stage_elastic(prefix):
    """The moduli (cd-elastic, prestress on, the state's own model) and p(N) (cd-forces, in
    units of <N>) of the state PREFIX as one flat dict (fields above)."""
    out, failures = {}, []
    with tempfile.TemporaryDirectory(prefix="moduli_") as tmp:
        try:
            elastic = run_program_json(elastic_command(prefix), os.path.join(tmp, "elastic.json"))
        except RuntimeError as e:
            elastic = {}
            failures.append(f"elastic: {e}")
        moduli = elastic.get("moduli") or {}
        out.update({k: moduli.get(k) for k in MODULI_FIELDS})
        out.update(elastic_model=elastic.get("model"), prestress=elastic.get("prestress"),
                   elastic_model_source=(elastic.get("parameter_sources") or {}).get("model"))
        try:
            forces = run_program_json(force_pdf_command(prefix, os.path.join(tmp, "f")),
                                      os.path.join(tmp, "forces.json"))
            out["N_mean"] = forces.get("N_mean")
            out["pN"] = read_pdf(os.path.join(tmp, "f_pdf_N.csv"))
        except RuntimeError as e:
            out.update(N_mean=None, pN=None)
            failures.append(f"forces: {e}")
    if failures:
        out["analysis_errors"] = failures
    return out


def indeterminacy(record):
    """h/N of a stage record (its h from cd-rigidity, N its disks), None without h."""
    h, n = record.get("h"), record.get("N")
    return None if h is None or not n else h / n


def moduli_records(path_records, folder):
    """One record per stage of a path record file: case, seed, stage, P*, branch, h/N, k and
    stage_elastic of the stage's state in the path's run folder `folder`."""
    out = []
    for r in path_records:
        if r.get("stage") is None:
            continue
        prefix = os.path.join(folder, f"{PREFIX}_{r['stage']}")
        m = dict(case=r["case"], seed=r["seed"], stage=r["stage"], pstar=r.get("pstar"),
                 branch=r.get("branch"), h_over_N=indeterminacy(r), k=r.get("k"))
        m.update(stage_elastic(prefix))
        out.append(m)
    return out


def run(a):
    records = read_records(a.path_record)
    first = records[0]
    folder = os.path.join(method_sample.sample_folder(a.runs, first["case"], first["seed"]),
                          "path")
    write_json_atomic(a.record, moduli_records(records, folder) or
                      [dict(case=first["case"], seed=first["seed"], stage=None)])


def main(argv):
    ap = argparse.ArgumentParser(prog="moduli.py", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--path-record", required=True, help="the path's record file (path.py)")
    ap.add_argument("--runs", required=True, help="the run folders (the Snakefile's runs)")
    ap.add_argument("--record", required=True, help="the moduli record file written")
    a = ap.parse_args(argv)
    main_guard(lambda: run(a), "moduli.py")


if __name__ == "__main__":
    main(sys.argv[1:])
