/* ----------------------------------------------------------------------
   cohesive-disk: pair style cohesive/disk, pair_style and pair_coeff input
   and restart files.
   See pair_cohesive_disk.h and docs/pair_cohesive_disk.rst.
------------------------------------------------------------------------- */

#include "pair_cohesive_disk.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "neighbor.h"

#include <cmath>
#include <cstring>
#include <string>

using namespace LAMMPS_NS;
using namespace CohesiveDisk;

/* ----------------------------------------------------------------------
   pair_style cohesive/disk [radius/max R]; given again after read_restart (the same style
   keeps its coefficients), as the reserve is not stored in restart files
------------------------------------------------------------------------- */

void PairCohesiveDisk::settings(int narg, char **arg)
{
  radius_reserve = 0.0;
  for (int iarg = 0; iarg < narg; iarg += 2) {
    if (strcmp(arg[iarg], "radius/max") != 0)
      error->all(FLERR, "Pair style cohesive/disk: unknown keyword '{}' (expected radius/max)",
                 arg[iarg]);
    if (iarg + 1 >= narg)
      error->all(FLERR, "Pair style cohesive/disk: keyword 'radius/max' needs a value");
    radius_reserve = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
    if (!(radius_reserve > 0.0) || !std::isfinite(radius_reserve))
      error->all(FLERR, "Pair style cohesive/disk: radius/max must be > 0, got {}", radius_reserve);
  }
}

// the pair_coeff keywords, optional ones in brackets: "kn kt zeta mu f0 d0 [kr mur]"
std::string PairCohesiveDisk::keyword_list()
{
  std::string required, optional;
  for (const CoefficientDeclaration &d : COEFFICIENTS)
    ((d.required ? required : optional) += d.name) += " ";
  required.pop_back();
  if (!optional.empty()) {
    optional.pop_back();
    required += " [" + optional + "]";
  }
  return required;
}

/* ----------------------------------------------------------------------
   pair_coeff I J kn V kt V zeta V mu V f0 V d0 V [kr V mur V]
------------------------------------------------------------------------- */

void PairCohesiveDisk::coeff(int narg, char **arg)
{
  if (narg < 2) utils::missing_cmd_args(FLERR, "pair_coeff cohesive/disk", error);
  if (!allocated) allocate();

  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);

  double value[NCOEFF] = {0.0};
  bool given[NCOEFF] = {false};
  for (int iarg = 2; iarg < narg; iarg += 2) {
    int which = -1;
    for (int m = 0; m < NCOEFF; m++)
      if (strcmp(arg[iarg], COEFFICIENTS[m].name) == 0) which = m;
    if (which < 0)
      error->all(FLERR, "Pair cohesive/disk: unknown pair_coeff keyword '{}' (expected {})",
                 arg[iarg], keyword_list());
    if (iarg + 1 >= narg)
      error->all(FLERR, "Pair cohesive/disk: pair_coeff keyword '{}' needs a value", arg[iarg]);
    if (given[which])
      error->all(FLERR, "Pair cohesive/disk: pair_coeff keyword '{}' given twice", arg[iarg]);
    value[which] = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
    given[which] = true;
    if (!std::isfinite(value[which]) || value[which] < 0.0)
      error->all(FLERR, "Pair cohesive/disk: {} must be >= 0, got {}", arg[iarg], value[which]);
  }
  for (int m = 0; m < NCOEFF; m++) {
    const CoefficientDeclaration &d = COEFFICIENTS[m];
    if (d.required && !given[m])
      error->all(FLERR, "Pair cohesive/disk: pair_coeff keyword '{}' is required", d.name);
    if (d.given_with > m && given[m] != given[d.given_with])
      error->all(FLERR, "Pair cohesive/disk: {} and {} go together: '{}' is missing", d.name,
                 COEFFICIENTS[d.given_with].name,
                 given[m] ? COEFFICIENTS[d.given_with].name : d.name);
  }
  for (int m = 0; m < NCOEFF; m++)
    if (COEFFICIENTS[m].positive && value[m] <= 0.0)
      error->all(FLERR, "Pair cohesive/disk: {} must be > 0, got {}", COEFFICIENTS[m].name,
                 value[m]);
  for (const FeatureDeclaration &f : FEATURES)
    if (f.needed_coefficient >= 0 && value[f.switch_coefficient] > 0.0 &&
        value[f.needed_coefficient] <= 0.0)
      error->all(FLERR, "Pair cohesive/disk: {} {} > 0 needs {} > 0, got {} {}",
                 COEFFICIENTS[f.switch_coefficient].name, value[f.switch_coefficient],
                 f.needed_description, COEFFICIENTS[f.needed_coefficient].name,
                 value[f.needed_coefficient]);

  int count = 0;
  for (int i = ilo; i <= ihi; i++)
    for (int j = MAX(jlo, i); j <= jhi; j++) {
      for (int m = 0; m < NCOEFF; m++)
        input[m][i][j] = value[m];
      setflag[i][j] = 1;
      count++;
    }
  if (count == 0) error->all(FLERR, "Incorrect args for pair coefficients");
}

/* ---------------------------------------------------------------------- */

void PairCohesiveDisk::write_restart(FILE *fp)
{
  if (history_would_be_lost())
    error->one(FLERR,
               "Pair cohesive/disk: write_restart would write the contact history as zeros: fix "
               "NEIGH_HISTORY packs it from the pair's neighbor list, which is empty until the "
               "next build (no run since read_restart, or the lists were re-created since the "
               "last run because a compute or fix with a list of its own, e.g. compute "
               "pair/local, was added or deleted); do 'run 0 post no' right before write_restart");
  if (history_in_contacts && neighbor->ago > 0)
    error->one(FLERR,
               "Pair cohesive/disk: write_restart {} steps after the last neighbor list build "
               "would hand the contact history of pairs across periodic boundaries or ranks to "
               "the wrong partners (write_restart remaps the atoms and rebuilds the ghosts, then "
               "fix NEIGH_HISTORY packs the history from the list built before); do 'run 0 post "
               "no' right before write_restart",
               neighbor->ago);
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      fwrite(&setflag[i][j], sizeof(int), 1, fp);
      if (setflag[i][j])
        for (auto &array : input)
          fwrite(&array[i][j], sizeof(double), 1, fp);
    }
}

void PairCohesiveDisk::read_restart(FILE *fp)
{
  allocate();
  const int me = comm->me;
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      if (me == 0) utils::sfread(FLERR, &setflag[i][j], sizeof(int), 1, fp, nullptr, error);
      MPI_Bcast(&setflag[i][j], 1, MPI_INT, 0, world);
      if (setflag[i][j])
        for (auto &array : input) {
          if (me == 0) utils::sfread(FLERR, &array[i][j], sizeof(double), 1, fp, nullptr, error);
          MPI_Bcast(&array[i][j], 1, MPI_DOUBLE, 0, world);
        }
    }
}
