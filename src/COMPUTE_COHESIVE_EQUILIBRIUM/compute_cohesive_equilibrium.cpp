/* ----------------------------------------------------------------------
   cohesive-disk: compute cohesive/equilibrium, the paper's equilibrium criterion.

   compute ID group cohesive/equilibrium [f1 F1] [length A] [baro FIXID]
                                         [rattlers include|exclude] [tolerance T]

   vector [1..4] = max_i |F_i|/F1, max_i |Gamma_i|/(F1 a), |P_I - P_M|/(F1/a),
   kinetic energy per disk/(F1 a); [5], [6] = the units F1 and a used; [7] = the number of
   contact-free disks left out (rattlers exclude, else 0); scalar = 1 when all four are below
   the paper's tolerances (section II.D), else 0. P_I and P_M are the imposed and measured mean
   stresses of the fix pr/baro named by `baro` (0 without it). F1 = max(F0, P_I a) unless given.
   A NaN in a disk's force, torque, velocity or spin, or in the pressure, makes its element NaN,
   which fails the criterion (a NaN compares false with everything); rattlers exclude leaves
   out no disk with such a value.
   tolerance T replaces the paper's 1e-4 of the force, moment and stress criteria by T and its
   5e-8 of the kinetic energy by 5e-8 (T/1e-4)^2 (an energy goes as a force squared).
------------------------------------------------------------------------- */

#include "compute_cohesive_equilibrium.h"

#include "cohesive_disk_citation.h"
#include "interaction_range.h"

#include "atom.h"
#include "citeme.h"
#include "comm.h"
#include "error.h"
#include "fix.h"
#include "force.h"
#include "group.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "pair.h"
#include "update.h"
#include "utils.h"

#include <algorithm>
#include <cmath>
#include <limits>

using namespace LAMMPS_NS;

// the largest of two values, NaN if either is NaN (std::max(largest, NaN) keeps largest)
static double max_or_nan(double largest, double value)
{
  return (std::isnan(value) || value > largest) ? value : largest;
}

/* ---------------------------------------------------------------------- */

ComputeCohesiveEquilibrium::ComputeCohesiveEquilibrium(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), force_unit(0.0), length_unit(0.0), baro(nullptr),
    exclude_rattlers(false), list(nullptr), range(nullptr), nmax(0), in_contact(nullptr)
{
  if (lmp->citeme) lmp->citeme->add(CohesiveDisk::CITATION);
  for (int k = 0; k < NCRITERIA; k++) tolerance[k] = TOLERANCE[k];
  int iarg = 3;
  while (iarg < narg) {
    const std::string keyword = arg[iarg];
    if (keyword != "f1" && keyword != "length" && keyword != "baro" && keyword != "rattlers" &&
        keyword != "tolerance")
      error->all(FLERR,
                 "compute cohesive/equilibrium: unknown keyword '{}' (expected f1, length, baro, "
                 "rattlers or tolerance)",
                 keyword);
    if (iarg + 1 >= narg)
      error->all(FLERR, "compute cohesive/equilibrium: keyword '{}' needs a value", keyword);
    if (keyword == "baro") {
      baro_id = arg[iarg + 1];
    } else if (keyword == "rattlers") {
      const std::string choice = arg[iarg + 1];
      if (choice != "include" && choice != "exclude")
        error->all(FLERR,
                   "compute cohesive/equilibrium: rattlers must be 'include' or 'exclude', got "
                   "'{}'",
                   choice);
      exclude_rattlers = choice == "exclude";
    } else {
      const double value = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (value <= 0.0)
        error->all(FLERR, "compute cohesive/equilibrium: {} must be > 0, got {}", keyword, value);
      if (keyword == "tolerance") {
        const double scale = value / TOLERANCE[0];
        for (int k = 0; k < NCRITERIA - 1; k++) tolerance[k] = TOLERANCE[k] * scale;
        tolerance[NCRITERIA - 1] = TOLERANCE[NCRITERIA - 1] * scale * scale;
      } else {
        (keyword == "f1" ? force_unit : length_unit) = value;
      }
    }
    iarg += 2;
  }

  scalar_flag = vector_flag = 1;
  size_vector = NCRITERIA + 3;
  extscalar = extvector = 0;
  vector = new double[size_vector];
}

/* ---------------------------------------------------------------------- */

ComputeCohesiveEquilibrium::~ComputeCohesiveEquilibrium()
{
  delete[] vector;
  memory->destroy(range);
  memory->destroy(in_contact);
}

/* ---------------------------------------------------------------------- */

void ComputeCohesiveEquilibrium::init()
{
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR,
               "compute cohesive/equilibrium requires atom_style sphere (radius, rmass, "
               "omega, torque)");
  if (group->count(igroup) == 0)
    error->all(FLERR,
               "compute cohesive/equilibrium: group '{}' is empty: it has no equilibrium to judge",
               group->names[igroup]);
  baro = nullptr;
  if (!baro_id.empty()) {
    baro = modify->get_fix_by_id(baro_id);
    int dim = -1;
    if (!baro || !baro->extract("pressure", dim))
      error->all(FLERR, "compute cohesive/equilibrium: baro '{}' is not a fix pr/baro", baro_id);
  }
  if (force_unit <= 0.0 && pair_force_unit() < 0.0)
    error->all(FLERR, "compute cohesive/equilibrium: no f1 given and the pair style has no f0");
  warn_about_damping_fixes();

  if (exclude_rattlers) {
    if (!force->pair)
      error->all(FLERR, "compute cohesive/equilibrium: rattlers exclude needs a pair style");
    // a size list holds the pairs closer than R_i + R_j + skin, and pair cohesive/disk
    // requires skin > d0: every pair within the interaction range is listed
    neighbor->add_request(this,
                          NeighConst::REQ_FULL | NeighConst::REQ_SIZE | NeighConst::REQ_OCCASIONAL);
  }
}

/* ---------------------------------------------------------------------- */

void ComputeCohesiveEquilibrium::init_list(int /*id*/, NeighList *ptr)
{
  list = ptr;
}

/* ----------------------------------------------------------------------
   the criterion reads the per-atom force and torque, which include what damping fixes add:
   a disk creeping under a damping looks balanced while its contact forces are not
------------------------------------------------------------------------- */

void ComputeCohesiveEquilibrium::warn_about_damping_fixes() const
{
  if (comm->me != 0) return;
  for (const auto &fix : modify->get_fix_list())
    if (utils::strmatch(fix->style, "^viscous") || utils::strmatch(fix->style, "^langevin") ||
        utils::strmatch(fix->style, "^damping"))
      error->warning(FLERR,
                     "compute cohesive/equilibrium: fix {} (style {}) adds forces that the "
                     "criterion counts; a state is equilibrated only when it holds without them",
                     fix->id, fix->style);
}

/* ----------------------------------------------------------------------
   F0 = the largest f0 of the pair style over type pairs, -1 if it has none
------------------------------------------------------------------------- */

double ComputeCohesiveEquilibrium::pair_force_unit() const
{
  if (!force->pair) return -1.0;
  int dim = -1;
  auto f0 = static_cast<double **>(force->pair->extract("f0", dim));
  if (!f0 || dim != 2) return -1.0;
  double largest = 0.0;
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) largest = std::max(largest, f0[i][j]);
  return largest;
}

/* ----------------------------------------------------------------------
   in_contact[i] = 1 when local disk i has a neighbour (any group) at a gap
   h = r - R_i - R_j below the interaction range, the pair style's own test for a force
------------------------------------------------------------------------- */

void ComputeCohesiveEquilibrium::find_contacts()
{
  if (atom->nmax > nmax) {
    memory->destroy(in_contact);
    nmax = atom->nmax;
    memory->create(in_contact, nmax, "cohesive/equilibrium:in_contact");
  }
  if (!range)
    memory->create(range, atom->ntypes + 1, atom->ntypes + 1, "cohesive/equilibrium:range");
  CohesiveDisk::read_interaction_range(force->pair, atom->ntypes, range);    // follows fix adapt
  neighbor->build_one(list);

  double **x = atom->x;
  const double *radius = atom->radius;
  const int *type = atom->type;
  for (int i = 0; i < atom->nlocal; i++) in_contact[i] = 0;
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const int *jlist = list->firstneigh[i];
    for (int jj = 0; jj < list->numneigh[i] && !in_contact[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const double dx = x[j][0] - x[i][0];
      const double dy = x[j][1] - x[i][1];
      const double cut = radius[i] + radius[j] + range[type[i]][type[j]];
      if (dx * dx + dy * dy < cut * cut) in_contact[i] = 1;
    }
  }
}

/* ---------------------------------------------------------------------- */

void ComputeCohesiveEquilibrium::compute_vector()
{
  invoked_vector = update->ntimestep;

  double **f = atom->f;
  double **v = atom->v;
  double **omega = atom->omega;
  double **torque = atom->torque;
  const double *radius = atom->radius;
  const double *rmass = atom->rmass;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;

  if (exclude_rattlers) find_contacts();

  // largest |F_i|, |Gamma_i| and diameter; kinetic energy and number of the disks judged, the
  // number left out as contact-free; and whether a NaN hid in a force or a torque (MPI_MAX
  // need not keep a NaN: it is counted instead)
  double local_max[3] = {0.0, 0.0, 0.0};
  double local_sum[5] = {0.0, 0.0, 0.0, 0.0, 0.0};
  for (int i = 0; i < nlocal; i++) {
    local_max[2] = std::max(local_max[2], 2.0 * radius[i]);
    if (!(mask[i] & groupbit)) continue;
    const double net_force = std::sqrt(f[i][0] * f[i][0] + f[i][1] * f[i][1]);
    const double net_moment = std::fabs(torque[i][2]);
    const double disk_inertia = 0.5 * rmass[i] * radius[i] * radius[i];    // m d^2/8
    const double kinetic = 0.5 * rmass[i] * (v[i][0] * v[i][0] + v[i][1] * v[i][1]) +
        0.5 * disk_inertia * omega[i][2] * omega[i][2];
    // a contact-free disk is left out only while its values are numbers: a non-finite one
    // anywhere in the group (a disk gone wrong, contacts or not) fails the criterion
    const bool finite =
        std::isfinite(net_force) && std::isfinite(net_moment) && std::isfinite(kinetic);
    if (exclude_rattlers && !in_contact[i] && finite) {
      local_sum[2] += 1.0;
      continue;
    }
    local_max[0] = max_or_nan(local_max[0], net_force);
    local_max[1] = max_or_nan(local_max[1], net_moment);
    local_sum[0] += kinetic;
    local_sum[1] += 1.0;
  }
  local_sum[3] = std::isnan(local_max[0]) ? 1.0 : 0.0;
  local_sum[4] = std::isnan(local_max[1]) ? 1.0 : 0.0;
  double largest[3], sum[5];
  MPI_Allreduce(local_max, largest, 3, MPI_DOUBLE, MPI_MAX, world);
  MPI_Allreduce(local_sum, sum, 5, MPI_DOUBLE, MPI_SUM, world);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (sum[3] > 0.0) largest[0] = nan;
  if (sum[4] > 0.0) largest[1] = nan;

  int dim;
  const double nktv2p = force->nktv2p;    // 2D stress in pressure units -> force per length
  const double imposed = baro ? *static_cast<double *>(baro->extract("pressure", dim)) : 0.0;
  const double measured = baro ? *static_cast<double *>(baro->extract("measured_pressure", dim))
                               : 0.0;
  const double a = length_unit > 0.0 ? length_unit : largest[2];
  const double F1 = force_unit > 0.0 ? force_unit
                                     : std::max(pair_force_unit(), std::fabs(imposed) * a / nktv2p);
  if (!(F1 > 0.0) || !(a > 0.0))
    error->all(FLERR,
               "compute cohesive/equilibrium: the force unit F1 = max(F0, P a) = {} and the length "
               "a = {} must be > 0: give f1 (and length)",
               F1, a);

  // a NaN sum (a NaN velocity or spin) and a NaN measured stress stay NaN on their own;
  // with every disk of the group left out there is no kinetic energy per disk: NaN too
  vector[0] = largest[0] / F1;
  vector[1] = largest[1] / (F1 * a);
  vector[2] = std::fabs(imposed - measured) / nktv2p / (F1 / a);
  vector[3] = sum[1] > 0.0 ? force->mvv2e * sum[0] / sum[1] / (F1 * a) : nan;
  vector[4] = F1;
  vector[5] = a;
  vector[6] = sum[2];
}

/* ----------------------------------------------------------------------
   1 when every criterion holds, else 0
------------------------------------------------------------------------- */

double ComputeCohesiveEquilibrium::compute_scalar()
{
  invoked_scalar = update->ntimestep;
  if (invoked_vector != update->ntimestep) compute_vector();
  scalar = 1.0;
  for (int k = 0; k < NCRITERIA; k++)
    if (!(vector[k] < tolerance[k])) scalar = 0.0;
  return scalar;
}
