#include "command_line.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "dump_reader.h"

namespace cohesive_disk {

const std::set<std::string> kStateOptions = {"atoms", "contacts", "json", "timestep", "a"};

std::string format_value(double x)
{
  std::ostringstream out;
  out.precision(15);
  out << x;
  return out.str();
}

bool Range::contains(double x) const
{
  return (lo_closed ? x >= lo : x > lo) && (hi_closed ? x <= hi : x < hi);
}

std::string Range::text() const
{
  if (hi == HUGE_VAL) return (lo_closed ? ">= " : "> ") + format_value(lo);
  if (lo == -HUGE_VAL) return (hi_closed ? "<= " : "< ") + format_value(hi);
  return std::string("in ") + (lo_closed ? "[" : "(") + format_value(lo) + ", " + format_value(hi) +
         (hi_closed ? "]" : ")");
}

Range above(double lo)
{
  return {lo, HUGE_VAL, false, false};
}

Range at_least(double lo)
{
  return {lo, HUGE_VAL, true, false};
}

Range between(double lo, double hi, bool lo_closed, bool hi_closed)
{
  return {lo, hi, lo_closed, hi_closed};
}

Arguments::Arguments(int argc, char **argv, const std::set<std::string> &options,
                     const std::set<std::string> &flags)
{
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (word == "--help" || word == "-h") {
      help_ = true;
      continue;
    }
    if (word.rfind("--", 0) != 0) throw std::invalid_argument("unexpected argument '" + word + "'");
    std::string name = word.substr(2), value;
    const std::size_t eq = name.find('=');
    if (eq != std::string::npos) {
      value = name.substr(eq + 1);
      name = name.substr(0, eq);
    }
    if (flags.count(name)) {
      values_[name] = "1";
    } else if (options.count(name)) {
      if (eq == std::string::npos) {
        if (i + 1 >= argc) throw std::invalid_argument("option --" + name + " needs a value");
        value = argv[++i];
      }
      values_[name] = value;
    } else {
      throw std::invalid_argument("unknown option --" + name + " (see --help)");
    }
  }
}

std::string Arguments::text(const std::string &name, const std::string &fallback) const
{
  const auto it = values_.find(name);
  return it == values_.end() ? fallback : it->second;
}

std::string Arguments::required(const std::string &name) const
{
  if (!has(name)) throw std::invalid_argument("option --" + name + " is required (see --help)");
  return text(name);
}

double Arguments::number(const std::string &name, double fallback) const
{
  if (!has(name)) return fallback;
  const std::string v = text(name);
  char *end = nullptr;
  const double x = std::strtod(v.c_str(), &end);
  if (end == v.c_str() || *end != '\0' || !std::isfinite(x))
    throw std::invalid_argument("option --" + name + ": '" + v + "' is not a number");
  return x;
}

long Arguments::integer(const std::string &name, long fallback) const
{
  const double x = number(name, static_cast<double>(fallback));
  if (std::fabs(x) > 9.0e15 || x != static_cast<double>(static_cast<long>(x)))
    throw std::invalid_argument("option --" + name + " must be an integer, got " + text(name));
  return static_cast<long>(x);
}

double Arguments::number(const std::string &name, double fallback, const Range &range) const
{
  const double x = number(name, fallback);
  if (!range.contains(x))
    throw std::invalid_argument("option --" + name + " must be " + range.text() + ", got " +
                                text(name, format_value(x)));
  return x;
}

long Arguments::integer(const std::string &name, long fallback, const Range &range) const
{
  const long x = integer(name, fallback);
  if (!range.contains(static_cast<double>(x)))
    throw std::invalid_argument("option --" + name + " must be an integer " + range.text() +
                                ", got " + text(name, std::to_string(x)));
  return x;
}

std::string Arguments::choice(const std::string &name, const std::string &fallback,
                              const std::vector<std::string> &choices) const
{
  const std::string v = text(name, fallback);
  if (std::find(choices.begin(), choices.end(), v) != choices.end()) return v;
  std::string list;
  for (const std::string &c : choices)
    list += (list.empty() ? "" : ", ") + c;
  throw std::invalid_argument("option --" + name + " must be one of " + list + ", got '" + v + "'");
}

namespace {
std::optional<std::int64_t> timestep_option(const Arguments &args)
{
  std::optional<std::int64_t> timestep;
  if (args.has("a")) args.number("a", 1.0, above(0.0));    // checked before the files are read
  if (args.has("timestep")) timestep = args.integer("timestep", 0, at_least(0));
  return timestep;
}
}    // namespace

std::vector<State> read_positions(const Arguments &args)
{
  if (args.has("contacts")) return read_states(args);
  const std::optional<std::int64_t> timestep = timestep_option(args);
  return read_atom_states(args.required("atoms"), timestep);
}

std::vector<State> read_states(const Arguments &args)
{
  const std::optional<std::int64_t> timestep = timestep_option(args);
  const std::string atoms = args.required("atoms"), contacts = args.required("contacts");
  // the columns are checked against the F0 and D0 the state was written with, when described
  const StateDescription description = read_description(args);
  PairLaw law;
  law.source = description.path;
  const auto value = [&](const char *name) -> std::optional<double> {
    const auto it = description.coefficients.find(name);
    if (it == description.coefficients.end()) return std::nullopt;
    return it->second;
  };
  law.f0 = value("f0");
  law.d0 = value("d0");
  law.kn = value("kn");
  if (law.d0 && !(*law.d0 > 0.0)) law.d0.reset();    // no attraction: D0 unused
  return read_states(atoms, contacts, timestep, law);
}

StateDescription read_description(const Arguments &args)
{
  StateDescription d;
  const std::string atoms = args.text("atoms");
  const std::string suffix = ".atoms";
  if (atoms.size() <= suffix.size() ||
      atoms.compare(atoms.size() - suffix.size(), suffix.size(), suffix) != 0)
    return d;
  const std::string path = atoms.substr(0, atoms.size() - suffix.size()) + ".json";
  std::ifstream in(path);
  if (!in) return d;
  nlohmann::json j;
  try {
    in >> j;
  } catch (const nlohmann::json::exception &e) {
    throw std::invalid_argument(path + ": not a JSON state description: " + e.what());
  }
  if (!j.is_object() || !j.contains("coefficients") || !j["coefficients"].is_object())
    throw std::invalid_argument(path + ": not a state description (no \"coefficients\" object)");
  d.path = path;
  for (const auto &[name, value] : j["coefficients"].items()) {
    if (!value.is_number())
      throw std::invalid_argument(path + ": coefficient " + name + " is not a number");
    d.coefficients[name] = value.get<double>();
  }
  return d;
}

double coefficient(const Arguments &args, const StateDescription &description,
                   const std::string &name, double fallback, const Range &range,
                   bool zero_is_absent, ParameterSources *sources)
{
  const auto taken = [&](double value, const std::string &source) {
    if (sources) sources->push_back({name, format_value(value), source, ""});
    return value;
  };
  if (args.has(name)) return taken(args.number(name, fallback, range), "option");
  const auto it = description.coefficients.find(name);
  if (it == description.coefficients.end() || (zero_is_absent && it->second == 0.0))
    return taken(fallback, "default");
  if (!range.contains(it->second))
    throw std::invalid_argument(description.path + ": " + name + " must be " + range.text() +
                                ", got " + format_value(it->second) + " (give --" + name + ")");
  return taken(it->second, "description");
}

namespace {
std::string program_name = "program";
}

void report_parameter_sources(const ParameterSources &sources, const std::string &description)
{
  std::string line;
  for (const ParameterSource &p : sources) {
    if (p.source == "option") continue;
    line += (line.empty() ? "" : ", ") + p.name + " " + p.value + " (" + p.source +
            (p.detail.empty() ? "" : ": " + p.detail) + ")";
  }
  if (!line.empty())
    std::cerr << program_name << ": values not given as options"
              << (description.empty() ? " (no description)" : " (description " + description + ")")
              << ": " << line << "\n";
}

nlohmann::json sources_json(const ParameterSources &sources)
{
  nlohmann::json out = nlohmann::json::object();
  for (const ParameterSource &p : sources)
    out[p.name] = p.source;
  return out;
}

double length_unit(const Arguments &args, const std::vector<State> &states)
{
  double a = 0.0;
  for (const State &s : states)
    a = std::max(a, s.largest_diameter());
  return args.number("a", a, above(0.0));
}

void write_json(const Arguments &args, const nlohmann::json &out)
{
  if (!args.has("json")) {
    std::cout << out.dump(2) << "\n";
    return;
  }
  std::ofstream file(args.text("json"));
  if (!file) throw std::runtime_error("cannot write " + args.text("json"));
  file << out.dump(2) << "\n";
  if (!file) throw std::runtime_error("error writing " + args.text("json"));
}

int run_program(const char *program, const char *usage, int argc, char **argv,
                const std::set<std::string> &options, const std::set<std::string> &flags,
                const std::function<void(const Arguments &)> &body)
{
  for (int i = 1; i < argc; ++i)
    if (std::string(argv[i]) == "--version") {
      std::cout << program << " (cohesive-disk " << COHESIVE_DISK_VERSION << ")\n";
      return 0;
    }
  program_name = program;
  try {
    std::set<std::string> all = options;
    all.insert(kStateOptions.begin(), kStateOptions.end());
    const Arguments args(argc, argv, all, flags);
    if (args.help()) {
      std::cout << usage;
      return 0;
    }
    body(args);
    return 0;
  } catch (const std::exception &e) {
    std::cerr << program << ": error: " << e.what() << "\n";
    return 2;
  }
}

}    // namespace cohesive_disk
