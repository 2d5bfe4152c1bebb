// Holes: connected empty regions (chi = 0) of the grid, 4-connected (default) or 8-connected,
// with the periodic wrap; equivalent radius R_H (eq. (RH)), the radius of the disk with the same
// radius of gyration, and the mass-weighted mean <R>_w (eq. (RHave)) over the holes that do not
// wrap the cell. 4-connected holes go with 8-connected solid and vice versa: with 8, two holes
// touching at a corner of grid cells (across a contact narrower than the grid) are one.
// When the solid phase does not percolate, the empty space wraps the cell: that hole has no
// R_H (a radius of gyration of an unbounded region means nothing) and is left out of <R>_w;
// `percolating` and `wrapping_fraction` say how much of the empty space it holds.
#pragma once

#include <vector>

#include "solid_indicator.h"

namespace cohesive_disk {

struct Hole {
  long nodes = 0;
  double radius = 0;     // R_H; 0 for a hole that wraps the cell
  bool wraps = false;    // the hole percolates (winds around the periodic cell)
};

struct HoleStatistics {
  std::vector<Hole> holes;
  long count = 0, wrapping = 0;
  bool percolating = false;    // some hole wraps the cell
  double Rw = 0;               // eq. (RHave) over the non-wrapping holes
  double R_mean = 0;           // number average over the non-wrapping holes
  double R_max = 0;
  double empty_fraction = 0;
  double wrapping_fraction = 0;    // fraction of the empty nodes in wrapping holes
};

// Holes of at least `min_nodes` nodes; connectivity 4 or 8.
HoleStatistics find_holes(const SolidIndicator &grid, long min_nodes = 1, int connectivity = 4);

// eq. (RH) from moments: R_H = sqrt(2 (<x^2> - <x>^2 + <y^2> - <y>^2))
double equivalent_radius(double n, double sx, double sy, double sxx, double syy);

}    // namespace cohesive_disk
