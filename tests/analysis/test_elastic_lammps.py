"""cd-elastic against the simulation, independently of the matrix code: a jammed packing made
and relaxed in LAMMPS is strained by 1e-6 along x with fix deform (affine remap) and relaxed
again; the change of LAMMPS's virial stress over the strain must equal the condensed modulus
within 1 %.

What LAMMPS measures is the derivative of the Cauchy stress, which differs from the second
derivative of the energy per area (cd-elastic's C, here with --prestress since the true
kinematics contain the -N/l term) by the prestress carried along by the area change:
d sigma_ab / d eps_xx = C_ab,xx - sigma_ab (1 - delta_ax delta_bx) with sigma = -p the stress
before the strain (tension positive). The packing is frictional (mu large enough for no contact
to slide), cohesionless, 200 disks at Phi = 0.80, P / K_N = 0.7 % (the prestress then changes
C11 by 3 %)."""

import json
import subprocess
import sys

import pytest

from analysis_programs import run_json
from lammps_runner import HEAD_2D, ROOT, requires_lammps, run_lammps

STRAIN = 1e-6

SCRIPT = HEAD_2D + """read_data istate.data
pair_style cohesive/disk
pair_coeff * * kn 1e4 kt 1e4 zeta 0.8 mu 100 f0 0 d0 0
neighbor 0.2 bin
neigh_modify every 1 delay 0 check yes
fix int all nve/sphere disc
fix 2d all enforce2d
timestep 4e-4
compute p all pressure NULL virial
variable fmax atom sqrt(fx^2+fy^2)
compute fm all reduce max v_fmax
thermo_style custom step ke c_fm c_p[1] c_p[2] c_p[4]
thermo 10000
# compress to Phi = 0.80 and relax, damped, until every net force is below 1e-9
fix damp all langevin 0 0 0.5 1 omega yes
variable scale equal sqrt(0.6/0.80)
fix def all deform 1 x scale ${scale} y scale ${scale} remap x
run 20000
unfix def
variable quiet equal c_fm<1e-9
fix stop all halt 200 v_quiet == 1 error continue
run 400000
variable state string state0
include ${root}/examples/common/write_state.lmp
run 0
print "P0 $(c_p[1]:%.17g) $(c_p[2]:%.17g) $(c_p[4]:%.17g) $(c_fm:%.3g)"
# the strain, affine, then the relaxation
fix def all deform 1 x scale $(1.0+v_strain:%.17g) remap x
run 100
unfix def
unfix stop
fix stop all halt 200 v_quiet == 1 error continue
run 400000
run 0
print "P1 $(c_p[1]:%.17g) $(c_p[2]:%.17g) $(c_p[4]:%.17g) $(c_fm:%.3g)"
"""


@requires_lammps
def test_strained_packing_stress_change_equals_the_condensed_modulus(tmp_path):
    subprocess.run([sys.executable, f"{ROOT}/examples/common/make_istate.py", "--n", "200",
                    "--phi", "0.6", "--seed", "3", "--out", str(tmp_path / "istate.data")],
                   check=True, capture_output=True)
    run = run_lammps(SCRIPT, tmp_path, variables={"root": ROOT, "strain": STRAIN})
    p0, p1 = run.printed("P0")[0], run.printed("P1")[0]
    assert p0[3] < 1e-9 and p1[3] < 1e-9, "not relaxed"
    assert 0.005 < p0[0] / 1e4 < 0.01    # P / K_N as documented above
    measured = -(p1[:3] - p0[:3]) / STRAIN    # d sigma_xx, d sigma_yy, d sigma_xy over eps_xx
    out = run_json("cd-elastic", tmp_path / "state0", "--kn", 1e4, "--kt", 1e4, "--f0", 0,
                   "--a", 1.0, "--no-modes", "--prestress")["moduli"]
    assert out["solved"] and out["negative_pivots"] == 0
    c = out["C"]
    sigma = -p0[:3]
    expected = [c[0][0], c[1][0] - sigma[1], c[2][0] - sigma[2]]
    assert measured[0] == pytest.approx(expected[0], rel=0.01)
    assert measured[1] == pytest.approx(expected[1], rel=0.01)
    assert measured[2] == pytest.approx(expected[2], abs=0.01 * expected[0])
    # without the prestress term C11 is off by more than the tolerance at this pressure
    plain = run_json("cd-elastic", tmp_path / "state0", "--kn", 1e4, "--kt", 1e4, "--f0", 0,
                     "--a", 1.0, "--no-modes")["moduli"]
    assert abs(plain["C"][0][0] / measured[0] - 1) > 0.01
