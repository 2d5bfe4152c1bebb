/* -*- c++ -*- ----------------------------------------------------------
   cohesive-disk: what one contact remembers, declared once.

   A contact keeps the elastic part of each relative motion that a friction threshold limits
   (elastic_plastic_spring.h): the tangential displacement when friction is on, the rolling
   rotation when rolling resistance is on, nothing else.  Their slots, the number of values
   per contact and how each transforms when the stored order of a pair flips (i <-> j) all
   follow from the declaration below and the features that keep each part
   (law_declaration.h): the compile-time kernel, the history fix's size and
   transfer_history() read them, none of them restates them.
------------------------------------------------------------------------- */

#ifndef COHESIVE_DISK_CONTACT_HISTORY_H
#define COHESIVE_DISK_CONTACT_HISTORY_H

namespace CohesiveDisk {

// One kept quantity per entry, in slot order.
enum class HistoryPart : int { tangential = 0, rolling = 1 };
constexpr int NPARTS = 2;

// Sign taken under the exchange i <-> j, where n and t change sign:
// - the tangential elastic displacement of j's contact point relative to i's, along t, is
//   integrated from t.(v_j - v_i) - (omega_i R_i + omega_j R_j): (-t).(-dv) = t.dv, unchanged;
// - the rolling elastic rotation, integrated from omega_j - omega_i, changes sign.
constexpr double SWAP_SIGN[NPARTS] = {+1.0, -1.0};

// Where each part sits in a contact's values (-1: not kept) and how many values there are.
struct HistoryLayout {
  int slot[NPARTS];
  int size;
  constexpr int tangential() const { return slot[static_cast<int>(HistoryPart::tangential)]; }
  constexpr int rolling() const { return slot[static_cast<int>(HistoryPart::rolling)]; }
};

// Their names, as errors and docs say them.
constexpr const char *HISTORY_PART_NAME[NPARTS] = {"tangential", "rolling"};

// Which parts a contact keeps follows from the features a scene switches on:
// law_declaration.h history_layout().

}    // namespace CohesiveDisk

#endif
