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

// alpha - sin(alpha) cos(alpha): the area of a circular segment of half-angle alpha over R^2
// (series for small angles, where the difference loses its digits).
double segment_area_factor(double alpha)
{
  if (alpha < 1e-2) {
    const double a2 = alpha * alpha;
    return alpha * a2 * (2.0 / 3.0 - a2 * (2.0 / 15.0 - a2 * 4.0 / 315.0));
  }
  return alpha - 0.5 * std::sin(2.0 * alpha);
}

}    // namespace

double contact_point_distance(double d, double ri, double rj)
{
  const double gap = d - ri - rj;
  if (d <= std::fabs(ri - rj)) return ri <= rj ? 0.0 : d;    // one disk inside the other
  // (2 d x half chord)^2, as a product of the four factors of Heron's formula: exact for a small
  // overlap -gap, where d^2 - (...)^2 would cancel.
  const double product = -gap * (d + ri - rj) * (d - ri + rj) * (d + ri + rj);
  if (!(gap < 0.0) || !(product > 0.0)) return ri + 0.5 * gap;
  const double half_chord = std::sqrt(product) / (2.0 * d);
  const double chord_from_i = (d * d + ri * ri - rj * rj) / (2.0 * d);
  // The intersection is the segment of i beyond the chord plus the segment of j beyond it. A
  // segment of half-angle alpha has area R^2 f(alpha) and first moment 2 s^3 / 3 about its
  // disk's centre (s the half chord): the two moments cancel in the centroid, l_i = d A_j / A.
  const double alpha_i = std::atan2(half_chord, chord_from_i);
  const double alpha_j = std::atan2(half_chord, d - chord_from_i);
  const double area_i = ri * ri * segment_area_factor(alpha_i);
  const double area_j = rj * rj * segment_area_factor(alpha_j);
  if (!(area_i + area_j > 0.0)) return ri + 0.5 * gap;
  return d * area_j / (area_i + area_j);
}

namespace {

// One row of G: the relative displacement component `e` (unit vector) of the contact point of j
// with respect to i, delta u = u_j - u_i - (l_i dtheta_i + l_j dtheta_j) t - eps . r_ij  (eq.
// deprel1, with the lever arms l_i + l_j = |r_ij| to the contact point; rotate = false for the
// normal row). Columns are a dtheta and a eps, so the lever arms enter as l / a.
void relative_displacement_row(SparseMatrix &g, long row, const Vec2 &e, bool rotate, long dof_i,
                               long dof_j, long dof_theta_i, long dof_theta_j, long dof_strain,
                               const Vec2 &r_ij, double li_over_a, double lj_over_a, double a)
{
  g.entries.push_back({row, dof_j, e.x});
  g.entries.push_back({row, dof_j + 1, e.y});
  g.entries.push_back({row, dof_i, -e.x});
  g.entries.push_back({row, dof_i + 1, -e.y});
  if (rotate && dof_theta_i >= 0) {
    g.entries.push_back({row, dof_theta_i, -li_over_a});
    g.entries.push_back({row, dof_theta_j, -lj_over_a});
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
    const double li = contact_point_distance(len, state.disks[p.i].radius, state.disks[p.j].radius);
    const double li_a = li / a, lj_a = (len - li) / a;
    relative_displacement_row(g_, row++, nrm, false, di, dj, ti, tj, strain, r, li_a, lj_a, a);
    kc_.push_back(p.contact ? k.kn : -k.f0 / k.d0);    // distant pair: attraction slope -F0/D0
    if (!p.contact || opt.model == RigidityModel::frictionless) continue;
    relative_displacement_row(g_, row++, tan, true, di, dj, ti, tj, strain, r, li_a, lj_a, a);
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
