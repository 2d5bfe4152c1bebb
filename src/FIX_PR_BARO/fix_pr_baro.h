/* -*- c++ -*- ----------------------------------------------------------
   cohesive-disk: fix pr/baro, diagonal stress control of a periodic 2D cell after
   Parrinello-Rahman (Gilabert, Roux & Castellanos, Phys. Rev. E 75, 011303 (2007), section II.A, eq. (cell)).
   The cell lengths are dynamic variables with inertia M, integrated by velocity Verlet around
   the particle integrator; the equation itself is in cell_equation_of_motion.h.
   Per-axis control (x, y, aniso: the paper's) gives each axis its own strain; iso couples
   them: one strain, driven by the mean stress, scales both lengths alike.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(pr/baro,FixPRBaro);
// clang-format on
#else

#ifndef LMP_FIX_PR_BARO_H
#define LMP_FIX_PR_BARO_H

#include "fix.h"

#include "cell_equation_of_motion.h"
#include "deforming_cell.h"

#include <string>

namespace LAMMPS_NS {

class FixPRBaro : public Fix, public CohesiveDisk::DeformingCell {
 public:
  FixPRBaro(class LAMMPS *, int, char **);
  ~FixPRBaro() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void initial_integrate(int) override;
  void post_force(int) override;
  void final_integrate() override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  double compute_vector(int) override;
  void *extract(const char *, int &) override;

  // fix nve/disk folds the remap and the kinetic sums into its passes (deforming_cell.h)
  bool foldable() const override;
  const CohesiveDisk::CellRemap &advance_cell() override;
  void take_kinetic_sums(const double *) override;

 private:
  static constexpr int NAXES = 2;    // x, y: the fix is two-dimensional
  int controlled[NAXES];             // 1 if the axis is stress controlled
  bool coupled;                      // iso: one strain rate for both axes, from the mean stress
  double imposed[NAXES];             // sigma^I_aa, pressure units, compression positive
  double measured[NAXES];            // sigma^M_aa of the last force evaluation
  double strain_rate[NAXES];         // eps_dot_a = -Ldot_a / L0_a (or / L_a: strain true)
  double strain_acceleration[NAXES];    // eps_ddot_a of the last half kick (cap included)
  double initial_length[NAXES];      // L0_a
  double cell_mass;                  // M
  double strain_rate_cap;            // eps_dot_max, <= 0: no cap
  CohesiveDisk::CapMeasure cap_measure;          // cap axis (default) | area
  double peak_axis_rate = 0.0;     // the largest |eps_dot_a| since the run started
  double peak_areal_rate = 0.0;    // the largest |Adot/A| since the run started
  bool mass_given;
  CohesiveDisk::StrainMeasure strain_measure;    // strain engineering (default) | true
  CohesiveDisk::Inertia inertia;                 // inertia remap (default) | pr | lab
  bool kinetic_term;                             // kinetic yes (default) | no: in sigma^M
  double imposed_mean, measured_mean;    // over the controlled axes, for extract()
  std::string stress_variable[NAXES];    // v_name of an imposed stress, empty for a number
  int stress_variable_index[NAXES] = {-1, -1};

  char *id_virial;
  class Compute *virial;    // compute pressure NULL virial: the contact part of sigma^M

  void check_periodic_axes() const;
  void measure_stress();
  void half_kick();
  void cap_areal_rate();
  double areal_rate() const;
  void update_imposed();
  void update_imposed_mean();
  void parse_choice(const std::string &, const std::string &);
  void deform_cell();
  CohesiveDisk::CellRemap remap;    // of the last step
  bigint cell_advanced_step = -1;    // the step advance_cell() last ran for
  bigint kinetic_step = -1;          // the step of the integrator's kinetic sums
  double integrator_kinetic[NAXES];
  void publish_cell_rate();
  double cell_length_rate(int) const;
};

}    // namespace LAMMPS_NS

#endif
#endif
