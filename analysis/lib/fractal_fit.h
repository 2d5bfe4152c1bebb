// The fractal-blob form of I(k), eq. (sk-exp), and its Levenberg-Marquardt fit:
//   I(k) = Cst + Phi 2 pi l^2 Gamma(dF) (xi/l)^dF 2F1((1+dF)/2, dF/2; 1; -xi^2 k^2),
// the Fourier transform of C(r) - Phi^2 = Phi (r/l)^(dF-2) exp(-r/xi)  (eq. crexp).
#pragma once

#include <string>
#include <vector>

namespace cohesive_disk {

struct FractalParameters {
  double dF = 1.8, xi = 10.0, ell = 0.5, cst = 0.0;
};

// eq. (sk-exp)
double fractal_blob_intensity(double k, const FractalParameters &p, double phi);

// A fit is "converged" only if it describes the data: the optimiser stopped at a minimum, the
// reduced chi^2 = chi^2 / (n - 4) is at most kMaxReducedChi2 (residuals of a few sigma at most
// on average), and the parameters are in their physical ranges: 0 < dF <= 2 and xi below
// 2 pi / k_lo, the largest length the fitted range probes. `reason` says which test failed.
constexpr double kMaxReducedChi2 = 10.0;

struct FractalFit {
  FractalParameters value, error;    // error: one standard deviation
  double chi2 = 0;                   // sum of squared weighted residuals
  double reduced_chi2 = 0;           // chi2 / (n_points - 4)
  int n_points = 0, iterations = 0;
  bool minimised = false;    // the optimiser found no downhill step left
  bool converged = false;    // minimised and a description of the data (see above)
  std::string reason;        // why not converged (empty when converged)
  double k_min = 0, k_max = 0;
};

// Weighted least squares over the points with k_min <= k <= k_max, sigma_i = max(I_err_i,
// 1e-2 I_i). Parameters dF, ln xi, ln l, Cst; a few starting points, best chi^2 kept.
// Uncertainties from the covariance (J^T J)^-1 scaled by chi^2 / (n - 4).
FractalFit fit_fractal_blob(const std::vector<double> &k, const std::vector<double> &I,
                            const std::vector<double> &I_err, double phi, double k_min,
                            double k_max);

}    // namespace cohesive_disk
