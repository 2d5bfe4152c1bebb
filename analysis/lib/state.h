// A dumped equilibrium state: disks, interacting pairs and the periodic cell.
//
// Conventions (the paper's, stated once): for a pair (i, j), n is the unit vector from the centre
// of i to the centre of j (minimum image), t = z x n; the force exerted by i on j is
// F = N n + T t, repulsive N > 0; the moment on j about its centre is -T R_j + Gr; h is the gap
// (negative = overlap); contact = true for h < 0, false for a distant attractive pair.
#pragma once

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

namespace cohesive_disk {

struct Vec2 {
  double x = 0.0, y = 0.0;
};

struct Box {
  double xlo = 0.0, xhi = 1.0, ylo = 0.0, yhi = 1.0;
  bool periodic_x = true, periodic_y = true;
  double lx() const { return xhi - xlo; }
  double ly() const { return yhi - ylo; }
  double area() const { return lx() * ly(); }
  // Minimum-image separation r_j - r_i, and the integer image shift (in cell lengths) that was
  // added to r_j to obtain it.
  Vec2 minimum_image(const Vec2 &ri, const Vec2 &rj, int *shift_x = nullptr,
                     int *shift_y = nullptr) const;
};

struct Disk {
  std::int64_t id = 0;
  int type = 1;
  Vec2 r;
  double radius = 0.0;
  double mass = 0.0;    // 0 when the dump has no mass column
};

struct Pair {
  int i = 0, j = 0;    // indices into State::disks (not LAMMPS ids)
  double N = 0.0, Ne = 0.0, Nv = 0.0, T = 0.0, Gr = 0.0, h = 0.0;
  bool contact = true;
  double force_magnitude() const;    // |F| = |N n + T t|
};

struct State {
  std::int64_t timestep = 0;
  Box box;
  std::vector<Disk> disks;
  std::vector<Pair> pairs;
  bool has_mass = false;
  std::string atoms_file, contacts_file;

  double largest_diameter() const;
  double solid_fraction() const;              // sum pi R^2 / A
  Vec2 branch_vector(const Pair &p) const;    // r_ij = r_j - r_i, minimum image
};

}    // namespace cohesive_disk
