#!/usr/bin/python3
"""Write an I-state: N disks at random non-overlapping positions in a periodic square cell
(the library is cohesive_disk.istate; `source build/env.sh` puts it on PYTHONPATH).

    make_istate.py --n 1400 --phi 0.26 --seed 1 --out istate.data
    make_istate.py --n 1400 --phi 0.36 --seed 1 --v0 9.48 --out istate_v0.data   # method 2

With --v0 V0 (in units of V* = sqrt(F0 D0), give --vstar if D0 != 1e-3 a) the disks get
2D Maxwell velocities of quadratic mean V0: each component normal with variance V0^2/2, the
total momentum removed and the set rescaled so that <v^2> = V0^2 exactly (no spins).
Positions and diameters depend on --seed only, so the same seed gives the same I-state with
or without velocities.
"""
import argparse
import math

import numpy as np

from cohesive_disk.istate import (make_istate, maxwell_velocities, overlaps,  # noqa: F401
                                  solid_fraction, write_data)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--n", type=int, required=True, help="number of disks")
    ap.add_argument("--phi", type=float, required=True, help="solid fraction Phi_I")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--out", required=True, help="LAMMPS data file to write")
    ap.add_argument("--v0", type=float, default=None,
                    help="Maxwell velocities of quadratic mean V0, in units of V* (method 2)")
    ap.add_argument("--vstar", type=float, default=math.sqrt(1e-3),
                    help="V* = sqrt(F0 D0) in simulation units (default sqrt(1e-3))")
    a = ap.parse_args()
    if not 0.0 < a.phi < 0.7:
        ap.error(f"--phi {a.phi}: must be in (0, 0.7)")
    pos, diameters, side = make_istate(a.n, a.phi, a.seed)
    velocities = None
    if a.v0 is not None:
        # a separate stream, so positions do not depend on whether velocities are drawn
        velocities = maxwell_velocities(diameters, a.v0 * a.vstar, np.random.default_rng([a.seed, 2]))
    write_data(a.out, pos, diameters, side, velocities=velocities)
    extra = f" V0={a.v0:g} V*" if a.v0 is not None else ""
    print(f"wrote {a.out}: N={a.n} phi={solid_fraction(diameters, side):.4f} L={side:.4f}{extra}")


if __name__ == "__main__":
    main()
