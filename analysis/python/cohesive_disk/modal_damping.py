"""Which vibrations of a packing the contact law damps: the linearised dynamics M q'' + C q' +
K q = 0 of a state, with q = (u_x, u_y, theta) per disk, and the damping ratio of each of its
undamped modes.

The paper's law damps the normal relative velocity of a contact only (N^v = -eta dh/dt, eta =
zeta sqrt(4 K_N m_i m_j / (m_i + m_j))); tangential and rolling springs and distant attractions
are undamped.  A motion that stretches no contact along its normal is therefore not damped at
all, and at a coordination z the normal rows of the contacts span at most z N / 2 of the 3 N
degrees of freedom: the rest are undamped directions.  This module counts them, gives the
modal damping ratio zeta_k = phi_k^T C phi_k / (2 omega_k) of every mode (phi_k M-normalised),
and projects a velocity field onto the modes, to say where the kinetic energy of a packing that
does not settle sits.

The linearisation keeps the contact springs (K_N along n, K_T at the contact point with lever
arms R_i and R_j, K_r on the relative rotation) and the distant attraction's F0/D0 (a negative
normal stiffness: N = -F0 (1 - h/D0) weakens as the gap opens), and leaves out the geometric
(prestress) terms of the forces, which are of relative order |N| / (K_N a) ~ 1e-4 here.
"""

from dataclasses import dataclass

import numpy as np
from scipy import sparse
from scipy.sparse import linalg as sparse_linalg

from .state import PairKind


@dataclass
class Linearisation:
    """M, K, C (3N x 3N sparse, dof order x0 y0 theta0 x1 ...) and the normal rows of the
    contacts."""
    mass: np.ndarray             # (3N,) diagonal of M: m, m, I = m r^2 / 2
    stiffness: sparse.csr_matrix
    damping: sparse.csr_matrix
    normal_rows: sparse.csr_matrix  # (contacts, 3N): d(normal gap)/dq of every contact


def _rows(state, n_vec, i, j):
    """The normal, tangential and rolling rows of G (sparse) for the pairs (i, j) with unit
    normals n_vec (i to j): dh_n, dh_t (at the contact point, lever arms R_i, R_j), and the
    relative rotation."""
    n3, m = 3 * state.n_disks, len(i)
    t_vec = np.column_stack([-n_vec[:, 1], n_vec[:, 0]])
    k = np.arange(m)
    def rows(cols, vals):
        return sparse.csr_matrix((np.concatenate(vals), (np.tile(k, len(cols)),
                                                         np.concatenate(cols))), shape=(m, n3))
    gn = rows([3 * j, 3 * j + 1, 3 * i, 3 * i + 1],
              [n_vec[:, 0], n_vec[:, 1], -n_vec[:, 0], -n_vec[:, 1]])
    # the contact point moves with the spins: v_rel . t = (v_j - v_i) . t - w_i R_i - w_j R_j
    gt = rows([3 * j, 3 * j + 1, 3 * i, 3 * i + 1, 3 * i + 2, 3 * j + 2],
              [t_vec[:, 0], t_vec[:, 1], -t_vec[:, 0], -t_vec[:, 1], -state.radius[i],
               -state.radius[j]])
    gr = rows([3 * j + 2, 3 * i + 2], [np.ones(m), -np.ones(m)])
    return gn, gt, gr


def linearise(state, kn, kt, zeta, f0=0.0, d0=0.0, kr=0.0, rolling=False, friction=True):
    """The Linearisation of `state` (a cohesive_disk.State with masses) for the contact law's
    coefficients.  rolling: the contacts have a rolling spring kr; friction: a tangential
    spring kt (frictionless: none).  Pairs of kind NONE are left out."""
    if state.mass is None:
        raise ValueError("the state has no masses (the atoms dump needs a mass column)")
    kind = state.pairs["contact"].astype(int)
    i_all, j_all = state.pair_indices()
    r = state.branch_vectors()
    n_vec = r / np.linalg.norm(r, axis=1)[:, None]
    contact = kind == int(PairKind.CONTACT)
    distant = kind == int(PairKind.DISTANT)

    mass = np.repeat(state.mass, 3).astype(float)
    mass[2::3] = 0.5 * state.mass * state.radius ** 2
    i, j = i_all[contact], j_all[contact]
    gn, gt, gr = _rows(state, n_vec[contact], i, j)
    eta = zeta * np.sqrt(4.0 * kn * state.mass[i] * state.mass[j] / (state.mass[i] + state.mass[j]))
    stiffness = kn * (gn.T @ gn)
    if friction:
        stiffness = stiffness + kt * (gt.T @ gt)
    if rolling and kr > 0:
        stiffness = stiffness + kr * (gr.T @ gr)
    damping = gn.T @ sparse.diags(eta) @ gn
    if np.any(distant) and d0 > 0:
        gd, _, _ = _rows(state, n_vec[distant], i_all[distant], j_all[distant])
        stiffness = stiffness - (f0 / d0) * (gd.T @ gd)
    return Linearisation(mass=mass, stiffness=sparse.csr_matrix(stiffness),
                         damping=sparse.csr_matrix(damping), normal_rows=gn)


def undamped_dimension(lin, tol=1e-9):
    """Dimension of the motions that stretch no contact along its normal (C q' = 0): 3N minus
    the rank of the contacts' normal rows (rigid motions and rattlers included)."""
    if lin.normal_rows.shape[0] == 0:
        return len(lin.mass)
    gram = (lin.normal_rows @ lin.normal_rows.T).toarray()
    ev = np.linalg.eigvalsh(gram)
    return len(lin.mass) - int(np.sum(ev > tol * ev.max()))


@dataclass
class Modes:
    """Undamped modes: omega^2 (ascending), M-normalised vectors (columns), and each mode's
    damping ratio zeta_k = phi^T C phi / (2 omega) (NaN where omega^2 <= 0: zero modes,
    the floppy mechanisms and free rattlers, and unstable ones)."""
    omega2: np.ndarray
    vectors: np.ndarray
    zeta: np.ndarray


def modes(lin, count=None, zero_tol=1e-9):
    """The `count` modes of K phi = omega^2 M phi nearest to omega^2 = 0 (shift-invert Lanczos
    just below 0: the softest ones, and unstable ones only if they are near 0), or every mode
    (dense) when count is None."""
    scale = 1.0 / np.sqrt(lin.mass)
    dyn = sparse.diags(scale) @ lin.stiffness @ sparse.diags(scale)   # M^-1/2 K M^-1/2
    if count is None or count >= len(scale) - 1:
        omega2, w = np.linalg.eigh(dyn.toarray())
        top = np.abs(omega2).max()
    else:
        top = abs(sparse_linalg.eigsh(dyn, k=1, which="LM", return_eigenvectors=False)[0])
        omega2, w = sparse_linalg.eigsh(dyn, k=count, sigma=-1e-6 * top, which="LM")
        order = np.argsort(omega2)
        omega2, w = omega2[order], w[:, order]
    phi = w * scale[:, None]                                          # phi^T M phi = 1
    c = np.einsum("ik,ik->k", phi, lin.damping @ phi)
    positive = omega2 > zero_tol * top
    zeta = np.full(len(omega2), np.nan)
    zeta[positive] = c[positive] / (2.0 * np.sqrt(omega2[positive]))
    return Modes(omega2=omega2, vectors=phi, zeta=zeta)


def modal_kinetic_energy(lin, mds, velocity):
    """Kinetic energy of each mode of `mds` for the velocity field `velocity` (3N: vx vy
    omega per disk): 1/2 (phi_k^T M v)^2 (over every mode, their sum is the field's kinetic
    energy 1/2 v^T M v)."""
    qdot = mds.vectors.T @ (lin.mass * velocity)
    return 0.5 * qdot ** 2


def kinetic_energy(lin, velocity):
    """1/2 v^T M v."""
    return 0.5 * float(np.sum(lin.mass * velocity ** 2))


def velocity_field(v, omega):
    """The 3N vector (vx, vy, omega per disk) of (N, 2) velocities and (N,) spins."""
    out = np.empty(3 * len(omega))
    out[0::3], out[1::3], out[2::3] = v[:, 0], v[:, 1], omega
    return out
