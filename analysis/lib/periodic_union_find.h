// Union-find of sites in a periodic cell that remembers, for every site, its image shift (in
// cell lengths) relative to its cluster's root. Joining two sites of one cluster through a bond
// whose shift disagrees with the stored ones closes a loop around the torus: the cluster wraps
// (percolates) along the winding vector found. Used for force-chain percolation (F_perc), holes
// and the connected clusters of the rigidity analysis.
#pragma once

#include <cstdlib>
#include <numeric>
#include <vector>

namespace cohesive_disk {

class PeriodicUnionFind {
 public:
  explicit PeriodicUnionFind(std::size_t n) :
      parent_(n), size_(n, 1), sx_(n, 0), sy_(n, 0), wrap_x_(n, false), wrap_y_(n, false)
  {
    std::iota(parent_.begin(), parent_.end(), 0);
  }

  // Root of `a`; (*shift_x, *shift_y) = image of a in the root's frame.
  std::size_t find(std::size_t a, int *shift_x = nullptr, int *shift_y = nullptr)
  {
    std::size_t root = a;
    int tx = 0, ty = 0;
    while (parent_[root] != root) {
      tx += sx_[root];
      ty += sy_[root];
      root = parent_[root];
    }
    // Path compression, keeping the shifts consistent.
    int rx = tx, ry = ty;
    for (std::size_t s = a; parent_[s] != root && s != root;) {
      const std::size_t next = parent_[s];
      const int nx = rx - sx_[s], ny = ry - sy_[s];
      parent_[s] = root;
      sx_[s] = rx;
      sy_[s] = ry;
      s = next;
      rx = nx;
      ry = ny;
    }
    if (shift_x) *shift_x = tx;
    if (shift_y) *shift_y = ty;
    return root;
  }

  // Bond from a to the image of b shifted by (shift_x, shift_y) cell lengths.
  // Returns true if the bond makes (or finds) a cluster wrapping the cell.
  bool unite(std::size_t a, std::size_t b, int shift_x, int shift_y)
  {
    int ax, ay, bx, by;
    std::size_t ra = find(a, &ax, &ay), rb = find(b, &bx, &by);
    // Image of rb in ra's frame: a + bond - b.
    int dx = ax + shift_x - bx, dy = ay + shift_y - by;
    if (ra == rb) {
      if (dx != 0) wrap_x_[ra] = true;
      if (dy != 0) wrap_y_[ra] = true;
      return wraps(ra);
    }
    if (size_[ra] < size_[rb]) {
      std::swap(ra, rb);
      dx = -dx;
      dy = -dy;
    }
    parent_[rb] = ra;
    sx_[rb] = dx;
    sy_[rb] = dy;
    size_[ra] += size_[rb];
    wrap_x_[ra] = wrap_x_[ra] || wrap_x_[rb];
    wrap_y_[ra] = wrap_y_[ra] || wrap_y_[rb];
    return wraps(ra);
  }

  bool wraps(std::size_t root) const { return wrap_x_[root] || wrap_y_[root]; }
  bool wraps_x(std::size_t root) const { return wrap_x_[root]; }
  bool wraps_y(std::size_t root) const { return wrap_y_[root]; }
  std::size_t cluster_size(std::size_t root) const { return size_[root]; }

 private:
  std::vector<std::size_t> parent_, size_;
  std::vector<int> sx_, sy_;    // shift of a site relative to its parent
  std::vector<bool> wrap_x_, wrap_y_;
};

}    // namespace cohesive_disk
