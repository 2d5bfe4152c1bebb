"""Type pairs I != J not given by pair_coeff take the geometric mean of the I I and J J
coefficients (law_declaration.h mixed_coefficient())."""
import pytest

from lammps_runner import HEAD_2D, requires_lammps, run_lammps

pytestmark = requires_lammps


def two_types(coeffs, h=-1e-3):
    """Disk 1 (type 1) and disk 2 (type 2), unit diameters, at rest with gap h."""
    return HEAD_2D + f"""region box block -3 3 -3 3 -0.5 0.5
create_box 2 box
create_atoms 1 single 0 0 0
create_atoms 2 single {1.0 + h!r} 0 0
set group all diameter 1.0
set group all density/disc 1.2732395447351628
pair_style cohesive/disk
{coeffs}
neighbor 0.2 bin
fix int all nve/disk
timestep 1e-5
run 0
print "F $(fx[2]:%.17g) $(fx[1]:%.17g)"
"""


@pytest.mark.parametrize("nprocs", [1, 2])
def test_unset_pair_takes_the_geometric_mean(tmp_path, nprocs):
    """kn 1e4 and 4e4, f0 1 and 4: the 1-2 contact at overlap 1e-3 pushes disk 2 with
    N = sqrt(1e4 4e4) 1e-3 - sqrt(1 4) = 18 (at rest: no damping, no tangential force)."""
    run = run_lammps(two_types("pair_coeff 1 1 kn 1e4 kt 1e4 zeta 0.8 mu 0.5 f0 1 d0 1e-3\n"
                               "pair_coeff 2 2 kn 4e4 kt 4e4 zeta 0.2 mu 0.3 f0 4 d0 1e-3"),
                     tmp_path, nprocs=nprocs)
    f2, f1 = run.printed("F")[0]
    assert f2 == pytest.approx(2e4 * 1e-3 - 2.0, rel=1e-12) and f1 == -f2


def test_a_feature_one_type_lacks_is_off_between_the_types(tmp_path):
    """Type 2 without cohesion (f0 0): the 1-2 pair at gap 5e-4 < d0 feels no attraction."""
    run = run_lammps(two_types("pair_coeff 1 1 kn 1e4 kt 1e4 zeta 0.8 mu 0.5 f0 1 d0 1e-3\n"
                               "pair_coeff 2 2 kn 1e4 kt 1e4 zeta 0.8 mu 0.5 f0 0 d0 1e-3", h=5e-4),
                     tmp_path)
    assert run.printed("F")[0].tolist() == [0.0, 0.0]


def test_a_pair_without_its_diagonals_is_refused(tmp_path):
    """Mixing needs I I and J J: LAMMPS refuses a scene without them before the pair style."""
    run = run_lammps(two_types("pair_coeff 1 2 kn 1e4 kt 1e4 zeta 0.8 mu 0.5 f0 1 d0 1e-3"),
                     tmp_path, check=False)
    assert run.returncode != 0 and "All pair coeffs are not set" in run.output, run.error()
