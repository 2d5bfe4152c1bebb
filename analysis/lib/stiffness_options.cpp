#include "stiffness_options.h"

namespace cohesive_disk {

namespace {

// The model the described scene ran: frictionless when mu = 0, rolling resistance when kr and
// mur > 0, friction otherwise; friction without a description (`detail` says why).
RigidityModel described_model(const StateDescription &description, std::string &source,
                              std::string &detail)
{
  const auto value = [&](const char *name) {
    const auto it = description.coefficients.find(name);
    return it == description.coefficients.end() ? -1.0 : it->second;
  };
  if (description.path.empty() || value("mu") < 0.0) {
    source = "default";
    return RigidityModel::friction;
  }
  source = "description";
  if (value("mu") == 0.0) {
    detail = "mu = 0";
    return RigidityModel::frictionless;
  }
  if (value("kr") > 0.0 && value("mur") > 0.0) {
    detail = "kr, mur > 0";
    return RigidityModel::rolling;
  }
  detail = "mu > 0, no rolling resistance";
  return RigidityModel::friction;
}

}    // namespace

RigidityOptions read_stiffness_options(const Arguments &args, const StateDescription &description,
                                       ParameterSources &sources)
{
  RigidityOptions options;
  std::string source = "option", detail;
  options.model = args.has("model") ? parse_rigidity_model(args.text("model"))
                                    : described_model(description, source, detail);
  sources.push_back({"model", to_string(options.model), source, detail});
  ContactStiffness &k = options.stiffness;
  k.kn = coefficient(args, description, "kn", 1e5, above(0.0), false, &sources);
  // a frictionless model has no tangential rows: kt 0 is a frictionless scene's (the pair style
  // accepts it)
  const Range kt_range = options.model == RigidityModel::frictionless ? at_least(0.0) : above(0.0);
  k.kt = coefficient(args, description, "kt", k.kn, kt_range, false, &sources);
  if (sources.back().source == "default") sources.back().detail = "kn";
  k.kr = coefficient(args, description, "kr", 0.0, above(0.0), true, &sources);    // 0: from a
  k.f0 = coefficient(args, description, "f0", 1.0, at_least(0.0), false, &sources);
  k.d0 = coefficient(args, description, "d0", 1e-3, above(0.0), true, &sources);
  return options;
}

void complete_stiffness_options(const Arguments &args, const std::vector<State> &states,
                                RigidityOptions &options, ParameterSources &sources)
{
  options.length_unit = length_unit(args, states);
  sources.push_back({"a", format_value(options.length_unit), args.has("a") ? "option" : "default",
                     args.has("a") ? "" : "largest diameter"});
  ContactStiffness &k = options.stiffness;
  if (k.kr == 0.0) {
    k.kr = 1e-4 * k.kn * options.length_unit * options.length_unit;
    for (ParameterSource &p : sources)
      if (p.name == "kr") {
        p.value = format_value(k.kr);
        p.detail = "1e-4 kn a^2";
      }
  }
}

nlohmann::json run_output(const nlohmann::json &per_state, const RigidityOptions &options,
                          const Arguments &args, const StateDescription &description,
                          const ParameterSources &sources)
{
  const ContactStiffness &k = options.stiffness;
  nlohmann::json out = per_state.back();
  out["parameters"] = {{"kn", k.kn}, {"kt", k.kt}, {"kr", k.kr},
                       {"f0", k.f0}, {"d0", k.d0}, {"a", options.length_unit}};
  out["parameter_sources"] = sources_json(sources);
  out["atoms"] = args.text("atoms");
  out["description"] =
      description.path.empty() ? nlohmann::json() : nlohmann::json(description.path);
  out["contacts"] = args.text("contacts");
  if (per_state.size() > 1) out["states"] = per_state;
  return out;
}

}    // namespace cohesive_disk
