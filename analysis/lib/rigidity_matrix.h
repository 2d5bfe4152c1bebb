// Rigidity matrix G (appendix, eqs. (defu), (deprel1), (deprel)), degrees of force indeterminacy
// h and of floppy modes k with N_f + h = M + k, and the stiffness matrix K = G^T Kc G
// (eq. (defstiff)).
//
// Degrees of freedom per disk: displacement (u_x, u_y) and, except in the frictionless model,
// a*dtheta (a = length unit, so every column is a length); plus a*eps_x, a*eps_y for the cell
// unless the cell is fixed. Rows per pair: contacts give the normal relative displacement, the
// tangential one (friction, rolling) and a*(dtheta_j - dtheta_i) (rolling); a distant attractive
// pair gives the normal one only. The tangential rows take the lever arms from the centres to
// the contact point, l_i + l_j = |r_ij|, so that rigid motions are exact null vectors of G.
#pragma once

#include <string>

#include "sparse_linear_algebra.h"
#include "state.h"

namespace cohesive_disk {

enum class RigidityModel { friction, rolling, frictionless };
RigidityModel parse_rigidity_model(const std::string &name);

// Distance from the centre of disk i to the contact point of the pair (i, j), along n: the
// centroid of the intersection of the two disks (section II: "the center of the intersecting
// surface"), or the middle of the gap for disks apart, which carry a normal force only.
// l_i = contact_point_distance(|r_ij|, R_i, R_j) and l_j = |r_ij| - l_i are the lever arms.
double contact_point_distance(double distance, double radius_i, double radius_j);
std::string to_string(RigidityModel model);

struct ContactStiffness {
  double kn = 1e5, kt = 1e5, kr = 10.0, f0 = 1.0, d0 = 1e-3;
};

struct RigidityOptions {
  RigidityModel model = RigidityModel::friction;
  bool fixed_cell = false;
  double length_unit = 1.0;    // a
  ContactStiffness stiffness;
  // Rank by dense SVD (reliable) when min(M, N_f) <= svd_limit, else by SuiteSparseQR on G
  // (rank-revealing in practice, not guaranteed; the strain columns stay columns there: a QR of
  // G^T, where they are dense rows, would fill in completely).
  long svd_limit = 1500;
};

struct RigidityResult {
  std::string model;
  bool fixed_cell = false;
  long N = 0, n_contacts = 0, n_distant = 0;
  long N_f = 0, M = 0;
  long rank = 0;          // the rank used for h and k
  long rank_spqr = -1;    // SuiteSparseQR's estimate (-1: not computed)
  long rank_svd = -1;     // dense SVD (-1: not computed)
  std::string rank_method;
  long h = 0, k = 0;
  bool identity_holds = false;       // N_f + h == M + k and the two ranks agree when both computed
  long clusters = 0;                 // connected clusters of the pair network
  long k_rigid_body = 0;             // rigid-body modes of the clusters (fixed cell only)
  long k_internal = 0;               // k - k_rigid_body (fixed cell only)
  bool positive_definite = false;    // K, the global translations removed
  long cholesky_small_pivots = 0;
  double cholesky_min_pivot_ratio = 0.0;
  double seconds_rank_spqr = 0, seconds_rank_svd = 0, seconds_cholesky = 0;
};

class RigidityMatrix {
 public:
  RigidityMatrix(const State &state, const RigidityOptions &options);
  const SparseMatrix &matrix() const { return g_; }
  const std::vector<double> &row_stiffness() const { return kc_; }    // diagonal of Kc
  long dofs_per_disk() const { return dofs_per_disk_; }
  // K = G^T Kc G, upper triangle, without the columns listed in `removed` (sorted).
  SparseMatrix stiffness_matrix(const std::vector<long> &removed = {}) const;

 private:
  SparseMatrix g_;
  std::vector<double> kc_;
  long dofs_per_disk_ = 3;
};

RigidityResult compute_rigidity(const State &state, const RigidityOptions &options);

}    // namespace cohesive_disk
