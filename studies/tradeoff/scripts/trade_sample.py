"""One sample of the speed-accuracy study, as the Snakefile's jobs run it:
cohesive_disk.method_sample's command line on the cases of trade_cases.py."""
import sys

from cohesive_disk import method_sample

import trade_cases


def find_case(name):
    """The case `name` of the study's design."""
    for c in trade_cases.samples().values():
        if c["case"] == name:
            return c
    raise ValueError(f"no case {name} in the study's case sets")


if __name__ == "__main__":
    method_sample.main(sys.argv[1:], find_case)
