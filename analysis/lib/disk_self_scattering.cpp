#include "disk_self_scattering.h"

#include <cmath>

namespace cohesive_disk {

std::vector<double> disk_self_intensity(const State &state, const std::vector<double> &k)
{
  std::vector<double> out(k.size(), 0.0);
  for (std::size_t b = 0; b < k.size(); ++b) {
    double sum = 0.0;
    for (const Disk &d : state.disks) {
      const double area = M_PI * d.radius * d.radius, x = k[b] * d.radius;
      // the form factor of a disk, 2 J1(x) / x (1 at x = 0)
      const double form = x > 1e-8 ? 2.0 * std::cyl_bessel_j(1.0, x) / x : 1.0;
      sum += std::pow(area * form, 2);
    }
    out[b] = sum / state.box.area();
  }
  return out;
}

}    // namespace cohesive_disk
