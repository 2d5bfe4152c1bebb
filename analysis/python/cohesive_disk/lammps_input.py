"""Pieces of LAMMPS input shared by the tests and the benchmarks."""

# The common head of a 2D scene: the plugin loaded from ${plugin}, LJ units, disks (atom_style
# sphere, masses through density/disc), periodic cell (the examples' scene.lmp says the same
# and adds the paper's coefficients and time step).
HEAD_2D = """plugin load ${plugin}
units lj
dimension 2
atom_style sphere
atom_modify map array
boundary p p p
comm_modify vel yes
newton on
"""
