#include "stiffness_rows.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "prestress_stiffness.h"

namespace cohesive_disk {

std::vector<StiffnessRows> stiffness_rows(const State &state, RigidityOptions options,
                                          bool prestress, long *dofs_per_disk)
{
  options.fixed_cell = true;    // the strain is imposed, not a degree of freedom
  const RigidityMatrix g(state, options);
  *dofs_per_disk = g.dofs_per_disk();
  std::vector<StiffnessRows> rows{{g.matrix(), g.row_stiffness()}};
  if (prestress) rows.push_back(prestress_rows(state, *dofs_per_disk));
  return rows;
}

std::vector<long> kept_columns(long columns, const std::vector<long> &removed, long *kept)
{
  std::vector<long> column(columns, 0);
  for (long c : removed)
    column.at(c) = -1;
  *kept = 0;
  for (long c = 0; c < columns; ++c)
    column[c] = column[c] < 0 ? -1 : (*kept)++;
  return column;
}

SparseMatrix upper_stiffness(const std::vector<StiffnessRows> &rows,
                             const std::vector<long> &column, long kept)
{
  SparseMatrix k{kept, kept, {}};
  for (const StiffnessRows &set : rows) {
    // Entries of each row, gathered (the rows need not be stored contiguously).
    std::vector<std::vector<Triplet>> by_row(set.g.rows);
    for (const Triplet &e : set.g.entries)
      if (column[e.col] >= 0) by_row[e.row].push_back(e);
    for (long r = 0; r < set.g.rows; ++r)
      for (const Triplet &p : by_row[r])
        for (const Triplet &q : by_row[r]) {
          const long cp = column[p.col], cq = column[q.col];
          if (cp <= cq) k.entries.push_back({cp, cq, set.k[r] * p.value * q.value});
        }
  }
  return k;
}

std::array<std::array<double, 2>, 2> unit_strain(int voigt)
{
  switch (voigt) {
  case 0:
    return {{{1.0, 0.0}, {0.0, 0.0}}};
  case 1:
    return {{{0.0, 0.0}, {0.0, 1.0}}};
  case 2:
    return {{{0.0, 0.5}, {0.5, 0.0}}};
  default:
    throw std::invalid_argument("Voigt index must be 0, 1 or 2, got " + std::to_string(voigt));
  }
}

std::vector<double> affine_relative_displacements(const StiffnessRows &rows, const State &state,
                                                  long dofs_per_disk,
                                                  const std::array<std::array<double, 2>, 2> &eps)
{
  // Per row: the (at most two) disks with translation entries and their coefficient vectors.
  struct RowDisks {
    long disk[2] = {-1, -1};
    Vec2 coefficient[2];
  };
  std::vector<RowDisks> found(rows.g.rows);
  const long translations = dofs_per_disk * static_cast<long>(state.disks.size());
  for (const Triplet &e : rows.g.entries) {
    if (e.col >= translations)
      throw std::invalid_argument("affine relative displacements need a fixed-cell matrix");
    const long disk = e.col / dofs_per_disk, component = e.col % dofs_per_disk;
    if (component > 1) continue;    // a rotation: no affine part
    RowDisks &f = found[e.row];
    int slot = f.disk[0] == disk ? 0 : f.disk[1] == disk ? 1 : f.disk[0] < 0 ? 0 : 1;
    if (f.disk[slot] >= 0 && f.disk[slot] != disk)
      throw std::runtime_error("row " + std::to_string(e.row) + " moves more than two disks");
    f.disk[slot] = disk;
    (component == 0 ? f.coefficient[slot].x : f.coefficient[slot].y) += e.value;
  }
  std::vector<double> d(rows.g.rows, 0.0);
  for (long r = 0; r < rows.g.rows; ++r) {
    const RowDisks &f = found[r];
    if (f.disk[0] < 0) continue;    // rolling row
    if (f.disk[1] < 0)
      throw std::runtime_error("a pair of a disk with its own periodic image (cell too small)");
    // Row = c_a . u_a + c_b . u_b with c_a = -c_b: the affine value c_b . eps . (r_b - r_a),
    // the same whichever disk is called b.
    const Vec2 r_ab = state.box.minimum_image(state.disks[f.disk[0]].r, state.disks[f.disk[1]].r);
    const Vec2 &c = f.coefficient[1];
    d[r] = c.x * (eps[0][0] * r_ab.x + eps[0][1] * r_ab.y) +
           c.y * (eps[1][0] * r_ab.x + eps[1][1] * r_ab.y);
  }
  return d;
}

}    // namespace cohesive_disk
