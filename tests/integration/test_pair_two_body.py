"""Two-disk facts of the interaction law, against analytic results (SPEC, paper section II.B)."""
import math
import re

import numpy as np
import pytest

from cohesive_disk import PairKind
from lammps_runner import HEAD_2D, read_dump, requires_lammps, run_lammps

pytestmark = requires_lammps

KN, F0, D0 = 1.0e4, 1.0, 1.0e-3
UNIT_DISC_DENSITY = 4.0 / math.pi  # set density/disc: m = pi r^2 rho = d^2 for d = 1


def two_disks(x1, x2, d1=1.0, d2=1.0, box=5.0):
    return HEAD_2D + f"""
region box block -{box} {box} -{box} {box} -0.5 0.5
create_box 1 box
create_atoms 1 single {x1} 0 0
create_atoms 1 single {x2} 0 0
set atom 1 diameter {d1}
set atom 2 diameter {d2}
set atom * density/disc {UNIT_DISC_DENSITY}
neighbor 0.2 bin
neigh_modify every 1 delay 0 check yes
"""


def test_equilibrium_deflection_is_F0_over_KN(tmp_path):
    """An isolated adhesive pair comes to rest at h0 = -F0/K_N (eq. (h0)), any sizes."""
    script = two_disks(-0.4, 0.3502, d1=0.8, d2=0.7) + f"""
pair_style cohesive/disk
pair_coeff * * kn {KN} kt {KN} zeta 0.8 mu 0.5 f0 {F0} d0 {D0}
fix 1 all nve/sphere disc
fix 2 all enforce2d
timestep 2e-3
run 20000
variable gap equal sqrt((x[2]-x[1])^2+(y[2]-y[1])^2)-0.75
print "GAP ${{gap}}"
"""
    gap = run_lammps(script, tmp_path).printed("GAP")[0, 0]
    assert gap == pytest.approx(-F0 / KN, rel=1e-6)


def test_normal_force_piecewise_and_pull_off_force_is_F0(tmp_path):
    """N(h): -K_N h - F0 in contact, -F0 (1 - h/D0) across the gap, 0 beyond D0."""
    gaps = np.array([-3e-4, -1e-4, -1e-6, 1e-9, 2e-4, 5e-4, 9.99e-4, 1.2e-3, 5e-3])
    # many independent pairs, far apart in one box
    script = HEAD_2D + """
region box block 0 40 0 40 -0.5 0.5
create_box 1 box
"""
    for k, h in enumerate(gaps):
        y = 2.0 + 4.0 * k
        script += f"create_atoms 1 single 2.0 {y} 0\ncreate_atoms 1 single {3.0 + h!r} {y} 0\n"
    script += f"""set atom * diameter 1.0
set atom * density/disc {UNIT_DISC_DENSITY}
neighbor 0.2 bin
pair_style cohesive/disk
pair_coeff * * kn {KN} kt {KN} zeta 0.8 mu 0.5 f0 {F0} d0 {D0}
compute ids all property/local patom1 patom2
compute pf all pair/local p1 p2 p3 p4 p5 p6 p7
dump d all local 1 pairs.dump c_ids[1] c_ids[2] c_pf[*]
run 0
"""
    run = run_lammps(script, tmp_path)
    _, _, cols = read_dump(run.path("pairs.dump"))[0]
    by_gap = {round(float(h), 12): (n, k) for h, n, k in zip(cols["c_pf[6]"], cols["c_pf[1]"],
                                                             cols["c_pf[7]"])}
    for h in gaps:
        if h > D0:
            entry = [v for g, v in by_gap.items() if abs(g - h) < 1e-9]
            assert not entry or entry[0] == (0.0, PairKind.NONE)
            continue
        n, kind = next(v for g, v in by_gap.items() if abs(g - h) < 1e-9)
        expected = -KN * h - F0 if h < 0 else -F0 * (1 - h / D0)
        assert n == pytest.approx(expected, rel=1e-6, abs=1e-9)
        assert kind == (PairKind.CONTACT if h < 0 else PairKind.DISTANT)
    # the largest tensile force is F0, reached as the contact opens
    assert min(v[0] for v in by_gap.values()) == pytest.approx(-F0, rel=1e-3)


def test_damping_coefficient_uses_reduced_mass(tmp_path):
    """N^v = -zeta sqrt(4 K_N m_i m_j/(m_i+m_j)) n.(v_j - v_i) (eq. (damping))."""
    zeta, d1, d2, vrel = 0.8, 1.0, 0.6, 0.01
    script = two_disks(-0.4, -0.4 + 0.5 * (d1 + d2) - 5e-5, d1=d1, d2=d2) + f"""
velocity all set 0 0 0
set atom 2 vx {vrel}
pair_style cohesive/disk
pair_coeff * * kn {KN} kt {KN} zeta {zeta} mu 0.5 f0 {F0} d0 {D0}
compute pf all pair/local p3 p6
compute nv all reduce sum c_pf[1] inputs local
thermo_style custom step c_nv
run 0
variable nv equal c_nv
print "NV ${{nv}}"
"""
    nv = run_lammps(script, tmp_path).printed("NV")[0, 0]
    m1, m2 = d1 ** 2, d2 ** 2
    assert nv == pytest.approx(-zeta * math.sqrt(4 * KN * m1 * m2 / (m1 + m2)) * vrel, rel=1e-9)


@pytest.mark.parametrize("nprocs", [1, 2])
def test_damping_follows_masses_that_change_between_list_builds(tmp_path, nprocs):
    """The force loop keeps sqrt(m_eff) per pair of the neighbor list: while fix adapt grows
    disk 2 (diameter and mass) on every step without a rebuild of the list, the force applied
    must still be the law's with the masses of that step, recomputed here from the dumped
    state (positions, velocities, radii and masses of the same step)."""
    zeta, d1, d2, DT = 0.8, 1.0, 0.6, 1e-4
    head = two_disks(-0.4, -0.4 + 0.5 * (d1 + d2) - 5e-5, d1=d1, d2=d2)
    assert "atom_style sphere\n" in head
    script = head.replace("atom_style sphere\n", "atom_style sphere 1\n") + f"""
velocity all set 0 0 0
set atom 2 vx -0.002
group two id 2
pair_style cohesive/disk
pair_coeff * * kn {KN} kt 0 zeta {zeta} mu 0 f0 {F0} d0 {D0}
fix 1 all nve/sphere disc
fix 2 all enforce2d
variable d equal {d2}*(1.0+0.002*step)
fix grow two adapt 1 atom diameter v_d reset no
timestep {DT}
dump d all custom 1 state.dump id x y vx vy radius mass fx fy
dump_modify d sort id format float %.17g
run 20
"""
    run = run_lammps(script, tmp_path, nprocs=nprocs)
    assert re.search(r"Neighbor list builds\s*=\s*0\b", run.output)
    frames = read_dump(run.path("state.dump"))
    masses = {float(cols["mass"][1]) for _, _, cols in frames}
    assert len(masses) == len(frames)  # disk 2's mass changed on every step
    for step, _, cols in frames[1:]:
        x = np.asarray(cols["x"], float)
        v = np.asarray(cols["vx"], float)
        r = np.asarray(cols["radius"], float)
        m = np.asarray(cols["mass"], float)
        dist = x[1] - x[0]
        h = dist - r.sum()
        assert h < 0, step
        f = np.asarray(cols["fx"], float)
        v_half = v - 0.5 * DT * f / m  # the force saw the velocities before the second half kick
        eta = zeta * math.sqrt(4 * KN * m[0] * m[1] / (m[0] + m[1]))
        normal = -KN * h - F0 - eta * (v_half[1] - v_half[0])  # on 2 along +x, repulsive > 0
        assert f[1] == pytest.approx(normal, rel=1e-10), step


def restitution(tmp_path, zeta, steps_per_period):
    v0 = 0.05
    tau = 2 * math.pi * math.sqrt(0.5 / KN)
    dt = tau / steps_per_period
    script = two_disks(-0.6, 0.6) + f"""
velocity all set 0 0 0
set atom 1 vx {v0}
set atom 2 vx {-v0}
pair_style cohesive/disk
pair_coeff * * kn {KN} kt {KN} zeta {zeta} mu 0.5 f0 0 d0 {D0}
fix 1 all nve/sphere disc
fix 2 all enforce2d
timestep {dt}
run {int(0.35 / v0 / dt)}
variable vrel equal vx[2]-vx[1]
print "VREL ${{vrel}}"
"""
    return run_lammps(script, tmp_path).printed("VREL")[0, 0] / (2 * v0)


@pytest.mark.parametrize("zeta", [0.1, 0.5, 0.8])
def test_restitution_without_cohesion(tmp_path, zeta):
    """With F0 = 0 a normal collision restores e_N = exp(-pi zeta / sqrt(1 - zeta^2)) of the
    speed.  Velocity Verlet evaluates the damping with half-step velocities, an error of order
    zeta * omega * dt on the exponent: 1/2000 of the contact period keeps it below 2 zeta %."""
    expected = math.exp(-math.pi * zeta / math.sqrt(1 - zeta ** 2))
    assert restitution(tmp_path, zeta, 2000) == pytest.approx(expected, rel=2e-2 * zeta)


def test_restitution_converges_at_first_order_in_the_time_step(tmp_path):
    zeta = 0.8
    expected = math.exp(-math.pi * zeta / math.sqrt(1 - zeta ** 2))
    coarse = restitution(tmp_path / "a", zeta, 2000) - expected
    fine = restitution(tmp_path / "b", zeta, 8000) - expected
    assert abs(fine / expected) < 5e-3
    assert coarse / fine == pytest.approx(4.0, rel=0.1)


@pytest.mark.parametrize("factor, separates", [(1.02, True), (0.98, False)])
def test_separation_threshold_is_sqrt2_Vstar_for_unit_masses(tmp_path, factor, separates):
    """Unit-mass disks leaving contact (h = 0) escape the attraction iff their receding speed
    exceeds V* sqrt(2), V* = sqrt(F0 D0) (eq. (vsep)): the well is F0 D0 / 2 deep."""
    vstar = math.sqrt(F0 * D0)
    v = factor * math.sqrt(2) * vstar / 2
    script = two_disks(-0.5, 0.5 + 1e-12) + f"""
velocity all set 0 0 0
set atom 1 vx {-v}
set atom 2 vx {v}
pair_style cohesive/disk
pair_coeff * * kn {KN} kt {KN} zeta 0.8 mu 0.5 f0 {F0} d0 {D0}
fix 1 all nve/sphere disc
fix 2 all enforce2d
timestep 1e-4
variable gap equal x[2]-x[1]-1
run 60000
print "GAP ${{gap}}"
"""
    gap = run_lammps(script, tmp_path).printed("GAP")[0, 0]
    if separates:
        assert gap > 2 * D0
    else:
        assert gap < D0


@pytest.mark.parametrize("across, remap", [(False, "x"), (True, "x"), (False, "v")])
def test_a_deforming_cell_adds_the_affine_relative_velocity(tmp_path, across, remap):
    """Positions remapped by a homogeneous deformation (fix deform remap x, as fix pr/baro
    does) leave the velocities peculiar: the contact sees v_j - v_i + (Ldot/L)(x_j - x_i).
    Two disks at rest, touching (one pair across the periodic boundary, the second case),
    in a cell shrinking at erate -0.01 along x: N^v = -eta (Ldot/L) dx.  With remap v the
    velocities carry the streaming profile already and nothing is added."""
    zeta, erate = 0.8, -0.01
    dx = 1.0 - 5e-5  # x_j - x_i (minimum image): an overlap of 5e-5
    x1 = 4.6 if across else -0.4  # across: disk 2 is on the left edge of the cell (L = 10)
    x2 = x1 + dx - (10.0 if across else 0.0)
    script = two_disks(x1, x2) + f"""
velocity all set 0 0 0
pair_style cohesive/disk
pair_coeff * * kn {KN} kt {KN} zeta {zeta} mu 0.5 f0 {F0} d0 {D0}
fix int all nve/sphere disc
fix shrink all deform 1 x erate {erate} remap {remap}
compute pf all pair/local p3 p6
compute nv all reduce sum c_pf[1] inputs local
thermo_style custom step c_nv
run 0 start 0 stop 1000
variable nv equal c_nv
print "NV ${{nv}}"
"""
    # (fix deform sets its rate from the run's time span: start/stop give run 0 one)
    nv = run_lammps(script, tmp_path).printed("NV")[0, 0]
    eta = zeta * math.sqrt(4 * KN * 1.0 * 1.0 / 2.0)
    expected = 0.0 if remap == "v" else -eta * erate * dx
    assert nv == pytest.approx(expected, rel=1e-9, abs=1e-12)
    if remap == "x":
        assert nv > 0  # the cell pushes the disks together: the damping resists (repulsive)
