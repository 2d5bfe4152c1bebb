// The fractal-blob form of I(k), eq. (sk-exp), and its Levenberg-Marquardt fit:
//   I(k) = Cst + Phi 2 pi l^2 Gamma(dF) (xi/l)^dF 2F1((1+dF)/2, dF/2; 1; -xi^2 k^2),
// the Fourier transform of C(r) - Phi^2 = Phi (r/l)^(dF-2) exp(-r/xi)  (eq. (crexp)).
// l enters only through the amplitude Phi 2 pi l^(2-dF) Gamma(dF) xi^dF = I(0) - Cst: it is a
// normalisation, not a second length, and it is undetermined as dF -> 2. The fit therefore
// works with the amplitude and reports l derived from it.
#pragma once

#include <string>
#include <vector>

namespace cohesive_disk {

struct FractalParameters {
  double dF = 1.8, xi = 10.0, ell = 0.5, cst = 0.0;
};

// Phi 2 pi l^2 Gamma(dF) (xi/l)^dF: the prefactor of 2F1 in eq. (sk-exp), I(0) - Cst.
double fractal_blob_amplitude(const FractalParameters &p, double phi);

// l from the amplitude, the inverse of fractal_blob_amplitude (NaN at dF = 2).
double fractal_blob_length(double amplitude, double dF, double xi, double phi);

// 2F1((1+dF)/2, dF/2; 1; -xi^2 k^2): the k dependence of eq. (sk-exp), 1 at k = 0, k^-dF
// for xi k >> 1.
double fractal_blob_shape(double k, double dF, double xi);

// eq. (sk-exp)
double fractal_blob_intensity(double k, const FractalParameters &p, double phi);

// A fit is "converged" only if it describes the data: the optimiser stopped at a minimum, the
// reduced chi^2 = chi^2 / (n - 4) is at most kMaxReducedChi2 (residuals of a few sigma at most
// on average), and the parameters are in their physical ranges: 0 < dF <= 2 and xi below
// 2 pi / k_lo, the largest length the fitted range probes. `reason` says which test failed.
constexpr double kMaxReducedChi2 = 10.0;

struct FractalFit {
  FractalParameters value, error;               // error: one standard deviation
  double amplitude = 0, amplitude_error = 0;    // I(0) - Cst, what the data fix instead of l
  double chi2 = 0;                              // sum of squared weighted residuals (of ln I)
  double reduced_chi2 = 0;                      // chi2 / (n_points - 4)
  int n_points = 0, iterations = 0;
  bool minimised = false;    // the optimiser stopped where the gradient of chi^2 vanishes
  bool converged = false;    // minimised and a description of the data (see above)
  std::string reason;        // why not converged (empty when converged)
  double k_min = 0, k_max = 0;
  std::vector<double> residuals;    // (ln I_model - ln I) / (sigma / I) at the fitted points
  // Cst multiplies background(k) / background_norm (1 for the paper's flat Cst; see below)
  double background_norm = 1.0;
};

// eq. (sk-exp) with the constant Cst replaced by Cst background / background_norm when a
// background shape is given (empty: the paper's flat Cst).
double fractal_blob_model(double k, const FractalFit &fit, double phi, double background);

// Weighted least squares of ln I over the points with k_min <= k <= k_max and I > 0, with
// sigma_ln I = sigma_i / I_i (fitting ln I treats an overshoot and an undershoot by the same
// factor alike, as the errors are relative: speckle). Parameters dF, ln xi, ln amplitude and
// Cst / amplitude; starts on a grid of dF and xi k_lo, best chi^2 kept. Uncertainties from the
// covariance (J^T J)^-1 scaled by chi^2 / (n - 4) when that exceeds 1.
// background (optional, one value > 0 per k): the k dependence of the Cst term, normalised at
// the first fitted point (background_norm), e.g. the self term of the disks I_self(k): Cst is
// then the amplitude of a background of uncorrelated disks instead of a constant, and the
// disks' form factor at large k is not read as a bend of the fractal term. Empty: the paper's
// flat Cst.
FractalFit fit_fractal_blob(const std::vector<double> &k, const std::vector<double> &I,
                            const std::vector<double> &sigma, double phi, double k_min,
                            double k_max, const std::vector<double> &background = {});

}    // namespace cohesive_disk
