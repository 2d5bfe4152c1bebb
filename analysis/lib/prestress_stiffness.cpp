#include "prestress_stiffness.h"

#include <cmath>

namespace cohesive_disk {

double prestress_stiffness(double normal_force, double centre_distance)
{
  return -normal_force / centre_distance;
}

StiffnessRows prestress_rows(const State &state, long dofs_per_disk)
{
  StiffnessRows rows;
  rows.g.cols = dofs_per_disk * static_cast<long>(state.disks.size());
  long row = 0;
  for (const Pair &p : state.pairs) {
    if (p.N == 0.0) continue;
    const Vec2 r = state.branch_vector(p);
    const double l = std::hypot(r.x, r.y);
    const Vec2 t{-r.y / l, r.x / l};
    const long di = dofs_per_disk * p.i, dj = dofs_per_disk * p.j;
    rows.g.entries.push_back({row, dj, t.x});
    rows.g.entries.push_back({row, dj + 1, t.y});
    rows.g.entries.push_back({row, di, -t.x});
    rows.g.entries.push_back({row, di + 1, -t.y});
    rows.k.push_back(prestress_stiffness(p.N, l));
    ++row;
  }
  rows.g.rows = row;
  return rows;
}

}    // namespace cohesive_disk
