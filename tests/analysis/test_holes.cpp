// Holes of known shapes on a grid: rectangles (R_H^2 = 2 ((w^2 - 1) + (h^2 - 1)) / 12 in node
// units), across the periodic boundary, and a stripe that wraps the cell.
#include <gtest/gtest.h>

#include <cmath>

#include "holes.h"

using namespace cohesive_disk;

namespace {
SolidIndicator solid_grid(long nx, long ny, double spacing = 0.5)
{
  SolidIndicator g;
  g.nx = nx;
  g.ny = ny;
  g.dx = g.dy = spacing;
  g.solid.assign(nx * ny, 1);
  return g;
}
void carve(SolidIndicator &g, long x0, long y0, long w, long h)
{
  for (long y = y0; y < y0 + h; ++y)
    for (long x = x0; x < x0 + w; ++x)
      g.solid[((y + g.ny) % g.ny) * g.nx + (x + g.nx) % g.nx] = 0;
}
double rectangle_radius(long w, long h, double spacing)
{
  return spacing * std::sqrt(2.0 * ((w * w - 1.0) + (h * h - 1.0)) / 12.0);
}
}    // namespace

TEST(Holes, RectangleHasTheRadiusOfGyrationOfARectangle)
{
  SolidIndicator g = solid_grid(64, 48);
  carve(g, 10, 5, 12, 7);
  const HoleStatistics h = find_holes(g);
  ASSERT_EQ(h.count, 1);
  EXPECT_FALSE(h.percolating);
  EXPECT_EQ(h.holes[0].nodes, 84);
  EXPECT_NEAR(h.holes[0].radius, rectangle_radius(12, 7, 0.5), 1e-12);
}

TEST(Holes, HoleAcrossTheCornerOfThePeriodicCellIsOneHole)
{
  SolidIndicator g = solid_grid(40, 30);
  carve(g, -5, -3, 11, 8);    // wraps through both boundaries
  const HoleStatistics h = find_holes(g);
  ASSERT_EQ(h.count, 1);
  EXPECT_FALSE(h.holes[0].wraps);
  EXPECT_NEAR(h.holes[0].radius, rectangle_radius(11, 8, 0.5), 1e-12);
}

TEST(Holes, MassWeightedMeanOfTwoHoles)
{
  SolidIndicator g = solid_grid(80, 80, 1.0);
  carve(g, 5, 5, 10, 10);
  carve(g, 40, 40, 2, 3);
  const HoleStatistics h = find_holes(g);
  ASSERT_EQ(h.count, 2);
  const double r1 = rectangle_radius(10, 10, 1.0), r2 = rectangle_radius(2, 3, 1.0);
  EXPECT_NEAR(h.Rw, (100 * r1 + 6 * r2) / 106.0, 1e-12);    // eq. (RHave)
  EXPECT_NEAR(h.R_mean, 0.5 * (r1 + r2), 1e-12);
  EXPECT_EQ(find_holes(g, 7).count, 1);    // min_nodes
}

TEST(Holes, StripeThroughThePeriodicCellPercolates)
{
  SolidIndicator g = solid_grid(30, 20);
  carve(g, 0, 4, 30, 2);    // horizontal stripe: wraps in x
  carve(g, 10, 12, 3, 3);
  const HoleStatistics h = find_holes(g);
  EXPECT_EQ(h.count, 2);
  EXPECT_EQ(h.wrapping, 1);
  EXPECT_TRUE(h.percolating);
  EXPECT_NEAR(h.Rw, rectangle_radius(3, 3, 0.5), 1e-12);    // the wrapping hole is left out
  EXPECT_NEAR(h.wrapping_fraction, 60.0 / 69.0, 1e-12);
}

TEST(Holes, DiagonalNeighboursAreNotConnected)
{
  SolidIndicator g = solid_grid(10, 10);
  carve(g, 2, 2, 1, 1);
  carve(g, 3, 3, 1, 1);
  EXPECT_EQ(find_holes(g).count, 2);
}

TEST(Holes, DiagonalNeighboursAreConnectedWithEightNeighbours)
{
  SolidIndicator g = solid_grid(10, 10);
  carve(g, 2, 2, 1, 1);
  carve(g, 3, 3, 1, 1);
  const HoleStatistics h = find_holes(g, 1, 8);
  ASSERT_EQ(h.count, 1);
  EXPECT_EQ(h.holes[0].nodes, 2);
  // two nodes at distance sqrt(2) dx: R_H^2 = 2 * (2 * (dx/2)^2) = dx^2
  EXPECT_NEAR(h.holes[0].radius, 0.5, 1e-12);
  EXPECT_THROW(find_holes(g, 1, 6), std::invalid_argument);
}

TEST(Holes, DiagonalNeighboursThroughThePeriodicBoundary)
{
  SolidIndicator g = solid_grid(10, 10);
  carve(g, 9, 4, 1, 1);    // last column, row 4
  carve(g, 0, 5, 1, 1);    // first column, row 5: its diagonal neighbour through x
  carve(g, 0, 0, 1, 1);    // first column, row 0 and last column, row 9: through the corner
  carve(g, 9, 9, 1, 1);
  EXPECT_EQ(find_holes(g, 1, 4).count, 4);
  const HoleStatistics h = find_holes(g, 1, 8);
  ASSERT_EQ(h.count, 2);
  EXPECT_FALSE(h.percolating);
  EXPECT_NEAR(h.holes[0].radius, 0.5, 1e-12);
  EXPECT_NEAR(h.holes[1].radius, 0.5, 1e-12);
}

TEST(Holes, DiagonalStaircasePercolatesWithEightNeighboursOnly)
{
  SolidIndicator g = solid_grid(12, 12);
  for (long y = 0; y < 12; ++y)
    carve(g, y, y, 1, 1);    // one node per row, touching at corners, winding around
  EXPECT_EQ(find_holes(g, 1, 4).count, 12);
  const HoleStatistics h = find_holes(g, 1, 8);
  EXPECT_EQ(h.count, 1);
  EXPECT_TRUE(h.percolating);
}

TEST(Holes, WindingStripeMadeOfShiftedPiecesPercolates)
{
  SolidIndicator g = solid_grid(12, 12);
  for (long y = 0; y < 12; ++y)
    carve(g, y, y, 2, 1);    // staircase winding around in x and y
  const HoleStatistics h = find_holes(g);
  EXPECT_EQ(h.count, 1);
  EXPECT_TRUE(h.percolating);
}
