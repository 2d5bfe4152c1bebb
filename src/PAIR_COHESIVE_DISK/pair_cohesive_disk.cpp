/* ----------------------------------------------------------------------
   cohesive-disk: pair style cohesive/disk.  See pair_cohesive_disk.h and
   docs/pair_cohesive_disk.rst.
------------------------------------------------------------------------- */

#include "pair_cohesive_disk.h"

#include "cohesive_disk_citation.h"
#include "cohesive_disk_hot.h"
#include "verlet_stability.h"

#include "atom.h"
#include "citeme.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_neigh_history.h"
#include "fix_nh_sphere.h"
#include "fix_nve_sphere.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"

#include <cmath>
#include <cstring>
#include <limits>

using namespace LAMMPS_NS;
using namespace CohesiveDisk;

// Pair (i,j) of the per-atom arrays, r_ij = (dx, dy): its geometry, and its kinematics read by
// interact() on the contact path only.  The relative velocity includes the affine part
// (Ldot/L) r_ij of a deforming cell (affine_strain_rate()).  With DAMPING, root_mass points at
// the pair's sqrt(m_eff) kept per neighbor (mass_roots), 0 until a contact first needs it, when
// it is computed from the masses and stored; without, no mass is read.
namespace {
template <bool DAMPING> struct ListPair {
  double dx, dy, rsq, radius_i, radius_j;
  double *const *v;
  double *const *omega;
  const double *rmass;
  double *root_mass;
  int i, j;
  double rate_x, rate_y;
  PairMotion motion() const
  {
    const double dvx = v[j][0] - v[i][0] + rate_x * dx;
    const double dvy = v[j][1] - v[i][1] + rate_y * dy;
    double root = 0.0;
    if constexpr (DAMPING) {
      root = *root_mass;
      if (COHESIVE_DISK_RARELY(!(root > 0.0)))
        root = *root_mass = root_effective_mass(rmass[i], rmass[j]);
    }
    return PairMotion{root, dvx, dvy, omega[i][2], omega[j][2]};
  }
};

// The pair_coeff values of type pair (i,j), indexed by coefficient (law_declaration.h).
struct TypePairInput {
  double **const *input;
  int i, j;
  double operator[](int m) const { return input[m][i][j]; }
};
}    // namespace

// The moment-of-inertia prefactor (0.4 sphere, 0.5 disc) that LAMMPS's sphere integrators keep
// protected: read through a derived class, which may name the protected member.
template <class Integrator> struct InertiaPrefactor : Integrator {
  static double of(const Integrator *fix) { return fix->*(&InertiaPrefactor::inertia); }
};

// kernel I of the table is the force loop of kernel_key(I) (kernel_index.h); kernels NKERNELS
// and up are the same built for AVX2 (cohesive_disk_hot.h)
template <int I> struct KernelOf {
  static constexpr KernelKey key = kernel_key(I % NKERNELS);
  using F = FeatureKernel<key.features>;
};

template <std::size_t... I>
std::array<PairCohesiveDisk::Kernel, sizeof...(I)>
PairCohesiveDisk::kernels(std::index_sequence<I...>)
{
  constexpr int N = NKERNELS;
  if constexpr (AVX2_VARIANT)
    return {
        (I < N ? &PairCohesiveDisk::eval_portable<typename KernelOf<I>::F, KernelOf<I>::key.tally,
                                                  KernelOf<I>::key.advance, KernelOf<I>::key.newton,
                                                  KernelOf<I>::key.one_law>
               : &PairCohesiveDisk::eval_avx2<typename KernelOf<I>::F, KernelOf<I>::key.tally,
                                              KernelOf<I>::key.advance, KernelOf<I>::key.newton,
                                              KernelOf<I>::key.one_law>)...};
  else
    return {&PairCohesiveDisk::eval_portable<typename KernelOf<I>::F, KernelOf<I>::key.tally,
                                             KernelOf<I>::key.advance, KernelOf<I>::key.newton,
                                             KernelOf<I>::key.one_law>...};
}

template <class F, PairCohesiveDisk::Tally T, bool ADVANCE, bool NEWTON, bool ONE_LAW>
void PairCohesiveDisk::eval_portable()
{
  eval<F, T, ADVANCE, NEWTON, ONE_LAW>();
}

template <class F, PairCohesiveDisk::Tally T, bool ADVANCE, bool NEWTON, bool ONE_LAW>
COHESIVE_DISK_AVX2 void PairCohesiveDisk::eval_avx2()
{
  eval<F, T, ADVANCE, NEWTON, ONE_LAW>();
}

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

/* ---------------------------------------------------------------------- */

void PairCohesiveDisk::compute(int eflag, int vflag)
{
  static const auto table = kernels(std::make_index_sequence<2 * NKERNELS>());
  ev_init(eflag, vflag);
  select_features();
  const Tally tally = !evflag                                       ? Tally::none
                      : (eflag_either || vflag_atom || cvflag_atom) ? Tally::all
                                                                    : Tally::virial;
  const int index = kernel_index(KernelKey{features, tally, !update->setupflag,
                                           force->newton_pair != 0, one_law}) +
                    (avx2 ? NKERNELS : 0);
  if (neighbor->ago == 0 || masses_may_change) check_radii();
  if (has(features, Feature::damping)) keep_mass_roots();
  (this->*table[index])();
}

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

template <class F, PairCohesiveDisk::Tally T, bool ADVANCE, bool NEWTON, bool ONE_LAW>
COHESIVE_DISK_BODY void PairCohesiveDisk::eval()
{
  double **x = atom->x;
  double **v = atom->v;
  double **f = atom->f;
  double **omega = atom->omega;
  double **torque = atom->torque;
  const double *radius = atom->radius;
  const double *rmass = atom->rmass;
  const int *type = atom->type;
  const int nlocal = atom->nlocal;
  constexpr int newton_pair = NEWTON ? 1 : 0;
  const double dt = update->dt;
  constexpr bool advance = ADVANCE;
  const double rate_x = affine_strain_rate(0), rate_y = affine_strain_rate(1);
  // Tally::virial: the in-plane virial sums of ev_tally_xyz (xx, yy, xy), added in its order
  double virial_xx = virial[0], virial_yy = virial[1], virial_xy = virial[3];

  // the kernel's features are exactly the history kept (select_features()), so the layout
  // of a contact's history is known at compile time
  constexpr HistoryLayout layout = F::history;
  constexpr bool with_history = layout.size > 0;
  int **firsttouch = with_history ? fix_history->firstflag : nullptr;
  double **firstvalue = with_history ? fix_history->firstvalue : nullptr;
  const ContactCoefficients *const table = law.data();
  const int ntypes1 = law_stride;
  // one law: a copy on the stack, which no store through f or torque can alias, and no type
  const ContactCoefficients one = ONE_LAW ? coefficients(1, 1) : ContactCoefficients();

  const int inum = list->inum;
  const int *ilist = list->ilist;
  const int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;

  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const ContactCoefficients *const row = ONE_LAW ? nullptr : table + type[i] * ntypes1;
    const double xi = x[i][0], yi = x[i][1];
    const double radius_i = radius[i];
    const int *jlist = firstneigh[i];
    const int jnum = numneigh[i];
    int *touch = with_history ? firsttouch[i] : nullptr;
    double *values = with_history ? firstvalue[i] : nullptr;
    double *roots = F::damping ? mass_roots.first(i) : nullptr;
    double fxi = 0.0, fyi = 0.0, torque_i = 0.0;

    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const ContactCoefficients &c = ONE_LAW ? one : row[type[j]];
      const double dx = x[j][0] - xi;
      const double dy = x[j][1] - yi;
      const double rsq = dx * dx + dy * dy;
      const double cut = interaction_cutoff(c, radius_i + radius[j]);
      double *spring = with_history ? &values[layout.size * jj] : nullptr;
      double *tangential_spring = F::friction ? spring + layout.tangential() : nullptr;
      double *rolling_spring = F::rolling ? spring + layout.rolling() : nullptr;

      if (rsq >= cut * cut) {
        // a pair out of contact keeps zeros (interact() resets them when a contact opens, new
        // pairs start from zero): only a contact that opened since the last step has any
        if constexpr (with_history)
          if (touch[jj]) {
            touch[jj] = 0;
            forget_history<F>(tangential_spring, rolling_spring);
          }
        continue;
      }
      if (!(rsq > 0.0)) singular_pair(i, j, rsq);

      double *root_mass = F::damping ? roots + jj : nullptr;
      const ListPair<F::damping> p{dx,    dy,        rsq, radius_i, radius[j], v,     omega,
                                   rmass, root_mass, i,   j,        rate_x,    rate_y};
      const Interaction it =
          interact<F, T == Tally::all>(c, p, dt, advance, tangential_spring, rolling_spring);
      if constexpr (with_history) touch[jj] = (it.kind == PairKind::contact);

      fxi -= it.fx;
      fyi -= it.fy;
      if constexpr (with_history) torque_i += it.torque_i;
      if (newton_pair || j < nlocal) {
        f[j][0] += it.fx;
        f[j][1] += it.fy;
        if constexpr (with_history) torque[j][2] += it.torque_j;
      }
      if constexpr (T == Tally::all)
        ev_tally_xyz(i, j, nlocal, newton_pair, it.energy, 0.0, -it.fx, -it.fy, 0.0, -dx, -dy, 0.0);
      if constexpr (T == Tally::virial) {
        const double vxx = dx * it.fx, vyy = dy * it.fy, vxy = dx * it.fy;
        if (newton_pair) {
          virial_xx += vxx;
          virial_yy += vyy;
          virial_xy += vxy;
        } else {
          for (const bool local : {i < nlocal, j < nlocal})
            if (local) {
              virial_xx += 0.5 * vxx;
              virial_yy += 0.5 * vyy;
              virial_xy += 0.5 * vxy;
            }
        }
      }
    }
    f[i][0] += fxi;
    f[i][1] += fyi;
    if constexpr (with_history) torque[i][2] += torque_i;
  }
  if constexpr (T == Tally::virial) {
    virial[0] = virial_xx;
    virial[1] = virial_yy;
    virial[3] = virial_xy;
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

/* ----------------------------------------------------------------------
   size lists hold the pairs closer than radius sum + skin when built: a pair beyond that closes
   by less than the skin before the next rebuild (each disk moves < skin/2), so it is seen only
   if it has not reached d0 by then.  Measured (bench/stability_map.py, D0 = 0.1 a): skin 2 D0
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

// the coefficients of type pair (i,j) as the pair_coeff values give them now
ContactCoefficients PairCohesiveDisk::input_coefficients(int i, int j) const
{
  return make_coefficients(input[KN][i][j], input[KT][i][j], input[ZETA][i][j], input[MU][i][j],
                           input[F0][i][j], input[D0][i][j], input[KR][i][j], input[MUR][i][j]);
}

/* ---------------------------------------------------------------------- */

double PairCohesiveDisk::init_one(int i, int j)
{
  if (!setflag[i][j])
    error->all(FLERR, "Pair cohesive/disk: coefficients for types {} {} are not set", i, j);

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
  const Interaction it = interact<Features<true, true, true, true>>(c, p, update->dt, false,
                                                                    &tangential, &rolling_part);
  // the kernel with every feature evaluates what the coefficients switch on: a feature that is
  // off has a zero coefficient (f0, zeta, mu or mur) and so contributes nothing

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
