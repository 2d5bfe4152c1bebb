// Vibrational modes of small clusters against hand results.
//
// Dimer of touching disks (masses m1, m2, radii R1, R2, reduced inverse mass 1/m1 + 1/m2):
// the normal spring gives omega^2 = K_N (1/m1 + 1/m2); the tangential spring acts on
// t.(u_2 - u_1) - R1 dtheta_1 - R2 dtheta_2, whose inverse-mass weight is 1/m1 + 1/m2 +
// R1^2/I1 + R2^2/I2 with I = m R^2 / 2 (a disk), so omega^2 = 3 K_T (1/m1 + 1/m2). Every other
// mode is a zero mode. Equilateral triangle of equal masses with normal springs:
// omega^2 = (K_N/m) {0, 0, 0, 3/2, 3/2, 3}.
#include <gtest/gtest.h>

#include <cmath>

#include "rigidity_matrix.h"
#include "vibrational_modes.h"

using namespace cohesive_disk;

namespace {

State cluster(const std::vector<Vec2> &x, const std::vector<double> &radius,
              const std::vector<double> &mass, const std::vector<std::pair<int, int>> &pairs)
{
  State s;
  s.box = {0.0, 100.0, 0.0, 100.0, true, true};
  s.has_mass = true;
  for (std::size_t k = 0; k < x.size(); ++k) {
    Disk d;
    d.id = static_cast<std::int64_t>(k + 1);
    d.r = x[k];
    d.radius = radius[k];
    d.mass = mass[k];
    s.disks.push_back(d);
  }
  for (const auto &[i, j] : pairs) {
    Pair p;
    p.i = i, p.j = j, p.contact = true;
    s.pairs.push_back(p);
  }
  return s;
}

State dimer()
{
  // radii 0.5 and 0.3, touching (no overlap, so the lever arms are the radii)
  return cluster({{50.0, 50.0}, {50.48, 50.64}}, {0.5, 0.3}, {1.0, 0.36}, {{0, 1}});
}

ModeOptions options(RigidityModel model, double kn, double kt)
{
  ModeOptions opt;
  opt.rigidity.model = model;
  opt.rigidity.stiffness.kn = kn;
  opt.rigidity.stiffness.kt = kt;
  return opt;
}

}    // namespace

TEST(VibrationalModes, DimerNormalModeIsKnTimesInverseReducedMass)
{
  const ModeSpectrum s =
      compute_vibrational_modes(dimer(), options(RigidityModel::frictionless, 1e4, 1e4));
  ASSERT_EQ(s.omega2.size(), 4u);
  EXPECT_EQ(s.zero_modes, 3);
  EXPECT_EQ(s.zero_modes_inertia, 3);
  EXPECT_NEAR(s.omega2[3], 1e4 * (1.0 + 1.0 / 0.36), 1e-8 * 1e4);
  EXPECT_TRUE(s.complete);
}

TEST(VibrationalModes, DimerTangentialModeIsThreeKtTimesInverseReducedMass)
{
  const double kn = 1e4, kt = 2.5e3;
  const ModeSpectrum s =
      compute_vibrational_modes(dimer(), options(RigidityModel::friction, kn, kt));
  ASSERT_EQ(s.omega2.size(), 6u);
  EXPECT_EQ(s.zero_modes, 4);
  EXPECT_EQ(s.zero_modes_inertia, 4);
  const double inverse_mass = 1.0 + 1.0 / 0.36;
  EXPECT_NEAR(s.omega2[4], 3 * kt * inverse_mass, 1e-8 * kn);
  EXPECT_NEAR(s.omega2[5], kn * inverse_mass, 1e-8 * kn);
  // the normal mode moves the two disks only: participation 2 (w1 + w2)^2 / ... for N = 2
  const double w1 = 1.0 / 1.0, w2 = 1.0 / 0.36;    // |psi_i|^2 proportional to 1/m_i
  const double p = (w1 + w2) * (w1 + w2) / (2 * (w1 * w1 + w2 * w2));
  EXPECT_NEAR(s.participation[5], p, 1e-9);
}

TEST(VibrationalModes, EquilateralTriangleWithNormalSprings)
{
  const double h = std::sqrt(3.0) / 2;
  const State t = cluster({{50, 50}, {51, 50}, {50.5, 50 + h}}, {0.5, 0.5, 0.5}, {2.0, 2.0, 2.0},
                          {{0, 1}, {1, 2}, {0, 2}});
  const double kn = 1e4, m = 2.0;
  const ModeSpectrum s = compute_vibrational_modes(t, options(RigidityModel::frictionless, kn, kn));
  ASSERT_EQ(s.omega2.size(), 6u);
  EXPECT_EQ(s.zero_modes, 3);
  EXPECT_NEAR(s.omega2[3], 1.5 * kn / m, 1e-8 * kn);
  EXPECT_NEAR(s.omega2[4], 1.5 * kn / m, 1e-8 * kn);
  EXPECT_NEAR(s.omega2[5], 3.0 * kn / m, 1e-8 * kn);
  EXPECT_NEAR(s.participation[5], 1.0, 1e-9);    // the breathing mode: all disks equally
}

TEST(VibrationalModes, ShiftInvertFindsTheLowestModesOfTheDenseSpectrum)
{
  // a 12 x 12 triangular lattice with one bond in three removed at random: floppy parts,
  // soft modes; the shift-invert path must give the lowest part of the dense spectrum
  State s;
  const int n = 12;
  s.box = {0.0, double(n), 0.0, n * std::sqrt(3.0) / 2, true, true};
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      Disk d;
      d.id = j * n + i + 1;
      d.r = {i + 0.5 * (j % 2), j * std::sqrt(3.0) / 2};
      d.radius = 0.5;
      s.disks.push_back(d);
    }
  unsigned seed = 12345;
  for (std::size_t i = 0; i < s.disks.size(); ++i)
    for (std::size_t j = i + 1; j < s.disks.size(); ++j) {
      const Vec2 r = s.box.minimum_image(s.disks[i].r, s.disks[j].r);
      seed = seed * 1103515245u + 12345u;
      if (std::hypot(r.x, r.y) < 1.01 && (seed >> 16) % 3 != 0) {
        Pair p;
        p.i = int(i), p.j = int(j);
        s.pairs.push_back(p);
      }
    }
  ModeOptions opt = options(RigidityModel::friction, 1e4, 1e4);
  const ModeSpectrum dense = compute_vibrational_modes(s, opt);
  ASSERT_EQ(dense.method, "dense");
  opt.dense_limit = 0;
  opt.modes = 12;
  const ModeSpectrum lanczos = compute_vibrational_modes(s, opt);
  ASSERT_EQ(lanczos.method, "shift-invert");
  EXPECT_EQ(lanczos.zero_modes, dense.zero_modes);
  EXPECT_EQ(lanczos.zero_modes_inertia, dense.zero_modes);
  ASSERT_EQ(long(lanczos.omega2.size()), dense.zero_modes + dense.negative_modes + 12);
  for (std::size_t m = 0; m < lanczos.omega2.size(); ++m)
    EXPECT_NEAR(lanczos.omega2[m], dense.omega2[m], 1e-7 * dense.scale) << "mode " << m;
  RigidityOptions ropt = opt.rigidity;
  ropt.fixed_cell = true;
  EXPECT_EQ(dense.zero_modes, compute_rigidity(s, ropt).k);
}

TEST(VibrationalModes, DensityOfStatesOfACompleteSpectrumCountsTheNonZeroModes)
{
  const ModeSpectrum s =
      compute_vibrational_modes(dimer(), options(RigidityModel::friction, 1e4, 1e4));
  const DensityOfStates dos = density_of_states(s, 10);
  double integral = 0.0;
  for (std::size_t b = 0; b < dos.density.size(); ++b)
    integral += dos.density[b] * (dos.omega_hi[b] - dos.omega_lo[b]);
  EXPECT_NEAR(integral, 2.0 / 6.0, 1e-12);
  EXPECT_EQ(dos.modes, 2);
}

TEST(VibrationalModes, ZeroModesAreCountedWithATightTolerance)
{
  // with s = 1e-13 max K_ii/m_i the pivots of K +- s M are small but not zero: they must not be
  // taken for singular shifts
  ModeOptions opt = options(RigidityModel::frictionless, 1e4, 1e4);
  opt.zero_tolerance = 1e-13;
  const ModeSpectrum s = compute_vibrational_modes(dimer(), opt);
  EXPECT_EQ(s.zero_modes_inertia, 3);
  EXPECT_EQ(s.zero_modes, 3);
}
