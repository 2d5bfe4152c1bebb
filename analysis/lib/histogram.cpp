#include "histogram.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <stdexcept>

namespace cohesive_disk {

double Histogram::density(std::size_t b) const
{
  const double width = edges[b + 1] - edges[b];
  return total > 0 && width > 0 ? counts[b] / (total * width) : 0.0;
}

Histogram make_histogram(const std::vector<double> &samples, double lo, double hi, int bins)
{
  if (bins < 1) throw std::invalid_argument("histogram needs at least one bin");
  if (!(hi > lo)) hi = lo + 1.0;
  Histogram h;
  h.edges.resize(bins + 1);
  for (int b = 0; b <= bins; ++b)
    h.edges[b] = lo + (hi - lo) * b / bins;
  h.counts.assign(bins, 0);
  for (double s : samples) {
    ++h.total;
    if (s < lo || s > hi) continue;
    const int b = std::min(bins - 1, static_cast<int>((s - lo) / (hi - lo) * bins));
    ++h.counts[b];
  }
  return h;
}

namespace {

std::ofstream open_csv(const std::string &path)
{
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
  out.precision(10);
  return out;
}

void write_histogram(const std::string &path, const Histogram &h, const std::string &variable)
{
  std::ofstream out = open_csv(path);
  out << variable << "_lo," << variable << "_hi," << variable << ",pdf,count\n";
  for (std::size_t b = 0; b < h.counts.size(); ++b)
    out << h.edges[b] << "," << h.edges[b + 1] << "," << 0.5 * (h.edges[b] + h.edges[b + 1]) << ","
        << h.density(b) << "," << h.counts[b] << "\n";
}

}    // namespace

void write_force_histograms(const std::string &prefix, const std::vector<ForceStatistics> &stats,
                            const std::vector<long> &timesteps, double force_unit,
                            const std::string &unit_name, int bins)
{
  std::vector<double> n_scaled, theta;
  for (const ForceStatistics &s : stats) {
    for (double n : s.N_values)
      n_scaled.push_back(n / force_unit);
    for (double t : s.theta_values)
      if (t >= 0.0) theta.push_back(t);
  }
  double lo = 0.0, hi = 1.0;
  if (!n_scaled.empty()) {
    lo = *std::min_element(n_scaled.begin(), n_scaled.end());
    hi = *std::max_element(n_scaled.begin(), n_scaled.end());
  }
  write_histogram(prefix + "_pdf_N.csv", make_histogram(n_scaled, lo, hi, bins),
                  "N_over_" + unit_name);
  write_histogram(prefix + "_theta.csv", make_histogram(theta, 0.0, 180.0, 36), "theta_deg");
  std::ofstream out = open_csv(prefix + "_NT.csv");
  out << "timestep,N,T,F,theta_deg,contact\n";
  for (std::size_t s = 0; s < stats.size(); ++s)
    for (std::size_t p = 0; p < stats[s].N_values.size(); ++p)
      out << timesteps[s] << "," << stats[s].N_values[p] << "," << stats[s].T_values[p] << ","
          << stats[s].F_values[p] << "," << stats[s].theta_values[p] << ","
          << stats[s].contact_flags[p] << "\n";
}

}    // namespace cohesive_disk
