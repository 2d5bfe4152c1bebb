/* ----------------------------------------------------------------------
   cohesive-disk: pair style cohesive/disk, setup, contact history and single().
   See pair_cohesive_disk.h and docs/pair_cohesive_disk.rst.
------------------------------------------------------------------------- */

#include "pair_cohesive_disk.h"

#include "cohesive_disk_citation.h"
#include "list_pair.h"

#include "atom.h"
#include "citeme.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_neigh_history.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace CohesiveDisk;

namespace {
// The pair_coeff values of type pair (i,j), indexed by coefficient (law_declaration.h).
struct TypePairInput {
  double **const *input;
  int i, j;
  double operator[](int m) const { return input[m][i][j]; }
};
}    // namespace

/* ---------------------------------------------------------------------- */

PairCohesiveDisk::PairCohesiveDisk(LAMMPS *lmp) :
    Pair(lmp), radius_reserve(0.0), law_stride(0), features(0), one_law(false), avx2(use_avx2()),
    mass_roots_stale(true), masses_may_change(false), warned_about_growth(false),
    history(history_layout(false, false)), fix_history(nullptr), history_in_contacts(false)
{
  if (lmp->citeme) lmp->citeme->add(CohesiveDisk::CITATION);
  single_enable = 1;
  no_virial_fdotr_compute = 1;
  centroidstressflag = CENTROID_NOTAVAIL;
  finitecutflag = 1;
  single_extra = 7;
  svector = new double[single_extra];
  nondefault_history_transfer = 1;
  for (auto &array : input)
    array = nullptr;

  if (comm->me == 0)
    utils::logmesg(lmp, "Pair cohesive/disk: {} kernels\n", avx2 ? "AVX2" : "portable");

  // placeholder for the history fix, so that the fix keeps its place in the input order
  history_id = "NEIGH_HISTORY_CD" + std::to_string(instance_me);
  modify->add_fix(history_id + "_DUMMY all DUMMY");
}

PairCohesiveDisk::~PairCohesiveDisk()
{
  if (copymode) return;
  delete[] svector;
  if (modify->get_fix_by_id(history_id)) modify->delete_fix(history_id);
  if (modify->get_fix_by_id(history_id + "_DUMMY")) modify->delete_fix(history_id + "_DUMMY");
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    for (auto &array : input)
      memory->destroy(array);
  }
}

/* ----------------------------------------------------------------------
   the damping's sqrt(m_eff) of the pairs of the list, forgotten when the list was built (new,
   deleted or sorted atoms, new ghosts), after an init (set, pair_coeff, read_restart) and on
   every step while a fix adapt may change masses; the force loop computes each one again when
   the pair is first in contact (ListPair::motion())
------------------------------------------------------------------------- */

void PairCohesiveDisk::keep_mass_roots()
{
  if (!(neighbor->ago == 0 || mass_roots_stale || masses_may_change)) return;
  mass_roots.reset(list);
  mass_roots_stale = false;
}

/* ----------------------------------------------------------------------
   Ldot/L along axis a while the cell deforms homogeneously with the positions remapped
   (fix pr/baro, fix deform remap x: domain->h_rate): the affine relative velocity of a pair,
   Ldot/L (x_j - x_i), that the peculiar velocities v_j - v_i lack.  0 when fix deform remaps
   the velocities (remap v: they already carry it).
------------------------------------------------------------------------- */

double PairCohesiveDisk::affine_strain_rate(int a) const
{
  if (domain->deform_vremap) return 0.0;
  return domain->h_rate[a] / domain->h[a];
}

/* ----------------------------------------------------------------------
   a scene pays only for what some type pair switches on
------------------------------------------------------------------------- */

void PairCohesiveDisk::select_features()
{
  features = 0;
  one_law = true;
  // a minimizer moves positions only: forces that depend on velocities (the viscous force)
  // would be stale, so they are left out; history is refused in init_style()
  const bool minimizing = update->whichflag == 2;
  const int n = atom->ntypes;
  for (int i = 1; i <= n; i++)
    for (int j = i; j <= n; j++) {
      features |= features_of(TypePairInput{input, i, j}, minimizing);
      one_law = one_law && same_coefficients(coefficients(i, j), coefficients(1, 1));
    }
  // history that is kept must be kept up to date (touch flags, resets), even while a
  // coefficient is zero (fix adapt may ramp it through zero)
  features |= features_kept_by(history);
  const FeatureSet missing = keeping_history(features) & ~features_kept_by(history);
  if (missing) history_switched_on_late(missing);
}

// a feature whose history was not set up when the history fix was created
void PairCohesiveDisk::history_switched_on_late(FeatureSet missing) const
{
  error->all(FLERR,
             "Pair cohesive/disk: {} was switched on after the contact history was set up "
             "without it; give it a non-zero value before the first run",
             switch_name(first_feature(missing)));
}

/* ---------------------------------------------------------------------- */

void PairCohesiveDisk::allocate()
{
  allocated = 1;
  const int n = atom->ntypes;
  memory->create(setflag, n + 1, n + 1, "pair:setflag");
  memory->create(cutsq, n + 1, n + 1, "pair:cutsq");
  for (auto &array : input)
    memory->create(array, n + 1, n + 1, "pair:coefficient");
  for (int i = 0; i <= n; i++)
    for (int j = 0; j <= n; j++) {
      setflag[i][j] = 0;
      for (auto &array : input)
        array[i][j] = 0.0;
    }
  law_stride = n + 1;
  law.assign((n + 1) * (n + 1), ContactCoefficients());
  maxrad.assign(n + 1, 0.0);
}

/* ---------------------------------------------------------------------- */

void PairCohesiveDisk::init_style()
{
  if (domain->dimension != 2)
    error->all(FLERR, "Pair cohesive/disk requires 'dimension 2' (it models disks in the plane)");
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR, "Pair cohesive/disk requires atom attributes radius, rmass, omega and torque "
                      "(atom_style sphere)");
  if (comm->ghost_velocity == 0)
    error->all(FLERR, "Pair cohesive/disk requires ghost atoms to store velocity: use "
                      "'comm_modify vel yes'");

  // what must be remembered per contact is fixed when the history is first set up; under
  // pair_style hybrid this instance sees only the type pairs given to it (setflag), the others
  // are checked by their own styles
  // before a history fix is created: a new one has no touch flags yet
  history_in_contacts = any_contact_history();

  FeatureSet needed = 0;
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++)
      if (setflag[i][j]) needed |= features_of(TypePairInput{input, i, j}, false);
  const FeatureSet with_history = keeping_history(needed);

  if (update->whichflag == 2 && with_history) {
    const int k = first_feature(with_history);
    error->all(FLERR,
               "Pair cohesive/disk: minimize cannot be used with {} > 0: the {} history is "
               "integrated from velocities, which a minimizer does not have; relax with damped "
               "dynamics (e.g. fix viscous) or set mu 0 and mur 0 for the minimization",
               switch_name(k), HISTORY_PART_NAME[FEATURES[k].history_part]);
  }
  if (fix_history && (with_history & ~features_kept_by(history)))
    history_switched_on_late(with_history & ~features_kept_by(history));
  if (!fix_history && with_history) {
    history = history_layout(with_history);
    fix_history = dynamic_cast<FixNeighHistory *>(
        modify->replace_fix(history_id + "_DUMMY",
                            fmt::format("{} all NEIGH_HISTORY {}", history_id, history.size), 1));
    fix_history->pair = this;
  }
  if (fix_history)
    neighbor->add_request(this, NeighConst::REQ_SIZE | NeighConst::REQ_HISTORY);
  else
    neighbor->add_request(this, NeighConst::REQ_SIZE);

  // largest radius of each type, or the reserve for disks that will grow, for the cutoffs
  std::vector<double> local(atom->ntypes + 1, radius_reserve);
  for (int i = 0; i < atom->nlocal; i++)
    local[atom->type[i]] = MAX(local[atom->type[i]], atom->radius[i]);
  maxrad.assign(atom->ntypes + 1, 0.0);
  MPI_Allreduce(local.data(), maxrad.data(), atom->ntypes + 1, MPI_DOUBLE, MPI_MAX, world);
  warned_about_growth = false;

  // the damping's sqrt(m_eff) per pair (keep_mass_roots()): computed anew at the next force
  // evaluation, and on every step if a fix adapt may change masses between list builds
  mass_roots_stale = true;
  masses_may_change = !modify->get_fix_by_style("^adapt").empty();

  warn_about_time_step();
  warn_about_sphere_inertia();
  warn_about_skin();
}

// the coefficients of type pair (i,j) as the pair_coeff values give them now
ContactCoefficients PairCohesiveDisk::input_coefficients(int i, int j) const
{
  return law_coefficients(TypePairInput{input, i, j});
}

/* ---------------------------------------------------------------------- */

double PairCohesiveDisk::init_one(int i, int j)
{
  // I != J not given: mixed (Pair::init() has checked that every I I is set)
  if (!setflag[i][j])
    for (auto &array : input)
      array[i][j] = mixed_coefficient(array[i][i], array[j][j]);

  const ContactCoefficients c = input_coefficients(i, j);
  // size lists hold the pairs closer than radius sum + skin when they are built; checked here,
  // not only at init, because fix adapt changes d0 through reinit() -> init_one()
  if (c.interaction_range > 0.0 && neighbor->skin <= c.interaction_range)
    error->all(FLERR,
               "Pair cohesive/disk: the neighbor skin {} must exceed the attraction range d0 {} "
               "of types {} {} (use a larger skin in the 'neighbor' command)",
               neighbor->skin, c.interaction_range, i, j);
  const int n = atom->ntypes + 1;
  law[i * n + j] = law[j * n + i] = c;
  for (auto &array : input)
    array[j][i] = array[i][j];

  return maxrad[i] + maxrad[j] + c.interaction_range;
}

/* ----------------------------------------------------------------------
   one pair, for compute pair/local: p1..p7 = N, N^e, N^v, T, Gamma^r, h, kind
------------------------------------------------------------------------- */

double PairCohesiveDisk::single(int i, int j, int itype, int jtype, double rsq,
                                double /*factor_coul*/, double /*factor_lj*/, double &fforce)
{
  select_features();
  double **x = atom->x;
  const double dx = x[j][0] - x[i][0], dy = x[j][1] - x[i][1];
  if (!(rsq > 0.0)) singular_pair(i, j, rsq);
  const double rate_x = affine_strain_rate(0), rate_y = affine_strain_rate(1);
  double root_mass = 0.0;    // computed by motion()
  const ListPair<true> p{dx,      dy,          rsq,         atom->radius[i], atom->radius[j],
                         atom->v, atom->omega, atom->rmass, &root_mass,      i,
                         j,       rate_x,      rate_y};

  // the stored history, seen from i to j
  double tangential = 0.0, rolling_part = 0.0;
  if (fix_history) {
    bool swapped = false;
    const double *spring = find_history(i, j, swapped);
    if (spring) {
      const auto seen_from_i = [&](HistoryPart part) {
        const int k = static_cast<int>(part);
        return swapped ? SWAP_SIGN[k] * spring[history.slot[k]] : spring[history.slot[k]];
      };
      if (history.tangential() >= 0) tangential = seen_from_i(HistoryPart::tangential);
      if (history.rolling() >= 0) rolling_part = seen_from_i(HistoryPart::rolling);
    }
  }

  const ContactCoefficients &c = coefficients(itype, jtype);
  // the kernel with every declared feature evaluates what the coefficients switch on: a
  // feature that is off has a zero switching coefficient (f0, zeta, mu or mur) and so
  // contributes nothing
  using Every = FeatureKernel<NFEATURE_SETS - 1>;
  const Interaction it = interact<Every>(c, p, update->dt, false, &tangential, &rolling_part);

  svector[0] = it.normal;
  svector[1] = it.elastic_normal;
  svector[2] = it.viscous_normal;
  svector[3] = it.tangential;
  svector[4] = it.rolling_moment;
  svector[5] = it.gap;
  svector[6] = static_cast<int>(it.kind);
  fforce = it.kind != PairKind::none ? it.normal / std::sqrt(rsq) : 0.0;
  return it.energy;
}

// The history values of pair (i,j) in the pair style's own list; `swapped` when the pair is
// stored as (j,i).
double *PairCohesiveDisk::find_history(int i, int j, bool &swapped)
{
  auto search = [&](int owner, int partner) -> double * {
    if (owner >= list->inum + list->gnum) return nullptr;
    const int jnum = list->numneigh[owner];
    const int *jlist = list->firstneigh[owner];
    for (int jj = 0; jj < jnum; jj++)
      if ((jlist[jj] & NEIGHMASK) == partner)
        return &fix_history->firstvalue[owner][history.size * jj];
    return nullptr;
  };
  swapped = false;
  if (double *values = search(i, j)) return values;
  swapped = true;
  if (j < atom->nlocal) return search(j, i);
  return nullptr;
}

/* ----------------------------------------------------------------------
   the stored order of a pair flips (i,j) -> (j,i): each kept part takes its declared sign
   (contact_history.h SWAP_SIGN: tangential unchanged, rolling reversed)
------------------------------------------------------------------------- */

void PairCohesiveDisk::transfer_history(double *source, double *target, int, int)
{
  for (int part = 0; part < NPARTS; part++)
    if (history.slot[part] >= 0)
      target[history.slot[part]] = SWAP_SIGN[part] * source[history.slot[part]];
}

/* ----------------------------------------------------------------------
   a contact's history from the forces single() reports for it (fix cohesive/contacts):
   T = spring_force(K_T, s_t) = -K_T s_t and Gr = -K_r s_r (contact_kernel.h), inverted
------------------------------------------------------------------------- */

unsigned PairCohesiveDisk::history_from_forces(int itype, int jtype, double tangential_force,
                                               double rolling_moment, double *values) const
{
  const ContactCoefficients &c = coefficients(itype, jtype);
  const double force[NPARTS] = {tangential_force, rolling_moment};
  const double stiffness[NPARTS] = {c.kt, c.kr};
  unsigned written = 0;
  for (int part = 0; part < NPARTS; part++)
    if (history.slot[part] >= 0 && stiffness[part] > 0.0) {
      values[history.slot[part]] = -force[part] / stiffness[part];
      written |= 1u << part;
    }
  return written;
}

/* ---------------------------------------------------------------------- */

void *PairCohesiveDisk::extract(const char *str, int &dim)
{
  dim = 2;
  for (int m = 0; m < NCOEFF; m++)
    if (strcmp(str, COEFFICIENTS[m].name) == 0) return (void *)input[m];
  return nullptr;
}

double PairCohesiveDisk::memory_usage()
{
  const double n = atom->ntypes + 1;
  return NCOEFF * n * n * sizeof(double) + law.size() * sizeof(ContactCoefficients) +
         mass_roots.memory_usage();
}
