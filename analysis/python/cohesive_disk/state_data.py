"""A written state as a LAMMPS data file, to resume it: positions, velocities, spins, masses and
the rectangular cell of PREFIX.atoms (examples/common/write_state.lmp), for atom_style sphere.

The contact history is not in a data file: ``fix cohesive/contacts PREFIX.contacts`` sets it
back (docs/fix_cohesive_contacts.rst); examples/common/read_state.lmp does both.

The density column is chosen so that read_data's sphere mass, rho (4 pi/3) r r r in LAMMPS's
order of operations (atom_vec_sphere.cpp, r = diameter/2), is the state's mass (exactly for
nine disks in ten, to one ulp otherwise); every other value is written with repr(), exactly.

>>> from cohesive_disk import read_state
>>> from cohesive_disk.state_data import write_state_data
>>> write_state_data(read_state("out/path_3"), "path_3.data")

Command line: ``python3 -m cohesive_disk.state_data PREFIX DATAFILE`` (``--help``).
"""
import math

import numpy as np

from .dump import read_state
from .istate import write_sphere_data


class StateDataError(ValueError):
    """A state that cannot be resumed from a data file: the message says what it lacks."""


def sphere_density(masses, diameters):
    """The data file's density of each disk, so that read_data's mass rho * v, with
    v = 4 pi/3 r r r evaluated as LAMMPS does (r = diameter/2), is `masses`: m/v, whose product
    is the mass exactly where a density can give it (no neighbouring double does better,
    tests/analysis/test_state_data.py), within one ulp otherwise."""
    r = 0.5 * np.asarray(diameters, dtype=float)
    return np.asarray(masses, dtype=float) / (4.0 * math.pi / 3.0 * r * r * r)


def _check(state, source):
    """StateDataError naming what `state` lacks to be resumed."""
    missing = [name for name, value in (("mass", state.mass), ("vx vy", state.v),
                                        ("omegaz", state.omega)) if value is None]
    if missing:
        raise StateDataError(
            f"{source}: the atoms file has no {', no '.join(missing)} column: a state to resume "
            "needs masses, velocities and spins (write it with examples/common/write_state.lmp, "
            "whose dump has id type x y radius mass vx vy omegaz fx fy)")
    if not all(state.box.periodic):
        raise StateDataError(f"{source}: the cell is not periodic in x and y (boundary p p)")
    if np.any(state.mass <= 0.0) or np.any(state.radius <= 0.0):
        raise StateDataError(f"{source}: a disk with a mass or radius <= 0")


def write_state_data(state, path, source="the state"):
    """Write `state` (a State as read_state returns it, with masses, velocities and spins) as a
    LAMMPS data file for atom_style sphere: the state's cell (z from -a/2 to a/2, a from its
    description, 1 without), Atoms id type diameter density x y 0 and Velocities id vx vy 0 0 0
    omegaz.  StateDataError when the state lacks masses, velocities or spins."""
    _check(state, source)
    a = float((state.description or {}).get("a", 1.0))
    diameters = 2.0 * state.radius
    write_sphere_data(path, f"cohesive-disk state, timestep {state.timestep} ({source})",
                      state.box.lo, state.box.hi, 0.5 * a, diameters,
                      sphere_density(state.mass, diameters), state.x, ids=state.ids,
                      types=state.types, velocities=state.v, spins=state.omega)


USAGE = """Write a written state (PREFIX.atoms/.json of examples/common/write_state.lmp) as a LAMMPS
data file, to resume it with its contact history:

    python3 -m cohesive_disk.state_data out/path_3 path_3.data

then, in LAMMPS (atom_style sphere, 2D, periodic, comm_modify vel yes; the pair style as the
state was written with):

    read_data path_3.data
    fix cdReadContacts all cohesive/contacts out/path_3.contacts

(examples/common/read_state.lmp does both).  The data file holds the state's rectangular cell,
ids, types, diameters, positions, velocities and spins, and a density per disk that gives
read_data the state's masses; z spans -a/2..a/2 (a from PREFIX.json, 1 without).  The last
timestep of the files is used unless --timestep is given.  The state's timestep is not carried
over (a run from the data file starts at step 0).
"""


def main(argv=None):
    """The command line (``python3 -m cohesive_disk.state_data``)."""
    import argparse

    from .dump import DumpError

    ap = argparse.ArgumentParser(prog="python3 -m cohesive_disk.state_data", description=USAGE,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("prefix", help="the state: PREFIX.atoms and PREFIX.contacts (and PREFIX.json)")
    ap.add_argument("data", help="LAMMPS data file to write")
    ap.add_argument("--timestep", type=int, default=None,
                    help="the timestep of the files to write (default: the last one)")
    a = ap.parse_args(argv)
    try:
        state = read_state(a.prefix, timestep=a.timestep)
        write_state_data(state, a.data, source=a.prefix)
    except (OSError, DumpError, KeyError, StateDataError) as e:
        ap.exit(2, f"python3 -m cohesive_disk.state_data: error: {e}\n")
    which = "given" if a.timestep is not None else "the last of the files, default"
    lo, hi = state.box.lo, state.box.hi
    print(f"wrote {a.data}: {state.n_disks} disks of {a.prefix} at timestep {state.timestep} "
          f"({which}), cell [{lo[0]:.10g}, {hi[0]:.10g}] x [{lo[1]:.10g}, {hi[1]:.10g}], "
          f"phi={state.solid_fraction():.6g}; its contact history: fix cohesive/contacts "
          f"{a.prefix}.contacts")


if __name__ == "__main__":
    main()
