"""The State of a dumped configuration: disks, interacting pairs and the periodic cell.

Conventions (the paper's): for a pair (i, j) the unit vector n points from i to j (minimum
image), t = z x n; the force of i on j is F = N n + T t with repulsion N > 0; Gr is the rolling
moment on j; h is the gap (negative = overlap); the column `contact` holds the pair's
PairKind (the C++ enum class PairKind of contact_kernel.h).
"""

import enum
from dataclasses import dataclass, field

import numpy as np

PAIR_COLUMNS = ("id1", "id2", "N", "Ne", "Nv", "T", "Gr", "h", "contact")


class PairKind(enum.IntEnum):
    """The dumped column `contact` (write_state.lmp): what a pair within the cutoff is."""
    CONTACT = 1    # h < 0: elastic, viscous, friction and rolling forces
    DISTANT = 0    # 0 <= h < D0: the attraction alone
    NONE = -1      # no interaction (listed by compute pair/local, dropped by the reader)


@dataclass
class Box:
    lo: np.ndarray                      # (xlo, ylo)
    hi: np.ndarray                      # (xhi, yhi)
    periodic: tuple = (True, True)

    @property
    def lengths(self):
        """Edge lengths (Lx, Ly)."""
        return self.hi - self.lo

    @property
    def area(self):
        """Cell area Lx Ly."""
        return float(np.prod(self.lengths))

    def minimum_image(self, d):
        """Separation vectors d (..., 2) brought to their minimum image."""
        d = np.array(d, dtype=float, copy=True)
        for axis in range(2):
            if self.periodic[axis]:
                length = self.lengths[axis]
                d[..., axis] -= length * np.round(d[..., axis] / length)
        return d


@dataclass
class State:
    timestep: int
    box: Box
    ids: np.ndarray                      # (N,) int
    types: np.ndarray                    # (N,) int
    x: np.ndarray                        # (N, 2)
    radius: np.ndarray                   # (N,)
    mass: np.ndarray = None              # (N,) or None
    pairs: dict = field(default_factory=dict)  # column name -> (M,) array, see PAIR_COLUMNS
    # what the state was made with: write_state.lmp's PREFIX.json (coefficients, units, cell,
    # pressure, pstar), None without one; coefficients given to the reader override its own
    description: dict = None
    v: np.ndarray = None                 # (N, 2) velocities (vx vy of the dump) or None
    f: np.ndarray = None                 # (N, 2) forces on the disks (fx fy of the dump) or None
    omega: np.ndarray = None             # (N,) spins (omegaz of the dump) or None

    def __repr__(self):
        """One line: the timestep, the counts, the cell and the solid fraction."""
        kinds = self.pairs.get("contact", np.zeros(0))
        contacts = int(np.count_nonzero(kinds == PairKind.CONTACT))
        lo, hi = self.box.lo, self.box.hi
        return (f"State(timestep={self.timestep}, {self.n_disks} disks, {self.n_pairs} pairs "
                f"({contacts} contacts, {self.n_pairs - contacts} distant), box "
                f"[{lo[0]:g}, {hi[0]:g}] x [{lo[1]:g}, {hi[1]:g}], "
                f"phi={self.solid_fraction():.4g}, "
                f"{'described' if self.description else 'no description'})")

    @property
    def coefficients(self):
        """The pair coefficients (kn kt zeta mu f0 d0 kr mur) of the description, {} without."""
        return dict((self.description or {}).get("coefficients") or {})

    @property
    def n_disks(self):
        """Number of disks."""
        return len(self.ids)

    @property
    def n_pairs(self):
        """Number of interacting pairs."""
        return len(self.pairs.get("id1", ()))

    def index_of(self, ids):
        """Row indices of the given atom ids (KeyError for an unknown id)."""
        lookup = {int(i): k for k, i in enumerate(self.ids)}
        return np.array([lookup[int(i)] for i in np.ravel(ids)], dtype=int)

    def pair_indices(self):
        """Row indices (i, j) of the two disks of every pair."""
        return self.index_of(self.pairs["id1"]), self.index_of(self.pairs["id2"])

    def branch_vectors(self):
        """r_ij = r_j - r_i (minimum image) of every pair, shape (M, 2)."""
        i, j = self.pair_indices()
        return self.box.minimum_image(self.x[j] - self.x[i])

    def pair_forces(self):
        """Force of i on j, F = N n + T t, shape (M, 2)."""
        r = self.branch_vectors()
        n = r / np.linalg.norm(r, axis=1)[:, None]
        t = np.column_stack([-n[:, 1], n[:, 0]])
        return self.pairs["N"][:, None] * n + self.pairs["T"][:, None] * t

    def net_forces(self):
        """Net force on every disk from its pairs alone (sum over the dumped pair forces),
        shape (N, 2): an equilibrium check independent of LAMMPS's per-atom forces."""
        i, j = self.pair_indices()
        f = self.pair_forces()
        net = np.zeros((self.n_disks, 2))
        np.add.at(net, j, f)
        np.add.at(net, i, -f)
        return net

    def solid_fraction(self):
        """Solid fraction: the disks' area over the cell's."""
        return float(np.sum(np.pi * self.radius ** 2) / self.box.area)

    def largest_diameter(self):
        """Largest diameter present."""
        return float(2.0 * self.radius.max())
