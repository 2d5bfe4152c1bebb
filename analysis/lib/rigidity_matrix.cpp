#include "rigidity_matrix.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "periodic_union_find.h"

namespace cohesive_disk {

RigidityModel parse_rigidity_model(const std::string &name)
{
  if (name == "friction") return RigidityModel::friction;
  if (name == "rolling") return RigidityModel::rolling;
  if (name == "frictionless") return RigidityModel::frictionless;
  throw std::invalid_argument("unknown --model '" + name + "' (friction, rolling, frictionless)");
}

std::string to_string(RigidityModel model)
{
  switch (model) {
  case RigidityModel::friction:
    return "friction";
  case RigidityModel::rolling:
    return "rolling";
  default:
    return "frictionless";
  }
}

namespace {

// One row of G: the relative displacement component `e` (unit vector) of the contact point of j
// with respect to i, delta u = u_j - u_i - (R_i dtheta_i + R_j dtheta_j) t - eps . r_ij  (eq.
// deprel1)
void relative_displacement_row(SparseMatrix &g, long row, const Vec2 &e, double lever, long dof_i,
                               long dof_j, long dof_theta_i, long dof_theta_j, long dof_strain,
                               const Vec2 &r_ij, double ri_over_a, double rj_over_a, double a)
{
  g.entries.push_back({row, dof_j, e.x});
  g.entries.push_back({row, dof_j + 1, e.y});
  g.entries.push_back({row, dof_i, -e.x});
  g.entries.push_back({row, dof_i + 1, -e.y});
  if (lever != 0.0 && dof_theta_i >= 0) {
    g.entries.push_back({row, dof_theta_i, -lever * ri_over_a});
    g.entries.push_back({row, dof_theta_j, -lever * rj_over_a});
  }
  if (dof_strain >= 0) {
    g.entries.push_back({row, dof_strain, -e.x * r_ij.x / a});
    g.entries.push_back({row, dof_strain + 1, -e.y * r_ij.y / a});
  }
}

}    // namespace

RigidityMatrix::RigidityMatrix(const State &state, const RigidityOptions &opt)
{
  const bool rotations = opt.model != RigidityModel::frictionless;
  dofs_per_disk_ = rotations ? 3 : 2;
  const long n = static_cast<long>(state.disks.size());
  const long strain = opt.fixed_cell ? -1 : dofs_per_disk_ * n;
  const double a = opt.length_unit;
  g_.cols = dofs_per_disk_ * n + (opt.fixed_cell ? 0 : 2);
  const ContactStiffness &k = opt.stiffness;
  long row = 0;
  for (const Pair &p : state.pairs) {
    const Vec2 r = state.branch_vector(p);
    const double len = std::hypot(r.x, r.y);
    if (!(len > 0.0)) throw std::runtime_error("pair with coincident centres");
    const Vec2 nrm{r.x / len, r.y / len}, tan{-nrm.y, nrm.x};
    const long di = dofs_per_disk_ * p.i, dj = dofs_per_disk_ * p.j;
    const long ti = rotations ? di + 2 : -1, tj = rotations ? dj + 2 : -1;
    const double ri = state.disks[p.i].radius / a, rj = state.disks[p.j].radius / a;
    relative_displacement_row(g_, row++, nrm, 0.0, di, dj, ti, tj, strain, r, ri, rj, a);
    kc_.push_back(p.contact ? k.kn : -k.f0 / k.d0);    // distant pair: attraction slope -F0/D0
    if (!p.contact || opt.model == RigidityModel::frictionless) continue;
    relative_displacement_row(g_, row++, tan, 1.0, di, dj, ti, tj, strain, r, ri, rj, a);
    kc_.push_back(k.kt);
    if (opt.model == RigidityModel::rolling) {
      g_.entries.push_back({row, tj, 1.0});
      g_.entries.push_back({row, ti, -1.0});
      ++row;
      kc_.push_back(k.kr / (a * a));    // row is a * (dtheta_j - dtheta_i)
    }
  }
  g_.rows = row;
}

SparseMatrix RigidityMatrix::stiffness_matrix(const std::vector<long> &removed) const
{
  // New column index of every kept column.
  std::vector<long> column(g_.cols, 0);
  for (long c : removed)
    column[c] = -1;
  long kept = 0;
  for (long c = 0; c < g_.cols; ++c)
    if (column[c] == 0)
      column[c] = kept++;
    else
      column[c] = -1;
  SparseMatrix k{kept, kept, {}};
  // Rows of G are stored contiguously: accumulate kc g_r g_r^T row by row.
  std::size_t begin = 0;
  while (begin < g_.entries.size()) {
    std::size_t end = begin;
    const long row = g_.entries[begin].row;
    while (end < g_.entries.size() && g_.entries[end].row == row)
      ++end;
    for (std::size_t p = begin; p < end; ++p)
      for (std::size_t q = begin; q < end; ++q) {
        const long cp = column[g_.entries[p].col], cq = column[g_.entries[q].col];
        if (cp < 0 || cq < 0 || cp > cq) continue;
        k.entries.push_back({cp, cq, kc_[row] * g_.entries[p].value * g_.entries[q].value});
      }
    begin = end;
  }
  return k;
}

namespace {

// Rigid-body modes of the clusters of the pair network in a fixed cell: 2 translations plus a
// rotation per cluster (a lone disk in the frictionless model has no rotation DOF); a cluster
// that wraps the periodic cell cannot rotate.
long rigid_body_modes(const State &state, RigidityModel model, long *clusters)
{
  PeriodicUnionFind uf(state.disks.size());
  for (const Pair &p : state.pairs) {
    int sx, sy;
    state.box.minimum_image(state.disks[p.i].r, state.disks[p.j].r, &sx, &sy);
    uf.unite(p.i, p.j, sx, sy);
  }
  long modes = 0;
  *clusters = 0;
  for (std::size_t d = 0; d < state.disks.size(); ++d) {
    if (uf.find(d) != d) continue;
    ++*clusters;
    const bool lone = uf.cluster_size(d) == 1;
    const bool can_rotate = !uf.wraps(d) && !(lone && model == RigidityModel::frictionless);
    modes += 2 + (can_rotate ? 1 : 0);
  }
  return modes;
}

}    // namespace

RigidityResult compute_rigidity(const State &state, const RigidityOptions &opt)
{
  const RigidityMatrix g(state, opt);
  RigidityResult out;
  out.model = to_string(opt.model);
  out.fixed_cell = opt.fixed_cell;
  out.N = static_cast<long>(state.disks.size());
  for (const Pair &p : state.pairs)
    (p.contact ? out.n_contacts : out.n_distant)++;
  out.N_f = g.matrix().cols;
  out.M = g.matrix().rows;
  using clock = std::chrono::steady_clock;
  const auto seconds_since = [](clock::time_point t) {
    return std::chrono::duration<double>(clock::now() - t).count();
  };
  auto start = clock::now();
  const bool use_svd = opt.svd_limit < 0 || std::min(out.M, out.N_f) <= opt.svd_limit;
  if (!use_svd || opt.svd_limit < 0) {
    out.rank_spqr = sparse_rank(g.matrix());
    out.seconds_rank_spqr = seconds_since(start);
  }
  if (use_svd) {
    start = clock::now();
    out.rank_svd = dense_rank(g.matrix());
    out.seconds_rank_svd = seconds_since(start);
  }
  out.rank = out.rank_svd >= 0 ? out.rank_svd : out.rank_spqr;
  out.rank_method = out.rank_svd >= 0 ? "svd" : "spqr";
  out.k = out.N_f - out.rank;    // dim ker G
  out.h = out.M - out.rank;      // dim ker G^T: rank G^T = rank G
  out.identity_holds = out.N_f + out.h == out.M + out.k &&
                       (out.rank_spqr < 0 || out.rank_svd < 0 || out.rank_spqr == out.rank_svd);
  out.k_rigid_body = rigid_body_modes(state, opt.model, &out.clusters);
  out.k_internal = opt.fixed_cell ? out.k - out.k_rigid_body : -1;
  if (!opt.fixed_cell) out.k_rigid_body = -1;
  // Remove the global translations by pinning the disk with the most pairs.
  std::vector<long> pairs_of(state.disks.size(), 0);
  for (const Pair &p : state.pairs)
    ++pairs_of[p.i], ++pairs_of[p.j];
  const long pinned = std::max_element(pairs_of.begin(), pairs_of.end()) - pairs_of.begin();
  const long d0 = g.dofs_per_disk() * pinned;
  start = clock::now();
  const CholeskyCheck chol = cholesky_check(g.stiffness_matrix({d0, d0 + 1}));
  out.seconds_cholesky = seconds_since(start);
  out.positive_definite = chol.positive_definite;
  out.cholesky_small_pivots = chol.small_pivots;
  out.cholesky_min_pivot_ratio = chol.min_pivot_ratio;
  return out;
}

}    // namespace cohesive_disk
