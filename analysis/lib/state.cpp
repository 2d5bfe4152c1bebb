#include "state.h"

#include <algorithm>
#include <cmath>

namespace cohesive_disk {

namespace {
double wrap(double d, double length, bool periodic, int *shift)
{
  int s = 0;
  if (periodic && length > 0.0) {
    s = -static_cast<int>(std::lround(d / length));
    d += s * length;
  }
  if (shift) *shift = s;
  return d;
}
}    // namespace

Vec2 Box::minimum_image(const Vec2 &ri, const Vec2 &rj, int *shift_x, int *shift_y) const
{
  return {wrap(rj.x - ri.x, lx(), periodic_x, shift_x),
          wrap(rj.y - ri.y, ly(), periodic_y, shift_y)};
}

double Pair::force_magnitude() const
{
  return std::hypot(N, T);
}

double State::largest_diameter() const
{
  double d = 0.0;
  for (const Disk &disk : disks)
    d = std::max(d, 2.0 * disk.radius);
  return d;
}

double State::solid_fraction() const
{
  double area = 0.0;
  for (const Disk &disk : disks)
    area += M_PI * disk.radius * disk.radius;
  return area / box.area();
}

Vec2 State::branch_vector(const Pair &p) const
{
  return box.minimum_image(disks[p.i].r, disks[p.j].r);
}

}    // namespace cohesive_disk
