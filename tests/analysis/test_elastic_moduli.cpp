// Elastic moduli by static condensation against lattice results derived by hand.
//
// A lattice of equal disks of diameter d (the spacing) with a contact spring per neighbour pair:
// the energy per unit area of a homogeneous strain is w = (1/(2A)) sum_bonds d^2 [K_N (n.eps.n)^2
// + K_T (t.eps.n)^2], and the disks do not relax when every disk is a centre of inversion and
// the torques sum_bonds t.eps.n vanish (triangular and square lattices). Over the three bond
// directions of the triangular lattice (A = sqrt(3)/2 d^2 per disk, 3 bonds per disk) this is
// isotropic with lambda = sqrt(3)/4 (K_N - K_T), mu = sqrt(3)/4 (K_N + K_T): B = lambda + mu =
// sqrt(3)/2 K_N, G = sqrt(3)/4 (K_N + K_T). The square lattice with normal springs has
// C11 = C22 = K_N, C12 = C33 = 0. The honeycomb lattice with normal springs is floppy: the
// affine shear energy is relaxed entirely (G = 0, only through the mechanisms), and
// B = K_N / (2 sqrt(3)) (3/2 bonds per disk, area 3 sqrt(3)/4 d^2 per disk, w = 2 B e^2).
#include <gtest/gtest.h>

#include <cmath>

#include "elastic_moduli.h"
#include "rigidity_matrix.h"

using namespace cohesive_disk;

namespace {

const double kSqrt3 = std::sqrt(3.0);

// Disks of diameter d at the given positions in a periodic cell, a contact for every pair of
// centres closer than 1.01 d.
State lattice_state(const std::vector<Vec2> &x, double lx, double ly, double d = 1.0)
{
  State s;
  s.box = {0.0, lx, 0.0, ly, true, true};
  for (std::size_t k = 0; k < x.size(); ++k) {
    Disk disk;
    disk.id = static_cast<std::int64_t>(k + 1);
    disk.r = x[k];
    disk.radius = d / 2;
    s.disks.push_back(disk);
  }
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = i + 1; j < x.size(); ++j) {
      const Vec2 r = s.box.minimum_image(x[i], x[j]);
      if (std::hypot(r.x, r.y) < 1.01 * d) {
        Pair p;
        p.i = static_cast<int>(i), p.j = static_cast<int>(j), p.contact = true;
        s.pairs.push_back(p);
      }
    }
  return s;
}

State triangular_lattice(int nx, int ny)
{
  std::vector<Vec2> x;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      x.push_back({i + 0.5 * (j % 2) + 0.1, j * kSqrt3 / 2 + 0.1});
  return lattice_state(x, nx, ny * kSqrt3 / 2);
}

State square_lattice(int nx, int ny)
{
  std::vector<Vec2> x;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      x.push_back({i + 0.3, j + 0.3});
  return lattice_state(x, nx, ny);
}

State honeycomb_lattice(int nx, int ny)
{
  // rectangular cell sqrt(3) x 3 with 4 disks, bond length 1
  const Vec2 basis[4] = {{0.0, 0.0}, {kSqrt3 / 2, 0.5}, {kSqrt3 / 2, 1.5}, {0.0, 2.0}};
  std::vector<Vec2> x;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      for (const Vec2 &b : basis)
        x.push_back({b.x + i * kSqrt3 + 0.2, b.y + 3.0 * j + 0.2});
  return lattice_state(x, nx * kSqrt3, 3.0 * ny);
}

ElasticOptions options(RigidityModel model, double kn, double kt)
{
  ElasticOptions opt;
  opt.rigidity.model = model;
  opt.rigidity.stiffness.kn = kn;
  opt.rigidity.stiffness.kt = kt;
  opt.rigidity.stiffness.kr = 1e-4 * kn;
  return opt;
}

}    // namespace

TEST(ElasticModuli, TriangularLatticeWithNormalSpringsHasBulkSqrt3Over2AndShearSqrt3Over4Kn)
{
  const double kn = 1e4;
  const ElasticModuli m = compute_elastic_moduli(triangular_lattice(6, 6),
                                                 options(RigidityModel::frictionless, kn, kn));
  ASSERT_TRUE(m.solved) << m.failure;
  EXPECT_NEAR(m.bulk / kn, kSqrt3 / 2, 1e-9);
  EXPECT_NEAR(m.shear / kn, kSqrt3 / 4, 1e-9);
  EXPECT_NEAR(m.pure_shear / kn, kSqrt3 / 4, 1e-9);
  EXPECT_NEAR(m.C[0][0] / kn, 3 * kSqrt3 / 4, 1e-9);
  EXPECT_NEAR(m.C[1][1] / kn, 3 * kSqrt3 / 4, 1e-9);
  EXPECT_NEAR(m.C[0][1] / kn, kSqrt3 / 4, 1e-9);
  EXPECT_NEAR(m.C[2][2] / kn, kSqrt3 / 4, 1e-9);
  EXPECT_NEAR(m.C[0][2] / kn, 0.0, 1e-9);
  EXPECT_NEAR(m.bulk_affine, m.bulk, 1e-9 * kn);    // no non-affine relaxation
  EXPECT_EQ(m.zero_pivots, 2);                      // the two global translations
  EXPECT_EQ(m.mechanisms, 0);
  EXPECT_EQ(m.negative_pivots, 0);
  EXPECT_LT(m.asymmetry, 1e-12);
}

class TriangularLatticeWithTangentialSprings : public ::testing::TestWithParam<RigidityModel> {};

TEST_P(TriangularLatticeWithTangentialSprings, ShearModulusIsSqrt3Over4TimesKnPlusKt)
{
  const double kn = 1e5;
  for (double ratio : {0.25, 1.0, 2.0}) {
    const ElasticModuli m =
        compute_elastic_moduli(triangular_lattice(4, 6), options(GetParam(), kn, ratio * kn));
    ASSERT_TRUE(m.solved) << m.failure;
    EXPECT_NEAR(m.bulk / kn, kSqrt3 / 2, 1e-9) << "K_T/K_N " << ratio;
    EXPECT_NEAR(m.shear / kn, kSqrt3 / 4 * (1 + ratio), 1e-9);
    EXPECT_NEAR(m.C[2][2] / kn, kSqrt3 / 4 * (1 + ratio), 1e-9);
    EXPECT_NEAR(m.C[0][1] / kn, kSqrt3 / 4 * (1 - ratio), 1e-9);
    EXPECT_EQ(m.mechanisms, 0);
  }
}

INSTANTIATE_TEST_SUITE_P(FrictionAndRolling, TriangularLatticeWithTangentialSprings,
                         ::testing::Values(RigidityModel::friction, RigidityModel::rolling));

TEST(ElasticModuli, SquareLatticeWithoutTangentialSpringsHasNoShearModulus)
{
  const double kn = 1e4;
  const int nx = 5, ny = 4;
  const ElasticModuli m =
      compute_elastic_moduli(square_lattice(nx, ny), options(RigidityModel::frictionless, kn, kn));
  ASSERT_TRUE(m.solved) << m.failure;
  EXPECT_NEAR(m.C[0][0] / kn, 1.0, 1e-9);
  EXPECT_NEAR(m.C[1][1] / kn, 1.0, 1e-9);
  EXPECT_NEAR(m.C[0][1] / kn, 0.0, 1e-9);
  EXPECT_NEAR(m.C[2][2] / kn, 0.0, 1e-9);
  EXPECT_NEAR(m.bulk / kn, 0.5, 1e-9);
  // every row slides along x and every column along y: nx + ny zero modes
  EXPECT_EQ(m.zero_pivots, nx + ny);
  EXPECT_EQ(m.mechanisms, nx + ny - 2);
}

TEST(ElasticModuli, SquareLatticeWithTangentialSpringsHasShearModulusKtOver2)
{
  // simple shear gamma: t.eps.n = +-gamma/2 on the x and y bonds, no rotation (the two signs
  // balance the torque): w = K_T gamma^2 / 4 per d^2
  const double kn = 1e4, kt = 3e3;
  const ElasticModuli m =
      compute_elastic_moduli(square_lattice(4, 4), options(RigidityModel::friction, kn, kt));
  ASSERT_TRUE(m.solved) << m.failure;
  EXPECT_NEAR(m.C[2][2] / kn, 0.5 * kt / kn, 1e-9);
  EXPECT_NEAR(m.C[0][0] / kn, 1.0, 1e-9);
}

TEST(ElasticModuli, HoneycombWithNormalSpringsRelaxesAllShearThroughItsMechanisms)
{
  const double kn = 1e4;
  const ElasticModuli m =
      compute_elastic_moduli(honeycomb_lattice(3, 2), options(RigidityModel::frictionless, kn, kn));
  ASSERT_TRUE(m.solved) << m.failure;
  EXPECT_NEAR(m.bulk / kn, 1.0 / (2 * kSqrt3), 1e-9);
  EXPECT_NEAR(m.C[2][2] / kn, 0.0, 1e-9);
  EXPECT_NEAR(m.pure_shear / kn, 0.0, 1e-9);
  EXPECT_GT(m.shear_affine / kn, 0.1);    // the affine estimate is far off
  EXPECT_GT(m.mechanisms, 0);
  // the count of pinned unknowns is the dimension of ker G (fixed cell)
  RigidityOptions ropt = options(RigidityModel::frictionless, kn, kn).rigidity;
  ropt.fixed_cell = true;
  EXPECT_EQ(m.zero_pivots, compute_rigidity(honeycomb_lattice(3, 2), ropt).k);
  EXPECT_LT(m.residual, 1e-10);
}

TEST(ElasticModuli, RattlersAreRemovedAndCounted)
{
  State s = triangular_lattice(4, 4);
  std::vector<Pair> kept;
  for (const Pair &p : s.pairs)
    if (p.i != 5 && p.j != 5) kept.push_back(p);
  s.pairs = kept;
  const ElasticModuli m = compute_elastic_moduli(s, options(RigidityModel::friction, 1e4, 1e4));
  ASSERT_TRUE(m.solved) << m.failure;
  EXPECT_EQ(m.rattlers, 1);
  EXPECT_EQ(m.dofs, 3 * 15);
  EXPECT_GT(m.bulk, 0.0);
  EXPECT_LT(m.bulk, m.bulk_affine);    // the vacancy relaxes
}

TEST(ElasticModuli, IllConditionedSolveGivesNoModuli)
{
  ElasticOptions opt = options(RigidityModel::friction, 1e4, 1e4);
  opt.min_rcond = 2.0;    // no factor passes
  const ElasticModuli m = compute_elastic_moduli(triangular_lattice(4, 4), opt);
  EXPECT_FALSE(m.solved);
  EXPECT_NE(m.failure.find("rcond"), std::string::npos);
}

TEST(ElasticModuli, PrestressTermSoftensACompressedLattice)
{
  // Every bond carries N > 0: the prestress rows act like tangential springs of stiffness -N/d
  // without lever arms, so by the lattice sums above G = sqrt(3)/4 (K_N - N/d), B unchanged.
  State s = triangular_lattice(4, 6);
  const double n = 50.0;
  for (Pair &p : s.pairs)
    p.N = n;
  ElasticOptions opt = options(RigidityModel::frictionless, 1e4, 1e4);
  opt.prestress = true;
  const ElasticModuli m = compute_elastic_moduli(s, opt);
  ASSERT_TRUE(m.solved) << m.failure;
  EXPECT_NEAR(m.bulk, kSqrt3 / 2 * 1e4, 1e-6);
  EXPECT_NEAR(m.shear, kSqrt3 / 4 * (1e4 - n), 1e-6);
}

TEST(ElasticModuli, DanglingDisksAreMechanismsAndLeaveTheModuliUnchanged)
{
  // 20 disks hung from the lattice by one contact each, along (0.6, 0.8): a disk with a single
  // pair gives a zero pivot, here exactly zero (0.64 K - 0.48^2 K / 0.36), which must not stop
  // the factorisation; each adds one mechanism (sliding across its pair without friction,
  // rolling round it with friction) and no stiffness
  for (RigidityModel model : {RigidityModel::frictionless, RigidityModel::friction}) {
    State s = triangular_lattice(6, 6);
    const long lattice = static_cast<long>(s.disks.size());
    for (int k = 0; k < 20; ++k) {
      Disk d = s.disks[k];
      d.id = lattice + k + 1;
      d.r = {d.r.x + 0.3, d.r.y + 0.4};
      s.disks.push_back(d);
      Pair p;
      p.i = k, p.j = static_cast<int>(lattice + k), p.contact = true;
      s.pairs.push_back(p);
    }
    const ElasticModuli m = compute_elastic_moduli(s, options(model, 1e4, 1e4));
    ASSERT_TRUE(m.solved) << m.failure;
    EXPECT_EQ(m.mechanisms, 20);
    const double g = model == RigidityModel::friction ? kSqrt3 / 2 : kSqrt3 / 4;
    EXPECT_NEAR(m.bulk / 1e4, kSqrt3 / 2, 1e-9);
    EXPECT_NEAR(m.shear / 1e4, g, 1e-9);
  }
}

TEST(ElasticModuli, NearlyStraightBridgeIsRelaxedNotPinned)
{
  // A disk bridging two lattice disks A and B two spacings apart, its two bonds at angle
  // 3e-6 off the line A-B: its displacement across the line is soft (stiffness ~ 2 K_N 1e-11,
  // a pivot below the first tolerance) but not a mechanism. The bridge is locally isostatic, so
  // it relaxes any stretching of A-B at no energy: the moduli stay those of the lattice. Pinning
  // its soft unknown would add K_N-sized energy; the residual shows it and the retry with a
  // smaller tolerance solves it.
  State s = triangular_lattice(6, 6);
  const Vec2 n{0.5, kSqrt3 / 2}, t{-kSqrt3 / 2, 0.5};
  const int a = 7;
  int b = -1;
  for (std::size_t k = 0; k < s.disks.size(); ++k) {
    const Vec2 r = s.box.minimum_image(s.disks[a].r, s.disks[k].r);
    if (std::hypot(r.x - 2 * n.x, r.y - 2 * n.y) < 1e-9) b = static_cast<int>(k);
  }
  ASSERT_GE(b, 0);
  const double angle = 3e-6;
  Disk bridge = s.disks[a];
  bridge.id = static_cast<std::int64_t>(s.disks.size() + 1);
  bridge.r = {s.disks[a].r.x + n.x + angle * t.x, s.disks[a].r.y + n.y + angle * t.y};
  s.disks.push_back(bridge);
  const int c = static_cast<int>(s.disks.size() - 1);
  for (int end : {a, b}) {
    Pair p;
    p.i = end, p.j = c, p.contact = true;
    s.pairs.push_back(p);
  }
  const ElasticModuli m =
      compute_elastic_moduli(s, options(RigidityModel::frictionless, 1e4, 1e4));
  ASSERT_TRUE(m.solved) << m.failure;
  EXPECT_LT(m.pivot_tolerance, 1e-10);    // the first attempt was refused
  EXPECT_EQ(m.mechanisms, 0);
  // (the soft unknown moves by ~ strain / angle: round-off costs digits, 4e-8 measured;
  // pinned, it would add ~ 1e-2)
  EXPECT_NEAR(m.bulk / 1e4, kSqrt3 / 2, 1e-6);
  EXPECT_NEAR(m.shear / 1e4, kSqrt3 / 4, 1e-6);
}
