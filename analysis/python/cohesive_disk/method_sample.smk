# Snakemake rules of cohesive_disk.method_sample: a study's samples of examples/method1 and
# examples/method2 as jobs.  A method-1 sample is one job writing its record file; a method-2
# sample is three jobs, its stages, chained by in.method2's stage restart files (temporary:
# they go once the record is written; a job whose output exists is not run again, so a recorded
# sample is done without its run folder).
# A study's Snakefile sets, before `include: method_sample.RULES`:
#   RECORDS  the folder of the record files <case>/s<seed>.json
#   RUNS     the run folders <case>/s<seed>/
#   SAMPLES  {(case, seed): case} (the study's design)
#   SAMPLE   the command running the study's sample script (method_sample.main)
#   NPROCS   MPI ranks per sample
# and may set
#   KEEP_LAST_RESTART  True: the rule sample keeps the last stage's restart file (method 1's,
#            method 2's P* = 0.01 one) as its second output, RUNS/<case>/s<seed>/
#            state_last.restart (method_sample.LAST_RESTART), the start of a later path
#            (examples/consolidation); False (default): it is removed with the chain's files

wildcard_constraints:
    case=r"[^/]+",
    seed=r"\d+"


KEEP_LAST_RESTART = globals().get("KEEP_LAST_RESTART", False)


def sample_method(w):
    return SAMPLES[(w.case, int(w.seed))]["method"]


def run_file(name):
    return f"{RUNS}/{{case}}/s{{seed}}/{name}"


rule aggregate:
    """Method 2's aggregation in the fixed cell, from the I-state, to its restart file."""
    output:
        temp(run_file("state_agg.restart")),
        temp(run_file("outcome_agg.json"))
    threads: NPROCS
    shell: "{SAMPLE} stage AGGREGATE --case {wildcards.case} --seed {wildcards.seed} --runs {RUNS} --nprocs {threads}"


rule free_cell:
    """Method 2's P* = 0 stage, continuing from the aggregation's restart file."""
    input:
        run_file("state_agg.restart"),
        run_file("outcome_agg.json")
    output:
        temp(run_file("state_p0.restart")),
        temp(run_file("outcome_p0.json"))
    threads: NPROCS
    shell: "{SAMPLE} stage P0 --case {wildcards.case} --seed {wildcards.seed} --runs {RUNS} --nprocs {threads}"


rule sample:
    """A sample's record file: method 1's run, or method 2's P* = 0.01 stage after its P* = 0
    one; the records measured on the written states (cd-forces, cd-rigidity, cd-structure)."""
    input:
        lambda w: [] if sample_method(w) == 1 else [run_file("state_p0.restart").format(**w),
                                                     run_file("outcome_p0.json").format(**w)]
    output:
        f"{RECORDS}/{{case}}/s{{seed}}.json",
        *([run_file("state_last.restart")] if KEEP_LAST_RESTART else [])
    params:
        what=lambda w: "method1" if sample_method(w) == 1 else "stage P001",
        keep="--keep-restart" if KEEP_LAST_RESTART else ""
    threads: NPROCS
    shell: "{SAMPLE} {params.what} --case {wildcards.case} --seed {wildcards.seed} --runs {RUNS} --record {output[0]} --nprocs {threads} {params.keep}"
