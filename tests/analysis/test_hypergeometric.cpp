// 2F1((1+dF)/2, dF/2; 1; -x) against scipy.special.hyp2f1 and closed forms.
#include <gtest/gtest.h>

#include <cmath>

#include "fractal_fit.h"
#include "hypergeometric.h"

using namespace cohesive_disk;

namespace {
double f(double dF, double x)
{
  return hyp2f1_negative_argument(0.5 * (1 + dF), 0.5 * dF, 1.0, x);
}
}    // namespace

TEST(Hypergeometric, MatchesScipyOnBothSidesOfTheSwitch)
{
  // scipy.special.hyp2f1((1+dF)/2, dF/2, 1, -x), scipy 1.10
  struct Ref {
    double dF, x, value;
  };
  const Ref refs[] = {{1.3, 0.5, 0.7397470457994186},     {1.3, 2.9, 0.3684327184696232},
                      {1.3, 3.1, 0.3554175767418346},     {1.3, 10.0, 0.1765488588889335},
                      {1.3, 1e3, 0.0084865500776886},     {1.3, 1e6, 9.397044234552631e-05},
                      {1.55, 0.5, 0.6716325372126756},    {1.55, 2.9, 0.2689192519223803},
                      {1.55, 3.1, 0.25658224711738675},   {1.55, 10.0, 0.10361144508945196},
                      {1.55, 1e3, 0.0023891604127123725}, {1.55, 1e6, 1.0873507821837003e-05},
                      {1.9, 0.5, 0.5728379454789385},     {1.9, 2.9, 0.15626246057804286},
                      {1.9, 3.1, 0.14608910954277562},    {1.9, 10.0, 0.03939548283229326},
                      {1.9, 1e3, 0.00018761507837932232}, {1.9, 1e6, 2.0699659700684707e-07}};
  for (const Ref &r : refs)
    EXPECT_NEAR(f(r.dF, r.x) / r.value, 1.0, 1e-12) << r.dF << " " << r.x;
}

TEST(Hypergeometric, ClosedFormsAtDimensionOneAndTwo)
{
  // dF = 1: 2F1(1, 1/2; 1; -x) = (1+x)^-1/2 ; dF = 2: 2F1(3/2, 1; 1; -x) = (1+x)^-3/2
  for (double x : {0.0, 0.7, 3.0, 5.0, 1e2, 1e8}) {
    EXPECT_NEAR(f(1.0, x) * std::sqrt(1 + x), 1.0, 1e-12) << x;
    EXPECT_NEAR(f(2.0, x) * std::pow(1 + x, 1.5), 1.0, 1e-9) << x;
  }
}

TEST(FractalBlob, IsTheTransformOfAnExponentialForDimensionTwo)
{
  // C(r) - Phi^2 = Phi exp(-r/xi)  ->  I(k) = 2 pi Phi xi^2 (1 + xi^2 k^2)^-3/2
  const FractalParameters p{2.0, 7.0, 0.3, 0.0};
  for (double k : {0.01, 0.1, 1.0, 10.0})
    EXPECT_NEAR(fractal_blob_intensity(k, p, 0.25) /
                    (2 * M_PI * 0.25 * 49.0 * std::pow(1 + 49.0 * k * k, -1.5)),
                1.0, 1e-9);
}

TEST(FractalBlob, LargeXiKFollowsThePowerLaw)
{
  // I ~ k^-dF for k xi >> 1
  const FractalParameters p{1.55, 1000.0, 0.4, 0.0};
  const double slope =
      std::log(fractal_blob_intensity(20.0, p, 0.3) / fractal_blob_intensity(10.0, p, 0.3)) /
      std::log(2.0);
  EXPECT_NEAR(slope, -1.55, 1e-3);
}
