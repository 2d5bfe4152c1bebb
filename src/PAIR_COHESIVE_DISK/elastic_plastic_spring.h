/* -*- c++ -*- ----------------------------------------------------------
   cohesive-disk: the elastic part of a relative motion, limited by a friction threshold.

   Sliding and rolling are modelled alike (paper, section II.B): the elastic part s of the
   relative tangential displacement (or of the relative rotation) follows the total one,
   ds/dt = H(limit/K - |s|) ds_total/dt, and the spring force (moment) is -K s.  On a time step
   the increment is added and s is projected back onto |s| <= limit/K; the projection also
   shrinks s when the limit falls (the elastic repulsion N^e decreases).
------------------------------------------------------------------------- */

#ifndef COHESIVE_DISK_ELASTIC_PLASTIC_SPRING_H
#define COHESIVE_DISK_ELASTIC_PLASTIC_SPRING_H

#include <algorithm>
#include <cmath>

namespace CohesiveDisk {

// Advance the elastic part by rate*dt and keep |K s| <= limit, i.e. |s| <= limit * compliance
// with compliance = 1/K (0 for K = 0: no spring).  Branch-free, no division: this runs for
// every contact on every step.  Returns the new elastic part.
inline double advance_elastic_part(double elastic_part, double rate, double dt, double compliance,
                                   double limit)
{
  const double bound = limit * compliance;
  return std::min(std::max(elastic_part + rate * dt, -bound), bound);
}

// The restoring force (or moment) of the spring on disk j: opposes j's relative motion.
inline double spring_force(double stiffness, double elastic_part)
{
  return -stiffness * elastic_part;
}

// Energy stored in the spring.
inline double spring_energy(double stiffness, double elastic_part)
{
  return 0.5 * stiffness * elastic_part * elastic_part;
}

}    // namespace CohesiveDisk

#endif
