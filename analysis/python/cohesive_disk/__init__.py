"""cohesive_disk: read, write and compare dumped states of cohesive-disk simulations (numpy only).

A state is the pair of LAMMPS text dumps PREFIX.atoms (``dump custom``: id type x y radius
[mass]) and PREFIX.contacts (``dump local``: id1 id2 N Ne Nv T Gr h contact) at one timestep;
the column ``contact`` holds a PairKind (CONTACT 1, DISTANT 0, NONE -1).  PREFIX.json, when
write_state.lmp wrote it, describes the state (``State.description``, ``State.coefficients``).  Modules: dump (the
reader), state, compare, plot, istate (I-states), aggregates, log (LAMMPS logs),
lammps_input (script heads), extxyz (export for viewers); for studies: lammps_run (run an input,
read its EQUILIBRIUM lines), measure (cd-* programs on a state, one record), record_store,
stats and markdown (one statistics helper, tables), scene (the examples' time step and command
lines), method_sample (a sample of method 1 or 2 and its records; method_sample.smk, its
Snakemake rules), aggregation_rate, environment (machine failures, raised, never outcomes).

>>> from cohesive_disk import read_state, compare_states
>>> a = read_state("out/final")               # PREFIX, or (atoms_path, contacts_path)
>>> report = compare_states(a, read_state("ref/final"), pos_tol=1e-8, force_tol=1e-6)
>>> assert report.ok, report.message
"""

from ._version import __version__
from .state import Box, PairKind, State
from .dump import (DumpError, Frame, read_description, read_frames, read_state, read_states,
                   write_state)
from .compare import Report, compare_states, assert_states_close

__all__ = ["__version__", "Box", "PairKind", "State", "DumpError", "Frame", "read_description", "read_frames",
           "read_state", "read_states", "write_state", "Report", "compare_states", "assert_states_close"]
