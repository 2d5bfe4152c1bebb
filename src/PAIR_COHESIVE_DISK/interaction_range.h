/* -*- c++ -*- ----------------------------------------------------------
   cohesive-disk: the interaction range of each type pair, as pair cohesive/disk defines it.
   Two disks i, j interact (a force acts between them) when their gap
   h = r - R_i - R_j is below range[type_i][type_j]: D0 where F0 > 0 (the attraction acts
   across the gap), else 0 (a contact is an overlap).  Pair styles without f0 and d0 (e.g.
   LAMMPS's granular styles): 0 for every type pair.
------------------------------------------------------------------------- */

#ifndef LMP_COHESIVE_DISK_INTERACTION_RANGE_H
#define LMP_COHESIVE_DISK_INTERACTION_RANGE_H

namespace LAMMPS_NS {
class Pair;
}

namespace CohesiveDisk {

// fills range[1..ntypes][1..ntypes] (allocated by the caller) from the pair style's f0 and d0,
// read anew at each call, so that a change by fix adapt is followed
void read_interaction_range(LAMMPS_NS::Pair *pair, int ntypes, double **range);

}    // namespace CohesiveDisk

#endif
