#include "elastic_moduli.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

#include "ldlt_factorization.h"
#include "stiffness_rows.h"

namespace cohesive_disk {

double bulk_modulus(const VoigtMatrix &c)
{
  return (c[0][0] + c[1][1] + c[0][1] + c[1][0]) / 4.0;
}

double pure_shear_modulus(const VoigtMatrix &c)
{
  return (c[0][0] + c[1][1] - c[0][1] - c[1][0]) / 4.0;
}

double shear_modulus(const VoigtMatrix &c)
{
  return (pure_shear_modulus(c) + c[2][2]) / 2.0;
}

namespace {

using clock_type = std::chrono::steady_clock;
double seconds_since(clock_type::time_point t)
{
  return std::chrono::duration<double>(clock_type::now() - t).count();
}

// y = G x for one row set (x over the disk DOFs).
std::vector<double> apply_rows(const StiffnessRows &rows, const std::vector<double> &x)
{
  std::vector<double> y(rows.g.rows, 0.0);
  for (const Triplet &e : rows.g.entries)
    y[e.row] += e.value * x[e.col];
  return y;
}

double norm(const std::vector<double> &v)
{
  double s = 0.0;
  for (double x : v)
    s += x * x;
  return std::sqrt(s);
}

// What the condensation needs besides K: the rows, their affine values d[strain][set][row],
// the forces F[strain] on the kept unknowns and their scales, the column map.
struct Condensation {
  const std::vector<StiffnessRows> &rows;
  const std::array<std::vector<std::vector<double>>, 3> &d;
  const std::array<std::vector<double>, 3> &force;
  const std::array<double, 3> &force_scale;
  const std::vector<long> &column;
  long kept;
  double area;
};

// One attempt: factorise K with the pivots below `tolerance` pinned, solve K U = F for the three
// strains and fill C; false (and out->failure) when the solve is not accepted.
bool condense(const SparseMatrix &k, const Condensation &p, double tolerance,
              const ElasticOptions &opt, ElasticModuli *out)
{
  auto start = clock_type::now();
  LdltOptions lopt;
  lopt.zero_pivot_tolerance = tolerance;
  lopt.pin_zero_pivots = true;
  const LdltFactorization ldlt(k, lopt);
  out->seconds_factorize += seconds_since(start);
  out->pivot_tolerance = tolerance;
  out->zero_pivots = static_cast<long>(ldlt.pinned().size());
  out->mechanisms = std::max(0L, out->zero_pivots - 2);    // 0 when every disk is a rattler
  out->negative_pivots = ldlt.negative_pivots();
  out->rcond = ldlt.rcond();
  out->residual = 0.0;
  if (out->rcond < opt.min_rcond) {
    std::ostringstream why;
    why << "ill-conditioned reduced stiffness matrix: rcond " << out->rcond << " < "
        << opt.min_rcond;
    out->failure = why.str();
    return false;
  }
  start = clock_type::now();
  const long kept = p.kept, columns = static_cast<long>(p.column.size());
  for (int b = 0; b < 3; ++b) {
    // Solve, one step of iterative refinement, then the residual of the full system.
    std::vector<double> u = ldlt.solve(p.force[b]);
    std::vector<double> ku = ldlt.multiply(u);
    std::vector<double> rest(kept);
    for (long c = 0; c < kept; ++c)
      rest[c] = p.force[b][c] - ku[c];
    const std::vector<double> du = ldlt.solve(rest);
    for (long c = 0; c < kept; ++c)
      u[c] += du[c];
    ku = ldlt.multiply(u);
    for (long c = 0; c < kept; ++c)
      rest[c] = p.force[b][c] - ku[c];
    out->residual = std::max(out->residual, norm(rest) / p.force_scale[b]);
    // Force increments Kc (G U + d_b) and the stress they give for every strain a.
    std::vector<double> u_full(columns, 0.0);
    for (long c = 0; c < columns; ++c)
      if (p.column[c] >= 0) u_full[c] = u[p.column[c]];
    for (int a = 0; a < 3; ++a)
      out->C[a][b] = 0.0;
    for (std::size_t s = 0; s < p.rows.size(); ++s) {
      const std::vector<double> gu = apply_rows(p.rows[s], u_full);
      for (long r = 0; r < p.rows[s].g.rows; ++r) {
        const double df = p.rows[s].k[r] * (gu[r] + p.d[b][s][r]);
        for (int a = 0; a < 3; ++a)
          out->C[a][b] += p.d[a][s][r] * df / p.area;
      }
    }
  }
  out->seconds_solve += seconds_since(start);
  double largest = 0.0, asym = 0.0;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      largest = std::max(largest, std::abs(out->C_affine[a][b]));
      asym = std::max(asym, std::abs(out->C[a][b] - out->C[b][a]));
    }
  out->asymmetry = largest > 0.0 ? asym / largest : 0.0;
  if (out->residual > opt.max_residual) {
    std::ostringstream why;
    why << "K U = F not solved: relative residual " << out->residual << " > " << opt.max_residual
        << " (the strain loads a zero mode of K)";
    out->failure = why.str();
    return false;
  }
  out->failure.clear();
  return true;
}

}    // namespace

ElasticModuli compute_elastic_moduli(const State &state, const ElasticOptions &opt)
{
  ElasticModuli out;
  auto start = clock_type::now();
  out.N = static_cast<long>(state.disks.size());
  for (const Pair &p : state.pairs)
    (p.contact ? out.n_contacts : out.n_distant)++;
  out.area = state.box.area();
  long dpd = 0;
  const std::vector<StiffnessRows> rows = stiffness_rows(state, opt.rigidity, opt.prestress, &dpd);
  const long columns = dpd * out.N;

  // Rattlers: no pair, no stiffness.
  std::vector<char> has_pair(state.disks.size(), 0);
  for (const Pair &p : state.pairs)
    has_pair[p.i] = has_pair[p.j] = 1;
  std::vector<long> removed;
  for (long d = 0; d < out.N; ++d)
    if (!has_pair[d]) {
      ++out.rattlers;
      for (long c = 0; c < dpd; ++c)
        removed.push_back(dpd * d + c);
    }
  long kept = 0;
  const std::vector<long> column = kept_columns(columns, removed, &kept);
  out.dofs = kept;
  const SparseMatrix k = upper_stiffness(rows, column, kept);

  // Affine relative displacements d_a of every row and the forces F_a = -G^T Kc d_a.
  std::array<std::vector<std::vector<double>>, 3> d;    // [strain][row set][row]
  std::array<std::vector<double>, 3> force;             // [strain][kept column]
  // Residuals are measured against the sum of the magnitudes of the terms of F: F itself
  // vanishes by symmetry in a lattice, where only round-off is left.
  std::array<double, 3> force_scale{};
  for (int a = 0; a < 3; ++a) {
    force[a].assign(kept, 0.0);
    std::vector<double> magnitude(kept, 0.0);
    for (const StiffnessRows &set : rows) {
      d[a].push_back(affine_relative_displacements(set, state, dpd, unit_strain(a)));
      const std::vector<double> &da = d[a].back();
      for (const Triplet &e : set.g.entries)
        if (column[e.col] >= 0) {
          const double term = e.value * set.k[e.row] * da[e.row];
          force[a][column[e.col]] -= term;
          magnitude[column[e.col]] += std::abs(term);
        }
    }
    force_scale[a] = std::max(norm(magnitude), std::numeric_limits<double>::min());
  }
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      double w = 0.0;
      for (std::size_t s = 0; s < rows.size(); ++s)
        for (long r = 0; r < rows[s].g.rows; ++r)
          w += d[a][s][r] * rows[s].k[r] * d[b][s][r];
      out.C_affine[a][b] = w / out.area;
    }
  out.bulk_affine = bulk_modulus(out.C_affine);
  out.shear_affine = shear_modulus(out.C_affine);
  out.pure_shear_affine = pure_shear_modulus(out.C_affine);
  out.seconds_assemble = seconds_since(start);
  const Condensation problem{rows, d, force, force_scale, column, kept, out.area};

  // Pinning soft but non-zero pivots leaves a residual: retry with smaller tolerances (the
  // rcond check still guards the conditioning).
  for (double tolerance = opt.zero_pivot_tolerance;; tolerance *= 1e-2) {
    if (condense(k, problem, tolerance, opt, &out)) break;
    if (tolerance * 1e-2 < 0.5 * opt.smallest_pivot_tolerance) return out;    // 1e-14 tried
  }
  out.solved = true;
  out.bulk = bulk_modulus(out.C);
  out.shear = shear_modulus(out.C);
  out.pure_shear = pure_shear_modulus(out.C);
  return out;
}

}    // namespace cohesive_disk
