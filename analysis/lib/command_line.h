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

// The description write_state.lmp writes beside a state, PREFIX.json for --atoms PREFIX.atoms
// (the pair coefficients kn kt zeta mu f0 d0 kr mur, the units, the cell, P*): its coefficients
// are the defaults of the programs' coefficient options. Empty when there is no such file (or
// --atoms does not end in .atoms); an error naming the file when it is not such a description.
struct StateDescription {
  std::string path;
  std::map<std::string, double> coefficients;
};
StateDescription read_description(const Arguments &args);

// Coefficient option --name: the option if given, else the description's value (checked against
// `range`, the error naming the file; a zero value counts as absent when zero_is_absent: no
// rolling resistance or no attraction, whose stiffness the program still needs), else fallback.
double coefficient(const Arguments &args, const StateDescription &description,
                   const std::string &name, double fallback, const Range &range,
                   bool zero_is_absent = false);

// Length unit a: --a, or the largest diameter found in the states.
double length_unit(const Arguments &args, const std::vector<State> &states);

// Writes the JSON to --json (or standard output when absent).
void write_json(const Arguments &args, const nlohmann::json &out);

// Runs `body`, printing `usage` for --help; any exception becomes "program: error: ..." on
// standard error and exit code 2.
int run_program(const char *program, const char *usage, int argc, char **argv,
                const std::set<std::string> &options, const std::set<std::string> &flags,
                const std::function<void(const Arguments &)> &body);

}    // namespace cohesive_disk
