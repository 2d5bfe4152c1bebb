"""compute cohesive/equilibrium: the paper's equilibrium criterion (section II.D), and packings
under fix pr/baro that reach it, stopped by LAMMPS's own fix halt.

With F1 = max(F0, P a): every |F_i| < 1e-4 F1, |Gamma_i| < 1e-4 F1 a, |P_I - P_M| < 1e-4 F1/a,
kinetic energy per disk < 5e-8 F1 a (rotational part with the disk inertia m d^2/8).
"""
import math

import numpy as np
import pytest

from lammps_runner import HEAD_2D, read_dump, requires_lammps, run_lammps
from packing_scenes import COHESIONLESS, COHESIVE, KN, LATTICE, packing_scene

pytestmark = requires_lammps

TOLERANCES = np.array([1e-4, 1e-4, 1e-4, 5e-8])
MAX_STEPS = 2000000

EQUILIBRIUM = """compute eq all cohesive/equilibrium baro baro
variable eq equal c_eq
compute diameter all property/atom diameter
variable disk_area atom PI*c_diameter^2/4
compute solid all reduce sum v_disk_area
variable phi equal c_solid/vol
thermo_style custom step v_phi f_baro[1] c_eq[1] c_eq[2] c_eq[3] c_eq[4] pxx pyy
thermo 50000
"""


# Without cohesion a rattler (a disk with no contact) that leaves the compaction spinning keeps
# its spin for ever: nothing acts on it.  Its kinetic energy alone can hold the mean above
# 5e-8 F1 a, depending on the (chaotic) compaction.  Once the packing has formed, the spin of
# disks without contacts is stopped, as one removes rattlers before judging equilibrium.
STOP_FREE_SPINS = """run 300000
compute contacts all contact/atom
compute spin all property/atom omegaz
variable kept_spin atom c_spin*(c_contacts>0)
run 0 post no
set group all omega 0 0 v_kept_spin
uncompute contacts
"""


def run_to_equilibrium(tag, stop_free_spins=False):
    """Run until fix halt sees c_eq == 1, print the state and dump the disks."""
    prelude = STOP_FREE_SPINS if stop_free_spins else ""
    return prelude + f"""fix stop all halt 100 v_eq == 1 error continue
run {MAX_STEPS}
print "{tag} $(step) ${{eq}} $(c_eq[1]:%.17g) $(c_eq[2]:%.17g) $(c_eq[3]:%.17g) $(c_eq[4]:%.17g) \
$(pxx:%.17g) $(pyy:%.17g) $(v_phi:%.17g)"
write_dump all custom {tag}.dump id radius mass vx vy omegaz fx fy tqz &
  modify format float %.17g
unfix stop
"""


def independent_criteria(run, tag, imposed, f0):
    """The four criteria from the dumped disks, with numpy; the measured pressure from LAMMPS's
    own pressure tensor."""
    step, eq, *vector, pxx, pyy, phi = run.printed(tag)[0]
    d = read_dump(run.path(f"{tag}.dump"))[-1][2]
    a = 2.0 * d["radius"].max()
    f1 = max(f0, imposed * a)
    inertia = 0.5 * d["mass"] * d["radius"] ** 2
    kinetic = 0.5 * d["mass"] * (d["vx"] ** 2 + d["vy"] ** 2) + 0.5 * inertia * d["omegaz"] ** 2
    expected = np.array([np.hypot(d["fx"], d["fy"]).max() / f1, np.abs(d["tqz"]).max() / (f1 * a),
                         abs(imposed - 0.5 * (pxx + pyy)) * a / f1, kinetic.mean() / (f1 * a)])
    return step, eq, np.array(vector), expected, (pxx, pyy), phi, f1 / a


def assert_equilibrated(run, tag, imposed, f0, components=None):
    """`components`: the imposed (xx, yy) when they differ; `imposed` is then their mean."""
    step, eq, vector, expected, stresses, phi, stress_unit = independent_criteria(run, tag,
                                                                                  imposed, f0)
    assert step < MAX_STEPS and eq == 1.0, "fix halt stopped the run on the criterion"
    assert f"Fix halt condition for fix-id stop met on step {int(step)}" in run.output
    np.testing.assert_allclose(vector[[0, 1, 3]], expected[[0, 1, 3]], rtol=1e-9)
    assert vector[2] == pytest.approx(expected[2], abs=1e-12)
    assert np.all(expected < TOLERANCES), expected
    # each stress-controlled axis individually, by LAMMPS's own pressure tensor
    for sigma, target in zip(stresses, components or (imposed, imposed)):
        assert abs(sigma - target) < 2e-4 * stress_unit, (sigma, target)
    return phi


def test_cohesionless_packing_reaches_the_imposed_stress(tmp_path, packing_data):
    """Method 1 without cohesion: 150 disks at Phi_I = 0.27, P/K_N = 1e-5 applied at once,
    F1 = P a."""
    script = packing_scene(packing_data, COHESIONLESS, "aniso 0.1") + EQUILIBRIUM + (
        run_to_equilibrium("EQ", stop_free_spins=True))
    run = run_lammps(script, tmp_path)
    phi = assert_equilibrated(run, "EQ", imposed=0.1, f0=0.0)
    assert 0.75 < phi < 0.85    # a dense frictional packing (mu = 0.5)


def test_anisotropic_stresses_are_reached_axis_by_axis(tmp_path, packing_data):
    """x 0.12 y 0.08: each axis has its own equation; F1 = P a with P the mean, 0.1."""
    script = packing_scene(packing_data, COHESIONLESS, "x 0.12 y 0.08") + EQUILIBRIUM + (
        run_to_equilibrium("EQ", stop_free_spins=True))
    run = run_lammps(script, tmp_path)
    assert_equilibrated(run, "EQ", imposed=0.1, f0=0.0, components=(0.12, 0.08))


def test_cohesive_packing_equilibrates_at_P_star_0_01_then_at_zero_stress(tmp_path, packing_data):
    """Method 1 with cohesion (F0 = 1, kappa = 1e4, F1 = F0): P* = 0.01 applied at once, then
    the stress is released: the cohesive aggregate relaxes at sigma = 0, expanding slightly."""
    script = packing_scene(packing_data, COHESIVE, "aniso 0.01") + EQUILIBRIUM + (
        run_to_equilibrium("LOADED") + "unfix baro\nfix baro all pr/baro aniso 0.0\n"
        + run_to_equilibrium("RELEASED"))
    run = run_lammps(script, tmp_path)
    loaded = assert_equilibrated(run, "LOADED", imposed=0.01, f0=1.0)
    released = assert_equilibrated(run, "RELEASED", imposed=0.0, f0=1.0)
    assert 0.99 * loaded < released < loaded


def test_criteria_on_a_lattice_with_one_disk_displaced_and_spinning(tmp_path):
    """Unit disks (m = 1) at spacing 0.999, frictionless, f0 = 0. Disk 1 moved by 5e-4 towards
    its right neighbour has overlaps 1.5e-3 and 5e-4, a net force K_N * 1e-3 = 10 along x,
    less what its two tilted contacts along y push back (2 K_N (d - r) delta / r); spinning
    at omega = 2 (no torque without friction) its kinetic energy is (m r^2/2) omega^2/2 = 0.25,
    2.5e-3 per disk (a sphere's inertia 2/5 m r^2 would give 2e-3). No baro: no pressure term."""
    script = LATTICE + """set atom 1 x 0.0005
set atom 1 omega 0 0 2.0
compute unit all cohesive/equilibrium f1 1.0
compute scaled all cohesive/equilibrium f1 2.0 length 0.25
thermo_style custom step c_unit c_scaled
run 0
print "UNIT $(c_unit[1]:%.17g) $(c_unit[2]:%.17g) $(c_unit[3]:%.17g) $(c_unit[4]:%.17g) $(c_unit)"
print "SCALED $(c_scaled[1]:%.17g) $(c_scaled[2]:%.17g) $(c_scaled[3]:%.17g) $(c_scaled[4]:%.17g)"
print "UNITS $(c_unit[5]:%.17g) $(c_unit[6]:%.17g) $(c_scaled[5]:%.17g) $(c_scaled[6]:%.17g)"
"""
    run = run_lammps(script, tmp_path)
    kinetic = 0.5 * 0.125 * 2.0 ** 2 / 100
    spacing, delta = 0.999, 5e-4
    r = math.hypot(spacing, delta)
    force = KN * ((1.0 - spacing + delta) - (1.0 - spacing - delta)) - 2 * KN * (1 - r) * delta / r
    np.testing.assert_allclose(run.printed("UNIT")[0], [force, 0.0, 0.0, kinetic, 0.0],
                               rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(run.printed("SCALED")[0], [force / 2, 0.0, 0.0, kinetic / 0.5],
                               rtol=1e-9, atol=1e-12)
    # elements 5 and 6: the units used (a = the largest diameter, 1, unless given)
    np.testing.assert_allclose(run.printed("UNITS")[0], [1.0, 1.0, 2.0, 0.25], rtol=1e-15)


def test_tolerance_scales_the_force_criteria_and_the_kinetic_one_squared(tmp_path):
    """The lattice's disk 1 moved by 6e-9 (net force ~1.2e-4 F1) and spinning with kinetic
    energy 1e-7 per disk: fails the paper's criterion; tolerance T holds when 1.2e-4 < T and
    1e-7 < 5e-8 (T/1e-4)^2: 1.8e-4 holds (a linear scaling of the kinetic one would not),
    1.3e-4 does not (kinetic), 1e-3 does.  The ratios themselves do not depend on T."""
    omega = math.sqrt(2 * 1e-7 * 100 / 0.125)   # (1/2)(m r^2/2) w^2 = 1e-5 over 100 disks
    tolerances = [None, 1.3e-4, 1.8e-4, 1e-3]
    computes = "\n".join(f"compute t{k} all cohesive/equilibrium f1 1.0"
                          + (f" tolerance {t}" if t else "") for k, t in enumerate(tolerances))
    prints = "\n".join(f'print "T{k} $(c_t{k}[1]:%.17g) $(c_t{k}[4]:%.17g) $(c_t{k})"'
                       for k in range(len(tolerances)))
    script = LATTICE + f"""set atom 1 x 6e-9
set atom 1 omega 0 0 {omega:.17g}
{computes}
thermo_style custom step c_t0 c_t1 c_t2 c_t3
run 0
{prints}
"""
    run = run_lammps(script, tmp_path)
    rows = [run.printed(f"T{k}")[0] for k in range(len(tolerances))]
    force, kinetic = rows[0][0], rows[0][1]
    assert 1e-4 < force < 1.3e-4 and kinetic == pytest.approx(1e-7, rel=1e-9)
    for row in rows:
        assert row[:2] == pytest.approx([force, kinetic], rel=1e-15)
    assert [row[2] for row in rows] == [0.0, 0.0, 1.0, 1.0]
    assert kinetic > 5e-8 * 1.8   # a linear scaling of the kinetic tolerance would fail T2


@pytest.mark.parametrize("fix", ["viscous 1.0", "langevin 0.0 0.0 1.0 123 omega yes",
                                 "viscous/disk 1.0"])
def test_a_damping_fix_is_named_in_a_warning(tmp_path, fix):
    """The criterion counts every per-atom force: with a damping fix defined, a disk creeping
    under it looks balanced.  LAMMPS warns, naming the fix."""
    script = LATTICE + f"fix damp all {fix}\ncompute eq all cohesive/equilibrium f1 1.0\n" \
        "thermo_style custom step c_eq\nrun 0\nunfix damp\nrun 0\n"
    run = run_lammps(script, tmp_path)
    style = fix.split()[0]
    warnings = [line for line in run.output.splitlines() if "WARNING" in line
                and "cohesive/equilibrium" in line]
    assert len(warnings) == 1, warnings  # the second run, without the fix, is not warned about
    assert f"fix damp (style {style}) adds forces that the criterion counts" in warnings[0]


# ---------------------------------------------------------------------------------------------
# NaN never passes: a NaN compares false with everything (std::max(x, NaN) is x), so the
# criterion carries it instead of dropping it


# inf - inf: LAMMPS's variables raise no error on exp overflow, so this is a NaN
NAN_VARIABLES = """variable nan equal exp(1000)-exp(1000)
variable nan_atom atom exp(1000)-exp(1000)
group first id 1
"""

NAN_CASES = {
    # where the NaN is put, how the state is evaluated, the elements (1-4) that must be NaN
    "force": ("fix nan first setforce v_nan NULL NULL", "run 0 post no", [1]),
    # the kinetic energy, and the kinetic part of fix pr/baro's measured stress
    "velocity": ("set atom 1 vx v_nan_atom", "run 0 post no", [3, 4]),
    "spin": ("set atom 1 omega 0 0 v_nan_atom", "run 0 post no", [4]),
    # a step with friction: the NaN spin enters the tangential spring, hence the torque, the
    # force and the contact virial
    "torque": ("set atom 1 omega 0 0 v_nan_atom", "run 1 post no", [1, 2, 3, 4]),
}


@pytest.mark.parametrize("case", sorted(NAN_CASES))
def test_a_nan_fails_the_criterion(tmp_path, case):
    """The balanced lattice at rest (every criterion 0 but for round-off; undamped, frictional
    contacts) with one NaN: each element it enters is NaN, the others are not, the scalar is
    0."""
    command, evaluation, nan_elements = NAN_CASES[case]
    script = LATTICE.replace("zeta 0.8 mu 0 ", "zeta 0 mu 0.5 ") + NAN_VARIABLES + """
fix baro all pr/baro aniso 10.01001 mass 3.0
compute eq all cohesive/equilibrium f1 1.0 baro baro
thermo_style custom step c_eq
timestep 1e-3
run 0 post no
print "BEFORE $(c_eq) $(c_eq[1]) $(c_eq[2]) $(c_eq[3]) $(c_eq[4])"
""" + command + "\n" + evaluation + """
print "AFTER $(c_eq) $(c_eq[1]) $(c_eq[2]) $(c_eq[3]) $(c_eq[4])"
"""
    run = run_lammps(script, tmp_path)
    before, after = run.printed("BEFORE")[0], run.printed("AFTER")[0]
    assert before[0] == 1.0 and np.all(before[1:] < TOLERANCES), before  # balanced before
    assert after[0] == 0.0, after
    for k in range(1, 5):
        assert np.isnan(after[k]) == (k in nan_elements), (k, after)


def test_fix_halt_does_not_stop_a_gas_with_a_nan(tmp_path):
    """200 disks of a gas at rest (no contact, every criterion 0) but for one NaN force on a
    disk that is not integrated (so that its position stays a number): fix halt on c_eq == 1
    never fires."""
    script = HEAD_2D + NAN_VARIABLES.replace("group first id 1", "") + """
region box block 0 40 0 40 -0.5 0.5
create_box 1 box
create_atoms 1 random 200 5531 NULL overlap 1.0
set type 1 diameter 0.5
set type 1 density/disc 1.0
group first id 1
group others subtract all first
pair_style cohesive/disk
pair_coeff * * kn 1e4 kt 1e4 zeta 0 mu 0 f0 0 d0 0
neighbor 0.1 bin
fix int others nve/sphere disc
fix 2d all enforce2d
fix nan first setforce v_nan NULL NULL
compute eq all cohesive/equilibrium f1 1.0
variable eq equal c_eq
fix stop all halt 10 v_eq == 1 error continue
thermo_style custom step c_eq
run 100
print "END $(step) $(c_eq)"
"""
    run = run_lammps(script, tmp_path)
    assert run.printed("END")[0].tolist() == [100.0, 0.0]
    assert "Fix halt condition" not in run.output


# ---------------------------------------------------------------------------------------------
# rattlers: contact-free disks may be left out of the criterion


def lattice_with_a_rattler(coeffs="kn 1e4 kt 1e4 zeta 0.8 mu 0 f0 0 d0 0", omega=1.0):
    """The balanced 10 x 10 lattice (spacing s0 = 0.999, at rest) and one disk of diameter 0.3
    (m = 4 r^2 = 0.09 with density/disc 4/pi) at the centre of a lattice square, spinning: its
    gap to each of its four neighbours is h = s0/sqrt(2) - 0.5 - 0.15 = 0.0564, it has no
    contact."""
    lattice = LATTICE.replace("pair_coeff * * kn 1e4 kt 1e4 zeta 0.8 mu 0 f0 0 d0 0",
                              f"pair_coeff * * {coeffs}")
    return lattice + f"""create_atoms 1 single 4.4955 4.4955 0 units box
set atom 101 diameter 0.3
set atom 101 density/disc $(4.0/PI)
set atom 101 omega 0 0 {omega}
"""


RATTLER_GAP = 0.999 / math.sqrt(2) - 0.5 - 0.15
RATTLER_KINETIC = 0.5 * (0.5 * 4 * 0.15 ** 2 * 0.15 ** 2) * 1.0 ** 2   # (m r^2/2) omega^2 / 2


@pytest.mark.parametrize("nprocs", [1, 2])
def test_a_spinning_rattler_is_left_out_with_rattlers_exclude(tmp_path, nprocs):
    """Cohesionless: with rattlers include (the default) the spinning rattler's kinetic energy,
    RATTLER_KINETIC / 101 per disk = 5.0e-6 F1 a, fails criterion 4; with rattlers exclude the
    100 lattice disks at rest are judged alone, the state is equilibrated, and element 7 counts
    the one disk left out."""
    script = lattice_with_a_rattler() + """compute with all cohesive/equilibrium f1 1.0
compute without all cohesive/equilibrium f1 1.0 rattlers exclude
thermo_style custom step c_with c_without
run 0
print "WITH $(c_with) $(c_with[4]:%.17g) $(c_with[7])"
print "WITHOUT $(c_without) $(c_without[1]) $(c_without[2]) $(c_without[4]) $(c_without[7])"
"""
    run = run_lammps(script, tmp_path, nprocs=nprocs)
    eq, kinetic, left_out = run.printed("WITH")[0]
    assert eq == 0.0 and left_out == 0.0
    assert kinetic == pytest.approx(RATTLER_KINETIC / 101, rel=1e-12)
    eq, force, moment, kinetic, left_out = run.printed("WITHOUT")[0]
    assert eq == 1.0 and left_out == 1.0 and kinetic == 0.0
    assert force < 1e-9 and moment == 0.0


@pytest.mark.parametrize("nprocs", [1, 2])
@pytest.mark.parametrize("value", ["v_nan_atom", "v_inf_atom"])
def test_a_non_finite_rattler_fails_the_criterion_with_rattlers_exclude(tmp_path, value, nprocs):
    """The contact-free disk spins at a NaN (or infinite) rate, which no force carries (no
    friction): rattlers exclude must not leave it out.  It is judged, its kinetic element is
    non-finite, the scalar is 0 and fix halt on c_eq == 1 never stops the run."""
    script = lattice_with_a_rattler() + NAN_VARIABLES + f"""variable inf_atom atom exp(1000)
set atom 101 omega 0 0 {value}
compute eq all cohesive/equilibrium f1 1.0 rattlers exclude tolerance 1e6
variable e equal c_eq
fix h all halt 1 v_e == 1 error continue
thermo_style custom step c_eq c_eq[4] c_eq[7]
timestep 1e-3
run 5
print "END $(step) $(c_eq) $(c_eq[4]) $(c_eq[7])"
"""
    run = run_lammps(script, tmp_path, nprocs=nprocs)
    step, eq, kinetic, left_out = run.printed("END")[0]
    assert step == 5 and eq == 0.0 and left_out == 0.0
    assert not np.isfinite(kinetic)
    assert "Fix halt condition" not in run.output


@pytest.mark.parametrize("nprocs", [1, 2])
@pytest.mark.parametrize("ratio, equilibrated", [(0.99, 1.0), (1.01, 0.0)])
def test_moment_criterion_on_both_sides_of_1e_4_F1_a(tmp_path, ratio, equilibrated, nprocs):
    """Two unit disks (m = 1, a = 1) at their equilibrium overlap F0/K_N, with rolling
    resistance only: one step at relative spin w loads the rolling spring by w dt, a moment
    K_r w dt on each disk (below the limit mu_r N^e = 0.5).  Spins and velocities are then
    zeroed, and the state evaluated without a step: forces balance, no kinetic energy, so only
    the moment decides.  A moment of 0.99e-4 F1 a holds, 1.01e-4 F1 a does not."""
    kr, dt = 1.0, 1e-3
    moment = ratio * 1e-4
    w = moment / (kr * dt)
    script = HEAD_2D + f"""region box block -3 3 -3 3 -0.5 0.5
create_box 1 box
create_atoms 1 single 0 0 0
create_atoms 1 single {1.0 - 1e-4:.17g} 0 0
set type 1 diameter 1.0
set type 1 density/disc $(4.0/PI)
pair_style cohesive/disk
pair_coeff * * kn 1e4 kt 1e4 zeta 0.8 mu 0 f0 1 d0 1e-3 kr {kr} mur 0.5
neighbor 0.1 bin
fix int all nve/disk
timestep {dt}
set atom 1 omega 0 0 {-w / 2:.17g}
set atom 2 omega 0 0 {w / 2:.17g}
run 1
set group all omega 0 0 0
velocity all set 0 0 0
compute eq all cohesive/equilibrium f1 1.0
thermo_style custom step c_eq
run 0 post no
print "EQ $(c_eq) $(c_eq[1]:%.17g) $(c_eq[2]:%.17g) $(c_eq[4]:%.17g)"
"""
    eq, force, measured, kinetic = run_lammps(script, tmp_path, nprocs=nprocs).printed("EQ")[0]
    assert measured == pytest.approx(kr * w * dt, rel=1e-9)
    assert force < 1e-9 and kinetic == 0.0
    assert eq == equilibrated


@pytest.mark.parametrize("d0, left_out", [(0.06, 0), (0.05, 1)])
def test_a_disk_within_the_attraction_range_is_not_a_rattler(tmp_path, d0, left_out):
    """With cohesion a contact is any gap h < d0 (the pair style's interaction range): the disk
    at h = 0.0564 from its neighbours interacts with them for d0 = 0.06 and is contact-free for
    d0 = 0.05."""
    assert left_out == (RATTLER_GAP >= d0)
    script = lattice_with_a_rattler(f"kn 1e4 kt 1e4 zeta 0.8 mu 0 f0 1 d0 {d0}") + """
compute eq all cohesive/equilibrium f1 1.0 rattlers exclude
thermo_style custom step c_eq
run 0
print "LEFT $(c_eq[7])"
"""
    assert run_lammps(script, tmp_path).printed("LEFT")[0][0] == left_out


def test_a_gas_is_not_equilibrated_with_rattlers_exclude(tmp_path):
    """Every disk contact-free: nothing is left to judge, the kinetic element is NaN and the
    scalar 0, however still the gas (here at rest)."""
    script = LATTICE.replace("lattice sq $(1.0/0.999^2)", "lattice sq 0.25") + """
compute eq all cohesive/equilibrium f1 1.0 rattlers exclude
thermo_style custom step c_eq
run 0
print "GAS $(c_eq) $(c_eq[4]) $(c_eq[7])"
"""
    eq, kinetic, left_out = run_lammps(script, tmp_path).printed("GAS")[0]
    assert eq == 0.0 and np.isnan(kinetic) and left_out == 100


COMPUTE_BAD_INPUT = {
    "unknown keyword": ("compute eq all cohesive/equilibrium tol 1e-3",
                        "unknown keyword 'tol'"),
    "zero tolerance": ("compute eq all cohesive/equilibrium f1 1.0 tolerance 0",
                       "tolerance must be > 0, got 0"),
    "negative f1": ("compute eq all cohesive/equilibrium f1 -1", "f1 must be > 0, got -1"),
    "zero length": ("compute eq all cohesive/equilibrium length 0", "length must be > 0, got 0"),
    "missing value": ("compute eq all cohesive/equilibrium baro", "keyword 'baro' needs a value"),
    "baro is not pr/baro": ("compute eq all cohesive/equilibrium baro int",
                            "baro 'int' is not a fix pr/baro"),
    "no f0 and no f1": ("pair_style zero 1.0\npair_coeff * *\n"
                        "compute eq all cohesive/equilibrium",
                        "no f1 given and the pair style has no f0"),
    "F1 is zero": ("compute eq all cohesive/equilibrium", "must be > 0: give f1"),
    # an empty group would be "equilibrated" at once (no force, no disk)
    "empty group": ("group nothing empty\ncompute eq nothing cohesive/equilibrium f1 1.0",
                    "group 'nothing' is empty"),
    "rattlers": ("compute eq all cohesive/equilibrium f1 1.0 rattlers some",
                 "rattlers must be 'include' or 'exclude', got 'some'"),
}


@pytest.mark.parametrize("case", sorted(COMPUTE_BAD_INPUT))
def test_bad_input_is_a_clear_error(tmp_path, case):
    command, message = COMPUTE_BAD_INPUT[case]
    script = LATTICE + command + "\nthermo_style custom step c_eq\nrun 0\n"
    run = run_lammps(script, tmp_path, check=False)
    assert run.returncode != 0
    assert run.error() is not None and message in run.error(), run.error()
