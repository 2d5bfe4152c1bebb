// What the three programs share: `--name value` options with --help, the reading of the state
// files, the common physical options, and the error handling (message, exit code 2).
#pragma once

#include <cmath>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "state.h"

namespace cohesive_disk {

// A number as the messages print it (15 significant digits, shortest form).
std::string format_value(double x);

// The values a numeric option may take: lo < x (lo <= x if lo_closed), x < hi (x <= hi if
// hi_closed). Built with above(), at_least(), between().
struct Range {
  double lo = -HUGE_VAL, hi = HUGE_VAL;
  bool lo_closed = false, hi_closed = false;
  bool contains(double x) const;
  std::string text() const;    // "> 0", ">= 1", "in (0, 1)", "in (0, 0.5]"
};
Range above(double lo);       // x > lo
Range at_least(double lo);    // x >= lo
Range between(double lo, double hi, bool lo_closed, bool hi_closed);

class Arguments {
 public:
  // `flags` take no value; every other known option takes one.
  Arguments(int argc, char **argv, const std::set<std::string> &options,
            const std::set<std::string> &flags);
  bool has(const std::string &name) const { return values_.count(name) > 0; }
  std::string text(const std::string &name, const std::string &fallback = "") const;
  std::string required(const std::string &name) const;
  double number(const std::string &name, double fallback) const;
  long integer(const std::string &name, long fallback) const;
  // The same, with an error "option --name must be RANGE, got VALUE" outside the range.
  double number(const std::string &name, double fallback, const Range &range) const;
  long integer(const std::string &name, long fallback, const Range &range) const;
  // A text option that must be one of `choices`.
  std::string choice(const std::string &name, const std::string &fallback,
                     const std::vector<std::string> &choices) const;
  bool help() const { return help_; }

 private:
  std::map<std::string, std::string> values_;
  bool help_ = false;
};

// Options every program takes: --atoms --contacts --json --timestep --a --help.
extern const std::set<std::string> kStateOptions;

// Reads the states named by --atoms/--contacts (and --timestep if given), their columns checked
// against the F0 and D0 of the state's description when there is one (dump_reader.h).
std::vector<State> read_states(const Arguments &args);

// The states of --atoms with their pairs when --contacts is given, else the disks alone.
std::vector<State> read_positions(const Arguments &args);

// The description write_state.lmp writes beside a state, PREFIX.json for --atoms PREFIX.atoms
// (the pair coefficients kn kt zeta mu f0 d0 kr mur, the units, the cell, P*): its coefficients
// are the defaults of the programs' coefficient options. Empty when there is no such file (or
// --atoms does not end in .atoms); an error naming the file when it is not such a description.
struct StateDescription {
  std::string path;
  std::map<std::string, double> coefficients;
};
StateDescription read_description(const Arguments &args);

// Where the value of a parameter came from: "option", "description" (the file's path in the
// notice) or "default" (with how it was made, e.g. "default: 1e-4 kn a^2").
struct ParameterSource {
  std::string name, value, source, detail;
};
using ParameterSources = std::vector<ParameterSource>;

// Coefficient option --name: the option if given, else the description's value (checked against
// `range`, the error naming the file; a zero value counts as absent when zero_is_absent: no
// rolling resistance or no attraction, whose stiffness the program still needs), else fallback.
// The source of the value is added to `sources` when given.
double coefficient(const Arguments &args, const StateDescription &description,
                   const std::string &name, double fallback, const Range &range,
                   bool zero_is_absent = false, ParameterSources *sources = nullptr);

// The one line a program prints on standard error when it took values not given as options:
// "PROGRAM: values not given as options (description PATH | no description): kn 100000
// (default), ..." (nothing when none).
void report_parameter_sources(const ParameterSources &sources, const std::string &description);

// {"kn": "option" | "description" | "default", ...} for the JSON output.
nlohmann::json sources_json(const ParameterSources &sources);

// Length unit a: --a, or the largest diameter found in the states.
double length_unit(const Arguments &args, const std::vector<State> &states);

// Writes the JSON to --json (or standard output when absent).
void write_json(const Arguments &args, const nlohmann::json &out);

// Runs `body`, printing `usage` for --help and the program and package version for --version;
// any exception becomes "program: error: ..." on standard error and exit code 2.
int run_program(const char *program, const char *usage, int argc, char **argv,
                const std::set<std::string> &options, const std::set<std::string> &flags,
                const std::function<void(const Arguments &)> &body);

}    // namespace cohesive_disk
