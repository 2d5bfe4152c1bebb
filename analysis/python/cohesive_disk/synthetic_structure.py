"""Synthetic scattering functions with known parameters, to test and audit the fractal fit of
cd-structure (eq. (sk-exp) of the paper) independently of the C++ code (scipy's 2F1 here).

A synthetic I(k) is eq. (sk-exp) plus the self term of the disks (their form factor, which is
what dominates at k >~ 2 pi / a in a real packing), sampled like cd-structure samples a state:
the modes k = 2 pi (m_x, m_y) / L of a periodic L x L cell, binned in cd-structure's
logarithmic |k| bins, every independent mode (m and -m are one) an exponential random variable
of mean I(k) (speckle), and the bin means averaged over `samples` states.

>>> from cohesive_disk.synthetic_structure import synthetic_curve
>>> curve = synthetic_curve(dF=1.6, xi=5.0, ell=0.5, phi=0.36, cell=42.0, samples=4, seed=1)
"""

import numpy as np
from scipy.special import gamma, hyp2f1, j1


def fractal_blob(k, dF, xi, ell, cst, phi):
    """eq. (sk-exp): Cst + Phi 2 pi l^2 Gamma(dF) (xi/l)^dF 2F1((1+dF)/2, dF/2; 1; -xi^2 k^2)."""
    k = np.asarray(k, float)
    return cst + phi * 2 * np.pi * ell ** 2 * gamma(dF) * (xi / ell) ** dF * \
        hyp2f1((1 + dF) / 2, dF / 2, 1, -(xi * k) ** 2)


def disk_self_term(k, phi, r_min=0.25, r_max=0.5, n_radii=64):
    """n <(2 pi R^2 J1(kR) / (kR))^2>_R with n = phi / <pi R^2>: the scattering of
    uncorrelated disks of radii uniform in [r_min, r_max] (diameters in [a/2, a], a = 1)."""
    k = np.atleast_1d(np.asarray(k, float))
    radii = r_min + (r_max - r_min) * (np.arange(n_radii) + 0.5) / n_radii
    x = np.outer(k, radii)
    with np.errstate(invalid="ignore", divide="ignore"):
        amplitude = np.where(x > 1e-8, 2 * j1(x) / x, 1.0) * np.pi * radii ** 2
    return phi / np.mean(np.pi * radii ** 2) * np.mean(amplitude ** 2, axis=1)


def bin_edges(cell, spacing=0.01, bins=60):
    """cd-structure's |k| bin edges for an L x L cell on a grid of the given spacing (the
    spacing is exact when L / spacing is 7-smooth, as 4200 = 42 / 0.01 is)."""
    k_min = 2 * np.pi / cell
    nodes = round(cell / spacing)
    k_max = 1.0001 * np.hypot(np.pi * nodes / cell, np.pi * nodes / cell)
    return np.geomspace(0.9999 * k_min, k_max, bins + 1)


def independent_modes(cell, k_max):
    """|k| of one mode of every pair (m, -m) of the L x L cell with 0 < |k| <= k_max."""
    m_max = int(np.ceil(k_max * cell / (2 * np.pi)))
    m = np.arange(-m_max, m_max + 1)
    mx, my = np.meshgrid(m, m)
    half = (my > 0) | ((my == 0) & (mx > 0))
    k = 2 * np.pi / cell * np.hypot(mx[half], my[half])
    return k[k <= k_max]


def synthetic_curve(dF, xi, ell, phi, cell=42.0, samples=4, seed=0, k_max=2 * np.pi,
                    cst=0.0, disks=True, bins=60, noise=True):
    """dict(k, I, I_err_modes, n_modes, I_self) of `samples` synthetic states averaged bin by
    bin (each state with weight 1, as cd-structure and the report average), over the bins below
    k_max; I_self is the disks' self term at the bins' k, as cd-structure writes it.
    n_modes counts the full k plane of all the states (2 per independent mode and state).
    noise=False: the expectation (the mean of the exact I over the modes of each bin) with the
    errors that `samples` states would have."""
    rng = np.random.default_rng(seed)
    edges = bin_edges(cell, bins=bins)
    k_modes = independent_modes(cell, k_max)
    truth = fractal_blob(k_modes, dF, xi, ell, cst, phi)
    if disks:
        truth = truth + disk_self_term(k_modes, phi)
    which = np.searchsorted(edges, k_modes, side="right") - 1
    out = {"k": [], "I": [], "I_err_modes": [], "n_modes": [], "I_self": []}
    for b in np.unique(which):
        inside = which == b
        m = int(inside.sum())
        # speckle: every independent mode exponential of mean I(k), one draw per state
        if noise:
            means = rng.exponential(truth[inside], size=(samples, m)).mean(axis=1)
        else:
            means = np.full(samples, truth[inside].mean())
        mean = means.mean()
        out["k"].append(k_modes[inside].mean())
        out["I"].append(mean)
        out["I_err_modes"].append(np.sqrt(np.sum(means ** 2 / m)) / samples)
        out["n_modes"].append(2 * m * samples)
        out["I_self"].append(disk_self_term(out["k"][-1], phi)[0])
    return {key: np.array(v) for key, v in out.items()}


def write_curve_csv(path, curve):
    """The columns cd-structure --fit-input reads (k, I, I_err, I_err_modes, I_self)."""
    with open(path, "w") as fh:
        fh.write("k,I,I_err,I_err_modes,I_self\n")
        for k, i, e, s in zip(curve["k"], curve["I"], curve["I_err_modes"], curve["I_self"]):
            fh.write(f"{k:.12g},{i:.12g},{e:.12g},{e:.12g},{s:.12g}\n")


# --------------------------------------------------------------------------------------------
# hole states: a dense triangular lattice of disks (no empty space but the holes made in it)

def triangular_lattice(columns=30, rows=36, spacing=0.85):
    """Centres of a triangular lattice commensurate with its periodic cell (rows even) and the
    cell (Lx, Ly). With spacing <= sqrt(3) r the disks of radius r cover the plane entirely."""
    x = [((c + 0.5 * (r % 2)) * spacing, (r + 0.5) * spacing * np.sqrt(3) / 2)
         for r in range(rows) for c in range(columns)]
    return np.array(x), (columns * spacing, rows * spacing * np.sqrt(3) / 2)


def remove_disks(centres, cell, point, radius):
    """The centres farther than `radius` from `point` (periodic): a void where they were."""
    d = centres - np.asarray(point, float)
    d -= np.round(d / cell) * cell
    return centres[np.hypot(d[:, 0], d[:, 1]) > radius]


def hole_radius_reference(centres, disk_radius, cell, point, extent, spacing=1e-3):
    """(area, R_H) of the empty region around `point` among the disks, from a fine grid of the
    square of half side `extent` around it (eq. (RH) with the moments of the fine grid; an
    independent implementation of what cd-structure measures). The region must be enclosed by
    the disks within that square (the lattice is dense, so it is)."""
    n = int(np.ceil(2 * extent / spacing))
    axis = (np.arange(n) + 0.5) * spacing - extent
    empty = np.ones((n, n), bool)
    near = centres - np.asarray(point, float)
    near -= np.round(near / cell) * cell
    for cx, cy in near[np.max(np.abs(near), axis=1) < extent + disk_radius]:
        # only the window of the grid the disk covers
        i0, i1 = np.searchsorted(axis, [cy - disk_radius, cy + disk_radius])
        j0, j1 = np.searchsorted(axis, [cx - disk_radius, cx + disk_radius])
        wy, wx = np.meshgrid(axis[i0:i1] - cy, axis[j0:j1] - cx, indexing="ij")
        empty[i0:i1, j0:j1] &= wx ** 2 + wy ** 2 > disk_radius ** 2
    iy, ix = np.nonzero(empty)
    x, y = axis[ix], axis[iy]
    return empty.sum() * spacing ** 2, float(np.sqrt(2 * (x.var() + y.var())))
