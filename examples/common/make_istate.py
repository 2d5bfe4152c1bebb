#!/usr/bin/python3
"""Write an I-state: the command line of cohesive_disk.istate (`source build/env.sh` puts the
package on PYTHONPATH); `make_istate.py --help` or `python3 -m cohesive_disk.istate --help`.

    make_istate.py --n 1400 --phi 0.26 --seed 1 --out istate.data
    make_istate.py --n 1400 --phi 0.36 --seed 1 --v0 9.48 --out istate_v0.data   # method 2
"""
from cohesive_disk.istate import main

if __name__ == "__main__":
    main()
