"""One sample of the consolidation study to P* = 0.01, as the Snakefile's jobs run it:
cohesive_disk.method_sample's command line on the cases of cases.py (with --keep-restart
from the workflow: the path starts from the sample's last restart file)."""
import sys

from cohesive_disk import method_sample

import cases

if __name__ == "__main__":
    method_sample.main(sys.argv[1:], cases.find_case)
