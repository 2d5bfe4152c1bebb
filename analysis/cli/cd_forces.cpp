// cd-forces: coordination, rattlers, force statistics, F_perc and the Rumpf ratio of dumped
// states (section IV of the paper); histograms as CSV.
#include "command_line.h"
#include "force_statistics.h"
#include "histogram.h"
#include "result_json.h"

using namespace cohesive_disk;

static const char *kUsage = R"(usage: cd-forces --atoms FILE --contacts FILE [--json OUT] [options]
  --timestep T        one timestep (default: every state, numbers averaged, KEY_err = std. error)
  --a A               length unit (default: largest diameter)
  --f0 F              maximal tensile force F0 >= 0 (default: PREFIX.json's f0, else 1);
                      F1 = max(F0, P a)
  --tol F             force tolerance >= 0 (default 1e-4 F1)
  --csv-prefix P      write P_pdf_N.csv, P_theta.csv, P_NT.csv
  --force-unit U      unit of the p.d.f. of N: F0 (default) or mean (<N> over all pairs)
  --bins B            bins of the p.d.f. of N (default 50)
PREFIX.json: the state's description beside --atoms PREFIX.atoms (write_state.lmp), if any.
Values not given as options (f0, a) are named on standard error (one line) and in
parameter_sources.
JSON: z, z_plus, z_minus, z_zero, z_star, x_k, rattler_fraction, phi, N_plus_mean, N_minus_mean,
      N_plus_rms, N_minus_rms, F_perc, rumpf_ratio, pressure, ... (see docs/analysis.rst)
)";

// Reads the options and the states, computes, writes the JSON.
static void analyse(const Arguments &args)
{
  ForceOptions opt;
  const StateDescription description = read_description(args);
  ParameterSources sources;
  opt.f0 = coefficient(args, description, "f0", 1.0, at_least(0.0), false, &sources);
  opt.tolerance = args.has("tol") ? args.number("tol", 0.0, at_least(0.0)) : -1.0;
  const std::string unit = args.choice("force-unit", "F0", {"F0", "mean"});
  const int bins = static_cast<int>(args.integer("bins", 50, between(1, 1e6, true, true)));
  if (args.has("csv-prefix") && unit == "F0" && !(opt.f0 > 0.0))
    throw std::invalid_argument("--force-unit F0 needs --f0 > 0, got " + format_value(opt.f0));
  const std::vector<State> states = read_states(args);
  opt.length_unit = length_unit(args, states);
  sources.push_back({"a", format_value(opt.length_unit), args.has("a") ? "option" : "default",
                     args.has("a") ? "" : "largest diameter"});
  report_parameter_sources(sources, description.path);
  std::vector<ForceStatistics> stats;
  std::vector<nlohmann::json> per_state;
  std::vector<long> timesteps;
  double mean_n = 0.0;
  for (const State &s : states) {
    stats.push_back(compute_force_statistics(s, opt));
    per_state.push_back(to_json(stats.back()));
    per_state.back()["timestep"] = s.timestep;
    timesteps.push_back(static_cast<long>(s.timestep));
    mean_n += stats.back().N_mean / states.size();
  }
  nlohmann::json out = average_json(per_state);
  out.erase("timestep");
  out["timesteps"] = timesteps;
  out["a"] = opt.length_unit;
  out["F0"] = opt.f0;
  out["n_states"] = states.size();
  out["parameter_sources"] = sources_json(sources);
  if (states.size() > 1) out["states"] = per_state;
  if (args.has("csv-prefix")) {
    const double value = unit == "F0" ? opt.f0 : mean_n;
    if (!(value > 0.0))
      throw std::invalid_argument("--force-unit mean: <N> = " + std::to_string(value) +
                                  " is not > 0");
    write_force_histograms(args.text("csv-prefix"), stats, timesteps, value, unit, bins);
  }
  write_json(args, out);
}

int main(int argc, char **argv)
{
  return run_program("cd-forces", kUsage, argc, argv,
                     {"f0", "tol", "csv-prefix", "force-unit", "bins"}, {}, analyse);
}
