// The solid indicator chi(r) (eq. (cr)) sampled at the nodes of a regular grid covering the
// periodic cell: node (ix, iy) sits at (xlo + (ix + 1/2) dx, ylo + (iy + 1/2) dy) and is solid
// when it lies inside (or on) a disk, periodic images included.
#pragma once

#include <cstdint>
#include <vector>

#include "state.h"

namespace cohesive_disk {

struct SolidIndicator {
  long nx = 0, ny = 0;
  double dx = 0, dy = 0;
  bool periodic_x = true, periodic_y = true;
  std::vector<std::uint8_t> solid;    // row-major: solid[iy * nx + ix]
  std::uint8_t at(long ix, long iy) const { return solid[iy * nx + ix]; }
  double area() const { return nx * dx * ny * dy; }
  double solid_fraction() const;    // fraction of solid nodes
};

// Number of nodes along an edge of length `length`: the smallest n >= ceil(length / spacing)
// whose prime factors are 2, 3, 5, 7 (FFT sizes with a large prime factor are several times
// slower), so the spacing actually used is at most `spacing` and within a few % of it.
long grid_nodes(double length, double spacing);

// Grid with nx = grid_nodes(Lx, spacing) nodes along x (same along y).
SolidIndicator solid_indicator(const State &state, double spacing);

}    // namespace cohesive_disk
