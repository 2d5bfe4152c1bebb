/* ----------------------------------------------------------------------
   cohesive-disk: pair style cohesive/disk, the force loop and the kernel
   table it is built into (kernel_index.h).
   See pair_cohesive_disk.h and docs/pair_cohesive_disk.rst.
------------------------------------------------------------------------- */

#include "pair_cohesive_disk.h"

#include "cohesive_disk_hot.h"
#include "kernel_index.h"
#include "list_pair.h"

#include "atom.h"
#include "fix_neigh_history.h"
#include "force.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"

#include <array>
#include <utility>

using namespace LAMMPS_NS;
using namespace CohesiveDisk;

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
