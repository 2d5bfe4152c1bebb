"""Aggregates of a state: the connected components of its interacting pairs (contacts and
distant attractions, PairKind CONTACT or DISTANT), isolated disks counting as aggregates of
one.  Periodic images need no care: a pair joins two disks whatever image it crosses.

>>> from cohesive_disk import read_state
>>> from cohesive_disk.aggregates import count_aggregates
>>> count_aggregates(read_state("out/state_agg"))

    python3 -m cohesive_disk.aggregates out/state_agg      # prints the number
"""

import numpy as np


def aggregate_labels(state):
    """Label (0 .. n_aggregates - 1, in order of first disk) of every disk's aggregate."""
    parent = np.arange(state.n_disks)

    def root(k):
        while parent[k] != k:
            parent[k] = parent[parent[k]]
            k = parent[k]
        return k

    for i, j in zip(*state.pair_indices()):
        ri, rj = root(i), root(j)
        if ri != rj:
            parent[max(ri, rj)] = min(ri, rj)
    roots = np.array([root(k) for k in range(state.n_disks)])
    return np.unique(roots, return_inverse=True)[1]


def aggregate_sizes(state):
    """The number of disks of each aggregate (in the order of aggregate_labels)."""
    return np.bincount(aggregate_labels(state))


def count_aggregates(state):
    """Number of aggregates of `state` (a State: the reader keeps the interacting pairs only)."""
    return int(aggregate_labels(state).max()) + 1


if __name__ == "__main__":
    import sys

    from . import read_state
    if len(sys.argv) != 2:
        sys.exit("usage: python3 -m cohesive_disk.aggregates PREFIX   (PREFIX.atoms, PREFIX.contacts)")
    print(count_aggregates(read_state(sys.argv[1])))
