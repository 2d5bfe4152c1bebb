#include "spectrum_csv.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "dump_reader.h"

namespace cohesive_disk {

namespace {
std::vector<std::string> split_csv(const std::string &line)
{
  std::vector<std::string> cells;
  std::stringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) {
    const auto b = cell.find_first_not_of(" \t\r"), e = cell.find_last_not_of(" \t\r");
    cells.push_back(b == std::string::npos ? "" : cell.substr(b, e - b + 1));
  }
  return cells;
}
}    // namespace

ScatteringCurve read_spectrum_csv(const std::string &path)
{
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open file");
  std::string line;
  long number = 1;
  if (!std::getline(in, line)) throw InputError(path, 1, "empty file");
  const std::vector<std::string> header = split_csv(line);
  int ck = -1, ci = -1, ce = -1, cm = -1, cs = -1;
  for (int c = 0; c < static_cast<int>(header.size()); ++c) {
    if (header[c] == "k") ck = c;
    if (header[c] == "I") ci = c;
    if (header[c] == "I_err") ce = c;
    if (header[c] == "I_err_modes") cm = c;
    if (header[c] == "I_self") cs = c;
  }
  if (ck < 0 || ci < 0) throw InputError(path, 1, "header needs columns 'k' and 'I'");
  ScatteringCurve curve;
  while (std::getline(in, line)) {
    ++number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::vector<std::string> cells = split_csv(line);
    auto value = [&](int c) {
      if (c >= static_cast<int>(cells.size())) throw InputError(path, number, "missing value");
      char *end = nullptr;
      const double v = std::strtod(cells[c].c_str(), &end);
      if (end == cells[c].c_str() || *end != '\0' || !std::isfinite(v))
        throw InputError(path, number, "bad number '" + cells[c] + "'");
      return v;
    };
    curve.k.push_back(value(ck));
    curve.I.push_back(value(ci));
    curve.I_err.push_back(ce >= 0 ? value(ce) : 0.0);
    if (cm >= 0) curve.I_err_modes.push_back(value(cm));
    if (cs >= 0) curve.I_self.push_back(value(cs));
  }
  if (curve.k.empty()) throw InputError(path, number, "no data rows");
  return curve;
}

void write_spectrum_csv(const std::string &path, const ScatteringCurve &c)
{
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
  out.precision(12);
  const bool self = c.I_self.size() == c.k.size();
  out << "k,I,I_err,k_lo,k_hi,n_modes,I_err_modes" << (self ? ",I_self" : "") << "\n";
  for (std::size_t b = 0; b < c.k.size(); ++b) {
    out << c.k[b] << "," << c.I[b] << "," << c.I_err[b] << ","
        << (b < c.k_lo.size() ? c.k_lo[b] : 0.0) << "," << (b < c.k_hi.size() ? c.k_hi[b] : 0.0)
        << "," << (b < c.n_modes.size() ? c.n_modes[b] : 0.0) << ","
        << (b < c.I_err_modes.size() ? c.I_err_modes[b] : c.I_err[b]);
    if (self) out << "," << c.I_self[b];
    out << "\n";
  }
}

void write_holes_csv(const std::string &path, const std::vector<HoleStatistics> &states)
{
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
  out.precision(10);
  out << "state,nodes,R_H,wraps\n";
  for (std::size_t s = 0; s < states.size(); ++s)
    for (const Hole &h : states[s].holes)
      out << s << "," << h.nodes << "," << h.radius << "," << (h.wraps ? 1 : 0) << "\n";
}

}    // namespace cohesive_disk
