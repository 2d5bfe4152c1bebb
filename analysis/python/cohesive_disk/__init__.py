"""cohesive_disk: read, write and compare dumped states of cohesive-disk simulations (numpy only).

A state is the pair of LAMMPS text dumps PREFIX.atoms (``dump custom``: id type x y radius
[mass]) and PREFIX.contacts (``dump local``: id1 id2 N Ne Nv T Gr h contact) at one timestep.

>>> from cohesive_disk import read_state, compare_states
>>> a = read_state("out/final")               # PREFIX, or (atoms_path, contacts_path)
>>> report = compare_states(a, read_state("ref/final"), pos_tol=1e-8, force_tol=1e-6)
>>> assert report.ok, report.message
"""

from .state import Box, State
from .dump import DumpError, read_state, read_states, write_state
from .compare import Report, compare_states, assert_states_close

__all__ = ["Box", "State", "DumpError", "read_state", "read_states", "write_state",
           "Report", "compare_states", "assert_states_close"]
