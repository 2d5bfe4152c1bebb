/* -*- c++ -*- ----------------------------------------------------------
   cohesive-disk: fix cohesive/contacts, the contact history of a written state set back into
   pair cohesive/disk, so that a state read by read_data resumes with its springs.

   A state's PREFIX.contacts (examples/common/write_state.lmp, a dump local of single()) holds,
   per contact seen from id1 to id2, the tangential force T = -K_T s_t and the rolling moment
   Gr = -K_r s_r of the elastic parts s_t, s_r that the pair style keeps as history.  At the
   setup of the first run after the fix is defined, after fix NEIGH_HISTORY has rebuilt its
   per-neighbor arrays and before the setup's force evaluation, the fix writes each contact's
   s_t, s_r into the pair's neighbor list (PairCohesiveDisk::history_from_forces(), the law's
   convention, and transfer_history() for a pair stored as (id2,id1)).  Later runs: nothing.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(cohesive/contacts,FixCohesiveContacts);
// clang-format on
#else

#ifndef LMP_FIX_COHESIVE_CONTACTS_H
#define LMP_FIX_COHESIVE_CONTACTS_H

#include "fix.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class FixCohesiveContacts : public Fix {
 public:
  FixCohesiveContacts(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  void setup_pre_force(int) override;

 private:
  // the contacts of the file's last snapshot (contact == 1), seen from id1 to id2
  struct Contact {
    tagint id1, id2;
    double tangential;    // T
    double rolling;       // Gr
  };
  std::string file;
  bigint file_timestep;
  std::vector<Contact> contacts;
  std::vector<tagint> atom_ids;    // every atom ID the file's rows name, sorted, unique
  bool done;                       // the history was set (first run after the fix)

  std::string read_file();
  void broadcast();
  void check_atom_ids();
  class FixNeighHistory *history_fix(class PairCohesiveDisk *pair) const;
};

}    // namespace LAMMPS_NS

#endif
#endif
