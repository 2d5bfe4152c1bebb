// Registers the styles of cohesive-disk with a LAMMPS that loads this file by `plugin load`.
// Refuses to register into a LAMMPS of another version than the one it was compiled against:
// a plugin reads LAMMPS's classes directly, so their layout must be the one it was built with.

#include "lammpsplugin.h"

#include "error.h"
#include "force.h"
#include "lammps.h"
#include "utils.h"
#include "version.h"

#include "compute_cohesive_aggregates.h"
#include "compute_cohesive_equilibrium.h"
#include "fix_cohesive_contacts.h"
#include "fix_nve_disk.h"
#include "fix_pr_baro.h"
#include "fix_viscous_disk.h"
#include "pair_cohesive_disk.h"

#include <cstring>

using namespace LAMMPS_NS;

static Pair *pair_cohesive_disk_creator(LAMMPS *lmp)
{
  return new PairCohesiveDisk(lmp);
}

static Fix *fix_pr_baro_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new FixPRBaro(lmp, argc, argv);
}

static Fix *fix_nve_disk_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new FixNVEDisk(lmp, argc, argv);
}

static Fix *fix_viscous_disk_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new FixViscousDisk(lmp, argc, argv);
}

static Fix *fix_cohesive_contacts_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new FixCohesiveContacts(lmp, argc, argv);
}

static Compute *compute_cohesive_aggregates_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new ComputeCohesiveAggregates(lmp, argc, argv);
}

static Compute *compute_cohesive_equilibrium_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new ComputeCohesiveEquilibrium(lmp, argc, argv);
}

extern "C" void lammpsplugin_init(void *lmp_ptr, void *handle, void *regfunc)
{
  auto *lmp = static_cast<LAMMPS *>(lmp_ptr);
  if (std::strcmp(lmp->version, COHESIVE_DISK_EXPECTED_LAMMPS_VERSION) != 0)
    lmp->error->all(FLERR,
                    "cohesive-disk plugin was built for LAMMPS {} but this is LAMMPS {}: "
                    "rebuild the plugin against this LAMMPS",
                    COHESIVE_DISK_EXPECTED_LAMMPS_VERSION, lmp->version);

  // rank 0 only: every rank runs plugin load, and another rank's line reaches mpirun's stdout
  // whenever it is flushed, possibly inside a thermo line of rank 0.  Once per LAMMPS: a second
  // plugin load of this plugin (e.g. an explicit one after LAMMPS_PLUGIN_PATH's autoload)
  // registers nothing, LAMMPS says "Ignoring load ..." for each style, and says enough.
  int me = 0;
  MPI_Comm_rank(lmp->world, &me);
  const bool loaded = lmp->force->pair_map->count("cohesive/disk") > 0;
  if (me == 0 && !loaded)
    utils::logmesg(lmp, "cohesive-disk {} (plugin for LAMMPS {})\n", COHESIVE_DISK_VERSION,
                   lmp->version);

  auto register_style = reinterpret_cast<lammpsplugin_regfunc>(regfunc);
  lammpsplugin_t plugin;
  plugin.version = LAMMPS_VERSION;
  plugin.author = "cohesive-disk developers";
  plugin.handle = handle;

  plugin.style = "pair";
  plugin.name = "cohesive/disk";
  plugin.info = "2D adhesive elastic-frictional disks with rolling resistance";
  plugin.creator.v1 = (lammpsplugin_factory1 *)&pair_cohesive_disk_creator;
  register_style(&plugin, lmp);

  plugin.style = "fix";
  plugin.name = "pr/baro";
  plugin.info = "Parrinello-Rahman-like diagonal stress control of a periodic 2D cell";
  plugin.creator.v2 = (lammpsplugin_factory2 *)&fix_pr_baro_creator;
  register_style(&plugin, lmp);

  plugin.style = "fix";
  plugin.name = "nve/disk";
  plugin.info = "velocity-Verlet integration of 2D disks (disk inertia, planar constraint)";
  plugin.creator.v2 = (lammpsplugin_factory2 *)&fix_nve_disk_creator;
  register_style(&plugin, lmp);

  plugin.name = "viscous/disk";
  plugin.info = "deterministic damping of 2D disks (fix langevin's drag at zero temperature)";
  plugin.creator.v2 = (lammpsplugin_factory2 *)&fix_viscous_disk_creator;
  register_style(&plugin, lmp);

  plugin.name = "cohesive/contacts";
  plugin.info =
      "contact history of a written state (its PREFIX.contacts) set into pair cohesive/disk";
  plugin.creator.v2 = (lammpsplugin_factory2 *)&fix_cohesive_contacts_creator;
  register_style(&plugin, lmp);

  plugin.style = "compute";
  plugin.name = "cohesive/equilibrium";
  plugin.info = "equilibrium criterion of cohesive disk packings (forces, moments, stress, KE)";
  plugin.creator.v2 = (lammpsplugin_factory2 *)&compute_cohesive_equilibrium_creator;
  register_style(&plugin, lmp);

  plugin.name = "cohesive/aggregates";
  plugin.info = "exact number of aggregates: connected components of the interacting pairs";
  plugin.creator.v2 = (lammpsplugin_factory2 *)&compute_cohesive_aggregates_creator;
  register_style(&plugin, lmp);
}
