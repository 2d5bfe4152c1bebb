#!/usr/bin/python3
"""The reproduction driver (cohesive_disk.reproduction; `source build/env.sh` puts the package
on PYTHONPATH):  driver.py list | run SETS... | reanalyse | report   (--help for each)."""
try:
    from cohesive_disk.reproduction.cli import main
except ImportError as e:
    raise SystemExit(f"driver.py: {e}: source build/env.sh first (it puts analysis/python on "
                     "PYTHONPATH)") from None

if __name__ == "__main__":
    main(prog="driver.py")
