/* -*- c++ -*- ----------------------------------------------------------
   cohesive-disk: compute cohesive/aggregates, the aggregates of the disks of a group: the
   connected components of their interacting pairs (gap below the pair style's interaction
   range, interaction_range.h), isolated disks counting as aggregates of one.
   scalar = the number of aggregates; vector = [the number of aggregates, those of two disks
   or more, the isolated disks]; per-atom = the aggregate's ID (the smallest atom ID in it),
   0 for atoms outside the group.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(cohesive/aggregates,ComputeCohesiveAggregates);
// clang-format on
#else

#ifndef LMP_COMPUTE_COHESIVE_AGGREGATES_H
#define LMP_COMPUTE_COHESIVE_AGGREGATES_H

#include "compute.h"

#include <vector>

namespace LAMMPS_NS {

class ComputeCohesiveAggregates : public Compute {
 public:
  ComputeCohesiveAggregates(class LAMMPS *, int, char **);
  ~ComputeCohesiveAggregates() override;
  void init() override;
  void init_list(int, class NeighList *) override;
  double compute_scalar() override;
  void compute_vector() override;
  void compute_peratom() override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  double memory_usage() override;

 private:
  class NeighList *list;    // occasional full size list
  double **range;           // [itype][jtype] largest gap with a force (interaction_range.h)
  int nmax;
  double *label;              // per local and ghost atom: its aggregate's ID (smallest atom ID)
  std::vector<int> parent;    // union-find forest over local and ghost atoms
  std::vector<double> smallest;    // per union-find root: the smallest label of its tree
  std::vector<char> joined;        // per local disk: 1 if it has an interacting pair
  bigint labelled_step;            // the step of the labels in `label`
  double count[2];    // the numbers of aggregates and of isolated disks at labelled_step

  void label_aggregates();
  void link_interacting_pairs();
  bool take_smallest_labels();
  int root(int);
};

}    // namespace LAMMPS_NS

#endif
#endif
