"""Final states of LAMMPS runs, read from their dumps and compared: the trajectories that must
not depend on ranks, newton, atom order, restarts or the integrator's code path."""
import numpy as np

from lammps_runner import read_dump


def final_state(run, name="final.dump"):
    _, box, cols = read_dump(run.path(name))[-1]
    order = np.argsort(cols["id"])
    return box, {k: v[order] for k, v in cols.items()}


DUMP_FINAL = "write_dump all custom final.dump id x y vx vy omegaz modify sort id format float %.16g\n"


def assert_same_state(a, b, rtol):
    (box, sa), (_, sb) = a, b
    side = box[0, 1] - box[0, 0]
    for k in ("x", "y"):
        d = sa[k] - sb[k]
        d -= side * np.round(d / side)
        assert np.max(np.abs(d)) < rtol * side, k
    for k in ("vx", "vy", "omegaz"):
        scale = np.max(np.abs(sa[k])) + 1e-30
        assert np.max(np.abs(sa[k] - sb[k])) < rtol * 1e3 * scale, k
