// The contact model and stiffnesses that cd-rigidity and cd-elastic read alike: from the
// options --model --kn --kt --kr --f0 --d0, else from the state's description PREFIX.json
// (the model: frictionless when mu = 0, rolling when kr and mur > 0, else friction), else the
// defaults (friction, K_N = 1e5, K_T = K_N, K_r = 1e-4 K_N a^2, F0 = 1, D0 = 1e-3), each value's
// source recorded; and the "parameters" and "parameter_sources" blocks both write in their JSON.
#pragma once

#include <vector>

#include <nlohmann/json.hpp>

#include "command_line.h"
#include "rigidity_matrix.h"

namespace cohesive_disk {

// The model and the stiffnesses but K_r's default, which needs the length unit a.
RigidityOptions read_stiffness_options(const Arguments &args, const StateDescription &description,
                                       ParameterSources &sources);

// a (--a or the largest diameter of the states) and, when no K_r was given, K_r = 1e-4 K_N a^2.
void complete_stiffness_options(const Arguments &args, const std::vector<State> &states,
                                RigidityOptions &options, ParameterSources &sources);

// The output of one run: the last state's results, the parameters used, the input files and,
// for several states, every state's results.
nlohmann::json run_output(const nlohmann::json &per_state, const RigidityOptions &options,
                          const Arguments &args, const StateDescription &description,
                          const ParameterSources &sources);

}    // namespace cohesive_disk
