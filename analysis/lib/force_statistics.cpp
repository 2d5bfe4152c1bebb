#include "force_statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "periodic_union_find.h"

namespace cohesive_disk {

std::array<double, 3> contact_stress(const State &state)
{
  std::array<double, 3> s{0.0, 0.0, 0.0};
  for (const Pair &p : state.pairs) {
    const Vec2 r = state.branch_vector(p);
    const double len = std::hypot(r.x, r.y);
    const Vec2 n{r.x / len, r.y / len}, t{-n.y, n.x};
    const Vec2 f{p.N * n.x + p.T * t.x, p.N * n.y + p.T * t.y};
    s[0] += f.x * r.x;
    s[1] += f.y * r.y;
    s[2] += 0.5 * (f.x * r.y + f.y * r.x);
  }
  const double area = state.box.area();
  for (double &v : s)
    v /= area;
  return s;
}

double force_angle_degrees(double N, double T)
{
  return std::atan2(std::fabs(T), N) * 180.0 / M_PI;
}

bool percolation_threshold(const State &state, double *f_perc)
{
  std::vector<std::size_t> order(state.pairs.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return state.pairs[a].force_magnitude() > state.pairs[b].force_magnitude();
  });
  PeriodicUnionFind uf(state.disks.size());
  for (std::size_t k : order) {
    const Pair &p = state.pairs[k];
    int sx, sy;
    state.box.minimum_image(state.disks[p.i].r, state.disks[p.j].r, &sx, &sy);
    if (uf.unite(p.i, p.j, sx, sy)) {
      *f_perc = p.force_magnitude();
      return true;
    }
  }
  *f_perc = 0.0;
  return false;
}

ForceStatistics compute_force_statistics(const State &state, const ForceOptions &opt)
{
  ForceStatistics out;
  const double a = opt.length_unit;
  out.N = static_cast<long>(state.disks.size());
  out.n_pairs = static_cast<long>(state.pairs.size());
  out.phi = state.solid_fraction();
  out.stress = contact_stress(state);
  out.pressure = 0.5 * (out.stress[0] + out.stress[1]);
  out.F1 = std::max(opt.f0, std::fabs(out.pressure) * a);
  out.P_star = opt.f0 > 0.0 ? out.pressure * a / opt.f0 : 0.0;
  out.tolerance = opt.tolerance >= 0.0 ? opt.tolerance : 1e-4 * out.F1;
  const double tol = out.tolerance;

  std::vector<int> active_pairs(state.disks.size(), 0);
  long n_plus = 0, n_minus = 0, n_zero = 0, n_active = 0, n_zero_force = 0;
  double sum_n = 0, sum_plus = 0, sum_plus2 = 0, sum_minus = 0, sum_minus2 = 0, sum_ne = 0;
  for (const Pair &p : state.pairs) {
    (p.contact ? out.n_contacts : out.n_distant)++;
    const double f = p.force_magnitude();
    sum_n += p.N;
    sum_ne += p.Ne;
    if (p.N > tol) {
      ++n_plus;
      sum_plus += p.N;
      sum_plus2 += p.N * p.N;
    } else if (p.N < -tol) {
      ++n_minus;
      sum_minus += p.N;
      sum_minus2 += p.N * p.N;
    } else {
      ++n_zero;
    }
    if (f <= tol) ++n_zero_force;
    const double carried = std::max({std::fabs(p.N), std::fabs(p.T), p.Ne, std::fabs(p.Gr) / a});
    if (carried > tol) {
      ++n_active;
      ++active_pairs[p.i];
      ++active_pairs[p.j];
    }
    out.N_values.push_back(p.N);
    out.T_values.push_back(p.T);
    out.F_values.push_back(f);
    out.theta_values.push_back(f > tol ? force_angle_degrees(p.N, p.T) : -1.0);
    out.contact_flags.push_back(p.contact ? 1 : 0);
  }
  const double n = static_cast<double>(out.N);
  out.z = 2.0 * out.n_pairs / n;
  out.z_contacts = 2.0 * out.n_contacts / n;
  out.z_distant = 2.0 * out.n_distant / n;
  out.z_plus = 2.0 * n_plus / n;
  out.z_minus = 2.0 * n_minus / n;
  out.z_zero = 2.0 * n_zero / n;
  out.z_active = 2.0 * n_active / n;
  // fractions from integer counts, one division each (adding 1/42 42 times gave 1 + 7e-16)
  std::array<long, 8> disks_with{};
  for (int c : active_pairs)
    ++disks_with[std::min(c, 7)];
  for (int c = 0; c < 8; ++c)
    out.x_k[c] = disks_with[c] / n;
  out.rattler_fraction = out.x_k[0];
  const long backbone = out.N - disks_with[0];                    // disks that are not rattlers
  out.z_star = backbone > 0 ? 2.0 * n_active / backbone : 0.0;    // eq. (defzs)
  out.zero_force_fraction = out.n_pairs ? static_cast<double>(n_zero_force) / out.n_pairs : 0.0;
  out.N_mean = out.n_pairs ? sum_n / out.n_pairs : 0.0;
  out.Ne_mean = out.n_pairs ? sum_ne / out.n_pairs : 0.0;
  out.N_plus_mean = n_plus ? sum_plus / n_plus : 0.0;
  out.N_plus_rms = n_plus ? std::sqrt(sum_plus2 / n_plus) : 0.0;
  out.N_minus_mean = n_minus ? sum_minus / n_minus : 0.0;
  out.N_minus_rms = n_minus ? std::sqrt(sum_minus2 / n_minus) : 0.0;
  out.percolating = percolation_threshold(state, &out.F_perc);

  // Rumpf relation (eqs. (rumpf_D), (rumpf2D)).
  double mean_d = 0.0, mean_d2 = 0.0;
  for (const Disk &d : state.disks) {
    mean_d += 2.0 * d.radius / n;
    mean_d2 += 4.0 * d.radius * d.radius / n;
  }
  // at P* ~ 0 the relation has no meaning: the ratios stay NaN (null in JSON) unless the
  // pressure exceeds 1e-3 F1/a, ten times the equilibrium criterion's tolerance on it
  out.rumpf_force = out.rumpf_ratio = out.rumpf_ratio_measured_d =
      std::numeric_limits<double>::quiet_NaN();
  if (out.z > 0.0 && std::fabs(out.pressure) * a > 1e-3 * out.F1) {
    out.rumpf_force = 7.0 * M_PI * a / 9.0 * out.pressure / (out.z * out.phi);
    out.rumpf_ratio = out.N_mean / out.rumpf_force;
    const double measured = M_PI * mean_d2 / mean_d * out.pressure / (out.z * out.phi);
    out.rumpf_ratio_measured_d = out.N_mean / measured;
  }
  return out;
}

}    // namespace cohesive_disk
