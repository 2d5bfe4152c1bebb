/* ----------------------------------------------------------------------
   cohesive-disk: fix viscous/disk, deterministic damping of 2D disks.

   fix ID group viscous/disk Tdamp [omega yes|no]

   Per disk of the group, in post_force (and min_post_force):
     F_x += -(m/Tdamp) v_x,  F_y += -(m/Tdamp) v_y,
     Gamma_z += -(10/3)(2/5) m R^2 omega_z / Tdamp     (omega yes, the default)
   i.e. the drag of fix langevin at zero temperature with `omega yes`, whose rotational drag is
   that of a sphere's inertia 2/5 m R^2 scaled by 10/3: a disk's spin (inertia m R^2/2) decays
   at the rate (8/3)/Tdamp, its velocity at 1/Tdamp.  The operations are langevin's, in its
   order, so a run with this fix follows the trajectory of one with `fix langevin 0.0 0.0 Tdamp
   seed omega yes` (the random terms there are zero at T = 0); out-of-plane components are left
   alone (fix nve/disk or fix enforce2d hold them at zero).
------------------------------------------------------------------------- */

#include "fix_viscous_disk.h"

#include "verlet_stability.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "respa.h"
#include "update.h"

#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

// fix langevin's rotational drag: the inertia of a sphere (2/5 m R^2), rescaled by 10/3
static constexpr double LANGEVIN_SPHERE_INERTIA = 0.4;
static constexpr double LANGEVIN_ROTATION_SCALE = 10.0 / 3.0;

/* ---------------------------------------------------------------------- */

FixViscousDisk::FixViscousDisk(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), tdamp(0.0), spin(true)
{
  if (narg < 4) utils::missing_cmd_args(FLERR, "fix viscous/disk", error);
  tdamp = utils::numeric(FLERR, arg[3], false, lmp);
  if (!(tdamp > 0.0))
    error->all(FLERR, "Fix viscous/disk: damping time Tdamp must be > 0, got {}", arg[3]);
  int iarg = 4;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "omega") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix viscous/disk omega", error);
      spin = utils::logical(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else
      error->all(FLERR, "Fix viscous/disk: unknown keyword '{}' (expected: omega)", arg[iarg]);
  }
  if (domain->dimension != 2)
    error->all(FLERR, "Fix viscous/disk requires 'dimension 2' (it damps disks in the plane)");
  if (!atom->rmass_flag || !atom->radius_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR, "Fix viscous/disk requires atom attributes radius, rmass, omega and "
                      "torque (atom_style sphere)");
  dynamic_group_allow = 1;
}

/* ---------------------------------------------------------------------- */

int FixViscousDisk::setmask()
{
  return POST_FORCE | MIN_POST_FORCE;
}

/* ---------------------------------------------------------------------- */

void FixViscousDisk::init()
{
  if (utils::strmatch(update->integrate_style, "^respa"))
    error->all(FLERR, "Fix viscous/disk does not support run_style respa");

  // velocity Verlet takes the drag from half-step velocities: u -> (1 - rate dt) u per step,
  // unstable beyond rate dt = 2 (verlet_stability.h); the spins decay faster, at (8/3)/Tdamp
  const double scale = spin ? LANGEVIN_ROTATION_SCALE * LANGEVIN_SPHERE_INERTIA / 0.5 : 1.0;
  const double rate = scale / tdamp;
  if (rate * update->dt >= CohesiveDisk::STABLE_DRAG_STEP && comm->me == 0)
    error->warning(FLERR,
                   "Fix viscous/disk: the drag rate {:.6g} ({}/Tdamp) times the timestep {} is "
                   "{:.6g}, not below 2, where velocity Verlet's update of a dragged velocity, "
                   "v -> v (1 - rate dt), is unstable; use Tdamp > {:.6g}",
                   rate, spin ? "(8/3) for the spins" : "1", update->dt, rate * update->dt,
                   scale * update->dt / CohesiveDisk::STABLE_DRAG_STEP);
}

/* ---------------------------------------------------------------------- */

void FixViscousDisk::setup(int vflag)
{
  post_force(vflag);
}

/* ---------------------------------------------------------------------- */

void FixViscousDisk::min_setup(int vflag)
{
  post_force(vflag);
}

/* ---------------------------------------------------------------------- */

void FixViscousDisk::post_force(int /*vflag*/)
{
  if (spin)
    damp<true>();
  else
    damp<false>();
}

/* ---------------------------------------------------------------------- */

void FixViscousDisk::min_post_force(int vflag)
{
  post_force(vflag);
}

/* ----------------------------------------------------------------------
   the drag forces (and torques): fix langevin's expressions at T = 0, term by term
------------------------------------------------------------------------- */

template <bool SPIN> void FixViscousDisk::damp()
{
  double **v = atom->v;
  double **f = atom->f;
  double **omega = atom->omega;
  double **torque = atom->torque;
  const double *radius = atom->radius;
  const double *rmass = atom->rmass;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const double ftm2v = force->ftm2v;

  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double gamma = -rmass[i] / tdamp / ftm2v;
    f[i][0] += gamma * v[i][0];
    f[i][1] += gamma * v[i][1];
    if (SPIN && radius[i] > 0.0) {
      const double inertia = LANGEVIN_SPHERE_INERTIA * radius[i] * radius[i] * rmass[i];
      const double gamma_spin = -LANGEVIN_ROTATION_SCALE * inertia / tdamp / ftm2v;
      torque[i][2] += gamma_spin * omega[i][2];
    }
  }
}
