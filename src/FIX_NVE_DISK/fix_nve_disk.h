/* -*- c++ -*- ----------------------------------------------------------
   cohesive-disk: fix nve/disk, velocity-Verlet integration of 2D disks in one pass.

   The same trajectory as `fix nve/sphere disc` followed by `fix enforce2d` (positions and
   velocities in the plane, the spin about z with the disk inertia I = m R^2/2, and the
   out-of-plane components held at zero), with one loop over the disks per half step instead of
   the five that the two fixes make between them.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(nve/disk,FixNVEDisk);
// clang-format on
#else

#ifndef LMP_FIX_NVE_DISK_H
#define LMP_FIX_NVE_DISK_H

#include "cohesive_disk_hot.h"
#include "fix.h"
#include "kick_factors.h"

namespace CohesiveDisk {
class DeformingCell;
}

namespace LAMMPS_NS {

class FixNVEDisk : public Fix {
 public:
  FixNVEDisk(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  void setup(int) override;
  void min_setup(int) override;
  void initial_integrate(int) override;
  void final_integrate() override;
  void min_post_force(int) override;
  void reset_dt() override;

 private:
  double dtv, dtf;    // dt, dt/2 in force-to-velocity units
  // the cell fix (fix pr/baro) whose remap and kinetic sums this fix folds into its passes,
  // or null (deforming_cell.h)
  CohesiveDisk::DeformingCell *cell;
  // dt/2 / m and dt/2 / I of each disk, kept while its mass and radius stay (kick_factors.h)
  CohesiveDisk::KickFactors kick_factors;

  // the stages of a step, one loop each: what they advance and which planar constraint they set
  enum class Stage { kick_drift, kick, constrain };
  template <Stage S, bool FOLD> void advance();
  // advance() built for the plugin's target and for AVX2 (cohesive_disk_hot.h), and the one of
  // them this processor runs
  template <Stage S, bool FOLD> void advance_portable();
  template <Stage S, bool FOLD> COHESIVE_DISK_AVX2 void advance_avx2();
  template <Stage S, bool FOLD> void pass();
  bool avx2;
  CohesiveDisk::DeformingCell *find_cell() const;
};

}    // namespace LAMMPS_NS

#endif
#endif
