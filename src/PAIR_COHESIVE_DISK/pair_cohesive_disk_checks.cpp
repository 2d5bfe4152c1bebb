/* ----------------------------------------------------------------------
   cohesive-disk: pair style cohesive/disk, checks of the input, the state
   and the numerics (errors and warnings).
   See pair_cohesive_disk.h and docs/pair_cohesive_disk.rst.
------------------------------------------------------------------------- */

#include "pair_cohesive_disk.h"

#include "verlet_stability.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_neigh_history.h"
#include "fix_nh_sphere.h"
#include "fix_nve_sphere.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"

#include <cmath>
#include <limits>

using namespace LAMMPS_NS;
using namespace CohesiveDisk;

// The moment-of-inertia prefactor (0.4 sphere, 0.5 disc) that LAMMPS's sphere integrators keep
// protected: read through a derived class, which may name the protected member.
template <class Integrator> struct InertiaPrefactor : Integrator {
  static double of(const Integrator *fix) { return fix->*(&InertiaPrefactor::inertia); }
};

/* ----------------------------------------------------------------------
   the disks of the list have radii > 0 within the radius the cutoffs were built for
   (init_style(): maxrad): checked when the list was built and, while a fix adapt may change
   radii, on every step.  The size lists take the pairs closer than radius sum + skin when they
   are built, but the bins, stencils and ghosts cover only the cutoff of init_one(): a disk
   larger than that would miss contacts silently.  Radii that grow between two builds are not
   seen by the neighbor list's displacement check: warned about once per run.
------------------------------------------------------------------------- */

void PairCohesiveDisk::check_radii()
{
  const double *radius = atom->radius;
  const int *type = atom->type;
  const int inum = list->inum;
  const int *ilist = list->ilist;
  const bool built = neighbor->ago == 0;
  if (built && masses_may_change) radius_at_build.assign(atom->nlocal, 0.0);
  double growth = 0.0;
  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const double r = radius[i];
    if (!(r > 0.0))
      error->one(FLERR, "Pair cohesive/disk: disk {} has radius {} on step {}: radii must be > 0",
                 atom->tag[i], r, update->ntimestep);
    if (r > maxrad[type[i]])
      error->one(FLERR,
                 "Pair cohesive/disk: disk {} of type {} has radius {} on step {}, larger than "
                 "the largest radius {} the neighbor cutoffs were built for, so its contacts "
                 "would be missed; reserve the largest radius the disks will reach with "
                 "'pair_style cohesive/disk radius/max R'",
                 atom->tag[i], type[i], r, update->ntimestep, maxrad[type[i]]);
    if (!masses_may_change) continue;
    if (built)
      radius_at_build[i] = r;
    else
      growth = MAX(growth, r - radius_at_build[i]);
  }
  if (growth > 0.0 && !warned_about_growth && (neighbor->dist_check || neighbor->every > 1)) {
    warned_about_growth = true;
    error->warning(FLERR,
                   "Pair cohesive/disk: disk radii grew by up to {} in the {} steps since the "
                   "neighbor lists were built; LAMMPS rebuilds them on displacements only, so "
                   "pairs that close by more than the skin {} minus the growth are missed: use "
                   "'neigh_modify every 1 delay 0 check no' while diameters grow",
                   growth, neighbor->ago, neighbor->skin);
  }
}

/* ----------------------------------------------------------------------
   two disks at the same place (or a non-finite position) have no normal: stop at once, naming
   them, rather than let a NaN spread through the forces
------------------------------------------------------------------------- */

void PairCohesiveDisk::singular_pair(int i, int j, double rsq) const
{
  error->one(FLERR,
             "Pair cohesive/disk: disks {} and {} are at distance {} on step {} (coincident "
             "centres or non-finite positions): the contact normal is undefined",
             atom->tag[i], atom->tag[j], std::sqrt(rsq), update->ntimestep);
}

/* ----------------------------------------------------------------------
   size lists hold the pairs closer than radius sum + skin when built: a pair beyond that closes
   by less than the skin before the next rebuild (each disk moves < skin/2), so it is seen only
   if it has not reached d0 by then.  Measured (studies/stability_map, D0 = 0.1 a): skin 2 D0
   broke energy conservation 15 times more than skin 5 D0 or 10 D0, which agree.
------------------------------------------------------------------------- */

void PairCohesiveDisk::warn_about_skin() const
{
  double range = 0.0;
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++)
      if (setflag[i][j] && input[F0][i][j] > 0.0) range = MAX(range, input[D0][i][j]);
  if (range > 0.0 && neighbor->skin < 5.0 * range && comm->me == 0)
    error->warning(FLERR,
                   "Pair cohesive/disk: the neighbor skin {} is less than 5 times the attraction "
                   "range d0 {}: pairs that close faster than skin - d0 between list rebuilds "
                   "miss their attraction",
                   neighbor->skin, range);
}

/* ----------------------------------------------------------------------
   the disks' spins must be integrated with the disk inertia m R^2/2: fix nve/sphere (and
   nvt/nph/npt/sphere) default to the sphere's 2/5 unless given 'disc'
------------------------------------------------------------------------- */

void PairCohesiveDisk::warn_about_sphere_inertia() const
{
  if (comm->me != 0) return;
  for (const auto &fix : modify->get_fix_list()) {
    double prefactor = 0.5;
    if (auto *nve = dynamic_cast<FixNVESphere *>(fix))
      prefactor = InertiaPrefactor<FixNVESphere>::of(nve);
    else if (auto *nh = dynamic_cast<FixNHSphere *>(fix))
      prefactor = InertiaPrefactor<FixNHSphere>::of(nh);
    if (prefactor != 0.5)
      error->warning(FLERR,
                     "Pair cohesive/disk: fix {} ({}) integrates the spins with the moment of "
                     "inertia of spheres, {} m R^2; disks have m R^2/2: add the keyword 'disc'",
                     fix->id, fix->style, prefactor);
  }
}

/* ----------------------------------------------------------------------
   the time step must resolve the fastest oscillation of the lightest disks under every
   stiffness of the law (normal, tangential, rolling: contact_law.h shortest_period())
------------------------------------------------------------------------- */

void PairCohesiveDisk::warn_about_time_step() const
{
  // the lightest disk and the smallest m R^2 (its inertia is m R^2 / 2)
  double local[2] = {std::numeric_limits<double>::max(), std::numeric_limits<double>::max()};
  for (int i = 0; i < atom->nlocal; i++) {
    local[0] = MIN(local[0], atom->rmass[i]);
    local[1] = MIN(local[1], atom->rmass[i] * atom->radius[i] * atom->radius[i]);
  }
  double lightest[2];
  MPI_Allreduce(local, lightest, 2, MPI_DOUBLE, MPI_MIN, world);
  if (!(lightest[0] < std::numeric_limits<double>::max()) || !(lightest[1] > 0.0)) return;
  const double mass = lightest[0], radius = std::sqrt(lightest[1] / lightest[0]);

  double period = std::numeric_limits<double>::max();
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++)
      if (setflag[i][j])
        period = MIN(period, shortest_period(input_coefficients(i, j), mass, mass, radius, radius));
  if (update->dt > period / 10.0 && comm->me == 0)
    error->warning(FLERR,
                   "Pair cohesive/disk: timestep {} exceeds 1/10 of the shortest period of the "
                   "law {:.6g} (normal, tangential and rolling stiffnesses on the lightest disks)",
                   update->dt, period);
  if (comm->me == 0) warn_about_damping(mass);
}

/* ----------------------------------------------------------------------
   the viscous force is explicit (half-step velocities): on a contact of the lightest disks,
   m_eff = m/2, omega = sqrt(K_N/m_eff), velocity Verlet is stable only while
   omega dt < 2/(zeta + sqrt(1 + zeta^2)) (verlet_stability.h)
------------------------------------------------------------------------- */

void PairCohesiveDisk::warn_about_damping(double lightest_mass) const
{
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      if (!setflag[i][j] || !(input[ZETA][i][j] > 0.0)) continue;
      const double zeta = input[ZETA][i][j];
      const double omega = std::sqrt(input[KN][i][j] / (0.5 * lightest_mass));
      const double bound = stable_damped_step(zeta);
      if (omega * update->dt >= bound)
        error->warning(FLERR,
                       "Pair cohesive/disk: zeta {} of types {} {} makes velocity Verlet "
                       "unstable: on a contact of the lightest disks omega dt = {:.6g} is not "
                       "below 2/(zeta + sqrt(1 + zeta^2)) = {:.6g}; use a timestep below {:.6g}",
                       zeta, i, j, omega * update->dt, bound, bound / omega);
    }
}

/* ----------------------------------------------------------------------
   true when LAMMPS's write_restart is about to wipe the contact history of this rank: called
   before FixNeighHistory::write_restart(), which re-packs the per-atom partner arrays from
   pair->list (pre_exchange()).  After the lists were re-created (Neighbor::init() when the set
   of requests changed) that list is new and empty (inum = 0) until the next build, while the
   partner arrays still hold the history stored at the end of the last run (size_restart() > 2
   for an atom with partners).
------------------------------------------------------------------------- */

bool PairCohesiveDisk::history_would_be_lost() const
{
  if (!fix_history || !list || list->inum > 0) return false;
  for (int i = 0; i < atom->nlocal; i++)
    if (fix_history->size_restart(i) > 2) return true;
  return false;
}

/* ----------------------------------------------------------------------
   true when a contact of any rank keeps history in the pair's list (touch flags): read by
   write_restart(), which only rank 0 calls, so decided here, in init_style(), which LAMMPS's
   write_restart calls on every rank before it moves any atom
------------------------------------------------------------------------- */

bool PairCohesiveDisk::any_contact_history() const
{
  int local = 0;
  if (fix_history && fix_history->firstflag && list)
    for (int ii = 0; ii < list->inum && !local; ii++) {
      const int i = list->ilist[ii];
      for (int jj = 0; jj < list->numneigh[i] && !local; jj++)
        if (fix_history->firstflag[i][jj]) local = 1;
    }
  int global = 0;
  MPI_Allreduce(&local, &global, 1, MPI_INT, MPI_MAX, world);
  return global != 0;
}
