// cd-elastic: elastic moduli of a dumped state by static condensation of the stiffness matrix
// K = G^T Kc G (eq. (defstiff)) and its vibrational modes (eigenmodes of M^-1/2 K M^-1/2).
#include <cmath>

#include "command_line.h"
#include "elastic_moduli.h"
#include "mode_csv.h"
#include "stiffness_options.h"
#include "vibrational_modes.h"

using namespace cohesive_disk;

static const char *kUsage =
    R"(usage: cd-elastic --atoms FILE --contacts FILE [--json OUT] [options]
  --model M        friction, rolling, frictionless: the rows of G, as in cd-rigidity (default:
                   the described scene's: frictionless if mu = 0, rolling if kr and mur > 0,
                   else friction; friction without a description)
  --kn K --kt K --kr K --f0 F --d0 D   contact stiffnesses (defaults as cd-rigidity: the
                   state's description PREFIX.json if any, else kn 1e5, kt = kn,
                   kr = 1e-4 kn a^2, f0 1, d0 1e-3; a distant pair has -f0/d0); kt 0 is
                   accepted with the frictionless model
  --prestress      add the geometric term -N/l of the pair forces to K
  --modes N        non-zero modes wanted beyond the zero and negative ones (default 20)
  --no-modes       moduli only
  --dense-limit L  every mode by a dense eigensolver when 3N (2N) <= L (default 2000)
  --vectors V      displacement fields written for the V lowest non-zero modes (default 6)
  --dos-bins B     bins of the density of states (default 40)
  --zero-tolerance Z   zero mode: |omega^2| < Z max_i K_ii/m_i (default 1e-10)
  --pivot-tolerance P  zero pivot of K: |D_j| < P K_jj (default 1e-10)
  --csv-prefix P   write P_modes.csv, P_dos.csv, P_mode_vectors.csv (last state)
  --timestep T     analyse this timestep only (default: every state; top-level keys = last)
  --a A            length unit (default: largest diameter)
Values not given as options are named on standard error (one line) and in parameter_sources.
JSON: moduli{C, C_affine, bulk, shear, ...}, zero_pivots, mechanisms, modes{omega2, ...}
(see docs/elastic.rst)
)";

static nlohmann::json to_json(const VoigtMatrix &c)
{
  nlohmann::json rows = nlohmann::json::array();
  for (const auto &row : c)
    rows.push_back(row);
  return rows;
}

static nlohmann::json to_json(const ElasticModuli &m)
{
  const auto given = [&](double x) {
    return m.solved ? nlohmann::json(x) : nlohmann::json();
  };
  return {{"solved", m.solved},
          {"failure", m.failure},
          {"C", m.solved ? to_json(m.C) : nlohmann::json()},
          {"C11", given(m.C[0][0])},
          {"C22", given(m.C[1][1])},
          {"C12", given(m.C[0][1])},
          {"C33", given(m.C[2][2])},
          {"bulk", given(m.bulk)},
          {"shear", given(m.shear)},
          {"pure_shear", given(m.pure_shear)},
          {"C_affine", to_json(m.C_affine)},
          {"bulk_affine", m.bulk_affine},
          {"shear_affine", m.shear_affine},
          {"pure_shear_affine", m.pure_shear_affine},
          {"rattlers", m.rattlers},
          {"dofs", m.dofs},
          {"zero_pivots", m.zero_pivots},
          {"mechanisms", m.mechanisms},
          {"negative_pivots", m.negative_pivots},
          {"stable", m.negative_pivots == 0},
          {"pivot_tolerance", m.pivot_tolerance},
          {"rcond", m.rcond},
          {"residual", m.residual},
          {"asymmetry", m.asymmetry},
          {"area", m.area},
          {"seconds",
           {{"assemble", m.seconds_assemble},
            {"factorize", m.seconds_factorize},
            {"solve", m.seconds_solve}}}};
}

static nlohmann::json to_json(const ModeSpectrum &s, const DensityOfStates &dos)
{
  return {{"method", s.method},
          {"complete", s.complete},
          {"mass_source", s.mass_source},
          {"dofs", s.dofs},
          {"computed", s.omega2.size()},
          {"zero_modes", s.zero_modes},
          {"zero_modes_inertia", s.zero_modes_inertia},
          {"negative_modes", s.negative_modes},
          {"negative_modes_inertia", s.negative_modes_inertia},
          {"zero_threshold", s.zero_threshold},
          {"scale", s.scale},
          {"omega2", s.omega2},
          {"participation", s.participation},
          {"vector_modes", s.vector_modes},
          {"dos", {{"omega_lo", dos.omega_lo}, {"omega_hi", dos.omega_hi}, {"D", dos.density}}},
          {"iterations", s.iterations},
          {"seconds", s.seconds}};
}

// Reads the options and the states, computes, writes the JSON (and the CSV files of the last
// state).
static void analyse(const Arguments &args)
{
  const StateDescription description = read_description(args);
  ParameterSources sources;
  RigidityOptions rig = read_stiffness_options(args, description, sources);
  ElasticOptions eopt;
  eopt.prestress = args.has("prestress");
  eopt.zero_pivot_tolerance = args.number("pivot-tolerance", 1e-10, between(0, 1, false, false));
  ModeOptions mopt;
  mopt.prestress = eopt.prestress;
  mopt.modes = args.integer("modes", 20, at_least(1));
  mopt.dense_limit = args.integer("dense-limit", 2000, at_least(0));
  mopt.vectors = args.integer("vectors", 6, at_least(0));
  mopt.zero_tolerance = args.number("zero-tolerance", 1e-10, between(0, 1, false, false));
  mopt.pivot_tolerance = eopt.zero_pivot_tolerance;
  const long bins = args.integer("dos-bins", 40, at_least(1));
  const std::vector<State> states = read_states(args);
  complete_stiffness_options(args, states, rig, sources);
  report_parameter_sources(sources, description.path);
  eopt.rigidity = mopt.rigidity = rig;
  const bool modes = !args.has("no-modes");
  nlohmann::json per_state = nlohmann::json::array();
  for (const State &s : states) {
    const ElasticModuli m = compute_elastic_moduli(s, eopt);
    nlohmann::json one = {{"timestep", s.timestep},      {"model", to_string(rig.model)},
                          {"prestress", eopt.prestress}, {"N", m.N},
                          {"n_contacts", m.n_contacts},  {"n_distant", m.n_distant},
                          {"moduli", to_json(m)}};
    if (modes) {
      const ModeSpectrum spectrum = compute_vibrational_modes(s, mopt);
      const DensityOfStates dos = density_of_states(spectrum, bins);
      one["modes"] = to_json(spectrum, dos);
      if (args.has("csv-prefix") && &s == &states.back()) {
        const std::string p = args.text("csv-prefix");
        write_modes_csv(p + "_modes.csv", spectrum);
        write_dos_csv(p + "_dos.csv", dos);
        write_mode_vectors_csv(p + "_mode_vectors.csv", s, spectrum);
      }
    }
    per_state.push_back(one);
  }
  write_json(args, run_output(per_state, rig, args, description, sources));
}

int main(int argc, char **argv)
{
  return run_program("cd-elastic", kUsage, argc, argv,
                     {"model", "kn", "kt", "kr", "f0", "d0", "modes", "dense-limit", "vectors",
                      "dos-bins", "zero-tolerance", "pivot-tolerance", "csv-prefix"},
                     {"prestress", "no-modes"}, analyse);
}
