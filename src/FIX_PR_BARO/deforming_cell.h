/* -*- c++ -*- ----------------------------------------------------------
   cohesive-disk: what a cell-deforming fix (fix pr/baro) lets the particle integrator (fix
   nve/disk) do in its own passes over the disks, so that a step makes one pass per half step:
   the homogeneous remap of the positions after the drift, and the kinetic sums m v_a^2 after
   the second half kick.  Either fix works alone; they fold only when the integrator finds the
   cell fix next to it (no fix in between that moves or reads the disks) and the cell agrees.
------------------------------------------------------------------------- */

#ifndef COHESIVE_DISK_DEFORMING_CELL_H
#define COHESIVE_DISK_DEFORMING_CELL_H

namespace CohesiveDisk {

// One step's remap of a cell that changed its lengths about its centre, x' = lo' + L' (x - lo)/L
// per deformed axis in the plane, with the arithmetic of LAMMPS's x2lamda then lamda2x (so
// the positions are those of fix press/berendsen's remap, bit for bit).
struct CellRemap {
  static constexpr int NAXES = 2;
  bool deformed[NAXES];
  double old_lo[NAXES], old_inverse_length[NAXES];    // before the step
  double lo[NAXES], length[NAXES];                    // after it
  void apply(double *x) const
  {
    for (int a = 0; a < NAXES; a++)
      if (deformed[a]) x[a] = length[a] * (old_inverse_length[a] * (x[a] - old_lo[a])) + lo[a];
  }
};

class DeformingCell {
 public:
  // whether the integrator may fold the remap and the kinetic sums into its passes
  virtual bool foldable() const = 0;
  // the cell's part of initial_integrate, the positions not yet remapped: the integrator
  // applies the returned remap to each disk after its drift (the cell fix then skips its own)
  virtual const CellRemap &advance_cell() = 0;
  // the local sums m v_x^2, m v_y^2 after the second half kick, for this step's stress
  virtual void take_kinetic_sums(const double *local_kinetic) = 0;

 protected:
  ~DeformingCell() = default;    // owned and deleted as the fix it is part of
};

}    // namespace CohesiveDisk

#endif
