"""The reproduction of the paper's assembling results (section III): the machinery behind
examples/reproduction/driver.py and the committed docs/reproduction/results.json.

    cases       the experimental design: cases, the named case sets, the settling protocol
    folders     the repository's files and the run folders <runs>/<case>/s<seed>/
    processes   LAMMPS and the post-processors as child processes, signals forwarded
    run         one sample: I-state, LAMMPS run, its records
    measure     the measurements of a written state (force balance, cd-forces, cd-rigidity,
                cd-structure); reanalyse
    records     the record store (results.json) and its format (KEYS)
    schedule    running case sets (threads, budget, locks, progress)
    report      docs/reproduction/README.md and its figures from the records alone
    tables      the report's Markdown tables (mean ± std cells, grouping, RR labels)
    structure_section  the report's section on xi and <R>_w (issue 13)
    state_figures  the report's figures and averaged fits that need the written states
    cli         the command line (python3 -m cohesive_disk.reproduction)
"""
