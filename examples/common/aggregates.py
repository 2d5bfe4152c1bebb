#!/usr/bin/python3
"""Number of aggregates (connected components of the interacting pairs: contacts and distant
attractions, contact >= 0) of a state written by write_state.lmp; isolated disks count as
aggregates of one.  The last timestep of the files is used.

    aggregates.py out/m2_agg            # reads out/m2_agg.atoms and out/m2_agg.contacts
"""
import sys

import numpy as np


def last_frame(path):
    """(column names, rows as a float array) of the last ITEM block of a LAMMPS text dump."""
    with open(path) as fh:
        lines = fh.read().splitlines()
    starts = [k for k, line in enumerate(lines) if line.startswith("ITEM: TIMESTEP")]
    k = starts[-1]
    n = int(lines[k + 3])
    names = lines[k + 8].split()[2:]
    rows = np.array([l.split() for l in lines[k + 9:k + 9 + n]], dtype=float).reshape(n, len(names))
    return names, rows


def count_aggregates(atoms_path, contacts_path):
    names, atoms = last_frame(atoms_path)
    ids = atoms[:, names.index("id")].astype(int)
    parent = {i: i for i in ids}

    def root(i):
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    names, pairs = last_frame(contacts_path)
    if len(pairs):
        kind = pairs[:, names.index("contact")]
        for i, j in pairs[kind >= 0][:, [names.index("id1"), names.index("id2")]].astype(int):
            ri, rj = root(i), root(j)
            if ri != rj:
                parent[ri] = rj
    return len({root(i) for i in ids})


if __name__ == "__main__":
    prefix = sys.argv[1]
    print(count_aggregates(prefix + ".atoms", prefix + ".contacts"))
