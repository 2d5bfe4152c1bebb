"""The pair style sees every contact of disks whose radii change (fix adapt) or refuses to run,
and refuses radii <= 0, naming the disk."""
import pytest

from lammps_runner import requires_lammps, run_lammps

pytestmark = requires_lammps

KN, F0, D0 = 1e4, 1.0, 1e-3


def growing_pair(diameter, pair_style="cohesive/disk", neigh="neigh_modify every 1 delay 0 check no",
                 steps=100):
    """Two disks of diameter 0.5 at distance 1.2 whose diameters follow `diameter` (fix adapt,
    variable of `elapsed`): the scene of issue 33.1."""
    return f"""plugin load ${{plugin}}
units lj
dimension 2
atom_style sphere 1
atom_modify map array
boundary p p p
comm_modify vel yes
region b block 0 20 0 20 -0.5 0.5
create_box 1 b
create_atoms 1 single 5 5 0
create_atoms 1 single 6.2 5 0
set group all diameter 0.5
set group all density/disc 1.2732395447351628
pair_style {pair_style}
pair_coeff * * kn {KN} kt {KN} zeta 0.8 mu 0.5 f0 {F0} d0 {D0}
neighbor 0.2 bin
{neigh}
fix 1 all nve/disk
timestep 2e-4
variable dd equal {diameter}
fix ad all adapt 1 atom diameter v_dd reset yes mass no
variable r1 equal 2*radius[1]
variable gap equal sqrt((x[2]-x[1])^2+(y[2]-y[1])^2)-v_r1
thermo_style custom step v_r1 v_gap pe fmax
thermo_modify norm no
thermo {steps}
run {steps}
"""


# the issue's growth: 0.5 to 1.3 over 100 steps, then 1.3
ISSUE_GROWTH = "0.5+0.8*elapsed/100*(elapsed<100)+0.8*(elapsed>=100)"
# diameters 0.5 (gap 0.7, no interaction) until step 100, then 1.3 at once (gap -0.1)
JUMP = "0.5+0.8*(elapsed>=100)"


@pytest.mark.parametrize("nprocs", [1, 2])
def test_growth_beyond_the_cutoff_stops_naming_both_radii(tmp_path, nprocs):
    """Without a reserve the cutoffs are built for radius 0.25: the first step of growth stops
    the run, naming the radius reached, the one the lists were built for and the keyword."""
    run = run_lammps(growing_pair(ISSUE_GROWTH), tmp_path, nprocs=nprocs, check=False)
    assert run.returncode != 0
    assert ("has radius 0.254 on step 1, larger than the largest radius 0.25 the neighbor "
            "cutoffs were built for") in run.output, run.output[-2000:]
    assert "'pair_style cohesive/disk radius/max R'" in run.output


@pytest.mark.parametrize("nprocs", [1, 2])
def test_reserved_radius_sees_the_overlap_of_grown_disks(tmp_path, nprocs):
    """radius/max 0.65 reserves the cutoff for the final disks: when both jump to diameter 1.3
    at distance 1.2 on step 100 (never in interaction before, at rest), the list built on step
    101 (fix adapt changes radii after the build of its step) holds the pair: the overlap
    h = -0.1 gives N = K_N 0.1 - F0 = 999 on each disk and the energy K_N h^2/2 + F0 h - F0 D0/2
    (no force acted on step 100, so the disks have not moved)."""
    run = run_lammps(growing_pair(JUMP, pair_style="cohesive/disk radius/max 0.65", steps=101),
                     tmp_path, nprocs=nprocs)
    t = run.thermo()
    assert t["Step"][-1] == 101
    h = -0.1
    assert t["v_gap"][-1] == pytest.approx(h, abs=1e-12)
    assert t["Fmax"][-1] == pytest.approx(-KN * h - F0, rel=1e-9)
    assert t["PotEng"][-1] == pytest.approx(0.5 * KN * h * h + F0 * h - 0.5 * F0 * D0, rel=1e-9)


def test_growth_between_list_builds_is_warned_about(tmp_path):
    """With the default displacement check two disks at rest are never re-listed: growth
    between builds is invisible to the lists, and the run says so with the growth."""
    run = run_lammps(growing_pair(JUMP, pair_style="cohesive/disk radius/max 0.65",
                                  neigh="neigh_modify every 1 delay 0 check yes"), tmp_path)
    assert ("disk radii grew by up to 0.4 in the 100 steps since the neighbor lists were "
            "built") in run.output, run.output[-2000:]
    assert "'neigh_modify every 1 delay 0 check no'" in run.output


@pytest.mark.parametrize("text, message", [
    ("radius/max", "keyword 'radius/max' needs a value"),
    ("radius/max -1", "radius/max must be > 0, got -1"),
    ("radius/max 0", "radius/max must be > 0, got 0"),
    ("2.5", "unknown keyword '2.5' (expected radius/max)"),
])
def test_bad_radius_reserve_is_named(tmp_path, text, message):
    run = run_lammps(growing_pair(JUMP, pair_style="cohesive/disk " + text), tmp_path,
                     check=False)
    assert run.returncode != 0
    assert message in run.output, run.error()


DATA = """disks with a bad diameter

2 atoms
1 atom types
0 10 xlo xhi
0 10 ylo yhi
-0.5 0.5 zlo zhi

Atoms # sphere

1 1 {diameter} 1.0 5 5 0
2 1 1.0 1.0 5.9 5 0
"""


@pytest.mark.parametrize("nprocs", [1, 2])
@pytest.mark.parametrize("diameter", ["-1", "0"])
def test_radius_not_positive_is_refused_naming_the_disk(tmp_path, diameter, nprocs):
    """read_data gives disk 1 diameter -1 or 0 (radius -0.5 or 0): under fix nve + enforce2d,
    which do not check radii, the pair style refuses it at setup, naming disk 1."""
    (tmp_path / "bad.data").write_text(DATA.format(diameter=diameter))
    radius = {"-1": "-0.5", "0": "0"}[diameter]
    script = """plugin load ${plugin}
units lj
dimension 2
atom_style sphere
boundary p p p
comm_modify vel yes
read_data bad.data
pair_style cohesive/disk
pair_coeff * * kn 1e4 kt 1e4 zeta 0.8 mu 0.5 f0 1 d0 1e-3
fix 1 all nve
fix 2 all enforce2d
timestep 1e-4
run 10
"""
    run = run_lammps(script, tmp_path, nprocs=nprocs, check=False)
    assert run.returncode != 0
    assert f"disk 1 has radius {radius} on step 0: radii must be > 0" in run.output, \
        run.output[-2000:]
