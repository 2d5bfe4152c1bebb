/* -*- c++ -*- ----------------------------------------------------------
   cohesive-disk: a pair of the pair style's neighbor list as contact_kernel.h's interact()
   reads it (the force loop and single()).
------------------------------------------------------------------------- */

#ifndef COHESIVE_DISK_LIST_PAIR_H
#define COHESIVE_DISK_LIST_PAIR_H

#include "cohesive_disk_hot.h"
#include "contact_kernel.h"
#include "contact_law.h"

namespace CohesiveDisk {

// Pair (i,j) of the per-atom arrays, r_ij = (dx, dy): its geometry, and its kinematics read by
// interact() on the contact path only.  The relative velocity includes the affine part
// (Ldot/L) r_ij of a deforming cell (affine_strain_rate()).  With DAMPING, root_mass points at
// the pair's sqrt(m_eff) kept per neighbor (mass_roots), 0 until a contact first needs it, when
// it is computed from the masses and stored; without, no mass is read.
template <bool DAMPING> struct ListPair {
  double dx, dy, rsq, radius_i, radius_j;
  double *const *v;
  double *const *omega;
  const double *rmass;
  double *root_mass;
  int i, j;
  double rate_x, rate_y;
  PairMotion motion() const
  {
    const double dvx = v[j][0] - v[i][0] + rate_x * dx;
    const double dvy = v[j][1] - v[i][1] + rate_y * dy;
    double root = 0.0;
    if constexpr (DAMPING) {
      root = *root_mass;
      if (COHESIVE_DISK_RARELY(!(root > 0.0)))
        root = *root_mass = root_effective_mass(rmass[i], rmass[j]);
    }
    return PairMotion{root, dvx, dvy, omega[i][2], omega[j][2]};
  }
};

}    // namespace CohesiveDisk

#endif
