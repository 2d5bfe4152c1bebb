// cd-rigidity: degrees of force indeterminacy h and of floppy modes k of a dumped state
// (appendix of the paper), N_f + h = M + k, and positive definiteness of K = G^T Kc G.
#include "command_line.h"
#include "rigidity_matrix.h"
#include "stiffness_options.h"

using namespace cohesive_disk;

static const char *kUsage =
    R"(usage: cd-rigidity --atoms FILE --contacts FILE [--json OUT] [options]
  --model M        friction (2 rows per contact), rolling (3), frictionless (1; no rotations);
                   default: the described scene's (frictionless if mu = 0, rolling if kr and
                   mur > 0, else friction), friction without a description
  --fixed-cell     no cell-strain degrees of freedom (default: 2 strains, eps_x and eps_y)
  --svd-limit L      rank by dense SVD when min(M, N_f) <= L (default 1500), else by SuiteSparseQR;
                   -1: both (they must agree for identity_holds)
  --timestep T     analyse this timestep only (default: every state; top-level keys = last state)
  --a A            length unit (default: largest diameter)
  --kn K --kt K --kr K --f0 F --d0 D   contact stiffness for K = G^T Kc G (defaults: the
                   values of PREFIX.json, the state's description beside --atoms PREFIX.atoms
                   written by write_state.lmp, kr and d0 there only if > 0; else kn 1e5,
                   kt = kn, kr = 1e-4 kn a^2, f0 1, d0 1e-3; distant pairs -f0/d0);
                   kt 0 is accepted with the frictionless model
Values not given as options are named on standard error (one line) and in parameter_sources.
JSON: N_f, M, rank, h, k, positive_definite, model, identity_holds, ... (see docs/analysis.rst)
)";

static nlohmann::json to_json(const RigidityResult &r, std::int64_t timestep)
{
  return {{"timestep", timestep},
          {"model", r.model},
          {"fixed_cell", r.fixed_cell},
          {"N", r.N},
          {"n_contacts", r.n_contacts},
          {"n_distant", r.n_distant},
          {"N_f", r.N_f},
          {"M", r.M},
          {"rank", r.rank},
          {"rank_method", r.rank_method},
          {"rank_spqr", r.rank_spqr},
          {"rank_svd", r.rank_svd},
          {"h", r.h},
          {"k", r.k},
          {"identity_holds", r.identity_holds},
          {"floppy_modes", r.k - 2},
          {"clusters", r.clusters},
          {"k_rigid_body", r.k_rigid_body},
          {"k_internal", r.k_internal},
          {"positive_definite", r.positive_definite},
          {"cholesky_small_pivots", r.cholesky_small_pivots},
          {"cholesky_min_pivot_ratio", r.cholesky_min_pivot_ratio},
          {"seconds",
           {{"rank_spqr", r.seconds_rank_spqr},
            {"rank_svd", r.seconds_rank_svd},
            {"cholesky", r.seconds_cholesky}}}};
}

// Reads the options and the states, computes, writes the JSON.
static void analyse(const Arguments &args)
{
  const StateDescription description = read_description(args);
  ParameterSources sources;
  RigidityOptions opt = read_stiffness_options(args, description, sources);
  opt.fixed_cell = args.has("fixed-cell");
  opt.svd_limit = args.integer("svd-limit", 1500, at_least(-1));
  const std::vector<State> states = read_states(args);
  complete_stiffness_options(args, states, opt, sources);
  report_parameter_sources(sources, description.path);
  nlohmann::json per_state = nlohmann::json::array();
  for (const State &s : states)
    per_state.push_back(to_json(compute_rigidity(s, opt), s.timestep));
  write_json(args, run_output(per_state, opt, args, description, sources));
}

int main(int argc, char **argv)
{
  return run_program("cd-rigidity", kUsage, argc, argv,
                     {"model", "kn", "kt", "kr", "f0", "d0", "svd-limit"}, {"fixed-cell"}, analyse);
}
