// The rigidity matrix of two touching disks, written out by hand (eq. (deprel1)).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>
#include <string>

#include "rigidity_matrix.h"

using namespace cohesive_disk;

namespace {
State dimer()
{
  State s;
  s.box = {0, 10, 0, 10, true, true};
  Disk a, b;
  a.id = 1, a.r = {9.6, 5.0}, a.radius = 0.5;
  b.id = 2, b.r = {0.4, 5.0}, b.radius = 0.3;    // across the x boundary: r_ij = (0.8, 0)
  s.disks = {a, b};
  Pair p;
  p.i = 0, p.j = 1, p.contact = true;
  s.pairs = {p};
  return s;
}
double entry(const std::map<std::pair<long, long>, double> &d, long row, long col)
{
  const auto it = d.find({row, col});
  return it == d.end() ? 0.0 : it->second;
}
std::map<std::pair<long, long>, double> dense(const SparseMatrix &m)
{
  std::map<std::pair<long, long>, double> d;
  for (const Triplet &t : m.entries)
    d[{t.row, t.col}] += t.value;
  return d;
}
}    // namespace

TEST(RigidityMatrix, DimerRowsAreNormalAndTangentialRelativeDisplacements)
{
  RigidityOptions opt;
  opt.model = RigidityModel::rolling;
  opt.length_unit = 1.0;
  const RigidityMatrix g(dimer(), opt);
  ASSERT_EQ(g.matrix().rows, 3);
  ASSERT_EQ(g.matrix().cols, 8);    // 2 x 3 + 2 strains
  const auto d = dense(g.matrix());
  // normal row, n = (1, 0): u_jx - u_ix - eps_x r_x
  EXPECT_DOUBLE_EQ(entry(d, 0, 3), 1.0);
  EXPECT_DOUBLE_EQ(entry(d, 0, 0), -1.0);
  EXPECT_NEAR(entry(d, 0, 6), -0.8, 1e-12);
  // tangential row, t = (0, 1): u_jy - u_iy - l_i dtheta_i - l_j dtheta_j, the disks touching
  // (h = 0 up to the round-off of the periodic wrap): lever arms R_i, R_j
  EXPECT_DOUBLE_EQ(entry(d, 1, 4), 1.0);
  EXPECT_DOUBLE_EQ(entry(d, 1, 1), -1.0);
  EXPECT_NEAR(entry(d, 1, 2), -0.5, 1e-12);
  EXPECT_NEAR(entry(d, 1, 5), -0.3, 1e-12);
  // rolling row: dtheta_j - dtheta_i
  EXPECT_DOUBLE_EQ(entry(d, 2, 5), 1.0);
  EXPECT_DOUBLE_EQ(entry(d, 2, 2), -1.0);
  EXPECT_EQ(g.row_stiffness(), (std::vector<double>{1e5, 1e5, 10.0}));
}

TEST(RigidityMatrix, DistantPairIsNormalOnlyWithNegativeStiffness)
{
  State s = dimer();
  s.pairs[0].contact = false;
  RigidityOptions opt;
  opt.fixed_cell = true;
  const RigidityResult r = compute_rigidity(s, opt);
  EXPECT_EQ(r.M, 1);
  EXPECT_EQ(r.N_f, 6);
  EXPECT_EQ(r.rank, 1);
  EXPECT_EQ(r.k, 5);
  EXPECT_FALSE(r.positive_definite);
  const RigidityMatrix g(s, opt);
  EXPECT_DOUBLE_EQ(g.row_stiffness()[0], -1.0 / 1e-3);
}

namespace {
// Centroid of the intersection of two disks by the midpoint rule across the line of centres:
// the strip at x (from the centre of i) has width 2 sqrt(min(R_i^2 - x^2, R_j^2 - (d - x)^2)).
double lens_centroid_by_quadrature(double d, double ri, double rj)
{
  const double lo = std::max(-ri, d - rj), hi = std::min(ri, d + rj);
  const int n = 2000000;
  double area = 0.0, moment = 0.0;
  for (int k = 0; k < n; ++k) {
    const double x = lo + (k + 0.5) * (hi - lo) / n;
    const double w =
        2.0 * std::sqrt(std::max(0.0, std::min(ri * ri - x * x, rj * rj - (d - x) * (d - x))));
    area += w;
    moment += w * x;
  }
  return moment / area;
}

// Disks of unequal radii with small, large and no overlaps, and distant pairs, around (50, 50).
State mixed_cluster()
{
  State s;
  s.box = {0, 100, 0, 100, true, true};
  const auto disk = [&](double x, double y, double radius) {
    Disk d;
    d.id = static_cast<std::int64_t>(s.disks.size() + 1);
    d.r = {x, y};
    d.radius = radius;
    s.disks.push_back(d);
  };
  const auto pair = [&](int i, int j, bool contact) {
    Pair p;
    p.i = i, p.j = j, p.contact = contact;
    s.pairs.push_back(p);
  };
  const auto at = [&](int from, double distance, double degrees) {
    const double t = degrees * M_PI / 180.0;
    return Vec2{s.disks[from].r.x + distance * std::cos(t),
                s.disks[from].r.y + distance * std::sin(t)};
  };
  disk(50.0, 50.0, 0.5);
  Vec2 r = at(0, 0.79, 10.0);    // overlap 1e-2
  disk(r.x, r.y, 0.3);
  r = at(0, 0.95 - 1e-5, 100.0);    // overlap 1e-5
  disk(r.x, r.y, 0.45);
  r = at(1, 0.55 + 5e-4, -40.0);    // distant, gap 5e-4
  disk(r.x, r.y, 0.25);
  r = at(2, 0.65, 170.0);    // overlap 0.2
  disk(r.x, r.y, 0.4);
  r = at(4, 0.8 + 1e-7, 250.0);    // flagged a contact, gap 1e-7
  disk(r.x, r.y, 0.4);
  pair(0, 1, true);
  pair(2, 0, true);
  pair(1, 3, false);
  pair(2, 4, true);
  pair(4, 5, true);
  pair(5, 0, false);
  return s;
}

// max |G U|
double residual(const SparseMatrix &g, const std::vector<double> &u)
{
  std::vector<double> gu(g.rows, 0.0);
  for (const Triplet &t : g.entries)
    gu[t.row] += t.value * u[t.col];
  double worst = 0.0;
  for (double v : gu)
    worst = std::max(worst, std::fabs(v));
  return worst;
}
}    // namespace

TEST(RigidityMatrix, ContactPointIsTheCentroidOfTheIntersection)
{
  // (d, R_i, R_j): equal disks, unequal ones, a deep overlap with the chord behind j's centre
  for (const auto &[d, ri, rj] : std::vector<std::array<double, 3>>{
           {0.99, 0.5, 0.5}, {0.79, 0.5, 0.3}, {0.65, 0.45, 0.4}, {0.3, 0.5, 0.3}, {0.6, 0.5, 0.2}})
    EXPECT_NEAR(contact_point_distance(d, ri, rj), lens_centroid_by_quadrature(d, ri, rj), 1e-8)
        << d << " " << ri << " " << rj;
  EXPECT_DOUBLE_EQ(contact_point_distance(0.99999, 0.5, 0.5), 0.99999 / 2);
  // a tiny overlap: inside the lens [d - R_j, R_i]
  const double h = -1e-9, l = contact_point_distance(0.8 + h, 0.5, 0.3);
  EXPECT_GE(l, 0.5 + h);
  EXPECT_LE(l, 0.5);
  // apart: the middle of the gap; one disk inside the other: the centre of the smaller one
  EXPECT_DOUBLE_EQ(contact_point_distance(0.85, 0.5, 0.3), 0.525);
  EXPECT_DOUBLE_EQ(contact_point_distance(0.1, 0.5, 0.3), 0.1);
  EXPECT_DOUBLE_EQ(contact_point_distance(0.1, 0.3, 0.5), 0.0);
}

TEST(RigidityMatrix, RigidTranslationsAndRotationsAreNullVectorsInEveryModel)
{
  const State s = mixed_cluster();
  const double omega = 1e-3, ox = 50.3, oy = 49.6;    // rotation about an arbitrary point
  for (RigidityModel model :
       {RigidityModel::friction, RigidityModel::rolling, RigidityModel::frictionless}) {
    for (bool fixed_cell : {true, false}) {
      RigidityOptions opt;
      opt.model = model;
      opt.fixed_cell = fixed_cell;
      opt.length_unit = 1.0;
      const RigidityMatrix g(s, opt);
      const long per = g.dofs_per_disk();
      std::vector<double> tx(g.matrix().cols, 0.0), ty = tx, rot = tx;
      for (std::size_t d = 0; d < s.disks.size(); ++d) {
        tx[per * d] = 1.0;
        ty[per * d + 1] = 1.0;
        rot[per * d] = -omega * (s.disks[d].r.y - oy);
        rot[per * d + 1] = omega * (s.disks[d].r.x - ox);
        if (per == 3) rot[per * d + 2] = omega * opt.length_unit;    // column a dtheta
      }
      const std::string label = to_string(model) + (fixed_cell ? " fixed" : " free");
      EXPECT_LT(residual(g.matrix(), tx), 1e-14) << label;
      EXPECT_LT(residual(g.matrix(), ty), 1e-14) << label;
      // with the radii as lever arms, G U = omega h on the tangential rows (>= 1e-8 here)
      EXPECT_LT(residual(g.matrix(), rot), 1e-14) << label;
    }
  }
}
