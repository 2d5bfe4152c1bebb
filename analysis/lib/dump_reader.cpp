#include "dump_reader.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <unordered_map>

namespace cohesive_disk {

InputError::InputError(const std::string &file, long line, const std::string &problem) :
    std::runtime_error(file + ":" + std::to_string(line) + ": " + problem)
{
}

namespace {

std::vector<std::string> split(const std::string &line)
{
  std::istringstream in(line);
  std::vector<std::string> words;
  for (std::string w; in >> w;)
    words.push_back(w);
  return words;
}

// A value as read, shortest form that round-trips (1.5, 7, -1.5e-05).
std::string format_number(double v)
{
  for (int digits = 6; digits < 17; ++digits) {
    std::ostringstream out;
    out.precision(digits);
    out << v;
    if (std::strtod(out.str().c_str(), nullptr) == v) return out.str();
  }
  std::ostringstream out;
  out.precision(17);
  out << v;
  return out.str();
}

// A value computed here, to 6 digits.
std::string format_computed(double v)
{
  std::ostringstream out;
  out.precision(6);
  out << v;
  return out.str();
}

bool starts_with(const std::string &s, const std::string &prefix)
{
  return s.compare(0, prefix.size(), prefix) == 0;
}

class LineSource {
 public:
  explicit LineSource(const std::string &path) : path_(path), in_(path)
  {
    if (!in_) throw InputError(path + ": cannot open file");
    require_final_newline();
  }
  // Next line; false at end of file.
  bool next(std::string &line)
  {
    if (!std::getline(in_, line)) return false;
    ++line_;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return true;
  }
  std::string require(const std::string &what)
  {
    std::string line;
    if (!next(line)) throw error("file ends early (truncated?): expected " + what);
    return line;
  }
  InputError error(const std::string &problem) const { return InputError(path_, line_, problem); }
  // A LAMMPS dump ends every line with a newline: a last line without one was cut.
  void require_final_newline()
  {
    in_.seekg(0, std::ios::end);
    const std::streamoff size = in_.tellg();
    if (size > 0) {
      in_.seekg(size - 1);
      if (in_.get() != '\n') {
        in_.seekg(0);
        long lines = 1;
        for (char c; in_.get(c);)
          lines += c == '\n';
        throw InputError(path_, lines,
                         "the file does not end with a newline: it was cut (truncated, a full "
                         "disk?) inside its last line");
      }
    }
    in_.clear();
    in_.seekg(0);
  }
  long line() const { return line_; }
  const std::string &path() const { return path_; }

 private:
  std::string path_;
  std::ifstream in_;
  long line_ = 0;
};

double parse_number(const std::string &word, const LineSource &src, const std::string &what)
{
  errno = 0;
  char *end = nullptr;
  const double v = std::strtod(word.c_str(), &end);
  if (end == word.c_str() || *end != '\0')
    throw src.error("cannot read " + what + " from '" + word + "'");
  if (std::isnan(v)) throw src.error(what + " is NaN");
  if (std::isinf(v) || errno == ERANGE) throw src.error(what + " is not finite ('" + word + "')");
  return v;
}

std::int64_t parse_integer(const std::string &word, const LineSource &src, const std::string &what)
{
  const double v = parse_number(word, src, what);
  if (v != std::floor(v) || std::fabs(v) > 9.0e15)
    throw src.error(what + " must be an integer, got '" + word + "'");
  return static_cast<std::int64_t>(v);
}

std::string expect_item(LineSource &src, const std::string &line, const std::string &item)
{
  if (!starts_with(line, "ITEM: " + item))
    throw src.error("expected 'ITEM: " + item + "', found '" + line.substr(0, 60) + "'");
  return line.substr(6 + item.size());
}

Box read_box(LineSource &src, const std::string &flags_text)
{
  const std::vector<std::string> flags = split(flags_text);
  if (flags.size() == 6 || (!flags.empty() && flags[0] == "xy"))
    throw src.error("triclinic boxes are not supported");
  Box box;
  double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
  for (int d = 0; d < 3; ++d) {
    const std::vector<std::string> w = split(src.require("box bounds"));
    if (w.size() < 2) throw src.error("box bounds line needs two numbers");
    lo[d] = parse_number(w[0], src, "box lower bound");
    hi[d] = parse_number(w[1], src, "box upper bound");
    if (d < 2 && !(hi[d] > lo[d])) throw src.error("box has zero or negative length");
  }
  box.xlo = lo[0];
  box.xhi = hi[0];
  box.ylo = lo[1];
  box.yhi = hi[1];
  box.periodic_x = flags.size() < 1 || flags[0] == "pp";
  box.periodic_y = flags.size() < 2 || flags[1] == "pp";
  return box;
}

}    // namespace

std::vector<DumpFrame> read_dump_frames(const std::string &path, const std::string &table_item)
{
  LineSource src(path);
  std::vector<DumpFrame> frames;
  std::string line;
  const std::string count_item = table_item == "ATOMS" ? "NUMBER OF ATOMS" : "NUMBER OF ENTRIES";
  while (src.next(line)) {
    if (split(line).empty()) continue;
    // Optional items LAMMPS writes with dump_modify units/time yes.
    const bool time_item = starts_with(line, "ITEM: TIME") && !starts_with(line, "ITEM: TIMESTEP");
    if (starts_with(line, "ITEM: UNITS") || time_item) {
      src.require("value");
      continue;
    }
    DumpFrame frame;
    frame.first_line = src.line();
    expect_item(src, line, "TIMESTEP");
    {
      const std::vector<std::string> w = split(src.require("timestep value"));
      if (w.size() != 1) throw src.error("timestep line must hold one integer");
      frame.timestep = parse_integer(w[0], src, "timestep");
    }
    expect_item(src, src.require("'ITEM: " + count_item + "'"), count_item);
    std::int64_t count = 0;
    {
      const std::vector<std::string> w = split(src.require("count"));
      if (w.size() != 1) throw src.error("count line must hold one integer");
      count = parse_integer(w[0], src, "count");
      if (count < 0) throw src.error("negative count");
    }
    const std::string box_item = src.require("'ITEM: BOX BOUNDS'");
    frame.box_line = src.line();
    frame.box = read_box(src, expect_item(src, box_item, "BOX BOUNDS"));
    frame.columns = split(expect_item(src, src.require("'ITEM: " + table_item + "'"), table_item));
    frame.header_line = src.line();
    if (frame.columns.empty()) throw src.error("no column names after 'ITEM: " + table_item + "'");
    {
      std::set<std::string> seen;
      for (const std::string &c : frame.columns)
        if (!seen.insert(c).second) throw src.error("column '" + c + "' appears twice");
    }
    const std::size_t ncol = frame.columns.size();
    frame.values.reserve(static_cast<std::size_t>(count) * ncol);
    for (std::int64_t r = 0; r < count; ++r) {
      const std::string row =
          src.require(std::to_string(count) + " rows, got " + std::to_string(r));
      const std::vector<std::string> w = split(row);
      if (w.size() != ncol) {
        if (starts_with(row, "ITEM:"))
          throw src.error("table has " + std::to_string(r) + " rows, header says " +
                          std::to_string(count));
        throw src.error("row has " + std::to_string(w.size()) + " values, expected " +
                        std::to_string(ncol));
      }
      for (std::size_t c = 0; c < ncol; ++c)
        frame.values.push_back(parse_number(w[c], src, "column '" + frame.columns[c] + "'"));
      frame.row_lines.push_back(src.line());
    }
    frames.push_back(std::move(frame));
  }
  if (frames.empty())
    throw InputError(path, std::max(1L, src.line()), "no timestep found (empty file?)");
  return frames;
}

namespace {

std::string box_text(const Box &b)
{
  return "[" + format_number(b.xlo) + ", " + format_number(b.xhi) + "] x [" + format_number(b.ylo) +
         ", " + format_number(b.yhi) + "]";
}

bool same_box(const Box &a, const Box &b)
{
  const double tx = kBoxTolerance * a.lx(), ty = kBoxTolerance * a.ly();
  return std::fabs(a.xlo - b.xlo) <= tx && std::fabs(a.xhi - b.xhi) <= tx &&
         std::fabs(a.ylo - b.ylo) <= ty && std::fabs(a.yhi - b.yhi) <= ty &&
         a.periodic_x == b.periodic_x && a.periodic_y == b.periodic_y;
}

std::size_t column(const DumpFrame &f, const std::string &path, const std::string &name)
{
  for (std::size_t c = 0; c < f.columns.size(); ++c)
    if (f.columns[c] == name) return c;
  throw InputError(path, f.header_line,
                   "missing column '" + name + "' (timestep " + std::to_string(f.timestep) + ")");
}

std::string pair_text(const State &s, const Pair &p)
{
  return "pair (" + std::to_string(s.disks[p.i].id) + ", " + std::to_string(s.disks[p.j].id) + ")";
}

// F0 and D0 of one pair of atom types: the description's, or implied by its first rows.
struct TypePairLaw {
  std::optional<double> f0, d0;
  std::string f0_source, d0_source;
};

// The rows must satisfy the law they were written with (see dump_reader.h): in contact
// N = Ne + Nv - F0 (eq. (totalforce)), Ne >= 0; at a distance N = -F0 (1 - h/D0) (eq. (attrac)).
void check_pair_law(const State &s, const std::vector<long> &lines, const std::string &path,
                    const PairLaw &law)
{
  std::map<std::pair<int, int>, TypePairLaw> laws;
  const auto law_of = [&](const Pair &p) -> TypePairLaw & {
    const int a = s.disks[p.i].type, b = s.disks[p.j].type;
    return laws[{std::min(a, b), std::max(a, b)}];
  };
  const std::string described = "from " + law.source;
  for (std::size_t k = 0; k < s.pairs.size(); ++k) {
    const Pair &p = s.pairs[k];
    TypePairLaw &g = law_of(p);
    if (g.f0) continue;
    if (law.f0) {
      g.f0 = law.f0;
      g.f0_source = described;
    } else if (p.contact) {
      g.f0 = p.Ne + p.Nv - p.N;
      g.f0_source = "implied by line " + std::to_string(lines[k]);
    }
  }
  for (std::size_t k = 0; k < s.pairs.size(); ++k) {
    const Pair &p = s.pairs[k];
    TypePairLaw &g = law_of(p);
    if (g.d0 || p.contact) continue;
    if (law.d0) {
      g.d0 = law.d0;
      g.d0_source = described;
    } else if (g.f0 && p.h > 0.0 && p.N + *g.f0 > kForceTolerance * *g.f0) {
      g.d0 = p.h * *g.f0 / (p.N + *g.f0);
      g.d0_source = "implied by line " + std::to_string(lines[k]);
    }
  }
  for (std::size_t k = 0; k < s.pairs.size(); ++k) {
    const Pair &p = s.pairs[k];
    const TypePairLaw &g = law_of(p);
    const auto fail = [&](const std::string &problem) {
      return InputError(path, lines[k],
                        pair_text(s, p) + ": " + problem + " (a relabelled header?)");
    };
    const std::string f0_text =
        g.f0 ? "F0 = " + format_number(*g.f0) + " (" + g.f0_source + ")" : std::string();
    if (p.contact) {
      const double f0 = *g.f0;
      const double tol =
          kForceTolerance * std::max({std::fabs(p.N), std::fabs(p.Ne), std::fabs(p.Nv), f0});
      if (p.Ne < -tol)
        throw fail("column Ne = " + format_number(p.Ne) + " < 0 in a contact (Ne = -K_N h >= 0)");
      if (f0 < -tol)
        throw fail("columns N, Ne, Nv imply F0 = Ne + Nv - N = " + format_computed(f0) +
                   " < 0 (N = " + format_number(p.N) + ", Ne = " + format_number(p.Ne) +
                   ", Nv = " + format_number(p.Nv) + ")");
      if (!(std::fabs(p.N - (p.Ne + p.Nv - f0)) <= tol))
        throw fail("columns N, Ne, Nv contradict N = Ne + Nv - F0 in a contact: N = " +
                   format_number(p.N) + ", Ne = " + format_number(p.Ne) +
                   ", Nv = " + format_number(p.Nv) + ", " + f0_text);
      if (law.kn && !(std::fabs(p.Ne + *law.kn * p.h) <= tol))
        throw fail("columns Ne, h contradict Ne = -K_N h in a contact: Ne = " +
                   format_number(p.Ne) + ", h = " + format_number(p.h) +
                   ", K_N = " + format_number(*law.kn) + " (" + described + ")");
      continue;
    }
    const double tol = kForceTolerance * std::max(std::fabs(p.N), g.f0 ? *g.f0 : 0.0);
    if (p.N > tol || (g.f0 && p.N < -*g.f0 - tol))
      throw fail("column N = " + format_number(p.N) + " of a distant pair is not in [-F0, 0]" +
                 (g.f0 ? " (" + f0_text + ")" : std::string(" (an attraction)")));
    if (g.f0 && g.d0 && !(std::fabs(p.N + *g.f0 * (1.0 - p.h / *g.d0)) <= tol))
      throw fail("columns N, h contradict N = -F0 (1 - h/D0) of a distant pair: N = " +
                 format_number(p.N) + ", h = " + format_number(p.h) + ", " + f0_text +
                 ", D0 = " + format_number(*g.d0) + " (" + g.d0_source + ")");
  }
}

}    // namespace

namespace {

// The disks of one frame of PREFIX.atoms, checked (ids, types, radii).
State make_disks(const DumpFrame &atoms, const std::string &atoms_path,
                 std::unordered_map<std::int64_t, int> &index)
{
  State s;
  s.timestep = atoms.timestep;
  s.box = atoms.box;
  s.atoms_file = atoms_path;
  if (atoms.rows() == 0)
    throw InputError(atoms_path, atoms.first_line,
                     "empty state: no atoms at timestep " + std::to_string(atoms.timestep));
  const std::size_t c_id = column(atoms, atoms_path, "id"), c_x = column(atoms, atoms_path, "x"),
                    c_y = column(atoms, atoms_path, "y"), c_r = column(atoms, atoms_path, "radius");
  std::size_t c_type = atoms.columns.size(), c_mass = atoms.columns.size();
  for (std::size_t c = 0; c < atoms.columns.size(); ++c) {
    if (atoms.columns[c] == "type") c_type = c;
    if (atoms.columns[c] == "mass") c_mass = c;
  }
  s.has_mass = c_mass < atoms.columns.size();
  s.disks.reserve(atoms.rows());
  for (std::size_t r = 0; r < atoms.rows(); ++r) {
    Disk d;
    const double id = atoms.at(r, c_id);
    if (id != std::floor(id) || std::fabs(id) > 9.0e15)
      throw InputError(atoms_path, atoms.row_lines[r],
                       "id is not an integer ('" + format_number(id) + "')");
    d.id = static_cast<std::int64_t>(id);
    if (c_type < atoms.columns.size()) {
      const double type = atoms.at(r, c_type);
      if (type != std::floor(type) || std::fabs(type) > 1e9)
        throw InputError(atoms_path, atoms.row_lines[r],
                         "type is not an integer ('" + format_number(type) + "')");
      d.type = static_cast<int>(type);
    }
    d.r = {atoms.at(r, c_x), atoms.at(r, c_y)};
    d.radius = atoms.at(r, c_r);
    if (!(d.radius > 0.0))
      throw InputError(atoms_path, atoms.row_lines[r],
                       "radius must be > 0, got " + format_number(d.radius));
    if (s.has_mass) d.mass = atoms.at(r, c_mass);
    if (!index.emplace(d.id, static_cast<int>(s.disks.size())).second)
      throw InputError(atoms_path, atoms.row_lines[r],
                       "atom id " + std::to_string(d.id) + " appears twice");
    s.disks.push_back(d);
  }
  return s;
}

}    // namespace

State make_state(const DumpFrame &atoms, const std::string &atoms_path, const DumpFrame &pairs,
                 const std::string &contacts_path, const PairLaw &law)
{
  std::unordered_map<std::int64_t, int> index;
  State s = make_disks(atoms, atoms_path, index);
  s.contacts_file = contacts_path;
  if (!same_box(atoms.box, pairs.box))
    throw InputError(contacts_path, pairs.box_line,
                     "box " + box_text(pairs.box) + " differs from the box " + box_text(atoms.box) +
                         " of " + atoms_path + " at timestep " + std::to_string(atoms.timestep) +
                         " (the files do not describe the same state)");
  const char *names[] = {"id1", "id2", "N", "Ne", "Nv", "T", "Gr", "h", "contact"};
  std::size_t c[9];
  for (int k = 0; k < 9; ++k)
    c[k] = column(pairs, contacts_path, names[k]);
  std::set<std::pair<int, int>> seen;
  std::vector<long> pair_lines;
  s.pairs.reserve(pairs.rows());
  for (std::size_t r = 0; r < pairs.rows(); ++r) {
    const long line = pairs.row_lines[r];
    // compute pair/local lists every pair within the cutoff; -1 marks those that do not interact
    if (pairs.at(r, c[8]) == -1.0) continue;
    Pair p;
    int ends[2];
    for (int e = 0; e < 2; ++e) {
      const double id = pairs.at(r, c[e]);
      const auto it = index.find(static_cast<std::int64_t>(id));
      if (id != std::floor(id) || it == index.end())
        throw InputError(contacts_path, line,
                         std::string(names[e]) + " = " + format_number(id) +
                             " is not an atom id of " + atoms_path + " at timestep " +
                             std::to_string(atoms.timestep));
      ends[e] = it->second;
    }
    const std::string ids = "pair (" + std::to_string(s.disks[ends[0]].id) + ", " +
                            std::to_string(s.disks[ends[1]].id) + ")";
    if (ends[0] == ends[1]) throw InputError(contacts_path, line, ids + " of an atom with itself");
    if (!seen.insert({std::min(ends[0], ends[1]), std::max(ends[0], ends[1])}).second)
      throw InputError(contacts_path, line, ids + " listed twice");
    p.i = ends[0];
    p.j = ends[1];
    p.N = pairs.at(r, c[2]);
    p.Ne = pairs.at(r, c[3]);
    p.Nv = pairs.at(r, c[4]);
    p.T = pairs.at(r, c[5]);
    p.Gr = pairs.at(r, c[6]);
    p.h = pairs.at(r, c[7]);
    const double flag = pairs.at(r, c[8]);
    if (flag != 0.0 && flag != 1.0)
      throw InputError(contacts_path, line,
                       "contact flag must be 1, 0 or -1, got " + format_number(flag));
    p.contact = flag == 1.0;
    const Disk &di = s.disks[p.i], &dj = s.disks[p.j];
    const Vec2 rij = s.box.minimum_image(di.r, dj.r);
    const double gap = std::hypot(rij.x, rij.y) - di.radius - dj.radius;
    if (!(std::fabs(p.h - gap) <= kGapTolerance * (di.radius + dj.radius)))
      throw InputError(contacts_path, line,
                       ids + ": h = " + format_number(p.h) + " but |r_ij| - R_i - R_j = " +
                           format_computed(gap) + " from the positions in " + atoms_path +
                           " (the files do not describe the same state, or the dump has too "
                           "few digits: dump_modify format float %.17g)");
    s.pairs.push_back(p);
    pair_lines.push_back(line);
  }
  check_pair_law(s, pair_lines, contacts_path, law);
  return s;
}

std::vector<State> read_states(const std::string &atoms_path, const std::string &contacts_path,
                               std::optional<std::int64_t> timestep, const PairLaw &law)
{
  const std::vector<DumpFrame> atoms = read_dump_frames(atoms_path, "ATOMS");
  const std::vector<DumpFrame> pairs = read_dump_frames(contacts_path, "ENTRIES");
  std::map<std::int64_t, const DumpFrame *> pair_by_step;
  for (const DumpFrame &f : pairs)
    if (!pair_by_step.emplace(f.timestep, &f).second)
      throw InputError(contacts_path, f.first_line,
                       "timestep " + std::to_string(f.timestep) + " appears twice");
  std::set<std::int64_t> atom_steps;
  std::vector<State> states;
  for (const DumpFrame &f : atoms) {
    if (!atom_steps.insert(f.timestep).second)
      throw InputError(atoms_path, f.first_line,
                       "timestep " + std::to_string(f.timestep) + " appears twice");
    const auto it = pair_by_step.find(f.timestep);
    if (it == pair_by_step.end())
      throw InputError(atoms_path, f.first_line,
                       "timestep " + std::to_string(f.timestep) + " has no frame in " +
                           contacts_path + " (mismatched timesteps)");
    if (timestep && *timestep != f.timestep) continue;
    states.push_back(make_state(f, atoms_path, *it->second, contacts_path, law));
  }
  for (const DumpFrame &f : pairs)
    if (!atom_steps.count(f.timestep))
      throw InputError(contacts_path, f.first_line,
                       "timestep " + std::to_string(f.timestep) + " has no frame in " + atoms_path +
                           " (mismatched timesteps)");
  if (states.empty())
    throw InputError(atoms_path + ": no frame at timestep " + std::to_string(*timestep));
  return states;
}

std::vector<State> read_atom_states(const std::string &atoms_path,
                                    std::optional<std::int64_t> timestep)
{
  std::set<std::int64_t> steps;
  std::vector<State> states;
  for (const DumpFrame &f : read_dump_frames(atoms_path, "ATOMS")) {
    if (!steps.insert(f.timestep).second)
      throw InputError(atoms_path, f.first_line,
                       "timestep " + std::to_string(f.timestep) + " appears twice");
    if (timestep && *timestep != f.timestep) continue;
    std::unordered_map<std::int64_t, int> index;
    states.push_back(make_disks(f, atoms_path, index));
  }
  if (states.empty())
    throw InputError(atoms_path + ": no frame at timestep " + std::to_string(*timestep));
  return states;
}

}    // namespace cohesive_disk
