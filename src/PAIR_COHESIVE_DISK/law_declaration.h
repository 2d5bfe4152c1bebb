/* -*- c++ -*- ----------------------------------------------------------
   cohesive-disk: the pair style's coefficients and the law's optional features, declared once.

   Everything that lists coefficients or features is derived from the two tables below: the
   pair_coeff keywords and their checks, the features a scene switches on, the history a
   contact keeps (contact_history.h), the compile-time kernel of a set of features
   (contact_kernel.h) and the index of the kernel table (kernel_index.h).  docs/extending.rst
   says how to add a feature.  No LAMMPS inside.
------------------------------------------------------------------------- */

#ifndef COHESIVE_DISK_LAW_DECLARATION_H
#define COHESIVE_DISK_LAW_DECLARATION_H

#include "contact_history.h"
#include "contact_law.h"

#include <cmath>

namespace CohesiveDisk {

// The pair_coeff values of a type pair, in keyword order.
enum Coefficient : int { KN, KT, ZETA, MU, F0, D0, KR, MUR, NCOEFF };

// A coefficient: its keyword, whether pair_coeff must give it, whether it must be > 0 (all
// must be finite and >= 0), and the coefficient that must come with it (-1: none).  Absent
// optional coefficients are 0.
struct CoefficientDeclaration {
  const char *name;
  bool required;
  bool positive;
  int given_with;
};

constexpr CoefficientDeclaration COEFFICIENTS[NCOEFF] = {
    {"kn", true, true, -1},    {"kt", true, false, -1},  {"zeta", true, false, -1},
    {"mu", true, false, -1},   {"f0", true, false, -1},  {"d0", true, false, -1},
    {"kr", false, false, MUR}, {"mur", false, false, KR}};

// The value of a coefficient for a pair of types I != J not given by pair_coeff, from those of
// I I and J J: the geometric mean, as LAMMPS's granular styles mix (a coefficient that is 0 for
// either type is 0 for the pair: a feature either type lacks is off between them).
inline double mixed_coefficient(double value_i, double value_j)
{
  return std::sqrt(value_i * value_j);
}

// The law's optional features, in bit order of a FeatureSet.
enum class Feature : int { cohesion, damping, friction, rolling };
constexpr int NFEATURES = 4;

// A feature: its name; the coefficient that switches it on (on for a type pair where it is
// > 0) and the one it then needs > 0, with the words an error uses for it; whether it acts
// through velocities (then left out while minimizing); the history part it keeps (-1: none).
struct FeatureDeclaration {
  const char *name;
  int switch_coefficient;
  int needed_coefficient;    // -1: none
  const char *needed_description;
  bool velocity_dependent;
  int history_part;
};

constexpr int NO_HISTORY = -1;
constexpr FeatureDeclaration FEATURES[NFEATURES] = {
    {"cohesion", F0, D0, "an attraction range d0", false, NO_HISTORY},
    {"damping", ZETA, -1, "", true, NO_HISTORY},
    {"friction", MU, KT, "kt", false, static_cast<int>(HistoryPart::tangential)},
    {"rolling", MUR, KR, "kr", false, static_cast<int>(HistoryPart::rolling)}};

// A set of features, bit k for FEATURES[k].
using FeatureSet = unsigned;
constexpr FeatureSet NFEATURE_SETS = 1u << NFEATURES;

constexpr FeatureSet feature_bit(int feature)
{
  return 1u << feature;
}

constexpr FeatureSet feature_bit(Feature feature)
{
  return feature_bit(static_cast<int>(feature));
}

constexpr bool has(FeatureSet set, Feature feature)
{
  return (set & feature_bit(feature)) != 0;
}

// The history a set of features keeps: each declared part that one of them keeps, packed in
// the part order of contact_history.h.
constexpr HistoryLayout history_layout(FeatureSet set)
{
  bool kept[NPARTS] = {};
  for (int k = 0; k < NFEATURES; k++)
    if ((set & feature_bit(k)) && FEATURES[k].history_part != NO_HISTORY)
      kept[FEATURES[k].history_part] = true;
  HistoryLayout layout{{-1, -1}, 0};
  for (int part = 0; part < NPARTS; part++)
    if (kept[part]) layout.slot[part] = layout.size++;
  return layout;
}

// The features whose history a layout keeps.
constexpr FeatureSet features_kept_by(const HistoryLayout &layout)
{
  FeatureSet set = 0;
  for (int k = 0; k < NFEATURES; k++)
    if (FEATURES[k].history_part != NO_HISTORY && layout.slot[FEATURES[k].history_part] >= 0)
      set |= feature_bit(k);
  return set;
}

// The features of a set that keep history.
constexpr FeatureSet keeping_history(FeatureSet set)
{
  FeatureSet kept = 0;
  for (int k = 0; k < NFEATURES; k++)
    if ((set & feature_bit(k)) && FEATURES[k].history_part != NO_HISTORY) kept |= feature_bit(k);
  return kept;
}

// The first feature of a non-empty set, in declaration order.
constexpr int first_feature(FeatureSet set)
{
  int k = 0;
  while (k < NFEATURES - 1 && !(set & feature_bit(k)))
    k++;
  return k;
}

// The keyword that switches feature k on.
constexpr const char *switch_name(int k)
{
  return COEFFICIENTS[FEATURES[k].switch_coefficient].name;
}

// The features of one type pair from its coefficients (values[c] for coefficient c).
template <class Values> constexpr FeatureSet features_of(const Values &values, bool minimizing)
{
  FeatureSet set = 0;
  for (int k = 0; k < NFEATURES; k++)
    if (values[FEATURES[k].switch_coefficient] > 0.0 &&
        !(minimizing && FEATURES[k].velocity_dependent))
      set |= feature_bit(k);
  return set;
}

// The kernel of a set of features: what contact_kernel.h's interact() reads.
template <FeatureSet SET> struct FeatureKernel {
  static constexpr FeatureSet set = SET;
  static constexpr bool cohesion = has(SET, Feature::cohesion);
  static constexpr bool damping = has(SET, Feature::damping);
  static constexpr bool friction = has(SET, Feature::friction);
  static constexpr bool rolling = has(SET, Feature::rolling);
  static constexpr HistoryLayout history = history_layout(SET);
};

// The set with each feature on or off, in declaration order.
constexpr FeatureSet feature_set(bool cohesion, bool damping, bool friction, bool rolling)
{
  return (cohesion ? feature_bit(Feature::cohesion) : 0u) |
         (damping ? feature_bit(Feature::damping) : 0u) |
         (friction ? feature_bit(Feature::friction) : 0u) |
         (rolling ? feature_bit(Feature::rolling) : 0u);
}

// The law's coefficients of a type pair from its pair_coeff values (values[c] for coefficient c).
template <class Values> ContactCoefficients law_coefficients(const Values &values)
{
  return make_coefficients(values[KN], values[KT], values[ZETA], values[MU], values[F0], values[D0],
                           values[KR], values[MUR]);
}

// The layout with the tangential and the rolling parts kept or not.
constexpr HistoryLayout history_layout(bool friction, bool rolling)
{
  return history_layout(feature_set(false, false, friction, rolling));
}

}    // namespace CohesiveDisk

#endif
