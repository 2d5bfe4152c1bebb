"""cohesive_disk.state_data: a written state as a LAMMPS data file (atom_style sphere).  The
density column gives read_data's sphere mass rho (4 pi/3) r r r, in LAMMPS's order of
operations (atom_vec_sphere.cpp, r = diameter/2), equal to the state's mass; the cell, ids,
types, positions, velocities and spins are written exactly; a state without masses,
velocities or spins is refused with a message naming what it lacks.  (The LAMMPS round trip:
tests/integration/test_state_resume.py.)"""
import math
import subprocess
import sys

import numpy as np
import pytest

from cohesive_disk import Box, State, write_state
from cohesive_disk.state_data import StateDataError, sphere_density, write_state_data
from lammps_runner import ENV


def lammps_sphere_mass(density, diameter):
    """read_data's mass: radius = 0.5 * diameter, rmass = density * (4 pi/3 r r r)."""
    r = 0.5 * diameter
    return density * (4.0 * math.pi / 3.0 * r * r * r)


def test_the_density_gives_read_data_the_masses_to_one_ulp():
    """Exact where a density exists whose product is the mass (measured: 90 % of these; no
    neighbouring density does better elsewhere), the nearest double otherwise; the plain
    quotient m / (4/3 pi (d/2)^3) hits half of them."""
    rng = np.random.default_rng(3)
    diameters = rng.uniform(0.5, 1.0, 20000)
    masses = diameters ** 2 * rng.uniform(0.5, 2.0, 20000)
    density = sphere_density(masses, diameters)
    back = lammps_sphere_mass(density, diameters)
    assert np.all(np.abs(back - masses) <= np.spacing(masses))
    missed = back != masses
    for neighbour in (np.nextafter(density, np.inf), np.nextafter(density, -np.inf)):
        assert not np.any(lammps_sphere_mass(neighbour, diameters)[missed] == masses[missed])
    naive = masses / (4.0 * math.pi / 3.0 * (0.5 * diameters) ** 3)
    assert np.mean(lammps_sphere_mass(naive, diameters) == masses) < np.mean(~missed) - 0.2


def a_state(n=5, omega=True, velocities=True, mass=True):
    rng = np.random.default_rng(1)
    radius = rng.uniform(0.25, 0.5, n)
    return State(timestep=1234, box=Box(np.array([0.1, -0.2]), np.array([5.3, 4.1])),
                 ids=np.array([3, 1, 7, 2, 9][:n]), types=np.array([1, 2, 1, 1, 2][:n]),
                 x=rng.uniform(0.2, 4.0, (n, 2)), radius=radius,
                 mass=(2 * radius) ** 2 if mass else None,
                 v=rng.normal(size=(n, 2)) if velocities else None,
                 omega=rng.normal(size=n) if omega else None, description={"a": 1})


def sections(path):
    lines = open(path).read().splitlines()
    atoms = lines.index("Atoms # sphere") + 2
    velocities = lines.index("Velocities") + 2
    rows = lambda start: [l.split() for l in lines[start:] if l.strip()][:5]   # noqa: E731
    return lines, rows(atoms), rows(velocities)


def test_the_data_file_holds_the_state_exactly(tmp_path):
    s = a_state()
    write_state_data(s, tmp_path / "s.data")
    lines, atoms, velocities = sections(tmp_path / "s.data")
    assert "5 atoms" in lines and "2 atom types" in lines
    assert "0.1 5.3 xlo xhi" in lines and "-0.2 4.1 ylo yhi" in lines
    assert "-0.5 0.5 zlo zhi" in lines
    for k, row in enumerate(atoms):
        assert [int(row[0]), int(row[1])] == [s.ids[k], s.types[k]]
        assert float(row[2]) == 2 * s.radius[k]
        assert lammps_sphere_mass(float(row[3]), float(row[2])) == pytest.approx(s.mass[k],
                                                                               rel=3e-16)
        assert [float(row[4]), float(row[5]), float(row[6])] == [*s.x[k], 0.0]
    for k, row in enumerate(velocities):
        assert int(row[0]) == s.ids[k]
        assert [float(v) for v in row[1:]] == [*s.v[k], 0.0, 0.0, 0.0, s.omega[k]]


@pytest.mark.parametrize("lacks, missing", [({"omega": False}, "no omegaz column"),
                                            ({"velocities": False}, "no vx vy column"),
                                            ({"mass": False}, "no mass column")])
def test_a_state_without_masses_velocities_or_spins_is_refused(tmp_path, lacks, missing):
    with pytest.raises(StateDataError, match=missing):
        write_state_data(a_state(**lacks), tmp_path / "s.data", source="out/s")
    assert not (tmp_path / "s.data").exists()


def test_the_command_refuses_a_state_without_spins_naming_it(tmp_path):
    """write_state() writes no velocities or spins: such files cannot be resumed."""
    write_state(tmp_path / "plain", a_state())
    proc = subprocess.run([sys.executable, "-m", "cohesive_disk.state_data", "plain", "p.data"],
                          cwd=tmp_path, env=ENV, capture_output=True, text=True, timeout=60)
    assert proc.returncode == 2
    assert "plain: the atoms file has no vx vy, no omegaz column" in proc.stderr
    assert not (tmp_path / "p.data").exists()


def test_the_usage_names_its_defaults():
    proc = subprocess.run([sys.executable, "-m", "cohesive_disk.state_data", "--help"], env=ENV,
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 0
    text = " ".join(proc.stdout.split())
    assert "python3 -m cohesive_disk.state_data out/path_3 path_3.data" in text
    assert "(default: the last one)" in text
    assert "a from PREFIX.json, 1 without" in text
