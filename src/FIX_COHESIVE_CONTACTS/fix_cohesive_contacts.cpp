/* ----------------------------------------------------------------------
   cohesive-disk: fix cohesive/contacts, the contact history of a written state.

   fix ID group cohesive/contacts FILE

   FILE is a state's PREFIX.contacts (examples/common/write_state.lmp): a LAMMPS dump local
   whose ENTRIES header names the columns id1 id2 T Gr contact (others are ignored); the last
   snapshot is used.  See fix_cohesive_contacts.h and docs/fix_cohesive_contacts.rst.
------------------------------------------------------------------------- */

#include "fix_cohesive_contacts.h"

#include "contact_history.h"
#include "law_declaration.h"
#include "pair_cohesive_disk.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_neigh_history.h"
#include "force.h"
#include "modify.h"
#include "neigh_list.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <unordered_map>
#include <unordered_set>

using namespace LAMMPS_NS;
using namespace FixConst;
using namespace CohesiveDisk;

namespace {
// the columns the fix reads, by their names in write_state.lmp's ENTRIES header
enum Column : int { ID1, ID2, TANGENTIAL, ROLLING, KIND, NCOLUMNS };
constexpr const char *COLUMN_NAME[NCOLUMNS] = {"id1", "id2", "T", "Gr", "contact"};
constexpr int CONTACT = 1;    // the column `contact` of a pair in contact (PairKind::contact)

// the column of each history part's spring force (contact_history.h HistoryPart order)
constexpr int FORCE_COLUMN[NPARTS] = {TANGENTIAL, ROLLING};
static_assert(static_cast<int>(HistoryPart::tangential) == 0 &&
                  static_cast<int>(HistoryPart::rolling) == 1,
              "FORCE_COLUMN follows the HistoryPart order");

// the feature whose history a part is (law_declaration.h FEATURES)
int feature_keeping(int part)
{
  for (int k = 0; k < NFEATURES; k++)
    if (FEATURES[k].history_part == part) return k;
  return -1;
}

// an ordered pair of atom IDs (id1, id2) as a hash key
struct TagPairHash {
  std::size_t operator()(const std::pair<tagint, tagint> &p) const
  {
    const std::hash<tagint> h;
    return h(p.first) * 0x9E3779B97F4A7C15ULL ^ h(p.second);
  }
};
}    // namespace

/* ---------------------------------------------------------------------- */

FixCohesiveContacts::FixCohesiveContacts(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), file_timestep(0), done(false)
{
  if (narg != 4) {
    if (narg < 4) utils::missing_cmd_args(FLERR, "fix cohesive/contacts", error);
    error->all(FLERR, "Fix cohesive/contacts takes one argument, the contacts file, got {}",
               narg - 3);
  }
  file = arg[3];
  std::string problem = comm->me == 0 ? read_file() : std::string();
  int length = problem.size();
  MPI_Bcast(&length, 1, MPI_INT, 0, world);
  problem.resize(length);
  MPI_Bcast(problem.data(), length, MPI_CHAR, 0, world);
  if (length) error->all(FLERR, "Fix cohesive/contacts: {}", problem);
  broadcast();
}

int FixCohesiveContacts::setmask()
{
  return PRE_FORCE;
}

/* ----------------------------------------------------------------------
   rank 0: the contacts of the file's last snapshot; returns what is wrong with the file, or ""
------------------------------------------------------------------------- */

std::string FixCohesiveContacts::read_file()
{
  std::ifstream in(file);
  if (!in) return fmt::format("cannot open contacts file {}: {}", file, utils::getsyserror());

  std::string line;
  long number = 0;
  auto next = [&]() {
    number++;
    return static_cast<bool>(std::getline(in, line));
  };
  auto where = [&]() {
    return fmt::format("{} line {}", file, number);
  };
  bool any_snapshot = false, have_entries = false;    // the last snapshot has its entries
  bigint count = -1;
  while (next()) {
    if (utils::strmatch(line, "^ITEM: TIMESTEP")) {
      if (!next() || !utils::is_integer(utils::trim(line)))
        return fmt::format("{}: a timestep expected after ITEM: TIMESTEP", where());
      file_timestep = utils::bnumeric(FLERR, utils::trim(line), false, lmp);
      contacts.clear();
      atom_ids.clear();
      count = -1;
      any_snapshot = true;
      have_entries = false;
    } else if (utils::strmatch(line, "^ITEM: NUMBER OF ENTRIES")) {
      if (!next() || !utils::is_integer(utils::trim(line)))
        return fmt::format("{}: a count expected after ITEM: NUMBER OF ENTRIES", where());
      count = utils::bnumeric(FLERR, utils::trim(line), false, lmp);
    } else if (utils::strmatch(line, "^ITEM: ENTRIES")) {
      have_entries = true;
      const std::vector<std::string> names = utils::split_words(line.substr(13));
      int at[NCOLUMNS];
      for (int c = 0; c < NCOLUMNS; c++) {
        const auto found = std::find(names.begin(), names.end(), COLUMN_NAME[c]);
        if (found == names.end())
          return fmt::format("{} has no column '{}' (its ENTRIES header, {}: {}); write the "
                             "state with examples/common/write_state.lmp",
                             file, COLUMN_NAME[c], where(), utils::join_words(names, " "));
        at[c] = found - names.begin();
      }
      if (count < 0)
        return fmt::format("{}: ITEM: ENTRIES without ITEM: NUMBER OF ENTRIES before it", where());
      for (bigint row = 0; row < count; row++) {
        if (!next())
          return fmt::format("{} ends after {} of the {} entries of timestep {}", file, row, count,
                             file_timestep);
        const std::vector<std::string> words = utils::split_words(line);
        if (words.size() != names.size())
          return fmt::format("{}: {} values, the ENTRIES header names {}", where(), words.size(),
                             names.size());
        double value[NCOLUMNS];
        for (int c = 0; c < NCOLUMNS; c++) {
          const std::string &word = words[at[c]];
          const bool integer = c == ID1 || c == ID2 || c == KIND;
          if (integer ? !utils::is_integer(word) : !utils::is_double(word))
            return fmt::format("{}: column '{}' is not {} ('{}')", where(), COLUMN_NAME[c],
                               integer ? "an integer" : "a number", word);
          value[c] = std::stod(word);
        }
        const auto id1 = static_cast<tagint>(value[ID1]), id2 = static_cast<tagint>(value[ID2]);
        atom_ids.push_back(id1);
        atom_ids.push_back(id2);
        if (static_cast<int>(value[KIND]) == CONTACT)
          contacts.push_back({id1, id2, value[TANGENTIAL], value[ROLLING]});
      }
    }
  }
  if (!any_snapshot || !have_entries)
    return any_snapshot
               ? fmt::format("the last snapshot of {} (timestep {}) has no ITEM: ENTRIES line (a "
                             "truncated file?)",
                             file, file_timestep)
               : fmt::format(
                     "{} is not a dump local file (no ITEM: TIMESTEP line); give the "
                     "PREFIX.contacts of a state written by examples/common/write_state.lmp",
                     file);
  std::sort(atom_ids.begin(), atom_ids.end());
  atom_ids.erase(std::unique(atom_ids.begin(), atom_ids.end()), atom_ids.end());

  std::unordered_set<std::pair<tagint, tagint>, TagPairHash> seen;
  for (const Contact &c : contacts)
    if (!seen.insert({std::min(c.id1, c.id2), std::max(c.id1, c.id2)}).second)
      return fmt::format("the pair {} {} appears twice in the last snapshot of {}", c.id1, c.id2,
                         file);
  return {};
}

// rank 0's contacts and atom IDs to every rank
void FixCohesiveContacts::broadcast()
{
  bigint sizes[3] = {file_timestep, static_cast<bigint>(contacts.size()),
                     static_cast<bigint>(atom_ids.size())};
  MPI_Bcast(sizes, 3, MPI_LMP_BIGINT, 0, world);
  file_timestep = sizes[0];
  std::vector<tagint> ids(2 * sizes[1]);
  std::vector<double> values(2 * sizes[1]);
  if (comm->me == 0)
    for (std::size_t k = 0; k < contacts.size(); k++) {
      ids[2 * k] = contacts[k].id1;
      ids[2 * k + 1] = contacts[k].id2;
      values[2 * k] = contacts[k].tangential;
      values[2 * k + 1] = contacts[k].rolling;
    }
  MPI_Bcast(ids.data(), ids.size(), MPI_LMP_TAGINT, 0, world);
  MPI_Bcast(values.data(), values.size(), MPI_DOUBLE, 0, world);
  contacts.resize(sizes[1]);
  for (std::size_t k = 0; k < contacts.size(); k++)
    contacts[k] = {ids[2 * k], ids[2 * k + 1], values[2 * k], values[2 * k + 1]};
  atom_ids.resize(sizes[2]);
  MPI_Bcast(atom_ids.data(), atom_ids.size(), MPI_LMP_TAGINT, 0, world);
}

/* ---------------------------------------------------------------------- */

void FixCohesiveContacts::init()
{
  if (done) return;
  if (!force->pair_match("cohesive/disk", 1))
    error->all(FLERR, "Fix cohesive/contacts requires pair style cohesive/disk, not {}",
               force->pair_style ? force->pair_style : "none");
}

// every atom ID the file names is an atom of this system
void FixCohesiveContacts::check_atom_ids()
{
  std::unordered_set<tagint> local(atom->tag, atom->tag + atom->nlocal);
  std::vector<int> mine(atom_ids.size()), present(atom_ids.size());
  for (std::size_t k = 0; k < atom_ids.size(); k++)
    mine[k] = local.count(atom_ids[k]) ? 1 : 0;
  MPI_Allreduce(mine.data(), present.data(), mine.size(), MPI_INT, MPI_MAX, world);
  const auto missing = std::find(present.begin(), present.end(), 0);
  if (missing != present.end())
    error->all(FLERR,
               "Fix cohesive/contacts: {} names atom ID {}, which does not exist (the file of "
               "another system?)",
               file, atom_ids[missing - present.begin()]);
}

// the history fix of the pair style (its `pair`), null when it keeps no history
FixNeighHistory *FixCohesiveContacts::history_fix(PairCohesiveDisk *pair) const
{
  for (Fix *fix : modify->get_fix_by_style("^NEIGH_HISTORY$")) {
    auto *history = dynamic_cast<FixNeighHistory *>(fix);
    if (history && history->pair == pair) return history;
  }
  return nullptr;
}

/* ----------------------------------------------------------------------
   the first run's setup: fix NEIGH_HISTORY's setup_post_neighbor() has filled the per-neighbor
   history (zeros after read_data); the setup's force evaluation comes next
------------------------------------------------------------------------- */

void FixCohesiveContacts::setup_pre_force(int)
{
  if (done) return;
  done = true;
  check_atom_ids();

  auto *pair = static_cast<PairCohesiveDisk *>(force->pair_match("cohesive/disk", 1));
  FixNeighHistory *history = history_fix(pair);
  const int size = history ? history->get_dnum() : 0;
  NeighList *list = pair->list;

  std::unordered_map<std::pair<tagint, tagint>, int, TagPairHash> row_of;
  for (std::size_t k = 0; k < contacts.size(); k++)
    row_of[{contacts[k].id1, contacts[k].id2}] = k;

  // per contact row, reduced over the ranks: listed, its largest gap, the parts not kept
  const std::size_t m = contacts.size();
  std::vector<double> mine(3 * m, 0.0), all(3 * m);
  for (std::size_t k = 0; k < m; k++)
    mine[m + k] = -std::numeric_limits<double>::infinity();
  unsigned set_here = 0;

  const tagint *tag = atom->tag;
  const int *type = atom->type;
  double **x = atom->x;
  const double *radius = atom->radius;
  double seen_from_id1[NPARTS];
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const int *jlist = list->firstneigh[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      bool swapped = false;
      auto found = row_of.find({tag[i], tag[j]});
      if (found == row_of.end()) {
        found = row_of.find({tag[j], tag[i]});
        if (found == row_of.end()) continue;
        swapped = true;
      }
      const int row = found->second;
      const Contact &c = contacts[row];
      const int type1 = swapped ? type[j] : type[i], type2 = swapped ? type[i] : type[j];
      const unsigned written =
          pair->history_from_forces(type1, type2, c.tangential, c.rolling, seen_from_id1);
      const double force[NPARTS] = {c.tangential, c.rolling};
      unsigned nonzero = 0;
      for (int part = 0; part < NPARTS; part++)
        if (force[part] != 0.0) nonzero |= 1u << part;
      set_here |= written;
      if (history) {
        double *values = &history->firstvalue[i][size * jj];
        if (swapped)
          pair->transfer_history(seen_from_id1, values, type[i], type[j]);
        else
          std::copy(seen_from_id1, seen_from_id1 + size, values);
        history->firstflag[i][jj] = 1;
      }
      const double dx = x[j][0] - x[i][0], dy = x[j][1] - x[i][1];
      const double gap = std::sqrt(dx * dx + dy * dy) - (radius[i] + radius[j]);
      mine[row] = 1.0;
      mine[m + row] = std::max(mine[m + row], gap);
      mine[2 * m + row] = std::max(mine[2 * m + row], static_cast<double>(nonzero & ~written));
    }
  }
  MPI_Allreduce(mine.data(), all.data(), mine.size(), MPI_DOUBLE, MPI_MAX, world);
  unsigned set_parts = 0;
  MPI_Allreduce(&set_here, &set_parts, 1, MPI_UNSIGNED, MPI_BOR, world);

  const double *listed = all.data(), *gap = all.data() + m, *lost = all.data() + 2 * m;
  for (std::size_t k = 0; k < m; k++)
    if (lost[k] != 0.0) {
      const auto parts = static_cast<unsigned>(lost[k]);
      int part = 0;
      while (!(parts & (1u << part)))
        part++;
      const int feature = feature_keeping(part);
      const double force[NPARTS] = {contacts[k].tangential, contacts[k].rolling};
      error->all(FLERR,
                 "Fix cohesive/contacts: contact {} {} of {} has {} = {} but pair cohesive/disk "
                 "keeps no {} history ({} is off: {} 0 for its types); set the coefficients "
                 "the state was written with",
                 contacts[k].id1, contacts[k].id2, file, COLUMN_NAME[FORCE_COLUMN[part]],
                 force[part], HISTORY_PART_NAME[part], FEATURES[feature].name,
                 switch_name(feature));
    }
  const bigint missing = std::count(listed, listed + m, 0.0);
  if (missing) {
    const std::size_t first = std::find(listed, listed + m, 0.0) - listed;
    error->all(FLERR,
               "Fix cohesive/contacts: {} of {} contacts of {} are not pairs of the neighbor "
               "list on step {} (atoms moved since the file was written, or another state's "
               "file): first missing pair {} {}",
               missing, m, file, update->ntimestep, contacts[first].id1, contacts[first].id2);
  }
  for (std::size_t k = 0; k < m; k++)
    if (!(gap[k] < 0.0))
      error->all(FLERR,
                 "Fix cohesive/contacts: contact {} {} of {} is not in contact on step {}: its "
                 "gap h = {} > 0 (atoms moved since the file was written, or another state's "
                 "file)",
                 contacts[k].id1, contacts[k].id2, file, update->ntimestep, gap[k]);

  if (comm->me == 0) {
    std::vector<std::string> parts;
    for (int part = 0; part < NPARTS; part++)
      if (set_parts & (1u << part)) parts.emplace_back(HISTORY_PART_NAME[part]);
    utils::logmesg(lmp,
                   "Fix cohesive/contacts: history of {} contacts from {} (timestep {} of the "
                   "file): {}\n",
                   m, file, file_timestep,
                   parts.empty() ? std::string("no history parts (the pair style keeps none)")
                                 : utils::join_words(parts, " and ") + " parts set");
  }
}
