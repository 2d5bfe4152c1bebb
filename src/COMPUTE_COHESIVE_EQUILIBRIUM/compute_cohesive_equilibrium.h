/* -*- c++ -*- ----------------------------------------------------------
   cohesive-disk: compute cohesive/equilibrium, the paper's equilibrium criterion
   (Gilabert, Roux & Castellanos, Phys. Rev. E 75, 011303 (2007), section II.D) with F1 = max(F0, P a):
   max |F_i| < 1e-4 F1, max |Gamma_i| < 1e-4 F1 a, |P_I - P_M| < 1e-4 F1/a,
   kinetic energy per disk < 5e-8 F1 a (disk inertia m d^2/8).
   A NaN in any of them fails its criterion; contact-free disks (rattlers) may be left out.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(cohesive/equilibrium,ComputeCohesiveEquilibrium);
// clang-format on
#else

#ifndef LMP_COMPUTE_COHESIVE_EQUILIBRIUM_H
#define LMP_COMPUTE_COHESIVE_EQUILIBRIUM_H

#include "compute.h"

#include <string>

namespace LAMMPS_NS {

class ComputeCohesiveEquilibrium : public Compute {
 public:
  ComputeCohesiveEquilibrium(class LAMMPS *, int, char **);
  ~ComputeCohesiveEquilibrium() override;
  void init() override;
  void init_list(int, class NeighList *) override;
  double compute_scalar() override;
  void compute_vector() override;

  // the paper's tolerances on vector[1..4]
  static constexpr int NCRITERIA = 4;
  static constexpr double TOLERANCE[NCRITERIA] = {1e-4, 1e-4, 1e-4, 5e-8};

 private:
  double force_unit;     // F1 from the f1 keyword, <= 0: max(F0, P a)
  double length_unit;    // a from the length keyword, <= 0: largest disk diameter
  std::string baro_id;
  class Fix *baro;
  bool exclude_rattlers;     // rattlers exclude: contact-free disks are not judged
  double tolerance[NCRITERIA];    // TOLERANCE, or scaled by the tolerance keyword
  class NeighList *list;     // occasional full size list, to find the contact-free disks
  double **range;            // [itype][jtype] largest gap with a force (interaction_range.h)
  int nmax;
  int *in_contact;           // per local disk: 1 if it has a contact (rattlers exclude only)

  double pair_force_unit() const;
  void find_contacts();
  void warn_about_damping_fixes() const;
};

}    // namespace LAMMPS_NS

#endif
#endif
