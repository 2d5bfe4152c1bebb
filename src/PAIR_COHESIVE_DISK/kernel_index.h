/* -*- c++ -*- ----------------------------------------------------------
   cohesive-disk: the force loops the pair style is built with, one per combination of what a
   scene switches on (law_declaration.h) and of how a force evaluation runs, and the index of
   each in the kernel table.  The index is mixed-radix over the declared dimensions, features
   first; kernel_key() inverts kernel_index() (checked at compile time).  No LAMMPS inside.
------------------------------------------------------------------------- */

#ifndef COHESIVE_DISK_KERNEL_INDEX_H
#define COHESIVE_DISK_KERNEL_INDEX_H

#include "law_declaration.h"

namespace CohesiveDisk {

// What a force evaluation tallies: nothing; the global virial alone (what fix pr/baro's stress
// needs every step), in place; or energy and virial through Pair::ev_tally_xyz.
enum class Tally : int { none, virial, all };
constexpr int NTALLIES = 3;

// One force loop: the features it evaluates, what it tallies, whether the history advances (a
// step, not a setup), whether it adds to ghost disks (newton_pair), whether every type pair
// follows one law.
struct KernelKey {
  FeatureSet features;
  Tally tally;
  bool advance;
  bool newton;
  bool one_law;
};

constexpr int NKERNELS = static_cast<int>(NFEATURE_SETS) * NTALLIES * 2 * 2 * 2;

constexpr int kernel_index(const KernelKey &k)
{
  return static_cast<int>(k.features) +
         static_cast<int>(NFEATURE_SETS) *
             (static_cast<int>(k.tally) +
              NTALLIES *
                  ((k.advance ? 1 : 0) + 2 * ((k.newton ? 1 : 0) + 2 * (k.one_law ? 1 : 0))));
}

constexpr KernelKey kernel_key(int index)
{
  const int sets = static_cast<int>(NFEATURE_SETS);
  const int rest = index / sets;
  return KernelKey{static_cast<FeatureSet>(index % sets), static_cast<Tally>(rest % NTALLIES),
                   (rest / NTALLIES) % 2 != 0, (rest / NTALLIES / 2) % 2 != 0,
                   (rest / NTALLIES / 4) % 2 != 0};
}

constexpr bool kernel_key_inverts_kernel_index()
{
  for (int index = 0; index < NKERNELS; index++)
    if (kernel_index(kernel_key(index)) != index) return false;
  return true;
}
static_assert(kernel_key_inverts_kernel_index(), "kernel_key() must invert kernel_index()");

}    // namespace CohesiveDisk

#endif
