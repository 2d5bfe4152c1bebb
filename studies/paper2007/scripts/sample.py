"""One sample of the paper study, as the Snakefile's jobs run it: cohesive_disk.method_sample's
command line on the cases of cases.py (see it for the commands)."""
import sys

from cohesive_disk import method_sample

import cases


def find_case(name):
    """The case `name` of the study's design (any set, the smoke set too)."""
    for c in cases.samples(list(cases.CASE_SETS)).values():
        if c["case"] == name:
            return c
    raise ValueError(f"no case {name} in the study's case sets")


if __name__ == "__main__":
    method_sample.main(sys.argv[1:], find_case)
