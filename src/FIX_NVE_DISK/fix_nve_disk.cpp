/* ----------------------------------------------------------------------
   cohesive-disk: fix nve/disk, velocity-Verlet integration of 2D disks.

   fix ID group nve/disk

   Per disk, in one pass per half step (initial_integrate: kick and drift; final_integrate:
   kick), with I = m R^2/2:
     v += dt/2 F/m,  x += dt v  (in the plane),  omega_z += dt/2 Gamma_z/I,
   and the planar constraint that fix enforce2d applies: v_z = omega_x = omega_y = 0 in both
   passes, F_z = Gamma_x = Gamma_y = 0 once the step's forces are used (and at setup).  The
   arithmetic is that of fix nve/sphere disc (same operations in the same order), so with the
   out-of-plane components at zero the trajectory is the same bit for bit; the factors dt/2 / m
   and dt/2 / I are those divisions, memoised per disk (kick_factors.h).

   With fix pr/baro defined right after it (deforming_cell.h), the cell's remap of the positions
   is applied in the same pass as the drift and the kinetic sums of the cell's stress are taken
   in the second half kick: one pass over the disks per half step for both fixes.
------------------------------------------------------------------------- */

#include "fix_nve_disk.h"

#include "cohesive_disk_hot.h"
#include "deforming_cell.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "modify.h"
#include "update.h"

using namespace LAMMPS_NS;
using namespace FixConst;

// moment of inertia of a homogeneous disk about its axis, in units of m R^2
static constexpr double DISK_INERTIA = 0.5;

/* ---------------------------------------------------------------------- */

FixNVEDisk::FixNVEDisk(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), dtv(0.0), dtf(0.0), cell(nullptr), avx2(CohesiveDisk::use_avx2())
{
  if (narg > 3) error->all(FLERR, "Fix nve/disk takes no arguments, got '{}'", arg[3]);
  if (comm->me == 0) utils::logmesg(lmp, "Fix nve/disk: {} passes\n", avx2 ? "AVX2" : "portable");
  if (domain->dimension != 2)
    error->all(FLERR, "Fix nve/disk requires 'dimension 2' (it integrates disks in the plane)");
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR, "Fix nve/disk requires atom attributes radius, rmass, omega and torque "
                      "(atom_style sphere)");
  dynamic_group_allow = 1;
  time_integrate = 1;
}

/* ---------------------------------------------------------------------- */

int FixNVEDisk::setmask()
{
  return INITIAL_INTEGRATE | FINAL_INTEGRATE | MIN_POST_FORCE;
}

/* ---------------------------------------------------------------------- */

void FixNVEDisk::init()
{
  reset_dt();
  cell = find_cell();
  const double *radius = atom->radius;
  const int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++)
    if ((mask[i] & groupbit) && !(radius[i] > 0.0))
      error->one(FLERR,
                 "Fix nve/disk: atom {} has radius {}: every disk of the group needs a radius > 0 "
                 "(its moment of inertia is m R^2/2)",
                 atom->tag[i], radius[i]);
}

/* ----------------------------------------------------------------------
   the cell fix to fold in: the first fix after this one that acts in initial_integrate and the
   first that acts in final_integrate must both be it (nothing in between moves or reads the
   disks), this fix must integrate every disk (the cell remaps them all), and the cell agrees
------------------------------------------------------------------------- */

CohesiveDisk::DeformingCell *FixNVEDisk::find_cell() const
{
  if (igroup != 0) return nullptr;
  const auto &fixes = modify->get_fix_list();
  Fix *next_initial = nullptr, *next_final = nullptr;
  bool after_this = false;
  for (std::size_t k = 0; k < fixes.size(); k++) {
    if (fixes[k] == this) {
      after_this = true;
      continue;
    }
    if (!after_this) continue;
    if (!next_initial && (modify->fmask[k] & INITIAL_INTEGRATE)) next_initial = fixes[k];
    if (!next_final && (modify->fmask[k] & FINAL_INTEGRATE)) next_final = fixes[k];
  }
  auto *candidate = dynamic_cast<CohesiveDisk::DeformingCell *>(next_initial);
  if (!candidate || next_final != next_initial || !candidate->foldable()) return nullptr;
  return candidate;
}

void FixNVEDisk::reset_dt()
{
  dtv = update->dt;
  dtf = 0.5 * update->dt * force->ftm2v;
  kick_factors.reset(dtf, DISK_INERTIA);
}

/* ----------------------------------------------------------------------
   the planar constraint before the first step (and before a minimization), as enforce2d's
   setup: the out-of-plane components of this step's forces and velocities are zero
------------------------------------------------------------------------- */

void FixNVEDisk::setup(int /*vflag*/)
{
  pass<Stage::constrain, false>();
}

void FixNVEDisk::min_setup(int /*vflag*/)
{
  pass<Stage::constrain, false>();
}

void FixNVEDisk::min_post_force(int /*vflag*/)
{
  pass<Stage::constrain, false>();
}

/* ---------------------------------------------------------------------- */

void FixNVEDisk::initial_integrate(int /*vflag*/)
{
  if (cell)
    pass<Stage::kick_drift, true>();
  else
    pass<Stage::kick_drift, false>();
}

void FixNVEDisk::final_integrate()
{
  if (cell)
    pass<Stage::kick, true>();
  else
    pass<Stage::kick, false>();
}

/* ----------------------------------------------------------------------
   one pass over the disks of the group: kick_drift (first half kick and the drift of the
   positions), kick (second half kick), constrain (the planar constraint only); FOLD: with the
   cell's remap after the drift and its kinetic sums after the second half kick
------------------------------------------------------------------------- */

template <FixNVEDisk::Stage S, bool FOLD> void FixNVEDisk::pass()
{
  if constexpr (CohesiveDisk::AVX2_VARIANT)
    if (avx2) return advance_avx2<S, FOLD>();
  advance_portable<S, FOLD>();
}

template <FixNVEDisk::Stage S, bool FOLD> void FixNVEDisk::advance_portable()
{
  advance<S, FOLD>();
}

template <FixNVEDisk::Stage S, bool FOLD> COHESIVE_DISK_AVX2 void FixNVEDisk::advance_avx2()
{
  advance<S, FOLD>();
}

template <FixNVEDisk::Stage S, bool FOLD> COHESIVE_DISK_BODY void FixNVEDisk::advance()
{
  const int nlocal = (igroup == atom->firstgroup) ? atom->nfirst : atom->nlocal;
  CohesiveDisk::CellRemap remap{};
  if constexpr (FOLD && S == Stage::kick_drift) remap = cell->advance_cell();
  // m v_x^2, m v_y^2 in the order fix pr/baro sums them, in registers (an array whose address
  // goes to the cell would make each addition wait for the previous one's store)
  double kinetic_x = 0.0, kinetic_y = 0.0;
  if (nlocal > 0) {
    // the per-atom vectors as the contiguous blocks LAMMPS allocates them in (memory->create),
    // three components per atom: no row pointers to load
    double *const x = atom->x[0];
    double *const v = atom->v[0];
    double *const f = atom->f[0];
    double *const omega = atom->omega[0];
    double *const torque = atom->torque[0];
    const double *const radius = atom->radius;
    const double *const rmass = atom->rmass;
    const int *const mask = atom->mask;
    const double dt = dtv;
    const auto factors = kick_factors.table(S == Stage::constrain ? 0 : nlocal);

    // each disk's values go through locals, so nothing is stored and loaded back
    for (int i = 0; i < nlocal; i++) {
      if (!(mask[i] & groupbit)) continue;
      const int k = 3 * i;
      v[k + 2] = 0.0;
      omega[k] = omega[k + 1] = 0.0;
      if constexpr (S != Stage::kick_drift) {
        // the step's forces are used up from here: outputs see them in the plane
        f[k + 2] = 0.0;
        torque[k] = torque[k + 1] = 0.0;
      }
      if constexpr (S == Stage::constrain) continue;
      const auto &kick = factors.of(i, rmass[i], radius[i]);
      const double velocity[2] = {v[k] + kick.translation * f[k],
                                  v[k + 1] + kick.translation * f[k + 1]};
      v[k] = velocity[0];
      v[k + 1] = velocity[1];
      if constexpr (S == Stage::kick_drift) {
        double position[2] = {x[k] + dt * velocity[0], x[k + 1] + dt * velocity[1]};
        if constexpr (FOLD) remap.apply(position);
        x[k] = position[0];
        x[k + 1] = position[1];
      }
      if constexpr (FOLD && S == Stage::kick) {
        kinetic_x += rmass[i] * velocity[0] * velocity[0];
        kinetic_y += rmass[i] * velocity[1] * velocity[1];
      }
      omega[k + 2] += kick.rotation * torque[k + 2];
    }
  }
  if constexpr (FOLD && S == Stage::kick) {
    const double kinetic[2] = {kinetic_x, kinetic_y};
    cell->take_kinetic_sums(kinetic);
  }
}
