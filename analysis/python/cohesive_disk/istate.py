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


def write_data(path, pos, diameters, side, velocities=None, title="cohesive-disk I-state"):
    """Write a LAMMPS data file (atom_style sphere, masses d^2 through the density column) of
    the disks; velocities (N, 2) optional."""
    n = len(diameters)
    mass = diameters ** 2
    density = mass / (4.0 / 3.0 * math.pi * (diameters / 2.0) ** 3)
    with open(path, "w") as fh:
        fh.write(f"{title}\n\n{n} atoms\n1 atom types\n\n")
        fh.write(f"0 {side!r} xlo xhi\n0 {side!r} ylo yhi\n-0.5 0.5 zlo zhi\n\nAtoms # sphere\n\n")
        for k in range(n):
            fh.write(f"{k + 1} 1 {diameters[k]!r} {density[k]!r} {pos[k, 0]!r} {pos[k, 1]!r} 0.0\n")
        if velocities is not None:
            fh.write("\nVelocities\n\n")
            for k in range(n):
                fh.write(f"{k + 1} {velocities[k, 0]!r} {velocities[k, 1]!r} 0.0 0.0 0.0 0.0\n")
