"""I-states of the paper (section III): N disks at random non-overlapping positions in a periodic
square cell, with optional Maxwell velocities, written as LAMMPS data files.

Diameters are uniform in [a/2, a] (a = 1), masses m = d^2/a^2, solid fraction PHI_I.  Disks are
placed by random sequential addition, largest first, on a cell list; when a disk finds no room
after many tries the remaining ones are placed anyway and the overlaps are removed by pushing
pairs apart (a few sweeps suffice well below jamming).  The data file is for atom_style sphere;
its density column makes LAMMPS's sphere mass 4/3 pi r^3 rho equal to d^2 (read_data), and the
diameters column is exact.  Positions and diameters depend on the seed only.

>>> from cohesive_disk.istate import make_istate, maxwell_velocities, write_data
>>> pos, diam, side = make_istate(1400, 0.36, seed=1)
>>> write_data("istate.data", pos, diam, side)
>>> write_data("istate_um.data", pos, diam, side, length=10.0, mass=630.0)  # units micro

Command line: ``python3 -m cohesive_disk.istate --help`` (examples/common/make_istate.py).
"""
import math

import numpy as np


def random_diameters(n, rng):
    """`n` diameters uniform in [a/2, a] (a = 1) drawn from the numpy Generator `rng`."""
    return rng.uniform(0.5, 1.0, n)


def cell_side(diameters, phi):
    """Side of the square cell in which disks of these diameters have solid fraction `phi`."""
    return math.sqrt(np.sum(math.pi * diameters ** 2 / 4.0) / phi)


class CellList:
    """Periodic bins of side >= the largest diameter, for overlap queries."""

    def __init__(self, side, bin_size):
        self.nb = max(1, int(side // bin_size))
        self.side = side
        self.bins = {}

    def key(self, p):
        """The bin (ix, iy) of point `p`."""
        return (int(p[0] / self.side * self.nb) % self.nb, int(p[1] / self.side * self.nb) % self.nb)

    def add(self, k, p):
        """File disk `k` at point `p`."""
        self.bins.setdefault(self.key(p), []).append(k)

    def near(self, p):
        """Indices of the disks filed in the bin of `p` and its eight neighbours (periodic)."""
        bx, by = self.key(p)
        for dx in (-1, 0, 1):
            for dy in (-1, 0, 1):
                yield from self.bins.get(((bx + dx) % self.nb, (by + dy) % self.nb), ())


def minimum_image(d, side):
    """Separations `d` brought to their minimum image in the periodic square cell of `side`."""
    return d - side * np.round(d / side)


def place(diameters, side, rng, tries=2000):
    """Random sequential addition, largest disk first: positions (N, 2); a disk with no free
    spot in `tries` attempts keeps its last try, overlapping (relax() then removes it)."""
    order = np.argsort(-diameters)
    pos = np.full((len(diameters), 2), np.nan)
    cells = CellList(side, 1.0)
    for k in order:
        for _ in range(tries):
            p = rng.uniform(0.0, side, 2)
            ok = True
            for m in cells.near(p):
                d = minimum_image(pos[m] - p, side)
                if d @ d < (0.5 * (diameters[k] + diameters[m])) ** 2:
                    ok = False
                    break
            if ok:
                break
        pos[k] = p  # the last try if none was free: removed by relax()
        cells.add(k, p)
    return pos


def overlaps(pos, diameters, side):
    """Pairs (i, j, overlap > 0) through an all-pairs search in blocks (fine for N <= 10^4)."""
    out = []
    n = len(pos)
    for i in range(n - 1):
        d = minimum_image(pos[i + 1:] - pos[i], side)
        r = np.sqrt(np.einsum("ij,ij->i", d, d))
        gap = r - 0.5 * (diameters[i] + diameters[i + 1:])
        for j in np.nonzero(gap < 0)[0]:
            out.append((i, i + 1 + j, -gap[j], d[j] / max(r[j], 1e-12)))
    return out


def relax(pos, diameters, side, sweeps=500):
    """Push overlapping disks apart (half the overlap each, along the centre line) for at most
    `sweeps` sweeps; returns `pos`, modified in place."""
    for _ in range(sweeps):
        pairs = overlaps(pos, diameters, side)
        if not pairs:
            return pos
        for i, j, ov, n in pairs:
            shift = 0.5 * (ov * 1.01 + 1e-9) * n
            pos[i] -= shift
            pos[j] += shift
        pos %= side
    raise RuntimeError("could not remove overlaps: solid fraction too high")


def make_istate(n, phi, seed):
    """An I-state of `n` disks at solid fraction `phi` from `seed`: (positions (N, 2),
    diameters (N,), cell side), without overlaps."""
    rng = np.random.default_rng(seed)
    diameters = random_diameters(n, rng)
    side = cell_side(diameters, phi)
    pos = relax(place(diameters, side, rng), diameters, side)
    return pos, diameters, side


def maxwell_velocities(diameters, v0, rng):
    """2D Maxwell velocities of quadratic mean v0 (<|v|^2> = v0^2, each component of variance
    v0^2/2), zero total momentum with the masses d^2."""
    n = len(diameters)
    vel = rng.normal(0.0, v0 / math.sqrt(2.0), (n, 2))
    mass = diameters ** 2
    vel -= (mass[:, None] * vel).sum(axis=0) / mass.sum()
    rms = math.sqrt(np.mean(np.einsum("ij,ij->i", vel, vel)))
    return vel * (v0 / rms) if rms > 0 else vel


def solid_fraction(diameters, side):
    """Area fraction of disks of these diameters in the square cell of `side`."""
    return float(np.sum(math.pi * diameters ** 2 / 4.0) / side ** 2)


def write_sphere_data(path, title, lo, hi, z_half, diameters, densities, x, ids=None,
                      types=None, velocities=None, spins=None):
    """Write a LAMMPS data file (atom_style sphere) of 2D disks in the periodic cell
    [lo[0], hi[0]] x [lo[1], hi[1]] x [-z_half, z_half]: Atoms id type diameter density x y 0
    (ids 1..N and type 1 unless given; as many atom types as the largest type), and, with
    `velocities` (N, 2), Velocities id vx vy 0 0 0 omegaz (`spins` (N,), 0 if not given).
    Every value is written with repr(), so that read_data gets it back exactly."""
    n = len(diameters)
    ids = np.arange(1, n + 1) if ids is None else ids
    types = np.ones(n, dtype=int) if types is None else types
    with open(path, "w") as fh:
        fh.write(f"{title}\n\n{n} atoms\n{int(np.max(types))} atom types\n\n")
        fh.write(f"{lo[0]!r} {hi[0]!r} xlo xhi\n{lo[1]!r} {hi[1]!r} ylo yhi\n"
                 f"{-z_half!r} {z_half!r} zlo zhi\n\nAtoms # sphere\n\n")
        for k in range(n):
            fh.write(f"{int(ids[k])} {int(types[k])} {float(diameters[k])!r} "
                     f"{float(densities[k])!r} {float(x[k, 0])!r} {float(x[k, 1])!r} 0.0\n")
        if velocities is not None:
            fh.write("\nVelocities\n\n")
            for k in range(n):
                spin = 0.0 if spins is None else float(spins[k])
                fh.write(f"{int(ids[k])} {float(velocities[k, 0])!r} {float(velocities[k, 1])!r} "
                         f"0.0 0.0 0.0 {spin!r}\n")


def write_data(path, pos, diameters, side, velocities=None, title="cohesive-disk I-state",
               length=1.0, mass=1.0):
    """Write a LAMMPS data file (atom_style sphere) of the disks.  `pos`, `diameters` and `side`
    are in units of a (the largest diameter), as make_istate returns them; the file holds them
    times `length` (a in the scene's length unit, e.g. 10 for a = 10 um in ``units micro``) and
    masses `mass` (d/a)^2 (`mass` = m(a) in the scene's mass unit) through the density column.
    Velocities (N, 2), optional, are written as given (in the scene's units)."""
    masses = mass * diameters ** 2
    d = diameters * length
    density = masses / (4.0 / 3.0 * math.pi * (d / 2.0) ** 3)
    write_sphere_data(path, title, (0, 0), (side * length, side * length), 0.5 * length, d,
                      density, pos * length, velocities=velocities)


USAGE = """Write an I-state: N disks at random non-overlapping positions in a periodic square cell.

    python3 -m cohesive_disk.istate --n 1400 --phi 0.26 --seed 1 --out istate.data
    python3 -m cohesive_disk.istate --n 1400 --phi 0.36 --seed 1 --v0 9.48 --out istate_v0.data
    python3 -m cohesive_disk.istate --n 400 --phi 0.26 --a 10 --ma 630 --out istate_um.data

(examples/common/make_istate.py is the same command.)  With --v0 V0 (in units of
V* = sqrt(F0 D0 / m(a)); give --vstar if D0 != 1e-3 a or the scene is not in reduced units) the
disks get 2D Maxwell velocities of quadratic mean V0: each component normal with variance
V0^2/2, the total momentum removed and the set rescaled so that <v^2> = V0^2 exactly (no
spins).  --a and --ma write the state in the scene's units (a = the largest diameter in its
length unit, m(a) its mass in the mass unit; e.g. 10 and 630 for 10 um toner in ``units
micro``); by default both are 1, the paper's reduced units (``units lj``).  Positions and
diameters depend on --seed only, so the same seed gives the same I-state with or without
velocities and in any units.
"""


def main(argv=None):
    """The command line (``python3 -m cohesive_disk.istate``, examples/common/make_istate.py)."""
    import argparse

    ap = argparse.ArgumentParser(prog="python3 -m cohesive_disk.istate", description=USAGE,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--n", type=int, required=True, help="number of disks")
    ap.add_argument("--phi", type=float, required=True, help="solid fraction Phi_I")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--out", required=True, help="LAMMPS data file to write")
    ap.add_argument("--v0", type=float, default=None,
                    help="Maxwell velocities of quadratic mean V0, in units of V* (method 2)")
    ap.add_argument("--vstar", type=float, default=None,
                    help="V* in the scene's velocity unit (default sqrt(1e-3), reduced units)")
    ap.add_argument("--a", type=float, default=1.0,
                    help="the largest diameter a in the scene's length unit (default 1)")
    ap.add_argument("--ma", type=float, default=1.0,
                    help="m(a), the mass of a disk of diameter a, in the scene's mass unit "
                         "(default 1)")
    a = ap.parse_args(argv)
    if a.n < 1:
        ap.error(f"--n {a.n}: must be >= 1")
    if not 0.0 < a.phi < 0.7:
        ap.error(f"--phi {a.phi}: must be in (0, 0.7)")
    if a.a <= 0.0 or a.ma <= 0.0:
        ap.error(f"--a {a.a:g} --ma {a.ma:g}: both must be > 0")
    reduced = a.a == 1.0 and a.ma == 1.0
    if a.v0 is not None and a.vstar is None and not reduced:
        ap.error("--v0 with --a/--ma: give --vstar, V* = sqrt(F0 D0 / m(a)) in the scene's units")
    vstar = math.sqrt(1e-3) if a.vstar is None else a.vstar
    pos, diameters, side = make_istate(a.n, a.phi, a.seed)
    velocities = None
    if a.v0 is not None:
        # a separate stream, so positions do not depend on whether velocities are drawn
        velocities = maxwell_velocities(diameters, a.v0 * vstar,
                                        np.random.default_rng([a.seed, 2]))
    write_data(a.out, pos, diameters, side, velocities=velocities, length=a.a, mass=a.ma)
    extra = f" V0={a.v0:g} V* (V*={vstar:g}{'' if a.vstar else ', default'})" if a.v0 is not None else ""
    print(f"wrote {a.out}: N={a.n} phi={solid_fraction(diameters, side):.4f} "
          f"L={side * a.a:.6g} (a={a.a:g}, m(a)={a.ma:g}){extra}")


if __name__ == "__main__":
    main()
