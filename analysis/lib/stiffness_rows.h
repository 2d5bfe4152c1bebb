// The stiffness matrix as a sum over rows of relative displacements, K = sum_r k_r g_r g_r^T
// (eq. (defstiff): the rows of G with the diagonal of Kc, and the prestress rows), and the
// relative displacements that a homogeneous strain imposes on those rows.
//
// Strain convention (elasticity's, used for the moduli): eps is the symmetric displacement
// gradient, extension positive, so the affine displacement of disk j relative to disk i is
// eps . r_ij (r_ij = r_j - r_i, minimum image). Voigt order: (eps_xx, eps_yy, gamma_xy = 2 eps_xy).
#pragma once

#include <array>
#include <vector>

#include "rigidity_matrix.h"
#include "sparse_linear_algebra.h"
#include "state.h"

namespace cohesive_disk {

struct StiffnessRows {
  SparseMatrix g;           // one relative displacement per row, columns = disk DOFs
  std::vector<double> k;    // stiffness of every row
};

// The rows of G (fixed cell: disk DOFs only) with their stiffnesses, and with `prestress` the
// geometric rows of prestress_rows(). `dofs_per_disk` receives 3 (u_x, u_y, a dtheta) or 2.
std::vector<StiffnessRows> stiffness_rows(const State &state, RigidityOptions options,
                                          bool prestress, long *dofs_per_disk);

// New index of every column, -1 for the removed ones (`removed` need not be sorted).
std::vector<long> kept_columns(long columns, const std::vector<long> &removed, long *kept);

// Upper triangle of K = sum_r k_r g_r g_r^T on the kept columns.
SparseMatrix upper_stiffness(const std::vector<StiffnessRows> &rows,
                             const std::vector<long> &column, long kept);

// Unit strain number `voigt` (0: eps_xx, 1: eps_yy, 2: gamma_xy = 2 eps_xy = 1) as a tensor.
std::array<std::array<double, 2>, 2> unit_strain(int voigt);

// Relative displacement of every row of `rows` under the homogeneous strain `eps` with no
// rotation of the disks: e . (eps . r_ij) for a row e (u_j - u_i) + ..., 0 for a rolling row.
// Read from the translation entries of each row, so it holds whatever the lever arms are.
std::vector<double> affine_relative_displacements(const StiffnessRows &rows, const State &state,
                                                  long dofs_per_disk,
                                                  const std::array<std::array<double, 2>, 2> &eps);

}    // namespace cohesive_disk
