/* -*- c++ -*- ----------------------------------------------------------
   cohesive-disk: fix viscous/disk, a deterministic damping of the translations and spins of
   2D disks at a rate set by a damping time.

   The drag that `fix langevin 0.0 0.0 Tdamp seed omega yes` applies at zero temperature,
   without its random forces (zero there, but drawn and scaled for every disk at every step):
   the same forces and torques in the same arithmetic, so the same trajectory, at a fraction of
   the cost.  It is a numerical tool for settling a packing, not part of the contact model.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(viscous/disk,FixViscousDisk);
// clang-format on
#else

#ifndef LMP_FIX_VISCOUS_DISK_H
#define LMP_FIX_VISCOUS_DISK_H

#include "fix.h"

namespace LAMMPS_NS {

class FixViscousDisk : public Fix {
 public:
  FixViscousDisk(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  void setup(int) override;
  void min_setup(int) override;
  void post_force(int) override;
  void min_post_force(int) override;

 private:
  double tdamp;    // damping time of the translations (time units)
  bool spin;       // damp the spins too (keyword omega)

  template <bool SPIN> void damp();
};

}    // namespace LAMMPS_NS

#endif
#endif
