"""Bad input to cohesive/disk gives a LAMMPS ERROR naming the problem, never a crash or a run."""
import pytest

from lammps_runner import HEAD_2D, requires_lammps, run_lammps

pytestmark = requires_lammps

GOOD = "kn 1e4 kt 1e4 zeta 0.8 mu 0.5 f0 1 d0 1e-3"


def script(coeffs=GOOD, dimension=2, atom_style="sphere", comm="comm_modify vel yes",
           skin=0.2, pair_style="cohesive/disk"):
    z = "-0.5 0.5" if dimension == 2 else "-2 2"
    mass = "mass * 1.0" if atom_style == "atomic" else ""
    return f"""plugin load ${{plugin}}
units lj
dimension {dimension}
atom_style {atom_style}
boundary p p p
{comm}
region box block -2 2 -2 2 {z}
create_box 1 box
create_atoms 1 single 0 0 0
create_atoms 1 single 0.9999 0 0
{mass}
neighbor {skin} bin
pair_style {pair_style}
pair_coeff * * {coeffs}
run 0
"""


@pytest.mark.parametrize("coeffs, message", [
    ("kn 1e4 kt 1e4 zeta 0.8 mu 0.5 f0 1", "'d0' is required"),
    ("kt 1e4 zeta 0.8 mu 0.5 f0 1 d0 1e-3", "'kn' is required"),
    (GOOD + " gamma 3", "unknown pair_coeff keyword 'gamma'"),
    (GOOD + " kr", "'kr' needs a value"),
    (GOOD.replace("kn 1e4", "kn -1e4"), "kn must be >= 0, got -10000"),
    (GOOD.replace("kn 1e4", "kn 0"), "kn must be > 0"),
    (GOOD.replace("f0 1", "f0 -1"), "f0 must be >= 0"),
    (GOOD.replace("d0 1e-3", "d0 -1e-3"), "d0 must be >= 0"),
    (GOOD.replace("d0 1e-3", "d0 0"), "needs an attraction range d0 > 0"),
    (GOOD.replace("mu 0.5", "mu -0.5"), "mu must be >= 0"),
    (GOOD.replace("zeta 0.8", "zeta -1"), "zeta must be >= 0"),
    (GOOD.replace("mu 0.5", "mu nan"), "instead of 'nan'"),
    (GOOD.replace("mu 0.5", "mu abc"), "Expected floating point parameter"),
    (GOOD + " kr 1.0", "kr and mur go together: 'mur' is missing"),
    (GOOD + " mur 0.01", "kr and mur go together: 'kr' is missing"),
    (GOOD + " kr 1.0 mur -0.01", "mur must be >= 0"),
    (GOOD + " kr 0 mur 0.01", "mur 0.01 > 0 needs kr > 0"),
    (GOOD.replace("kt 1e4", "kt 0"), "mu 0.5 > 0 needs kt > 0"),
    (GOOD + " mu 0.3", "'mu' given twice"),
])
def test_bad_pair_coeff_is_named(tmp_path, coeffs, message):
    run = run_lammps(script(coeffs=coeffs), tmp_path, check=False)
    assert run.returncode != 0
    assert message in run.output, run.error()


@pytest.mark.parametrize("kwargs, message", [
    (dict(dimension=3), "requires 'dimension 2'"),
    (dict(atom_style="atomic"), "requires atom attributes radius, rmass, omega"),
    (dict(comm=""), "comm_modify vel yes"),
    (dict(skin=5e-4), "skin 0.0005 must exceed the attraction range d0 0.001"),
    (dict(pair_style="cohesive/disk 2.5"), "unknown keyword '2.5' (expected radius/max)"),
])
def test_bad_setup_is_named(tmp_path, kwargs, message):
    run = run_lammps(script(**kwargs), tmp_path, check=False)
    assert run.returncode != 0
    assert message in run.output, run.error()


def test_friction_can_be_switched_on_between_runs_of_a_scene_without_history(tmp_path):
    """No history was kept while friction was off, so it starts from zero: exact."""
    text = script(coeffs="kn 1e4 kt 1e4 zeta 0.8 mu 0 f0 1 d0 1e-3") + \
        "pair_coeff * * kn 1e4 kt 1e4 zeta 0.8 mu 0.5 f0 1 d0 1e-3\nrun 10\n"
    run_lammps(text, tmp_path)


def test_rolling_switched_on_after_history_was_set_up_without_it_is_refused(tmp_path):
    text = script() + f"pair_coeff * * {GOOD} kr 1 mur 0.01\nrun 0\n"
    run = run_lammps(text, tmp_path, check=False)
    assert run.returncode != 0 and "mur was switched on after" in run.output


def two_disk_scene(coeffs=GOOD, second="0.9999 0 0", extra=""):
    return HEAD_2D + f"""region box block -2 2 -2 2 -0.5 0.5
create_box 1 box
create_atoms 1 single 0 0 0
create_atoms 1 single {second}
set type 1 diameter 1.0
set type 1 density/disc 1.0
neighbor 0.2 bin
pair_style cohesive/disk
pair_coeff * * {coeffs}
fix 1 all nve/sphere disc
fix 2 all enforce2d
timestep 2e-4
{extra}
"""


@pytest.mark.parametrize("nprocs", [1, 2])
def test_coincident_disks_stop_the_run_naming_them(tmp_path, nprocs):
    run = run_lammps(two_disk_scene(second="0 0 0", extra="run 10"), tmp_path, nprocs=nprocs,
                     check=False)
    assert run.returncode != 0
    assert "disks 1 and 2 are at distance 0" in run.output, run.output[-1500:]
    assert "nan" not in run.output.lower().replace("nanoseconds", "")


def test_minimize_with_contact_history_is_refused(tmp_path):
    run = run_lammps(two_disk_scene(extra="minimize 0 1e-10 1000 10000"), tmp_path, check=False)
    assert run.returncode != 0
    assert "minimize cannot be used with mu > 0" in run.output, run.error()


def test_minimize_ignores_stale_velocities_and_finds_the_pair_equilibrium(tmp_path):
    """Without history a minimization is exact: two disks approaching at +-0.2 (the viscous
    force of those velocities would shift the balance) relax to the adhesive equilibrium
    overlap h0 = F0/K_N (eq. (h0)), whatever the velocities."""
    coeffs = "kn 1e4 kt 1e4 zeta 0.8 mu 0 f0 1 d0 1e-3"
    extra = """set atom 1 vx 0.2
set atom 2 vx -0.2
min_modify dmax 1e-4
minimize 0 1e-12 10000 100000
variable h equal sqrt((x[2]-x[1])^2+(y[2]-y[1])^2)-1
print "GAP $(v_h:%.12g)"
"""
    run = run_lammps(two_disk_scene(coeffs=coeffs, extra=extra), tmp_path)
    assert run.printed("GAP")[0, 0] == pytest.approx(-1.0 / 1e4, rel=1e-6)


def test_time_step_warning_counts_the_tangential_stiffness(tmp_path):
    """kt 1e8 with kn 1e4: the tangential mode (omega^2 = 3 K_T/m_eff, m_eff = pi/8) has a
    period of 2.3e-4, so dt = 2e-4 does not resolve it; the normal period is 0.039."""
    stiff = run_lammps(two_disk_scene(coeffs=GOOD.replace("kt 1e4", "kt 1e8"), extra="run 0"),
                       tmp_path / "stiff")
    assert "exceeds 1/10 of the shortest period" in stiff.output
    paper = run_lammps(two_disk_scene(extra="run 0"), tmp_path / "paper")
    assert "exceeds 1/10" not in paper.output


def test_fix_adapt_cannot_push_d0_beyond_the_skin(tmp_path):
    extra = """variable range equal ramp(1e-3,0.5)
fix grow all adapt 1 pair cohesive/disk d0 * * v_range
run 100
"""
    run = run_lammps(two_disk_scene(extra=extra), tmp_path, check=False)
    assert run.returncode != 0
    assert "skin 0.2 must exceed the attraction range d0" in run.output, run.error()


@pytest.mark.parametrize("integrator, warned", [
    ("fix 1 all nve/sphere", True), ("fix 1 all nve/sphere disc", False),
    ("fix 1 all nvt/sphere temp 1e-6 1e-6 1.0", True),
    ("fix 1 all nvt/sphere temp 1e-6 1e-6 1.0 disc", False)])
def test_sphere_inertia_for_disks_is_warned_about(tmp_path, integrator, warned):
    """Without 'disc' LAMMPS's sphere integrators give the spins 2/5 m R^2 instead of the disk's
    1/2: silently wrong rotations and rolling."""
    text = two_disk_scene(extra="run 0").replace("fix 1 all nve/sphere disc", integrator)
    run = run_lammps(text, tmp_path)
    assert ("moment of inertia of spheres, 0.4 m R^2" in run.output) == warned, run.output[-800:]


@pytest.mark.parametrize("skin, warned", [(0.2, False), (0.004, True)])
def test_a_skin_below_five_attraction_ranges_is_warned_about(tmp_path, skin, warned):
    text = two_disk_scene(extra="run 0").replace("neighbor 0.2 bin", f"neighbor {skin} bin")
    run = run_lammps(text, tmp_path)
    assert ("is less than 5 times the attraction range" in run.output) == warned
