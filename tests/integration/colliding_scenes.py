"""A colliding packing run with the full law (cohesion, damping, friction, rolling resistance):
the trajectories that the integrators and the damping fixes are compared on."""
from lammps_runner import HEAD_2D

KN = 1.0e4
# cohesion, damping, friction and rolling resistance: every torque the spins integrate
FULL = f"kn {KN} kt {KN} zeta 0.8 mu 0.5 f0 1.0 d0 1e-3 kr {1e-4 * KN} mur 0.005"
DT = 4e-4    # tau_c / 55 for the lightest pair (m = 1/4)
DUMP = ("write_dump all custom final.dump id x y z vx vy vz omegax omegay omegaz fz tqx tqy "
        "modify sort id format float %.17g\n")


def cohesive_run(data, integrator, cell="", pair_style="cohesive/disk"):
    return HEAD_2D + f"""
read_data {data}
neighbor 0.1 bin
neigh_modify every 1 delay 0 check yes
pair_style {pair_style}
pair_coeff * * {FULL}
{integrator}{cell}
timestep {DT}
run 3000
""" + DUMP
