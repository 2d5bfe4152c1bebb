// Scattering function I(k) = |chi_hat(k)|^2 / A (eq. (scatt)) of the solid indicator, by a
// real-to-complex FFT (FFTW), chi_hat(k) = dx dy sum_r chi(r) exp(-i k.r), orientationally
// averaged in bins of |k|.
#pragma once

#include <vector>

#include "solid_indicator.h"

namespace cohesive_disk {

// Edges of the |k| bins: `count` logarithmic (or linear) bins from k_min to k_max.
std::vector<double> k_bin_edges(double k_min, double k_max, int count, bool logarithmic);

struct BinnedIntensity {
  std::vector<double> edges;      // bin b covers [edges[b], edges[b+1])
  std::vector<double> k_sum;      // sum over the modes of the bin of |k| (full plane, weights)
  std::vector<double> I_sum;      // sum of I
  std::vector<double> I2_sum;     // sum of I^2
  std::vector<double> n_modes;    // number of modes (full k plane)
  double I_zero = 0;              // I(k = 0) = (phi A)^2 / A
  double sum_I_over_A = 0;        // Parseval: sum over all modes of I / A equals phi_grid
  double phi_grid = 0;
  double fft_seconds = 0, binning_seconds = 0;    // wall-clock time of the two steps
};

// I(k) of one grid, binned with the given edges. Modes outside the edges are counted in
// sum_I_over_A only. The grid's FFT buffer is allocated and freed inside.
BinnedIntensity scattering_function(const SolidIndicator &grid, const std::vector<double> &edges);

struct ScatteringCurve {
  std::vector<double> k, I, I_err, k_lo, k_hi, n_modes;
  // standard error from the mode counts alone (speckle), the weights of the fit
  std::vector<double> I_err_modes;
  // the self term of the disks at k (disk_self_scattering.h), mean over the states; empty
  // when unknown (a CSV without the column)
  std::vector<double> I_self;
  std::vector<int> n_states;
};

// Standard error of the mean I of a bin of `modes` modes of one state (full k plane: a mode
// and its mirror -k have the same |chi_hat|^2, so modes / 2 are independent): |chi_hat(k)|^2
// fluctuates like an exponential variable (speckle; chi_hat is a sum over many disks), so the
// mean of m independent modes has the relative error 1 / sqrt(m). Never zero, at most I.
double speckle_error(double mean_I, double modes);

// Average over states, each state with weight 1. I_err: the standard error across states when
// there are several (a noisy estimate with few states: two close values give a tiny error), the
// speckle estimate with one state. I_err_modes: the speckle error of the average,
// sqrt(sum_s speckle_s^2) / n_states, which depends on the mode counts only and so is a safe
// weight even in the bins of a few modes at small k. Empty bins are dropped.
ScatteringCurve average_intensity(const std::vector<BinnedIntensity> &states);

// The FFT step alone (for the benchmark): forward r2c transform of the grid, in place; returns
// sum |X|^2 so that the work cannot be optimised away.
double fft_power_sum(const SolidIndicator &grid);

}    // namespace cohesive_disk
