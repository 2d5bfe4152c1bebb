/* ----------------------------------------------------------------------
   cohesive-disk: compute cohesive/aggregates, the exact number of aggregates.

   compute ID group cohesive/aggregates

   scalar = the number of aggregates of the group's disks; vector = [the number of aggregates,
   the number of aggregates of two disks or more, the number of isolated disks (no interacting
   pair: aggregates of one)]; per-atom vector = the ID of each disk's aggregate (the smallest
   atom ID in it; 0 outside the group).  Two disks of the group
   are in one aggregate when a chain of interacting pairs joins them: pairs at a gap
   h = r - R_i - R_j below the interaction range of their types (D0 with cohesion, 0 without:
   the pair style's own test for a force, interaction_range.h).  Compute cluster/atom with a
   distance cutoff cannot give this count: no single cutoff separates the interacting pairs of
   disks of several sizes (a + D0 links two small disks farther than D0 apart).

   Algorithm: a union-find forest over the local and ghost disks, from the pairs of an
   occasional full size list; each tree takes the smallest label of its disks, and the labels
   of the ghosts come from their owners by forward communication, until no label changes on
   any rank (a few rounds: one per crossing of a subdomain or periodic boundary on the path).
------------------------------------------------------------------------- */

#include "compute_cohesive_aggregates.h"

#include "cohesive_disk_citation.h"
#include "interaction_range.h"

#include "atom.h"
#include "citeme.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"

#include <algorithm>
#include <numeric>

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

ComputeCohesiveAggregates::ComputeCohesiveAggregates(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), list(nullptr), range(nullptr), nmax(0), label(nullptr),
    labelled_step(-1), count{0.0, 0.0}
{
  if (lmp->citeme) lmp->citeme->add(CohesiveDisk::CITATION);
  if (narg > 3)
    error->all(FLERR, "compute cohesive/aggregates: unexpected argument '{}' (it takes none)",
               arg[3]);
  scalar_flag = vector_flag = peratom_flag = 1;
  size_vector = 3;
  size_peratom_cols = 0;
  extscalar = extvector = 0;
  comm_forward = 1;
  vector = new double[size_vector];
}

/* ---------------------------------------------------------------------- */

ComputeCohesiveAggregates::~ComputeCohesiveAggregates()
{
  memory->destroy(range);
  memory->destroy(label);
  delete[] vector;
}

/* ---------------------------------------------------------------------- */

void ComputeCohesiveAggregates::init()
{
  if (!atom->radius_flag)
    error->all(FLERR, "compute cohesive/aggregates requires atom_style sphere (radius)");
  if (!force->pair)
    error->all(FLERR, "compute cohesive/aggregates needs a pair style: its interaction range says "
                      "which disks are joined");
  // a size list holds the pairs closer than R_i + R_j + skin, and pair cohesive/disk requires
  // skin > d0: every interacting pair is listed
  neighbor->add_request(this,
                        NeighConst::REQ_FULL | NeighConst::REQ_SIZE | NeighConst::REQ_OCCASIONAL);
  // every run starts by init(): positions that commands between runs changed on the same
  // step (set, displace_atoms, ...) are labelled anew
  labelled_step = -1;
}

/* ---------------------------------------------------------------------- */

void ComputeCohesiveAggregates::init_list(int /*id*/, NeighList *ptr)
{
  list = ptr;
}

/* ---------------------------------------------------------------------- */

double ComputeCohesiveAggregates::compute_scalar()
{
  invoked_scalar = update->ntimestep;
  label_aggregates();
  scalar = count[0];
  return scalar;
}

/* ---------------------------------------------------------------------- */

void ComputeCohesiveAggregates::compute_vector()
{
  invoked_vector = update->ntimestep;
  label_aggregates();
  vector[0] = count[0];
  vector[1] = count[0] - count[1];
  vector[2] = count[1];
}

/* ---------------------------------------------------------------------- */

void ComputeCohesiveAggregates::compute_peratom()
{
  invoked_peratom = update->ntimestep;
  label_aggregates();
  vector_atom = label;
}

/* ----------------------------------------------------------------------
   labels and count of the current positions; during a run the positions do not change within
   a step, so a second request of the same step (scalar and per-atom) reuses them
------------------------------------------------------------------------- */

void ComputeCohesiveAggregates::label_aggregates()
{
  if (update->whichflag != 0 && labelled_step == update->ntimestep) return;

  if (atom->nmax > nmax) {
    memory->destroy(label);
    nmax = atom->nmax;
    memory->create(label, nmax, "cohesive/aggregates:label");
  }
  const int nall = atom->nlocal + atom->nghost;
  const tagint *tag = atom->tag;
  const int *mask = atom->mask;
  for (int i = 0; i < nall; i++)
    label[i] = (mask[i] & groupbit) ? static_cast<double>(tag[i]) : 0.0;

  link_interacting_pairs();
  int changed;
  do {
    const int changed_here = take_smallest_labels() ? 1 : 0;
    comm->forward_comm(this);
    MPI_Allreduce(&changed_here, &changed, 1, MPI_INT, MPI_MAX, world);
  } while (changed);

  double here[2] = {0.0, 0.0};    // roots (label = own ID) and isolated disks
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    if (label[i] == static_cast<double>(tag[i])) here[0] += 1.0;
    if (!joined[i]) here[1] += 1.0;
  }
  MPI_Allreduce(here, count, 2, MPI_DOUBLE, MPI_SUM, world);
  vector_atom = label;
  labelled_step = update->ntimestep;
}

/* ----------------------------------------------------------------------
   the union-find forest of the local and ghost disks of the group, one union per interacting
   pair of the full list (a pair between two ghosts is linked on the ranks that own them)
------------------------------------------------------------------------- */

void ComputeCohesiveAggregates::link_interacting_pairs()
{
  const int ntypes = atom->ntypes;
  if (!range) memory->create(range, ntypes + 1, ntypes + 1, "cohesive/aggregates:range");
  CohesiveDisk::read_interaction_range(force->pair, ntypes, range);    // follows fix adapt
  neighbor->build_one(list);

  const int nall = atom->nlocal + atom->nghost;
  parent.resize(nall);
  std::iota(parent.begin(), parent.end(), 0);
  joined.assign(atom->nlocal, 0);
  double **x = atom->x;
  const double *radius = atom->radius;
  const int *type = atom->type;
  const int *mask = atom->mask;
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    if (!(mask[i] & groupbit)) continue;
    const int *jlist = list->firstneigh[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      if (!(mask[j] & groupbit)) continue;
      const double dx = x[j][0] - x[i][0];
      const double dy = x[j][1] - x[i][1];
      const double cut = radius[i] + radius[j] + range[type[i]][type[j]];
      if (dx * dx + dy * dy >= cut * cut) continue;
      joined[i] = 1;    // the full list holds each pair of a local disk i
      const int ri = root(i), rj = root(j);
      if (ri != rj) parent[std::max(ri, rj)] = std::min(ri, rj);
    }
  }
}

/* ---------------------------------------------------------------------- */

int ComputeCohesiveAggregates::root(int k)
{
  while (parent[k] != k) {
    parent[k] = parent[parent[k]];    // path halving
    k = parent[k];
  }
  return k;
}

/* ----------------------------------------------------------------------
   every local disk of the group takes the smallest label of its tree (ghosts included, with
   their owners' labels); true if a label changed
------------------------------------------------------------------------- */

bool ComputeCohesiveAggregates::take_smallest_labels()
{
  const int nall = atom->nlocal + atom->nghost;
  const int *mask = atom->mask;
  smallest.assign(nall, 0.0);
  for (int i = 0; i < nall; i++) {
    if (!(mask[i] & groupbit)) continue;
    const int r = root(i);
    if (smallest[r] == 0.0 || label[i] < smallest[r]) smallest[r] = label[i];
  }
  bool changed = false;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double least = smallest[root(i)];
    if (least < label[i]) {
      label[i] = least;
      changed = true;
    }
  }
  return changed;
}

/* ---------------------------------------------------------------------- */

int ComputeCohesiveAggregates::pack_forward_comm(int n, int *list_, double *buf, int /*pbc_flag*/,
                                                 int * /*pbc*/)
{
  for (int k = 0; k < n; k++)
    buf[k] = label[list_[k]];
  return n;
}

/* ---------------------------------------------------------------------- */

void ComputeCohesiveAggregates::unpack_forward_comm(int n, int first, double *buf)
{
  for (int k = 0; k < n; k++)
    label[first + k] = buf[k];
}

/* ---------------------------------------------------------------------- */

double ComputeCohesiveAggregates::memory_usage()
{
  return static_cast<double>(nmax) * sizeof(double) +
         static_cast<double>(parent.capacity()) * sizeof(int) +
         static_cast<double>(smallest.capacity()) * sizeof(double) +
         static_cast<double>(joined.capacity());
}
