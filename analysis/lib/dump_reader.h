// Reader of LAMMPS text dumps: `dump custom` of the disks (PREFIX.atoms) and `dump local` of the
// interacting pairs (PREFIX.contacts). Files may hold several timesteps; frames are matched by
// timestep. Every problem is reported as an InputError naming the file, the line and the problem.
//
// The two files must describe the same state: the same box (within kBoxTolerance of its
// lengths), and for every pair the dumped gap h within kGapTolerance (R_i + R_j) of
// |r_ij| - R_i - R_j computed from the atom positions (minimum image). The dumps written by
// examples/common/write_state.lmp (17 digits) agree to round-off.
//
// A dump's columns must satisfy the pair law they were written with (within kForceTolerance
// of the row's largest force): in a contact row N = Ne + Nv - F0 with Ne >= 0, in a distant
// row N = -F0 (1 - h/D0) (eq. (attrac)). F0 and D0 are the state description's (PREFIX.json)
// when given (PairLaw); a value not given is implied by the rows, one per pair of atom types:
// F0 = Ne + Nv - N of the first contact row (it must be >= 0), D0 = h F0 / (N + F0) of the
// first distant row with N > -F0; with no contact row to imply F0, distant rows are only
// checked for N <= 0. With a described K_N, a contact row's Ne must be -K_N h (the linear
// elastic law): rows do not imply K_N (hand-made states give touching disks any Ne). A
// relabelled header (`Ne N` for `N Ne`, and with a described K_N `Nv Ne` for `Ne Nv`) fails
// these identities.
//
// Every line ends with a newline (LAMMPS writes one after every line): a file whose last line
// lacks it was cut (e.g. on a full disk) and is refused.
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "state.h"

namespace cohesive_disk {

constexpr double kGapTolerance = 1e-6;      // relative to R_i + R_j
constexpr double kBoxTolerance = 1e-9;      // relative to the cell lengths
constexpr double kForceTolerance = 1e-6;    // relative to max(|N|, |Ne|, |Nv|, F0) of the row

class InputError : public std::runtime_error {
 public:
  InputError(const std::string &file, long line, const std::string &problem);
  explicit InputError(const std::string &problem) : std::runtime_error(problem) {}
};

// One frame of a dump: the header values and the numeric table, columns found by name.
struct DumpFrame {
  std::int64_t timestep = 0;
  Box box;
  std::vector<std::string> columns;
  std::vector<double> values;     // row-major, rows x columns.size()
  std::vector<long> row_lines;    // line number of each row, for messages
  long first_line = 0;            // line of ITEM: TIMESTEP
  long box_line = 0;              // line of ITEM: BOX BOUNDS
  long header_line = 0;           // line of ITEM: ATOMS / ITEM: ENTRIES
  std::size_t rows() const { return row_lines.size(); }
  double at(std::size_t row, std::size_t col) const { return values[row * columns.size() + col]; }
};

// The pair law's F0 and D0 from the state's description (unset: implied by the rows).
struct PairLaw {
  std::optional<double> f0, d0;
  std::optional<double> kn;    // only from a description: then a contact row's Ne = -K_N h
  std::string source;          // the description's path, for messages
};

// All frames of a dump file; `table_item` is "ATOMS" or "ENTRIES".
std::vector<DumpFrame> read_dump_frames(const std::string &path, const std::string &table_item);

// The states present in both files (all of them, or the one at `timestep`).
std::vector<State> read_states(const std::string &atoms_path, const std::string &contacts_path,
                               std::optional<std::int64_t> timestep = std::nullopt,
                               const PairLaw &law = {});

// The disks alone of every state of PREFIX.atoms (or the one at `timestep`), without pairs:
// for what needs positions only (I(k), holes).
std::vector<State> read_atom_states(const std::string &atoms_path,
                                    std::optional<std::int64_t> timestep = std::nullopt);

// Assemble one state from matching frames (exposed for tests).
State make_state(const DumpFrame &atoms, const std::string &atoms_path, const DumpFrame &pairs,
                 const std::string &contacts_path, const PairLaw &law = {});

}    // namespace cohesive_disk
