// Histograms written as CSV next to the JSON: p.d.f. of N, angle theta, the N-T pairs.
#pragma once

#include <string>
#include <vector>

#include "force_statistics.h"

namespace cohesive_disk {

struct Histogram {
  std::vector<double> edges;
  std::vector<long> counts;
  long total = 0;                         // samples, including those outside the edges
  double density(std::size_t b) const;    // count / (total * width)
};

Histogram make_histogram(const std::vector<double> &samples, double lo, double hi, int bins);

// Writes PREFIX_pdf_N.csv (N / unit), PREFIX_theta.csv (theta in degrees, pairs with |F| > tol)
// and PREFIX_NT.csv (one line per pair) pooled over the states.
void write_force_histograms(const std::string &prefix, const std::vector<ForceStatistics> &stats,
                            const std::vector<long> &timesteps, double force_unit,
                            const std::string &unit_name, int bins);

}    // namespace cohesive_disk
