/* -*- c++ -*- ----------------------------------------------------------
   cohesive-disk: one value per entry of a neighbor list, laid out as the list is, for a
   quantity of a pair that is fixed between two builds of the list and computed when first
   needed.

   The pair style keeps the damping's sqrt(m_i m_j / (m_i + m_j)) here (contact_law.h): the
   masses of a pair do not change while its list does not (new, deleted or sorted atoms and new
   ghosts all come with a rebuild), so the division and the square root run once per build for
   each pair that comes into contact, not once per step for each contact.  reset() lays the
   values out for a new list and marks them all unknown (0); the owner computes and stores a
   value the first time a pair needs it.  The values are the very numbers the law would compute,
   so results do not change by a bit.  A fix that changes masses between builds (fix adapt)
   needs a reset() on every step: the owner decides when to reset.
------------------------------------------------------------------------- */

#ifndef COHESIVE_DISK_NEIGHBOR_VALUES_H
#define COHESIVE_DISK_NEIGHBOR_VALUES_H

#include "neigh_list.h"

#include <cstddef>
#include <vector>

namespace CohesiveDisk {

class NeighborValues {
 public:
  // Lay the values out for the list's current entries, all unknown (0).
  void reset(const LAMMPS_NS::NeighList *list)
  {
    const int inum = list->inum;
    const int *ilist = list->ilist;
    int largest = -1;
    for (int ii = 0; ii < inum; ii++)
      if (ilist[ii] > largest) largest = ilist[ii];
    offset.assign(static_cast<std::size_t>(largest + 1), 0);
    std::size_t total = 0;
    for (int ii = 0; ii < inum; ii++) {
      offset[ilist[ii]] = total;
      total += list->numneigh[ilist[ii]];
    }
    values.assign(total, 0.0);
  }

  // the values of i's entries, in the order of firstneigh[i]
  double *first(int i) { return values.data() + offset[i]; }

  double memory_usage() const
  {
    return values.capacity() * sizeof(double) + offset.capacity() * sizeof(std::size_t);
  }

 private:
  std::vector<double> values;
  std::vector<std::size_t> offset;
};

}    // namespace CohesiveDisk

#endif
