#include "fractal_fit.h"

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "hypergeometric.h"

namespace cohesive_disk {

double fractal_blob_amplitude(const FractalParameters &p, double phi)
{
  return phi * 2.0 * M_PI * p.ell * p.ell * std::tgamma(p.dF) * std::pow(p.xi / p.ell, p.dF);
}

double fractal_blob_length(double amplitude, double dF, double xi, double phi)
{
  // amplitude = Phi 2 pi Gamma(dF) xi^dF l^(2 - dF)
  return std::pow(amplitude / (phi * 2.0 * M_PI * std::tgamma(dF) * std::pow(xi, dF)),
                  1.0 / (2.0 - dF));
}

double fractal_blob_shape(double k, double dF, double xi)
{
  return hyp2f1_negative_argument(0.5 * (1.0 + dF), 0.5 * dF, 1.0, xi * xi * k * k);
}

// eq. (sk-exp)
double fractal_blob_intensity(double k, const FractalParameters &p, double phi)
{
  return p.cst + fractal_blob_amplitude(p, phi) * fractal_blob_shape(k, p.dF, p.xi);
}

double fractal_blob_model(double k, const FractalFit &fit, double phi, double background)
{
  return fractal_blob_intensity(k, fit.value, phi) +
         fit.value.cst * (background / fit.background_norm - 1.0);
}

namespace {

using Vector4 = Eigen::Vector4d;

// Fit parameters q = (dF, ln xi, ln amplitude, Cst / amplitude): the model is
// amplitude (shape(k; dF, xi) + b(k) Cst / amplitude), so ln I_model = q[2] + ln(shape + q[3] b)
// with b the normalised background (1: the paper's flat Cst).
struct Problem {
  std::vector<double> k, log_I, sigma_log, background;
  double k_lo = 0;
  double log_model(std::size_t i, const Vector4 &q) const
  {
    return q[2] + std::log(fractal_blob_shape(k[i], q[0], std::exp(q[1])) + q[3] * background[i]);
  }
  // The region where the model is defined and positive: 0 < dF < 3 (dF > 2 is refused by the
  // verdict, not by the optimiser, so that a minimum there is found and reported), xi between
  // 1e-4 and 1e6 times 2 pi / k_lo, and I_model > 0 at every point.
  bool admissible(const Vector4 &q) const
  {
    if (!q.allFinite() || !(q[0] > 0.05 && q[0] < 3.0)) return false;
    const double xi_k = std::exp(q[1]) * k_lo;
    if (!(xi_k > 1e-4 && xi_k < 1e6)) return false;
    for (std::size_t i = 0; i < k.size(); ++i)
      if (!(fractal_blob_shape(k[i], q[0], std::exp(q[1])) + q[3] * background[i] > 0.0))
        return false;
    return true;
  }
  Eigen::VectorXd residuals(const Vector4 &q) const
  {
    Eigen::VectorXd r(k.size());
    for (std::size_t i = 0; i < k.size(); ++i)
      r[i] = (log_model(i, q) - log_I[i]) / sigma_log[i];
    return r;
  }
  Eigen::MatrixXd jacobian(const Vector4 &q) const
  {
    Eigen::MatrixXd j(k.size(), 4);
    for (int c = 0; c < 4; ++c) {
      const double step = 1e-6 * std::max(c == 3 ? 1e-2 : 1.0, std::fabs(q[c]));
      Vector4 plus = q, minus = q;
      plus[c] += step;
      minus[c] -= step;
      j.col(c) = (residuals(plus) - residuals(minus)) / (2.0 * step);
    }
    return j;
  }
};

// MINPACK's gtol test: the largest cosine between the residual vector and a column of the
// Jacobian. Zero at a minimum (the gradient J^T r vanishes), whatever the scale of the problem.
double gradient_cosine(const Eigen::MatrixXd &j, const Eigen::VectorXd &r)
{
  const double norm_r = r.norm();
  if (norm_r == 0.0) return 0.0;
  double largest = 0.0;
  for (int c = 0; c < j.cols(); ++c) {
    const double norm_c = j.col(c).norm();
    if (norm_c > 0.0) largest = std::max(largest, std::fabs(j.col(c).dot(r)) / (norm_c * norm_r));
  }
  return largest;
}

constexpr double kGradientTolerance = 1e-5;

struct Minimum {
  Vector4 q;
  double chi2 = 0;
  int iterations = 0;
  bool minimised = false;
};

// Levenberg-Marquardt with Marquardt's diagonal scaling. `minimised` only when the gradient
// test holds at the end: a run that finds no downhill step from a point where the gradient does
// not vanish (at the edge of the admissible region, say) has not found a minimum.
Minimum levenberg_marquardt(const Problem &pb, Vector4 q)
{
  Minimum m;
  double lambda = 1e-3;
  Eigen::VectorXd r = pb.residuals(q);
  double chi2 = r.squaredNorm();
  for (m.iterations = 0; m.iterations < 500; ++m.iterations) {
    const Eigen::MatrixXd j = pb.jacobian(q);
    if (gradient_cosine(j, r) < kGradientTolerance) {
      m.minimised = true;
      break;
    }
    const Eigen::Matrix4d jtj = j.transpose() * j;
    const Vector4 grad = j.transpose() * r;
    bool improved = false, stalled = false;
    for (int attempt = 0; attempt < 40; ++attempt, lambda *= 10.0) {
      Eigen::Matrix4d a = jtj;
      a.diagonal() += lambda * jtj.diagonal().cwiseMax(1e-30);
      const Vector4 trial = q - a.ldlt().solve(grad);
      if (pb.admissible(trial)) {
        const Eigen::VectorXd rt = pb.residuals(trial);
        const double chi2t = rt.squaredNorm();
        if (std::isfinite(chi2t) && chi2t < chi2) {
          stalled = chi2 - chi2t <= 1e-14 * chi2;    // no measurable progress left
          q = trial;
          r = rt;
          chi2 = chi2t;
          lambda = std::max(lambda / 10.0, 1e-12);
          improved = true;
          break;
        }
      }
    }
    if (!improved || stalled) break;    // the gradient test below decides
  }
  if (!m.minimised) m.minimised = gradient_cosine(pb.jacobian(q), r) < kGradientTolerance;
  m.q = q;
  m.chi2 = chi2;
  return m;
}

}    // namespace

FractalFit fit_fractal_blob(const std::vector<double> &k, const std::vector<double> &I,
                            const std::vector<double> &sigma, double phi, double k_min,
                            double k_max, const std::vector<double> &background)
{
  if (!background.empty() && background.size() != k.size())
    throw std::invalid_argument("fractal fit: one background value per k needed");
  Problem pb;
  for (std::size_t i = 0; i < k.size(); ++i) {
    if (k[i] < k_min || k[i] > k_max || !(I[i] > 0.0)) continue;
    if (!background.empty() && !(background[i] > 0.0))
      throw std::invalid_argument("fractal fit: the background must be > 0 in the k range");
    pb.k.push_back(k[i]);
    pb.background.push_back(background.empty() ? 1.0 : background[i]);
    pb.log_I.push_back(std::log(I[i]));
    // relative error, with a floor of 1 %: eq. (sk-exp) is not exact to better than that, and
    // a bin of 10^5 modes must not outweigh the rest of the curve
    const double s = sigma.empty() ? 0.0 : sigma[i];
    pb.sigma_log.push_back(std::max(s / I[i], 1e-2));
  }
  if (pb.k.size() < 5) throw std::runtime_error("fractal fit: fewer than 5 points in the k range");
  pb.k_lo = pb.k.front();
  const double background_norm = pb.background.front();
  for (double &b : pb.background)
    b /= background_norm;
  Minimum best;
  best.chi2 = std::numeric_limits<double>::infinity();
  for (double dF : {1.3, 1.6, 1.9}) {
    for (double xi_k : {0.5, 2.0, 8.0}) {
      const double xi = xi_k / pb.k_lo;
      // amplitude through the first point, Cst = 0: an admissible start by construction
      const double amplitude = std::exp(pb.log_I.front()) / fractal_blob_shape(pb.k_lo, dF, xi);
      const Minimum m = levenberg_marquardt(pb, Vector4{dF, std::log(xi), std::log(amplitude), 0});
      // a minimum beats a point that is not one; among equals the lower chi^2
      if (std::isfinite(m.chi2) &&
          (m.minimised > best.minimised || (m.minimised == best.minimised && m.chi2 < best.chi2)))
        best = m;
    }
  }
  FractalFit fit;
  fit.background_norm = background_norm;
  const Vector4 &q = best.q;
  fit.n_points = static_cast<int>(pb.k.size());
  fit.iterations = best.iterations;
  fit.chi2 = best.chi2;
  fit.reduced_chi2 = best.chi2 / std::max(1, fit.n_points - 4);
  fit.minimised = best.minimised;
  fit.amplitude = std::exp(q[2]);
  fit.value.dF = q[0];
  fit.value.xi = std::exp(q[1]);
  fit.value.cst = q[3] * fit.amplitude;
  fit.value.ell = fractal_blob_length(fit.amplitude, fit.value.dF, fit.value.xi, phi);
  const Eigen::VectorXd residuals = pb.residuals(q);
  fit.residuals.assign(residuals.data(), residuals.data() + residuals.size());
  // covariance of q, and of the derived parameters by linear propagation
  const Eigen::MatrixXd j = pb.jacobian(q);
  const Eigen::Matrix4d cov = (j.transpose() * j).inverse() * std::max(1.0, fit.reduced_chi2);
  const auto spread = [&cov](const Vector4 &gradient) {
    return std::sqrt(std::fabs(gradient.dot(cov * gradient)));
  };
  fit.error.dF = spread({1, 0, 0, 0});
  fit.error.xi = fit.value.xi * spread({0, 1, 0, 0});
  fit.amplitude_error = fit.amplitude * spread({0, 0, 1, 0});
  fit.error.cst = spread({0, 0, q[3] * fit.amplitude, fit.amplitude});
  // ln l = (ln amplitude - ln(2 pi Phi Gamma(dF)) - dF ln xi) / (2 - dF)
  const double h = 1e-6;
  const auto log_ell = [&](const Vector4 &p) {
    return std::log(fractal_blob_length(std::exp(p[2]), p[0], std::exp(p[1]), phi));
  };
  Vector4 d_log_ell;
  for (int c = 0; c < 4; ++c) {
    Vector4 plus = q, minus = q;
    plus[c] += h;
    minus[c] -= h;
    d_log_ell[c] = (log_ell(plus) - log_ell(minus)) / (2.0 * h);
  }
  fit.error.ell = fit.value.ell * spread(d_log_ell);
  fit.k_min = k_min;
  fit.k_max = k_max;
  // A correlation length beyond the largest length the fitted range probes (2 pi / k_lo), a
  // dimension outside (0, 2], or residuals far beyond the errors: the data are not described,
  // whatever the optimiser says. Every failed test is named.
  std::vector<std::string> failed;
  if (!fit.minimised) failed.push_back("the optimiser did not reach a minimum");
  if (!(fit.reduced_chi2 <= kMaxReducedChi2)) {
    std::ostringstream text;
    text.precision(4);
    text << "reduced chi2 = " << fit.reduced_chi2 << " > " << kMaxReducedChi2;
    failed.push_back(text.str());
  }
  if (!(fit.value.dF > 0.0 && fit.value.dF <= 2.0)) failed.push_back("dF outside (0, 2]");
  if (!(fit.value.xi < 2.0 * M_PI / pb.k_lo))
    failed.push_back("xi beyond 2 pi / k_min of the fitted points");
  for (const std::string &f : failed)
    fit.reason += (fit.reason.empty() ? "" : "; ") + f;
  fit.converged = fit.reason.empty();
  return fit;
}

}    // namespace cohesive_disk
