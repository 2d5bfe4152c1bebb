"""The potential energy LAMMPS reports for cohesive/disk is the law's potential, summed over
pairs: U(h) = K_N h^2/2 + F0 h - F0 D0/2 in contact (h < 0), -F0 D0 (1 - h/D0)^2 / 2 across the
gap (0 <= h <= D0), 0 beyond; its derivative is minus the normal force.

`thermo pe` in `units lj` is divided by the number of atoms unless `thermo_modify norm no`
(LAMMPS's default for lj units, not a property of the pair style): the checks below use
`norm no` and state the per-atom reading once."""
import numpy as np
import pytest

from lammps_runner import HEAD_2D, read_dump, requires_lammps, run_lammps

pytestmark = requires_lammps

KN, F0, D0 = 1.0e5, 1.0, 1.0e-3


def law_potential(h):
    """Independent numpy evaluation of the pair potential (SPEC: the interaction law)."""
    h = np.asarray(h, dtype=float)
    contact = 0.5 * KN * h ** 2 + F0 * h - 0.5 * F0 * D0
    distant = -0.5 * F0 * D0 * (1.0 - h / D0) ** 2
    return np.where(h < 0, contact, np.where(h <= D0, distant, 0.0))


def energies(norm="no"):
    """The law of the tests, then the potential energy (thermo pe) beside the sum of the
    per-atom energies (c_esum) after run 0."""
    return f"""neighbor 0.2 bin
pair_style cohesive/disk
pair_coeff * * kn {KN} kt {KN} zeta 0.8 mu 0.5 f0 {F0} d0 {D0}
compute eatom all pe/atom
compute esum all reduce sum c_eatom
thermo_style custom step pe c_esum
thermo_modify norm {norm} format float %.15g
run 0
"""


def two_disks(distance, norm="no"):
    return HEAD_2D + f"""region box block -3 3 -3 3 -0.5 0.5
create_box 1 box
create_atoms 1 single 0 0 0
create_atoms 1 single {distance} 0 0
set type 1 diameter 1.0
set type 1 density/disc 1.0
""" + energies(norm)


@pytest.mark.parametrize("gap", [-0.005, -1e-4, 5e-4])
def test_pe_of_two_disks_is_the_law_potential(tmp_path, gap):
    th = run_lammps(two_disks(1.0 + gap), tmp_path).thermo()
    assert th["PotEng"][0] == pytest.approx(law_potential(gap), rel=1e-12)
    assert th["c_esum"][0] == pytest.approx(law_potential(gap), rel=1e-12)


def test_pe_in_lj_units_is_per_atom_by_default(tmp_path):
    """What made pe look 'half' for two disks: LAMMPS normalises thermo by N in lj units."""
    th = run_lammps(two_disks(0.995, norm="yes"), tmp_path).thermo()
    assert th["PotEng"][0] == pytest.approx(law_potential(-0.005) / 2, rel=1e-12)


def collision(newton):
    """Two disks meet head on with zeta = mu = 0 (and so no history), stay in contact, bounce
    and leave through the attraction range; one dump frame per step."""
    return HEAD_2D.replace("newton on", f"newton {newton}") + f"""region box block -3 3 -3 3 -0.5 0.5
create_box 1 box
create_atoms 1 single -0.502 0.01 0
create_atoms 1 single 0.502 -0.01 0
set type 1 diameter 1.0
set type 1 density/disc 1.0
velocity all set 0 0 0
set atom 1 vx 0.05
set atom 2 vx -0.05
neighbor 0.2 bin
neigh_modify every 1 delay 0 check yes
pair_style cohesive/disk
pair_coeff * * kn {KN} kt {KN} zeta 0 mu 0 f0 {F0} d0 {D0}
fix 1 all nve/sphere disc
fix 2 all enforce2d
compute eatom all pe/atom
compute esum all reduce sum c_eatom
thermo_style custom step pe c_esum
thermo_modify norm no format float %.15g
thermo 1
timestep 2e-5
dump d all custom 1 traj.dump id x y
dump_modify d sort id format float %.17g
run 4000
"""


@pytest.mark.parametrize("nprocs, newton", [(1, "on"), (1, "off"), (2, "on"), (2, "off")])
def test_pe_equals_the_law_potential_at_every_step_of_a_collision(tmp_path, nprocs, newton):
    run = run_lammps(collision(newton), tmp_path, nprocs=nprocs)
    th = run.thermo()
    frames = read_dump(run.path("traj.dump"))
    steps = np.array([f[0] for f in frames])
    assert np.array_equal(steps, th["Step"].astype(int))
    gaps = np.array([np.hypot(c["x"][1] - c["x"][0], c["y"][1] - c["y"][0]) - 1.0
                     for _, _, c in frames])
    expected = law_potential(gaps)
    assert (gaps < -1e-4).sum() > 50 and ((gaps > 0) & (gaps < D0)).sum() > 2  # both regimes
    scale = np.abs(expected).max()
    assert np.max(np.abs(th["PotEng"] - expected)) < 1e-10 * scale
    assert np.max(np.abs(th["c_esum"] - expected)) < 1e-10 * scale
    assert gaps[-1] > D0  # it left the attraction range: no dissipation, so it must


def perturbed_lattice(path):
    """A triangular lattice of unit disks at spacing 0.999, each moved by up to 2e-3: overlaps,
    gaps inside D0 and pairs across the periodic boundary.  Writes the data file; returns the
    positions and the cell sides."""
    rng = np.random.default_rng(5)
    nx, ny, spacing = 24, 20, 0.999
    side = np.array([nx * spacing, ny * spacing * np.sqrt(3) / 2])
    pos = []
    for j in range(ny):
        for i in range(nx):
            x = (i + 0.5 * (j % 2)) * spacing + rng.uniform(-2e-3, 2e-3)
            y = j * spacing * np.sqrt(3) / 2 + rng.uniform(-2e-3, 2e-3)
            pos.append((x % side[0], y % side[1]))
    pos = np.array(pos)
    with open(path, "w") as fh:
        fh.write(f"lattice\n\n{len(pos)} atoms\n1 atom types\n0 {side[0]:.17g} xlo xhi\n"
                 f"0 {side[1]:.17g} ylo yhi\n-0.5 0.5 zlo zhi\n\nAtoms # sphere\n\n")
        for k, (x, y) in enumerate(pos):
            fh.write(f"{k + 1} 1 1.0 {4 / np.pi:.17g} {x:.17g} {y:.17g} 0\n")
    return pos, side


def minimum_image_pairs(pos, side):
    """r_ij (minimum image) of every pair i < j."""
    d = pos[None, :, :] - pos[:, None, :]
    d -= side * np.round(d / side)
    iu = np.triu_indices(len(pos), 1)
    return d[iu]


def test_pe_of_a_periodic_lattice_is_the_sum_over_pairs(tmp_path):
    """Overlaps, gaps inside D0 and pairs across the periodic boundary: thermo pe, the sum of
    pe/atom and an independent numpy sum over the minimum-image pairs agree, on 2 ranks."""
    pos, side = perturbed_lattice(tmp_path / "lattice.data")
    script = HEAD_2D + "read_data lattice.data\n" + energies()
    th = run_lammps(script, tmp_path, nprocs=2).thermo()
    d = minimum_image_pairs(pos, side)
    h = np.hypot(d[:, 0], d[:, 1]) - 1.0
    expected = law_potential(h).sum()
    assert (h < 0).sum() > 100 and ((h > 0) & (h < D0)).sum() > 10
    assert th["PotEng"][0] == pytest.approx(expected, rel=1e-10)
    assert th["c_esum"][0] == pytest.approx(expected, rel=1e-10)


@pytest.mark.parametrize("nprocs, newton", [(1, "on"), (2, "on"), (2, "off")])
@pytest.mark.parametrize("with_energy", [False, True], ids=["virial alone", "with pe"])
def test_virial_of_a_periodic_lattice_is_the_sum_over_pairs(tmp_path, nprocs, newton,
                                                            with_energy):
    """The pair virial (compute pressure NULL virial, what fix pr/baro reads every step) is
    sum_pairs r_a N r_b / r over the minimum-image pairs divided by the area, N the normal force
    of the law at rest (-K_N h - F0 in contact, -F0 (1 - h/D0) across the gap): the same whether
    the pair tallies the virial alone or with the energy (thermo pe), with newton on or off."""
    pos, side = perturbed_lattice(tmp_path / "lattice.data")
    columns = "c_w[1] c_w[2] c_w[4]" + (" pe" if with_energy else "")
    script = HEAD_2D.replace("newton on", f"newton {newton}") + f"""read_data lattice.data
neighbor 0.2 bin
pair_style cohesive/disk
pair_coeff * * kn {KN} kt {KN} zeta 0.8 mu 0.5 f0 {F0} d0 {D0}
compute w all pressure NULL virial
thermo_style custom step {columns}
thermo_modify norm no format float %.17g
run 0
"""
    th = run_lammps(script, tmp_path, nprocs=nprocs).thermo()
    d = minimum_image_pairs(pos, side)
    r = np.hypot(d[:, 0], d[:, 1])
    h = r - 1.0
    normal = np.where(h < 0, -KN * h - F0, np.where(h <= D0, -F0 * (1.0 - h / D0), 0.0))
    area = side[0] * side[1]
    expected = [np.sum(d[:, a] * normal * d[:, b] / r) / area for a, b in ((0, 0), (1, 1), (0, 1))]
    scale = max(abs(e) for e in expected)
    for column, value in zip(("c_w[1]", "c_w[2]", "c_w[4]"), expected):
        assert abs(th[column][0] - value) < 1e-10 * scale, column
