#include "hypergeometric.h"

#include <cmath>
#include <stdexcept>

namespace cohesive_disk {

double reciprocal_gamma(double x)
{
  if (x <= 0.0 && x == std::floor(x)) return 0.0;
  // Gamma(x) = exp(lgamma(x)) * sign, computed without overflow for the moderate x used here.
  return 1.0 / std::tgamma(x);
}

double hyp2f1_series(double a, double b, double c, double z)
{
  if (std::fabs(z) >= 1.0) throw std::domain_error("hyp2f1_series needs |z| < 1");
  double term = 1.0, sum = 1.0;
  for (int n = 0; n < 2000; ++n) {
    term *= (a + n) * (b + n) / ((c + n) * (n + 1.0)) * z;
    sum += term;
    if (std::fabs(term) <= 1e-17 * std::fabs(sum)) return sum;
  }
  return sum;
}

double hyp2f1_negative_argument(double a, double b, double c, double x)
{
  if (x < 0.0) throw std::domain_error("hyp2f1_negative_argument needs x >= 0");
  if (x <= 3.0) {
    // Pfaff: 2F1(a,b;c;z) = (1-z)^-a 2F1(a, c-b; c; z/(z-1)), z = -x
    return std::pow(1.0 + x, -a) * hyp2f1_series(a, c - b, c, x / (1.0 + x));
  }
  if (std::fabs((a - b) - std::round(a - b)) < 1e-12)
    throw std::domain_error("hyp2f1_negative_argument: a - b is an integer");
  // 2F1(a,b;c;z) = G(c)G(b-a)/(G(b)G(c-a)) (-z)^-a 2F1(a, a-c+1; a-b+1; 1/z)
  //              + G(c)G(a-b)/(G(a)G(c-b)) (-z)^-b 2F1(b, b-c+1; b-a+1; 1/z)
  const double gc = std::tgamma(c);
  const double first = gc * std::tgamma(b - a) * reciprocal_gamma(b) * reciprocal_gamma(c - a) *
                       std::pow(x, -a) * hyp2f1_series(a, a - c + 1.0, a - b + 1.0, -1.0 / x);
  const double second = gc * std::tgamma(a - b) * reciprocal_gamma(a) * reciprocal_gamma(c - b) *
                        std::pow(x, -b) * hyp2f1_series(b, b - c + 1.0, b - a + 1.0, -1.0 / x);
  return first + second;
}

}    // namespace cohesive_disk
