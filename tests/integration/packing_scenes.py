"""Packings under fix pr/baro, shared by the barostat and the equilibrium tests: the law with
and without cohesion, an I-state data file, the scene that compresses it, a square lattice."""
from cohesive_disk.istate import make_istate, write_data
from lammps_runner import HEAD_2D

KN = 1.0e4
COHESIONLESS = f"kn {KN} kt {KN} zeta 0.8 mu 0.5 f0 0 d0 0"
COHESIVE = f"kn {KN} kt {KN} zeta 0.8 mu 0.5 f0 1.0 d0 1e-3"
# contact period of the lightest pair (d = a/2, m = 1/4): tau_c = 2 pi sqrt(m_eff/K_N) = 0.022
DT = 4e-4


def istate(path, n=150, phi=0.27, seed=7):
    """An I-state data file (read by every rank alike, so atom ids do not depend on ranks)."""
    pos, diam, side = make_istate(n, phi, seed)
    write_data(path, pos, diam, side)
    return str(path)


def packing_scene(data, coeffs, baro, dt=DT):
    return HEAD_2D + f"""
read_data {data}
neighbor 0.1 bin
pair_style cohesive/disk
pair_coeff * * {coeffs}
fix int all nve/sphere disc
fix 2d all enforce2d
fix baro all pr/baro {baro}
timestep {dt}
"""


# 10 x 10 unit disks on a square lattice of spacing 0.999 (overlap 1e-3), frictionless, no
# cohesion
LATTICE = HEAD_2D + """
lattice sq $(1.0/0.999^2)
region box block 0 10 0 10 -0.5 0.5
create_box 1 box
create_atoms 1 box
set type 1 diameter 1.0
set type 1 density/disc $(4.0/PI)
pair_style cohesive/disk
pair_coeff * * kn 1e4 kt 1e4 zeta 0.8 mu 0 f0 0 d0 0
neighbor 0.1 bin
fix int all nve/sphere disc
fix 2d all enforce2d
"""
