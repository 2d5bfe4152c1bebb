#include "fractal_fit.h"

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "hypergeometric.h"

namespace cohesive_disk {

double fractal_blob_intensity(double k, const FractalParameters &p, double phi)
{
  const double x = p.xi * p.xi * k * k;
  return p.cst + phi * 2.0 * M_PI * p.ell * p.ell * std::tgamma(p.dF) *
                     std::pow(p.xi / p.ell, p.dF) *
                     hyp2f1_negative_argument(0.5 * (1.0 + p.dF), 0.5 * p.dF, 1.0, x);
}

namespace {

using Vector4 = Eigen::Vector4d;

struct Problem {
  std::vector<double> k, I, sigma;
  double phi;
  FractalParameters unpack(const Vector4 &q) const
  {
    return {q[0], std::exp(q[1]), std::exp(q[2]), q[3]};
  }
  // 0 < dF < 2, and l within a factor e^12 of xi: at dF -> 2 the amplitude no longer depends
  // on l, which must not drift away.
  bool admissible(const Vector4 &q) const
  {
    return q[0] > 0.05 && q[0] < 2.0 - 1e-3 && std::fabs(q[2] - q[1]) < 12.0;
  }
  Eigen::VectorXd residuals(const Vector4 &q) const
  {
    const FractalParameters p = unpack(q);
    Eigen::VectorXd r(k.size());
    for (std::size_t i = 0; i < k.size(); ++i)
      r[i] = (fractal_blob_intensity(k[i], p, phi) - I[i]) / sigma[i];
    return r;
  }
  Eigen::MatrixXd jacobian(const Vector4 &q) const
  {
    Eigen::MatrixXd j(k.size(), 4);
    for (int c = 0; c < 4; ++c) {
      const double step = c == 3 ? 1e-6 * (std::fabs(q[3]) + 1e-3 * std::fabs(I.back()) + 1e-30)
                                 : 1e-6 * std::max(1.0, std::fabs(q[c]));
      Vector4 plus = q, minus = q;
      plus[c] += step;
      minus[c] -= step;
      j.col(c) = (residuals(plus) - residuals(minus)) / (2.0 * step);
    }
    return j;
  }
};

// Levenberg-Marquardt with Marquardt's diagonal scaling.
FractalFit levenberg_marquardt(const Problem &pb, Vector4 q)
{
  FractalFit fit;
  double lambda = 1e-3;
  Eigen::VectorXd r = pb.residuals(q);
  double chi2 = r.squaredNorm();
  for (fit.iterations = 0; fit.iterations < 200; ++fit.iterations) {
    const Eigen::MatrixXd j = pb.jacobian(q);
    const Eigen::Matrix4d jtj = j.transpose() * j;
    const Vector4 grad = j.transpose() * r;
    bool improved = false;
    for (int attempt = 0; attempt < 30 && !improved; ++attempt) {
      Eigen::Matrix4d a = jtj;
      a.diagonal() += lambda * jtj.diagonal().cwiseMax(1e-30);
      const Vector4 step = -a.ldlt().solve(grad);
      const Vector4 trial = q + step;
      if (pb.admissible(trial) && step.allFinite()) {
        const Eigen::VectorXd rt = pb.residuals(trial);
        const double chi2t = rt.squaredNorm();
        if (std::isfinite(chi2t) && chi2t < chi2) {
          const double gain = (chi2 - chi2t) / std::max(chi2, 1e-300);
          q = trial;
          r = rt;
          chi2 = chi2t;
          lambda = std::max(lambda / 10.0, 1e-12);
          improved = true;
          if (gain < 1e-12 || step.norm() < 1e-12) fit.converged = true;
          break;
        }
      }
      lambda *= 10.0;
    }
    if (!improved) {
      fit.converged = true;    // no downhill step left: at a minimum
      break;
    }
    if (fit.converged) break;
  }
  fit.value = pb.unpack(q);
  fit.chi2 = chi2;
  fit.n_points = static_cast<int>(pb.k.size());
  const Eigen::MatrixXd j = pb.jacobian(q);
  const Eigen::Matrix4d jtj = j.transpose() * j;
  const int dof = std::max(1, fit.n_points - 4);
  const Eigen::Matrix4d cov = jtj.inverse() * (chi2 / dof);
  fit.error = {std::sqrt(std::fabs(cov(0, 0))), fit.value.xi * std::sqrt(std::fabs(cov(1, 1))),
               fit.value.ell * std::sqrt(std::fabs(cov(2, 2))), std::sqrt(std::fabs(cov(3, 3)))};
  return fit;
}

}    // namespace

FractalFit fit_fractal_blob(const std::vector<double> &k, const std::vector<double> &I,
                            const std::vector<double> &I_err, double phi, double k_min,
                            double k_max)
{
  Problem pb;
  pb.phi = phi;
  for (std::size_t i = 0; i < k.size(); ++i) {
    if (k[i] < k_min || k[i] > k_max || !(I[i] > 0.0)) continue;
    pb.k.push_back(k[i]);
    pb.I.push_back(I[i]);
    pb.sigma.push_back(std::max(I_err.empty() ? 0.0 : I_err[i], 1e-2 * I[i]));
  }
  if (pb.k.size() < 5) throw std::runtime_error("fractal fit: fewer than 5 points in the k range");
  FractalFit best;
  best.chi2 = std::numeric_limits<double>::infinity();
  const double k_lo = pb.k.front();
  for (double dF : {1.3, 1.6, 1.9}) {
    for (double xi_k : {0.5, 2.0, 8.0}) {
      const double xi = xi_k / k_lo;
      // Choose l so that the model matches the first point, Cst = 0.
      FractalParameters p{dF, xi, 1.0, 0.0};
      const double at_first = fractal_blob_intensity(pb.k.front(), p, phi);
      // I - Cst scales as l^(2 - dF).
      p.ell = std::pow(pb.I.front() / at_first, 1.0 / (2.0 - dF));
      const Vector4 q{dF, std::log(p.xi), std::log(p.ell), 0.0};
      FractalFit fit = levenberg_marquardt(pb, q);
      if (std::isfinite(fit.chi2) && fit.chi2 < best.chi2) best = fit;
    }
  }
  best.k_min = k_min;
  best.k_max = k_max;
  best.minimised = best.converged;
  best.reduced_chi2 = best.chi2 / std::max(1, best.n_points - 4);
  // A correlation length beyond the largest length the fitted range probes (2 pi / k_lo), a
  // dimension outside (0, 2], or residuals far beyond the errors: the data are not described,
  // whatever the optimiser says.
  if (!best.minimised)
    best.reason = "the optimiser did not reach a minimum";
  else if (!(best.reduced_chi2 <= kMaxReducedChi2)) {
    std::ostringstream text;
    text.precision(4);
    text << "reduced chi2 = " << best.reduced_chi2 << " > " << kMaxReducedChi2;
    best.reason = text.str();
  } else if (!(best.value.dF > 0.0 && best.value.dF <= 2.0))
    best.reason = "dF outside (0, 2]";
  else if (!(best.value.xi < 2.0 * M_PI / k_lo))
    best.reason = "xi beyond 2 pi / k_min of the fitted points";
  best.converged = best.reason.empty();
  return best;
}

}    // namespace cohesive_disk
