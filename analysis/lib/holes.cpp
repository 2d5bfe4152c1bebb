#include "holes.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "periodic_union_find.h"

namespace cohesive_disk {

double equivalent_radius(double n, double sx, double sy, double sxx, double syy)
{
  const double mx = sx / n, my = sy / n;
  return std::sqrt(std::max(0.0, 2.0 * (sxx / n - mx * mx + syy / n - my * my)));
}

namespace {

struct Run {
  long row, x0, x1;    // empty nodes x0..x1 (inclusive) of one row
};

// Joins the runs of rows a and b (b above a, shifted by shift_y cells) that touch: x ranges that
// overlap (4-neighbours), or also meet at a corner (reach = 1: 8-neighbours), then, for
// 8-neighbours in a periodic row, the corners through the x boundary.
void join_rows(PeriodicUnionFind &uf, const std::vector<Run> &runs, std::size_t a0, std::size_t a1,
               std::size_t b0, std::size_t b1, int shift_y, long reach, long nx, bool periodic_x)
{
  std::size_t a = a0, b = b0;
  while (a < a1 && b < b1) {
    if (runs[a].x1 + reach >= runs[b].x0 && runs[b].x1 + reach >= runs[a].x0)
      uf.unite(a, b, 0, shift_y);
    if (runs[a].x1 < runs[b].x1)
      ++a;
    else
      ++b;
  }
  if (reach == 0 || !periodic_x || a0 == a1 || b0 == b1) return;
  if (runs[a1 - 1].x1 == nx - 1 && runs[b0].x0 == 0) uf.unite(a1 - 1, b0, 1, shift_y);
  if (runs[a0].x0 == 0 && runs[b1 - 1].x1 == nx - 1) uf.unite(a0, b1 - 1, -1, shift_y);
}

}    // namespace

HoleStatistics find_holes(const SolidIndicator &g, long min_nodes, int connectivity)
{
  if (connectivity != 4 && connectivity != 8)
    throw std::invalid_argument("hole connectivity must be 4 or 8, got " +
                                std::to_string(connectivity));
  const long reach = connectivity == 8 ? 1 : 0;
  std::vector<Run> runs;
  std::vector<std::size_t> row_start(g.ny + 1, 0);
  long empty = 0;
  for (long iy = 0; iy < g.ny; ++iy) {
    row_start[iy] = runs.size();
    for (long ix = 0; ix < g.nx;) {
      if (g.at(ix, iy)) {
        ++ix;
        continue;
      }
      const long x0 = ix;
      while (ix < g.nx && !g.at(ix, iy))
        ++ix;
      runs.push_back({iy, x0, ix - 1});
      empty += ix - x0;
    }
  }
  row_start[g.ny] = runs.size();
  PeriodicUnionFind uf(runs.size());
  for (long iy = 0; iy < g.ny; ++iy) {
    const std::size_t b = row_start[iy], e = row_start[iy + 1];
    if (b == e || !g.periodic_x) continue;
    if (runs[b].x0 == 0 && runs[e - 1].x1 == g.nx - 1) {
      // The first run continues the last one through the x boundary (or wraps a whole row).
      uf.unite(b, e - 1, -1, 0);
    }
  }
  for (long iy = 0; iy + 1 < g.ny; ++iy)
    join_rows(uf, runs, row_start[iy], row_start[iy + 1], row_start[iy + 1], row_start[iy + 2], 0,
              reach, g.nx, g.periodic_x);
  if (g.periodic_y && g.ny > 1)
    join_rows(uf, runs, row_start[g.ny - 1], row_start[g.ny], row_start[0], row_start[1], 1, reach,
              g.nx, g.periodic_x);
  if (g.periodic_y && g.ny == 1)
    for (std::size_t r = 0; r < runs.size(); ++r)
      uf.unite(r, r, 0, 1);

  // Moments of every hole in unwrapped node coordinates, relative to the root run's origin.
  struct Moments {
    double n = 0, sx = 0, sy = 0, sxx = 0, syy = 0;
  };
  std::unordered_map<std::size_t, Moments> moments;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    int shx, shy;
    const std::size_t root = uf.find(r, &shx, &shy);
    const double x0 = runs[r].x0 + static_cast<double>(shx) * g.nx - runs[root].x0;
    const double y = runs[r].row + static_cast<double>(shy) * g.ny - runs[root].row;
    const double len = runs[r].x1 - runs[r].x0 + 1;
    const double x1 = x0 + len - 1;
    // sums over x = x0..x1 of x and x^2
    const double sum_x = 0.5 * len * (x0 + x1);
    const double sum_x2 = (x1 * (x1 + 1) * (2 * x1 + 1) - (x0 - 1) * x0 * (2 * x0 - 1)) / 6.0;
    Moments &m = moments[root];
    m.n += len;
    m.sx += sum_x * g.dx;
    m.sxx += sum_x2 * g.dx * g.dx;
    m.sy += len * y * g.dy;
    m.syy += len * y * y * g.dy * g.dy;
  }
  HoleStatistics out;
  double weighted = 0, weight = 0, plain = 0, wrapping_nodes = 0;
  long plain_count = 0;
  for (const auto &[root, m] : moments) {
    if (m.n < min_nodes) continue;
    Hole hole;
    hole.nodes = static_cast<long>(m.n);
    hole.wraps = uf.wraps(root);
    if (hole.wraps) {
      ++out.wrapping;
      wrapping_nodes += m.n;
    } else {
      hole.radius = equivalent_radius(m.n, m.sx, m.sy, m.sxx, m.syy);
      weighted += m.n * hole.radius;
      weight += m.n;
      plain += hole.radius;
      ++plain_count;
      out.R_max = std::max(out.R_max, hole.radius);
    }
    out.holes.push_back(hole);
  }
  std::sort(out.holes.begin(), out.holes.end(), [](const Hole &a, const Hole &b) {
    return a.nodes > b.nodes;
  });
  out.count = static_cast<long>(out.holes.size());
  out.percolating = out.wrapping > 0;
  out.Rw = weight > 0 ? weighted / weight : 0.0;    // eq. (RHave)
  out.R_mean = plain_count ? plain / plain_count : 0.0;
  out.empty_fraction = g.solid.empty() ? 0.0 : static_cast<double>(empty) / g.solid.size();
  out.wrapping_fraction = empty ? wrapping_nodes / empty : 0.0;
  return out;
}

}    // namespace cohesive_disk
