// Binning of the scattering function and Parseval's identity on a small grid.
#include <gtest/gtest.h>

#include <cmath>

#include "scattering_function.h"

using namespace cohesive_disk;

TEST(ScatteringFunction, ParsevalOnAnOddAndAnEvenGrid)
{
  for (long nx : {31L, 32L}) {
    SolidIndicator g;
    g.nx = nx;
    g.ny = 20;
    g.dx = 0.3;
    g.dy = 0.25;
    g.solid.assign(nx * 20, 0);
    for (long q = 0; q < nx * 20; q += 7)
      g.solid[q] = 1;
    const double k_max = 1.001 * std::hypot(M_PI / g.dx, M_PI / g.dy);
    const BinnedIntensity b = scattering_function(g, k_bin_edges(0.1, k_max, 30, true));
    double binned = b.I_zero;
    for (std::size_t i = 0; i < b.I_sum.size(); ++i)
      binned += b.I_sum[i];
    EXPECT_NEAR(b.sum_I_over_A / g.solid_fraction(), 1.0, 1e-12);
    EXPECT_NEAR(binned / g.area() / g.solid_fraction(), 1.0, 1e-12);
    double modes = 1;
    for (double n : b.n_modes)
      modes += n;
    EXPECT_EQ(modes, nx * 20.0);
  }
}

TEST(ScatteringFunction, LogarithmicEdges)
{
  const std::vector<double> e = k_bin_edges(0.1, 10.0, 2, true);
  EXPECT_NEAR(e[1], 1.0, 1e-12);
  EXPECT_THROW(k_bin_edges(0.0, 1.0, 3, true), std::invalid_argument);
}
