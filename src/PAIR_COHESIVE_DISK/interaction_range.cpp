/* ----------------------------------------------------------------------
   cohesive-disk: the interaction range of each type pair (interaction_range.h)
------------------------------------------------------------------------- */

#include "interaction_range.h"

#include "pair.h"

using namespace LAMMPS_NS;

void CohesiveDisk::read_interaction_range(Pair *pair, int ntypes, double **range)
{
  int dim_f0 = -1, dim_d0 = -1;
  auto f0 = pair ? static_cast<double **>(pair->extract("f0", dim_f0)) : nullptr;
  auto d0 = pair ? static_cast<double **>(pair->extract("d0", dim_d0)) : nullptr;
  const bool cohesive = f0 && d0 && dim_f0 == 2 && dim_d0 == 2;
  for (int i = 1; i <= ntypes; i++)
    for (int j = i; j <= ntypes; j++)
      range[i][j] = range[j][i] = (cohesive && f0[i][j] > 0.0) ? d0[i][j] : 0.0;
}
