/* -*- c++ -*- ----------------------------------------------------------
   cohesive-disk: the paper every style of the package implements, registered with LAMMPS's
   citeme by each style (citeme lists one text once, however many styles add it).
------------------------------------------------------------------------- */

#ifndef COHESIVE_DISK_CITATION_H
#define COHESIVE_DISK_CITATION_H

namespace CohesiveDisk {

inline constexpr char CITATION[] =
    "cohesive-disk (pair cohesive/disk, fix pr/baro, compute cohesive/equilibrium): "
    "doi:10.1103/PhysRevE.75.011303\n\n"
    "@Article{Gilabert2007,\n"
    " author = {F. A. Gilabert and J.-N. Roux and A. Castellanos},\n"
    " title = {Computer simulation of model cohesive powders: Influence of assembling procedure "
    "and contact laws on low consolidation states},\n"
    " journal = {Phys.\\ Rev.\\ E},\n"
    " year = 2007,\n"
    " volume = 75,\n"
    " pages = {011303}\n"
    "}\n\n";

}    // namespace CohesiveDisk

#endif
