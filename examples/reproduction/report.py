#!/usr/bin/python3
"""Write docs/reproduction/README.md from the records: the same as `driver.py report`
(cohesive_disk.reproduction.report; `source build/env.sh` first)."""
import sys

from cohesive_disk.reproduction.cli import main

if __name__ == "__main__":
    main(["report"] + sys.argv[1:], prog="report.py")
