// The rigidity matrix of two touching disks, written out by hand (eq. deprel1).
#include <gtest/gtest.h>

#include <map>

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
  // tangential row, t = (0, 1): u_jy - u_iy - R_i dtheta_i - R_j dtheta_j
  EXPECT_DOUBLE_EQ(entry(d, 1, 4), 1.0);
  EXPECT_DOUBLE_EQ(entry(d, 1, 1), -1.0);
  EXPECT_DOUBLE_EQ(entry(d, 1, 2), -0.5);
  EXPECT_DOUBLE_EQ(entry(d, 1, 5), -0.3);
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
