/* -*- c++ -*- ----------------------------------------------------------
   cohesive-disk: pair style cohesive/disk, adhesive elastic-frictional disks with rolling
   resistance in two dimensions (Gilabert, Roux & Castellanos 2007, section II.B).
   The law itself is in contact_law.h, elastic_plastic_spring.h and contact_kernel.h, its
   coefficients and optional features are declared in law_declaration.h; this class reads
   input (pair_cohesive_disk_input.cpp), checks it (pair_cohesive_disk_checks.cpp), keeps the
   contact history (pair_cohesive_disk.cpp) and loops over the neighbor list with the kernel
   of the features on (pair_cohesive_disk_kernels.cpp, kernel_index.h).
------------------------------------------------------------------------- */

#ifndef LMP_PAIR_COHESIVE_DISK_H
#define LMP_PAIR_COHESIVE_DISK_H

#include "cohesive_disk_hot.h"
#include "contact_history.h"
#include "contact_kernel.h"
#include "kernel_index.h"
#include "law_declaration.h"
#include "neighbor_values.h"
#include "pair.h"

#include <array>
#include <string>
#include <utility>
#include <vector>

namespace LAMMPS_NS {

class FixNeighHistory;

class PairCohesiveDisk : public Pair {
 public:
  PairCohesiveDisk(class LAMMPS *);
  ~PairCohesiveDisk() override;

  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_restart_settings(FILE *) override {}
  void read_restart_settings(FILE *) override {}
  double single(int, int, int, int, double, double, double, double &) override;
  void transfer_history(double *, double *, int, int) override;
  void *extract(const char *, int &) override;
  double memory_usage() override;
  // The history of a contact of types itype, jtype whose single() reports the tangential force
  // T and the rolling moment Gr, seen from i to j (fix cohesive/contacts): the elastic parts
  // s_t = -T/K_T and s_r = -Gr/K_r, the inverses of spring_force(), in the slots of the
  // history layout of `values`.  Returns the parts written (bit k: HistoryPart k), those the
  // history keeps and the type pair has a spring for.
  unsigned history_from_forces(int itype, int jtype, double tangential_force, double rolling_moment,
                               double *values) const;

 protected:
  // the per type-pair input values, in the order of the pair_coeff keywords (law_declaration.h)
  double **input[CohesiveDisk::NCOEFF];                  // [NCOEFF][ntypes+1][ntypes+1]
  std::vector<CohesiveDisk::ContactCoefficients> law;    // [(ntypes+1)^2], derived in init_one
  // largest radius of each type that the cutoffs are built for (init_style()): the largest at
  // init, raised to radius_reserve; a disk that grows beyond it stops the run (check_radii())
  std::vector<double> maxrad;
  double radius_reserve;    // pair_style keyword radius/max, 0 if not given
  int law_stride;           // ntypes + 1

  // features a scene switches on (any type pair), chosen anew before every compute()
  CohesiveDisk::FeatureSet features;
  // every type pair follows the same law (one type, or identical coefficients): the force
  // loop then reads no type and keeps the coefficients in registers
  bool one_law;
  // the force loop built for AVX2 runs (cohesive_disk_hot.h), chosen once
  bool avx2;
  // the damping's sqrt(m_eff) of each pair of the list (neighbor_values.h), filled when the
  // list is built, after an init and, while a fix adapt is defined, on every step
  CohesiveDisk::NeighborValues mass_roots;
  bool mass_roots_stale, masses_may_change;
  // the radii when the list was last built, kept while a fix adapt may change them, and
  // whether this run was warned that they changed between builds (check_radii())
  std::vector<double> radius_at_build;
  bool warned_about_growth;
  // history layout (contact_history.h), fixed when the history fix is created
  CohesiveDisk::HistoryLayout history;
  std::string history_id;
  FixNeighHistory *fix_history;
  // some contact of some rank kept history at the last init (write_restart())
  bool history_in_contacts;

  void allocate();
  void select_features();
  [[noreturn]] void history_switched_on_late(CohesiveDisk::FeatureSet missing) const;
  static std::string keyword_list();
  void keep_mass_roots();
  void check_radii();
  double affine_strain_rate(int axis) const;
  CohesiveDisk::ContactCoefficients input_coefficients(int i, int j) const;
  void warn_about_time_step() const;
  void warn_about_damping(double lightest_mass) const;
  void warn_about_sphere_inertia() const;
  void warn_about_skin() const;
  [[noreturn]] void singular_pair(int i, int j, double rsq) const;
  bool history_would_be_lost() const;
  bool any_contact_history() const;
  const CohesiveDisk::ContactCoefficients &coefficients(int itype, int jtype) const
  {
    return law[itype * law_stride + jtype];
  }
  using Tally = CohesiveDisk::Tally;    // what a force evaluation tallies (kernel_index.h)
  // the force loop, specialised for the features on, for what is tallied, for a step (the
  // history advances) or a setup, for newton_pair and for one law
  template <class F, Tally T, bool ADVANCE, bool NEWTON, bool ONE_LAW> void eval();
  // eval() built for the plugin's target and for AVX2 (cohesive_disk_hot.h)
  template <class F, Tally T, bool ADVANCE, bool NEWTON, bool ONE_LAW> void eval_portable();
  template <class F, Tally T, bool ADVANCE, bool NEWTON, bool ONE_LAW>
  COHESIVE_DISK_AVX2 void eval_avx2();
  using Kernel = void (PairCohesiveDisk::*)();
  template <std::size_t... I>
  static std::array<Kernel, sizeof...(I)> kernels(std::index_sequence<I...>);
  double *find_history(int i, int j, bool &swapped);
};

}    // namespace LAMMPS_NS

#endif
