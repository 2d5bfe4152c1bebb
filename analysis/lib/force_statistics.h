// Force statistics of an equilibrium state (section IV of the paper): coordination numbers,
// rattlers, repulsive / attractive / vanishing normal forces, stress and the Rumpf relation,
// the percolation threshold F_perc of the force network, and the samples for the histograms.
//
// Definitions (documented in docs/analysis.rst):
//  - a pair "carries force" if max(|N|, |T|, N^e, |Gr|/a) > tol. An adhesive contact at rest
//    (N = T = 0, N^e = F0) carries force: its elastic repulsion balances the attraction F0.
//  - a rattler is a disk none of whose pairs carries force; x_k is the fraction of disks with k
//    force-carrying pairs (x_0 = rattler fraction); z* = z_active / (1 - x_0)  (eq. (defzs)).
//  - z = 2 (N_c + N_d) / N counts every listed pair (contacts and distant attractions),
//    z = z_plus + z_minus + z_zero with N > tol, N < -tol, |N| <= tol.
#pragma once

#include <array>
#include <vector>

#include "state.h"

namespace cohesive_disk {

struct ForceOptions {
  double length_unit = 1.0;    // a
  double f0 = 1.0;             // F0, for F1 = max(F0, P a)
  double tolerance = -1.0;     // absolute force tolerance; < 0: 1e-4 F1
};

struct ForceStatistics {
  long N = 0, n_pairs = 0, n_contacts = 0, n_distant = 0;
  double z = 0, z_contacts = 0, z_distant = 0, z_plus = 0, z_minus = 0, z_zero = 0;
  double z_active = 0, z_star = 0;
  std::array<double, 8> x_k{};    // k = 0..6, and x_k[7] = fraction with more than 6
  double rattler_fraction = 0;
  double zero_force_fraction = 0;    // pairs with |F| <= tol
  double phi = 0;
  double N_mean = 0;                           // <N> over all pairs
  double N_plus_mean = 0, N_plus_rms = 0;      // over N > tol
  double N_minus_mean = 0, N_minus_rms = 0;    // over N < -tol (mean is negative)
  double Ne_mean = 0;
  std::array<double, 3> stress{};    // sigma_xx, sigma_yy, sigma_xy (compression > 0)
  double pressure = 0, P_star = 0, F1 = 0, tolerance = 0;
  bool percolating = false;
  double F_perc = 0;         // largest F such that the pairs with |F| >= F wrap the periodic cell
  double rumpf_force = 0;    // (7 pi a / 9) P / (z Phi)            (eq. (rumpf2D))
  double rumpf_ratio = 0;    // <N> / rumpf_force
  double rumpf_ratio_measured_d = 0;    // <N> / (pi <d^2> P / (<d> z Phi))  (eq. (rumpf_D))
  // Per-pair samples for the histograms: N, T, |F|, theta (degrees, -1 when |F| <= tol).
  std::vector<double> N_values, T_values, F_values, theta_values;
  std::vector<int> contact_flags;
};

// sigma = (1/A) sum_pairs F (x) r_ij, F the force of i on j  (eq. (cell), contact term)
std::array<double, 3> contact_stress(const State &state);

// theta = angle between n and F, 0 for pure repulsion, 180 degrees for pure tension
double force_angle_degrees(double N, double T);

// Largest F such that the pairs with |F| >= F make a cluster that wraps the cell; false if none.
bool percolation_threshold(const State &state, double *f_perc);

ForceStatistics compute_force_statistics(const State &state, const ForceOptions &options);

}    // namespace cohesive_disk
