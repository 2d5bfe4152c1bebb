#include "solid_indicator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cohesive_disk {

double SolidIndicator::solid_fraction() const
{
  long count = 0;
  for (std::uint8_t s : solid)
    count += s;
  return solid.empty() ? 0.0 : static_cast<double>(count) / solid.size();
}

namespace {
// Index of a node along one axis: wrapped if periodic, -1 if outside a non-periodic cell.
long node_index(long i, long n, bool periodic)
{
  if (periodic) return ((i % n) + n) % n;
  return (i >= 0 && i < n) ? i : -1;
}
}    // namespace

namespace {
bool seven_smooth(long n)
{
  for (long p : {2L, 3L, 5L, 7L})
    while (n % p == 0)
      n /= p;
  return n == 1;
}
}    // namespace

long grid_nodes(double length, double spacing)
{
  long n = std::max(1L, static_cast<long>(std::ceil(length / spacing - 1e-9)));
  while (!seven_smooth(n))
    ++n;
  return n;
}

SolidIndicator solid_indicator(const State &state, double spacing)
{
  if (!(spacing > 0.0)) throw std::invalid_argument("grid spacing must be > 0");
  SolidIndicator g;
  const Box &box = state.box;
  if (box.lx() / spacing * (box.ly() / spacing) > 2.0e9)
    throw std::invalid_argument("grid too large (more than 2e9 nodes): increase the spacing");
  g.nx = grid_nodes(box.lx(), spacing);
  g.ny = grid_nodes(box.ly(), spacing);
  g.dx = box.lx() / g.nx;
  g.dy = box.ly() / g.ny;
  g.periodic_x = box.periodic_x;
  g.periodic_y = box.periodic_y;
  g.solid.assign(static_cast<std::size_t>(g.nx) * g.ny, 0);
  for (const Disk &d : state.disks) {
    const double xc = d.r.x - box.xlo, yc = d.r.y - box.ylo, rad = d.radius;
    const long iy0 = static_cast<long>(std::ceil((yc - rad) / g.dy - 0.5));
    const long iy1 = static_cast<long>(std::floor((yc + rad) / g.dy - 0.5));
    for (long iy = iy0; iy <= iy1; ++iy) {
      const long row = node_index(iy, g.ny, g.periodic_y);
      if (row < 0) continue;
      const double dyc = (iy + 0.5) * g.dy - yc;
      const double half2 = rad * rad - dyc * dyc;
      if (half2 < 0.0) continue;
      const double half = std::sqrt(half2);
      const long ix0 = static_cast<long>(std::ceil((xc - half) / g.dx - 0.5));
      const long ix1 = static_cast<long>(std::floor((xc + half) / g.dx - 0.5));
      std::uint8_t *line = &g.solid[static_cast<std::size_t>(row) * g.nx];
      if (ix1 - ix0 + 1 >= g.nx && g.periodic_x) {
        std::fill(line, line + g.nx, 1);
        continue;
      }
      for (long ix = ix0; ix <= ix1; ++ix) {
        const long col = node_index(ix, g.nx, g.periodic_x);
        if (col >= 0) line[col] = 1;
      }
    }
  }
  return g;
}

}    // namespace cohesive_disk
